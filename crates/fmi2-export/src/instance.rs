//! One FMU instance: values, state machine, per-variable rules, Co-Simulation stepping
//! and Model Exchange evaluation. The exported C functions are thin wrappers of these
//! methods; everything here is safe Rust and callable from tests.

use crate::logging::{Category, Logger};
use crate::model::Factory;
use crate::state_machine::{self, Call, State};
use crate::sys;
use crate::variables::ModelInfo;
use ode::Dopri5;

mod cosim;
mod derivatives;
mod fmu_state;
mod lifecycle;
mod modex;
mod parts;
mod persist;
mod values;
pub use fmu_state::{FmuState, STATE_FORMAT_VERSION};
pub use parts::Restorable;
use parts::{Built, Cache, Layout, Slot};

/// fmi2Status.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
#[repr(u32)]
pub enum Status {
    Ok = sys::fmi2Status_fmi2OK,
    Warning = sys::fmi2Status_fmi2Warning,
    Discard = sys::fmi2Status_fmi2Discard,
    Error = sys::fmi2Status_fmi2Error,
    Fatal = sys::fmi2Status_fmi2Fatal,
}

impl Status {
    pub fn raw(self) -> sys::fmi2Status {
        self as sys::fmi2Status
    }
}

/// fmi2Type.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FmuType {
    ModelExchange,
    CoSimulation,
}

/// "fmi2inst": the first word of every instance of this layer, checked on every call.
const MAGIC: u64 = u64::from_be_bytes(*b"fmi2inst");

/// The kinds of status fmi2Get*Status reports.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StatusKind {
    DoStep,
    Pending,
    LastSuccessfulTime,
    Terminated,
    Unknown,
}

impl StatusKind {
    pub fn from_raw(k: sys::fmi2StatusKind) -> Self {
        match k {
            sys::fmi2StatusKind_fmi2DoStepStatus => StatusKind::DoStep,
            sys::fmi2StatusKind_fmi2PendingStatus => StatusKind::Pending,
            sys::fmi2StatusKind_fmi2LastSuccessfulTime => StatusKind::LastSuccessfulTime,
            sys::fmi2StatusKind_fmi2Terminated => StatusKind::Terminated,
            _ => StatusKind::Unknown,
        }
    }
}

/// An FMU instance.
#[repr(C)]
pub struct Instance {
    magic: u64,
    /// The instanceName given to fmi2Instantiate.
    name: String,
    log: Logger,
    fmu_type: FmuType,
    factory: &'static dyn Factory,
    info: ModelInfo,
    /// Fixed by the declarations.
    layout: Layout,
    /// What an FMU state restores (with the integrator's memory).
    live: Restorable,
    solver: Dopri5,
    /// The model built from the parameters.
    built: Built,
    cache: Cache,
}

