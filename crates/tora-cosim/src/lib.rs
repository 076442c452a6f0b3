//! The closed loop of the plant and controller FMUs, as an importer runs it: the library
//! behind the `tora-cosim` runner and its benchmarks.

pub mod linearize;
pub mod point;

use fmi2_host::system::{Case, Component, Connection, Setting, System};
use fmi2_host::{Fmu, Instance, Kind, WARNING};
use tora_fmu::MAX_FREQ;
use tora_fmu::controller::ControllerParams;
use tora_fmu::plant::Exosystem;

/// The start values that turn the FMUs' defaults (the math crate's case 1) into the
/// math crate's case 2 (`Exosystem::paper_case2`, `ControllerParams::paper_case2`;
/// Section 4, NOTES.md item 11), named as the FMUs name them: the case is written once,
/// in the math.
fn case2_settings() -> Vec<Setting> {
    let mut out = Vec::new();
    let mut differ = |component: &str, variable: String, value: f64, default: f64| {
        if value != default {
            out.push(Setting {
                component: component.into(),
                variable,
                value: value.to_string(),
            });
        }
    };
    let (e, e0) = (Exosystem::paper_case2(), Exosystem::default());
    differ("plant", "bias".into(), e.bias, e0.bias);
    differ("plant", "n_freq".into(), e.n_freq as f64, e0.n_freq as f64);
    for i in 0..MAX_FREQ {
        let n = i + 1;
        differ("plant", format!("omega[{n}]"), e.omega[i], e0.omega[i]);
        differ("plant", format!("amp[{n}]"), e.amp[i], e0.amp[i]);
        differ("plant", format!("phase[{n}]"), e.phase[i], e0.phase[i]);
    }
    let (c, c0) = (ControllerParams::paper_case2(), ControllerParams::default());
    differ("ctrl", "n_freq".into(), c.n_freq as f64, c0.n_freq as f64);
    for i in 0..MAX_FREQ {
        differ("ctrl", format!("omega[{}]", i + 1), c.omega[i], c0.omega[i]);
    }
    out
}

/// Plant outputs connected to the controller inputs of the same names.
pub const CONNECT: [&str; 4] = ["x1", "x2", "x3", "x4"];

/// The closed loop as a system of FMUs, the one description every master uses: the
/// native runner (here), the Python master (its JSON form, committed as
/// modelDescription/tora_loop.json) and the SSP writer of `cargo xtask dist`.
pub fn system() -> System {
    let link = |from: &str, output: &str, to: &str, input: &str| Connection {
        from: from.into(),
        output: output.into(),
        to: to.into(),
        input: input.into(),
    };
    let mut connections: Vec<Connection> = CONNECT
        .iter()
        .map(|x| link("plant", x, "ctrl", x))
        .collect();
    connections.push(link("ctrl", "u", "plant", "u"));
    System {
        name: "tora_loop".into(),
        description: "TORA plant under the ASD tracking controller (Quan & Cai, Theorem 5)".into(),
        components: [("plant", "tora_plant"), ("ctrl", "tora_ctrl")]
            .iter()
            .map(|(n, id)| Component {
                name: n.to_string(),
                model_identifier: id.to_string(),
            })
            .collect(),
        connections,
        stop_time: 300.0,
        cases: vec![
            Case {
                name: "1".into(),
                description: "one disturbance frequency: the FMUs' defaults".into(),
                settings: Vec::new(),
            },
            Case {
                name: "2".into(),
                description: "two disturbance frequencies (Section 4; NOTES.md item 11)".into(),
                settings: case2_settings(),
            },
        ],
    }
}

/// The settings of the paper's case `name` ("1" or "2") as (fmu, variable, value).
pub fn paper_case(name: &str) -> Result<Vec<(String, String, String)>, String> {
    Ok(system()
        .case(name)?
        .settings
        .iter()
        .map(|s| (s.component.clone(), s.variable.clone(), s.value.clone()))
        .collect())
}

pub fn check(i: &Instance, what: &str, s: u32) -> Result<(), String> {
    if s <= WARNING {
        return Ok(());
    }
    let msgs: Vec<String> = i.log.take().into_iter().map(|m| m.text).collect();
    Err(format!(
        "{what} returned status {s}: {}",
        if msgs.is_empty() {
            "(no message)".into()
        } else {
            msgs.join("; ")
        }
    ))
}

pub fn vr(fmu: &Fmu, name: &str) -> Result<u32, String> {
    fmu.desc
        .vr(name)
        .ok_or(format!("{} has no variable {name:?}", fmu.desc.model_name))
}

pub fn set_by_name(fmu: &Fmu, i: &Instance, name: &str, val: &str) -> Result<(), String> {
    let v = fmu
        .desc
        .variables
        .iter()
        .find(|v| v.name == name)
        .ok_or(format!("{} has no variable {name:?}", fmu.desc.model_name))?;
    let s = match v.type_name() {
        "Real" => i.set_real(
            &[v.value_reference],
            &[val
                .parse()
                .map_err(|_| format!("{name} = {val}: not a number"))?],
        ),
        "Integer" => i.set_integer(
            &[v.value_reference],
            &[val
                .parse()
                .map_err(|_| format!("{name} = {val}: not an integer"))?],
        ),
        "Boolean" => i.set_boolean(&[v.value_reference], &[matches!(val, "1" | "true")]),
        t => return Err(format!("{name} has type {t}, which --set does not handle")),
    };
    check(i, &format!("fmi2Set{}({name} = {val})", v.type_name()), s)
}

