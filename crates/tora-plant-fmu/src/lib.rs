//! The TORA plant (eqs. RTACmodel1-4 with the exosystem of Assumption 2) bound to the
//! FMI 2.0 layer. Third-party masters connect by name: the names below are the interface.

use fmu_core::{
    About, DefaultExperiment, Model, Point, Scalar, StateBlock, Table, Values, Variable, units,
};
use tora_fmu::plant::{Exosystem, Plant, PlantParams};
use tora_fmu::{DEFAULT_EXPERIMENT, MAX_FREQ};

/// The value references the table hands out (declaration order).
#[derive(Debug, Clone, Copy)]
pub struct Refs {
    /// The states x1..x4, also outputs.
    pub x: [u32; 4],
    /// x1..x4 and w in the state vector, checked against the plant's offsets.
    pub x_block: StateBlock<4>,
    pub w_block: StateBlock<{ Exosystem::N_STATES }>,
    pub y: u32,
    pub f_d: u32,
    pub u: u32,
    pub f_ext: u32,
    pub eps: u32,
    pub x0: [u32; 4],
    pub bias: u32,
    pub omega: [u32; MAX_FREQ],
    pub amp: [u32; MAX_FREQ],
    pub phase: [u32; MAX_FREQ],
    /// The exosystem states w (Assumption 2's canonical form).
    pub w: [u32; Exosystem::N_STATES],
    /// Integer.
    pub n_freq: u32,
}

pub struct PlantFmu {
    plant: Plant,
    r: Refs,
}

/// The equations for documentation/index.html, kept as a file next to the crate.
const EQUATIONS: &str = include_str!("../equations.html");

/// The units of x1..x4 (x1, x2 are normalised).
const X_UNITS: [Option<fmi2_export::Unit>; 4] =
    [None, None, Some(units::RAD), Some(units::RAD_PER_S)];

impl Model for PlantFmu {
    type Refs = Refs;

    const ABOUT: About = About {
        model_name: "tora_plant",
        // The cdylib's name ([lib] in Cargo.toml), as FMI requires of the binary: written once.
        model_identifier: env!("CARGO_CRATE_NAME"),
        description: "TORA / RTAC benchmark plant with a sinusoidal disturbance exosystem (Quan & Cai)",
        version: env!("CARGO_PKG_VERSION"),
        experiment: DefaultExperiment::from_array(DEFAULT_EXPERIMENT),
        equations_html: EQUATIONS,
        exact_derivatives: true,
    };