impl Instance {
    /// fmi2Instantiate: check the GUID (the standard's consistency check between
    /// modelDescription.xml and the binary, section 2.1.6) and set up an instance.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        factory: &'static dyn Factory,
        instance_name: &str,
        fmu_type: FmuType,
        guid: &str,
        _resource_location: Option<&str>,
        log: Logger,
        _visible: bool,
    ) -> Result<Box<Instance>, Refusal> {
        let own_guid = match factory.guid() {
            Ok(g) => g,
            Err(e) => return refuse(log, format!("the model's variable table is invalid: {e}")),
        };
        if guid != own_guid {
            return refuse(
                log,
                format!(
                    "fmuGUID {guid:?} does not match this binary's {own_guid:?}: modelDescription.xml and \
                     binaries/ come from different builds (FMI 2.0 section 2.1.6)"
                ),
            );
        }
        // The GUID is the whole consistency check: tools edit modelDescription.xml
        // (line ends, descriptions, start values, renamed variables) and must still load.
        // fmuResourceLocation is not parsed: importers pass NULL, "", plain paths or other
        // schemes, and no model of this layer reads resources.
        let info = factory.info();
        let layout = Layout::new(&info);
        let live = Restorable::fresh(&info, &layout);
        Ok(Box::new(Instance {
            magic: MAGIC,
            name: instance_name.to_string(),
            log,
            fmu_type,
            factory,
            solver: Dopri5::new(layout.n_states(), live.tolerance, live.tolerance),
            built: Built::none(&layout),
            cache: Cache::new(&layout),
            info,
            layout,
            live,
        }))
    }

    /// The instance behind a handle, if it is one of ours.
    ///
    /// # Safety
    /// `c` must be NULL or a pointer that was returned by fmi2Instantiate of this library
    /// and not yet freed (the magic number catches most other pointers).
    pub unsafe fn from_handle<'a>(c: *mut core::ffi::c_void) -> Option<&'a mut Instance> {
        if c.is_null() || !(c as usize).is_multiple_of(core::mem::align_of::<Instance>()) {
            return None;
        }
        let inst = c as *mut Instance;
        // SAFETY: per the contract above; the first field is the magic (repr(C)).
        unsafe {
            if core::ptr::read(inst as *const u64) != MAGIC {
                return None;
            }
            Some(&mut *inst)
        }
    }

    /// Mark the instance as freed, so a later call with the stale handle is refused.
    pub fn invalidate(&mut self) {
        self.magic = 0;
    }

    /// The position of Real `vr` among the Real inputs (the order of
    /// `ModelInfo::real_inputs`), if it is one.
    fn input_index(&self, vr: u32) -> Option<usize> {
        self.layout.input_of.get(vr as usize).copied().flatten()
    }

    /// The position of Real `vr` among the Real outputs, if it is one.
    fn output_index(&self, vr: u32) -> Option<usize> {
        self.layout.output_of.get(vr as usize).copied().flatten()
    }

    pub fn is_model_exchange(&self) -> bool {
        self.fmu_type == FmuType::ModelExchange
    }

    /// Log `msg` with `status` and return the status. The state changes, if at all, when
    /// the call returns: [`Instance::finish`] applies the call table's row.
    pub fn report(&self, status: Status, msg: &str) -> Status {
        let cat = match status {
            Status::Ok => Category::Events,
            Status::Warning => Category::Warning,
            Status::Discard => Category::Discard,
            Status::Error => Category::Error,
            Status::Fatal => Category::Fatal,
        };
        self.log.log(status.raw(), cat, msg);
        status
    }

    /// The end of an fmi2* call: the state the call table gives for `call` and `status`.
    pub fn finish(&mut self, call: Call, status: Status) -> Status {
        if let Some(rule) = state_machine::rule(call) {
            self.live.state = rule.after(self.live.state, status, self.is_model_exchange());
        }
        status
    }

    /// An illegal call or a panic: the error state (unless already fatal), whatever the row.
    pub fn fail(&mut self) {
        if self.live.state != State::Fatal {
            self.live.state = State::Error;
        }
    }

    fn event(&self, msg: &str) {
        if self.log.enabled(Category::Events) {
            self.log.log(sys::fmi2Status_fmi2OK, Category::Events, msg);
        }
    }

    /// The state-machine guard: is `call` legal now? If not, log which rule it breaks.
    pub fn enter(&mut self, call: Call) -> Result<(), Status> {
        let me = self.is_model_exchange();
        if state_machine::allowed(call, self.live.state, me) {
            return Ok(());
        }
        let section = if me { "3.2.3" } else { "4.2.4" };
        let iface = if me {
            "Model Exchange"
        } else {
            "Co-Simulation"
        };
        let why = if state_machine::RULES
            .iter()
            .any(|r| r.call == call && (if me { r.me } else { r.cs }) == 0)
        {
            format!(
                "{} is not part of the {iface} interface this instance was created for",
                call.name()
            )
        } else {
            format!(
                "{} is not allowed in state {:?} (FMI 2.0 section {section})",
                call.name(),
                self.live.state
            )
        };
        Err(if self.live.state == State::Fatal {
            Status::Fatal
        } else {
            self.report(Status::Error, &why)
        })
    }

    /// A panic inside the model or the layer, caught at the C boundary.
    pub fn panicked(&mut self, call: Call, what: &str) -> Status {
        self.report(
            Status::Error,
            &format!(
                "internal error in {}: {what}; the instance is now in the error state",
                call.name()
            ),
        )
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
                "fmi2SetDebugLogging: unknown log category {c:?}; the categories are those of <LogCategories>: {}",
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

/// The error of [`Instance::new`]: the logger (to report with) and the reason.
pub type Refusal = Box<(Logger, String)>;

fn refuse(log: Logger, msg: String) -> Result<Box<Instance>, Refusal> {
    Err(Box::new((log, msg)))
}
