//! The committed modelDescription/ copies (FMI 2.0, and FMI 3.0 under fmi3/) are exactly what the variable table generates.
//! the loop tora_cosim::system() describes.
#![allow(clippy::unwrap_used)]

use fmi2_host::system::System;

#[test]
fn generated_system_matches_the_committed_copy() {
    check(tora_cosim::system(), "modelDescription/tora_loop.json");
}

#[test]
fn generated_physical_system_matches_the_committed_copy() {
    check(tora_cosim::rtac_system(), "modelDescription/rtac_loop.json");
}

fn check(sys: System, committed: &str) {
    let json = sys.to_json().unwrap();
    fmu_build::check_committed(committed, &json).unwrap();
    // It reads back as the same system, and names only what the FMUs have.
    assert_eq!(System::from_json(&json).unwrap(), sys);
    for (fmu, var) in sys
        .connections
        .iter()
        .flat_map(|c| [(&c.from, &c.output), (&c.to, &c.input)])
        .chain(
            sys.cases
                .iter()
                .flat_map(|c| c.settings.iter().map(|s| (&s.component, &s.variable))),
        )
    {
        let id = &sys
            .components
            .iter()
            .find(|c| &c.name == fmu)
            .unwrap()
            .model_identifier;
        let xml = std::fs::read_to_string(format!(
            "{}/../../../modelDescription/{id}.xml",
            env!("CARGO_MANIFEST_DIR")
        ))
        .unwrap();
        let d = fmi2_host::Description::parse(&xml).unwrap();
        assert!(d.vr(var).is_some(), "{id} has no variable {var}");
    }
}

#[test]
fn a_system_that_names_an_unknown_component_is_refused() {
    let mut sys = tora_cosim::system();
    sys.connections[0].to = "controller".into();
    let e = System::from_json(&sys.to_json().unwrap()).unwrap_err();
    assert!(e.contains("no component \"controller\""), "{e}");
    let e = tora_cosim::system().case("3").unwrap_err();
    assert_eq!(e, "case 3: tora_loop has cases 1, 2");
}
