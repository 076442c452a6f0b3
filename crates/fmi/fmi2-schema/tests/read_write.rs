//! The schema reads what it writes, byte for byte, and reads files other tools write.
#![allow(clippy::unwrap_used, clippy::indexing_slicing)]

use fmi2_schema::{Causality, Initial, Variability, from_xml, to_xml};

fn committed(name: &str) -> String {
    std::fs::read_to_string(format!(
        "{}/../../../modelDescription/{name}.xml",
        env!("CARGO_MANIFEST_DIR")
    ))
    .unwrap()
}

#[test]
fn every_committed_model_description_reads_and_writes_back_identically() {
    for name in ["tora_plant", "tora_ctrl", "testmodel"] {
        let xml = committed(name);
        let doc = from_xml(&xml).unwrap();
        assert!(!doc.model_variables.scalar_variable.is_empty(), "{name}");
        assert_eq!(to_xml(&doc).unwrap(), xml, "{name}");
    }
}

#[test]
fn typed_fields_read_as_the_standard_defines_them() {
    let doc = from_xml(&committed("tora_plant")).unwrap();
    let eps = doc
        .model_variables
        .scalar_variable
        .iter()
        .find(|v| v.name == "eps")
        .unwrap();
    assert_eq!(eps.causality, Causality::Parameter);
    assert_eq!(eps.variability, Variability::Fixed);
    assert_eq!(eps.initial, Some(Initial::Exact));
    let real = eps.real.as_ref().unwrap();
    assert_eq!(
        (real.min, real.max, real.start),
        // 0 < eps < 1: declared by the accepted doubles next to the bounds.
        (Some(5e-324), Some(0.9999999999999999), Some(0.2))
    );
    let cs = doc.co_simulation.unwrap();
    assert!(cs.can_get_and_set_fmu_state && cs.provides_directional_derivative);
    assert_eq!(cs.max_output_derivative_order, 1);
    assert_eq!(doc.default_experiment.unwrap().stop_time, Some(10.0));
}

/// Written by hand from the standard's schema (fmi2ModelDescription.xsd): elements this
/// project never writes, optional attributes left out, xs:double infinities.
const FOREIGN: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
  fmiVersion="2.0" modelName="Foreign" guid="{00000000-0000-0000-0000-000000000001}"
  numberOfEventIndicators="1">
  <CoSimulation modelIdentifier="foreign" canHandleVariableCommunicationStepSize="true">
    <SourceFiles><File name="all.c"/></SourceFiles>
  </CoSimulation>
  <UnitDefinitions><Unit name="m"><BaseUnit m="1"/></Unit></UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Mode"><Enumeration><Item name="a" value="1"/></Enumeration></SimpleType>
  </TypeDefinitions>
  <VendorAnnotations><Tool name="x"><anything/></Tool></VendorAnnotations>
  <ModelVariables>
    <ScalarVariable name="time" valueReference="0" causality="independent">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="h" valueReference="1" initial="exact">
      <Real start="1" min="-INF" max="INF" declaredType="Height"/>
      <Annotations><Tool name="y"/></Annotations>
    </ScalarVariable>
    <ScalarVariable name="der(h)" valueReference="2">
      <Real derivative="2"/>
    </ScalarVariable>
    <ScalarVariable name="label" valueReference="0" causality="parameter" variability="fixed">
      <String start="hello"/>
    </ScalarVariable>
    <ScalarVariable name="mode" valueReference="0" causality="input" variability="discrete">
      <Enumeration declaredType="Mode" start="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Derivatives><Unknown index="3"/></Derivatives>
  </ModelStructure>
</fmiModelDescription>
"#;

#[test]
fn a_file_from_another_tool_reads_with_the_standard_defaults() {
    let doc = from_xml(FOREIGN).unwrap();
    assert!(doc.model_exchange.is_none());
    assert_eq!(doc.co_simulation.unwrap().model_identifier, "foreign");
    assert_eq!(doc.variable_naming_convention, "flat");
    assert_eq!(doc.number_of_event_indicators, 1);
    let v = &doc.model_variables.scalar_variable;
    assert_eq!(v.len(), 5);
    assert_eq!(v[0].causality, Causality::Independent);
    // Absent causality and variability: local and continuous.
    assert_eq!(
        (v[1].causality, v[1].variability),
        (Causality::Local, Variability::Continuous)
    );
    let h = v[1].real.as_ref().unwrap();
    assert_eq!(
        (h.min, h.max),
        (Some(f64::NEG_INFINITY), Some(f64::INFINITY))
    );
    assert_eq!(v[2].derivative(), Some(2));
    assert_eq!(
        v.iter().map(|v| v.type_name()).collect::<Vec<_>>(),
        ["Real", "Real", "Real", "String", "Enumeration"]
    );
    assert_eq!(doc.model_structure.derivatives.unwrap().unknown[0].index, 3);
}

#[test]
fn a_broken_file_is_refused_with_the_reason() {
    let no_vr = FOREIGN.replace(r#"name="h" valueReference="1""#, r#"name="h""#);
    let e = from_xml(&no_vr).unwrap_err();
    assert!(e.contains("valueReference"), "{e}");
    let bad_number = FOREIGN.replace(r#"start="1" min"#, r#"start="one" min"#);
    let e = from_xml(&bad_number).unwrap_err();
    assert!(e.contains("\"one\" is not a number"), "{e}");
    let e = from_xml("<fmiModelDescription").unwrap_err();
    assert!(e.starts_with("modelDescription.xml:"), "{e}");
}
