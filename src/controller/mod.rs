//! The tracking controller of Theorem 5, eq. (RTACmodelcontroller), assembled from its
//! four parts, each in its own module named after the paper's part.
//!
//! Controller state z (fixed size, unused frequency slots frozen at 0):
//! `[w_hat (2*MAX_FREQ), x4_hat, xi (1 + 2*MAX_FREQ), x_s_hat (4)]`.

pub mod design;
pub mod disturbance_observer;
pub mod primary_controller;
pub mod rig;
pub mod secondary_controller;
pub mod secondary_observer;

use crate::{MAX_FREQ, ParamError, Scalar, c, gamma_of_cos};
use core::cell::Cell;
pub use design::{Design, b_bound, b_warning};
pub use rig::{Rig, RigNames};

/// Offsets of the parts of the controller state.
pub const W_HAT: usize = 0;
pub const X4_HAT: usize = 2 * MAX_FREQ;
pub const XI: usize = X4_HAT + 1;
pub const XS_HAT: usize = XI + 1 + 2 * MAX_FREQ;
pub const N_STATES: usize = XS_HAT + 4;

/// The controller's parameters, with the paper's Section 4 values as defaults.
#[derive(Debug, Clone, PartialEq)]
pub struct ControllerParams {
    pub eps: f64,
    pub a: f64,
    pub k: [f64; 4],
    pub l1: f64,
    pub l2: f64,
    /// The backstepping gain b; `None` follows the paper's rule 0.75 * 2(1 - 2|r|/pi)
    /// (NOTES.md item 10), recomputed whenever r changes.
    pub b: Option<f64>,
    pub n_freq: usize,
    pub omega: [f64; MAX_FREQ],
}

impl Default for ControllerParams {
    fn default() -> Self {
        let eps = 0.2;
        let mut omega = [0.0; MAX_FREQ];
        omega[0] = 2.0;
        ControllerParams {
            eps,
            a: 1.0,
            k: [0.0, -eps, -1.0, -2.0],
            l1: 10.0,
            l2: 10.0,
            b: None,
            n_freq: 1,
            omega,
        }
    }
}

impl ControllerParams {
    /// The paper's case 2 internal model: omega = (2, 1.5).
    pub fn paper_case2() -> Self {
        let mut p = ControllerParams {
            n_freq: 2,
            ..Default::default()
        };
        p.omega[1] = 1.5;
        p
    }
}

/// Everything the control law computes at one instant (for outputs and diagnostics), in
/// the scalar type of the evaluation (f64, or dual numbers for derivatives).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Signals<T = f64> {
    /// The applied control u, eq. (RTACmodelcontroller).
    pub u: T,
    /// F_d hat = l1 C_d^T w_hat (Theorem 1; NOTES.md item 6).
    pub f_d_hat: T,
    /// Filtered tracking error e_p = (C + aB)^T x_p hat - r, eq. (definition).
    pub e_p: T,
    pub v_p: T,
    pub v_s: T,
    pub x_p: [T; 4],
    pub x_s: [T; 4],
    /// What the rig's torque limit makes of u (u itself without a limit).
    pub applied: Applied<T>,
    /// (sin x3, cos x3) of the measured x: what the torque map needs
    /// ([`crate::rtac::v_of_u_with`]), computed once with the (x, r) terms.
    pub sin_cos_y: (T, T),
}

/// The control under the rig's torque limit and what the controller's own dynamics are
/// fed. With anti-windup the observers see the applied control ("observer-based"
/// anti-windup: K. J. Astrom, B. Wittenmark, Computer-Controlled Systems, 3rd ed. 1997,
/// section 9.4: an observer fed the saturated input stays consistent with the plant),
/// the cut entering the secondary system, whose observer carries the control the
/// primary design does not (Theorem 4); and the internal model's integrator xi[0] tracks
/// the limit by back-calculation (K. J. Astrom, T. Hagglund, Advanced PID Control, ISA
/// 2006, section 3.5: xi[0]' gains (u_sat - u) / (T_t L3[0]), so that L3[0] xi[0], its
/// share of u, moves toward the applied control with the tracking time T_t = 1). Every
/// term is continuous in the state, so a continuous controller at the limit gives the
/// integrator no switching to chatter on. Plain clipping feeds them the computed control.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Applied<T = f64> {
    /// The u of the limited torque: the output.
    pub u: T,
    /// The u of eq. (observer).
    pub u_observed: T,
    /// The v_s of eq. (systemobserver).
    pub v_s_observed: T,
    /// u_sat - u fed back to the internal model's integrator (0 without anti-windup).
    pub back_calculation: T,
}

