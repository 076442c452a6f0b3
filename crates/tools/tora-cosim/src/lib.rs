//! The closed loop of the plant and controller FMUs, as an importer runs it: the library
//! behind the `tora-cosim` runner and its benchmarks.

pub mod linearize;
pub mod point;

/// The larger of two values, NaN if either is (f64::max drops a NaN, so a fold with it
/// would report a failed run's peak or error as finite).
pub fn max_nan(a: f64, b: f64) -> f64 {
    if a.is_nan() || b.is_nan() {
        f64::NAN
    } else {
        a.max(b)
    }
}

use core::ops::ControlFlow;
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

/// The plant's outputs that drive the controller's inputs of the same names.
const MEASURED: [&str; 4] = ["x1", "x2", "x3", "x4"];

/// The closed loop as a system of FMUs, the one description every master uses: the
/// native runner (here), the Python master (its JSON form, committed as
/// modelDescription/tora_loop.json) and the SSP writer of `cargo xtask dist`.
pub fn system() -> System {
    let mut s = feedback(
        (
            "tora_loop",
            "TORA plant under the ASD tracking controller (Quan & Cai, Theorem 5)",
        ),
        ["tora_plant", "tora_ctrl"],
        &MEASURED,
        "u",
    );
    s.stop_time = 300.0;
    s.cases = vec![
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
    ];
    s
}

/// The physical RTAC's loop (rtac_plant and rtac_ctrl in SI, README "From the paper to a
/// rig"): the measurements by their physical names, the torque N back; the paper's case 1,
/// the FMUs' defaults, over 300 units of the paper's time (300 / omega_n s).
pub fn rtac_system() -> System {
    let mut s = feedback(
        (
            "rtac_loop",
            "The physical RTAC (SI) under the ASD tracking controller behind its physical interface",
        ),
        ["rtac_plant", "rtac_ctrl"],
        &["q", "q_dot", "theta", "theta_dot"],
        "N",
    );
    let wn = tora_fmu::rtac::RtacParams::default().omega_n();
    // Whole milliseconds: 300 time units of the paper.
    s.stop_time = (300.0 / wn * 1000.0).round() / 1000.0;
    s.cases = vec![Case {
        name: "1".into(),
        description: "the paper's case 1 in SI: the FMUs' defaults".into(),
        settings: Vec::new(),
    }];
    s
}

/// A plant (models[0]) under a controller (models[1]): the plant's `measured` outputs to
/// the controller's inputs of the same names, the controller's `control` back to the
/// plant's input of that name. No cases yet, stop time 0.
fn feedback(
    (name, description): (&str, &str),
    models: [&str; 2],
    measured: &[&str],
    control: &str,
) -> System {
    let link = |from: &str, output: &str, to: &str, input: &str| Connection {
        from: from.into(),
        output: output.into(),
        to: to.into(),
        input: input.into(),
    };
    let mut connections: Vec<Connection> =
        measured.iter().map(|x| link(PLANT, x, CTRL, x)).collect();
    connections.push(link(CTRL, control, PLANT, control));
    System {
        name: name.into(),
        description: description.into(),
        components: [PLANT, CTRL]
            .iter()
            .zip(models)
            .map(|(n, id)| Component {
                name: n.to_string(),
                model_identifier: id.to_string(),
            })
            .collect(),
        connections,
        stop_time: 0.0,
        cases: Vec::new(),
    }
}

/// Ok for fmi2OK and fmi2Warning; else what `what` returned, with the FMU's messages.
pub fn check(i: &Instance, what: &str, s: u32) -> Result<(), String> {
    match failure(i, s) {
        None => Ok(()),
        Some(why) => Err(format!("{what} returned {why}")),
    }
}

/// None for fmi2OK and fmi2Warning; else "status N: " and the messages the FMU logged.
fn failure(i: &Instance, s: u32) -> Option<String> {
    if s <= WARNING {
        return None;
    }
    let msgs: Vec<String> = i.log.take().into_iter().map(|m| m.text).collect();
    Some(if msgs.is_empty() {
        format!("status {s}: (no message)")
    } else {
        format!("status {s}: {}", msgs.join("; "))
    })
}