/// Plant and controller instances, initialized and connected by name.
pub struct Loop<'a> {
    pub plant: Instance<'a>,
    pub ctrl: Instance<'a>,
    p_out: Vec<u32>,
    c_in: Vec<u32>,
    c_u: [u32; 1],
    p_u: [u32; 1],
    jacobi: bool,
    /// Pass first-order derivatives both ways (Gauss-Seidel): plant dx/dt to the
    /// controller's inputs, the controller's du/dt to the plant's u, so that each FMU
    /// interpolates its inputs over a step instead of holding them.
    pub derivatives: bool,
    /// The last exchanged derivatives.
    pub dx: [f64; 4],
    pub du: [f64; 1],
    /// The current communication point.
    pub t: f64,
    /// The last exchanged plant outputs x1..x4 and control u.
    pub x: [f64; 4],
    pub u: [f64; 1],
}

impl<'a> Loop<'a> {
    /// Instantiate both FMUs (Co-Simulation), set up the experiment, apply `sets`
    /// ((fmu, name, value) with fmu "plant" or "ctrl"), and initialize.
    pub fn new(
        plant: &'a Fmu,
        ctrl: &'a Fmu,
        sets: &[(String, String, String)],
        tol: Option<f64>,
        stop: Option<f64>,
        jacobi: bool,
    ) -> Result<Self, String> {
        let p = plant
            .instantiate("plant", Kind::CoSimulation, false)
            .map_err(|e| e.0)?;
        let c = ctrl
            .instantiate("ctrl", Kind::CoSimulation, false)
            .map_err(|e| e.0)?;
        for i in [&p, &c] {
            check(i, "fmi2SetupExperiment", i.setup(tol, 0.0, stop))?;
        }
        for (which, name, val) in sets {
            let (fmu, i) = if which == "plant" {
                (plant, &p)
            } else {
                (ctrl, &c)
            };
            set_by_name(fmu, i, name, val)?;
        }
        for i in [&p, &c] {
            check(i, "fmi2EnterInitializationMode", i.enter_init())?;
            check(i, "fmi2ExitInitializationMode", i.exit_init())?;
        }
        let p_out = CONNECT
            .iter()
            .map(|n| vr(plant, n))
            .collect::<Result<_, _>>()?;
        let c_in = CONNECT
            .iter()
            .map(|n| vr(ctrl, n))
            .collect::<Result<_, _>>()?;
        let (c_u, p_u) = ([vr(ctrl, "u")?], [vr(plant, "u")?]);
        Ok(Loop {
            plant: p,
            ctrl: c,
            p_out,
            c_in,
            c_u,
            p_u,
            jacobi,
            derivatives: false,
            dx: [0.0; 4],
            du: [0.0],
            t: 0.0,
            x: [0.0; 4],
            u: [0.0],
        })
    }

    /// Exchange the signals at the current communication point (Gauss-Seidel: plant
    /// outputs, then the controller's u from them; Jacobi: every output read first).
    pub fn exchange(&mut self) -> Result<(), String> {
        let (p, c) = (&self.plant, &self.ctrl);
        check(p, "fmi2GetReal", p.get_real(&self.p_out, &mut self.x))?;
        if self.jacobi {
            check(c, "fmi2GetReal", c.get_real(&self.c_u, &mut self.u))?;
            check(c, "fmi2SetReal", c.set_real(&self.c_in, &self.x))?;
        } else {
            check(c, "fmi2SetReal", c.set_real(&self.c_in, &self.x))?;
            if self.derivatives {
                let s = p.get_output_derivatives(&self.p_out, &mut self.dx);
                check(p, "fmi2GetRealOutputDerivatives", s)?;
                let s = c.set_input_derivatives(&self.c_in, &self.dx);
                check(c, "fmi2SetRealInputDerivatives", s)?;
            }
            check(c, "fmi2GetReal", c.get_real(&self.c_u, &mut self.u))?;
        }
        check(p, "fmi2SetReal", p.set_real(&self.p_u, &self.u))?;
        if self.derivatives && !self.jacobi {
            let s = c.get_output_derivatives(&self.c_u, &mut self.du);
            check(c, "fmi2GetRealOutputDerivatives", s)?;
            check(
                p,
                "fmi2SetRealInputDerivatives",
                p.set_input_derivatives(&self.p_u, &self.du),
            )?;
        }
        Ok(())
    }

    /// Step both FMUs from the current communication point over `h`.
    pub fn step(&mut self, h: f64) -> Result<(), String> {
        let (sp, sc) = (self.plant.do_step(self.t, h), self.ctrl.do_step(self.t, h));
        if sp > WARNING || sc > WARNING {
            check(
                &self.plant,
                &format!("plant fmi2DoStep at t = {}", self.t),
                sp,
            )?;
            check(
                &self.ctrl,
                &format!("ctrl fmi2DoStep at t = {}", self.t),
                sc,
            )?;
        }
        self.t += h;
        Ok(())
    }
}