/// The tracking time T_t of the back-calculation, in the paper's time.
pub const TRACKING_TIME: f64 = 1.0;

/// The terms of the control law that depend only on the measurement x and the reference
/// r. A co-simulation holds both over a communication step, so in f64 they are computed
/// once per (x, r) instead of once per evaluation: most of the transcendental functions.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Measured<T = f64> {
    /// gamma(x3).
    pub gamma: T,
    /// phi(y, ydot) - phi(r, 0), second component (the only nonzero one), y = x3, ydot = x4.
    pub phi_diff: T,
    pub sin_r: T,
    /// (sin x3, cos x3).
    pub sin_cos_y: (T, T),
    /// The backstepping gain for r.
    pub b: T,
    /// K^T x.
    pub kx: T,
}

/// [`Measured`] with the (x, r) it was computed for.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Cached {
    key: [f64; 5],
    m: Measured,
}

/// The controller of Theorem 5 with its design (gains of Proposition 1) precomputed.
#[derive(Debug, Clone, PartialEq)]
pub struct Controller {
    pub d: Design,
    /// Sampling, torque limit, sensors: none by default.
    pub rig: Rig,
    cache: Cell<Cached>,
}

impl Controller {
    /// Check the design conditions (see [`Design::new`]) and precompute the gains.
    pub fn new(p: ControllerParams, r: f64) -> Result<(Self, Vec<String>), ParamError> {
        let (d, warnings) = Design::new(p, r)?;
        let cache = Cell::new(Cached {
            key: [f64::NAN; 5],
            m: Measured {
                gamma: 0.0,
                phi_diff: 0.0,
                sin_r: 0.0,
                sin_cos_y: (0.0, 0.0),
                b: 0.0,
                kx: 0.0,
            },
        });
        Ok((
            Controller {
                d,
                rig: Rig::default(),
                cache,
            },
            warnings,
        ))
    }

    /// The controller on a rig (see [`Rig::validate`]).
    pub fn with_rig(mut self, rig: Rig, names: &RigNames) -> Result<Self, ParamError> {
        rig.validate(names)?;
        self.rig = rig;
        Ok(self)
    }

    /// The rig's torque limit applied to the control law's u at measurement x, with
    /// `sc` = (sin x3, cos x3).
    fn applied_of<T: Scalar>(&self, x: &[T; 4], sc: (T, T), u: T, v_s: T) -> Applied<T> {
        let free = Applied {
            u,
            u_observed: u,
            v_s_observed: v_s,
            back_calculation: c(0.0),
        };
        let Some(v_max) = self.rig.v_max else {
            return free;
        };
        let v = crate::rtac::v_of_u_with(self.d.p.eps, sc, x, u);
        if v.re().abs() <= v_max {
            return free;
        }
        let u_sat = crate::rtac::u_of_v_with(self.d.p.eps, sc, x, c::<T>(v_max.copysign(v.re())));
        if !self.rig.anti_windup {
            return Applied { u: u_sat, ..free };
        }
        Applied {
            u: u_sat,
            u_observed: u_sat,
            v_s_observed: v_s + (u_sat - u),
            back_calculation: u_sat - u,
        }
    }

    /// NOTES.md item 5: w_hat(0) = 0, x4_hat(0) = 0, xi(0) = 0, x_s_hat(0) = 0.
    pub fn initial_state(&self, z: &mut [f64]) {
        z.fill(0.0);
    }

    /// Clear `active[i]` for the states that never change: the unused frequency slots of
    /// w_hat and xi.
    pub fn active_states(&self, active: &mut [bool]) {
        let m = 2 * self.d.p.n_freq;
        for (i, a) in active.iter_mut().enumerate().take(N_STATES) {
            *a = if i < X4_HAT {
                i < m
            } else if (XI + 1..XS_HAT).contains(&i) {
                i < XI + 1 + m
            } else {
                true
            };
        }
    }

    /// The backstepping gain in use for reference r.
    #[inline]
    pub fn b(&self, r: f64) -> f64 {
        self.b_of(r)
    }

    /// [`Controller::b`] in any scalar type (the rule depends on r).
    #[inline]
    fn b_of<T: Scalar>(&self, r: T) -> T {
        match self.d.p.b {
            Some(b) => c(b),
            None => b_bound_of(r) * 0.75,
        }
    }

    /// The (x, r)-only terms, from the cache when x and r are those of the last call (as
    /// in every stage of a step with held inputs but the first).
    #[inline(always)]
    pub fn measured(&self, x: &[f64; 4], r: f64) -> Measured {
        let key = [x[0], x[1], x[2], x[3], r];
        let c = self.cache.get();
        if c.key == key {
            return c.m;
        }
        self.measure(key)
    }

