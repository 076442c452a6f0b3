//! modelDescription.xml, derived from the variable table as the typed schema of
//! `fmi2-schema` (which the importer reads with).
//!
//! The GUID is a hash of the document written with an empty guid attribute: any change of
//! the table changes it, so a stale binary is caught at fmi2Instantiate (and a file that
//! a tool edited keeps its GUID and still loads).

use fmi2_schema as schema;
use fmu_core::logging::{CATEGORIES, category_description};
use fmu_core::{Causality, ModelInfo, VarKind};
use schema::{Unknown, Unknowns};

/// The generationTool attribute: this layer and its version.
pub const GENERATION_TOOL: &str = concat!("fmi2-export ", env!("CARGO_PKG_VERSION"));

/// The capability flags both interfaces declare, once: what the layer implements. The
/// layer never calls the memory callbacks and implements FMU states with serialization
/// for every model (instance/fmu_state.rs); directional derivatives when the model
/// provides its equations in dual numbers (instance/derivatives.rs).
struct Capabilities {
    no_mem: bool,
    get_set_state: bool,
    serialize: bool,
    directional: bool,
}

fn capabilities(info: &ModelInfo) -> Capabilities {
    Capabilities {
        no_mem: true,
        get_set_state: true,
        serialize: true,
        directional: info.exact_derivatives,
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
/// InitialUnknowns the outputs, states and derivatives with initial calculated or approx,
/// with their dependencies on the knowns of initialization ([`ModelInfo::initial_dependencies`]).
fn structure(info: &ModelInfo) -> schema::ModelStructure {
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
            dependencies_kind: Some(kinds),
        });
    }
    let mut ders: Vec<Unknown> = states
        .iter()
        .map(|(_, d)| Unknown {
            index: d + 1,
            dependencies: None,
            dependencies_kind: None,
        })
        .collect();
    ders.sort_by_key(|u| u.index);
    let mut init = Vec::new();
    for i in info.initial_unknowns() {
        let deps = info.initial_dependencies(i);
        init.push(Unknown {
            index: i + 1,
            dependencies: Some(
                deps.iter()
                    .map(|d| (d + 1).to_string())
                    .collect::<Vec<_>>()
                    .join(" "),
            ),
            dependencies_kind: Some(vec!["dependent"; deps.len()].join(" ")),
        });
    }
    schema::ModelStructure {
        outputs: unknowns(outputs),
        derivatives: unknowns(ders),
        initial_unknowns: unknowns(init),
    }
}

fn document(info: &ModelInfo, guid: &str) -> Result<String, String> {
    let index_of = |vr: u32| info.real_index(vr).map(|i| i + 1);
    let variables = info
        .variables
        .iter()
        .map(|v| {
            let mut sv = schema::ScalarVariable {
                name: v.name.clone(),
                value_reference: v.vr,
                description: v.description.clone(),
                causality: v.causality,
                variability: v.variability,
                initial: v.initial,
                real: None,
                integer: None,
                boolean: None,
                string: None,
                enumeration: None,
            };
            match &v.kind {
                // An open range is declared by the accepted values next to its bounds.
                VarKind::Real {
                    start,
                    unit,
                    nominal,
                    derivative_of,
                    ..
                } => {
                    let (min, max) = v.kind.declared_range();
                    sv.real = Some(schema::Real {
                        unit: unit.map(|u| u.name.to_string()),
                        min,
                        max,
                        nominal: *nominal,
                        start: *start,
                        derivative: derivative_of.and_then(index_of),
                    })
                }
                VarKind::Integer { start, min, max } => {
                    sv.integer = Some(schema::Integer {
                        min: *min,
                        max: *max,
                        start: *start,
                    })
                }
                VarKind::Boolean { start } => sv.boolean = Some(schema::Boolean { start: *start }),
            }
            sv
        })
        .collect();
    let caps = capabilities(info);
    let id = info.model_identifier.to_string();
    let doc = schema::ModelDescription {
        fmi_version: "2.0".into(),
        model_name: info.model_name.into(),
        guid: guid.into(),
        description: info.description.into(),
        version: info.version.into(),
        generation_tool: GENERATION_TOOL.into(),
        variable_naming_convention: "structured".into(),
        number_of_event_indicators: 0,
        model_exchange: Some(schema::ModelExchange {
            model_identifier: id.clone(),
            can_not_use_memory_management_functions: caps.no_mem,
            can_get_and_set_fmu_state: caps.get_set_state,
            can_serialize_fmu_state: caps.serialize,
            provides_directional_derivative: caps.directional,
        }),
        co_simulation: Some(schema::CoSimulation {
            model_identifier: id,
            can_handle_variable_communication_step_size: true,
            // Inputs are interpolated with the derivatives of fmi2SetRealInputDerivatives
            // for every model; output derivatives need the model's dual-number equations.
            can_interpolate_inputs: true,
            max_output_derivative_order: u32::from(info.exact_derivatives),
            can_run_asynchronuously: false,
            can_be_instantiated_only_once_per_process: false,
            can_not_use_memory_management_functions: caps.no_mem,
            can_get_and_set_fmu_state: caps.get_set_state,
            can_serialize_fmu_state: caps.serialize,
            provides_directional_derivative: caps.directional,
        }),
        unit_definitions: (!info.units.is_empty()).then(|| schema::UnitDefinitions {
            unit: info.units.iter().map(schema::Unit::from).collect(),
        }),
        log_categories: Some(schema::LogCategories {
            category: CATEGORIES
                .iter()
                .map(|(n, _)| schema::Category {
                    name: (*n).into(),
                    description: category_description(n, "fmi2"),
                })
                .collect(),
        }),
        default_experiment: Some(schema::DefaultExperiment {
            start_time: Some(info.experiment.start),
            stop_time: Some(info.experiment.stop),
            tolerance: Some(info.experiment.tolerance),
            step_size: Some(info.experiment.step),
        }),
        model_variables: schema::ModelVariables {
            scalar_variable: variables,
        },
        model_structure: structure(info),
    };
    schema::to_xml(&doc)
}

