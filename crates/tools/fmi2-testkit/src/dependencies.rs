//! The InitialUnknowns' dependencies of a described model by name, for tests that write
//! the expected ones from the equations.

use std::collections::BTreeSet;

/// Names as a set (the expectation's side).
pub fn names(names: &[&str]) -> BTreeSet<String> {
    names.iter().map(|s| s.to_string()).collect()
}

/// The names of the knowns the initial unknown `unknown` is declared to depend on; a
/// name that is no variable fails the test (rather than reading as no dependency).
pub fn of(info: &fmu_core::ModelInfo, unknown: &str) -> BTreeSet<String> {
    let i = info.variables.iter().position(|v| v.name == unknown);
    assert!(i.is_some(), "no variable named {unknown}");
    (i.map(|i| info.initial_dependencies(i))
        .unwrap_or_default()
        .into_iter())
    .filter_map(|k| info.variables.get(k).map(|v| v.name.clone()))
    .collect()
}