    /// [`Controller::measured`] on a cache miss: computed and remembered.
    #[inline(never)]
    fn measure(&self, key: [f64; 5]) -> Measured {
        let m = self.measured_of(&[key[0], key[1], key[2], key[3]], key[4]);
        self.cache.set(Cached { key, m });
        m
    }

    /// The (x, r)-only terms in any scalar type, computed (no cache).
    pub fn measured_of<T: Scalar>(&self, x: &[T; 4], r: T) -> Measured<T> {
        let p = &self.d.p;
        // Two sincos calls for the four functions (sin and cos of x3, sin r twice).
        let sin_cos_y = crate::trig::sin_cos(x[2]);
        let (sin_y, cos_y) = sin_cos_y;
        let sin_r = crate::trig::sin(r);
        Measured {
            gamma: gamma_of_cos(p.eps, cos_y),
            phi_diff: secondary_observer::phi2(p.eps, p.a, (x[2], sin_y), x[3])
                - secondary_observer::phi2(p.eps, p.a, (r, sin_r), c(0.0)),
            sin_r,
            sin_cos_y,
            b: self.b_of(r),
            kx: p.k.iter().zip(x).map(|(k, x)| *x * *k).sum(),
        }
    }

    /// Eq. (RTACmodelcontroller): u = K^T x + v_p(xi, x_p hat, r) + v_s(x_p hat, x_s hat, r)
    /// + gamma(x3) F_d hat, with x_p hat = x - x_s hat (Theorem 4).
    pub fn signals(&self, z: &[f64], x: &[f64; 4], r: f64) -> Signals {
        self.signals_with(z, x, r, &self.measured(x, r))
    }

    /// [`Controller::signals`] in any scalar type; in f64 it is [`Controller::signals`],
    /// with the cached (x, r) terms.
    pub fn signals_of<T: Scalar + 'static>(&self, z: &[T], x: &[T; 4], r: T) -> Signals<T> {
        self.signals_with(z, x, r, &self.measured_cached(x, r))
    }

    fn signals_with<T: Scalar>(&self, z: &[T], x: &[T; 4], r: T, m: &Measured<T>) -> Signals<T> {
        let p = &self.d.p;
        let f_d_hat = disturbance_observer::estimate(p.l1, p.n_freq, &z[W_HAT..X4_HAT]);
        let x_s: [T; 4] = [z[XS_HAT], z[XS_HAT + 1], z[XS_HAT + 2], z[XS_HAT + 3]];
        let x_p = secondary_observer::primary_estimate(x, &x_s);
        let e_p = primary_controller::filtered_error(p.a, &x_p, r);
        let v_p = primary_controller::v_p(&self.d, &z[XI..XS_HAT], &x_p);
        let v_s = secondary_controller::v_s(p, m.b, &x_s, r, m.sin_r, m.phi_diff);
        let u = m.kx + v_p + v_s + m.gamma * f_d_hat;
        Signals {
            u,
            f_d_hat,
            e_p,
            v_p,
            v_s,
            x_p,
            x_s,
            applied: self.applied_of(x, m.sin_cos_y, u, v_s),
            sin_cos_y: m.sin_cos_y,
        }
    }

    /// The controller's state derivative with the plant state x and reference r held.
    pub fn derivatives(&self, z: &[f64], x: &[f64; 4], r: f64, dz: &mut [f64]) -> Signals {
        self.derivatives_fed(z, x, r, &self.measured(x, r), None, dz)
    }

    /// The (x, r)-only terms: through the cache of [`Controller::measured`] in f64 (the
    /// type test is resolved at compile time), computed in any other scalar.
    #[inline(always)]
    fn measured_cached<T: Scalar + 'static>(&self, x: &[T; 4], r: T) -> Measured<T> {
        use core::any::TypeId;
        if TypeId::of::<T>() == TypeId::of::<f64>() {
            // T is f64: re() is the value itself, T::from the identity.
            let m = self.measured(&x.map(|v| v.re()), r.re());
            return Measured {
                gamma: T::from(m.gamma),
                phi_diff: T::from(m.phi_diff),
                sin_r: T::from(m.sin_r),
                sin_cos_y: (T::from(m.sin_cos_y.0), T::from(m.sin_cos_y.1)),
                b: T::from(m.b),
                kx: T::from(m.kx),
            };
        }
        self.measured_of(x, r)
    }

    /// [`Controller::derivatives`] in any scalar type (for exact derivatives by dual
    /// numbers; in f64 with the cached (x, r) terms), or between two samples of a sampled
    /// controller (`held` given) the derivatives with the sampled measurement x and
    /// reference r and with what the sample fed its dynamics held. One call for both, so
    /// that an evaluation holds one copy of the equations.
    pub fn derivatives_of<T: Scalar + 'static>(
        &self,
        z: &[T],
        x: &[T; 4],
        r: T,
        held: Option<&Applied<f64>>,
        dz: &mut [T],
    ) {
        let held = held.map(|h| Applied {
            u: T::from(h.u),
            u_observed: T::from(h.u_observed),
            v_s_observed: T::from(h.v_s_observed),
            back_calculation: T::from(h.back_calculation),
        });
        // The signals are not returned: an integrator stage needs only dz, and returning
        // the 136-byte struct would copy it out at every stage (outputs: `signals_of`).
        let _ = self.derivatives_fed(z, x, r, &self.measured_cached(x, r), held, dz);
    }

    /// The derivatives, the dynamics fed `fed` (None: what the control law computes now).
    fn derivatives_fed<T: Scalar>(
        &self,
        z: &[T],
        x: &[T; 4],
        r: T,
        m: &Measured<T>,
        fed: Option<Applied<T>>,
        dz: &mut [T],
    ) -> Signals<T> {
        let s = self.signals_with(z, x, r, m);
        let a = fed.unwrap_or(s.applied);
        let p = &self.d.p;
        disturbance_observer::derivatives(
            p,
            &z[W_HAT..XI],
            x[3],
            m.gamma,
            a.u_observed,
            &mut dz[W_HAT..XI],
        );
        primary_controller::xi_derivatives(&self.d, &z[XI..XS_HAT], s.e_p, &mut dz[XI..XS_HAT]);
        if let Some(a) = (self.rig.v_max.is_some() && self.rig.anti_windup).then_some(a) {
            dz[XI] += a.back_calculation * (1.0 / (TRACKING_TIME * self.d.l3[0]));
        }
        secondary_observer::derivatives(
            &self.d,
            &s.x_s,
            a.v_s_observed,
            m.phi_diff,
            &mut dz[XS_HAT..N_STATES],
        );
        s
    }
}

