//! Every function in every state, for both interfaces, generated from the state table.

mod common;

use fmi2_export::state_machine::RULES;
use fmi2_host::{Instance, Kind, OK};
use fmi2_testkit::Spec;
use fmi2_testmodel::{PANIC, U, X};

fn fail_step(i: &Instance) -> u32 {
    assert_eq!(i.set_real(&[U], &[1e308]), OK);
    i.do_step(0.0, 1e6)
}

const SPEC: Spec = Spec {
    input: U,
    input_value: 0.0,
    output: X,
    n_states: 2,
    boolean: Some(PANIC),
    fail_step,
};

#[test]
fn co_simulation_every_call_in_every_state() {
    let fmu = common::load("table-cs");
    let n = fmi2_testkit::conformance::every_call_in_every_state(&fmu, Kind::CoSimulation, &SPEC);
    // 6 reachable states (all but fatal) x 41 functions with an instance.
    assert_eq!(n, 6 * RULES.len());
}

#[test]
fn model_exchange_every_call_in_every_state() {
    let fmu = common::load("table-me");
    let n = fmi2_testkit::conformance::every_call_in_every_state(&fmu, Kind::ModelExchange, &SPEC);
    assert_eq!(n, 6 * RULES.len());
}
