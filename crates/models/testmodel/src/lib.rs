//! The export layer's own test model: a harmonic oscillator x'' = -omega^2 x + u with a
//! direct-feedthrough output y = x + k u, and a switch that makes the model panic, so that
//! the layer can be tested without TORA.

use fmu_core::{
    About, BooleanRef, DefaultExperiment, Model, Point, RealRef, Scalar, Table, Values, Variable,
    units,
};

/// The value references the table hands out.
#[derive(Debug, Clone, Copy)]
pub struct Refs {
    pub x: RealRef,
    pub v: RealRef,
    pub u: RealRef,
    pub y: RealRef,
    pub omega: RealRef,
    pub k: RealRef,
    pub x0: RealRef,
    /// Boolean: panic in the derivatives (tunable).
    pub panic: BooleanRef,
}

pub struct Oscillator {
    omega: f64,
    panic: bool,
    refs: Refs,
}

impl Model for Oscillator {
    type Refs = Refs;

    const ABOUT: About = About {
        model_name: "Oscillator",
        // The cdylib's name ([lib] in Cargo.toml), as FMI requires of the binary: written once.
        model_identifier: env!("CARGO_CRATE_NAME"),
        description: "Harmonic oscillator with an input and a feedthrough output (test model of fmi2-export)",
        version: env!("CARGO_PKG_VERSION"),
        experiment: DefaultExperiment {
            start: 0.0,
            stop: 10.0,
            tolerance: 1e-8,
            step: 0.01,
        },
        equations_html: "<p>x' = v, v' = -omega<sup>2</sup> x + u, y = x + k u.</p>",
        exact_derivatives: true,
    };

    fn declare(t: &mut Table) -> Refs {
        let x = t.add(Variable::output("x", "position"));
        t.add(Variable::derivative("der(x)", x, "velocity"));
        let v = t.add(Variable::output("v", "velocity"));
        t.add(Variable::derivative("der(v)", v, "acceleration"));
        let u = t.add(Variable::input("u", 0.0, "force"));
        let y = t.add(Variable::output("y", "x + k u (direct feedthrough of u)").depends_on(&[u]));
        let omega = t.add(
            Variable::parameter("omega", 1.0, "angular frequency")
                .range(0.0, 1e3)
                .unit(units::PER_S),
        );
        let k = t.add(Variable::parameter("k", 0.5, "feedthrough gain").tunable());
        let x0 = t.add(Variable::parameter("x0", 1.0, "initial position"));
        let panic = t.add(
            Variable::bool_parameter(
                "panic",
                false,
                "panic in the derivatives (tests the C boundary)",
            )
            .tunable(),
        );
        Refs {
            x,
            v,
            u,
            y,
            omega,
            k,
            x0,
            panic,
        }
    }

    fn build(r: &Refs, v: &Values, _warnings: &mut Vec<String>) -> Result<Self, String> {
        let omega = v.r(r.omega);
        if omega <= 0.0 {
            return Err(format!("omega = {omega} is not allowed: it must be > 0"));
        }
        Ok(Oscillator {
            omega,
            panic: v.b(r.panic),
            refs: *r,
        })
    }

    fn initial_state(&self, _t: f64, v: &Values, x: &mut [f64]) {
        x[0] = v.r(self.refs.x0);
        x[1] = 0.0;
    }

    /// x' = v, v' = -omega^2 x + u, y = x + k u.
    fn eval<S: Scalar>(&self, p: &mut Point<'_, S>) {
        #[allow(clippy::panic)]
        if self.panic {
            panic!("injected panic in the test model");
        }
        let u = p.input(self.refs.u);
        let k = p.param(self.refs.k);
        let wants_derivatives = p.wants_derivatives();
        let (x, dx) = p.x_dx();
        let (pos, vel) = (x[0], x[1]);
        // Each part only when asked for, as the controllers do: so that the layer's
        // bookkeeping of what an evaluation must compute is tested here too.
        if wants_derivatives {
            dx[0] = vel;
            dx[1] = pos * (-self.omega * self.omega) + u;
        }
        if p.wants_outputs() {
            p.output(self.refs.y, pos + u * k);
        }
    }
}

#[cfg(feature = "fmi2")]
fmi2_export::bind_model!(Oscillator);
#[cfg(feature = "fmi3")]
fmi3_export::bind_model!(Oscillator);
