//! Dormand–Prince 5(4) (DOPRI5) with adaptive step size and no allocation per call.
//!
//! The tableau is the one of Dormand & Prince (1980), as in Hairer, Nørsett and Wanner,
//! *Solving ODEs I*, sect. II.5. The step size control is the PI controller of Hairer's
//! `dopri5` (beta = 0.04). [`Dopri5::integrate`] always ends exactly on the requested end
//! time: the last internal step is shortened to hit it, so a co-simulation that calls it
//! once per communication step never drifts.

/// Why an integration stopped early.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Failure {
    /// The right-hand side returned a non-finite value or refused the state.
    RhsFailed { t: f64 },
    /// The step size fell below what the floating-point resolution of `t` allows.
    StepTooSmall { t: f64, h: f64 },
    /// More internal steps than the configured limit within one call.
    TooManySteps { t: f64 },
}

impl Failure {
    /// The last time at which the state is known to be valid.
    pub fn last_good_time(&self) -> f64 {
        match *self {
            Failure::RhsFailed { t }
            | Failure::StepTooSmall { t, .. }
            | Failure::TooManySteps { t } => t,
        }
    }
}

/// A number as a message should show it: plain in [1e-4, 1e15), else in exponent form
/// (2.8679225698245374e283, not 283 digits); both round-trip exactly. The FMU layer's
/// messages use it too (`fmu_core::Num`).
#[derive(Debug, Clone, Copy)]
pub struct Num(pub f64);

impl core::fmt::Display for Num {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        let a = self.0.abs();
        if self.0 == 0.0 || !self.0.is_finite() || (1e-4..1e15).contains(&a) {
            write!(f, "{}", self.0)
        } else {
            write!(f, "{:e}", self.0)
        }
    }
}

impl core::fmt::Display for Failure {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match *self {
            Failure::RhsFailed { t } => {
                let t = Num(t);
                write!(f, "the model's right-hand side is not finite near t = {t}")
            }
            Failure::StepTooSmall { t, h } => {
                let t = Num(t);
                write!(
                    f,
                    "step size {h:e} at t = {t} is below the time resolution (stiff or diverging model)"
                )
            }
            Failure::TooManySteps { t } => write!(
                f,
                "more than the {MAX_STEPS_PER_CALL} internal steps one call may take, stopped at t = {}",
                Num(t)
            ),
        }
    }
}

/// Statistics of the work done, for benchmarks and work–precision studies.
#[derive(Debug, Default, Clone, Copy, PartialEq, Eq)]
pub struct Stats {
    pub accepted: u64,
    pub rejected: u64,
    pub rhs_evals: u64,
}

/// The most internal steps one call of [`Dopri5::integrate`] takes, however long the span
/// (well under a second of work on the FMUs here, about 1 us a step): beyond it the call
/// fails with [`Failure::TooManySteps`] at the time reached.
pub const MAX_STEPS_PER_CALL: u64 = 500_000;

/// See [`Dopri5::memory`].
#[derive(Debug, Default, Clone, Copy, PartialEq)]
pub struct Memory {
    pub h_next: f64,
    pub err_old: f64,
    pub stats: Stats,
}

const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const A71: f64 = 35.0 / 384.0;
const A73: f64 = 500.0 / 1113.0;
const A74: f64 = 125.0 / 192.0;
const A75: f64 = -2187.0 / 6784.0;
const A76: f64 = 11.0 / 84.0;
// Error coefficients: 5th-order weights minus the embedded 4th-order ones.
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;

/// A DOPRI5 integrator for a system of fixed dimension; all work arrays are allocated
/// once, in [`Dopri5::new`].
#[derive(Debug, Clone)]
pub struct Dopri5 {
    n: usize,
    /// The components integrated; the others are frozen (their derivative is zero).
    active: Vec<usize>,
    k: [Vec<f64>; 7],
    y1: Vec<f64>,
    ytmp: Vec<f64>,
    /// Relative tolerance.
    pub rtol: f64,
    /// Absolute tolerance.
    pub atol: f64,
    /// Maximum internal steps per unit of simulated time in a call of
    /// [`Dopri5::integrate`] (and at least this many per call), up to [`MAX_STEPS_PER_CALL`]:
    /// a long step gets the budget of the same span cut in short ones, and no call runs
    /// without bound.
    pub max_steps: u64,
    /// Step size proposed for the next step (0: estimate one).
    h_next: f64,
    control: StepController,
    pub stats: Stats,
}

