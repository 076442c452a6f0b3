//! The ASD tracking controller of Theorem 5 (eq. RTACmodelcontroller) bound to the FMI 2.0
//! layer. Inputs are the measured plant state and the reference; the output u has direct
//! feedthrough from them and is computed from the current inputs when read.

use fmi2_export::{Check, DefaultExperiment, Dual64, Model, ModelInfo, Unit, Values, Variable};
use tora_fmu::MAX_FREQ;
use tora_fmu::controller::{self, Controller, ControllerParams, b_bound};

pub const X: [u32; 4] = [0, 1, 2, 3];
pub const R: u32 = 4;
pub const U: u32 = 5;
pub const F_D_HAT: u32 = 6;
pub const E_P: u32 = 7;
pub const Y_P: u32 = 8;
pub const X_S: u32 = 9; // ..=12, states
pub const V_P: u32 = 13;
pub const V_S: u32 = 14;
pub const EPS: u32 = 15;
pub const A: u32 = 16;
pub const K: u32 = 17; // ..=20
pub const L1: u32 = 21;
pub const L2: u32 = 22;
pub const B: u32 = 23;
pub const OMEGA: u32 = 24; // ..=31
pub const W_HAT: u32 = 32; // ..=47
pub const X4_HAT: u32 = 48;
pub const XI: u32 = 49; // ..=65
pub const DER: u32 = 66; // derivatives of the 38 states, in state order
/// Integer.
pub const N_FREQ: u32 = 0;

const HALF_PI: f64 = core::f64::consts::FRAC_PI_2;

pub struct CtrlFmu {
    ctrl: Controller,
}

/// The equations for documentation/index.html, kept as a file next to the crate.
const EQUATIONS: &str = include_str!("../equations.html");

fn state_names() -> Vec<(String, String)> {
    let mut s = Vec::new();
    for i in 0..2 * MAX_FREQ {
        s.push((
            format!("w_hat[{}]", i + 1),
            format!("disturbance observer state {}", i + 1),
        ));
    }
    s.push((
        "x4_hat".into(),
        "disturbance observer estimate of x4".into(),
    ));
    for i in 0..1 + 2 * MAX_FREQ {
        s.push((
            format!("xi[{}]", i + 1),
            format!("internal model state {}", i + 1),
        ));
    }
    for i in 0..4 {
        s.push((
            format!("x_s[{}]", i + 1),
            format!("secondary state estimate x_s hat {}", i + 1),
        ));
    }
    s
}

impl Model for CtrlFmu {
    fn info() -> ModelInfo {
        let d = ControllerParams::default();
        let inputs = [X[0], X[1], X[2], X[3], R];
        let mut v = Vec::new();
        let xd = [
            "measured cart position x1",
            "measured cart velocity x2",
            "measured rotor angle x3",
            "measured rotor rate x4",
        ];
        let xu = [None, None, Some("rad"), Some("rad/s")];
        for i in 0..4 {
            let mut p = Variable::input(format!("x{}", i + 1), X[i], 0.0, xd[i]);
            if let Some(u) = xu[i] {
                p = p.unit(u);
            }
            v.push(p);
        }
        v.push(
            Variable::input("r", R, 0.5, "reference for y = x3, |r| < pi/2")
                .open_range(-HALF_PI, HALF_PI)
                .unit("rad"),
        );
        v.push(
            Variable::output("u", U, "control torque, eq. (RTACmodelcontroller)")
                .depends_on(&inputs),
        );
        v.push(Variable::output(
            "F_d_hat",
            F_D_HAT,
            "disturbance estimate l1 C_d^T w_hat (Theorem 1)",
        ));
        v.push(
            Variable::output(
                "e_p",
                E_P,
                "filtered tracking error (C + aB)^T x_p hat - r, eq. (definition)",
            )
            .depends_on(&inputs),
        );
        v.push(
            Variable::output("y_p", Y_P, "primary output: third component of x_p hat")
                .depends_on(&[X[2]])
                .unit("rad"),
        );
        for i in 0..4 {
            v.push(Variable::output(
                format!("x_s[{}]", i + 1),
                X_S + i as u32,
                &format!("secondary state estimate x_s hat {} (Theorem 4)", i + 1),
            ));
        }
        v.push(
            Variable::output("v_p", V_P, "primary control v_p, eq. (controllerforpri)")
                .depends_on(&inputs),
        );
        v.push(
            Variable::output(
                "v_s",
                V_S,
                "secondary control v_s, eq. (RTAC_controlforsecon)",
            )
            .depends_on(&inputs),
        );
        v.push(
            Variable::parameter(
                "eps",
                EPS,
                d.eps,
                "coupling 0 < eps < 1 assumed by the controller",
            )
            .open_range(0.0, 1.0),
        );
        v.push(Variable::parameter("a", A, d.a, "filter constant a > 0 of e_p").min(0.0));
        for i in 0..4 {
            v.push(Variable::parameter(
                format!("K[{}]", i + 1),
                K + i as u32,
                d.k[i],
                &format!("state feedback gain K{}", i + 1),
            ));
        }
        v.push(Variable::parameter("l1", L1, d.l1, "disturbance observer gain l1 > 0").min(0.0));
        v.push(Variable::parameter("l2", L2, d.l2, "disturbance observer gain l2 > 0").min(0.0));
        v.push(
            Variable::parameter(
                "b",
                B,
                0.0,
                "backstepping gain; 0 selects the paper's rule b = 0.75 * 2(1 - 2|r|/pi), recomputed when r changes",
            )
            .min(0.0),
        );
        for i in 0..MAX_FREQ {
            v.push(
                Variable::parameter(
                    format!("omega[{}]", i + 1),
                    OMEGA + i as u32,
                    d.omega[i],
                    &format!("internal-model frequency {} (> 0, not 1)", i + 1),
                )
                .min(0.0)
                .unit("rad/s"),
            );
        }
        let names = state_names();
        let state_vr = |k: usize| -> u32 {
            let k = k as u32;
            if k < 2 * MAX_FREQ as u32 {
                W_HAT + k
            } else if k == 2 * MAX_FREQ as u32 {
                X4_HAT
            } else if k < controller::XS_HAT as u32 {
                XI + k - controller::XI as u32
            } else {
                X_S + k - controller::XS_HAT as u32
            }
        };
        for (k, (n, d)) in names.iter().enumerate().take(controller::XS_HAT) {
            v.push(Variable::state(n.clone(), state_vr(k), d));
        }
        for (k, (n, _)) in names.iter().enumerate() {
            v.push(Variable::derivative(
                format!("der({n})"),
                DER + k as u32,
                state_vr(k),
                &format!("derivative of {n}"),
            ));
        }
        v.push(Variable::int_parameter(
            "n_freq",
            N_FREQ,
            d.n_freq as i32,
            0,
            MAX_FREQ as i32,
            "number of internal-model frequencies",
        ));
        ModelInfo {
            model_name: "tora_ctrl",
            model_identifier: "tora_ctrl",
            description: "Additive-state-decomposition tracking controller for the TORA (Quan & Cai, Theorem 5)",
            version: env!("CARGO_PKG_VERSION"),
            units: vec![
                Unit {
                    name: "rad",
                    rad: 1,
                    s: 0,
                },
                Unit {
                    name: "rad/s",
                    rad: 1,
                    s: -1,
                },
            ],
            experiment: DefaultExperiment {
                start: 0.0,
                stop: 100.0,
                tolerance: 1e-8,
                step: 0.01,
            },
            variables: v,
            equations_html: EQUATIONS,
            exact_derivatives: true,
        }
    }

