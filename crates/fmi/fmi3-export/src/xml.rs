//! The FMI 3.0 modelDescription.xml, built from the variable table through the
//! [`View`](crate::vars::View) (arrays, one value reference space, `time`) as the typed
//! schema of fmi3-schema, which writes it.
//!
//! The instantiation token is a hash of the document written with an empty token: any
//! change of the table changes it, so fmi3Instantiate* catches a stale binary.

use crate::vars::{Ty, Var3, View};
use fmi3_schema as x;
use fmu_core::logging::{CATEGORIES, category_description};
use fmu_core::{Causality, Initial, ModelInfo, VarKind, Variable};

/// The generationTool attribute: this shell and its version.
pub const GENERATION_TOOL: &str = concat!("fmi3-export ", env!("CARGO_PKG_VERSION"));

/// The one value of an attribute shared by all elements, or None when they differ.
fn common<T: PartialEq + Clone>(vals: impl Iterator<Item = Option<T>>) -> Option<T> {
    let mut it = vals;
    let first = it.next()??;
    it.all(|v| v.as_ref() == Some(&first)).then_some(first)
}

/// The capability flags: what the shell and the core implement for every model
/// (FMU state with serialization, Event Mode in Co-Simulation), and the exact derivatives
/// when the model provides its equations in dual numbers.
fn model_exchange(info: &ModelInfo) -> x::ModelExchange {
    let d = info.exact_derivatives;
    x::ModelExchange {
        model_identifier: info.model_identifier.to_string(),
        can_be_instantiated_only_once_per_process: false,
        can_get_and_set_fmu_state: true,
        can_serialize_fmu_state: true,
        provides_directional_derivatives: d,
        provides_adjoint_derivatives: d,
        provides_per_element_dependencies: false,
        needs_completed_integrator_step: false,
        provides_evaluate_discrete_states: false,
    }
}

fn co_simulation(info: &ModelInfo) -> x::CoSimulation {
    let me = model_exchange(info);
    x::CoSimulation {
        model_identifier: me.model_identifier,
        can_be_instantiated_only_once_per_process: me.can_be_instantiated_only_once_per_process,
        can_get_and_set_fmu_state: me.can_get_and_set_fmu_state,
        can_serialize_fmu_state: me.can_serialize_fmu_state,
        provides_directional_derivatives: me.provides_directional_derivatives,
        provides_adjoint_derivatives: me.provides_adjoint_derivatives,
        provides_per_element_dependencies: me.provides_per_element_dependencies,
        can_handle_variable_communication_step_size: true,
        max_output_derivative_order: u32::from(info.exact_derivatives),
        provides_intermediate_update: true,
        might_return_early_from_do_step: false,
        can_return_early_after_intermediate_update: false,
        has_event_mode: true,
        provides_evaluate_discrete_states: false,
    }
}

struct Doc<'a> {
    info: &'a ModelInfo,
    view: &'a View,
}

