//! The paper's tracking controller (Theorem 5) behind the physical RTAC's interface: SI
//! measurements in, the rotor torque N [N.m] out. The normalization, the state and input
//! transformation and the time scaling of the controller's own dynamics are
//! `tora_fmu::rtac` (documentation/index.html shows them); the controller is the one of
//! the normalized FMU, unchanged.

use fmu_core::{
    About, Check, DefaultExperiment, Model, Point, Scalar, StateBlock, Table, Values, Variable,
    units,
};
use tora_fmu::controller::{
    self, Controller, ControllerParams, Rig, RigNames, RigRefs, b_warning, rig,
};
use tora_fmu::rtac::{RtacParams, to_paper_state, torque_of_u};
use tora_fmu::{MAX_FREQ, ParamError};

const HALF_PI: f64 = core::f64::consts::FRAC_PI_2;

#[derive(Debug, Clone, Copy)]
pub struct Refs {
    /// q, q_dot, theta, theta_dot (inputs).
    pub meas: [u32; 4],
    pub r: u32,
    pub torque: u32,
    pub u: u32,
    pub f_d_hat: u32,
    /// M, m, e, I, k of the nominal plant.
    pub params: [u32; 5],
    pub a: u32,
    pub k: [u32; 4],
    pub l1: u32,
    pub l2: u32,
    pub b: u32,
    pub omega: [u32; MAX_FREQ],
    pub blocks: [StateBlockAny; 4],
    pub n_freq: u32,
    pub rig: RigRefs,
}

/// A state block's place, whatever its length.
#[derive(Debug, Clone, Copy)]
pub struct StateBlockAny {
    pub start: usize,
    pub len: usize,
}

impl<const N: usize> From<StateBlock<N>> for StateBlockAny {
    fn from(b: StateBlock<N>) -> Self {
        StateBlockAny {
            start: b.start,
            len: N,
        }
    }
}

pub struct RtacCtrlFmu {
    ctrl: Controller,
    p: RtacParams,
    r: Refs,
}

