//! One FMU instance, whatever the FMI version: values, per-variable set rules, the
//! lifecycle, Co-Simulation stepping, Model Exchange evaluation, FMU state and exact
//! derivatives. An FMI shell wraps it with its C ABI and call table: the shell checks that
//! a call is legal, names it ([`Instance::enter_call`]) and moves the state
//! ([`Instance::set_state`]); everything here is safe Rust and callable from tests.

use crate::logging::{Category, Logger};
use crate::model::Factory;
use crate::state::{Dialect, State, Status};
use crate::variables::ModelInfo;
use ode::Dopri5;

mod cosim;
mod derivatives;
mod fmu_state;
mod init_derivatives;
mod lifecycle;
mod modex;
mod parts;
pub(crate) mod persist;
mod probe;
mod sampling;
mod state_handles;
mod values;
pub use fmu_state::{FmuState, STATE_FORMAT_VERSION, tagged, tagged_ref};
pub use parts::Restorable;
use parts::{Built, Cache, Layout, Slot};
pub use probe::probe_initial_dependencies;

/// The interface an instance was created for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FmuType {
    ModelExchange,
    CoSimulation,
}

/// An FMU instance.
pub struct Instance {
    log: Logger,
    /// The name of the call being served, which prefixes its messages ("" outside calls).
    call: &'static str,
    fmu_type: FmuType,
    factory: &'static dyn Factory,
    /// The modelDescription.xml's GUID or instantiation token (FMU state blobs carry it).
    token: &'static str,
    dialect: &'static Dialect,
    info: ModelInfo,
    /// Fixed by the declarations.
    layout: Layout,
    /// What an FMU state restores (with the integrator's memory).
    live: Restorable,
    solver: Dopri5,
    /// The model built from the parameters.
    built: Built,
    cache: Cache,
    /// Co-Simulation whose importer handles events (FMI 3.0 eventModeUsed): samples are
    /// taken in Event Mode, as in Model Exchange (see sampling.rs).
    event_mode_used: bool,
    /// What a step changes, as it was at the step's start: a discarded FMI 3.0 step puts
    /// it back (grown once, then reused).
    step_start: cosim::StepStart,
}

impl Instance {
    /// A fresh instance of the model of `factory`. The shell has checked `token` against
    /// the one of its own modelDescription.xml.
    pub fn new(
        factory: &'static dyn Factory,
        fmu_type: FmuType,
        token: &'static str,
        dialect: &'static Dialect,
        log: Logger,
    ) -> Instance {
        let info = factory.info();
        let layout = Layout::new(&info, dialect);
        let live = Restorable::fresh(&info, &layout);
        Instance {
            log,
            call: "",
            fmu_type,
            factory,
            token,
            dialect,
            solver: Dopri5::new(layout.n_states(), live.tolerance, live.tolerance),
            built: Built::none(&layout),
            cache: Cache::new(&layout),
            event_mode_used: false,
            step_start: cosim::StepStart::default(),
            info,
            layout,
            live,
        }
    }

    /// The Real variable with value reference `vr`, if there is one.
    fn real_variable(&self, vr: u32) -> Option<&crate::variables::Variable> {
        (self.layout.real_var.get(vr as usize)).and_then(|i| self.info.variables.get(*i))
    }

    /// The position of Real `vr` among the Real inputs (the order of
    /// `ModelInfo::real_inputs`), if it is one.
    fn input_index(&self, vr: u32) -> Option<usize> {
        self.layout.io.input(vr)
    }

    /// The position of Real `vr` among the Real outputs, if it is one.
    fn output_index(&self, vr: u32) -> Option<usize> {
        self.layout.io.output(vr)
    }

    pub fn is_model_exchange(&self) -> bool {
        self.fmu_type == FmuType::ModelExchange
    }

    /// The importer handles events in Co-Simulation (FMI 3.0 eventModeUsed): a sampled
    /// model then takes its samples in Event Mode (fmi3UpdateDiscreteStates), as in Model
    /// Exchange, and a step that reaches a sample instant asks for Event Mode.
    pub fn use_event_mode(&mut self, on: bool) {
        self.event_mode_used = on;
    }

    /// Samples are taken in Event Mode (Model Exchange, or Co-Simulation with Event Mode).
    fn samples_in_event_mode(&self) -> bool {
        self.is_model_exchange() || self.event_mode_used
    }

    /// The current time of the instance (the independent variable).
    pub fn time(&self) -> f64 {
        self.live.t
    }

    /// The model's variable table.
    pub fn model_info(&self) -> &ModelInfo {
        &self.info
    }

    /// The position of the Real input with value reference `vr` among the Real inputs (the
    /// order of `ModelInfo::real_inputs`), if it is one.
    pub fn input_position(&self, vr: u32) -> Option<usize> {
        self.input_index(vr)
    }

    /// The number of Real inputs.
    pub fn n_real_inputs(&self) -> usize {
        self.layout.real_inputs.len()
    }

    /// The value of the Real input at position `j` now (along its ramp, if it has one).
    pub fn real_input_now(&self, j: usize) -> f64 {
        self.input_now(j)
    }

    /// The number of continuous states.
    pub fn n_states(&self) -> usize {
        self.live.x.len()
    }

    /// The FSM state (the shell's call table reads it).
    pub fn state(&self) -> State {
        self.live.state
    }

    /// Move to `state`: only the shell's call table does (and fmi2SetFMUstate's restore).
    pub fn set_state(&mut self, state: State) {
        self.live.state = state;
    }

    /// The shell serves call `name` now: its messages are prefixed with it.
    pub fn enter_call(&mut self, name: &'static str) {
        self.call = name;
    }

    /// Log `msg` with `status`, prefixed with the call's name unless it starts with it,
    /// and return the status. The state changes, if at all, when the call returns.
    pub fn report(&self, status: Status, msg: &str) -> Status {
        let cat = Category::of(status);
        if self.log.enabled(cat) {
            if self.call.is_empty() || msg.starts_with(self.call) {
                self.log.log(status, cat, msg);
            } else {
                self.log.log(status, cat, &format!("{}: {msg}", self.call));
            }
        }
        status
    }

    /// [`Instance::report`] of a message built only now, out of line: the refusals of the
    /// per-step calls (set, get, doStep) keep their formatting off the hot path, whose code
    /// then stays compact (the loop of two FMUs is bound by the instruction cache).
    #[cold]
    #[inline(never)]
    pub(crate) fn refuse(&self, status: Status, msg: impl FnOnce() -> String) -> Status {
        self.report(status, &msg())
    }

    fn event(&self, msg: &str) {
        self.log.log(Status::Ok, Category::Events, msg);
    }

    // ---- common functions ------------------------------------------------------------

    /// Section 2.1.5: with no categories, `on` applies to all of them; with a list and
    /// `on`, exactly the listed ones are logged; with a list and not `on`, the listed ones
    /// are switched off. An unknown name changes nothing and is reported.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Status {
        if categories.is_empty() {
            self.log.set_all(on);
            return Status::Ok;
        }
        if let Some(c) = categories.iter().find(|c| !crate::logging::is_category(c)) {
            let msg = format!(
                "unknown log category {c:?}; the categories are those of <LogCategories>: {}",
                crate::logging::CATEGORIES.map(|(n, _)| n).join(", ")
            );
            return self.report(Status::Warning, &msg);
        }
        if on {
            self.log.set_none();
        }
        for c in categories {
            self.log.set(c, on);
        }
        Status::Ok
    }
}