    fn declare(t: &mut Table) -> Refs {
        let xd = [
            "cart position (normalised)",
            "cart velocity",
            "rotor angle",
            "rotor angular velocity",
        ];
        let x: [u32; 4] =
            t.array(|i| Variable::output(format!("x{}", i + 1), xd[i]).unit_if(X_UNITS[i]));
        let x_block = t.states(x);
        let y = t.add(Variable::output("y", "measured output y = x3").unit(units::RAD));
        // Declared before F_ext, on which it depends: the reference is known once F_ext
        // is in the table, so the dependency is filled in below.
        let f_d = t.add(Variable::output(
            "F_d",
            "disturbance force actually applied: exosystem + F_ext",
        ));
        let u = t.add(Variable::input("u", 0.0, "control torque on the rotor"));
        let f_ext = t.add(Variable::input(
            "F_ext",
            0.0,
            "external force added to the exosystem's F_d",
        ));
        t.depends_on(f_d, &[f_ext]);
        let eps = t.add(
            Variable::parameter("eps", 0.2, "coupling 0 < eps < 1 between cart and rotor")
                .open_range(0.0, 1.0),
        );
        let x0: [u32; 4] = t.array(|i| {
            Variable::parameter(
                format!("x0[{}]", i + 1),
                0.0,
                &format!("initial x{}", i + 1),
            )
            .unit_if(X_UNITS[i])
        });
        let bias = t.add(Variable::parameter(
            "bias",
            0.0,
            "constant part of the disturbance",
        ));
        let d = Exosystem::default();
        let omega: [u32; MAX_FREQ] = t.array(|i| {
            Variable::parameter(
                format!("omega[{}]", i + 1),
                d.omega[i],
                &format!("frequency {} of F_d", i + 1),
            )
            .min(0.0)
            .unit(units::RAD_PER_S)
        });
        let amp: [u32; MAX_FREQ] = t.array(|i| {
            Variable::parameter(
                format!("amp[{}]", i + 1),
                d.amp[i],
                &format!("amplitude {} of F_d", i + 1),
            )
            .min(0.0)
        });
        let phase: [u32; MAX_FREQ] = t.array(|i| {
            Variable::parameter(
                format!("phase[{}]", i + 1),
                d.phase[i],
                &format!("phase {} of F_d", i + 1),
            )
            .unit(units::RAD)
        });
        // Nominals at the default parameters (fmi2GetNominalsOfContinuousStates gives the
        // built model's: |bias| and amp_i, NOTES.md item 11's scales).
        let mut nominal = [1.0; Exosystem::N_STATES];
        d.nominals(&mut nominal);
        let w: [u32; Exosystem::N_STATES] = t.array(|k| {
            let what = if k == 0 {
                "bias state".to_string()
            } else {
                format!("state {} of frequency {}", 2 - k % 2, k.div_ceil(2))
            };
            let s = Variable::state(format!("w[{}]", k + 1), &format!("exosystem {what}"));
            if nominal[k] != 1.0 {
                s.nominal(nominal[k])
            } else {
                s
            }
        });
        let w_block = t.states(w);
        let n_freq = t.add(Variable::int_parameter(
            "n_freq",
            1,
            0,
            MAX_FREQ as i32,
            "number of active disturbance frequencies",
        ));
        Refs {
            x,
            x_block,
            w_block,
            y,
            f_d,
            u,
            f_ext,
            eps,
            x0,
            bias,
            omega,
            amp,
            phase,
            w,
            n_freq,
        }
    }

    fn build(r: &Refs, v: &Values, _warnings: &mut Vec<String>) -> Result<Self, String> {
        let exo = Exosystem::from_parts(
            v.r(r.bias),
            v.i(r.n_freq),
            r.omega.map(|vr| v.r(vr)),
            r.amp.map(|vr| v.r(vr)),
            r.phase.map(|vr| v.r(vr)),
        )
        .map_err(|e| e.to_string())?;
        let plant = Plant::new(PlantParams {
            eps: v.r(r.eps),
            x0: r.x0.map(|vr| v.r(vr)),
            exo,
        })
        .map_err(|e| e.to_string())?;
        r.x_block.check("x1..x4", 0..4)?;
        r.w_block.check("w", plant.exosystem_states())?;
        Ok(PlantFmu { plant, r: *r })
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

    /// A stage's derivatives read the exosystem only through F_d: its terms rotated back
    /// from the step's end.
    fn exact_stage(&self, t: f64, (t1, x1): (f64, &[f64]), x: &mut [f64]) {
        let w = self.plant.exosystem_states();
        self.plant
            .p
            .exo
            .output_states_from(t, (t1, &x1[w.clone()]), &mut x[w]);
    }

    fn nominals(&self, nominal: &mut [f64]) {
        self.plant
            .p
            .exo
            .nominals(&mut nominal[self.plant.exosystem_states()]);
    }

    fn active_states(&self, active: &mut [bool]) {
        self.plant.active_states(active);
    }

    /// Eqs. RTACmodel1-4 and the exosystem; y = x3 and F_d = C_d^T w + F_ext.
    #[cfg_attr(target_os = "linux", unsafe(link_section = ".text.hot"))]
    fn eval<S: Scalar>(&self, p: &mut Point<'_, S>) {
        let (torque, f_ext) = (p.input(self.r.u), p.input(self.r.f_ext));
        if p.wants_derivatives() {
            let (x, dx) = p.x_dx();
            self.plant.derivatives(x, torque, f_ext, dx);
        }
        if p.wants_outputs() {
            let (x3, f_d) = (p.x()[2], self.plant.disturbance(p.x(), f_ext));
            p.output(self.r.y, x3);
            p.output(self.r.f_d, f_d);
        }
    }
}

#[cfg(feature = "fmi2")]
fmi2_export::bind_model!(PlantFmu);
#[cfg(feature = "fmi3")]
fmi3_export::bind_model!(PlantFmu);
