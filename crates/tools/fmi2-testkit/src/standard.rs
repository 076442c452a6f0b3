//! The calling-sequence tables of FMI 2.0.x, written out cell by cell from the standard
//! (section 3.2.3 for Model Exchange, section 4.2.4 for Co-Simulation; docs/
//! 3_2_model_exchange_api.adoc and 4_2_co-simulation_api.adoc of modelica/fmi-standard,
//! branch v2.0.x), not from the layer's `RULES`, so that a wrong row of the guard's table is
//! caught by the conformance run that shares nothing with it.
//!
//! A cell is "x" (allowed), empty, or a condition number. Conditions 2, 7 and CS 8
//! ("always, but values for debugging") allow the call for the variables the conformance run
//! uses (an output; any); conditions 1, 3-6 are rules per variable, decided for the variable
//! set (the run sets a continuous input); Model Exchange condition 8 (fmi2SetTime in Event
//! Mode) holds only for a pure discrete-time FMU.

use fmi2_export::state_machine::{Call, State};

/// A cell of the table.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Cell {
    Allowed,
    Forbidden,
    /// Set calls: allowed for the variables the condition names (`Cond::admits`).
    Set(Cond),
    /// fmi2SetTime in Event Mode: only for a pure discrete-time FMU (ME condition 8).
    PureDiscreteTime,
}

/// The set conditions of the tables (the same numbers in both, but ME 4/5 and CS 6 differ).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Cond {
    /// 1: variability != constant and initial = exact or approx (not an input: "this does
    /// not include inputs as they do not have an initial attribute", section 4.2.4).
    StartValues,
    /// 3: variability != constant and initial = exact, or causality = input.
    ExactOrInput,
    /// ME 4, CS 6: causality = input, or a tunable parameter.
    InputOrTunable,
    /// ME 5: a continuous input, or a continuous-time state.
    ContinuousInputOrState,
}

/// What the conformance run sets: which of the conditions admit a continuous input.
impl Cond {
    pub fn admits_continuous_input(self) -> bool {
        !matches!(self, Cond::StartValues)
    }
}

use Cell::{Allowed as X, Forbidden as O};

/// The cell for `call` in `state`; Model Exchange or Co-Simulation.
pub fn cell(call: Call, state: State, model_exchange: bool) -> Cell {
    let found = if model_exchange {
        let col = ME_COLUMNS.iter().position(|s| *s == state);
        me_row(call).zip(col).and_then(|(r, c)| r.get(c).copied())
    } else {
        let col = CS_COLUMNS.iter().position(|s| *s == state);
        cs_row(call).zip(col).and_then(|(r, c)| r.get(c).copied())
    };
    // None: not part of this interface, or a state it does not have (fatal: nothing).
    found.unwrap_or(O)
}

/// The columns after "start, end" (which takes no instance) and before "fatal" (empty in
/// every row of both tables).
pub const ME_COLUMNS: [State; 6] = [
    State::Instantiated,
    State::InitializationMode,
    State::EventMode,
    State::ContinuousTimeMode,
    State::Terminated,
    State::Error,
];
pub const CS_COLUMNS: [State; 8] = [
    State::Instantiated,
    State::InitializationMode,
    State::StepComplete,
    State::StepInProgress,
    State::StepFailed,
    State::StepCanceled,
    State::Terminated,
    State::Error,
];

/// Model Exchange, section 3.2.3: instantiated, Initialization Mode, Event Mode,
/// Continuous-Time Mode, terminated, error. None: the function is not part of the interface.
fn me_row(call: Call) -> Option<[Cell; 6]> {
    use Call::*;
    use Cell::Set;
    use Cond::*;
    Some(match call {
        SetDebugLogging => [X, X, X, X, X, X],
        FreeInstance => [X, X, X, X, X, X],
        SetupExperiment => [X, O, O, O, O, O],
        EnterInitializationMode => [X, O, O, O, O, O],
        ExitInitializationMode => [O, X, O, O, O, O],
        Terminate => [O, O, X, X, O, O],
        Reset => [X, X, X, X, X, X],
        // 2 (outputs, InitialUnknowns) in Initialization Mode, 7 in error.
        GetReal | GetInteger | GetBoolean | GetString => [O, X, X, X, X, X],
        SetReal => [
            Set(StartValues),
            Set(ExactOrInput),
            Set(InputOrTunable),
            Set(ContinuousInputOrState),
            O,
            O,
        ],
        SetInteger | SetBoolean | SetString => [
            Set(StartValues),
            Set(ExactOrInput),
            Set(InputOrTunable),
            O,
            O,
            O,
        ],
        GetFMUstate => [X, X, X, X, X, X],
        SetFMUstate
        | FreeFMUstate
        | SerializedFMUstateSize
        | SerializeFMUstate
        | DeSerializeFMUstate => [X, X, X, X, X, X],
        GetDirectionalDerivative => [O, X, X, X, X, X],
        EnterEventMode => [O, O, X, X, O, O],
        NewDiscreteStates => [O, O, X, O, O, O],
        EnterContinuousTimeMode => [O, O, X, O, O, O],
        CompletedIntegratorStep => [O, O, O, X, O, O],
        SetTime => [O, O, Cell::PureDiscreteTime, X, O, O],
        SetContinuousStates => [O, O, O, X, O, O],
        GetEventIndicators | GetContinuousStates | GetDerivatives => [O, X, X, X, X, X],
        GetNominalsOfContinuousStates => [X, X, X, X, X, X],
        SetRealInputDerivatives
        | GetRealOutputDerivatives
        | DoStep
        | CancelStep
        | GetStatus
        | GetRealStatus
        | GetIntegerStatus
        | GetBooleanStatus
        | GetStringStatus => return None,
    })
}

