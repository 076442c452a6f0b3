//! The ASD tracking controller of Theorem 5 (eq. RTACmodelcontroller) bound to the FMI
//! layer (fmu-core, exported by the FMI 2.0 and 3.0 shells). Inputs are the measured plant
//! state and the reference; the output u has direct feedthrough from them and is computed
//! from the current inputs when read.

use fmu_core::{
    About, Check, DefaultExperiment, Model, Point, RealRef, Scalar, Table, Values, Variable, units,
};
use tora_binding::ctrl::RigRefs;
use tora_binding::ctrl::{self, ControllerRefs, RigDecl};
use tora_fmu::DEFAULT_EXPERIMENT;
use tora_fmu::controller::{Controller, ControllerParams, rig};
use tora_fmu::rtac::v_of_u_with;

const HALF_PI: f64 = core::f64::consts::FRAC_PI_2;

/// The value references the table hands out (declaration order).
#[derive(Debug, Clone, Copy)]
pub struct Refs {
    /// The measured plant state x1..x4 (inputs).
    pub x: [RealRef; 4],
    /// The reference r for y = x3.
    pub reference: RealRef,
    pub u: RealRef,
    pub f_d_hat: RealRef,
    pub e_p: RealRef,
    pub y_p: RealRef,
    /// x_s hat: outputs that are also states.
    pub x_s: [RealRef; 4],
    pub v_p: RealRef,
    pub v_s: RealRef,
    pub eps: RealRef,
    /// The gains, the internal model and the controller's states.
    pub ctrl: ControllerRefs,
    /// The rig: sampling, torque limit, sensors.
    pub rig: RigRefs,
    /// The dimensionless torque v that u stands for (output).
    pub v: RealRef,
}

/// The units of the measured x (x1, x2 are dimensionless in the paper's normalization).
const X_UNITS: [Option<fmu_core::Unit>; 4] = [None, None, Some(units::RAD), Some(units::RAD_PER_S)];

/// How the rig's parameters are declared in this FMU (time is the paper's, dimensionless).
const RIG: RigDecl = RigDecl {
    sensors: [
        ("x1", X_UNITS[0]),
        ("x2", X_UNITS[1]),
        ("x3", X_UNITS[2]),
        ("x4", X_UNITS[3]),
    ],
    time: None,
    held: "u",
    limit: (
        "u_max",
        "limit on the dimensionless torque |v| that u stands for; 0: no limit",
        None,
    ),
    applied: "control",
};

pub struct CtrlFmu {
    ctrl: Controller,
    refs: Refs,
}

/// The equations for documentation/index.html, kept as a file next to the crate.
const EQUATIONS: &str = include_str!("../equations.html");

impl Model for CtrlFmu {
    type Refs = Refs;

    const ABOUT: About = About {
        model_name: "tora_ctrl",
        // The cdylib's name ([lib] in Cargo.toml), as FMI requires of the binary: written once.
        model_identifier: env!("CARGO_CRATE_NAME"),
        description: "Additive-state-decomposition tracking controller for the TORA (Quan & Cai, Theorem 5)",
        version: env!("CARGO_PKG_VERSION"),
        experiment: DefaultExperiment::from_array(DEFAULT_EXPERIMENT),
        equations_html: EQUATIONS,
        exact_derivatives: true,
    };

