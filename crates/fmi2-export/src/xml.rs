//! modelDescription.xml, derived from the variable table with serde and quick-xml.
//!
//! The GUID is a hash of the document written with an empty guid attribute, so any
//! change of the table (a stale binary) or of the XML (an edited file) is caught at
//! fmi2Instantiate.

use crate::logging::CATEGORIES;
use crate::variables::{Causality, Initial, ModelInfo, VarKind, Variability};
use serde::Serialize;
use sha2::{Digest, Sha256};

/// The generationTool attribute: this layer and its version.
pub const GENERATION_TOOL: &str = concat!("fmi2-export ", env!("CARGO_PKG_VERSION"));

#[derive(Serialize)]
#[serde(rename = "fmiModelDescription")]
struct Doc<'a> {
    #[serde(rename = "@fmiVersion")]
    fmi_version: &'static str,
    #[serde(rename = "@modelName")]
    model_name: &'a str,
    #[serde(rename = "@guid")]
    guid: &'a str,
    #[serde(rename = "@description")]
    description: &'a str,
    #[serde(rename = "@version")]
    version: &'a str,
    #[serde(rename = "@generationTool")]
    generation_tool: &'static str,
    #[serde(rename = "@variableNamingConvention")]
    naming: &'static str,
    #[serde(rename = "@numberOfEventIndicators")]
    n_event_indicators: u32,
    #[serde(rename = "ModelExchange")]
    me: Me<'a>,
    #[serde(rename = "CoSimulation")]
    cs: Cs<'a>,
    #[serde(rename = "UnitDefinitions", skip_serializing_if = "Option::is_none")]
    units: Option<Units>,
    #[serde(rename = "LogCategories")]
    log_categories: LogCategories,
    #[serde(rename = "DefaultExperiment")]
    experiment: Experiment,
    #[serde(rename = "ModelVariables")]
    variables: ModelVariables,
    #[serde(rename = "ModelStructure")]
    structure: ModelStructure,
}

/// The capability flags both interfaces declare, once: what the layer implements.
#[derive(Serialize, Clone, Copy)]
struct Capabilities {
    #[serde(rename = "@canNotUseMemoryManagementFunctions")]
    no_mem: bool,
    #[serde(rename = "@canGetAndSetFMUstate")]
    get_set_state: bool,
    #[serde(rename = "@canSerializeFMUstate")]
    serialize: bool,
    #[serde(rename = "@providesDirectionalDerivative")]
    directional: bool,
}

/// The layer never calls the memory callbacks and implements FMU states with
/// serialization for every model (instance/fmu_state.rs); directional derivatives when
/// the model provides its equations in dual numbers (instance/derivatives.rs).
fn capabilities(info: &ModelInfo) -> Capabilities {
    Capabilities {
        no_mem: true,
        get_set_state: true,
        serialize: true,
        directional: info.exact_derivatives,
    }
}

#[derive(Serialize)]
struct Me<'a> {
    #[serde(rename = "@modelIdentifier")]
    id: &'a str,
    #[serde(flatten)]
    caps: Capabilities,
}

#[derive(Serialize)]
struct Cs<'a> {
    #[serde(rename = "@modelIdentifier")]
    id: &'a str,
    #[serde(rename = "@canHandleVariableCommunicationStepSize")]
    variable_step: bool,
    #[serde(rename = "@canInterpolateInputs")]
    interpolate: bool,
    #[serde(rename = "@maxOutputDerivativeOrder")]
    max_der: u32,
    #[serde(rename = "@canRunAsynchronuously")]
    asynchronous: bool,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess")]
    once: bool,
    #[serde(flatten)]
    caps: Capabilities,
}

#[derive(Serialize)]
struct Units {
    #[serde(rename = "Unit")]
    unit: Vec<UnitEl>,
}

#[derive(Serialize)]
struct UnitEl {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "BaseUnit")]
    base: BaseUnit,
}

#[derive(Serialize)]
struct BaseUnit {
    #[serde(rename = "@s", skip_serializing_if = "Option::is_none")]
    s: Option<i32>,
    #[serde(rename = "@rad", skip_serializing_if = "Option::is_none")]
    rad: Option<i32>,
}

#[derive(Serialize)]
struct LogCategories {
    #[serde(rename = "Category")]
    category: Vec<CategoryEl>,
}

#[derive(Serialize)]
struct CategoryEl {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@description")]
    description: &'static str,
}

#[derive(Serialize)]
struct Experiment {
    #[serde(rename = "@startTime")]
    start: String,
    #[serde(rename = "@stopTime")]
    stop: String,
    #[serde(rename = "@tolerance")]
    tolerance: String,
    #[serde(rename = "@stepSize")]
    step: String,
}

#[derive(Serialize)]
struct ModelVariables {
    #[serde(rename = "ScalarVariable")]
    var: Vec<ScalarVariable>,
}

