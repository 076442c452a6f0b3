//! modelDescription.xml (FMI 3.0, section 2.4) as typed serde structs: the FMI 3.0 shell
//! builds a [`ModelDescription`] and writes it with [`to_xml`]; [`from_xml`] reads one back.
//! The FMI 3.0 counterpart of fmi2-schema, with the same conventions: only the elements
//! this project uses, optional attributes optional, reals as the shortest text that reads
//! back to the same double.
//!
//! FMI 3.0 types each variable by its element (`<Float64>`, `<Int32>`, `<Boolean>`), gives
//! arrays a `<Dimension>` and lists their start values separated by spaces, and names the
//! ModelStructure's unknowns by value reference (FMI 2.0: by index).

use serde::{Deserialize, Deserializer, Serialize, Serializer};

/// The elements FMI 3.0 keeps from FMI 2.0 unchanged for what this project writes: units
/// (section 2.4.3), log categories (2.4.5) and the default experiment (2.4.6).
pub use fmi2_schema::{
    BaseUnit, Category, DefaultExperiment, LogCategories, Unit, UnitDefinitions,
};
/// Causality, variability and initial: the core's types, spelled as both versions spell them.
pub use fmu_core::variables::{Causality, Initial, Variability};

/// `<fmiModelDescription>`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename = "fmiModelDescription")]
pub struct ModelDescription {
    #[serde(rename = "@fmiVersion")]
    pub fmi_version: String,
    #[serde(rename = "@modelName")]
    pub model_name: String,
    #[serde(rename = "@instantiationToken")]
    pub instantiation_token: String,
    #[serde(rename = "@description", default)]
    pub description: String,
    #[serde(rename = "@version", default)]
    pub version: String,
    #[serde(rename = "@generationTool", default)]
    pub generation_tool: String,
    #[serde(rename = "@variableNamingConvention", default = "flat")]
    pub variable_naming_convention: String,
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

/// A struct of an interface's capability flags: those both interfaces have (section
/// 2.4.2), first, then the interface's own. A macro rather than `#[serde(flatten)]`,
/// which reads through serde's untyped buffer, where attribute text does not read back
/// as a number or a boolean.
macro_rules! capabilities {
    ($(#[$doc:meta])* $name:ident { $($(#[$fa:meta])* pub $f:ident: $t:ty,)* }) => {
        $(#[$doc])*
        #[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
        pub struct $name {
            #[serde(rename = "@modelIdentifier")]
            pub model_identifier: String,
            #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess", default)]
            pub can_be_instantiated_only_once_per_process: bool,
            #[serde(rename = "@canGetAndSetFMUState", default)]
            pub can_get_and_set_fmu_state: bool,
            #[serde(rename = "@canSerializeFMUState", default)]
            pub can_serialize_fmu_state: bool,
            #[serde(rename = "@providesDirectionalDerivatives", default)]
            pub provides_directional_derivatives: bool,
            #[serde(rename = "@providesAdjointDerivatives", default)]
            pub provides_adjoint_derivatives: bool,
            #[serde(rename = "@providesPerElementDependencies", default)]
            pub provides_per_element_dependencies: bool,
            $($(#[$fa])* pub $f: $t,)*
        }
    };
}

capabilities! {
    /// `<ModelExchange>` (section 3.3).
    ModelExchange {
        #[serde(rename = "@needsCompletedIntegratorStep", default)]
        pub needs_completed_integrator_step: bool,
        #[serde(rename = "@providesEvaluateDiscreteStates", default)]
        pub provides_evaluate_discrete_states: bool,
    }
}

capabilities! {
    /// `<CoSimulation>` (section 4.3).
    CoSimulation {
        #[serde(rename = "@canHandleVariableCommunicationStepSize", default)]
        pub can_handle_variable_communication_step_size: bool,
        #[serde(rename = "@maxOutputDerivativeOrder", default)]
        pub max_output_derivative_order: u32,
        #[serde(rename = "@providesIntermediateUpdate", default)]
        pub provides_intermediate_update: bool,
        #[serde(rename = "@mightReturnEarlyFromDoStep", default)]
        pub might_return_early_from_do_step: bool,
        #[serde(rename = "@canReturnEarlyAfterIntermediateUpdate", default)]
        pub can_return_early_after_intermediate_update: bool,
        #[serde(rename = "@hasEventMode", default)]
        pub has_event_mode: bool,
        #[serde(rename = "@providesEvaluateDiscreteStates", default)]
        pub provides_evaluate_discrete_states: bool,
    }
}

/// `<ModelVariables>`: the variables in value-reference order, each typed by its element.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct ModelVariables {
    #[serde(rename = "$value", default)]
    pub variables: Vec<Variable>,
}

/// One variable (section 2.4.7), by its type element.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Variable {
    Float64(Float64),
    Int32(Int32),
    Boolean(Boolean),
}

impl Variable {
    pub fn name(&self) -> &str {
        match self {
            Variable::Float64(v) => &v.name,
            Variable::Int32(v) => &v.name,
            Variable::Boolean(v) => &v.name,
        }
    }
    pub fn value_reference(&self) -> u32 {
        match self {
            Variable::Float64(v) => v.value_reference,
            Variable::Int32(v) => v.value_reference,
            Variable::Boolean(v) => v.value_reference,
        }
    }
}

/// A variable element's struct: the attributes every type has, in the order they are
/// written, then the type's own (a macro for the reason `capabilities!` is one), then
/// its array dimensions.
macro_rules! variable {
    ($(#[$doc:meta])* $name:ident { $($(#[$fa:meta])* pub $f:ident: $t:ty,)* }) => {
        $(#[$doc])*
        #[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
        pub struct $name {
            #[serde(rename = "@name")]
            pub name: String,
            #[serde(rename = "@valueReference")]
            pub value_reference: u32,
            #[serde(rename = "@description", skip_serializing_if = "Option::is_none", default)]
            pub description: Option<String>,
            #[serde(rename = "@causality", default)]
            pub causality: Causality,
            #[serde(rename = "@variability", default)]
            pub variability: Variability,
            #[serde(rename = "@initial", skip_serializing_if = "Option::is_none", default)]
            pub initial: Option<Initial>,
            /// The importer may set it from intermediateUpdate during fmi3DoStep (section 4.2.2).
            #[serde(rename = "@intermediateUpdate", skip_serializing_if = "Option::is_none", default)]
            pub intermediate_update: Option<bool>,
            $($(#[$fa])* pub $f: $t,)*
            #[serde(rename = "Dimension", skip_serializing_if = "Vec::is_empty", default)]
            pub dimensions: Vec<Dimension>,
        }
    };
}

variable! {
    /// `<Float64>`.
    Float64 {
        #[serde(rename = "@unit", skip_serializing_if = "Option::is_none", default)]
        pub unit: Option<String>,
        #[serde(rename = "@min", with = "real_opt", skip_serializing_if = "Option::is_none", default)]
        pub min: Option<f64>,
        #[serde(rename = "@max", with = "real_opt", skip_serializing_if = "Option::is_none", default)]
        pub max: Option<f64>,
        #[serde(rename = "@nominal", with = "real_opt", skip_serializing_if = "Option::is_none", default)]
        pub nominal: Option<f64>,
        /// One value per element (an array's in row-major order).
        #[serde(rename = "@start", with = "reals", skip_serializing_if = "Option::is_none", default)]
        pub start: Option<Vec<f64>>,
        /// The value reference of the state this variable is the derivative of.
        #[serde(rename = "@derivative", skip_serializing_if = "Option::is_none", default)]
        pub derivative: Option<u32>,
    }
}

variable! {
    /// `<Int32>`.
    Int32 {
        #[serde(rename = "@min", skip_serializing_if = "Option::is_none", default)]
        pub min: Option<i32>,
        #[serde(rename = "@max", skip_serializing_if = "Option::is_none", default)]
        pub max: Option<i32>,
        #[serde(rename = "@start", with = "list", skip_serializing_if = "Option::is_none", default)]
        pub start: Option<Vec<i32>>,
    }
}

variable! {
    /// `<Boolean>`.
    Boolean {
        #[serde(rename = "@start", with = "list", skip_serializing_if = "Option::is_none", default)]
        pub start: Option<Vec<bool>>,
    }
}

/// `<Dimension>`: an array's fixed extent.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Dimension {
    #[serde(rename = "@start")]
    pub start: u64,
}

/// `<ModelStructure>` (section 2.4.8), its unknowns grouped as the schema orders them.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct ModelStructure {
    #[serde(rename = "Output", default)]
    pub outputs: Vec<Unknown>,
    #[serde(rename = "ContinuousStateDerivative", default)]
    pub continuous_state_derivatives: Vec<Unknown>,
    #[serde(rename = "InitialUnknown", default)]
    pub initial_unknowns: Vec<Unknown>,
}

/// An unknown and what it depends on.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Unknown {
    #[serde(rename = "@valueReference")]
    pub value_reference: u32,
    /// The value references it depends on; absent means "on every known".
    #[serde(
        rename = "@dependencies",
        with = "list",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub dependencies: Option<Vec<u32>>,
    #[serde(
        rename = "@dependenciesKind",
        with = "list",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub dependencies_kind: Option<Vec<DependencyKind>>,
}

/// How an unknown depends on a known (section 2.4.8).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DependencyKind {
    Dependent,
    Constant,
    Fixed,
    Tunable,
    Discrete,
}

impl std::fmt::Display for DependencyKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            DependencyKind::Dependent => "dependent",
            DependencyKind::Constant => "constant",
            DependencyKind::Fixed => "fixed",
            DependencyKind::Tunable => "tunable",
            DependencyKind::Discrete => "discrete",
        })
    }
}

