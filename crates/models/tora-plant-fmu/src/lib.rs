//! The TORA plant (eqs. RTACmodel1-4 with the exosystem of Assumption 2) bound to the
//! FMI layer (fmu-core, exported by the FMI 2.0 and 3.0 shells). Third-party masters
//! connect by name: the names below are the interface.

use fmu_core::{
    About, DefaultExperiment, Model, Point, RealRef, Scalar, StateBlock, Table, Values, Variable,
    units,
};
use tora_binding::exo::{ExoRefs, ExoUnits};
use tora_fmu::DEFAULT_EXPERIMENT;
use tora_fmu::plant::{Plant, PlantParams};

/// The value references the table hands out (declaration order).
#[derive(Debug, Clone, Copy)]
pub struct Refs {
    /// The states x1..x4, also outputs.
    pub x: [RealRef; 4],
    /// x1..x4 and w in the state vector, checked against the plant's offsets.
    pub x_block: StateBlock<4>,
    pub y: RealRef,
    pub f_d: RealRef,
    pub u: RealRef,
    pub f_ext: RealRef,
    pub eps: RealRef,
    pub x0: [RealRef; 4],
    /// The disturbance exosystem.
    pub exo: ExoRefs,
}

pub struct PlantFmu {
    plant: Plant,
    refs: Refs,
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
        let x: [RealRef; 4] =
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
        let x0: [RealRef; 4] = t.array(|i| {
            Variable::parameter(
                format!("x0[{}]", i + 1),
                0.0,
                &format!("initial x{}", i + 1),
            )
            .unit_if(X_UNITS[i])
        });
        let exo = ExoRefs::declare(
            t,
            &ExoUnits {
                omega_scale: 1.0,
                force_scale: 1.0,
                force_unit: None,
            },
        );
        Refs {
            x,
            x_block,
            y,
            f_d,
            u,
            f_ext,
            eps,
            x0,
            exo,
        }
    }

    fn build(r: &Refs, v: &Values, _warnings: &mut Vec<String>) -> Result<Self, String> {
        let exo = r.exo.exosystem(v)?;
        let plant = Plant::new(PlantParams {
            eps: v.r(r.eps),
            x0: r.x0.map(|vr| v.r(vr)),
            exo,
        })
        .map_err(|e| e.to_string())?;
        r.x_block.check("x1..x4", 0..4)?;
        r.exo.w_block.check("w", plant.exosystem_states())?;
        Ok(PlantFmu { plant, refs: *r })
    }

    fn initial_state(&self, t: f64, _v: &Values, x: &mut [f64]) {
        self.plant.initial_state_at(t, x);
    }

    tora_binding::forward_to_exosystem!(|s| (s.plant.p.exo, s.plant.exosystem_states()));

    fn active_states(&self, active: &mut [bool]) {
        self.plant.active_states(active);
    }

    /// Eqs. RTACmodel1-4 and the exosystem; y = x3 and F_d = C_d^T w + F_ext.
    #[cfg_attr(target_os = "linux", unsafe(link_section = ".text.hot"))]
    fn eval<S: Scalar>(&self, p: &mut Point<'_, S>) {
        let (torque, f_ext) = (p.input(self.refs.u), p.input(self.refs.f_ext));
        if p.wants_derivatives() {
            let (x, dx) = p.x_dx();
            self.plant.derivatives(x, torque, f_ext, dx);
        }
        if p.wants_outputs() {
            let (x3, f_d) = (p.x()[2], self.plant.disturbance(p.x(), f_ext));
            p.output(self.refs.y, x3);
            p.output(self.refs.f_d, f_d);
        }
    }
}

#[cfg(feature = "fmi2")]
fmi2_export::bind_model!(PlantFmu);
#[cfg(feature = "fmi3")]
fmi3_export::bind_model!(PlantFmu);
