//! What a rig adds to the controller of Theorem 5: a sample period, a torque limit with
//! anti-windup, noisy and quantized sensors (RTAC-NOTES.md: "a torque limit is a limit on
//! v (or N), not on u"). The defaults add nothing: the paper's continuous controller,
//! bitwise.

use super::{Applied, Controller};
use crate::ParamError;
use rand_chacha::ChaCha8Rng;
use rand_chacha::rand_core::SeedableRng;
use rand_distr::{Distribution, StandardNormal};

/// The shortest sample period: instants closer than 1e-9 of the time are the same one, so
/// a shorter period merges samples over a long run, and each sample costs work.
pub const MIN_SAMPLE_PERIOD: f64 = 1e-6;
/// The finest sensor noise or quantization step: a step below it divides a reading into
/// more levels than a double holds (1e-320 made the quantized reading infinite).
pub const MIN_SENSOR_SETTING: f64 = 1e-12;
/// The largest sample period, noise sigma or quantization step (in the setting's unit):
/// beyond it no rig of this plant exists (sigma = 1e300 gave a torque of 1.7e299 N.m).
pub const MAX_SENSOR_SETTING: f64 = 1e3;

/// The rig's settings, in the controller's own units (the FMU's time, the dimensionless
/// torque v of RTAC-NOTES.md, the sensors' units).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Rig {
    /// 0: continuous (the paper's); > 0: the controller samples its inputs, computes its
    /// output and holds it for this long.
    pub sample_period: f64,
    /// |v| <= v_max on the dimensionless torque v the output stands for; None: no limit.
    pub v_max: Option<f64>,
    /// The same limit as the user set it, in the FMU's unit (u_max on v, or N_max [N.m]):
    /// what the reported torque is clipped to ([`Rig::clip_reported`]).
    pub limit: Option<f64>,
    /// With a limit: the observers see the applied control and the internal model
    /// tracks the limit by back-calculation (see [`super::Applied`]); without: plain clipping.
    pub anti_windup: bool,
    /// Per sensor (the four measured states): the standard deviation of additive
    /// Gaussian noise and the quantization step (0: none), applied at each sample.
    pub noise_sigma: [f64; 4],
    pub quantization: [f64; 4],
    pub noise_seed: u64,
}

/// The names the FMU gives the rig's parameters, for the messages.
pub struct RigNames {
    pub limit: &'static str,
    /// The limit in the FMU's unit per unit of v.
    pub limit_per_v: f64,
    pub sensors: [&'static str; 4],
}

impl Rig {
    /// Every setting finite and in range; noise and quantization act at samples only.
    pub fn validate(&self, names: &RigNames) -> Result<(), ParamError> {
        let period = self.sample_period;
        if !(period == 0.0 || (MIN_SAMPLE_PERIOD..=MAX_SENSOR_SETTING).contains(&period)) {
            return Err(ParamError::new(
                "sample_period",
                period,
                format!(
                    "0 (continuous) or a period in [{MIN_SAMPLE_PERIOD:e}, {MAX_SENSOR_SETTING:e}]: \
                     shorter ones cannot be told apart over a simulation (instants within 1e-9 \
                     of t are the same) and would take unbounded work"
                ),
            ));
        }
        if let Some(v) = self.v_max
            && !(v > 0.0 && v.is_finite())
        {
            return Err(ParamError::new(
                names.limit,
                v * names.limit_per_v,
                "0 (no limit) or a finite limit > 0",
            ));
        }
        for (i, (s, q)) in self.noise_sigma.iter().zip(&self.quantization).enumerate() {
            for (what, v) in [("noise_sigma", s), ("quantization", q)] {
                if !(*v == 0.0 || (MIN_SENSOR_SETTING..=MAX_SENSOR_SETTING).contains(v)) {
                    return Err(ParamError::new(
                        format!("{what}[{}]", i + 1),
                        v,
                        format!(
                            "0 or a value in [{MIN_SENSOR_SETTING:e}, {MAX_SENSOR_SETTING:e}] for \
                             sensor {}: outside, no sensor of this plant reads it, and the \
                             measurement would not be a finite number",
                            names.sensors[i]
                        ),
                    ));
                }
                if *v > 0.0 && self.sample_period == 0.0 {
                    return Err(ParamError::new(
                        format!("{what}[{}]", i + 1),
                        v,
                        "0 while sample_period = 0: the sensors are read at the samples, so \
                         noise and quantization need sample_period > 0",
                    ));
                }
            }
        }
        Ok(())
    }