impl Doc<'_> {
    fn elements<'b>(&'b self, var: &'b Var3) -> impl Iterator<Item = &'b Variable> + 'b {
        var.elements
            .iter()
            .filter_map(|e| self.info.variables.get(*e))
    }

    fn variable(&self, var: &Var3) -> x::Variable {
        let Some(first) = self.elements(var).next() else {
            return x::Variable::Float64(x::Float64 {
                name: "time".into(),
                value_reference: 0,
                description: Some("Simulation time".into()),
                causality: Causality::Independent,
                variability: fmu_core::Variability::Continuous,
                ..Default::default()
            });
        };
        let unit_of = |v: &Variable| match v.kind {
            VarKind::Real { unit, .. } => unit.map(|u| u.name),
            _ => None,
        };
        let unit = common(self.elements(var).map(|v| Some(unit_of(v))));
        let description = common(self.elements(var).map(|v| Some(v.description.clone())))
            .unwrap_or_else(|| {
                // Each element's description, with its unit when the units differ.
                (self.elements(var))
                    .map(|v| match (unit.is_none(), unit_of(v)) {
                        (true, Some(u)) => format!("{} [{u}]", v.description),
                        _ => v.description.clone(),
                    })
                    .collect::<Vec<_>>()
                    .join("; ")
            });
        let description = (!description.is_empty()).then_some(description);
        let dimensions = if var.array {
            vec![x::Dimension {
                start: var.elements.len() as u64,
            }]
        } else {
            Vec::new()
        };
        let (name, value_reference) = (var.name.clone(), var.vr);
        let (causality, variability, initial) = (first.causality, first.variability, first.initial);
        // The attributes every type's element has, then the type's own.
        macro_rules! element {
            ($ty:ident { $($field:ident: $value:expr),* $(,)? }) => {
                x::Variable::$ty(x::$ty {
                    name,
                    value_reference,
                    description,
                    causality,
                    variability,
                    initial,
                    dimensions,
                    $($field: $value),*
                })
            };
        }
        match &first.kind {
            VarKind::Real { derivative_of, .. } => {
                let (min, max) = first.kind.declared_range();
                let nominal = common(self.elements(var).map(|v| match v.kind {
                    VarKind::Real { nominal, .. } => nominal.map(f64::to_bits),
                    _ => None,
                }));
                element!(Float64 {
                    // Every continuous Float64 input may be set from the importer's
                    // intermediateUpdate callback during fmi3DoStep (section 4.2.2).
                    intermediate_update: (causality == Causality::Input).then_some(true),
                    unit: unit.flatten().map(str::to_string),
                    min: min,
                    max: max,
                    nominal: nominal.map(f64::from_bits),
                    start: self.starts(var, |k| match k {
                        VarKind::Real { start, .. } => *start,
                        _ => None,
                    }),
                    derivative: derivative_of
                        .and_then(|d| self.view.of_core(Ty::Float64, d))
                        .map(|d| d.vr),
                })
            }
            VarKind::Integer { min, max, .. } => element!(Int32 {
                intermediate_update: None,
                min: *min,
                max: *max,
                start: self.starts(var, |k| match k {
                    VarKind::Integer { start, .. } => *start,
                    _ => None,
                }),
            }),
            VarKind::Boolean { .. } => element!(Boolean {
                intermediate_update: None,
                start: self.starts(var, |k| match k {
                    VarKind::Boolean { start } => *start,
                    _ => None,
                }),
            }),
        }
    }

    /// The start attribute: every element's start value, or none when one has none.
    fn starts<T>(&self, var: &Var3, start: impl Fn(&VarKind) -> Option<T>) -> Option<Vec<T>> {
        self.elements(var).map(|v| start(&v.kind)).collect()
    }

    /// ModelStructure (FMI 3.0 section 2.4.8): the outputs with their direct dependencies
    /// (inputs and, if they depend on them, the continuous states), the state
    /// derivatives (dependencies omitted: on all knowns), and the initial unknowns
    /// (outputs and states with initial calculated or approx, all derivatives) with
    /// their dependencies on the knowns of initialization.
    fn structure(&self) -> x::ModelStructure {
        let info = self.info;
        let states: Vec<u32> = {
            let mut s: Vec<u32> = (info.states().iter())
                .filter_map(|(si, _)| info.variables.get(*si))
                .filter_map(|v| self.view.of_core(Ty::Float64, v.vr).map(|x| x.vr))
                .collect();
            s.dedup();
            s
        };
        let unknown = |vr: u32, mut deps: Vec<u32>| {
            deps.sort_unstable();
            deps.dedup();
            x::Unknown {
                value_reference: vr,
                dependencies_kind: Some(vec![x::DependencyKind::Dependent; deps.len()]),
                dependencies: Some(deps),
            }
        };
        let is =
            |var: &Var3, c: Causality| self.elements(var).next().is_some_and(|v| v.causality == c);
        let outputs = (self.view.model_vars().filter(|v| is(v, Causality::Output)))
            .map(|var| {
                let mut deps: Vec<u32> = (self.elements(var))
                    .flat_map(|v| v.depends_on_inputs.iter())
                    .filter_map(|i| self.view.of_core(Ty::Float64, *i).map(|x| x.vr))
                    .collect();
                if self.elements(var).any(|v| v.depends_on_states) {
                    deps.extend(&states);
                }
                unknown(var.vr, deps)
            })
            .collect();
        let is_der = |var: &Var3| self.elements(var).any(|v| v.derivative_of().is_some());
        let continuous_state_derivatives = (self.view.model_vars().filter(|v| is_der(v)))
            .map(|var| x::Unknown {
                value_reference: var.vr,
                ..Default::default()
            })
            .collect();
        let initial_unknowns = (self.view.model_vars())
            .filter(|var| {
                self.elements(var).next().is_some_and(|v| {
                    let calc =
                        matches!(v.initial, Some(Initial::Calculated) | Some(Initial::Approx));
                    (v.causality == Causality::Output && calc)
                        || v.causality == Causality::CalculatedParameter
                        || (states.contains(&var.vr) && calc)
                        || is_der(var)
                })
            })
            .map(|var| {
                // The knowns of every element, as FMI 3.0 variables (an array once).
                let deps = (var.elements.iter())
                    .flat_map(|i| info.initial_dependencies(*i))
                    .filter_map(|k| info.variables.get(k))
                    .filter_map(|k| self.view.of_core(Ty::of(k), k.vr).map(|x| x.vr))
                    .collect();
                unknown(var.vr, deps)
            })
            .collect();
        x::ModelStructure {
            outputs,
            continuous_state_derivatives,
            initial_unknowns,
        }
    }

    fn document(&self, token: &str) -> x::ModelDescription {
        let info = self.info;
        let unit_definitions = (!info.units.is_empty()).then(|| x::UnitDefinitions {
            unit: info.units.iter().map(x::Unit::from).collect(),
        });
        let category = (CATEGORIES.iter())
            .map(|(n, _)| x::Category {
                name: n.to_string(),
                description: category_description(n, "fmi3"),
            })
            .collect();
        let e = &info.experiment;
        x::ModelDescription {
            fmi_version: "3.0".into(),
            model_name: info.model_name.to_string(),
            instantiation_token: token.to_string(),
            description: info.description.to_string(),
            version: info.version.to_string(),
            generation_tool: GENERATION_TOOL.into(),
            variable_naming_convention: "structured".into(),
            model_exchange: Some(model_exchange(info)),
            co_simulation: Some(co_simulation(info)),
            unit_definitions,
            log_categories: Some(x::LogCategories { category }),
            default_experiment: Some(x::DefaultExperiment {
                start_time: Some(e.start),
                stop_time: Some(e.stop),
                tolerance: Some(e.tolerance),
                step_size: Some(e.step),
            }),
            model_variables: x::ModelVariables {
                variables: self.view.vars.iter().map(|v| self.variable(v)).collect(),
            },
            model_structure: self.structure(),
        }
    }
}

fn document(info: &ModelInfo, token: &str) -> Result<String, String> {
    let view = View::new(info)?;
    x::to_xml(&Doc { info, view: &view }.document(token))
}

/// The instantiation token of a model: the content id of its modelDescription.xml written
/// with an empty token.
pub fn token(info: &ModelInfo) -> Result<String, String> {
    Ok(fmu_core::variables::content_id(&document(info, "")?))
}

/// The complete FMI 3.0 modelDescription.xml of a model.
pub fn model_description(info: &ModelInfo) -> Result<String, String> {
    info.validate()?;
    document(info, &token(info)?)
}