impl std::str::FromStr for DependencyKind {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        Ok(match s {
            "dependent" => DependencyKind::Dependent,
            "constant" => DependencyKind::Constant,
            "fixed" => DependencyKind::Fixed,
            "tunable" => DependencyKind::Tunable,
            "discrete" => DependencyKind::Discrete,
            _ => return Err(format!("{s:?} is not a dependenciesKind")),
        })
    }
}

/// A real as the shortest text that reads back to the same double; xs:double's INF read too.
fn real_text(x: f64) -> String {
    format!("{x:?}")
}

fn parse_real(t: &str) -> Result<f64, String> {
    match t {
        "INF" | "inf" => Ok(f64::INFINITY),
        "-INF" | "-inf" => Ok(f64::NEG_INFINITY),
        x => x.parse().map_err(|_| format!("{t:?} is not a number")),
    }
}

mod real_opt {
    use super::*;

    pub fn serialize<S: Serializer>(v: &Option<f64>, s: S) -> Result<S::Ok, S::Error> {
        match v {
            Some(x) => s.serialize_str(&real_text(*x)),
            None => s.serialize_none(),
        }
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Option<f64>, D::Error> {
        match Option::<String>::deserialize(d)? {
            None => Ok(None),
            Some(t) => parse_real(t.trim())
                .map(Some)
                .map_err(serde::de::Error::custom),
        }
    }
}

/// A space-separated list of reals (an array's start values).
mod reals {
    use super::*;