    fn declare(t: &mut Table) -> Refs {
        let d = ControllerParams::default();
        let xd = [
            "measured cart position x1",
            "measured cart velocity x2",
            "measured rotor angle x3",
            "measured rotor rate x4",
        ];
        let x: [RealRef; 4] =
            t.array(|i| Variable::input(format!("x{}", i + 1), 0.0, xd[i]).unit_if(X_UNITS[i]));
        let r = t.add(
            Variable::input("r", 0.5, "reference for y = x3, |r| < pi/2")
                .open_range(-HALF_PI, HALF_PI)
                .unit(units::RAD),
        );
        let inputs = [x[0], x[1], x[2], x[3], r];
        let u = t.add(
            Variable::output("u", "control torque, eq. (RTACmodelcontroller)").depends_on(&inputs),
        );
        let f_d_hat = t.add(Variable::output(
            "F_d_hat",
            "disturbance estimate l1 C_d^T w_hat (Theorem 1)",
        ));
        let e_p = t.add(
            Variable::output(
                "e_p",
                "filtered tracking error (C + aB)^T x_p hat - r, eq. (definition)",
            )
            .depends_on(&inputs),
        );
        let y_p = t.add(
            Variable::output("y_p", "primary output: third component of x_p hat")
                .depends_on(&[x[2]])
                .unit(units::RAD),
        );
        let x_s: [RealRef; 4] = t.array(|i| {
            Variable::output(
                format!("x_s[{}]", i + 1),
                &format!("secondary state estimate x_s hat {} (Theorem 4)", i + 1),
            )
        });
        let v_p = t.add(
            Variable::output("v_p", "primary control v_p, eq. (controllerforpri)")
                .depends_on(&inputs),
        );
        let v_s = t.add(
            Variable::output("v_s", "secondary control v_s, eq. (RTAC_controlforsecon)")
                .depends_on(&inputs),
        );
        let eps = t.add(
            Variable::parameter(
                "eps",
                d.eps,
                "coupling 0 < eps < 1 assumed by the controller",
            )
            .open_range(0.0, 1.0),
        );
        let ctrl = ControllerRefs::declare(t, 1.0, " (> 0, not 1)", |_| x_s);
        let v = t.add(
            Variable::output(
                "v",
                "the dimensionless torque u stands for: (1 - eps^2 cos^2 x3) u - eps cos x3 (x1 - eps sin x3 (1 + x4^2)) (RTAC-NOTES.md)",
            )
            .depends_on(&inputs),
        );
        let rig = ctrl::declare_rig(t, &RIG);
        Refs {
            x,
            reference: r,
            u,
            f_d_hat,
            e_p,
            y_p,
            x_s,
            v_p,
            v_s,
            eps,
            ctrl,
            rig,
            v,
        }
    }

    fn build(r: &Refs, v: &Values, warnings: &mut Vec<String>) -> Result<Self, String> {
        let p = r.ctrl.params(v, v.r(r.eps), |_, _, w| Ok(w))?;
        let ctrl = ctrl::build_controller(p, v.r(r.reference), (&r.rig, &RIG, 1.0), v, warnings)?;
        Ok(CtrlFmu { ctrl, refs: *r })
    }

    fn check_real(r: &Refs, vr: RealRef, value: f64, current: &Values) -> Check {
        ctrl::check_reference(r.ctrl.b, r.reference, vr, value, current)
    }

    tora_binding::forward_to_controller!();

    /// The sensors read at sample k (noise, quantization), the control law evaluated
    /// there, its applied u and what it feeds the dynamics held until the next sample.
    fn sample(&self, s: &mut fmu_core::Sample<'_>) {
        let mut x = self.refs.x.map(|vr| s.input(vr));
        self.ctrl.rig.measure(s.k, &mut x);
        let r = s.input(self.refs.reference);
        self.ctrl.hold(s.x, &x, r, s.d);
    }

    /// Theorem 5: the observers' and the internal model's derivatives with the plant state
    /// x and the reference r as inputs; u (eq. RTACmodelcontroller) and the signals.
    /// Sampled: the sample's x and r, and the control held.
    #[cfg_attr(target_os = "linux", unsafe(link_section = ".text.hot"))]
    fn eval<S: Scalar>(&self, p: &mut Point<'_, S>) {
        let (x, r, held) = match rig::held(p.discrete()) {
            Some((x, r, held)) => (x.map(S::from), S::from(r), Some(held)),
            None => (
                self.refs.x.map(|vr| p.input(vr)),
                p.input(self.refs.reference),
                None,
            ),
        };
        if p.wants_derivatives() {
            let (z, dz) = p.x_dx();
            self.ctrl.derivatives_of(z, &x, r, held.as_ref(), dz);
        }
        if p.wants_outputs() {
            let s = self.ctrl.signals_of(p.x(), &x, r);
            let u = held.map_or(s.applied.u, |h| S::from(h.u));
            p.output(self.refs.u, u);
            let v = v_of_u_with(self.ctrl.d.p.eps, s.sin_cos_y, &x, u);
            p.output(self.refs.v, self.ctrl.rig.clip_reported(v));
            p.output(self.refs.f_d_hat, s.f_d_hat);
            p.output(self.refs.e_p, s.e_p);
            p.output(self.refs.y_p, s.x_p[2]);
            p.output(self.refs.v_p, s.v_p);
            p.output(self.refs.v_s, s.v_s);
        }
    }
}

#[cfg(feature = "fmi2")]
fmi2_export::bind_model!(CtrlFmu);
#[cfg(feature = "fmi3")]
fmi3_export::bind_model!(CtrlFmu);
