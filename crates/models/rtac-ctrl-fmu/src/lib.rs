//! The paper's tracking controller (Theorem 5) behind the physical RTAC's interface: SI
//! measurements in, the rotor torque N [N.m] out. The normalization, the state and input
//! transformation and the time scaling of the controller's own dynamics are
//! `tora_fmu::rtac` (documentation/index.html shows them); the controller is the one of
//! the normalized FMU, unchanged.

use fmu_core::{
    About, Check, DefaultExperiment, Model, Point, RealRef, Scalar, Table, Values, Variable, units,
};
use tora_binding::ctrl::RigRefs;
use tora_binding::ctrl::{self, ControllerRefs, RigDecl};
use tora_fmu::ParamError;
use tora_fmu::controller::{Controller, rig};
use tora_fmu::rtac::{RtacParams, to_paper_state, torque_of_u_with};

const HALF_PI: f64 = core::f64::consts::FRAC_PI_2;

#[derive(Debug, Clone, Copy)]
pub struct Refs {
    /// q, q_dot, theta, theta_dot (inputs).
    pub meas: [RealRef; 4],
    /// The reference r for y = x3.
    pub reference: RealRef,
    pub torque: RealRef,
    pub u: RealRef,
    pub f_d_hat: RealRef,
    /// M, m, e, I, k of the nominal plant.
    pub params: [RealRef; 5],
    /// The gains, the internal model and the controller's states.
    pub ctrl: ControllerRefs,
    pub rig: RigRefs,
}

/// A state block's place, whatever its length.
pub struct RtacCtrlFmu {
    ctrl: Controller,
    p: RtacParams,
    refs: Refs,
}

const EQUATIONS: &str = include_str!("../equations.html");

/// How the rig's parameters are declared in this FMU (SI units).
const RIG: RigDecl = RigDecl {
    sensors: [
        (MEAS[0].0, Some(MEAS[0].1)),
        (MEAS[1].0, Some(MEAS[1].1)),
        (MEAS[2].0, Some(MEAS[2].1)),
        (MEAS[3].0, Some(MEAS[3].1)),
    ],
    time: Some(units::S),
    held: "N",
    limit: (
        "N_max",
        "torque limit |N| <= N_max; 0: no limit",
        Some(units::N_M),
    ),
    applied: "torque",
};

const MEAS: [(&str, fmu_core::Unit, &str); 4] = [
    ("q", units::M, "measured cart position"),
    ("q_dot", units::M_PER_S, "measured cart velocity"),
    ("theta", units::RAD, "measured rotor angle"),
    (
        "theta_dot",
        units::RAD_PER_S,
        "measured rotor angular velocity",
    ),
];

impl Model for RtacCtrlFmu {
    type Refs = Refs;

    const ABOUT: About = About {
        model_name: "rtac_ctrl",
        model_identifier: env!("CARGO_CRATE_NAME"),
        description: "Additive-state-decomposition tracking controller (Quan & Cai, Theorem 5) for the physical RTAC: SI measurements in, torque out",
        version: env!("CARGO_PKG_VERSION"),
        experiment: DefaultExperiment::from_array([0.0, 1.0, 1e-8, 0.001]),
        equations_html: EQUATIONS,
        exact_derivatives: true,
    };

    fn declare(t: &mut Table) -> Refs {
        let rp = RtacParams::default();
        let meas: [RealRef; 4] = t.array(|i| {
            let (n, u, desc) = MEAS[i];
            Variable::input(n, 0.0, desc).unit(u)
        });
        let r = t.add(
            Variable::input("r", 0.5, "reference for the rotor angle theta, |r| < pi/2")
                .open_range(-HALF_PI, HALF_PI)
                .unit(units::RAD),
        );
        let inputs = [meas[0], meas[1], meas[2], meas[3], r];
        let torque = t.add(
            Variable::output(
                "N",
                "torque on the rotor: the paper's u through the inverse input transformation",
            )
            .unit(units::N_M)
            .depends_on(&inputs),
        );
        let u = t.add(
            Variable::output(
                "u",
                "the paper's control u (normalized, transformed), eq. (RTACmodelcontroller)",
            )
            .depends_on(&inputs),
        );
        let f_d_hat = t.add(
            Variable::output("F_d_hat", "disturbance force estimate, in N (Theorem 1)")
                .unit(units::N),
        );
        let pp = [
            ("M", rp.m_cart, units::KG, "cart mass of the nominal plant"),
            (
                "m",
                rp.m_rotor,
                units::KG,
                "rotor mass of the nominal plant",
            ),
            (
                "e",
                rp.e,
                units::M,
                "eccentricity of the nominal plant's rotor",
            ),
            (
                "I",
                rp.inertia,
                units::KG_M2,
                "rotor inertia of the nominal plant",
            ),
            (
                "k",
                rp.k,
                units::N_PER_M,
                "spring constant of the nominal plant",
            ),
        ];
        let params: [RealRef; 5] = t.array(|i| {
            let (n, v, un, desc) = pp[i];
            Variable::parameter(n, v, desc).min(0.0).unit(un)
        });
        let ctrl =
            ControllerRefs::declare(t, rp.omega_n(), " in rad/s (> 0, not sqrt(k/(M+m)))", |t| {
                t.array(|i| {
                    Variable::state(
                        format!("x_s[{}]", i + 1),
                        &format!("secondary state estimate {}", i + 1),
                    )
                })
            });
        let rig = ctrl::declare_rig(t, &RIG);
        Refs {
            meas,
            reference: r,
            torque,
            u,
            f_d_hat,
            params,
            ctrl,
            rig,
        }
    }

