//! The committed FMI 3.0 model descriptions read through the schema and write back byte
//! for byte: every attribute the writer emits is one the reader keeps, typed.

use fmi3_schema::{Causality, DependencyKind, Variable, from_xml, to_xml};
use std::path::PathBuf;

fn committed() -> Vec<(String, String)> {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../modelDescription/fmi3");
    let mut out = Vec::new();
    for e in std::fs::read_dir(&dir).into_iter().flatten().flatten() {
        let p = e.path();
        if p.extension().is_some_and(|x| x == "xml") {
            let text = std::fs::read_to_string(&p).unwrap_or_default();
            out.push((p.display().to_string(), text));
        }
    }
    out.sort();
    out
}

#[test]
fn every_committed_description_reads_and_writes_back_identically() {
    let docs = committed();
    assert!(docs.len() >= 5, "found {} FMI 3.0 descriptions", docs.len());
    for (path, text) in docs {
        let doc = from_xml(&text).unwrap_or_else(|e| panic!("{path}: {e}"));
        assert_eq!(doc.fmi_version, "3.0", "{path}");
        let again = to_xml(&doc).unwrap_or_else(|e| panic!("{path}: {e}"));
        assert!(again == text, "{path} does not write back identically");
    }
}

#[test]
fn the_controller_reads_as_typed_variables_and_dependencies() {
    let (_, text) = (committed().into_iter())
        .find(|(p, _)| p.ends_with("tora_ctrl.xml"))
        .unwrap_or_default();
    let doc = from_xml(&text).unwrap_or_else(|e| panic!("{e}"));
    let vars = &doc.model_variables.variables;
    // time first, as value reference 0.
    let Some(Variable::Float64(time)) = vars.first() else {
        panic!("the first variable is not Float64 time: {:?}", vars.first());
    };
    assert_eq!((time.name.as_str(), time.value_reference), ("time", 0));
    assert_eq!(time.causality, Causality::Independent);
    let vr = |n: &str| {
        vars.iter()
            .find(|v| v.name() == n)
            .map(Variable::value_reference)
    };
    let u = vr("u").unwrap_or_default();
    let out = (doc.model_structure.outputs.iter())
        .find(|o| o.value_reference == u)
        .unwrap_or_else(|| panic!("u is not an output"));
    // u feeds through from the measured x1..x4 and r.
    let deps = out.dependencies.clone().unwrap_or_default();
    for n in ["x1", "x2", "x3", "x4", "r"] {
        let d = vr(n).unwrap_or_else(|| panic!("no variable {n}"));
        assert!(deps.contains(&d), "u does not depend on {n}: {deps:?}");
    }
    let kinds = out.dependencies_kind.clone().unwrap_or_default();
    assert_eq!(kinds.len(), deps.len());
    assert!(kinds.iter().all(|k| *k == DependencyKind::Dependent));
    // An integer parameter reads as Int32 with its start.
    let seed = vars.iter().find(|v| v.name() == "noise_seed");
    assert!(
        matches!(seed, Some(Variable::Int32(s)) if s.start == Some(vec![1])),
        "{seed:?}"
    );
}