/// The PI step-size controller of Hairer's `dopri5` (alpha = 0.2 - 0.75 beta,
/// beta = 0.04, safety 0.9, factors within [0.2, 10]), with what it remembers between steps.
#[derive(Debug, Clone, Copy, PartialEq)]
struct StepController {
    /// The scaled error of the last accepted step (at least 1e-4).
    err_old: f64,
    /// The last step was rejected: the next accepted one may not grow the step.
    after_reject: bool,
}

impl StepController {
    const fn new() -> Self {
        StepController {
            err_old: 1e-4,
            after_reject: false,
        }
    }

    /// The next step size after a step of size `hs` accepted with scaled error `err`.
    fn accept(&mut self, hs: f64, err: f64) -> f64 {
        let fac = (err.max(1e-10).powf(0.17) * self.err_old.powf(-0.04) / 0.9).clamp(0.1, 5.0);
        let h = if self.after_reject {
            (hs / fac).min(hs)
        } else {
            hs / fac
        };
        self.err_old = err.max(1e-4);
        self.after_reject = false;
        h
    }

    /// An accepted step that was shortened to land on the end time: keep the proposal `h`.
    fn accept_shortened(&mut self, h: f64) -> f64 {
        self.after_reject = false;
        h
    }

    /// The step size to retry with after a step of size `hs` was rejected with scaled error
    /// `err` (> 1, or not finite: then a tenth).
    fn reject(&mut self, hs: f64, err: f64) -> f64 {
        self.after_reject = true;
        let shrink = if err.is_finite() {
            (0.9 * err.powf(-0.2)).clamp(0.2, 1.0)
        } else {
            0.1
        };
        hs * shrink
    }
}

impl Dopri5 {
    /// A new integrator for `n` states with the given relative and absolute tolerance.
    pub fn new(n: usize, rtol: f64, atol: f64) -> Self {
        Dopri5 {
            n,
            active: (0..n).collect(),
            k: core::array::from_fn(|_| vec![0.0; n]),
            y1: vec![0.0; n],
            ytmp: vec![0.0; n],
            rtol,
            atol,
            max_steps: 1_000_000,
            h_next: 0.0,
            control: StepController::new(),
            stats: Stats::default(),
        }
    }

    /// Integrate only the components for which `active` is true; the others must have a
    /// zero derivative and keep their value. Cuts the arithmetic when a model of fixed
    /// dimension uses only part of its state (unused frequency slots, say).
    pub fn set_active(&mut self, active: &[bool]) {
        self.active = (0..self.n)
            .filter(|&i| active.get(i).copied().unwrap_or(true))
            .collect();
    }

    /// The number of integrated components.
    pub fn n_active(&self) -> usize {
        self.active.len()
    }

    /// What the integrator carries from one call to the next (the proposed step size, the
    /// step-size controller's last error, the statistics), for snapshots of a simulation.
    pub fn memory(&self) -> Memory {
        Memory {
            h_next: self.h_next,
            err_old: self.control.err_old,
            stats: self.stats,
        }
    }

    /// Restore what [`Dopri5::memory`] returned: the next call then continues exactly as
    /// the original would have (the stage buffers carry nothing between calls).
    pub fn set_memory(&mut self, m: Memory) {
        self.h_next = m.h_next;
        self.control = StepController {
            err_old: m.err_old,
            after_reject: false,
        };
        self.stats = m.stats;
    }

    /// Forget the step-size history (after a discontinuity or a reset).
    pub fn restart(&mut self) {
        self.h_next = 0.0;
        self.control = StepController::new();
    }

    /// Integrate `y' = f(t, y)` from `t0` to exactly `t1 > t0`, updating `y` in place.
    ///
    /// `f(t, y, dy)` writes the derivative and returns false when it cannot be evaluated.
    /// On failure `y` holds the state at [`Failure::last_good_time`].
    pub fn integrate<F>(&mut self, mut f: F, t0: f64, t1: f64, y: &mut [f64]) -> Result<(), Failure>
    where
        F: FnMut(f64, &[f64], &mut [f64]) -> bool,
    {
        self.integrate_staged(|t, y: &mut [f64], dy| f(t, y, dy), t0, t1, y)
    }