/// The GUID of a model: the content id of its modelDescription.xml written with an empty
/// guid.
pub fn guid(info: &ModelInfo) -> Result<String, String> {
    Ok(fmu_core::variables::content_id(&document(info, "")?))
}

/// The complete modelDescription.xml of a model.
pub fn model_description(info: &ModelInfo) -> Result<String, String> {
    info.validate()?;
    document(info, &guid(info)?)
}

#[cfg(test)]
mod tests {
    use fmu_core::table::units;
    use fmu_core::{DefaultExperiment, ModelInfo, Variable};

    fn info(vars: Vec<Variable>) -> ModelInfo {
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

    fn at(mut v: Variable, vr: u32) -> Variable {
        v.vr = vr;
        v
    }

    /// Every SI exponent, factor and offset reaches <BaseUnit>, in the standard's attribute
    /// order, and reads back through the schema the importer uses.
    #[test]
    fn units_are_written_with_their_si_base_unit() {
        let deg_c = fmu_core::Unit::new("degC").kelvin(1).scaled(1.0, 273.15);
        let odd = fmu_core::Unit::new("odd")
            .kg(1)
            .m(2)
            .s(-3)
            .ampere(-1)
            .mol(4)
            .cd(5)
            .rad(6);
        let mut m = info(vec![
            at(Variable::parameter("tau", 0.0, "").unit(units::N_M), 0),
            at(Variable::parameter("temp", 20.0, "").unit(deg_c), 1),
            at(Variable::parameter("o", 0.0, "").unit(odd), 2),
        ]);
        m.units = vec![units::N_M, deg_c, odd];
        let xml = super::model_description(&m).unwrap();
        assert!(xml.contains(r#"<BaseUnit kg="1" m="2" s="-2"/>"#), "{xml}");
        assert!(
            xml.contains(r#"<BaseUnit K="1" offset="273.15"/>"#),
            "{xml}"
        );
        assert!(
            xml.contains(r#"<BaseUnit kg="1" m="2" s="-3" A="-1" mol="4" cd="5" rad="6"/>"#),
            "{xml}"
        );
        let doc = fmi2_schema::from_xml(&xml).unwrap();
        let units = doc.unit_definitions.unwrap().unit;
        let b = units[1].base_unit.clone().unwrap();
        assert_eq!((b.k, b.offset, b.factor), (Some(1), Some(273.15), None));
    }

    #[test]
    fn an_inconsistent_table_gets_no_xml() {
        let bad = vec![
            at(Variable::output("x", ""), 0),
            at(Variable::input("x", 0.0, ""), 1),
        ];
        let e = super::model_description(&info(bad)).unwrap_err();
        assert!(e.contains("used twice"), "{e}");
    }

    #[test]
    fn the_guid_changes_with_the_table() {
        let a = info(vec![at(Variable::input("u", 0.0, "one"), 0)]);
        let b = info(vec![at(Variable::input("u", 0.0, "two"), 0)]);
        assert_ne!(super::guid(&a).unwrap(), super::guid(&b).unwrap());
        assert_eq!(super::guid(&a).unwrap(), super::guid(&a.clone()).unwrap());
    }
}
