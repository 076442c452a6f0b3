//! The calling sequences of FMI 2.0 (section 3.2.3 for Model Exchange, section 4.2.4 for
//! Co-Simulation) as one table: which function may be called in which state. The runtime
//! guard of every exported function and the conformance tests read this table.

pub use fmu_core::State;

// Evaluated at compile time only.
const fn bit(s: State) -> u16 {
    1 << s as u16
}

/// Every function that takes an instance (fmi2GetTypesPlatform, fmi2GetVersion and
/// fmi2Instantiate take none).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Call {
    SetDebugLogging,
    FreeInstance,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetFMUstate,
    SetFMUstate,
    FreeFMUstate,
    SerializedFMUstateSize,
    SerializeFMUstate,
    DeSerializeFMUstate,
    GetDirectionalDerivative,
    // Model Exchange
    EnterEventMode,
    NewDiscreteStates,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    SetTime,
    SetContinuousStates,
    GetDerivatives,
    GetEventIndicators,
    GetContinuousStates,
    GetNominalsOfContinuousStates,
    // Co-Simulation
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
}

impl Call {
    /// The C function name.
    pub fn name(self) -> &'static str {
        match rule(self) {
            Some(r) => r.name,
            None => "fmi2?",
        }
    }
}

/// One row of the table.
#[derive(Debug, Clone, Copy)]
pub struct Rule {
    pub call: Call,
    pub name: &'static str,
    /// States in which the call is allowed for a Model Exchange instance (0: not part of
    /// the Model Exchange interface).
    pub me: u16,
    /// Same for a Co-Simulation instance.
    pub cs: u16,
    /// The state after the call returned fmi2OK or fmi2Warning.
    pub then: Next,
    /// The state after fmi2Discard (None: unchanged).
    pub on_discard: Option<State>,
    /// fmi2Error enters the error state (false: the refusal leaves the instance as it was).
    pub error_enters_error: bool,
}

/// Where a successful call leads.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Next {
    Stay,
    To(State),
    /// Event Mode for Model Exchange, Step Complete for Co-Simulation.
    InitializationDone,
    /// The state held by the FMU state object (fmi2SetFMUstate sets it).
    Restored,
}

impl Rule {
    /// The state after this call returned `status` in `state`.
    pub fn after(&self, state: State, status: fmu_core::Status, model_exchange: bool) -> State {
        use fmu_core::Status as S;
        match status {
            S::Ok | S::Warning => match self.then {
                Next::Stay | Next::Restored => state,
                Next::To(s) => s,
                Next::InitializationDone if model_exchange => EventMode,
                Next::InitializationDone => StepComplete,
            },
            S::Discard => self.on_discard.unwrap_or(state),
            S::Error if self.error_enters_error => Error,
            S::Error => state,
            S::Fatal => Fatal,
        }
    }
}

// Evaluated at compile time only, where an out-of-bounds index is a build error.
#[allow(clippy::indexing_slicing)]
const fn mask(states: &[State]) -> u16 {
    let mut m = 0;
    let mut i = 0;
    while i < states.len() {
        m |= bit(states[i]);
        i += 1;
    }
    m
}

use State::*;

const ALL_BUT_FATAL: u16 = mask(&State::ALL) & !bit(Fatal);
const FREE_RESET: u16 = ALL_BUT_FATAL & !bit(StepInProgress);
const ME_GET: u16 = mask(&[
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    Terminated,
    Error,
]);
const CS_GET: u16 = mask(&[
    InitializationMode,
    StepComplete,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
]);
const ME_SET: u16 = mask(&[
    Instantiated,
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
]);
const CS_SET: u16 = mask(&[Instantiated, InitializationMode, StepComplete]);
const FMU_STATE: u16 = mask(&[
    Instantiated,
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    StepComplete,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
]);
const INST: u16 = mask(&[Instantiated]);
const INIT: u16 = mask(&[InitializationMode]);
const EV: u16 = mask(&[EventMode]);
const EV_CT: u16 = mask(&[EventMode, ContinuousTimeMode]);
const CT: u16 = mask(&[ContinuousTimeMode]);
const CS_STATUS: u16 = mask(&[StepComplete, StepInProgress, StepFailed, Terminated]);