    /// [`Dopri5::integrate`] with a right-hand side that may rewrite the frozen components
    /// of the stage state it is handed (never integrated, see [`Dopri5::set_active`]) before
    /// it reads them: states whose value at the stage's time the caller knows in closed
    /// form, set in place instead of in a copy. It must leave the integrated components
    /// as they are. The stages after the first are the integrator's own arrays: the frozen
    /// components of `y` are left as `f` wrote them at `t0`, for the caller to set.
    #[inline(never)]
    #[cfg_attr(target_os = "linux", unsafe(link_section = ".text.hot"))]
    pub fn integrate_staged<F>(
        &mut self,
        mut f: F,
        t0: f64,
        t1: f64,
        y: &mut [f64],
    ) -> Result<(), Failure>
    where
        F: FnMut(f64, &mut [f64], &mut [f64]) -> bool,
    {
        let n = self.n.min(y.len());
        let mut t = t0;
        if t1 <= t0 || n == 0 {
            return Ok(());
        }
        let idx = &self.active[..];
        // The error norm is over all n components (the frozen ones add exactly 0), so that
        // skipping them gives bitwise the same steps as integrating them.
        let n_norm = n as f64;
        // Slices of one length n, taken once: the stage loops then check an index once for
        // all arrays and need not reload each array's address from `self` at every
        // component (a store to a stage could, for the compiler, alias a Vec's header).
        let y = &mut y[..n];
        let [k1, k2, k3, k4, k5, k6, k7] = &mut self.k;
        let (mut k1, k2, k3, k4, k5, k6, mut k7) = (
            &mut k1[..n],
            &mut k2[..n],
            &mut k3[..n],
            &mut k4[..n],
            &mut k5[..n],
            &mut k6[..n],
            &mut k7[..n],
        );
        let (y1, yt) = (&mut self.y1[..n], &mut self.ytmp[..n]);
        // The stage loops write only the active components; the frozen ones must still
        // carry y's values into every stage, or the right-hand side reads stale numbers.
        if idx.len() < n {
            yt.copy_from_slice(y);
            y1.copy_from_slice(y);
        }
        // Inputs may have changed since the last call: the first stage is always fresh.
        if !eval(&mut f, t, y, k1, &mut self.stats) || idx.iter().any(|&i| !k1[i].is_finite()) {
            return Err(Failure::RhsFailed { t });
        }
        let span = t1 - t0;
        let mut h = if self.h_next > 0.0 {
            self.h_next
        } else {
            initial_step(
                &mut f,
                t,
                y,
                k1,
                k2,
                yt,
                self.rtol,
                self.atol,
                span,
                &mut self.stats,
            )
        };
        let mut steps = 0u64;
        let budget =
            (self.max_steps as f64 * span.abs().max(1.0)).min(MAX_STEPS_PER_CALL as f64) as u64;
        loop {
            let remaining = t1 - t;
            // Land exactly on t1: stretch or shorten the last step (by at most 1%).
            let last = h >= remaining * 0.99;
            let hs = if last { remaining } else { h };
            if hs <= f64::EPSILON * t.abs().max(1.0) && !last {
                return Err(Failure::StepTooSmall { t, h: hs });
            }
            steps += 1;
            if steps > budget {
                return Err(Failure::TooManySteps { t });
            }
            for &i in idx {
                yt[i] = y[i] + hs * A21 * k1[i];
            }
            let ok2 = eval(&mut f, t + C2 * hs, yt, k2, &mut self.stats);
            for &i in idx {
                yt[i] = y[i] + hs * (A31 * k1[i] + A32 * k2[i]);
            }
            let ok3 = ok2 && eval(&mut f, t + C3 * hs, yt, k3, &mut self.stats);
            for &i in idx {
                yt[i] = y[i] + hs * (A41 * k1[i] + A42 * k2[i] + A43 * k3[i]);
            }
            let ok4 = ok3 && eval(&mut f, t + C4 * hs, yt, k4, &mut self.stats);
            for &i in idx {
                yt[i] = y[i] + hs * (A51 * k1[i] + A52 * k2[i] + A53 * k3[i] + A54 * k4[i]);
            }
            let ok5 = ok4 && eval(&mut f, t + C5 * hs, yt, k5, &mut self.stats);
            for &i in idx {
                yt[i] = y[i]
                    + hs * (A61 * k1[i] + A62 * k2[i] + A63 * k3[i] + A64 * k4[i] + A65 * k5[i]);
            }
            let t_new = if last { t1 } else { t + hs };
            let ok6 = ok5 && eval(&mut f, t_new, yt, k6, &mut self.stats);
            for &i in idx {
                y1[i] = y[i]
                    + hs * (A71 * k1[i] + A73 * k3[i] + A74 * k4[i] + A75 * k5[i] + A76 * k6[i]);
            }
            let ok7 = ok6 && eval(&mut f, t_new, y1, k7, &mut self.stats);
            let err = if ok7 {
                let mut acc = 0.0;
                let mut finite = true;
                let (atol, rtol) = (self.atol, self.rtol);
                for &i in idx {
                    finite &= y1[i].is_finite();
                    let e = hs
                        * (E1 * k1[i]
                            + E3 * k3[i]
                            + E4 * k4[i]
                            + E5 * k5[i]
                            + E6 * k6[i]
                            + E7 * k7[i]);
                    let sc = atol + rtol * y[i].abs().max(y1[i].abs());
                    acc += (e / sc) * (e / sc);
                }
                let err = (acc / n_norm).sqrt();
                // An overflowing solution is never accepted, whatever the estimate says.
                if !finite { f64::INFINITY } else { err }
            } else {
                f64::INFINITY
            };
            if err <= 1.0 {
                self.stats.accepted += 1;
                for &i in idx {
                    y[i] = y1[i];
                }
                core::mem::swap(&mut k1, &mut k7);
                t = t_new;
                // A last step shortened to land on t1 says nothing about the step size the
                // solution allows: keep the proposal.
                h = if last && hs < h {
                    self.control.accept_shortened(h)
                } else {
                    self.control.accept(hs, err)
                };
                if last {
                    self.h_next = h;
                    return Ok(());
                }
            } else {
                self.stats.rejected += 1;
                h = self.control.reject(hs, err);
                if !err.is_finite() && hs < 1e-12 * span.max(t.abs()) {
                    return Err(Failure::RhsFailed { t });
                }
            }
        }
    }
}