/// [`b_bound`] in any scalar type, in the same f64 operation order.
#[inline]
fn b_bound_of<T: Scalar>(r: T) -> T {
    (-(r.abs() * 2.0 / core::f64::consts::PI) + 1.0) * 2.0
}

#[cfg(test)]
mod tests {
    use super::*;
    use num_dual::Dual64;

    const NAMES: RigNames = RigNames {
        limit: "u_max",
        limit_per_v: 1.0,
        sensors: ["x1", "x2", "x3", "x4"],
    };

    /// A controller state away from 0 in every slot, alternating in sign.
    fn some_state() -> Vec<f64> {
        (0..N_STATES)
            .map(|i| 0.01 * (i + 1) as f64 * if i % 2 == 0 { 1.0 } else { -1.0 })
            .collect()
    }

    #[test]
    fn the_state_is_w_hat_x4_hat_xi_and_x_s_hat_and_starts_at_0() {
        // w_hat: two per frequency slot (MAX_FREQ = 8); x4_hat: one; xi: one plus two per
        // slot; x_s hat: four.
        assert_eq!((W_HAT, X4_HAT, XI, XS_HAT, N_STATES), (0, 16, 17, 34, 38));
        let (ctrl, _) = Controller::new(ControllerParams::default(), 0.5).unwrap();
        let mut z = [7.0; N_STATES];
        ctrl.initial_state(&mut z);
        assert_eq!(z, [0.0; N_STATES]);
    }

    #[test]
    fn active_states_are_the_used_slots_of_w_hat_and_xi() {
        // Three frequencies: at two, 2 + n = 2 n would hide a wrong slot count.
        let mut p = ControllerParams::paper_case2();
        (p.n_freq, p.omega[2]) = (3, 0.5);
        let (ctrl, _) = Controller::new(p, 0.5).unwrap();
        let mut active = [false; N_STATES];
        ctrl.active_states(&mut active);
        // w_hat's 6, x4_hat, xi's 1 + 6, x_s hat's 4.
        let want: Vec<bool> = (0..N_STATES)
            .map(|i| i < 6 || i == 16 || (17..24).contains(&i) || i >= 34)
            .collect();
        assert_eq!(active.to_vec(), want);
    }