    /// A reported torque (v, or N, in the limit's unit) within the limit the user set,
    /// exactly: the torque is computed from the limited u, and the maps u -> v -> N round,
    /// so it may land an ulp or two beyond the limit (v = 0.020000000000000004 for
    /// u_max = 0.02). Within the limit it is returned unchanged.
    #[inline]
    pub fn clip_reported<T: crate::Scalar>(&self, torque: T) -> T {
        match self.limit {
            Some(l) if torque.re().abs() > l => T::from(l.copysign(torque.re())),
            _ => torque,
        }
    }

    /// Whether the sensors add anything.
    pub fn has_sensors(&self) -> bool {
        self.noise_sigma
            .iter()
            .chain(&self.quantization)
            .any(|v| *v > 0.0)
    }

    /// The measurement read at sample `k`: each sensor's value plus sigma_i times a
    /// standard normal draw, then rounded to a multiple of its quantization step. The
    /// draws of sample k are a function of (noise_seed, k) alone (ChaCha8 seeded with
    /// noise_seed, stream k): the same in every process, after any rollback, whatever
    /// samples were taken before.
    pub fn measure(&self, k: u64, x: &mut [f64; 4]) {
        if !self.has_sensors() {
            return;
        }
        let mut rng = ChaCha8Rng::seed_from_u64(self.noise_seed);
        rng.set_stream(k);
        for ((xi, s), q) in x.iter_mut().zip(&self.noise_sigma).zip(&self.quantization) {
            let n: f64 = StandardNormal.sample(&mut rng);
            if *s > 0.0 {
                *xi += s * n;
            }
            if *q > 0.0 {
                *xi = q * (*xi / q).round();
            }
        }
    }
}

/// Where a sample keeps its values in a sampled controller's discrete state: the sampled
/// measurement x (the paper's state) and reference r, and what the sample feeds the
/// controller's dynamics until the next ([`Applied`]).
const D_X: usize = 0;
const D_R: usize = 4;
const D_U: usize = 5;
const D_U_OBSERVED: usize = 6;
const D_VS_OBSERVED: usize = 7;
const D_BACK: usize = 8;
/// The length of a sampled controller's discrete state.
pub const HELD_LEN: usize = 9;

impl Controller {
    /// The sample period T_s, or None for the paper's continuous controller.
    pub fn sample_period(&self) -> Option<f64> {
        let t = self.rig.sample_period;
        (t > 0.0).then_some(t)
    }

    /// The length of the discrete state: [`HELD_LEN`] when sampled, else 0.
    pub fn discrete_len(&self) -> usize {
        if self.sample_period().is_some() {
            HELD_LEN
        } else {
            0
        }
    }

