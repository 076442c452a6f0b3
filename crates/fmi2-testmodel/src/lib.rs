//! The export layer's own test model: a harmonic oscillator x'' = -omega^2 x + u with a
//! direct-feedthrough output y = x + k u, and a switch that makes the model panic, so that
//! the layer can be tested without TORA.

use fmi2_export::{DefaultExperiment, Dual64, Model, ModelInfo, Unit, Values, Variable};

pub const X: u32 = 0;
pub const DER_X: u32 = 1;
pub const V: u32 = 2;
pub const DER_V: u32 = 3;
pub const U: u32 = 4;
pub const Y: u32 = 5;
pub const OMEGA: u32 = 6;
pub const K: u32 = 7;
pub const X0: u32 = 8;
/// Boolean: panic in the derivatives (tunable).
pub const PANIC: u32 = 0;

pub struct Oscillator {
    omega: f64,
    panic: bool,
}

impl Model for Oscillator {
    fn info() -> ModelInfo {
        ModelInfo {
            model_name: "Oscillator",
            model_identifier: "fmi2_testmodel",
            description: "Harmonic oscillator with an input and a feedthrough output (test model of fmi2-export)",
            version: env!("CARGO_PKG_VERSION"),
            units: vec![Unit {
                name: "1/s",
                rad: 0,
                s: -1,
            }],
            experiment: DefaultExperiment {
                start: 0.0,
                stop: 10.0,
                tolerance: 1e-8,
                step: 0.01,
            },
            variables: vec![
                Variable::output("x", X, "position"),
                Variable::derivative("der(x)", DER_X, X, "velocity"),
                Variable::output("v", V, "velocity"),
                Variable::derivative("der(v)", DER_V, V, "acceleration"),
                Variable::input("u", U, 0.0, "force"),
                Variable::output("y", Y, "x + k u (direct feedthrough of u)").depends_on(&[U]),
                Variable::parameter("omega", OMEGA, 1.0, "angular frequency")
                    .range(0.0, 1e3)
                    .unit("1/s"),
                Variable::parameter("k", K, 0.5, "feedthrough gain").tunable(),
                Variable::parameter("x0", X0, 1.0, "initial position"),
                Variable::bool_parameter(
                    "panic",
                    PANIC,
                    false,
                    "panic in the derivatives (tests the C boundary)",
                )
                .tunable(),
            ],
            equations_html: "<p>x' = v, v' = -omega<sup>2</sup> x + u, y = x + k u.</p>",
            exact_derivatives: true,
        }
    }

    fn build(v: &Values, _warnings: &mut Vec<String>) -> Result<Self, String> {
        let omega = v.r(OMEGA);
        if omega <= 0.0 {
            return Err(format!("omega = {omega} is not allowed: it must be > 0"));
        }
        Ok(Oscillator {
            omega,
            panic: v.b(PANIC),
        })
    }

    fn initial_state(&self, _t: f64, v: &Values, x: &mut [f64]) {
        x[0] = v.r(X0);
        x[1] = 0.0;
    }

    fn derivatives(&self, _t: f64, x: &[f64], v: &Values, dx: &mut [f64]) {
        #[allow(clippy::panic)]
        if self.panic {
            panic!("injected panic in the test model");
        }
        dx[0] = x[1];
        dx[1] = -self.omega * self.omega * x[0] + v.r(U);
    }

    fn outputs(&self, _t: f64, x: &[f64], v: &mut Values) {
        v.set_r(Y, x[0] + v.r(K) * v.r(U));
    }

    /// Inputs (u), outputs (x, v, y) in table order.
    fn eval_dual(
        &self,
        _t: Dual64,
        x: &[Dual64],
        u: &[Dual64],
        v: &Values,
        dx: &mut [Dual64],
        y: &mut [Dual64],
    ) {
        dx[0] = x[1];
        dx[1] = x[0] * (-self.omega * self.omega) + u[0];
        y[0] = x[0];
        y[1] = x[1];
        y[2] = x[0] + u[0] * v.r(K);
    }
}

fmi2_export::bind_model!(Oscillator);