    fn build(r: &Refs, v: &Values, warnings: &mut Vec<String>) -> Result<Self, String> {
        let p = RtacParams::from_array(r.params.map(|vr| v.r(vr)));
        p.validate("").map_err(|e| e.to_string())?;
        let wn = p.omega_n();
        let cp = r.ctrl.params(v, p.eps(), |i, used, si| {
            // Remark 5 in physical terms: the paper's frequency 1 is the spring's.
            if used && (si / wn - 1.0).abs() < 1e-6 {
                return Err(ParamError::new(
                    format!("omega[{}]", i + 1),
                    si,
                    format!(
                        "any frequency but the spring's natural frequency sqrt(k/(M+m)) = {wn} rad/s \
                         (the paper's frequency 1: Proposition 1, Remark 5)"
                    ),
                )
                .to_string());
            }
            Ok(si / wn)
        })?;
        let ctrl = ctrl::build_controller(
            cp,
            v.r(r.reference),
            (&r.rig, &RIG, 1.0 / p.torque_scale()),
            v,
            warnings,
        )?;
        Ok(RtacCtrlFmu { ctrl, p, refs: *r })
    }

    fn check_real(r: &Refs, vr: RealRef, value: f64, current: &Values) -> Check {
        ctrl::check_reference(r.ctrl.b, r.reference, vr, value, current)
    }

    tora_binding::forward_to_controller!();

    /// The sensors read at sample k (noise and quantization in SI), mapped to the
    /// paper's x; the control law there, held until the next sample.
    fn sample(&self, s: &mut fmu_core::Sample<'_>) {
        let mut q = self.refs.meas.map(|vr| s.input(vr));
        self.ctrl.rig.measure(s.k, &mut q);
        let mut x = [0.0; 4];
        to_paper_state(&self.p, &q, &mut x);
        self.ctrl.hold(s.x, &x, s.input(self.refs.reference), s.d);
    }

    /// The measurements mapped to the paper's x, the controller's derivatives in t
    /// (omega_n times those in tau), u mapped to the torque. Sampled: the sample's x and
    /// r, and the control held.
    fn eval<S: Scalar>(&self, p: &mut Point<'_, S>) {
        let held = rig::held(p.discrete());
        let (x, r) = match &held {
            Some((x, r, _)) => (x.map(S::from), S::from(*r)),
            None => {
                let q = self.refs.meas.map(|vr| p.input(vr));
                let mut x = [S::from(0.0); 4];
                to_paper_state(&self.p, &q, &mut x);
                (x, p.input(self.refs.reference))
            }
        };
        if p.wants_derivatives() {
            let (z, dz) = p.x_dx();
            let h = held.as_ref().map(|(_, _, h)| h);
            self.ctrl.derivatives_of(z, &x, r, h, dz);
            let wn = self.p.omega_n();
            for d in dz.iter_mut() {
                *d *= wn;
            }
        }
        if p.wants_outputs() {
            let s = self.ctrl.signals_of(p.x(), &x, r);
            let u = held.map_or(s.applied.u, |(_, _, h)| S::from(h.u));
            let torque = torque_of_u_with(&self.p, s.sin_cos_y, &x, u);
            p.output(self.refs.torque, self.ctrl.rig.clip_reported(torque));
            p.output(self.refs.u, u);
            p.output(self.refs.f_d_hat, s.f_d_hat * (1.0 / self.p.force_scale()));
        }
    }
}

#[cfg(feature = "fmi2")]
fmi2_export::bind_model!(RtacCtrlFmu);
#[cfg(feature = "fmi3")]
fmi3_export::bind_model!(RtacCtrlFmu);