/// Apply one typed setting to an instance: the call made and its status.
pub fn apply(i: &Instance, s: &Set) -> (&'static str, u32) {
    match s.value {
        Value::Real(v) => ("fmi2SetReal", i.set_real(&[s.vr], &[v])),
        Value::Integer(v) => ("fmi2SetInteger", i.set_integer(&[s.vr], &[v])),
        Value::Boolean(v) => ("fmi2SetBoolean", i.set_boolean(&[s.vr], &[v])),
    }
}

/// How a master orders the calls of one communication step.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Order {
    /// Gauss–Seidel as FMI 2.0 Co-Simulation allows it (the default): per FMU set its
    /// inputs, step, read its outputs, the plant first, then the controller with the
    /// plant's new outputs. The first u is computed in Initialization Mode.
    Sequential,
    /// Jacobi: every output read first, then every input set, then both step.
    Jacobi,
    /// The plant's outputs at t_k to the controller and its u read right after, then both
    /// step: the controller's direct feedthrough, which FMI 2.0 Co-Simulation forbids
    /// ("not allowed to call fmi2GetXXX after fmi2SetXXX without an fmi2DoStep",
    /// section 4.2.4; the FMUs tolerate it). What FMI 2.0 Model Exchange and FMI 3.0
    /// Event Mode give legally; kept for comparison.
    Feedthrough,
}

/// How a master runs the loop.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Options {
    /// fmi2SetupExperiment's tolerance (None: the FMUs' default).
    pub tol: Option<f64>,
    /// fmi2SetupExperiment's stop time.
    pub stop: Option<f64>,
    pub order: Order,
    /// Pass first-order derivatives both ways (sequential or feedthrough): plant dx/dt to
    /// the controller's inputs, the controller's du/dt to the plant's u, so that each FMU
    /// interpolates its inputs over a step instead of holding them. In the sequential
    /// order the controller steps over [t_k, t_k+1] after the plant, so its inputs get the
    /// line through the plant's new outputs with their slope: x_k+1 - h x'_k+1 at t_k.
    pub derivatives: bool,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            tol: None,
            stop: None,
            order: Order::Sequential,
            derivatives: false,
        }
    }
}

/// Why a loop could not be set up or run: which component, which call, what it said.
#[derive(Debug, Clone, PartialEq)]
pub enum LoopError {
    /// The system or a setting does not fit the FMUs (names, types, values).
    Setup(String),
    /// An FMI call returned worse than fmi2Warning.
    Call {
        component: String,
        call: &'static str,
        message: String,
    },
}

impl LoopError {
    /// The model refused its parameters when initialization ended (a design the
    /// controller's checks reject, Theorems 1-5).
    pub fn is_refused_design(&self) -> bool {
        matches!(self, LoopError::Call { call, .. } if *call == "fmi2ExitInitializationMode")
    }
}

impl std::fmt::Display for LoopError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            LoopError::Setup(m) => f.write_str(m),
            LoopError::Call {
                component,
                call,
                message,
            } => write!(f, "{component}: {call} failed: {message}"),
        }
    }
}

impl From<LoopError> for String {
    fn from(e: LoopError) -> String {
        e.to_string()
    }
}

/// A value for a variable, typed by the variable's declaration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
}

/// One typed setting: a variable of the loop's plant or controller and its value.
#[derive(Debug, Clone, PartialEq)]
pub struct Set {
    pub component: Role,
    pub vr: u32,
    pub name: String,
    pub value: Value,
}

/// The loop's two components, by their role.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Role {
    Plant,
    Ctrl,
}

