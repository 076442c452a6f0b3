//! Randomized call sequences through the C ABI: random functions in random order, valid
//! and invalid value references, NULL arrays with non-zero lengths, NaN, infinities,
//! 1e300, step sizes of 0, negative, NaN and huge. Asserts: no crash, every status one of
//! the five, and no non-finite output after an fmi2OK step.
#![allow(clippy::missing_safety_doc, clippy::panic)]

use crate::Spec;
use fmi2_host::{Fmu, Kind, OK};

/// A small deterministic generator (SplitMix64), so a failing case can be replayed by seed.
pub struct Rng(pub u64);

impl Rng {
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    pub fn below(&mut self, n: usize) -> usize {
        (self.next_u64() % n.max(1) as u64) as usize
    }
    pub fn chance(&mut self, per_mille: u64) -> bool {
        self.next_u64() % 1000 < per_mille
    }
    /// Uniform in [lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * ((self.next_u64() >> 11) as f64 / (1u64 << 53) as f64)
    }
    /// A value from the nasty list, or an ordinary one.
    pub fn real(&mut self) -> f64 {
        const NASTY: [f64; 9] = [
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            1e300,
            -1e300,
            0.0,
            -0.0,
            1e-300,
            1.6,
        ];
        if self.chance(400) {
            NASTY[self.below(NASTY.len())]
        } else {
            (self.next_u64() as f64 / u64::MAX as f64 - 0.5) * 4.0
        }
    }
}

/// Counts of what a run did.
#[derive(Debug, Default, Clone, Copy)]
pub struct Counts {
    pub cases: usize,
    pub calls: usize,
    pub ok_steps: usize,
}

