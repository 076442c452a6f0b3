//! modelDescription.xml (FMI 2.0, section 2.2) as typed serde structs: the export layer
//! writes a [`ModelDescription`] with [`to_xml`], the importer reads one with [`from_xml`].
//! One schema for both directions, so a field the writer adds is a field the reader sees.
//!
//! Only the elements this project uses are modelled; the reader ignores the rest
//! (TypeDefinitions, VendorAnnotations, Annotations, unknown attributes), so a file edited
//! by another tool still reads. Attributes the standard makes optional are optional here,
//! with the standard's defaults where it gives one.

use serde::{Deserialize, Deserializer, Serialize, Serializer};

/// Causality, variability and initial: the core's types, one definition for the layer
/// that writes the XML and the importer that reads it.
pub use fmu_core::variables::{Causality, Initial, Variability};

/// `<fmiModelDescription>`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename = "fmiModelDescription")]
pub struct ModelDescription {
    #[serde(rename = "@fmiVersion")]
    pub fmi_version: String,
    #[serde(rename = "@modelName")]
    pub model_name: String,
    #[serde(rename = "@guid")]
    pub guid: String,
    #[serde(rename = "@description", default)]
    pub description: String,
    #[serde(rename = "@version", default)]
    pub version: String,
    #[serde(rename = "@generationTool", default)]
    pub generation_tool: String,
    #[serde(rename = "@variableNamingConvention", default = "flat")]
    pub variable_naming_convention: String,
    #[serde(rename = "@numberOfEventIndicators", default)]
    pub number_of_event_indicators: u32,
    #[serde(
        rename = "ModelExchange",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub model_exchange: Option<ModelExchange>,
    #[serde(
        rename = "CoSimulation",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub co_simulation: Option<CoSimulation>,
    #[serde(
        rename = "UnitDefinitions",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub unit_definitions: Option<UnitDefinitions>,
    #[serde(
        rename = "LogCategories",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub log_categories: Option<LogCategories>,
    #[serde(
        rename = "DefaultExperiment",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub default_experiment: Option<DefaultExperiment>,
    #[serde(rename = "ModelVariables")]
    pub model_variables: ModelVariables,
    #[serde(rename = "ModelStructure", default)]
    pub model_structure: ModelStructure,
}

fn flat() -> String {
    "flat".into()
}

/// `<ModelExchange>`: the capability flags (section 3.3.1).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct ModelExchange {
    #[serde(rename = "@modelIdentifier")]
    pub model_identifier: String,
    #[serde(rename = "@canNotUseMemoryManagementFunctions", default)]
    pub can_not_use_memory_management_functions: bool,
    #[serde(rename = "@canGetAndSetFMUstate", default)]
    pub can_get_and_set_fmu_state: bool,
    #[serde(rename = "@canSerializeFMUstate", default)]
    pub can_serialize_fmu_state: bool,
    #[serde(rename = "@providesDirectionalDerivative", default)]
    pub provides_directional_derivative: bool,
}

/// `<CoSimulation>`: the capability flags (section 4.3.1).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct CoSimulation {
    #[serde(rename = "@modelIdentifier")]
    pub model_identifier: String,
    #[serde(rename = "@canHandleVariableCommunicationStepSize", default)]
    pub can_handle_variable_communication_step_size: bool,
    #[serde(rename = "@canInterpolateInputs", default)]
    pub can_interpolate_inputs: bool,
    #[serde(rename = "@maxOutputDerivativeOrder", default)]
    pub max_output_derivative_order: u32,
    /// Spelled as in the standard's schema.
    #[serde(rename = "@canRunAsynchronuously", default)]
    pub can_run_asynchronuously: bool,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess", default)]
    pub can_be_instantiated_only_once_per_process: bool,
    #[serde(rename = "@canNotUseMemoryManagementFunctions", default)]
    pub can_not_use_memory_management_functions: bool,
    #[serde(rename = "@canGetAndSetFMUstate", default)]
    pub can_get_and_set_fmu_state: bool,
    #[serde(rename = "@canSerializeFMUstate", default)]
    pub can_serialize_fmu_state: bool,
    #[serde(rename = "@providesDirectionalDerivative", default)]
    pub provides_directional_derivative: bool,
}

/// `<UnitDefinitions>`.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct UnitDefinitions {
    #[serde(rename = "Unit", default)]
    pub unit: Vec<Unit>,
}

/// `<Unit>` with its SI base unit.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Unit {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "BaseUnit", skip_serializing_if = "Option::is_none", default)]
    pub base_unit: Option<BaseUnit>,
}

