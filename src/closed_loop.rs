//! The monolithic closed loop of plant and controller as one ODE (no FMI, no sampling):
//! the reference the co-simulations are compared with.

use crate::controller::{self, Controller, Signals};
use crate::plant::Plant;
use ode::Dopri5;

/// Plant states first, then the controller's.
pub const N_STATES: usize = Plant::N_STATES + controller::N_STATES;

/// Plant and controller in feedback, u applied continuously.
#[derive(Debug, Clone)]
pub struct ClosedLoop {
    pub plant: Plant,
    pub ctrl: Controller,
    /// The reference, constant between calls of [`ClosedLoop::advance`].
    pub r: f64,
    pub state: Vec<f64>,
    pub t: f64,
    solver: Dopri5,
}

impl ClosedLoop {
    pub fn new(plant: Plant, ctrl: Controller, r: f64, tol: f64) -> Self {
        let mut state = vec![0.0; N_STATES];
        plant.initial_state(&mut state[..Plant::N_STATES]);
        ctrl.initial_state(&mut state[Plant::N_STATES..]);
        // Skip the states that never change (unused frequency slots), as the FMUs do.
        let mut solver = Dopri5::new(N_STATES, tol, tol);
        let mut active = vec![true; N_STATES];
        plant.active_states(&mut active[..Plant::N_STATES]);
        ctrl.active_states(&mut active[Plant::N_STATES..]);
        solver.set_active(&active);
        ClosedLoop {
            plant,
            ctrl,
            r,
            state,
            t: 0.0,
            solver,
        }
    }

    /// The right-hand side of the loop; returns the controller's signals.
    pub fn rhs(plant: &Plant, ctrl: &Controller, r: f64, s: &[f64], ds: &mut [f64]) -> Signals {
        let (xp, xc) = s.split_at(Plant::N_STATES);
        let (dxp, dxc) = ds.split_at_mut(Plant::N_STATES);
        let x = [xp[0], xp[1], xp[2], xp[3]];
        let sig = ctrl.derivatives(xc, &x, r, dxc);
        plant.derivatives(xp, sig.applied.u, 0.0, dxp);
        sig
    }

    /// Advance to time `t1`.
    pub fn advance(&mut self, t1: f64) -> Result<(), ode::Failure> {
        let (plant, ctrl, r) = (&self.plant, &self.ctrl, self.r);
        self.solver.integrate(
            |_, s, ds| {
                Self::rhs(plant, ctrl, r, s, ds);
                true
            },
            self.t,
            t1,
            &mut self.state,
        )?;
        self.t = t1;
        Ok(())
    }

    /// The plant's [x1, x2, x3, x4].
    pub fn x(&self) -> [f64; 4] {
        [self.state[0], self.state[1], self.state[2], self.state[3]]
    }

