//! The TORA plant (eqs. RTACmodel1-4 with the exosystem of Assumption 2) bound to the
//! FMI 2.0 layer. Third-party masters connect by name: the names below are the interface.

use fmi2_export::{DefaultExperiment, Dual64, Model, ModelInfo, Unit, Values, Variable};
use tora_fmu::MAX_FREQ;
use tora_fmu::plant::{Exosystem, Plant, PlantParams};

pub const X: [u32; 4] = [0, 1, 2, 3];
pub const DER_X: [u32; 4] = [4, 5, 6, 7];
pub const Y: u32 = 8;
pub const F_D: u32 = 9;
pub const U: u32 = 10;
pub const F_EXT: u32 = 11;
pub const EPS: u32 = 12;
pub const X0: u32 = 13; // ..=16
pub const BIAS: u32 = 17;
pub const OMEGA: u32 = 18; // ..=25
pub const AMP: u32 = 26; // ..=33
pub const PHASE: u32 = 34; // ..=41
pub const W: u32 = 42; // ..=58
pub const DER_W: u32 = W + Exosystem::N_STATES as u32; // ..=75
/// Integer.
pub const N_FREQ: u32 = 0;

pub struct PlantFmu {
    plant: Plant,
}

/// The equations for documentation/index.html, kept as a file next to the crate.
const EQUATIONS: &str = include_str!("../equations.html");