/// Never inlined: the right-hand side is then compiled once per integrator, not into each
/// of the seven stages (a model's equations seven times over would overflow the
/// instruction cache of a loop that steps two FMUs).
#[inline(never)]
#[cfg_attr(target_os = "linux", unsafe(link_section = ".text.hot"))]
fn eval<F>(f: &mut F, t: f64, y: &mut [f64], dy: &mut [f64], stats: &mut Stats) -> bool
where
    F: FnMut(f64, &mut [f64], &mut [f64]) -> bool,
{
    stats.rhs_evals += 1;
    // Non-finite stage values need no check here: they make the error estimate non-finite,
    // which rejects the step (see `integrate`).
    f(t, y, dy)
}

/// Hairer's starting step size guess (Solving ODEs I, sect. II.4). Out of line: only the
/// first step of an integration (or one after a restart) needs it.
#[allow(clippy::too_many_arguments)]
#[cold]
#[inline(never)]
fn initial_step<F>(
    f: &mut F,
    t: f64,
    y: &[f64],
    f0: &[f64],
    f1: &mut [f64],
    y1: &mut [f64],
    rtol: f64,
    atol: f64,
    span: f64,
    stats: &mut Stats,
) -> f64
where
    F: FnMut(f64, &mut [f64], &mut [f64]) -> bool,
{
    let n = y.len() as f64;
    let sc = |yi: f64| atol + rtol * yi.abs();
    let d0 = (y.iter().map(|&v| (v / sc(v)).powi(2)).sum::<f64>() / n).sqrt();
    let d1 = (y
        .iter()
        .zip(f0)
        .map(|(&v, &d)| (d / sc(v)).powi(2))
        .sum::<f64>()
        / n)
        .sqrt();
    let h0 = if d0 < 1e-5 || d1 < 1e-5 {
        1e-6
    } else {
        0.01 * d0 / d1
    };
    let h0 = h0.min(span);
    for i in 0..y.len() {
        y1[i] = y[i] + h0 * f0[i];
    }
    if !eval(f, t + h0, y1, f1, stats) {
        return h0 * 1e-3;
    }
    let d2 = (y
        .iter()
        .zip(f1.iter().zip(f0))
        .map(|(&v, (&a, &b))| ((a - b) / sc(v)).powi(2))
        .sum::<f64>()
        / n)
        .sqrt()
        / h0;
    let h1 = if d1.max(d2) <= 1e-15 {
        (h0 * 1e-3).max(1e-6)
    } else {
        (0.01 / d1.max(d2)).powf(0.2)
    };
    (100.0 * h0).min(h1).min(span.max(h0))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn oscillator(_t: f64, y: &[f64], dy: &mut [f64]) -> bool {
        dy[0] = y[1];
        dy[1] = -y[0];
        true
    }

    #[test]
    fn harmonic_oscillator_matches_closed_form() {
        let mut s = Dopri5::new(2, 1e-10, 1e-12);
        let mut y = [0.0, 1.0];
        s.integrate(oscillator, 0.0, 100.0, &mut y).unwrap();
        assert!(
            (y[0] - 100f64.sin()).abs() < 1e-8,
            "{}",
            y[0] - 100f64.sin()
        );
        assert!((y[1] - 100f64.cos()).abs() < 1e-8);
    }

    #[test]
    fn many_small_calls_land_exactly_without_drift() {
        let mut s = Dopri5::new(2, 1e-8, 1e-10);
        let mut y = [0.0, 1.0];
        let h = 1e-3;
        let mut t = 0.0;
        for k in 1..=100_000u32 {
            let t1 = f64::from(k) * h;
            s.integrate(oscillator, t, t1, &mut y).unwrap();
            t = t1;
        }
        assert_eq!(t, 100.0);
        assert!((y[0] - 100f64.sin()).abs() < 1e-6);
    }

    #[test]
    fn blow_up_is_reported_with_last_good_time() {
        // y' = y^2, y(0) = 1 blows up at t = 1.
        let mut s = Dopri5::new(1, 1e-8, 1e-8);
        let mut y = [1.0];
        let r = s.integrate(
            |_, y, dy| {
                dy[0] = y[0] * y[0];
                true
            },
            0.0,
            2.0,
            &mut y,
        );
        let fail = r.unwrap_err();
        let t = fail.last_good_time();
        assert!((t - 1.0).abs() < 1e-3, "{fail:?}");
        // The state is left at the last accepted point: finite, and huge as the solution is.
        assert!(y[0].is_finite() && y[0] > 1e6, "y {} t {}", y[0], t);
    }

    #[test]
    fn fifth_order_convergence_on_fixed_grid() {
        // One step per call under a tolerance no step can miss: a fixed grid of n steps
        // (the first call also climbs from the cautious initial step; it is integrated
        // with the reference's accuracy, so only the grid's error counts).
        // Halving the step must divide the global error by about 2^5 (order 5; a 4th-order
        // method would give 16, a 6th-order one 64).
        let run = |n: u32| {
            let h = 10.0 / f64::from(n);
            let mut y = [0.0, 1.0];
            let mut warm = Dopri5::new(2, 1e-13, 1e-13);
            warm.integrate(oscillator, 0.0, h, &mut y).unwrap();
            let mut s = Dopri5::new(2, 1e6, 1e6);
            s.integrate(oscillator, h, 2.0 * h, &mut y).unwrap();
            let before = s.stats.accepted;
            for k in 2..n {
                let t = f64::from(k) * h;
                s.integrate(oscillator, t, t + h, &mut y).unwrap();
            }
            let steps = (s.stats.accepted - before, s.stats.rejected);
            assert_eq!(steps, (u64::from(n - 2), 0), "not one step per call");
            (y[0] - 10f64.sin()).hypot(y[1] - 10f64.cos())
        };
        let (e1, e2) = (run(40), run(80));
        let order = (e1 / e2).log2();
        assert!(
            (4.7..5.3).contains(&order),
            "errors {e1:e} {e2:e}: order {order}"
        );
    }
}

