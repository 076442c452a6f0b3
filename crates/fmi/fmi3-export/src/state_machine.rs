//! The FMI 3.0 call table: which call is legal in which state, for each interface, and
//! where it leads (FMI 3.0 sections 2.3 (common states), 3.2 (Model Exchange), 4.2
//! (Co-Simulation)). The runtime guard and the conformance tests both read [`RULES`].
//!
//! Per section 2.3.1, a call that returns fmi3Error leads to Terminated (from every state
//! of the super state FMU State Settable), fmi3Fatal ends the instance, fmi3Discard
//! leaves the state as it was, fmi3OK and fmi3Warning take the row's transition.

use fmu_core::{State, Status};

/// The kinds of calls, by the rows of the table (several functions share a row: every
/// fmi3Get{VariableType}, every FMU-state function).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    SetDebugLogging,
    Reset,
    EnterInitializationMode,
    ExitInitializationMode,
    EnterEventMode,
    Terminate,
    Get,
    Set,
    FmuState,
    PartialDerivative,
    VariableDependencies,
    OutputDerivatives,
    DoStep,
    EnterStepMode,
    UpdateDiscreteStates,
    EvaluateDiscreteStates,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    SetTime,
    SetContinuousStates,
    GetContinuousStates,
    GetNominals,
    NumberOf,
    Configuration,
    ClockGet,
    ClockSet,
    ClockTiming,
    ActivateModelPartition,
}

/// One FMI 3.0 function: its name (for messages) and its row.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Call {
    pub name: &'static str,
    pub kind: Kind,
}

impl Call {
    pub const fn new(name: &'static str, kind: Kind) -> Call {
        Call { name, kind }
    }
}

/// Sets of states, as bits.
pub const I: u8 = 1; // Instantiated
pub const N: u8 = 2; // Initialization Mode
pub const E: u8 = 4; // Event Mode
pub const C: u8 = 8; // Continuous-Time Mode (ME)
pub const S: u8 = 16; // Step Mode (CS)
pub const T: u8 = 32; // Terminated
const ANY: u8 = I | N | E | C | S | T;

pub fn bit(s: State) -> u8 {
    match s {
        State::Instantiated => I,
        State::InitializationMode => N,
        State::EventMode => E,
        State::ContinuousTimeMode => C,
        State::StepMode => S,
        State::Terminated => T,
        _ => 0,
    }
}

/// Where a successful call leads.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Then {
    Stay,
    To(State),
    /// fmi3ExitInitializationMode: Event Mode in Model Exchange, and in Co-Simulation if
    /// the importer said eventModeUsed; else Step Mode.
    ExitInitialization,
}

#[derive(Debug, Clone, Copy)]
pub struct Rule {
    pub kind: Kind,
    /// The states in which the call is legal, per interface (0: not part of it).
    pub me: u8,
    pub cs: u8,
    pub then: Then,
}

const fn rule(kind: Kind, me: u8, cs: u8, then: Then) -> Rule {
    Rule { kind, me, cs, then }
}

use Kind::*;
use Then::*;

pub const RULES: &[Rule] = &[
    // 2.3.1: any state of FMU State Settable.
    rule(SetDebugLogging, ANY, ANY, Stay),
    rule(Reset, ANY, ANY, To(State::Instantiated)),
    rule(FmuState, ANY, ANY, Stay),
    // 2.3.2 Instantiated
    rule(EnterInitializationMode, I, I, To(State::InitializationMode)),
    rule(NumberOf, I | N | E | C | T, 0, Stay),
    // Set: Instantiated, Initialization, Event, Continuous-Time (continuous inputs),
    // Step Mode (inputs, tunable parameters); the core applies the per-variable rule.
    rule(Set, I | N | E | C, I | N | E | S, Stay),
    // Get: every state (2.3.2-2.3.8): in Instantiated the start values.
    rule(Get, ANY, ANY, Stay),
    rule(PartialDerivative, N | E | C | T, N | E | S | T, Stay),
    rule(VariableDependencies, ANY, ANY, Stay),
    rule(ExitInitializationMode, N, N, ExitInitialization),
    rule(GetContinuousStates, N | E | C | T, 0, Stay),
    rule(GetNominals, N | E | C | T, 0, Stay),
    // 2.3.5 Event Mode
    rule(UpdateDiscreteStates, E, E, Stay),
    rule(EvaluateDiscreteStates, E, E, Stay),
    rule(EnterContinuousTimeMode, E, 0, To(State::ContinuousTimeMode)),
    rule(EnterStepMode, 0, E, To(State::StepMode)),
    rule(Terminate, E | C, E | S, To(State::Terminated)),
    // 3.2.2 Continuous-Time Mode, 4.2.1 Step Mode
    rule(EnterEventMode, C, S, To(State::EventMode)),
    rule(CompletedIntegratorStep, C, 0, Stay),
    rule(SetTime, C, 0, Stay),
    rule(SetContinuousStates, C, 0, Stay),
    rule(DoStep, 0, S, Stay),
    rule(OutputDerivatives, 0, S | T, Stay),
    // Clocks, configuration and Scheduled Execution: legal where the standard says,
    // refused by the FMU (no clocks, no structural parameters, not Scheduled Execution).
    rule(ClockGet, E, E, Stay),
    rule(ClockSet, E, E, Stay),
    rule(ClockTiming, N | E, N | E, Stay),
    rule(Configuration, I | E | S, I | E | S, Stay),
    rule(ActivateModelPartition, 0, 0, Stay),
];

pub fn rule_of(kind: Kind) -> Option<&'static Rule> {
    RULES.iter().find(|r| r.kind == kind)
}

/// Is a call of `kind` legal in `state` for the interface (`me`: Model Exchange)?
pub fn allowed(kind: Kind, state: State, me: bool) -> bool {
    rule_of(kind).is_some_and(|r| (if me { r.me } else { r.cs }) & bit(state) != 0)
}

impl Rule {
    /// The state after the call returned `status` in `state`.
    pub fn after(&self, state: State, status: Status, me: bool, event_mode_used: bool) -> State {
        match status {
            Status::Ok | Status::Warning => match self.then {
                Stay => state,
                To(s) => s,
                ExitInitialization if me || event_mode_used => State::EventMode,
                ExitInitialization => State::StepMode,
            },
            Status::Discard => state,
            Status::Error => State::Terminated,
            Status::Fatal => State::Fatal,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_kind_has_exactly_one_row() {
        for r in RULES {
            assert_eq!(
                RULES.iter().filter(|x| x.kind == r.kind).count(),
                1,
                "{:?}",
                r.kind
            );
        }
    }
}
