//! The FMI 2.0 instance: the core's instance behind a C handle, with the call guard of the
//! FMI 2.0 call table and the Co-Simulation status queries. Everything else an instance
//! does is the core's ([`fmu_core::Instance`], reached through `Deref`).

use crate::state_machine::{self, Call};
use crate::sys;
use fmu_core::Exported;
use fmu_core::{Dialect, FmuType, Logger, Refusal, State, Status};

/// FMI 2.0's names for what the core's messages refer to.
pub static DIALECT: Dialect = Dialect {
    standard: "FMI 2.0",
    last_successful_time: "fmi2LastSuccessfulTime",
    exit_initialization: "fmi2ExitInitializationMode",
    directional_flag: "providesDirectionalDerivative",
    discard_restores: false,
};

/// "fmi2inst": the first word of every instance of this layer, checked on every call.
const MAGIC: u64 = u64::from_be_bytes(*b"fmi2inst");

/// fmi2Status of a core status.
pub trait Raw {
    fn raw(self) -> sys::fmi2Status;
}

impl Raw for Status {
    fn raw(self) -> sys::fmi2Status {
        crate::logging::raw(self)
    }
}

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

/// An FMI 2.0 instance: the handle's magic and the core's instance.
#[repr(C)]
pub struct Instance {
    magic: u64,
    core: fmu_core::Instance,
}

fmu_core::shell_instance!(Instance);

impl Instance {
    /// fmi2Instantiate: check the GUID (the standard's consistency check between
    /// modelDescription.xml and the binary, section 2.1.6) and set up an instance.
    pub fn new(
        bound: &'static dyn Exported,
        fmu_type: FmuType,
        guid: &str,
        log: Logger,
    ) -> Result<Box<Instance>, Refusal> {
        let own_guid = match bound.checked_id(guid, "fmuGUID", "FMI 2.0 section 2.1.6") {
            Ok(id) => id,
            Err(msg) => return Err(Box::new((log, msg))),
        };
        Ok(Box::new(Instance {
            magic: MAGIC,
            core: fmu_core::Instance::new(bound.factory(), fmu_type, own_guid, &DIALECT, log),
        }))
    }

    /// The instance behind a handle, if it is one of ours.
    ///
    /// # Safety
    /// `c` must be NULL or a pointer that was returned by fmi2Instantiate of this library
    /// and not yet freed (the magic number catches most other pointers).
    pub unsafe fn from_handle<'a>(c: *mut core::ffi::c_void) -> Option<&'a mut Instance> {
        // SAFETY: per the contract above; Instance is repr(C) with the magic first.
        unsafe { fmu_core::tagged(c, MAGIC) }
    }

    /// Mark the instance as freed, so a later call with the stale handle is refused.
    pub fn invalidate(&mut self) {
        self.magic = 0;
    }

    /// The refusal of a call the state machine does not allow now (out of line: the
    /// per-step calls keep only the table lookup on their path).
    #[cold]
    #[inline(never)]
    fn refuse_call(&mut self, call: Call, state: State, me: bool) -> Status {
        let (section, iface) = if me {
            ("3.2.3", "Model Exchange")
        } else {
            ("4.2.4", "Co-Simulation")
        };
        let why = if state_machine::RULES
            .iter()
            .any(|r| r.call == call && (if me { r.me } else { r.cs }) == 0)
        {
            format!("not part of the {iface} interface this instance was created for")
        } else {
            format!("not allowed in state {state:?} (FMI 2.0 section {section})")
        };
        if state == State::Fatal {
            Status::Fatal
        } else {
            self.report(Status::Error, &why)
        }
    }

    // ---- Co-Simulation status queries -------------------------------------------------

    pub fn get_real_status(&mut self, kind: StatusKind, out: &mut f64) -> Status {
        match kind {
            StatusKind::LastSuccessfulTime => {
                *out = self.last_successful_time();
                Status::Ok
            }
            k => self.report(Status::Discard, &format!("no Real status of kind {k:?}")),
        }
    }

    pub fn get_boolean_status(&mut self, kind: StatusKind, out: &mut sys::fmi2Boolean) -> Status {
        match kind {
            StatusKind::Terminated => {
                *out = 0;
                Status::Ok
            }
            k => self.report(Status::Discard, &format!("no Boolean status of kind {k:?}")),
        }
    }

    /// fmi2GetStatus, fmi2GetIntegerStatus, fmi2GetStringStatus: steps never pend here.
    pub fn get_other_status(&mut self, kind: StatusKind) -> Status {
        let msg = format!("no status of kind {kind:?}: fmi2DoStep never returns fmi2Pending");
        self.report(Status::Discard, &msg)
    }
}

impl fmu_core::boundary::Guard for Instance {
    type Call = Call;

    /// The state-machine guard: is `call` legal now? If not, log which rule it breaks.
    /// From here on the core prefixes the call's messages with its name.
    fn enter(&mut self, call: Call) -> Result<(), Status> {
        self.core.enter_call(call.name());
        let me = self.is_model_exchange();
        let state = self.state();
        if state_machine::allowed(call, state, me) {
            return Ok(());
        }
        Err(self.refuse_call(call, state, me))
    }

    /// The end of an fmi2* call: the state the call table gives for `call` and `status`.
    fn finish(&mut self, call: Call, status: Status) -> Status {
        if let Some(rule) = state_machine::rule(call) {
            let next = rule.after(self.state(), status, self.is_model_exchange());
            self.core.set_state(next);
        }
        status
    }

    /// An illegal call or a panic: the error state (unless already fatal), whatever the row.
    fn fail(&mut self) {
        if self.state() != State::Fatal {
            self.core.set_state(State::Error);
        }
    }

    /// A panic inside the model or the layer, caught at the C boundary.
    fn panicked(&mut self, call: Call, what: &str) -> Status {
        self.report(
            Status::Error,
            &format!(
                "{}: internal error: {what}; the instance is now in the error state",
                call.name()
            ),
        )
    }
}
