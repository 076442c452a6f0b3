//! The variable table's unit tests.

use super::*;
use crate::table::units;

pub(crate) fn info(vars: Vec<Variable>) -> ModelInfo {
    ModelInfo {
        model_name: "m",
        model_identifier: "m",
        description: "",
        version: "0",
        units: vec![units::RAD],
        experiment: DefaultExperiment {
            start: 0.0,
            stop: 1.0,
            tolerance: 1e-6,
            step: 0.1,
        },
        variables: vars,
        equations_html: "",
        exact_derivatives: false,
        initial_knowns: None,
    }
}

/// A hand-numbered variable, to build inconsistent tables.
fn at(mut v: Variable, vr: u32) -> Variable {
    v.vr = vr;
    v
}

/// The packager writes no FMU whose table is inconsistent: validate (which every XML
/// writer calls first) refuses.
#[test]
fn inconsistent_tables_are_refused_with_the_reason() {
    let ok = || {
        vec![
            at(Variable::output("x", ""), 0),
            at(Variable::derivative("der(x)", crate::RealRef::of(0), ""), 1),
        ]
    };
    assert!(info(ok()).validate().is_ok());
    let cases: Vec<(Vec<Variable>, &str)> = vec![
        (
            {
                let mut v = ok();
                v.push(at(Variable::input("x", 0.0, ""), 2));
                v
            },
            "used twice",
        ),
        (
            {
                let mut v = ok();
                v.push(at(Variable::input("u", 0.0, ""), 5));
                v
            },
            "not 0..3",
        ),
        (
            {
                let mut v = ok();
                v.push(at(Variable::parameter("p", 5.0, "").range(0.0, 1.0), 2));
                v
            },
            "outside [min, max]",
        ),
        (
            {
                let mut v = ok();
                v.push(at(
                    Variable::parameter("p", 0.0, "").unit(units::RAD_PER_S),
                    2,
                ));
                v
            },
            "does not declare so",
        ),
        (
            {
                let mut v = ok();
                v.push(at(
                    Variable::derivative("der(q)", crate::RealRef::of(9), ""),
                    2,
                ));
                v
            },
            "unknown Real 9",
        ),
        (
            {
                let mut v = ok();
                v.push(at(
                    Variable::output("y", "").depends_on(&[crate::RealRef::of(0)]),
                    2,
                ));
                v
            },
            "not a Real input",
        ),
    ];
    for (vars, want) in cases {
        let e = info(vars).validate().unwrap_err();
        assert!(e.contains(want), "{e}");
    }
}
