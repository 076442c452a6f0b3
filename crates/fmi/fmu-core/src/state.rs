//! What every FMI version shares about an instance's life: the status a call returns, and
//! the states of the instance (the union of the versions' state machines; each version's
//! call table uses its own subset).

/// The status of a call (fmi2Status and fmi3Status have the same five values).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Status {
    Ok,
    Warning,
    Discard,
    Error,
    Fatal,
}

/// The states of an FMU instance (FMI 2.0's and FMI 3.0's; each shell's call table uses
/// those of its version). `StepInProgress` and `StepCanceled` (FMI 2.0
/// Co-Simulation) exist in the standard but are never entered: a step here always
/// completes synchronously.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum State {
    Instantiated,
    InitializationMode,
    // Model Exchange
    EventMode,
    ContinuousTimeMode,
    // Co-Simulation
    StepComplete,
    StepInProgress,
    StepFailed,
    StepCanceled,
    // Both
    Terminated,
    Error,
    Fatal,
    // FMI 3.0 Co-Simulation: between communication points (its Event Mode is `EventMode`).
    StepMode,
}

impl State {
    /// Every state, in the order of their codes in the FMU state's byte form (new states
    /// are appended, so old blobs keep their meaning).
    pub const ALL: [State; 12] = [
        State::Instantiated,
        State::InitializationMode,
        State::EventMode,
        State::ContinuousTimeMode,
        State::StepComplete,
        State::StepInProgress,
        State::StepFailed,
        State::StepCanceled,
        State::Terminated,
        State::Error,
        State::Fatal,
        State::StepMode,
    ];

    /// Before initialization ends: parameters may change and the states follow them.
    pub fn initializing(self) -> bool {
        matches!(self, State::Instantiated | State::InitializationMode)
    }
}

/// Numbers in messages: shown plain or in exponent form, never hundreds of digits.
pub use ode::Num;

/// The names an FMI version gives to what the core's messages refer to, so that a message
/// names the call the importer knows.
#[derive(Debug)]
pub struct Dialect {
    /// "FMI 2.0".
    pub standard: &'static str,
    /// Where the importer reads the time a failed step reached.
    pub last_successful_time: &'static str,
    /// The call that ends initialization.
    pub exit_initialization: &'static str,
    /// The capability attribute that promises directional derivatives.
    pub directional_flag: &'static str,
    /// A discarded step leaves the FMU as it was before the call (FMI 3.0 section 2.2.4),
    /// rather than at the last successful time (FMI 2.0 section 4.2.3 allows that).
    pub discard_restores: bool,
}