#[derive(Serialize)]
struct ScalarVariable {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@valueReference")]
    vr: u32,
    #[serde(rename = "@description")]
    description: String,
    #[serde(rename = "@causality")]
    causality: &'static str,
    #[serde(rename = "@variability")]
    variability: &'static str,
    #[serde(rename = "@initial", skip_serializing_if = "Option::is_none")]
    initial: Option<&'static str>,
    #[serde(rename = "Real", skip_serializing_if = "Option::is_none")]
    real: Option<RealEl>,
    #[serde(rename = "Integer", skip_serializing_if = "Option::is_none")]
    integer: Option<IntegerEl>,
    #[serde(rename = "Boolean", skip_serializing_if = "Option::is_none")]
    boolean: Option<BooleanEl>,
}

#[derive(Serialize)]
struct RealEl {
    #[serde(rename = "@unit", skip_serializing_if = "Option::is_none")]
    unit: Option<&'static str>,
    #[serde(rename = "@min", skip_serializing_if = "Option::is_none")]
    min: Option<String>,
    #[serde(rename = "@max", skip_serializing_if = "Option::is_none")]
    max: Option<String>,
    #[serde(rename = "@nominal", skip_serializing_if = "Option::is_none")]
    nominal: Option<String>,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<String>,
    #[serde(rename = "@derivative", skip_serializing_if = "Option::is_none")]
    derivative: Option<usize>,
}

#[derive(Serialize)]
struct IntegerEl {
    #[serde(rename = "@min", skip_serializing_if = "Option::is_none")]
    min: Option<i32>,
    #[serde(rename = "@max", skip_serializing_if = "Option::is_none")]
    max: Option<i32>,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<i32>,
}

#[derive(Serialize)]
struct BooleanEl {
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<bool>,
}

#[derive(Serialize)]
struct ModelStructure {
    #[serde(rename = "Outputs", skip_serializing_if = "Option::is_none")]
    outputs: Option<Unknowns>,
    #[serde(rename = "Derivatives", skip_serializing_if = "Option::is_none")]
    derivatives: Option<Unknowns>,
    #[serde(rename = "InitialUnknowns", skip_serializing_if = "Option::is_none")]
    initial: Option<Unknowns>,
}

#[derive(Serialize)]
struct Unknowns {
    #[serde(rename = "Unknown")]
    unknown: Vec<Unknown>,
}

#[derive(Serialize)]
struct Unknown {
    #[serde(rename = "@index")]
    index: usize,
    #[serde(rename = "@dependencies", skip_serializing_if = "Option::is_none")]
    dependencies: Option<String>,
    #[serde(rename = "@dependenciesKind", skip_serializing_if = "Option::is_none")]
    kinds: Option<String>,
}

fn num(v: f64) -> String {
    // Shortest representation that reads back to the same double.
    format!("{v:?}")
}

fn causality(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
        Causality::Independent => "independent",
    }
}

fn variability(v: Variability) -> &'static str {
    match v {
        Variability::Constant => "constant",
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

fn initial(i: Initial) -> &'static str {
    match i {
        Initial::Exact => "exact",
        Initial::Approx => "approx",
        Initial::Calculated => "calculated",
    }
}

fn unknowns(u: Vec<Unknown>) -> Option<Unknowns> {
    if u.is_empty() {
        None
    } else {
        Some(Unknowns { unknown: u })
    }
}

/// ModelStructure per section 2.2.8: Outputs are all outputs in index order with their
/// direct dependencies (inputs and, if they depend on them, the continuous states);
/// Derivatives all derivatives (dependencies omitted: "depends on all knowns");
/// InitialUnknowns the outputs, states and derivatives with initial calculated or approx.
fn structure(info: &ModelInfo) -> ModelStructure {
    let states = info.states();
    let index_of_vr = |vr: u32| info.real_index(vr).map(|i| i + 1);
    let mut outputs = Vec::new();
    for (i, v) in info.variables.iter().enumerate() {
        if v.causality != Causality::Output {
            continue;
        }
        let mut deps: Vec<usize> = v
            .depends_on_inputs
            .iter()
            .filter_map(|vr| index_of_vr(*vr))
            .collect();
        if v.depends_on_states {
            deps.extend(states.iter().map(|(s, _)| s + 1));
        }
        deps.sort_unstable();
        deps.dedup();
        let list = deps
            .iter()
            .map(|d| d.to_string())
            .collect::<Vec<_>>()
            .join(" ");
        let kinds = deps
            .iter()
            .map(|_| "dependent")
            .collect::<Vec<_>>()
            .join(" ");
        outputs.push(Unknown {
            index: i + 1,
            dependencies: Some(list),
            kinds: Some(kinds),
        });
    }
    let mut ders: Vec<Unknown> = states
        .iter()
        .map(|(_, d)| Unknown {
            index: d + 1,
            dependencies: None,
            kinds: None,
        })
        .collect();
    ders.sort_by_key(|u| u.index);
    let state_idx: Vec<usize> = states.iter().map(|(s, _)| *s).collect();
    let der_idx: Vec<usize> = states.iter().map(|(_, d)| *d).collect();
    let mut init = Vec::new();
    for (i, v) in info.variables.iter().enumerate() {
        let calc = matches!(v.initial, Some(Initial::Calculated) | Some(Initial::Approx));
        let is_unknown = (v.causality == Causality::Output && calc)
            || v.causality == Causality::CalculatedParameter
            || (state_idx.contains(&i) && calc)
            || der_idx.contains(&i);
        if is_unknown {
            init.push(Unknown {
                index: i + 1,
                dependencies: None,
                kinds: None,
            });
        }
    }
    ModelStructure {
        outputs: unknowns(outputs),
        derivatives: unknowns(ders),
        initial: unknowns(init),
    }
}