impl Role {
    /// The component of the system called `name`.
    pub fn named(name: &str) -> Result<Role, LoopError> {
        match name {
            PLANT => Ok(Role::Plant),
            CTRL => Ok(Role::Ctrl),
            n => Err(LoopError::Setup(format!(
                "the loop has the components {PLANT:?} and {CTRL:?}, not {n:?}"
            ))),
        }
    }
    pub fn name(self) -> &'static str {
        match self {
            Role::Plant => PLANT,
            Role::Ctrl => CTRL,
        }
    }
}

/// The component names of [`system`].
pub const PLANT: &str = "plant";
pub const CTRL: &str = "ctrl";

/// The plant and the controller FMU of a loop.
#[derive(Clone, Copy)]
pub struct Fmus<'a> {
    pub plant: &'a Fmu,
    pub ctrl: &'a Fmu,
}

impl<'a> Fmus<'a> {
    fn of(&self, c: Role) -> &'a Fmu {
        match c {
            Role::Plant => self.plant,
            Role::Ctrl => self.ctrl,
        }
    }

    /// A setting of the system's JSON form (`variable = text`), typed by the variable's
    /// declaration in its FMU's modelDescription.xml.
    pub fn typed(&self, s: &Setting) -> Result<Set, LoopError> {
        let component = Role::named(&s.component)?;
        let fmu = self.of(component);
        let (name, text) = (&s.variable, &s.value);
        let v = (fmu.desc.variables.iter())
            .find(|v| &v.name == name)
            .ok_or_else(|| {
                LoopError::Setup(format!("{} has no variable {name:?}", fmu.desc.model_name))
            })?;
        let bad = |what: &str| LoopError::Setup(format!("{name} = {text}: not {what}"));
        let value = match v.type_name() {
            "Real" => Value::Real(text.parse().map_err(|_| bad("a number"))?),
            "Integer" => Value::Integer(text.parse().map_err(|_| bad("an integer"))?),
            "Boolean" => Value::Boolean(match text.as_str() {
                "1" | "true" => true,
                "0" | "false" => false,
                _ => return Err(bad("a Boolean (true, false, 1, 0)")),
            }),
            t => {
                return Err(LoopError::Setup(format!(
                    "{name} has type {t}, which a setting does not handle"
                )));
            }
        };
        Ok(Set {
            component,
            vr: v.value_reference,
            name: name.clone(),
            value,
        })
    }

    /// Every setting of case `name` of the system, typed.
    pub fn case(&self, system: &System, name: &str) -> Result<Vec<Set>, LoopError> {
        let case = system.case(name).map_err(LoopError::Setup)?;
        case.settings.iter().map(|s| self.typed(s)).collect()
    }

    /// A Real parameter `name` of component `c` set to `value`.
    pub fn real(&self, c: Role, name: &str, value: f64) -> Result<Set, LoopError> {
        self.typed(&Setting {
            component: c.name().into(),
            variable: name.into(),
            value: value.to_string(),
        })
    }
}

/// One direction of the loop's connections: the outputs of one component, read into
/// `values`, and the inputs of the other they drive.
struct Link {
    outputs: Vec<u32>,
    inputs: Vec<u32>,
    values: Vec<f64>,
    /// Their time derivatives (with [`Options::derivatives`]).
    slopes: Vec<f64>,
    /// values - h slopes: the line through the values, at the start of the step.
    shifted: Vec<f64>,
}

impl Link {
    fn new(system: &System, fmus: &Fmus<'_>, from: Role, to: Role) -> Result<Link, LoopError> {
        let pairs = system.between(from.name(), to.name());
        if pairs.is_empty() {
            return Err(LoopError::Setup(format!(
                "the system connects nothing from {} to {}",
                from.name(),
                to.name()
            )));
        }
        let vr = |c: Role, n: &str| {
            let f = fmus.of(c);
            f.desc.vr(n).ok_or_else(|| {
                LoopError::Setup(format!("{} has no variable {n:?}", f.desc.model_name))
            })
        };
        let outputs = (pairs.iter().map(|(o, _)| vr(from, o))).collect::<Result<Vec<_>, _>>()?;
        let inputs = (pairs.iter().map(|(_, i)| vr(to, i))).collect::<Result<Vec<_>, _>>()?;
        let n = outputs.len();
        Ok(Link {
            outputs,
            inputs,
            values: vec![0.0; n],
            slopes: vec![0.0; n],
            shifted: vec![0.0; n],
        })
    }
}