const EQUATIONS: &str = include_str!("../equations.html");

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
        let d = ControllerParams::default();
        let rp = RtacParams::default();
        let meas: [u32; 4] = t.array(|i| {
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
        let params: [u32; 5] = t.array(|i| {
            let (n, v, un, desc) = pp[i];
            Variable::parameter(n, v, desc).min(0.0).unit(un)
        });
        let a = t.add(Variable::parameter("a", d.a, "filter constant a > 0 of e_p").min(0.0));
        let k: [u32; 4] = t.array(|i| {
            Variable::parameter(
                format!("K[{}]", i + 1),
                d.k[i],
                &format!("state feedback gain K{}", i + 1),
            )
        });
        let l1 =
            t.add(Variable::parameter("l1", d.l1, "disturbance observer gain l1 > 0").min(0.0));
        let l2 =
            t.add(Variable::parameter("l2", d.l2, "disturbance observer gain l2 > 0").min(0.0));
        let b = t.add(
            Variable::parameter(
                "b",
                0.0,
                "backstepping gain; 0 selects the paper's rule b = 0.75 * 2(1 - 2|r|/pi), recomputed when r changes",
            )
            .min(0.0),
        );
        let omega: [u32; MAX_FREQ] = t.array(|i| {
            Variable::parameter(
                format!("omega[{}]", i + 1),
                d.omega[i] * rp.omega_n(),
                &format!(
                    "internal-model frequency {} in rad/s (> 0, not sqrt(k/(M+m)))",
                    i + 1
                ),
            )
            .min(0.0)
            .unit(units::RAD_PER_S)
        });
        let w_hat: [u32; 2 * MAX_FREQ] = t.array(|i| {
            Variable::state(
                format!("w_hat[{}]", i + 1),
                &format!("disturbance observer state {}", i + 1),
            )
        });
        let x4_hat = t.add(Variable::state(
            "x4_hat",
            "disturbance observer estimate of x4",
        ));
        let xi: [u32; 1 + 2 * MAX_FREQ] = t.array(|i| {
            Variable::state(
                format!("xi[{}]", i + 1),
                &format!("internal model state {}", i + 1),
            )
        });
        let x_s: [u32; 4] = t.array(|i| {
            Variable::state(
                format!("x_s[{}]", i + 1),
                &format!("secondary state estimate {}", i + 1),
            )
        });
        let blocks = [
            t.states(w_hat).into(),
            t.states([x4_hat]).into(),
            t.states(xi).into(),
            t.states(x_s).into(),
        ];
        let n_freq = t.add(Variable::int_parameter(
            "n_freq",
            d.n_freq as i32,
            0,
            MAX_FREQ as i32,
            "number of internal-model frequencies",
        ));
        let sample_period = t.add(
            Variable::parameter(
                "sample_period",
                0.0,
                "0: continuous; > 0: the controller samples q, q_dot, theta, theta_dot and r at t_start + k sample_period and holds N in between",
            )
            .min(0.0)
            .unit(units::S),
        );
        let limit = t.add(
            Variable::parameter("N_max", 0.0, "torque limit |N| <= N_max; 0: no limit")
                .min(0.0)
                .unit(units::N_M),
        );
        let anti_windup = t.add(Variable::bool_parameter(
            "anti_windup",
            true,
            "with N_max: the observers see the applied torque and the internal model's integrator tracks the limit (back-calculation); false: plain clipping",
        ));
        let noise_sigma: [u32; 4] = t.array(|i| {
            let (n, u, _) = MEAS[i];
            Variable::parameter(
                format!("noise_sigma[{}]", i + 1),
                0.0,
                &format!("standard deviation of Gaussian noise on the measured {n} at each sample"),
            )
            .min(0.0)
            .unit(u)
        });
        let quantization: [u32; 4] = t.array(|i| {
            let (n, u, _) = MEAS[i];
            Variable::parameter(
                format!("quantization[{}]", i + 1),
                0.0,
                &format!("quantization step (resolution) of the measured {n}; 0: none"),
            )
            .min(0.0)
            .unit(u)
        });
        let noise_seed = t.add(Variable::int_parameter(
            "noise_seed",
            1,
            0,
            i32::MAX,
            "seed of the sensor noise (ChaCha8; sample k draws from stream k)",
        ));
        Refs {
            meas,
            r,
            torque,
            u,
            f_d_hat,
            params,
            a,
            k,
            l1,
            l2,
            b,
            omega,
            blocks,
            n_freq,
            rig: RigRefs {
                sample_period,
                limit,
                anti_windup,
                noise_sigma,
                quantization,
                noise_seed,
            },
        }
    }

    fn build(r: &Refs, v: &Values, warnings: &mut Vec<String>) -> Result<Self, String> {
        let p = RtacParams::from_array(r.params.map(|vr| v.r(vr)));
        p.validate("").map_err(|e| e.to_string())?;
        let wn = p.omega_n();
        let n = v.i(r.n_freq);
        let n_freq = usize::try_from(n)
            .map_err(|_| format!("n_freq = {n} is not allowed: an integer in 0..{MAX_FREQ}"))?;
        let mut omega = [0.0; MAX_FREQ];
        for (i, w) in omega.iter_mut().enumerate() {
            let si = v.r(r.omega[i]);
            // Remark 5 in physical terms: the paper's frequency 1 is the spring's.
            if i < n_freq && (si / wn - 1.0).abs() < 1e-6 {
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
            *w = si / wn;
        }
        let b = v.r(r.b);
        let cp = ControllerParams {
            eps: p.eps(),
            a: v.r(r.a),
            k: r.k.map(|vr| v.r(vr)),
            l1: v.r(r.l1),
            l2: v.r(r.l2),
            b: (b != 0.0).then_some(b),
            n_freq,
            omega,
        };
        use controller::{N_STATES, W_HAT, X4_HAT, XI, XS_HAT};
        let want = [W_HAT..X4_HAT, X4_HAT..XI, XI..XS_HAT, XS_HAT..N_STATES];
        for (blk, w) in r.blocks.iter().zip(want) {
            if (blk.start..blk.start + blk.len) != w {
                return Err(format!(
                    "internal error: a state block sits at {}, the controller reads {w:?}",
                    blk.start
                ));
            }
        }
        let (ctrl, w) = Controller::new(cp, v.r(r.r)).map_err(|e| e.to_string())?;
        let names = RigNames {
            limit: "N_max",
            limit_per_v: 1.0 / p.torque_scale(),
            sensors: ["q", "q_dot", "theta", "theta_dot"],
        };
        let ctrl = ctrl.with_rig(
            Rig::from_values(
                &r.rig,
                |vr| v.r(vr),
                |vr| v.b(vr),
                |vr| v.i(vr),
                names.limit_per_v,
            ),
            &names,
        );
        let ctrl = ctrl.map_err(|e| e.to_string())?;
        warnings.extend(w);
        Ok(RtacCtrlFmu { ctrl, p, r: *r })
    }

    fn check_real(r: &Refs, vr: u32, value: f64, current: &Values) -> Check {
        // Ranges (|r| < pi/2, ...) are the table's; only the rule that joins two variables
        // is here: a new reference may leave an explicitly set b above Theorem 3's bound.
        Check::warn_if(
            (vr == r.r)
                .then(|| b_warning(current.r(r.b), current.r(r.r), value))
                .flatten(),
        )
    }

    fn initial_state(&self, _t: f64, _v: &Values, z: &mut [f64]) {
        self.ctrl.initial_state(z);
    }

    fn active_states(&self, active: &mut [bool]) {
        self.ctrl.active_states(active);
    }

    fn sample_period(&self) -> Option<f64> {
        self.ctrl.sample_period()
    }

    fn discrete_len(&self) -> usize {
        self.ctrl.discrete_len()
    }

    /// The sensors read at sample k (noise and quantization in SI), mapped to the
    /// paper's x; the control law there, held until the next sample.
    fn sample(&self, s: &mut fmu_core::Sample<'_>) {
        let mut q = self.r.meas.map(|vr| s.input(vr));
        self.ctrl.rig.measure(s.k, &mut q);
        let mut x = [0.0; 4];
        to_paper_state(&self.p, &q, &mut x);
        self.ctrl.hold(s.x, &x, s.input(self.r.r), s.d);
    }

    /// The measurements mapped to the paper's x, the controller's derivatives in t
    /// (omega_n times those in tau), u mapped to the torque. Sampled: the sample's x and
    /// r, and the control held.
    fn eval<S: Scalar>(&self, p: &mut Point<'_, S>) {
        let held = rig::held(p.discrete());
        let (x, r) = match &held {
            Some((x, r, _)) => (x.map(S::from), S::from(*r)),
            None => {
                let q = self.r.meas.map(|vr| p.input(vr));
                let mut x = [S::from(0.0); 4];
                to_paper_state(&self.p, &q, &mut x);
                (x, p.input(self.r.r))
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
            let mut torque = torque_of_u(&self.p, &x, u);
            if let Some(v_max) = self.ctrl.rig.v_max {
                // The limit is exact: the map through v and back may round past it.
                let n_max = v_max / self.p.torque_scale();
                if torque.re().abs() > n_max {
                    torque = S::from(n_max.copysign(torque.re()));
                }
            }
            p.output(self.r.torque, torque);
            p.output(self.r.u, u);
            p.output(self.r.f_d_hat, s.f_d_hat * (1.0 / self.p.force_scale()));
        }
    }
}

#[cfg(feature = "fmi2")]
fmi2_export::bind_model!(RtacCtrlFmu);
#[cfg(feature = "fmi3")]
fmi3_export::bind_model!(RtacCtrlFmu);