    /// The f64 path (with the (x, r) cache) and the dual-number path (without) give the
    /// same values, and the duals' derivative parts are the central differences of the f64
    /// path, for the control and for every state derivative (a = 0.5, case 2).
    #[test]
    fn in_dual_numbers_the_control_law_is_the_f64_one_with_its_derivative() {
        let p = ControllerParams {
            a: 0.5,
            ..ControllerParams::paper_case2()
        };
        let (ctrl, _) = Controller::new(p, 0.3).unwrap();
        let (z, r) = (some_state(), 0.3);
        let x = [0.05, -0.02, 0.4, 0.1];
        let s = ctrl.signals(&z, &x, r);
        let zd: Vec<Dual64> = z.iter().map(|v| Dual64::from(*v)).collect();
        // The derivative with respect to x3, where gamma, phi and sin x3 all act.
        let xd = [
            Dual64::from(x[0]),
            Dual64::from(x[1]),
            Dual64::new(x[2], 1.0),
            Dual64::from(x[3]),
        ];
        let sd = ctrl.signals_of(&zd, &xd, Dual64::from(r));
        assert!(s.u.abs() > 1e-3, "{}", s.u);
        assert!(
            (sd.u.re - s.u).abs() <= 1e-15 * s.u.abs(),
            "{} {}",
            sd.u.re,
            s.u
        );
        let h = 1e-6;
        let (xp, xm) = ([x[0], x[1], x[2] + h, x[3]], [x[0], x[1], x[2] - h, x[3]]);
        let du = (ctrl.signals(&z, &xp, r).u - ctrl.signals(&z, &xm, r).u) / (2.0 * h);
        // Central differences of step 1e-6: error about h^2 |u'''| + 1e-16 / h
        // (measured 1.8e-11).
        let err_u = (sd.u.eps - du).abs() / du.abs().max(1.0);
        assert!(err_u < 2e-10, "{} {du}: {err_u:e}", sd.u.eps);
        let mut dzd = vec![Dual64::from(0.0); N_STATES];
        ctrl.derivatives_of(&zd, &xd, Dual64::from(r), None, &mut dzd);
        let (mut d0, mut dp, mut dm) = ([0.0; N_STATES], [0.0; N_STATES], [0.0; N_STATES]);
        ctrl.derivatives(&z, &x, r, &mut d0);
        ctrl.derivatives(&z, &xp, r, &mut dp);
        ctrl.derivatives(&z, &xm, r, &mut dm);
        assert!(d0.iter().any(|v| v.abs() > 1e-3));
        for i in 0..N_STATES {
            let scale = d0[i].abs().max(1.0);
            assert!((dzd[i].re - d0[i]).abs() <= 1e-15 * scale, "dz[{i}]");
            let fd = (dp[i] - dm[i]) / (2.0 * h);
            // Measured: 2.7e-11 at most (relative to max(|dz|, 1)).
            assert!(
                (dzd[i].eps - fd).abs() < 2e-10 * scale,
                "dz[{i}]: {} {fd}",
                dzd[i].eps
            );
        }
    }

    /// Back-calculation adds (u_sat - u) / (T_t L3[0]) to xi[0]' and nothing else to it:
    /// with L3[0] = -1/a at a = 0.5, -0.5 (u_sat - u); at a = 1 the gain is its own inverse.
    #[test]
    fn back_calculation_adds_the_cut_over_t_t_l3_to_the_integrator_away_from_a_1() {
        let p = ControllerParams {
            a: 0.5,
            ..Default::default()
        };
        let on_rig = |anti_windup| {
            let (c, _) = Controller::new(p.clone(), 0.5).unwrap();
            let rig = Rig {
                v_max: Some(0.01),
                limit: Some(0.01),
                anti_windup,
                ..Default::default()
            };
            c.with_rig(rig, &NAMES).unwrap()
        };
        let (aw, clip) = (on_rig(true), on_rig(false));
        let (z, x, r) = (some_state(), [0.3, 0.2, 1.0, 0.3], 0.5);
        let s = aw.signals(&z, &x, r);
        let cut = s.applied.u - s.u;
        assert!(cut.abs() > 0.1, "the limit must act: {cut}");
        assert_eq!(s.applied.back_calculation, cut);
        let (mut dz_aw, mut dz_clip) = ([0.0; N_STATES], [0.0; N_STATES]);
        aw.derivatives(&z, &x, r, &mut dz_aw);
        clip.derivatives(&z, &x, r, &mut dz_clip);
        let want = -0.5 * cut / TRACKING_TIME;
        let got = dz_aw[XI] - dz_clip[XI];
        assert!((got - want).abs() < 1e-14 * want.abs(), "{got} vs {want}");
        assert_eq!(dz_aw[XI + 1..XS_HAT], dz_clip[XI + 1..XS_HAT]);
    }
}
