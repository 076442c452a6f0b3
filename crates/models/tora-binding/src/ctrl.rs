//! The controller's pieces: tora_ctrl (the paper's normalized interface) and rtac_ctrl
//! (the physical RTAC's) differ in their inputs, outputs and units, not in the gains, the
//! internal model, the observers' states, the rig or the functions they hand to the
//! controller unchanged.

use fmu_core::{
    BooleanRef, Check, IntegerRef, RealRef, StateBlock, Table, Unit, Values, Variable, units,
};
use tora_fmu::MAX_FREQ;
use tora_fmu::controller::{self, Controller, ControllerParams, Rig, RigNames, b_warning};

/// The value references of the controller's gains, internal model and states.
#[derive(Debug, Clone, Copy)]
pub struct ControllerRefs {
    pub a: RealRef,
    pub k: [RealRef; 4],
    pub l1: RealRef,
    pub l2: RealRef,
    pub b: RealRef,
    pub omega: [RealRef; MAX_FREQ],
    /// The disturbance observer's states w hat and x4 hat, the internal model's xi.
    pub w_hat: [RealRef; 2 * MAX_FREQ],
    pub x4_hat: RealRef,
    pub xi: [RealRef; 1 + 2 * MAX_FREQ],
    /// The state blocks, checked against the controller's offsets (controller::W_HAT, ...).
    pub blocks: Blocks,
    /// Integer.
    pub n_freq: IntegerRef,
}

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
    pub fn check(&self) -> Result<(), String> {
        use controller::{N_STATES, W_HAT, X4_HAT, XI, XS_HAT};
        self.w_hat.check("w_hat", W_HAT..X4_HAT)?;
        self.x4_hat.check("x4_hat", X4_HAT..XI)?;
        self.xi.check("xi", XI..XS_HAT)?;
        self.x_s.check("x_s", XS_HAT..N_STATES)
    }
}

impl ControllerRefs {
    /// Declare, in this order: a, K, l1, l2, b, omega (the paper's frequencies times
    /// `omega_scale`, `omega_note` ending their description), the states w hat, x4 hat, xi,
    /// then x_s hat by `x_s` (the FMU's outputs or states), their derivatives in the
    /// controller's state order, and n_freq.
    pub fn declare(
        t: &mut Table,
        omega_scale: f64,
        omega_note: &str,
        x_s: impl FnOnce(&mut Table) -> [RealRef; 4],
    ) -> ControllerRefs {
        let d = controller::ControllerParams::default();
        let a = t.add(Variable::parameter("a", d.a, "filter constant a > 0 of e_p").positive());
        let k: [RealRef; 4] = t.array(|i| {
            Variable::parameter(
                format!("K[{}]", i + 1),
                d.k[i],
                &format!("state feedback gain K{}", i + 1),
            )
        });
        let l1 =
            t.add(Variable::parameter("l1", d.l1, "disturbance observer gain l1 > 0").positive());
        let l2 =
            t.add(Variable::parameter("l2", d.l2, "disturbance observer gain l2 > 0").positive());
        let b = t.add(
            Variable::parameter(
                "b",
                0.0,
                "backstepping gain; 0 selects the paper's rule b = 0.75 * 2(1 - 2|r|/pi), recomputed when r changes",
            )
            .min(0.0),
        );
        let omega: [RealRef; MAX_FREQ] = t.array(|i| {
            Variable::parameter(
                format!("omega[{}]", i + 1),
                d.omega[i] * omega_scale,
                &format!("internal-model frequency {}{omega_note}", i + 1),
            )
            .min(0.0)
            .unit(units::RAD_PER_S)
        });
        let w_hat: [RealRef; 2 * MAX_FREQ] = t.array(|i| {
            Variable::state(
                format!("w_hat[{}]", i + 1),
                &format!("disturbance observer state {}", i + 1),
            )
        });
        let x4_hat = t.add(Variable::state(
            "x4_hat",
            "disturbance observer estimate of x4",
        ));
        let xi: [RealRef; 1 + 2 * MAX_FREQ] = t.array(|i| {
            Variable::state(
                format!("xi[{}]", i + 1),
                &format!("internal model state {}", i + 1),
            )
        });
        let x_s = x_s(t);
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
        ControllerRefs {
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
        }
    }

    /// The controller's parameters from the values, with the FMU's `eps` and
    /// `omega_of(i, used, value)`: the paper's frequency i from the FMU's value (`used`:
    /// i < n_freq), or why it is refused.
    pub fn params(
        &self,
        v: &Values,
        eps: f64,
        omega_of: impl Fn(usize, bool, f64) -> Result<f64, String>,
    ) -> Result<ControllerParams, String> {
        let n = v.i(self.n_freq);
        let n_freq = usize::try_from(n)
            .map_err(|_| format!("n_freq = {n} is not allowed: an integer in 0..{MAX_FREQ}"))?;
        let mut omega = [0.0; MAX_FREQ];
        for (i, (w, vr)) in omega.iter_mut().zip(self.omega).enumerate() {
            *w = omega_of(i, i < n_freq, v.r(vr))?;
        }
        self.blocks.check()?;
        let b = v.r(self.b);
        Ok(ControllerParams {
            eps,
            a: v.r(self.a),
            k: self.k.map(|vr| v.r(vr)),
            l1: v.r(self.l1),
            l2: v.r(self.l2),
            b: (b != 0.0).then_some(b),
            n_freq,
            omega,
        })
    }
}