macro_rules! rule {
    ($call:ident, $me:expr, $cs:expr) => {
        rule!($call, $me, $cs, Next::Stay)
    };
    ($call:ident, $me:expr, $cs:expr, $then:expr) => {
        rule!($call, $me, $cs, $then, None, true)
    };
    ($call:ident, $me:expr, $cs:expr, $then:expr, $discard:expr, $error:expr) => {
        Rule {
            call: Call::$call,
            name: concat!("fmi2", stringify!($call)),
            me: $me,
            cs: $cs,
            then: $then,
            on_discard: $discard,
            error_enters_error: $error,
        }
    };
}

/// The table: where each call is legal and where it leads. Sources: FMI 2.0.4, section
/// 3.2.3 (Model Exchange state machine) and the table of section 4.2.4 (Co-Simulation).
/// Set calls are further restricted per variable (see `Instance::settable`). An illegal
/// call, and a panic, enter the error state whatever the row says.
pub const RULES: &[Rule] = &[
    rule!(SetDebugLogging, ALL_BUT_FATAL, ALL_BUT_FATAL),
    rule!(FreeInstance, FREE_RESET, FREE_RESET),
    rule!(SetupExperiment, INST, INST),
    rule!(
        EnterInitializationMode,
        INST,
        INST,
        Next::To(InitializationMode)
    ),
    rule!(ExitInitializationMode, INIT, INIT, Next::InitializationDone),
    rule!(
        Terminate,
        EV_CT,
        mask(&[StepComplete, StepFailed]),
        Next::To(Terminated)
    ),
    rule!(Reset, FREE_RESET, FREE_RESET, Next::To(Instantiated)),
    rule!(GetReal, ME_GET, CS_GET),
    rule!(GetInteger, ME_GET, CS_GET),
    rule!(GetBoolean, ME_GET, CS_GET),
    rule!(GetString, ME_GET, CS_GET),
    rule!(SetReal, ME_SET, CS_SET),
    rule!(SetInteger, ME_SET & !CT, CS_SET),
    rule!(SetBoolean, ME_SET & !CT, CS_SET),
    rule!(SetString, ME_SET & !CT, CS_SET),
    rule!(GetFMUstate, FMU_STATE, FMU_STATE),
    rule!(SetFMUstate, FMU_STATE, FMU_STATE, Next::Restored),
    rule!(FreeFMUstate, FMU_STATE, FMU_STATE),
    rule!(SerializedFMUstateSize, FMU_STATE, FMU_STATE),
    rule!(SerializeFMUstate, FMU_STATE, FMU_STATE),
    // A refused blob changes nothing: the instance stays usable (a master may retry).
    rule!(
        DeSerializeFMUstate,
        FMU_STATE,
        FMU_STATE,
        Next::Stay,
        None,
        false
    ),
    rule!(GetDirectionalDerivative, ME_GET, CS_GET),
    rule!(EnterEventMode, EV_CT, 0, Next::To(EventMode)),
    rule!(NewDiscreteStates, EV, 0),
    rule!(EnterContinuousTimeMode, EV, 0, Next::To(ContinuousTimeMode)),
    rule!(CompletedIntegratorStep, CT, 0),
    rule!(SetTime, EV_CT, 0),
    rule!(SetContinuousStates, CT, 0),
    rule!(GetDerivatives, ME_GET, 0),
    rule!(GetEventIndicators, ME_GET, 0),
    rule!(GetContinuousStates, ME_GET, 0),
    // Section 3.2.3: also in Initialization Mode (the table's scales until the model is built).
    rule!(
        GetNominalsOfContinuousStates,
        mask(&[
            Instantiated,
            InitializationMode,
            EventMode,
            ContinuousTimeMode,
            Terminated,
            Error
        ]),
        0
    ),
    rule!(SetRealInputDerivatives, 0, CS_SET),
    rule!(
        GetRealOutputDerivatives,
        0,
        mask(&[StepComplete, StepFailed, StepCanceled, Terminated, Error])
    ),
    // A step that fails (diverges) is fmi2Discard and leaves the instance in Step Failed.
    rule!(
        DoStep,
        0,
        mask(&[StepComplete]),
        Next::Stay,
        Some(StepFailed),
        true
    ),
    rule!(CancelStep, 0, mask(&[StepInProgress])),
    rule!(GetStatus, 0, CS_STATUS),
    rule!(GetRealStatus, 0, CS_STATUS),
    rule!(GetIntegerStatus, 0, CS_STATUS),
    rule!(GetBooleanStatus, 0, CS_STATUS),
    rule!(GetStringStatus, 0, CS_STATUS),
];