fn document(info: &ModelInfo, guid: &str) -> Result<String, String> {
    let variables = info
        .variables
        .iter()
        .map(|v| {
            let (real, integer, boolean) = match &v.kind {
                // An open range is written as min and max; the FMU refuses the bounds.
                VarKind::Real {
                    start,
                    min,
                    max,
                    unit,
                    nominal,
                    derivative_of,
                    open: _,
                } => (
                    Some(RealEl {
                        unit: unit.map(|u| u.name),
                        min: min.map(num),
                        max: max.map(num),
                        nominal: nominal.map(num),
                        start: start.map(num),
                        derivative: derivative_of
                            .and_then(|s| info.real_index(s))
                            .map(|i| i + 1),
                    }),
                    None,
                    None,
                ),
                VarKind::Integer { start, min, max } => (
                    None,
                    Some(IntegerEl {
                        min: *min,
                        max: *max,
                        start: *start,
                    }),
                    None,
                ),
                VarKind::Boolean { start } => (None, None, Some(BooleanEl { start: *start })),
            };
            ScalarVariable {
                name: v.name.clone(),
                vr: v.vr,
                description: v.description.clone(),
                causality: causality(v.causality),
                variability: variability(v.variability),
                initial: v.initial.map(initial),
                real,
                integer,
                boolean,
            }
        })
        .collect();
    let doc = Doc {
        fmi_version: "2.0",
        model_name: info.model_name,
        guid,
        description: info.description,
        version: info.version,
        generation_tool: GENERATION_TOOL,
        naming: "structured",
        n_event_indicators: 0,
        me: Me {
            id: info.model_identifier,
            caps: capabilities(info),
        },
        cs: Cs {
            id: info.model_identifier,
            variable_step: true,
            // Inputs are interpolated with the derivatives of fmi2SetRealInputDerivatives
            // for every model; output derivatives need the model's dual-number equations.
            interpolate: true,
            max_der: u32::from(info.exact_derivatives),
            asynchronous: false,
            once: false,
            caps: capabilities(info),
        },
        units: if info.units.is_empty() {
            None
        } else {
            Some(Units {
                unit: info
                    .units
                    .iter()
                    .map(|u| UnitEl {
                        name: u.name,
                        base: BaseUnit {
                            s: (u.s != 0).then_some(u.s),
                            rad: (u.rad != 0).then_some(u.rad),
                        },
                    })
                    .collect(),
            })
        },
        log_categories: LogCategories {
            category: CATEGORIES
                .iter()
                .map(|(n, d)| CategoryEl {
                    name: n,
                    description: d,
                })
                .collect(),
        },
        experiment: Experiment {
            start: num(info.experiment.start),
            stop: num(info.experiment.stop),
            tolerance: num(info.experiment.tolerance),
            step: num(info.experiment.step),
        },
        variables: ModelVariables { var: variables },
        structure: structure(info),
    };
    let mut body = String::new();
    let mut ser = quick_xml::se::Serializer::new(&mut body);
    ser.indent(' ', 2);
    doc.serialize(ser)
        .map_err(|e| format!("cannot write modelDescription.xml: {e}"))?;
    Ok(format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n{body}\n"
    ))
}

/// The GUID of a model: a SHA-256 of its modelDescription.xml with an empty guid, cut to
/// 128 bits and written as {8-4-4-4-12} hex digits.
pub fn guid(info: &ModelInfo) -> Result<String, String> {
    let d = Sha256::digest(document(info, "")?.as_bytes());
    let h: String = d.iter().take(16).map(|b| format!("{b:02x}")).collect();
    let p = |a: usize, b: usize| h.get(a..b).unwrap_or("");
    Ok(format!(
        "{{{}-{}-{}-{}-{}}}",
        p(0, 8),
        p(8, 12),
        p(12, 16),
        p(16, 20),
        p(20, 32)
    ))
}

/// The complete modelDescription.xml of a model.
pub fn model_description(info: &ModelInfo) -> Result<String, String> {
    info.validate()?;
    document(info, &guid(info)?)
}