    /// Take a sample: the control law at the controller's state z with the sampled
    /// measurement x and reference r, held in `d` (length [`HELD_LEN`]).
    pub fn hold(&self, z: &[f64], x: &[f64; 4], r: f64, d: &mut [f64]) {
        let a = self.signals(z, x, r).applied;
        let vals = [
            x[0],
            x[1],
            x[2],
            x[3],
            r,
            a.u,
            a.u_observed,
            a.v_s_observed,
            a.back_calculation,
        ];
        for (di, v) in d.iter_mut().zip(vals) {
            *di = v;
        }
    }
}

/// The sample held in `d` by [`Controller::hold`]: (x, r, what the dynamics are fed), or
/// None when `d` holds none (a continuous controller).
pub fn held(d: &[f64]) -> Option<([f64; 4], f64, Applied)> {
    let d: &[f64; HELD_LEN] = d.try_into().ok()?;
    let x = [d[D_X], d[D_X + 1], d[D_X + 2], d[D_X + 3]];
    let a = Applied {
        u: d[D_U],
        u_observed: d[D_U_OBSERVED],
        v_s_observed: d[D_VS_OBSERVED],
        back_calculation: d[D_BACK],
    };
    Some((x, d[D_R], a))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::closed_loop::ClosedLoop;
    use crate::controller::ControllerParams;
    use crate::plant::{Plant, PlantParams};
    use crate::rtac::v_of_u;

    const NAMES: RigNames = RigNames {
        limit: "u_max",
        limit_per_v: 1.0,
        sensors: ["x1", "x2", "x3", "x4"],
    };

    fn ctrl(rig: Rig) -> Controller {
        let (c, _) = Controller::new(ControllerParams::default(), 0.5).unwrap();
        c.with_rig(rig, &NAMES).unwrap()
    }

    /// The paper's case 1 in one ODE, continuous, with this rig: the peak |v| over the run.
    fn run(rig: Rig, t_end: f64) -> (ClosedLoop, f64) {
        let mut lp = ClosedLoop::new(
            Plant::new(PlantParams::default()).unwrap(),
            ctrl(rig),
            0.5,
            1e-10,
        );
        let mut peak = 0.0f64;
        let mut ds = vec![0.0; crate::closed_loop::N_STATES];
        for k in 1..=(t_end / 0.01) as usize {
            lp.advance(k as f64 * 0.01).unwrap();
            let s = ClosedLoop::rhs(&lp.plant, &lp.ctrl, 0.5, &lp.state.clone(), &mut ds);
            peak = fmi2_testkit::compare::max_nan(peak, v_of_u(0.2, &lp.x(), s.applied.u).abs());
        }
        (lp, peak)
    }

    #[test]
    fn the_noise_of_a_sample_is_a_function_of_the_seed_and_the_sample_alone() {
        let rig = Rig {
            sample_period: 0.1,
            noise_sigma: [0.01, 0.0, 0.02, 0.0],
            quantization: [0.0, 0.0, 0.0, 0.005],
            noise_seed: 42,
            ..Rig::default()
        };
        let at = |rig: &Rig, k| {
            let mut x = [0.1, 0.2, 0.3, 0.4];
            rig.measure(k, &mut x);
            x
        };
        assert_eq!(at(&rig, 7), at(&rig, 7));
        assert_ne!(at(&rig, 7), at(&rig, 8));
        let other = Rig {
            noise_seed: 43,
            ..rig.clone()
        };
        assert_ne!(at(&rig, 7), at(&other, 7));
        // Sensors without noise read the value (quantized where asked).
        let x = at(&rig, 3);
        assert_eq!(x[1], 0.2);
        assert_eq!(x[3], 0.4);
        // The draws are standard normal: over 4000 samples, mean ~0 and deviation ~sigma.
        let d: Vec<f64> = (0..4000).map(|k| at(&rig, k)[0] - 0.1).collect();
        let mean = d.iter().sum::<f64>() / d.len() as f64;
        let sd = (d.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / d.len() as f64).sqrt();
        assert!(
            mean.abs() < 0.01 * 0.05 && (sd / 0.01 - 1.0).abs() < 0.05,
            "{mean} {sd}"
        );
        // Quantization: a multiple of the step.
        let mut q = [0.0, 0.0, 0.0, 0.4123];
        rig.measure(1, &mut q);
        assert!((q[3] / 0.005 - (q[3] / 0.005).round()).abs() < 1e-9);
    }

    #[test]
    fn a_limit_above_the_peak_is_no_limit_and_one_below_holds() {
        let (free, peak) = run(Rig::default(), 20.0);
        let (capped, _) = run(
            Rig {
                v_max: Some(1.5 * peak),
                ..Rig::default()
            },
            20.0,
        );
        assert_eq!(
            free.state, capped.state,
            "a limit that never acts changed the loop"
        );
        for aw in [true, false] {
            let (tight, p) = run(
                Rig {
                    v_max: Some(0.5 * peak),
                    anti_windup: aw,
                    ..Rig::default()
                },
                20.0,
            );
            assert!(p <= 0.5 * peak * (1.0 + 1e-12), "{p} > {}", 0.5 * peak);
            assert_ne!(tight.state, free.state);
        }
        eprintln!("case 1: unsaturated peak |v| = {peak:.6} over t in [0, 20]");
    }

    /// The settling time of case 1 (continuous) with this rig: the first t on the 0.01 grid
    /// after which |y - r| < 1e-2 holds up to t_end, if it holds for the last 10 % of the
    /// run (the sweep's rule); the peak |v| beside it.
    fn settling(rig: Rig, t_end: f64) -> (Option<f64>, f64) {
        let mut lp = ClosedLoop::new(
            Plant::new(PlantParams::default()).unwrap(),
            ctrl(rig),
            0.5,
            1e-10,
        );
        let (mut last_bad, mut peak) = (0.0, 0.0f64);
        let mut ds = vec![0.0; crate::closed_loop::N_STATES];
        let n = (t_end / 0.01).round() as usize;
        for k in 1..=n {
            let t = k as f64 * 0.01;
            lp.advance(t).unwrap();
            let s = ClosedLoop::rhs(&lp.plant, &lp.ctrl, 0.5, &lp.state.clone(), &mut ds);
            let v = v_of_u(0.2, &lp.x(), s.applied.u).abs();
            peak = if v.is_nan() { f64::NAN } else { peak.max(v) };
            let err = (lp.x()[2] - 0.5).abs();
            if !(err < 1e-2) {
                last_bad = t;
            }
        }
        ((last_bad < 0.9 * t_end).then_some(last_bad + 0.01), peak)
    }

    /// The rig map's claim (README): at u_max = 0.05, a fifth of the unsaturated peak,
    /// anti-windup settles (16.3 to 21.4 on the map) and plain clipping does not within 300.
    #[test]
    fn under_a_tight_limit_anti_windup_settles_and_plain_clipping_does_not() {
        let limited = |aw| Rig {
            v_max: Some(0.05),
            anti_windup: aw,
            ..Rig::default()
        };
        let (aw, peak_aw) = settling(limited(true), 300.0);
        let (plain, peak_plain) = settling(limited(false), 300.0);
        eprintln!("u_max = 0.05: anti-windup settles at {aw:?}, plain clipping {plain:?}");
        let t = aw.unwrap();
        // Measured 16.49; without the back-calculation term the internal model winds up
        // and settling moves to 27.7.
        assert!((16.0..17.0).contains(&t), "anti-windup settles at {t}");
        assert_eq!(plain, None, "plain clipping settled at {plain:?}");
        // The FMU clips what it reports exactly (Rig::clip_reported); here v is recomputed
        // from the limited u, an ulp or so off.
        for p in [peak_aw, peak_plain] {
            assert!(p <= 0.05 * (1.0 + 1e-12), "{p}");
        }
    }

    #[test]
    fn anti_windup_feeds_the_observers_the_applied_control() {
        let c = ctrl(Rig {
            v_max: Some(0.01),
            anti_windup: true,
            ..Rig::default()
        });
        let x = [0.1, 0.0, 0.2, 0.0];
        let a = c.applied_of(&x, crate::trig::sin_cos(x[2]), 1.0, 0.3);
        assert!((v_of_u(0.2, &x, a.u) - 0.01f64).abs() < 1e-15);
        assert_eq!(a.u_observed, a.u);
        assert_eq!(a.v_s_observed, 0.3 + (a.u - 1.0));
        assert_eq!(a.back_calculation, a.u - 1.0);
        let plain = ctrl(Rig {
            v_max: Some(0.01),
            anti_windup: false,
            ..Rig::default()
        })
        .applied_of(&x, crate::trig::sin_cos(x[2]), 1.0, 0.3);
        assert_eq!(
            (plain.u, plain.u_observed, plain.v_s_observed),
            (a.u, 1.0, 0.3)
        );
        assert_eq!(plain.back_calculation, 0.0);
    }

    #[test]
    fn settings_out_of_range_name_the_culprit() {
        let bad = [
            (
                Rig {
                    sample_period: -1.0,
                    ..Rig::default()
                },
                "sample_period",
            ),
            (
                Rig {
                    v_max: Some(f64::NAN),
                    ..Rig::default()
                },
                "u_max",
            ),
            (
                Rig {
                    noise_sigma: [0.0, 0.1, 0.0, 0.0],
                    ..Rig::default()
                },
                "noise_sigma[2]",
            ),
        ];
        for (rig, name) in bad {
            let e = rig.validate(&NAMES).unwrap_err();
            assert_eq!(e.name, name);
        }
    }

    #[test]
    fn a_limit_is_refused_unless_finite_and_positive_and_named_in_the_fmus_unit() {
        // The FMU's limit is 2.5 units of v (rtac_ctrl: N.m per unit of v): the message
        // gives the value as the user set it.
        let names = RigNames {
            limit: "N_max",
            limit_per_v: 2.5,
            ..NAMES
        };
        for v in [0.0, -0.1, f64::INFINITY, f64::NEG_INFINITY, f64::NAN] {
            let rig = Rig {
                v_max: Some(v),
                ..Rig::default()
            };
            let e = rig.validate(&names).unwrap_err();
            assert_eq!(e.name, "N_max", "v_max {v}");
            assert_eq!(e.value, format!("{}", v * 2.5), "v_max {v}");
        }
        let ok = Rig {
            v_max: Some(0.4),
            ..Rig::default()
        };
        assert!(ok.validate(&names).is_ok());
    }

    #[test]
    fn a_reported_torque_within_the_limit_is_unchanged_and_one_beyond_is_the_limit() {
        let c = ctrl(Rig {
            v_max: Some(0.02),
            limit: Some(0.02),
            ..Rig::default()
        });
        for (t, want) in [
            (0.0125, 0.0125),
            (-0.019, -0.019),
            (0.02, 0.02),
            (0.03, 0.02),
            (-0.5, -0.02),
        ] {
            assert_eq!(c.rig.clip_reported(t), want, "torque {t}");
        }
        let free = ctrl(Rig::default());
        assert_eq!(free.rig.clip_reported(7.5), 7.5);
    }

    #[test]
    fn a_held_sample_gives_back_what_was_held() {
        let c = ctrl(Rig {
            sample_period: 0.05,
            v_max: Some(0.1),
            ..Rig::default()
        });
        assert_eq!(c.discrete_len(), HELD_LEN);
        let z: Vec<f64> = (0..crate::controller::N_STATES)
            .map(|i| 0.01 * i as f64 - 0.05)
            .collect();
        let (x, r) = ([0.3, -0.2, 0.45, 0.1], 0.4);
        let mut d = vec![f64::NAN; HELD_LEN];
        c.hold(&z, &x, r, &mut d);
        let Some((hx, hr, ha)) = held(&d) else {
            panic!("no sample held in {d:?}");
        };
        assert_eq!((hx, hr), (x, r));
        assert_eq!(ha, c.signals(&z, &x, r).applied);
        assert!(held(&d[..HELD_LEN - 1]).is_none());
        assert_eq!(ctrl(Rig::default()).discrete_len(), 0);
    }
}