/// Plant and controller instances, initialized and connected as the system says.
pub struct Loop<'a> {
    pub plant: Instance<'a>,
    pub ctrl: Instance<'a>,
    /// Plant outputs to controller inputs, controller outputs to plant inputs.
    to_ctrl: Link,
    to_plant: Link,
    opts: Options,
    /// The current communication point.
    pub t: f64,
}

impl<'a> Loop<'a> {
    /// Instantiate both FMUs (Co-Simulation), set up the experiment, apply `sets`, and
    /// initialize; connect them by `system`'s connections.
    pub fn new(
        system: &System,
        fmus: Fmus<'a>,
        sets: &[Set],
        opts: Options,
    ) -> Result<Self, LoopError> {
        if opts.derivatives && opts.order == Order::Jacobi {
            return Err(LoopError::Setup(
                "derivatives are passed in the sequential and feedthrough orders only".into(),
            ));
        }
        let start = |c: Role| {
            fmus.of(c)
                .instantiate(c.name(), Kind::CoSimulation, false)
                .map_err(|e| LoopError::Call {
                    component: c.name().into(),
                    call: "fmi2Instantiate",
                    message: e.0,
                })
        };
        let (plant, ctrl) = (start(Role::Plant)?, start(Role::Ctrl)?);
        let lp = Loop {
            to_ctrl: Link::new(system, &fmus, Role::Plant, Role::Ctrl)?,
            to_plant: Link::new(system, &fmus, Role::Ctrl, Role::Plant)?,
            plant,
            ctrl,
            opts,
            t: 0.0,
        };
        for c in [Role::Plant, Role::Ctrl] {
            let i = lp.instance(c);
            lp.check(c, "fmi2SetupExperiment", i.setup(opts.tol, 0.0, opts.stop))?;
        }
        for s in sets {
            let (call, status) = apply(lp.instance(s.component), s);
            lp.check(s.component, call, status).map_err(|e| match e {
                LoopError::Call {
                    component,
                    call,
                    message,
                } => LoopError::Call {
                    component,
                    call,
                    message: format!("{} = {:?}: {message}", s.name, s.value),
                },
                e => e,
            })?;
        }
        for c in [Role::Plant, Role::Ctrl] {
            let i = lp.instance(c);
            lp.check(c, "fmi2EnterInitializationMode", i.enter_init())?;
        }
        let mut lp = lp;
        // u at t = 0 from the initial outputs (sequential): reading after setting is
        // allowed in Initialization Mode. A design the FMU refuses makes these reads
        // fmi2Discard; fmi2ExitInitializationMode then says why, as in the other orders.
        let first = match opts.order {
            Order::Sequential => lp.exchange_feedthrough(),
            _ => Ok(()),
        };
        for c in [Role::Plant, Role::Ctrl] {
            let i = lp.instance(c);
            lp.check(c, "fmi2ExitInitializationMode", i.exit_init())?;
        }
        first?;
        if opts.order == Order::Sequential && opts.derivatives {
            let cp = &mut lp.to_plant;
            let s = lp.ctrl.get_output_derivatives(&cp.outputs, &mut cp.slopes);
            lp.check(Role::Ctrl, "fmi2GetRealOutputDerivatives", s)?;
        }
        Ok(lp)
    }