impl Model for PlantFmu {
    fn info() -> ModelInfo {
        let mut v = Vec::new();
        let xd = [
            "cart position (normalised)",
            "cart velocity",
            "rotor angle",
            "rotor angular velocity",
        ];
        let units = [None, None, Some("rad"), Some("rad/s")];
        for i in 0..4 {
            let mut o = Variable::output(format!("x{}", i + 1), X[i], xd[i]);
            if let Some(u) = units[i] {
                o = o.unit(u);
            }
            v.push(o);
        }
        for i in 0..4 {
            v.push(Variable::derivative(
                format!("der(x{})", i + 1),
                DER_X[i],
                X[i],
                &format!("derivative of x{}", i + 1),
            ));
        }
        v.push(Variable::output("y", Y, "measured output y = x3").unit("rad"));
        v.push(
            Variable::output(
                "F_d",
                F_D,
                "disturbance force actually applied: exosystem + F_ext",
            )
            .depends_on(&[F_EXT]),
        );
        v.push(Variable::input("u", U, 0.0, "control torque on the rotor"));
        v.push(Variable::input(
            "F_ext",
            F_EXT,
            0.0,
            "external force added to the exosystem's F_d",
        ));
        v.push(
            Variable::parameter(
                "eps",
                EPS,
                0.2,
                "coupling 0 < eps < 1 between cart and rotor",
            )
            .open_range(0.0, 1.0),
        );
        for (i, unit) in units.iter().enumerate() {
            let mut p = Variable::parameter(
                format!("x0[{}]", i + 1),
                X0 + i as u32,
                0.0,
                &format!("initial x{}", i + 1),
            );
            if let Some(u) = unit {
                p = p.unit(u);
            }
            v.push(p);
        }
        v.push(Variable::parameter(
            "bias",
            BIAS,
            0.0,
            "constant part of the disturbance",
        ));
        let d = Exosystem::default();
        for i in 0..MAX_FREQ {
            let n = i + 1;
            v.push(
                Variable::parameter(
                    format!("omega[{n}]"),
                    OMEGA + i as u32,
                    d.omega[i],
                    &format!("frequency {n} of F_d"),
                )
                .min(0.0)
                .unit("rad/s"),
            );
        }
        for i in 0..MAX_FREQ {
            let n = i + 1;
            v.push(
                Variable::parameter(
                    format!("amp[{n}]"),
                    AMP + i as u32,
                    d.amp[i],
                    &format!("amplitude {n} of F_d"),
                )
                .min(0.0),
            );
        }
        for i in 0..MAX_FREQ {
            let n = i + 1;
            v.push(
                Variable::parameter(
                    format!("phase[{n}]"),
                    PHASE + i as u32,
                    d.phase[i],
                    &format!("phase {n} of F_d"),
                )
                .unit("rad"),
            );
        }
        // Nominals at the default parameters (fmi2GetNominalsOfContinuousStates gives the
        // built model's: |bias| and amp_i, NOTES.md item 11's scales).
        let mut nominal = [1.0; Exosystem::N_STATES];
        d.nominals(&mut nominal);
        for (k, nom) in nominal.iter().enumerate() {
            let what = if k == 0 {
                "bias state".to_string()
            } else {
                format!("state {} of frequency {}", 2 - k % 2, k.div_ceil(2))
            };
            let mut s = Variable::state(
                format!("w[{}]", k + 1),
                W + k as u32,
                &format!("exosystem {what}"),
            );
            if *nom != 1.0 {
                s = s.nominal(*nom);
            }
            v.push(s);
        }
        for k in 0..Exosystem::N_STATES {
            let n = k + 1;
            v.push(Variable::derivative(
                format!("der(w[{n}])"),
                DER_W + k as u32,
                W + k as u32,
                &format!("derivative of w[{n}]"),
            ));
        }
        v.push(Variable::int_parameter(
            "n_freq",
            N_FREQ,
            1,
            0,
            MAX_FREQ as i32,
            "number of active disturbance frequencies",
        ));
        ModelInfo {
            model_name: "tora_plant",
            model_identifier: "tora_plant",
            description: "TORA / RTAC benchmark plant with a sinusoidal disturbance exosystem (Quan & Cai)",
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

    fn build(v: &Values, _warnings: &mut Vec<String>) -> Result<Self, String> {
        let mut exo = Exosystem {
            bias: v.r(BIAS),
            n_freq: 0,
            ..Exosystem::default()
        };
        let n = v.i(N_FREQ);
        exo.n_freq = usize::try_from(n)
            .map_err(|_| format!("n_freq = {n} is not allowed: an integer in 0..{MAX_FREQ}"))?;
        for i in 0..MAX_FREQ {
            exo.omega[i] = v.r(OMEGA + i as u32);
            exo.amp[i] = v.r(AMP + i as u32);
            exo.phase[i] = v.r(PHASE + i as u32);
        }
        let x0 = [v.r(X0), v.r(X0 + 1), v.r(X0 + 2), v.r(X0 + 3)];
        let plant = Plant::new(PlantParams {
            eps: v.r(EPS),
            x0,
            exo,
        })
        .map_err(|e| e.to_string())?;
        Ok(PlantFmu { plant })
    }

    fn initial_state(&self, t: f64, _v: &Values, x: &mut [f64]) {
        self.plant.initial_state_at(t, x);
    }

    /// The exosystem is linear with a known flow: exact in Co-Simulation (no drift of
    /// F_d's amplitude or phase at any step or tolerance).
    fn exact_states(&self, exact: &mut [bool]) {
        for i in self.plant.exosystem_states() {
            if let Some(e) = exact.get_mut(i) {
                *e = true;
            }
        }
    }

    fn exact_flow(&self, t: f64, x: &mut [f64]) {
        self.plant
            .p
            .exo
            .state_at(t, &mut x[self.plant.exosystem_states()]);
    }

    fn nominals(&self, nominal: &mut [f64]) {
        self.plant
            .p
            .exo
            .nominals(&mut nominal[self.plant.exosystem_states()]);
    }

    fn derivatives(&self, _t: f64, x: &[f64], v: &Values, dx: &mut [f64]) {
        self.plant.derivatives(x, v.r(U), v.r(F_EXT), dx);
    }

    fn active_states(&self, active: &mut [bool]) {
        self.plant.active_states(active);
    }

    fn outputs(&self, _t: f64, x: &[f64], v: &mut Values) {
        v.set_r(Y, x[2]);
        let f = self.plant.disturbance(x, v.r(F_EXT));
        v.set_r(F_D, f);
    }

    /// The same equations in dual numbers (exact derivatives): inputs (u, F_ext), outputs
    /// (x1, x2, x3, x4, y, F_d), the table's order (checked by a test).
    fn eval_dual(
        &self,
        _t: Dual64,
        x: &[Dual64],
        u: &[Dual64],
        _v: &Values,
        dx: &mut [Dual64],
        y: &mut [Dual64],
    ) {
        let (torque, f_ext) = (u[0], u[1]);
        self.plant.derivatives(x, torque, f_ext, dx);
        y[..4].copy_from_slice(&x[..4]);
        y[4] = x[2];
        y[5] = self.plant.disturbance(x, f_ext);
    }
}

fmi2_export::bind_model!(PlantFmu);