#[cfg(test)]
mod active_tests {
    use super::*;

    #[test]
    fn a_staged_right_hand_side_sets_a_frozen_component_at_each_stage_time() {
        // x' = c with the frozen c set to cos t in every stage: x(t) = sin t, to the
        // tolerance, as if c were the exact input; y's c is left as the stage at t0 wrote it.
        let mut s = Dopri5::new(2, 1e-10, 1e-12);
        s.set_active(&[true, false]);
        let mut y = [0.0, 123.0];
        let f = |t: f64, y: &mut [f64], dy: &mut [f64]| {
            y[1] = t.cos();
            dy[0] = y[1];
            dy[1] = 0.0;
            true
        };
        s.integrate_staged(f, 0.0, 2.0, &mut y).unwrap();
        assert!((y[0] - 2f64.sin()).abs() < 1e-9, "{}", y[0]);
        assert_eq!(y[1], 1.0);
    }

    #[test]
    fn a_frozen_nonzero_component_acts_at_its_full_value_in_every_stage() {
        // x' = c with c = 0.05 frozen: x(t) = 0.05 t exactly, with the first steps'
        // proposal growing freely (the error estimate of a linear solution is 0).
        let f = |_t: f64, y: &[f64], dy: &mut [f64]| {
            dy[0] = y[1];
            dy[1] = 0.0;
            true
        };
        let mut full = Dopri5::new(2, 1e-10, 1e-10);
        let mut part = Dopri5::new(2, 1e-10, 1e-10);
        part.set_active(&[true, false]);
        let (mut a, mut b) = ([0.0, 0.05], [0.0, 0.05]);
        full.integrate(f, 0.0, 20.0, &mut a).unwrap();
        part.integrate(f, 0.0, 20.0, &mut b).unwrap();
        assert!((b[0] - 1.0).abs() < 1e-12, "x(20) = {}", b[0]);
        assert_eq!(a[0], b[0]);
        assert_eq!(b[1], 0.05);
        assert!(part.stats.accepted < 30, "{:?}", part.stats);
        assert_eq!(part.stats.rejected, 0, "{:?}", part.stats);
    }