/// `<BaseUnit>`: exponents of the SI base units (absent means 0), factor (absent: 1) and
/// offset (absent: 0), in the standard's attribute order.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct BaseUnit {
    #[serde(rename = "@kg", skip_serializing_if = "Option::is_none", default)]
    pub kg: Option<i32>,
    #[serde(rename = "@m", skip_serializing_if = "Option::is_none", default)]
    pub m: Option<i32>,
    #[serde(rename = "@s", skip_serializing_if = "Option::is_none", default)]
    pub s: Option<i32>,
    #[serde(rename = "@A", skip_serializing_if = "Option::is_none", default)]
    pub a: Option<i32>,
    #[serde(rename = "@K", skip_serializing_if = "Option::is_none", default)]
    pub k: Option<i32>,
    #[serde(rename = "@mol", skip_serializing_if = "Option::is_none", default)]
    pub mol: Option<i32>,
    #[serde(rename = "@cd", skip_serializing_if = "Option::is_none", default)]
    pub cd: Option<i32>,
    #[serde(rename = "@rad", skip_serializing_if = "Option::is_none", default)]
    pub rad: Option<i32>,
    #[serde(rename = "@factor", skip_serializing_if = "Option::is_none", default)]
    pub factor: Option<f64>,
    #[serde(rename = "@offset", skip_serializing_if = "Option::is_none", default)]
    pub offset: Option<f64>,
}

impl From<&fmu_core::variables::Unit> for Unit {
    /// The core's unit with its base unit (both versions write units alike).
    fn from(u: &fmu_core::variables::Unit) -> Unit {
        Unit {
            name: u.name.to_string(),
            base_unit: Some(BaseUnit::from(&u.base)),
        }
    }
}

impl From<&fmu_core::variables::BaseUnit> for BaseUnit {
    /// Each exponent written only when not 0, factor when not 1, offset when not 0.
    fn from(b: &fmu_core::variables::BaseUnit) -> BaseUnit {
        let e = |x: i32| (x != 0).then_some(x);
        BaseUnit {
            kg: e(b.kg),
            m: e(b.m),
            s: e(b.s),
            a: e(b.a),
            k: e(b.k),
            mol: e(b.mol),
            cd: e(b.cd),
            rad: e(b.rad),
            factor: (b.factor != 1.0).then_some(b.factor),
            offset: (b.offset != 0.0).then_some(b.offset),
        }
    }
}

/// `<LogCategories>`.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct LogCategories {
    #[serde(rename = "Category", default)]
    pub category: Vec<Category>,
}

/// `<Category>`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Category {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(
        rename = "@description",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub description: Option<String>,
}

/// `<DefaultExperiment>`: every attribute optional.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct DefaultExperiment {
    #[serde(
        rename = "@startTime",
        with = "real_opt",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub start_time: Option<f64>,
    #[serde(
        rename = "@stopTime",
        with = "real_opt",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub stop_time: Option<f64>,
    #[serde(
        rename = "@tolerance",
        with = "real_opt",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub tolerance: Option<f64>,
    #[serde(
        rename = "@stepSize",
        with = "real_opt",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub step_size: Option<f64>,
}

/// `<ModelVariables>`.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct ModelVariables {
    #[serde(rename = "ScalarVariable", default)]
    pub scalar_variable: Vec<ScalarVariable>,
}

/// `<ScalarVariable>` with exactly one type element.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ScalarVariable {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@valueReference")]
    pub value_reference: u32,
    #[serde(rename = "@description", default)]
    pub description: String,
    #[serde(rename = "@causality", default)]
    pub causality: Causality,
    #[serde(rename = "@variability", default)]
    pub variability: Variability,
    #[serde(rename = "@initial", skip_serializing_if = "Option::is_none", default)]
    pub initial: Option<Initial>,
    #[serde(rename = "Real", skip_serializing_if = "Option::is_none", default)]
    pub real: Option<Real>,
    #[serde(rename = "Integer", skip_serializing_if = "Option::is_none", default)]
    pub integer: Option<Integer>,
    #[serde(rename = "Boolean", skip_serializing_if = "Option::is_none", default)]
    pub boolean: Option<Boolean>,
    #[serde(rename = "String", skip_serializing_if = "Option::is_none", default)]
    pub string: Option<StringType>,
    #[serde(
        rename = "Enumeration",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub enumeration: Option<Enumeration>,
}