/// Is `call` allowed in `state` for an instance of this interface?
pub fn allowed(call: Call, state: State, model_exchange: bool) -> bool {
    // RULES is in the order of `Call` (a test checks it): a direct index, not a search.
    rule(call).is_some_and(|r| (if model_exchange { r.me } else { r.cs }) & bit(state) != 0)
}

/// The row of `call`.
#[inline]
pub fn rule(call: Call) -> Option<&'static Rule> {
    RULES
        .get(call as usize)
        .filter(|r| r.call == call)
        .or_else(|| RULES.iter().find(|r| r.call == call))
}

/// The states the instance can be in for its interface.
pub fn states_of(model_exchange: bool) -> &'static [State] {
    if model_exchange {
        &[
            Instantiated,
            InitializationMode,
            EventMode,
            ContinuousTimeMode,
            Terminated,
            Error,
            Fatal,
        ]
    } else {
        &[
            Instantiated,
            InitializationMode,
            StepComplete,
            StepFailed,
            Terminated,
            Error,
            Fatal,
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_call_has_exactly_one_row() {
        for (i, r) in RULES.iter().enumerate() {
            assert_eq!(
                RULES.iter().filter(|q| q.call == r.call).count(),
                1,
                "{}",
                r.name
            );
            assert!(RULES.iter().skip(i + 1).all(|q| q.name != r.name));
        }
        assert_eq!(RULES.len(), 41);
        for (i, r) in RULES.iter().enumerate() {
            assert_eq!(r.call as usize, i, "{} is out of the order of Call", r.name);
        }
    }

    #[test]
    fn nothing_is_allowed_after_fatal_and_little_after_error() {
        for r in RULES {
            assert!(
                !allowed(r.call, Fatal, true) && !allowed(r.call, Fatal, false),
                "{}",
                r.name
            );
        }
        assert!(allowed(Call::Reset, Error, false));
        assert!(allowed(Call::GetReal, Error, false));
        assert!(!allowed(Call::DoStep, Error, false));
        assert!(!allowed(Call::SetReal, Error, true));
    }

    /// Spot checks written out from the standard's tables (not derived from RULES), so a
    /// wrong row is caught even though guard and conformance test share the table.
    #[test]
    fn rows_match_the_standard() {
        let cs = |c, s| allowed(c, s, false);
        let me = |c, s| allowed(c, s, true);
        for s in State::ALL {
            assert_eq!(cs(Call::DoStep, s), s == StepComplete, "DoStep {s:?}");
            assert_eq!(
                cs(Call::Terminate, s),
                matches!(s, StepComplete | StepFailed),
                "Terminate {s:?}"
            );
            assert_eq!(cs(Call::ExitInitializationMode, s), s == InitializationMode);
            assert_eq!(cs(Call::SetupExperiment, s), s == Instantiated);
            assert_eq!(me(Call::NewDiscreteStates, s), s == EventMode);
            assert_eq!(me(Call::SetContinuousStates, s), s == ContinuousTimeMode);
            assert_eq!(
                me(Call::Terminate, s),
                matches!(s, EventMode | ContinuousTimeMode)
            );
            assert_eq!(cs(Call::CancelStep, s), s == StepInProgress);
            assert_eq!(
                cs(Call::GetReal, s),
                matches!(
                    s,
                    InitializationMode
                        | StepComplete
                        | StepFailed
                        | StepCanceled
                        | Terminated
                        | Error
                )
            );
            assert_eq!(
                cs(Call::SetReal, s),
                matches!(s, Instantiated | InitializationMode | StepComplete)
            );
            assert_eq!(cs(Call::Reset, s), !matches!(s, Fatal | StepInProgress));
        }
    }

    #[test]
    fn interface_specific_calls_are_refused_by_the_other_interface() {
        assert!(!allowed(Call::DoStep, StepComplete, true));
        assert!(!allowed(Call::GetDerivatives, StepComplete, false));
        assert!(allowed(Call::GetDerivatives, ContinuousTimeMode, true));
    }
}