    pub fn serialize<S: Serializer>(v: &Option<Vec<f64>>, s: S) -> Result<S::Ok, S::Error> {
        match v {
            Some(xs) => s.serialize_str(
                &xs.iter()
                    .map(|x| real_text(*x))
                    .collect::<Vec<_>>()
                    .join(" "),
            ),
            None => s.serialize_none(),
        }
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Option<Vec<f64>>, D::Error> {
        match Option::<String>::deserialize(d)? {
            None => Ok(None),
            Some(t) => (t
                .split_whitespace()
                .map(parse_real)
                .collect::<Result<Vec<_>, _>>())
            .map(Some)
            .map_err(serde::de::Error::custom),
        }
    }
}

/// A space-separated list of values written and read by Display and FromStr.
mod list {
    use super::*;
    use std::fmt::Display;
    use std::str::FromStr;

    pub fn serialize<T: Display, S: Serializer>(
        v: &Option<Vec<T>>,
        s: S,
    ) -> Result<S::Ok, S::Error> {
        match v {
            Some(xs) => s.serialize_str(&xs.iter().map(T::to_string).collect::<Vec<_>>().join(" ")),
            None => s.serialize_none(),
        }
    }

    pub fn deserialize<'de, T, D>(d: D) -> Result<Option<Vec<T>>, D::Error>
    where
        T: FromStr,
        T::Err: Display,
        D: Deserializer<'de>,
    {
        match Option::<String>::deserialize(d)? {
            None => Ok(None),
            Some(t) => (t
                .split_whitespace()
                .map(str::parse)
                .collect::<Result<Vec<T>, _>>())
            .map(Some)
            .map_err(|e| serde::de::Error::custom(format!("{t:?}: {e}"))),
        }
    }
}

/// The document as modelDescription.xml: UTF-8, two-space indent, a final line end, every
/// XML special character (quotes and apostrophes too) escaped in attribute values.
pub fn to_xml(doc: &ModelDescription) -> Result<String, String> {
    let mut body = String::new();
    let mut ser = quick_xml::se::Serializer::new(&mut body);
    ser.indent(' ', 2);
    ser.set_quote_level(quick_xml::se::QuoteLevel::Full);
    doc.serialize(ser)
        .map_err(|e| format!("cannot write modelDescription.xml: {e}"))?;
    Ok(format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n{body}\n"
    ))
}

/// Read an FMI 3.0 modelDescription.xml written by [`to_xml`].
pub fn from_xml(xml: &str) -> Result<ModelDescription, String> {
    quick_xml::de::from_str(xml).map_err(|e| format!("modelDescription.xml: {e}"))
}
