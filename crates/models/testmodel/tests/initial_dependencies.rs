//! The InitialUnknowns' dependencies the test model declares are those of its equations,
//! written out here (x(0) = x0, v(0) = 0, x' = v, v' = -omega^2 x + u, y = x + k u), as the
//! layer's probe finds them by asking the model (instance/probe.rs).
#![allow(clippy::unwrap_used)]

use fmi2_testkit::dependencies::{names as set, of};

#[test]
fn each_initial_unknown_depends_on_what_the_equations_say() {
    let info = fmu_core::described_model::<testmodel::Oscillator>();
    let name = |i: usize| info.variables[i].name.clone();
    let deps = |u: &str| of(&info, u);
    let unknowns: Vec<String> = info.initial_unknowns().into_iter().map(name).collect();
    assert_eq!(unknowns, ["x", "der(x)", "v", "der(v)", "y"]);
    // panic enters every unknown: an evaluation that panics changes them all (the probe
    // counts a failed evaluation as a dependency of everything it was asked for).
    let with_panic = |names: &[&str]| {
        let mut s = set(names);
        s.insert("panic".into());
        s
    };
    assert_eq!(deps("x"), with_panic(&["x0"]));
    assert_eq!(deps("der(x)"), with_panic(&[]));
    assert_eq!(deps("v"), with_panic(&[]));
    assert_eq!(deps("der(v)"), with_panic(&["omega", "x0", "u"]));
    assert_eq!(deps("y"), with_panic(&["x0", "k", "u"]));
}
