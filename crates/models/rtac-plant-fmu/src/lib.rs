//! The physical RTAC (Bupp, Bernstein, Coppola 1998) in SI units, bound to the FMI layer:
//! torque N [N.m] and force F_ext [N] in, cart position and velocity [m, m/s], rotor angle
//! and rate [rad, rad/s] and the applied force F_d [N] out; the mapping to the paper's
//! normalized model is `tora_fmu::rtac` (documentation/index.html shows it).

use fmu_core::{
    About, DefaultExperiment, Model, Point, RealRef, Scalar, StateBlock, Table, Values, Variable,
    units,
};
use tora_binding::exo::{ExoRefs, ExoUnits};
use tora_fmu::ParamError;
use tora_fmu::plant::Exosystem;
use tora_fmu::rtac::{RtacParams, physical_derivatives};

/// The value references the table hands out (declaration order).
#[derive(Debug, Clone, Copy)]
pub struct Refs {
    /// The states q, q_dot, theta, theta_dot, also outputs.
    pub x: [RealRef; 4],
    pub x_block: StateBlock<4>,
    pub f_d: RealRef,
    /// The torque on the rotor [N.m].
    pub torque: RealRef,
    pub f_ext: RealRef,
    /// M, m, e, I, k.
    pub params: [RealRef; 5],
    /// q0, q_dot0, theta0, theta_dot0.
    pub x0: [RealRef; 4],
    /// The disturbance exosystem.
    pub exo: ExoRefs,
}

pub struct RtacPlantFmu {
    p: RtacParams,
    exo: Exosystem,
    x0: [f64; 4],
    refs: Refs,
}

const EQUATIONS: &str = include_str!("../equations.html");

/// The state's names, units and descriptions.
const STATES: [(&str, fmu_core::Unit, &str); 4] = [
    ("q", units::M, "cart position"),
    ("q_dot", units::M_PER_S, "cart velocity"),
    ("theta", units::RAD, "rotor angle"),
    ("theta_dot", units::RAD_PER_S, "rotor angular velocity"),
];

/// The parameters M, m, e, I, k with the benchmark's values.
fn physical_params() -> [(&'static str, f64, fmu_core::Unit, &'static str); 5] {
    let d = RtacParams::default();
    [
        ("M", d.m_cart, units::KG, "cart mass"),
        ("m", d.m_rotor, units::KG, "rotor mass"),
        ("e", d.e, units::M, "eccentricity of the rotor's mass"),
        (
            "I",
            d.inertia,
            units::KG_M2,
            "rotor inertia about its centre of mass",
        ),
        ("k", d.k, units::N_PER_M, "spring constant"),
    ]
}

impl Model for RtacPlantFmu {
    type Refs = Refs;

    const ABOUT: About = About {
        model_name: "rtac_plant",
        model_identifier: env!("CARGO_CRATE_NAME"),
        description: "The physical RTAC / TORA benchmark (Bupp, Bernstein, Coppola 1998) in SI units, with a sinusoidal disturbance force",
        version: env!("CARGO_PKG_VERSION"),
        // 1 s at 1 ms (11.3 time units of the paper's normalized time): 1000 steps, which
        // fmpy runs as declared.
        experiment: DefaultExperiment::from_array([0.0, 1.0, 1e-8, 0.001]),
        equations_html: EQUATIONS,
        exact_derivatives: true,
    };

    fn declare(t: &mut Table) -> Refs {
        let x: [RealRef; 4] = t.array(|i| {
            let (n, u, d) = STATES[i];
            Variable::output(n, d).unit(u)
        });
        let x_block = t.states(x);
        let f_d = t.add(
            Variable::output(
                "F_d",
                "disturbance force actually applied: exosystem + F_ext",
            )
            .unit(units::N),
        );
        let torque = t.add(Variable::input("N", 0.0, "torque on the rotor").unit(units::N_M));
        let f_ext = t.add(
            Variable::input(
                "F_ext",
                0.0,
                "external force on the cart, added to the exosystem's",
            )
            .unit(units::N),
        );
        t.depends_on(f_d, &[f_ext]);
        let pp = physical_params();
        let params: [RealRef; 5] = t.array(|i| {
            let (n, v, u, d) = pp[i];
            Variable::parameter(n, v, d).positive().unit(u)
        });
        let x0: [RealRef; 4] = t.array(|i| {
            let (n, u, d) = STATES[i];
            Variable::parameter(format!("{n}0"), 0.0, &format!("initial {d}")).unit(u)
        });
        // The paper's default disturbance (case 1, in normalized units) mapped to SI with
        // the benchmark's parameters: omega in rad/s, amplitudes in N.
        let rp = RtacParams::default();
        let exo = ExoRefs::declare(
            t,
            &ExoUnits {
                omega_scale: rp.omega_n(),
                force_scale: rp.force_scale(),
                force_unit: Some(units::N),
            },
        );
        Refs {
            x,
            x_block,
            f_d,
            torque,
            f_ext,
            params,
            x0,
            exo,
        }
    }

    fn build(r: &Refs, v: &Values, _warnings: &mut Vec<String>) -> Result<Self, String> {
        let p = RtacParams::from_array(r.params.map(|vr| v.r(vr)));
        p.validate("").map_err(|e| e.to_string())?;
        let exo = r.exo.exosystem(v)?;
        let x0 = r.x0.map(|vr| v.r(vr));
        if let Some(i) = x0.iter().position(|v| !v.is_finite()) {
            return Err(
                ParamError::new(format!("{}0", STATES[i].0), x0[i], "a finite number").to_string(),
            );
        }
        r.x_block.check("q..theta_dot", 0..4)?;
        r.exo.w_block.check("w", 4..4 + Exosystem::N_STATES)?;
        Ok(RtacPlantFmu {
            p,
            exo,
            x0,
            refs: *r,
        })
    }

    fn initial_state(&self, t: f64, _v: &Values, x: &mut [f64]) {
        x[..4].copy_from_slice(&self.x0);
        self.exo.state_at(t, &mut x[4..4 + Exosystem::N_STATES]);
    }

    tora_binding::forward_to_exosystem!(|s| (s.exo, 4..4 + Exosystem::N_STATES));

    /// The benchmark's equations solved for the accelerations; F_d = exosystem + F_ext.
    fn eval<S: Scalar>(&self, p: &mut Point<'_, S>) {
        let (torque, f_ext) = (p.input(self.refs.torque), p.input(self.refs.f_ext));
        if p.wants_derivatives() {
            let (x, dx) = p.x_dx();
            let (xc, w) = x.split_at(4);
            let (dxc, dw) = dx.split_at_mut(4);
            let force = self.exo.output(w) + f_ext;
            physical_derivatives(&self.p, xc, torque, force, dxc);
            self.exo.derivatives(w, dw);
        }
        if p.wants_outputs() {
            let f = self.exo.output(&p.x()[4..]) + f_ext;
            p.output(self.refs.f_d, f);
        }
    }
}

#[cfg(feature = "fmi2")]
fmi2_export::bind_model!(RtacPlantFmu);
#[cfg(feature = "fmi3")]
fmi3_export::bind_model!(RtacPlantFmu);
