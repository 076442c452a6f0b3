//! The ASD tracking controller of Theorem 5 (eq. RTACmodelcontroller) bound to the FMI 2.0
//! layer. Inputs are the measured plant state and the reference; the output u has direct
//! feedthrough from them and is computed from the current inputs when read.

use fmu_core::{
    About, Check, DefaultExperiment, Model, Point, Scalar, StateBlock, Table, Values, Variable,
    units,
};
use tora_fmu::controller::{
    self, Controller, ControllerParams, Rig, RigNames, RigRefs, b_warning, rig,
};
use tora_fmu::rtac::v_of_u;
use tora_fmu::{DEFAULT_EXPERIMENT, MAX_FREQ};

const HALF_PI: f64 = core::f64::consts::FRAC_PI_2;

/// The value references the table hands out (declaration order).
#[derive(Debug, Clone, Copy)]
pub struct Refs {
    /// The measured plant state x1..x4 (inputs).
    pub x: [u32; 4],
    pub r: u32,
    pub u: u32,
    pub f_d_hat: u32,
    pub e_p: u32,
    pub y_p: u32,
    /// x_s hat: outputs that are also states.
    pub x_s: [u32; 4],
    pub v_p: u32,
    pub v_s: u32,
    pub eps: u32,
    pub a: u32,
    pub k: [u32; 4],
    pub l1: u32,
    pub l2: u32,
    pub b: u32,
    pub omega: [u32; MAX_FREQ],
    /// The disturbance observer's states w hat and x4 hat, the internal model's xi.
    pub w_hat: [u32; 2 * MAX_FREQ],
    pub x4_hat: u32,
    pub xi: [u32; 1 + 2 * MAX_FREQ],
    /// The state blocks, checked against the controller's offsets (controller::W_HAT, ...).
    pub blocks: Blocks,
    /// Integer.
    pub n_freq: u32,
    /// The rig: sampling, torque limit, sensors.
    pub rig: RigRefs,
    /// The dimensionless torque v that u stands for (output).
    pub v: u32,
}

/// The rig's names in this FMU.
const RIG_NAMES: RigNames = RigNames {
    limit: "u_max",
    limit_per_v: 1.0,
    sensors: ["x1", "x2", "x3", "x4"],
};

/// Where the controller's states sit in the state vector.
#[derive(Debug, Clone, Copy)]
pub struct Blocks {
    pub w_hat: StateBlock<{ 2 * MAX_FREQ }>,
    pub x4_hat: StateBlock<1>,
    pub xi: StateBlock<{ 1 + 2 * MAX_FREQ }>,
    pub x_s: StateBlock<4>,
}

impl Blocks {
    /// Err unless each block sits where the controller's equations read it.
    fn check(&self) -> Result<(), String> {
        use controller::{N_STATES, W_HAT, X4_HAT, XI, XS_HAT};
        self.w_hat.check("w_hat", W_HAT..X4_HAT)?;
        self.x4_hat.check("x4_hat", X4_HAT..XI)?;
        self.xi.check("xi", XI..XS_HAT)?;
        self.x_s.check("x_s", XS_HAT..N_STATES)
    }
}