/// Co-Simulation, section 4.2.4: instantiated, Initialization Mode, stepComplete,
/// stepInProgress, stepFailed, stepCanceled, terminated, error.
fn cs_row(call: Call) -> Option<[Cell; 8]> {
    use Call::*;
    use Cell::Set;
    use Cond::*;
    Some(match call {
        SetDebugLogging => [X, X, X, X, X, X, X, X],
        FreeInstance => [X, X, X, O, X, X, X, X],
        SetupExperiment => [X, O, O, O, O, O, O, O],
        EnterInitializationMode => [X, O, O, O, O, O, O, O],
        ExitInitializationMode => [O, X, O, O, O, O, O, O],
        Terminate => [O, O, X, O, X, O, O, O],
        Reset => [X, X, X, O, X, X, X, X],
        // 2 in Initialization Mode, 8 in stepFailed, 7 in stepCanceled and error.
        GetReal | GetInteger | GetBoolean | GetString => [O, X, X, O, X, X, X, X],
        SetReal | SetInteger | SetBoolean | SetString => [
            Set(StartValues),
            Set(ExactOrInput),
            Set(InputOrTunable),
            O,
            O,
            O,
            O,
            O,
        ],
        GetFMUstate => [X, X, X, O, X, X, X, X],
        SetFMUstate
        | FreeFMUstate
        | SerializedFMUstateSize
        | SerializeFMUstate
        | DeSerializeFMUstate => [X, X, X, O, X, X, X, X],
        GetDirectionalDerivative => [O, X, X, O, X, X, X, X],
        SetRealInputDerivatives => [X, X, X, O, O, O, O, O],
        GetRealOutputDerivatives => [O, O, X, O, X, X, X, X],
        DoStep => [O, O, X, O, O, O, O, O],
        CancelStep => [O, O, O, X, O, O, O, O],
        GetStatus | GetRealStatus | GetIntegerStatus | GetBooleanStatus | GetStringStatus => {
            [O, O, X, X, X, O, X, O]
        }
        EnterEventMode
        | NewDiscreteStates
        | EnterContinuousTimeMode
        | CompletedIntegratorStep
        | SetTime
        | SetContinuousStates
        | GetDerivatives
        | GetEventIndicators
        | GetContinuousStates
        | GetNominalsOfContinuousStates => return None,
    })
}

/// Where this layer is deliberately more lenient than the table, each with its reason. A
/// conformance run accepts these calls; every other cell must be met exactly.
pub fn lenient(call: Call, state: State, model_exchange: bool) -> Option<&'static str> {
    match (call, state, model_exchange) {
        // Condition 1 excludes inputs in the instantiated state, but importers (and FMI 3.0,
        // where inputs have start values that may be set there) commonly set inputs
        // before initialization; the value is then the input's start.
        (Call::SetReal | Call::SetBoolean | Call::SetInteger, State::Instantiated, _) => {
            Some("an input set before initialization is taken as its start value")
        }
        // Condition 8: fmi2SetTime in Event Mode only for a pure discrete-time FMU. Setting
        // the time there to the current time is harmless, and masters do it.
        (Call::SetTime, State::EventMode, true) => {
            Some("fmi2SetTime in Event Mode is accepted (the standard: pure discrete-time FMUs)")
        }
        _ => None,
    }
}

/// Does the table allow `call` in `state` for some variable (a set cell: the rule per
/// variable decides), in an FMU with `n_states` continuous states?
pub fn table_allows(call: Call, state: State, model_exchange: bool, n_states: usize) -> bool {
    match cell(call, state, model_exchange) {
        Cell::Allowed | Cell::Set(_) => true,
        Cell::Forbidden => false,
        Cell::PureDiscreteTime => n_states == 0,
    }
}

/// Is `call` in `state` legal by the standard for the variables the conformance run uses
/// (a continuous Real input; a Boolean input or tunable parameter)?
pub fn legal(call: Call, state: State, model_exchange: bool, n_states: usize) -> bool {
    match cell(call, state, model_exchange) {
        Cell::Set(c) => c.admits_continuous_input(),
        _ => table_allows(call, state, model_exchange, n_states),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use fmi2_export::state_machine::{RULES, allowed};

    /// The guard's table against the standard's, cell by cell, in every state of both
    /// interfaces (for an FMU with states); the only differences are the listed leniencies.
    #[test]
    fn the_guards_table_is_the_standards() {
        let mut differ = Vec::new();
        for me in [true, false] {
            let states: &[State] = if me { &ME_COLUMNS } else { &CS_COLUMNS };
            for rule in RULES {
                for &s in states.iter().chain([State::Fatal].iter()) {
                    let std = table_allows(rule.call, s, me, 1);
                    let guard = allowed(rule.call, s, me);
                    if std != guard && !(guard && lenient(rule.call, s, me).is_some()) {
                        differ.push(format!(
                            "{} in {s:?} ({}): standard {std}, guard {guard}",
                            rule.name,
                            if me { "ME" } else { "CS" }
                        ));
                    }
                }
            }
        }
        assert!(differ.is_empty(), "{differ:#?}");
    }

    #[test]
    fn every_call_has_a_row_in_at_least_one_interface() {
        for rule in RULES {
            assert!(
                me_row(rule.call).is_some() || cs_row(rule.call).is_some(),
                "{}",
                rule.name
            );
        }
    }
}