impl ScalarVariable {
    /// The type element's name: Real, Integer, Boolean, String or Enumeration.
    pub fn type_name(&self) -> &'static str {
        if self.real.is_some() {
            "Real"
        } else if self.integer.is_some() {
            "Integer"
        } else if self.boolean.is_some() {
            "Boolean"
        } else if self.string.is_some() {
            "String"
        } else if self.enumeration.is_some() {
            "Enumeration"
        } else {
            "none"
        }
    }
    /// For a derivative: the 1-based index of its state in ModelVariables.
    pub fn derivative(&self) -> Option<usize> {
        self.real.as_ref().and_then(|r| r.derivative)
    }
}

/// `<Real>`.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Real {
    #[serde(rename = "@unit", skip_serializing_if = "Option::is_none", default)]
    pub unit: Option<String>,
    #[serde(
        rename = "@min",
        with = "real_opt",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub min: Option<f64>,
    #[serde(
        rename = "@max",
        with = "real_opt",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub max: Option<f64>,
    #[serde(
        rename = "@nominal",
        with = "real_opt",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub nominal: Option<f64>,
    #[serde(
        rename = "@start",
        with = "real_opt",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub start: Option<f64>,
    #[serde(
        rename = "@derivative",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub derivative: Option<usize>,
}

/// `<Integer>`.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Integer {
    #[serde(rename = "@min", skip_serializing_if = "Option::is_none", default)]
    pub min: Option<i32>,
    #[serde(rename = "@max", skip_serializing_if = "Option::is_none", default)]
    pub max: Option<i32>,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none", default)]
    pub start: Option<i32>,
}

/// `<Boolean>`.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Boolean {
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none", default)]
    pub start: Option<bool>,
}

/// `<String>` (read only: this project's models have none).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct StringType {
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none", default)]
    pub start: Option<String>,
}

/// `<Enumeration>` (read only: this project's models have none).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Enumeration {
    #[serde(rename = "@declaredType", default)]
    pub declared_type: String,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none", default)]
    pub start: Option<i32>,
}

/// `<ModelStructure>` (section 2.2.8).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct ModelStructure {
    #[serde(rename = "Outputs", skip_serializing_if = "Option::is_none", default)]
    pub outputs: Option<Unknowns>,
    #[serde(
        rename = "Derivatives",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub derivatives: Option<Unknowns>,
    #[serde(
        rename = "InitialUnknowns",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub initial_unknowns: Option<Unknowns>,
}

/// A list of `<Unknown>`.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Unknowns {
    #[serde(rename = "Unknown", default)]
    pub unknown: Vec<Unknown>,
}

/// `<Unknown>`: a 1-based index into ModelVariables and what it depends on.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Unknown {
    #[serde(rename = "@index")]
    pub index: usize,
    /// Space-separated 1-based indices; absent means "depends on all knowns".
    #[serde(
        rename = "@dependencies",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub dependencies: Option<String>,
    #[serde(
        rename = "@dependenciesKind",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub dependencies_kind: Option<String>,
}

/// Reals as the shortest text that reads back to the same double ("100.0", "1e-8"), so a
/// start value survives the round trip bit for bit.
mod real_opt {
    use super::*;

    pub fn serialize<S: Serializer>(v: &Option<f64>, s: S) -> Result<S::Ok, S::Error> {
        match v {
            Some(x) => s.serialize_str(&format!("{x:?}")),
            None => s.serialize_none(),
        }
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Option<f64>, D::Error> {
        let text = Option::<String>::deserialize(d)?;
        match text {
            None => Ok(None),
            Some(t) => match t.trim() {
                // xs:double spells the infinities INF and -INF.
                "INF" | "inf" => Ok(Some(f64::INFINITY)),
                "-INF" | "-inf" => Ok(Some(f64::NEG_INFINITY)),
                x => x
                    .parse()
                    .map(Some)
                    .map_err(|_| serde::de::Error::custom(format!("{t:?} is not a number"))),
            },
        }
    }
}

/// The document as modelDescription.xml: UTF-8, two-space indent, a final line end.
pub fn to_xml(doc: &ModelDescription) -> Result<String, String> {
    let mut body = String::new();
    let mut ser = quick_xml::se::Serializer::new(&mut body);
    ser.indent(' ', 2);
    doc.serialize(ser)
        .map_err(|e| format!("cannot write modelDescription.xml: {e}"))?;
    Ok(format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n{body}\n"
    ))
}

/// Read modelDescription.xml.
pub fn from_xml(xml: &str) -> Result<ModelDescription, String> {
    quick_xml::de::from_str(xml).map_err(|e| format!("modelDescription.xml: {e}"))
}