pub struct CtrlFmu {
    ctrl: Controller,
    r: Refs,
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
        let xu = [None, None, Some(units::RAD), Some(units::RAD_PER_S)];
        let x: [u32; 4] =
            t.array(|i| Variable::input(format!("x{}", i + 1), 0.0, xd[i]).unit_if(xu[i]));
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
        let x_s: [u32; 4] = t.array(|i| {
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
                d.omega[i],
                &format!("internal-model frequency {} (> 0, not 1)", i + 1),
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
        // The derivatives in the controller's state order, checked when it is built.
        let blocks = Blocks {
            w_hat: t.states(w_hat),
            x4_hat: t.states([x4_hat]),
            xi: t.states(xi),
            x_s: t.states(x_s),
        };
        let n_freq = t.add(Variable::int_parameter(
            "n_freq",
            d.n_freq as i32,
            0,
            MAX_FREQ as i32,
            "number of internal-model frequencies",
        ));
        let v = t.add(
            Variable::output(
                "v",
                "the dimensionless torque u stands for: (1 - eps^2 cos^2 x3) u - eps cos x3 (x1 - eps sin x3 (1 + x4^2)) (RTAC-NOTES.md)",
            )
            .depends_on(&inputs),
        );
        let sample_period = t.add(
            Variable::parameter(
                "sample_period",
                0.0,
                "0: continuous (the paper's); > 0: the controller samples x1..x4 and r at t_start + k sample_period and holds u in between",
            )
            .min(0.0),
        );
        let limit = t.add(
            Variable::parameter(
                "u_max",
                0.0,
                "limit on the dimensionless torque |v| that u stands for; 0: no limit",
            )
            .min(0.0),
        );
        let anti_windup = t.add(Variable::bool_parameter(
            "anti_windup",
            true,
            "with u_max: the observers see the applied control and the internal model's integrator tracks the limit (back-calculation); false: plain clipping",
        ));
        let noise_sigma: [u32; 4] = t.array(|i| {
            Variable::parameter(
                format!("noise_sigma[{}]", i + 1),
                0.0,
                &format!(
                    "standard deviation of Gaussian noise on the measured x{} at each sample",
                    i + 1
                ),
            )
            .min(0.0)
            .unit_if(xu[i])
        });
        let quantization: [u32; 4] = t.array(|i| {
            Variable::parameter(
                format!("quantization[{}]", i + 1),
                0.0,
                &format!("quantization step of the measured x{} (0: none)", i + 1),
            )
            .min(0.0)
            .unit_if(xu[i])
        });
        let noise_seed = t.add(Variable::int_parameter(
            "noise_seed",
            1,
            0,
            i32::MAX,
            "seed of the sensor noise (ChaCha8; sample k draws from stream k)",
        ));
        Refs {
            x,
            r,
            u,
            f_d_hat,
            e_p,
            y_p,
            x_s,
            v_p,
            v_s,
            eps,
            a,
            k,
            l1,
            l2,
            b,
            omega,
            w_hat,
            x4_hat,
            xi,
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
            v,
        }
    }

    fn build(r: &Refs, v: &Values, warnings: &mut Vec<String>) -> Result<Self, String> {
        let n = v.i(r.n_freq);
        let n_freq = usize::try_from(n)
            .map_err(|_| format!("n_freq = {n} is not allowed: an integer in 0..{MAX_FREQ}"))?;
        let mut omega = [0.0; MAX_FREQ];
        for (i, w) in omega.iter_mut().enumerate() {
            *w = v.r(r.omega[i]);
        }
        let b = v.r(r.b);
        let p = ControllerParams {
            eps: v.r(r.eps),
            a: v.r(r.a),
            k: r.k.map(|vr| v.r(vr)),
            l1: v.r(r.l1),
            l2: v.r(r.l2),
            b: (b != 0.0).then_some(b),
            n_freq,
            omega,
        };
        r.blocks.check()?;
        let (ctrl, w) = Controller::new(p, v.r(r.r)).map_err(|e| e.to_string())?;
        let ctrl = (ctrl.with_rig(
            Rig::from_values(&r.rig, |vr| v.r(vr), |vr| v.b(vr), |vr| v.i(vr), 1.0),
            &RIG_NAMES,
        ))
        .map_err(|e| e.to_string())?;
        warnings.extend(w);
        Ok(CtrlFmu { ctrl, r: *r })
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

    /// The sensors read at sample k (noise, quantization), the control law evaluated
    /// there, its applied u and what it feeds the dynamics held until the next sample.
    fn sample(&self, s: &mut fmu_core::Sample<'_>) {
        let mut x = self.r.x.map(|vr| s.input(vr));
        self.ctrl.rig.measure(s.k, &mut x);
        let r = s.input(self.r.r);
        self.ctrl.hold(s.x, &x, r, s.d);
    }

    /// Theorem 5: the observers' and the internal model's derivatives with the plant state
    /// x and the reference r as inputs; u (eq. RTACmodelcontroller) and the signals.
    /// Sampled: the sample's x and r, and the control held.
    #[cfg_attr(target_os = "linux", unsafe(link_section = ".text.hot"))]
    fn eval<S: Scalar>(&self, p: &mut Point<'_, S>) {
        let (x, r, held) = match rig::held(p.discrete()) {
            Some((x, r, held)) => (x.map(S::from), S::from(r), Some(held)),
            None => (self.r.x.map(|vr| p.input(vr)), p.input(self.r.r), None),
        };
        if p.wants_derivatives() {
            let (z, dz) = p.x_dx();
            self.ctrl.derivatives_of(z, &x, r, held.as_ref(), dz);
        }
        if p.wants_outputs() {
            let s = self.ctrl.signals_of(p.x(), &x, r);
            let u = held.map_or(s.applied.u, |h| S::from(h.u));
            p.output(self.r.u, u);
            p.output(self.r.v, v_of_u(self.ctrl.d.p.eps, &x, u));
            p.output(self.r.f_d_hat, s.f_d_hat);
            p.output(self.r.e_p, s.e_p);
            p.output(self.r.y_p, s.x_p[2]);
            p.output(self.r.v_p, s.v_p);
            p.output(self.r.v_s, s.v_s);
        }
    }
}

#[cfg(feature = "fmi2")]
fmi2_export::bind_model!(CtrlFmu);
#[cfg(feature = "fmi3")]
fmi3_export::bind_model!(CtrlFmu);