    #[test]
    fn skipping_frozen_components_never_changes_a_result() {
        // An oscillator driven by a frozen bias c = 1: bitwise the same as integrating all.
        let f = |_t: f64, y: &[f64], dy: &mut [f64]| {
            dy[0] = y[1];
            dy[1] = -y[0] + y[2];
            dy[2] = 0.0;
            true
        };
        let mut full = Dopri5::new(3, 1e-10, 1e-10);
        let mut part = Dopri5::new(3, 1e-10, 1e-10);
        part.set_active(&[true, true, false]);
        let (mut a, mut b) = ([0.0, 0.0, 1.0], [0.0, 0.0, 1.0]);
        for k in 0..100 {
            let (t0, t1) = (f64::from(k) * 0.1, f64::from(k + 1) * 0.1);
            full.integrate(f, t0, t1, &mut a).unwrap();
            part.integrate(f, t0, t1, &mut b).unwrap();
        }
        assert_eq!(a, b);
        assert_eq!(full.stats.accepted, part.stats.accepted);
        // x = 1 - cos t
        assert!((b[0] - (1.0 - 10f64.cos())).abs() < 1e-9, "{b:?}");
    }

    #[test]
    fn frozen_components_keep_their_value_and_the_rest_is_unchanged() {
        // Component 2 is a frozen slot (zero derivative): it keeps its value, and the
        // others follow the same solution as when everything is integrated.
        let f = |_t: f64, y: &[f64], dy: &mut [f64]| {
            dy[0] = y[1];
            dy[1] = -y[0];
            dy[2] = 0.0;
            true
        };
        let mut full = Dopri5::new(3, 1e-9, 1e-9);
        let mut part = Dopri5::new(3, 1e-9, 1e-9);
        part.set_active(&[true, true, false]);
        assert_eq!(part.n_active(), 2);
        let (mut a, mut b) = ([0.0, 1.0, 7.0], [0.0, 1.0, 7.0]);
        full.integrate(f, 0.0, 10.0, &mut a).unwrap();
        part.integrate(f, 0.0, 10.0, &mut b).unwrap();
        assert_eq!(b[2], 7.0);
        assert!(
            (a[0] - b[0]).abs() < 1e-8 && (b[0] - 10f64.sin()).abs() < 1e-7,
            "{a:?} {b:?}"
        );
    }
}