    fn build(v: &Values, warnings: &mut Vec<String>) -> Result<Self, String> {
        let n = v.i(N_FREQ);
        let n_freq = usize::try_from(n)
            .map_err(|_| format!("n_freq = {n} is not allowed: an integer in 0..{MAX_FREQ}"))?;
        let mut omega = [0.0; MAX_FREQ];
        for (i, w) in omega.iter_mut().enumerate() {
            *w = v.r(OMEGA + i as u32);
        }
        let b = v.r(B);
        let p = ControllerParams {
            eps: v.r(EPS),
            a: v.r(A),
            k: [v.r(K), v.r(K + 1), v.r(K + 2), v.r(K + 3)],
            l1: v.r(L1),
            l2: v.r(L2),
            b: (b != 0.0).then_some(b),
            n_freq,
            omega,
        };
        let (ctrl, w) = Controller::new(p, v.r(R)).map_err(|e| e.to_string())?;
        warnings.extend(w);
        Ok(CtrlFmu { ctrl })
    }

    fn check_real(vr: u32, value: f64, current: &Values) -> Check {
        // Ranges (eps in (0, 1), |r| < pi/2) are the table's; only the rule that joins two
        // variables is here. A new reference may leave an explicitly set b above the bound of Theorem 3.
        let b = current.r(B);
        if vr == R && value != current.r(R) && b != 0.0 && b >= b_bound(value) {
            return Check::Warn(format!(
                "b = {b} is not below the bound 2(1 - 2|r|/pi) = {} for the new r = {value} (Theorem 3): \
                 convergence is not guaranteed",
                b_bound(value)
            ));
        }
        Check::Ok
    }

    fn initial_state(&self, _t: f64, _v: &Values, z: &mut [f64]) {
        self.ctrl.initial_state(z);
    }

    fn derivatives(&self, _t: f64, z: &[f64], v: &Values, dz: &mut [f64]) {
        let x = [v.r(X[0]), v.r(X[1]), v.r(X[2]), v.r(X[3])];
        self.ctrl.derivatives(z, &x, v.r(R), dz);
    }

    fn active_states(&self, active: &mut [bool]) {
        self.ctrl.active_states(active);
    }

    /// The same equations in dual numbers (exact derivatives): inputs (x1..x4, r), outputs
    /// (u, F_d_hat, e_p, y_p, x_s[1..4], v_p, v_s), the table's order (checked by a test).
    fn eval_dual(
        &self,
        _t: Dual64,
        z: &[Dual64],
        u: &[Dual64],
        _v: &Values,
        dz: &mut [Dual64],
        y: &mut [Dual64],
    ) {
        let x = [u[0], u[1], u[2], u[3]];
        let s = self.ctrl.derivatives_of(z, &x, u[4], dz);
        let head = [s.u, s.f_d_hat, s.e_p, s.x_p[2]];
        y[..4].copy_from_slice(&head);
        y[4..8].copy_from_slice(&s.x_s);
        y[8] = s.v_p;
        y[9] = s.v_s;
    }

    fn outputs(&self, _t: f64, z: &[f64], v: &mut Values) {
        let x = [v.r(X[0]), v.r(X[1]), v.r(X[2]), v.r(X[3])];
        let s = self.ctrl.signals(z, &x, v.r(R));
        v.set_r(U, s.u);
        v.set_r(F_D_HAT, s.f_d_hat);
        v.set_r(E_P, s.e_p);
        v.set_r(Y_P, s.x_p[2]);
        v.set_r(V_P, s.v_p);
        v.set_r(V_S, s.v_s);
    }
}

fmi2_export::bind_model!(CtrlFmu);