    pub fn instance(&self, c: Role) -> &Instance<'a> {
        match c {
            Role::Plant => &self.plant,
            Role::Ctrl => &self.ctrl,
        }
    }

    /// Ok for fmi2OK and fmi2Warning; else the call, the component and its messages.
    fn check(&self, c: Role, call: &'static str, status: u32) -> Result<(), LoopError> {
        match failure(self.instance(c), status) {
            None => Ok(()),
            Some(message) => Err(LoopError::Call {
                component: c.name().into(),
                call,
                message,
            }),
        }
    }

    /// The last values read from the outputs of `c` that drive the other component, in
    /// the order of the system's connections.
    pub fn sent(&self, c: Role) -> &[f64] {
        match c {
            Role::Plant => &self.to_ctrl.values,
            Role::Ctrl => &self.to_plant.values,
        }
    }

    /// The position in [`Loop::sent`] of output `name` of `c`.
    pub fn position(&self, system: &System, c: Role, name: &str) -> Result<usize, LoopError> {
        let other = match c {
            Role::Plant => Role::Ctrl,
            Role::Ctrl => Role::Plant,
        };
        (system.between(c.name(), other.name()).iter())
            .position(|(o, _)| *o == name)
            .ok_or_else(|| LoopError::Setup(format!("{} sends no output {name:?}", c.name())))
    }

    /// Exchange the signals at the current communication point (feedthrough: plant
    /// outputs, then the controller's outputs from them; Jacobi: every output read first;
    /// sequential: nothing, the signals were read after the last steps).
    pub fn exchange(&mut self) -> Result<(), LoopError> {
        if self.opts.order == Order::Sequential {
            return Ok(());
        }
        match self.exchange_calls(self.opts.order) {
            Ok(()) => Ok(()),
            Err((c, call, status)) => self.check(c, call, status),
        }
    }

    /// The feedthrough exchange (without derivatives), for the first u of the sequential
    /// order in Initialization Mode.
    fn exchange_feedthrough(&mut self) -> Result<(), LoopError> {
        let derivatives = self.opts.derivatives;
        self.opts.derivatives = false;
        let r = self.exchange_calls(Order::Feedthrough);
        self.opts.derivatives = derivatives;
        match r {
            Ok(()) => Ok(()),
            Err((c, call, status)) => self.check(c, call, status),
        }
    }

    /// The calls of [`Loop::exchange`] in `order`; the first that failed.
    fn exchange_calls(&mut self, order: Order) -> Result<(), (Role, &'static str, u32)> {
        use Role::{Ctrl, Plant};
        let ok = |c: Role, call: &'static str, s: u32| {
            if s <= WARNING {
                Ok(())
            } else {
                Err((c, call, s))
            }
        };
        let (p, c, opts) = (&self.plant, &self.ctrl, self.opts);
        let (pc, cp) = (&mut self.to_ctrl, &mut self.to_plant);
        ok(
            Plant,
            "fmi2GetReal",
            p.get_real(&pc.outputs, &mut pc.values),
        )?;
        if order == Order::Jacobi {
            ok(Ctrl, "fmi2GetReal", c.get_real(&cp.outputs, &mut cp.values))?;
            ok(Ctrl, "fmi2SetReal", c.set_real(&pc.inputs, &pc.values))?;
        } else {
            ok(Ctrl, "fmi2SetReal", c.set_real(&pc.inputs, &pc.values))?;
            if opts.derivatives {
                let s = p.get_output_derivatives(&pc.outputs, &mut pc.slopes);
                ok(Plant, "fmi2GetRealOutputDerivatives", s)?;
                let s = c.set_input_derivatives(&pc.inputs, &pc.slopes);
                ok(Ctrl, "fmi2SetRealInputDerivatives", s)?;
            }
            ok(Ctrl, "fmi2GetReal", c.get_real(&cp.outputs, &mut cp.values))?;
        }
        ok(Plant, "fmi2SetReal", p.set_real(&cp.inputs, &cp.values))?;
        if opts.derivatives {
            let s = c.get_output_derivatives(&cp.outputs, &mut cp.slopes);
            ok(Ctrl, "fmi2GetRealOutputDerivatives", s)?;
            let s = p.set_input_derivatives(&cp.inputs, &cp.slopes);
            ok(Plant, "fmi2SetRealInputDerivatives", s)?;
        }
        Ok(())
    }

    /// Step both FMUs from the current communication point over `h` (sequential: the
    /// plant with its inputs, its outputs to the controller, the controller, its outputs).
    #[cfg_attr(target_os = "linux", unsafe(link_section = ".text.hot"))]
    pub fn step(&mut self, h: f64) -> Result<(), LoopError> {
        if self.opts.order == Order::Sequential {
            if let Err((c, call, status)) = self.step_sequential(h) {
                self.check(c, call, status)?;
            }
        } else {
            let (sp, sc) = (self.plant.do_step(self.t, h), self.ctrl.do_step(self.t, h));
            self.check(Role::Plant, "fmi2DoStep", sp)?;
            self.check(Role::Ctrl, "fmi2DoStep", sc)?;
        }
        self.t += h;
        Ok(())
    }

    /// The calls of one sequential step; the first that failed.
    fn step_sequential(&mut self, h: f64) -> Result<(), (Role, &'static str, u32)> {
        use Role::{Ctrl, Plant};
        let ok = |c: Role, call: &'static str, s: u32| {
            if s <= WARNING {
                Ok(())
            } else {
                Err((c, call, s))
            }
        };
        let (p, c, t, d) = (&self.plant, &self.ctrl, self.t, self.opts.derivatives);
        let (pc, cp) = (&mut self.to_ctrl, &mut self.to_plant);
        ok(Plant, "fmi2SetReal", p.set_real(&cp.inputs, &cp.values))?;
        if d {
            let s = p.set_input_derivatives(&cp.inputs, &cp.slopes);
            ok(Plant, "fmi2SetRealInputDerivatives", s)?;
        }
        ok(Plant, "fmi2DoStep", p.do_step(t, h))?;
        ok(
            Plant,
            "fmi2GetReal",
            p.get_real(&pc.outputs, &mut pc.values),
        )?;
        if d {
            let s = p.get_output_derivatives(&pc.outputs, &mut pc.slopes);
            ok(Plant, "fmi2GetRealOutputDerivatives", s)?;
            for ((b, v), s) in pc.shifted.iter_mut().zip(&pc.values).zip(&pc.slopes) {
                *b = v - h * s;
            }
            ok(Ctrl, "fmi2SetReal", c.set_real(&pc.inputs, &pc.shifted))?;
            let s = c.set_input_derivatives(&pc.inputs, &pc.slopes);
            ok(Ctrl, "fmi2SetRealInputDerivatives", s)?;
        } else {
            ok(Ctrl, "fmi2SetReal", c.set_real(&pc.inputs, &pc.values))?;
        }
        ok(Ctrl, "fmi2DoStep", c.do_step(t, h))?;
        ok(Ctrl, "fmi2GetReal", c.get_real(&cp.outputs, &mut cp.values))?;
        if d {
            let s = c.get_output_derivatives(&cp.outputs, &mut cp.slopes);
            ok(Ctrl, "fmi2GetRealOutputDerivatives", s)?;
        }
        Ok(())
    }

    /// The one stepping loop of every master: at the communication points t_k = k h,
    /// k = 0..=n (k h, not a running sum), exchange the signals and call `on_point`; step
    /// to the next point unless this is the last or `on_point` breaks. The error of a
    /// failed call, if any.
    #[cfg_attr(target_os = "linux", unsafe(link_section = ".text.hot"))]
    pub fn run(
        &mut self,
        h: f64,
        n: u64,
        mut on_point: impl FnMut(&Loop<'a>, u64) -> ControlFlow<()>,
    ) -> Result<(), LoopError> {
        for k in 0..=n {
            self.t = k as f64 * h;
            self.exchange()?;
            if on_point(self, k).is_break() || k == n {
                break;
            }
            self.step(h)?;
        }
        Ok(())
    }
}