    pub fn stats(&self) -> ode::Stats {
        self.solver.stats
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::controller::ControllerParams;
    use crate::plant::{Exosystem, PlantParams};

    fn run(exo: Exosystem, cp: ControllerParams, t_end: f64) -> (ClosedLoop, f64) {
        let plant = Plant::new(PlantParams {
            exo,
            ..Default::default()
        })
        .unwrap();
        let (ctrl, w) = Controller::new(cp, 0.5).unwrap();
        assert!(w.is_empty());
        let mut cl = ClosedLoop::new(plant, ctrl, 0.5, 1e-9);
        let mut max_abs: f64 = 0.0;
        let mut t = 0.0;
        while t < t_end {
            t += 1.0;
            cl.advance(t).unwrap();
            max_abs = cl.state.iter().fold(max_abs, |m, v| m.max(v.abs()));
        }
        (cl, max_abs)
    }

    #[test]
    fn case1_tracks_reference_by_300s() {
        // The plant's 4 + 17 states, then the controller's 38.
        assert_eq!(N_STATES, 59);
        let (cl, max_abs) = run(Exosystem::default(), ControllerParams::default(), 300.0);
        // The solver's work is reported (tora-closed-loop and the benchmarks print it):
        // a DOPRI5 step costs six evaluations (FSAL), each of the 300 calls one more to
        // start, the first call one more for its initial step (measured: 3704 steps,
        // 22 525 evaluations).
        let st = cl.stats();
        assert!(st.accepted > 1000, "{st:?}");
        assert_eq!(
            st.rhs_evals,
            6 * (st.accepted + st.rejected) + 300 + 1,
            "{st:?}"
        );
        let e = (cl.x()[2] - 0.5).abs();
        // The independent reference (python/tora/reference.py, scipy DOP853 at rtol 1e-12):
        // its last row is t = 300. |y - r| there is 5.07e-5 (README); NOTES.md's misprints
        // would move it by ~1e-3.
        let csv = include_str!("../docs/reference/case1_ref.csv");
        let last = csv.lines().last().unwrap_or_default();
        let cols: Vec<f64> = last.split(',').filter_map(|c| c.parse().ok()).collect();
        assert_eq!(cols.first(), Some(&300.0), "{last}");
        let e_ref = (cols[3] - 0.5).abs();
        assert!(
            (e - e_ref).abs() < 1e-8,
            "|y - r| at 300 s = {e:e}, reference {e_ref:e}"
        );
        assert!(max_abs < 100.0, "a state grew to {max_abs}");
    }

    #[test]
    fn case2_tracks_reference_by_400s() {
        let (cl, max_abs) = run(
            Exosystem::paper_case2(),
            ControllerParams::paper_case2(),
            400.0,
        );
        let e = (cl.x()[2] - 0.5).abs();
        // README's figure for case 2: 1.6e-4 (1.594e-4 measured).
        assert!(e < 1.7e-4, "|y - r| at 400 s = {e:e}");
        assert!(max_abs < 100.0, "a state grew to {max_abs}");
    }

    #[test]
    fn secondary_observer_is_exact_and_eq_secondarysubsys34_holds() {
        // NOTES.md item 3: with the true psi dot, x4s' obeys x4s'' = -x4s' + b g/(1+s2^2).
        // Check it numerically along the loop by finite differences of x4s'.
        let plant = Plant::new(PlantParams::default()).unwrap();
        let (ctrl, _) = Controller::new(ControllerParams::default(), 0.5).unwrap();
        let mut cl = ClosedLoop::new(plant, ctrl, 0.5, 1e-12);
        cl.advance(5.0).unwrap();
        let x4p = |cl: &ClosedLoop| {
            let s = &cl.state[Plant::N_STATES + controller::XS_HAT..];
            let (eps, r, b) = (0.2, 0.5, cl.ctrl.b(0.5));
            let f = -s[0] + eps * (s[2] + r).sin() - eps * r.sin();
            let x3p = s[2] + b * s[1].atan();
            (x3p + s[3] + b * f / (1.0 + s[1] * s[1]), s[1], s[2])
        };
        let h = 1e-4;
        let (a0, _, _) = x4p(&cl);
        let mut c2 = cl.clone();
        c2.advance(5.0 + h).unwrap();
        let (a1, s2, s3) = x4p(&c2);
        let mut c0 = cl.clone();
        c0.t = 5.0;
        let deriv = (a1 - a0) / h;
        // g = eps sin(y_p + x3s) - eps sin(r + x3s) - eps (y_p + a ydot_p - r) at t = 5 + h.
        let xs = &c2.state[Plant::N_STATES + controller::XS_HAT..];
        let x = c2.x();
        let (yp, ydp) = (x[2] - xs[2], x[3] - xs[3]);
        let eps = 0.2;
        let g = eps * (yp + s3).sin() - eps * (0.5 + s3).sin() - eps * (yp + ydp - 0.5);
        let want = -a1 + c2.ctrl.b(0.5) * g / (1.0 + s2 * s2);
        assert!((deriv - want).abs() < 1e-3, "x4s' dot {deriv} vs {want}");
    }
}