/// How an FMU names what its rig samples, holds and limits.
pub struct RigDecl {
    /// The measured inputs the sensors read, and their units.
    pub sensors: [(&'static str, Option<Unit>); 4],
    /// The unit of time (none for the paper's normalized time).
    pub time: Option<Unit>,
    /// The output the controller holds between samples.
    pub held: &'static str,
    /// The limit parameter: name, description, unit.
    pub limit: (&'static str, &'static str, Option<Unit>),
    /// What the observers see when the limit acts ("control", "torque").
    pub applied: &'static str,
}

impl RigDecl {
    /// The rig's names in messages, with the limit in the FMU's unit per unit of v.
    pub fn names(&self, limit_per_v: f64) -> RigNames {
        RigNames {
            limit: self.limit.0,
            limit_per_v,
            sensors: self.sensors.map(|(n, _)| n),
        }
    }
}

/// Where a controller FMU keeps the rig's parameters (Real but for the Boolean
/// `anti_windup` and the Integer `noise_seed`), shared by the controller FMUs.
#[derive(Debug, Clone, Copy)]
pub struct RigRefs {
    pub sample_period: RealRef,
    /// The torque limit in the FMU's unit (u_max on v, or N_max [N.m]).
    pub limit: RealRef,
    pub anti_windup: BooleanRef,
    pub noise_sigma: [RealRef; 4],
    pub quantization: [RealRef; 4],
    pub noise_seed: IntegerRef,
}

impl RigRefs {
    /// The rig the values set: `limit_per_v` is the limit's unit per unit of v (1 for
    /// u_max, the torque per unit of v for N_max); a limit of 0 is none, a negative seed 0.
    pub fn read(&self, v: &Values, limit_per_v: f64) -> Rig {
        let limit = v.r(self.limit);
        Rig {
            sample_period: v.r(self.sample_period),
            v_max: (limit != 0.0).then(|| limit / limit_per_v),
            limit: (limit != 0.0).then_some(limit),
            anti_windup: v.b(self.anti_windup),
            noise_sigma: self.noise_sigma.map(|r| v.r(r)),
            quantization: self.quantization.map(|r| v.r(r)),
            noise_seed: u64::try_from(v.i(self.noise_seed)).unwrap_or(0),
        }
    }
}

/// Declare the rig's parameters: sample_period, the limit, anti_windup, noise_sigma,
/// quantization, noise_seed.
pub fn declare_rig(t: &mut Table, r: &RigDecl) -> RigRefs {
    let sensors = r.sensors.map(|(n, _)| n).join(", ");
    let sample_period = t.add(
        Variable::parameter(
            "sample_period",
            0.0,
            &format!(
                "0: continuous; > 0: the controller samples {sensors} and r at t_start + k sample_period and holds {} in between",
                r.held
            ),
        )
        .min(0.0)
        .unit_if(r.time),
    );
    let (limit_name, limit_desc, limit_unit) = r.limit;
    let limit = t.add(
        Variable::parameter(limit_name, 0.0, limit_desc)
            .min(0.0)
            .unit_if(limit_unit),
    );
    let anti_windup = t.add(Variable::bool_parameter(
        "anti_windup",
        true,
        &format!(
            "with {limit_name}: the observers see the applied {} and the internal model's integrator tracks the limit (back-calculation); false: plain clipping",
            r.applied
        ),
    ));
    let noise_sigma: [RealRef; 4] = t.array(|i| {
        let (n, u) = r.sensors[i];
        Variable::parameter(
            format!("noise_sigma[{}]", i + 1),
            0.0,
            &format!("standard deviation of Gaussian noise on the measured {n} at each sample"),
        )
        .min(0.0)
        .unit_if(u)
    });
    let quantization: [RealRef; 4] = t.array(|i| {
        let (n, u) = r.sensors[i];
        Variable::parameter(
            format!("quantization[{}]", i + 1),
            0.0,
            &format!("quantization step (resolution) of the measured {n}; 0: none"),
        )
        .min(0.0)
        .unit_if(u)
    });
    let noise_seed = t.add(Variable::int_parameter(
        "noise_seed",
        1,
        0,
        i32::MAX,
        "seed of the sensor noise (ChaCha8; sample k draws from stream k)",
    ));
    RigRefs {
        sample_period,
        limit,
        anti_windup,
        noise_sigma,
        quantization,
        noise_seed,
    }
}

/// The controller of `p` for reference `r`, with the rig of the values (`limit_per_v`: the
/// FMU's limit unit per unit of v); its warnings are added to `warnings`.
pub fn build_controller(
    p: ControllerParams,
    r: f64,
    (rig, decl, limit_per_v): (&RigRefs, &RigDecl, f64),
    v: &Values,
    warnings: &mut Vec<String>,
) -> Result<Controller, String> {
    let names = decl.names(limit_per_v);
    let (ctrl, w) = Controller::new(p, r).map_err(|e| e.to_string())?;
    let rig = rig.read(v, names.limit_per_v);
    let ctrl = ctrl.with_rig(rig, &names).map_err(|e| e.to_string())?;
    warnings.extend(w);
    Ok(ctrl)
}

/// The rule that joins two variables (the ranges are the table's): a new reference `r`
/// may leave an explicitly set `b` above Theorem 3's bound.
#[inline]
pub fn check_reference(b: RealRef, r: RealRef, vr: RealRef, value: f64, current: &Values) -> Check {
    Check::warn_if(
        (vr == r)
            .then(|| b_warning(current.r(b), current.r(r), value))
            .flatten(),
    )
}

/// The `Model` functions a controller FMU hands to its field `ctrl` (a [`Controller`])
/// unchanged: the initial state, the active states, the sampling.
#[macro_export]
macro_rules! forward_to_controller {
    () => {
        fn initial_state(&self, _t: f64, _v: &$crate::fmu_core::Values, z: &mut [f64]) {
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
    };
}
