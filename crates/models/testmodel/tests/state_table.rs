//! Every function in every state, for both interfaces, generated from the state table.

mod common;

use fmi2_export::state_machine::RULES;
use fmi2_host::{Instance, Kind, OK};
use fmi2_testkit::Spec;

/// The value references, as the table hands them out.
static R: std::sync::LazyLock<testmodel::Refs> =
    std::sync::LazyLock::new(<testmodel::Oscillator as fmi2_export::Model>::refs);

fn fail_step(i: &Instance) -> u32 {
    assert_eq!(i.set_real(&[R.u], &[1e308]), OK);
    i.do_step(0.0, 1e6)
}

/// The conformance run's view of the model, from its table.
fn spec() -> Spec {
    Spec {
        input: R.u.vr(),
        input_value: 0.0,
        output: R.x.vr(),
        n_states: <testmodel::Oscillator as fmi2_export::Model>::info()
            .states()
            .len(),
        boolean: Some(R.panic.vr()),
        fail_step,
    }
}

#[test]
fn co_simulation_every_call_in_every_state() {
    let fmu = common::load("table-cs");
    let n = fmi2_testkit::conformance::every_call_in_every_state(&fmu, Kind::CoSimulation, &spec());
    // 6 reachable states (all but fatal) x 41 functions with an instance.
    assert_eq!(n, 6 * RULES.len());
}

#[test]
fn model_exchange_every_call_in_every_state() {
    let fmu = common::load("table-me");
    let n =
        fmi2_testkit::conformance::every_call_in_every_state(&fmu, Kind::ModelExchange, &spec());
    assert_eq!(n, 6 * RULES.len());
}