/// Run `cases` random sequences of `calls` calls each on fresh instances of `fmu`.
/// `real_vrs` are the model's Real value references (some invalid ones are added).
pub fn run(
    fmu: &Fmu,
    spec: &Spec,
    real_vrs: &(impl fmi2_host::Vrs<fmi2_host::Real> + ?Sized),
    cases: usize,
    calls: usize,
    seed: u64,
) -> Counts {
    let real_vrs = real_vrs.numbers();
    let mut rng = Rng(seed);
    let mut counts = Counts::default();
    let l = &fmu.lib;
    let n_x = spec.n_states;
    for case in 0..cases {
        let kind = if rng.chance(500) {
            Kind::CoSimulation
        } else {
            Kind::ModelExchange
        };
        let Ok(inst) = fmu.instantiate("random", kind, rng.chance(300)) else {
            panic!("case {case} (seed {seed}): instantiate failed")
        };
        let c = inst.c;
        let mut t = 0.0f64;
        // Most cases start from a properly initialized instance, so that the sequences
        // reach the stepping states; the rest start from scratch.
        let init = |inst: &fmi2_host::Instance| {
            let _ = inst.init(None, None);
            if kind == Kind::ModelExchange {
                // SAFETY: valid handle.
                let _ = unsafe { l.fmi2EnterContinuousTimeMode(inst.c) };
            }
        };
        if rng.chance(700) {
            init(&inst);
        }
        let mut vals = vec![0.0f64; 64];
        let mut out = vec![0.0f64; 64];
        let mut ints = vec![0i32; 64];
        let mut vrs = vec![0u32; 64];
        for k in 0..calls {
            let n = rng.below(4);
            for v in vrs.iter_mut().take(n) {
                *v = if rng.chance(900) {
                    real_vrs[rng.below(real_vrs.len())]
                } else {
                    rng.next_u64() as u32 % 100_000
                };
            }
            if n > 0 && rng.chance(500) {
                vrs[0] = spec.input;
            }
            for v in vals.iter_mut().take(n_x.max(n)) {
                *v = if rng.chance(300) {
                    rng.real()
                } else {
                    spec.input_value
                };
            }
            let null = rng.chance(50);
            let (vp, wp) = if null {
                (std::ptr::null(), std::ptr::null_mut())
            } else {
                (vrs.as_ptr(), out.as_mut_ptr())
            };
            let op = if rng.chance(300) { 8 } else { rng.below(26) };
            // Orders for the derivative calls: mostly 1, sometimes 0, 2 or negative.
            let orders: Vec<i32> = (0..n.max(1))
                .map(|_| {
                    if rng.chance(800) {
                        1
                    } else {
                        [0, 2, -1][rng.below(3)]
                    }
                })
                .collect();
            // SAFETY: every non-NULL pointer is valid for the length passed (buffers of 64).
            let status = unsafe {
                match op {
                    0 => l.fmi2SetReal(c, vp, n, vals.as_ptr()),
                    1 | 2 => l.fmi2GetReal(c, vp, n, wp),
                    3 => l.fmi2SetInteger(c, vp, n, ints.as_ptr()),
                    4 => l.fmi2GetInteger(c, vp, n, ints.as_mut_ptr()),
                    5 => l.fmi2SetupExperiment(
                        c,
                        1,
                        rng.real(),
                        rng.real(),
                        i32::from(rng.chance(500)),
                        rng.real(),
                    ),
                    6 => l.fmi2EnterInitializationMode(c),
                    7 => l.fmi2ExitInitializationMode(c),
                    8..=10 => {
                        let h = match rng.below(10) {
                            0 => 0.0,
                            1 => -0.01,
                            2 => f64::NAN,
                            3 if rng.chance(30) => 1e300,
                            _ => [1e-3, 0.01, 0.1, 0.7][rng.below(4)],
                        };
                        let ccp = if rng.chance(900) { t } else { rng.real() };
                        let s = l.fmi2DoStep(c, ccp, h, 1);
                        if s == OK {
                            t = ccp + h;
                            counts.ok_steps += 1;
                            let mut y = vec![0.0; real_vrs.len()];
                            if l.fmi2GetReal(c, real_vrs.as_ptr(), real_vrs.len(), y.as_mut_ptr())
                                == OK
                                && let Some(bad) = y.iter().position(|v| !v.is_finite())
                            {
                                panic!(
                                    "case {case} call {k} (seed {seed}): vr {} = {} after an OK step",
                                    real_vrs[bad], y[bad]
                                );
                            }
                        }
                        s
                    }
                    11 => l.fmi2Terminate(c),
                    12 => {
                        t = 0.0;
                        l.fmi2Reset(c)
                    }
                    13 => l.fmi2SetTime(c, if rng.chance(800) { t } else { rng.real() }),
                    14 => l.fmi2SetContinuousStates(
                        c,
                        if null {
                            std::ptr::null()
                        } else {
                            vals.as_ptr()
                        },
                        n_x,
                    ),
                    15 => l.fmi2GetDerivatives(
                        c,
                        if null {
                            std::ptr::null_mut()
                        } else {
                            out.as_mut_ptr()
                        },
                        n_x,
                    ),
                    16 => l.fmi2EnterContinuousTimeMode(c),
                    17 => l.fmi2EnterEventMode(c),
                    18 => {
                        let mut ev = fmi_sys::fmi2::fmi2EventInfo::default();
                        l.fmi2NewDiscreteStates(
                            c,
                            if null { std::ptr::null_mut() } else { &mut ev },
                        )
                    }
                    19 => {
                        let (mut a, mut b) = (0, 0);
                        l.fmi2CompletedIntegratorStep(c, 1, &mut a, &mut b)
                    }
                    20 => {
                        let mut v = 0.0;
                        l.fmi2GetRealStatus(
                            c,
                            rng.below(5) as u32,
                            if null { std::ptr::null_mut() } else { &mut v },
                        )
                    }
                    21 => l.fmi2SetRealInputDerivatives(c, vp, n, orders.as_ptr(), vals.as_ptr()),
                    22 => l.fmi2GetRealOutputDerivatives(c, vp, n, orders.as_ptr(), wp),
                    23 => {
                        let k = rng.below(4);
                        l.fmi2GetDirectionalDerivative(
                            c,
                            vp,
                            n,
                            vrs[4..].as_ptr(),
                            k,
                            vals.as_ptr(),
                            wp,
                        )
                    }
                    24 => {
                        // FMU state: take one, maybe corrupt its bytes, restore it.
                        let mut st: fmi_sys::fmi2::fmi2FMUstate = std::ptr::null_mut();
                        let mut s = l.fmi2GetFMUstate(c, &mut st);
                        if s == OK {
                            let mut size = 0usize;
                            let _ = l.fmi2SerializedFMUstateSize(c, st, &mut size);
                            let mut buf = vec![0 as fmi_sys::fmi2::fmi2Byte; size];
                            let _ = l.fmi2SerializeFMUstate(c, st, buf.as_mut_ptr(), size);
                            if !buf.is_empty() && rng.chance(500) {
                                let at = rng.below(buf.len());
                                buf[at] = buf[at].wrapping_add((1 + rng.below(200)) as u8 as i8);
                            }
                            let cut = if rng.chance(200) {
                                rng.below(size + 1)
                            } else {
                                size
                            };
                            let mut back: fmi_sys::fmi2::fmi2FMUstate = std::ptr::null_mut();
                            if l.fmi2DeSerializeFMUstate(c, buf.as_ptr(), cut, &mut back) == OK {
                                s = l.fmi2SetFMUstate(c, back);
                                let _ = l.fmi2FreeFMUstate(c, &mut back);
                            }
                            let _ = l.fmi2FreeFMUstate(c, &mut st);
                        }
                        s
                    }
                    _ => l.fmi2GetContinuousStates(
                        c,
                        if null {
                            std::ptr::null_mut()
                        } else {
                            out.as_mut_ptr()
                        },
                        rng.below(n_x + 2),
                    ),
                }
            };
            assert!(
                status <= 4,
                "case {case} call {k} op {op} (seed {seed}): status {status} is not an fmi2Status"
            );
            if status >= fmi2_host::ERROR && rng.chance(300) {
                // SAFETY: valid handle; fmi2Reset is allowed after fmi2Error.
                unsafe { l.fmi2Reset(c) };
                t = 0.0;
                init(&inst);
            }
            counts.calls += 1;
        }
        counts.cases += 1;
        drop(inst);
    }
    counts
}

/// The number of random cases to run: `FMI2_RANDOM_CASES` from the environment (for long
/// runs), else `default` (the CI-sized run).
pub fn cases(default: usize) -> usize {
    std::env::var("FMI2_RANDOM_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}
