//! The FMI 3.0 modelDescription.xml, written from the variable table through the
//! [`View`](crate::vars::View) (arrays, one value reference space, `time`).
//!
//! The instantiation token is a hash of the document written with an empty token: any
//! change of the table changes it, so fmi3Instantiate* catches a stale binary.

use crate::vars::{Ty, Var3, View};
use fmu_core::logging::CATEGORIES;
use fmu_core::{Causality, Initial, ModelInfo, VarKind, Variability, Variable};
use quick_xml::Writer;
use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, Event};

/// The generationTool attribute: this shell and its version.
pub const GENERATION_TOOL: &str = concat!("fmi3-export ", env!("CARGO_PKG_VERSION"));

type W = Writer<Vec<u8>>;

fn num(v: f64) -> String {
    format!("{v:?}")
}

fn io(e: std::io::Error) -> String {
    format!("writing modelDescription.xml: {e}")
}

/// An element with attributes (those with `None` values are left out), empty or opened.
fn el(w: &mut W, name: &str, attrs: &[(&str, Option<String>)], empty: bool) -> Result<(), String> {
    let mut e = BytesStart::new(name);
    for (k, v) in attrs {
        if let Some(v) = v {
            e.push_attribute((*k, v.as_str()));
        }
    }
    let ev = if empty {
        Event::Empty(e)
    } else {
        Event::Start(e)
    };
    w.write_event(ev).map_err(io)
}

fn end(w: &mut W, name: &str) -> Result<(), String> {
    w.write_event(Event::End(BytesEnd::new(name))).map_err(io)
}

fn s(v: impl ToString) -> Option<String> {
    Some(v.to_string())
}

fn flag(b: bool) -> Option<String> {
    s(if b { "true" } else { "false" })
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

/// The one value of an attribute shared by all elements, or None when they differ.
fn common<T: PartialEq + Clone>(vals: impl Iterator<Item = Option<T>>) -> Option<T> {
    let mut it = vals;
    let first = it.next()??;
    it.all(|v| v.as_ref() == Some(&first)).then_some(first)
}

/// The capability flags: what the shell and the core implement for every model
/// (FMU state with serialization, Event Mode in Co-Simulation), and the exact derivatives
/// when the model provides its equations in dual numbers.
fn capabilities(info: &ModelInfo) -> Vec<(&'static str, Option<String>)> {
    let d = info.exact_derivatives;
    vec![
        ("modelIdentifier", s(info.model_identifier)),
        ("canBeInstantiatedOnlyOncePerProcess", flag(false)),
        ("canGetAndSetFMUState", flag(true)),
        ("canSerializeFMUState", flag(true)),
        ("providesDirectionalDerivatives", flag(d)),
        ("providesAdjointDerivatives", flag(d)),
        ("providesPerElementDependencies", flag(false)),
    ]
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

    fn variable(&self, w: &mut W, var: &Var3) -> Result<(), String> {
        let Some(first) = self.elements(var).next() else {
            // time
            return el(
                w,
                "Float64",
                &[
                    ("name", s("time")),
                    ("valueReference", s(0)),
                    ("description", s("Simulation time")),
                    ("causality", s("independent")),
                    ("variability", s("continuous")),
                ],
                true,
            );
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
        let mut attrs = vec![
            ("name", s(&var.name)),
            ("valueReference", s(var.vr)),
            (
                "description",
                (!description.is_empty()).then_some(description),
            ),
            ("causality", s(causality(first.causality))),
            ("variability", s(variability(first.variability))),
            ("initial", first.initial.map(|i| initial(i).to_string())),
            // Every continuous Float64 input may be set from the importer's
            // intermediateUpdate callback during fmi3DoStep (section 4.2.2).
            (
                "intermediateUpdate",
                (first.causality == Causality::Input && var.ty == Ty::Float64)
                    .then(|| "true".into()),
            ),
        ];
        let starts = |f: &dyn Fn(&Variable) -> Option<String>| -> Option<String> {
            let v: Option<Vec<String>> = self.elements(var).map(f).collect();
            v.map(|v| v.join(" "))
        };
        match &first.kind {
            VarKind::Real { derivative_of, .. } => {
                let (min, max) = first.kind.declared_range();
                let nominal = common(self.elements(var).map(|v| match v.kind {
                    VarKind::Real { nominal, .. } => nominal.map(f64::to_bits),
                    _ => None,
                }));
                let derivative = derivative_of
                    .and_then(|d| self.view.of_core(Ty::Float64, d))
                    .map(|d| d.vr.to_string());
                attrs.extend([
                    ("unit", unit.flatten().map(str::to_string)),
                    ("min", min.map(num)),
                    ("max", max.map(num)),
                    ("nominal", nominal.map(|n| num(f64::from_bits(n)))),
                    (
                        "start",
                        starts(&|v| match v.kind {
                            VarKind::Real { start, .. } => start.map(num),
                            _ => None,
                        }),
                    ),
                    ("derivative", derivative),
                ]);
            }
            VarKind::Integer { min, max, .. } => attrs.extend([
                ("min", min.map(|m| m.to_string())),
                ("max", max.map(|m| m.to_string())),
                (
                    "start",
                    starts(&|v| match v.kind {
                        VarKind::Integer { start, .. } => start.map(|s| s.to_string()),
                        _ => None,
                    }),
                ),
            ]),
            VarKind::Boolean { .. } => attrs.push((
                "start",
                starts(&|v| match v.kind {
                    VarKind::Boolean { start } => start.map(|b| b.to_string()),
                    _ => None,
                }),
            )),
        }
        let tag = var.ty.name();
        if var.array {
            el(w, tag, &attrs, false)?;
            el(w, "Dimension", &[("start", s(var.elements.len()))], true)?;
            end(w, tag)
        } else {
            el(w, tag, &attrs, true)
        }
    }

    /// ModelStructure (FMI 3.0 section 2.4.8): the outputs with their direct dependencies
    /// (inputs and, if they depend on them, the continuous states), the state
    /// derivatives (dependencies omitted: on all knowns), and the initial unknowns
    /// (outputs and states with initial calculated or approx, all derivatives) with
    /// their dependencies on the knowns of initialization.
    fn structure(&self, w: &mut W) -> Result<(), String> {
        let info = self.info;
        let states: Vec<u32> = {
            let mut s: Vec<u32> = (info.states().iter())
                .filter_map(|(si, _)| info.variables.get(*si))
                .filter_map(|v| self.view.of_core(Ty::Float64, v.vr).map(|x| x.vr))
                .collect();
            s.dedup();
            s
        };
        el(w, "ModelStructure", &[], false)?;
        let is =
            |var: &Var3, c: Causality| self.elements(var).next().is_some_and(|v| v.causality == c);
        for var in self.view.model_vars().filter(|v| is(v, Causality::Output)) {
            let mut deps: Vec<u32> = (self.elements(var))
                .flat_map(|v| v.depends_on_inputs.iter())
                .filter_map(|i| self.view.of_core(Ty::Float64, *i).map(|x| x.vr))
                .collect();
            if self.elements(var).any(|v| v.depends_on_states) {
                deps.extend(&states);
            }
            deps.sort_unstable();
            deps.dedup();
            let list = deps.iter().map(u32::to_string).collect::<Vec<_>>();
            let kinds = deps.iter().map(|_| "dependent").collect::<Vec<_>>();
            el(
                w,
                "Output",
                &[
                    ("valueReference", s(var.vr)),
                    ("dependencies", s(list.join(" "))),
                    ("dependenciesKind", s(kinds.join(" "))),
                ],
                true,
            )?;
        }
        let is_der = |var: &Var3| self.elements(var).any(|v| v.derivative_of().is_some());
        for var in self.view.model_vars().filter(|v| is_der(v)) {
            el(
                w,
                "ContinuousStateDerivative",
                &[("valueReference", s(var.vr))],
                true,
            )?;
        }
        for var in self.view.model_vars() {
            let Some(v) = self.elements(var).next() else {
                continue;
            };
            let calc = matches!(v.initial, Some(Initial::Calculated) | Some(Initial::Approx));
            let unknown = (v.causality == Causality::Output && calc)
                || v.causality == Causality::CalculatedParameter
                || (states.contains(&var.vr) && calc)
                || is_der(var);
            if unknown {
                // The knowns of every element, as FMI 3.0 variables (an array once).
                let mut deps: Vec<u32> = (var.elements.iter())
                    .flat_map(|i| info.initial_dependencies(*i))
                    .filter_map(|k| info.variables.get(k))
                    .filter_map(|k| self.view.of_core(Ty::of(k), k.vr).map(|x| x.vr))
                    .collect();
                deps.sort_unstable();
                deps.dedup();
                let list = deps.iter().map(u32::to_string).collect::<Vec<_>>();
                let kinds = deps.iter().map(|_| "dependent").collect::<Vec<_>>();
                el(
                    w,
                    "InitialUnknown",
                    &[
                        ("valueReference", s(var.vr)),
                        ("dependencies", s(list.join(" "))),
                        ("dependenciesKind", s(kinds.join(" "))),
                    ],
                    true,
                )?;
            }
        }
        end(w, "ModelStructure")
    }

    fn write(&self, token: &str) -> Result<String, String> {
        let info = self.info;
        let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
        w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))
            .map_err(io)?;
        el(
            &mut w,
            "fmiModelDescription",
            &[
                ("fmiVersion", s("3.0")),
                ("modelName", s(info.model_name)),
                ("instantiationToken", s(token)),
                ("description", s(info.description)),
                ("version", s(info.version)),
                ("generationTool", s(GENERATION_TOOL)),
                ("variableNamingConvention", s("structured")),
            ],
            false,
        )?;
        let mut me = capabilities(info);
        me.extend([
            ("needsCompletedIntegratorStep", flag(false)),
            ("providesEvaluateDiscreteStates", flag(false)),
        ]);
        el(&mut w, "ModelExchange", &me, true)?;
        let mut cs = capabilities(info);
        cs.extend([
            ("canHandleVariableCommunicationStepSize", flag(true)),
            (
                "maxOutputDerivativeOrder",
                s(u32::from(info.exact_derivatives)),
            ),
            ("providesIntermediateUpdate", flag(true)),
            ("mightReturnEarlyFromDoStep", flag(false)),
            ("canReturnEarlyAfterIntermediateUpdate", flag(false)),
            ("hasEventMode", flag(true)),
            ("providesEvaluateDiscreteStates", flag(false)),
        ]);
        el(&mut w, "CoSimulation", &cs, true)?;
        if !info.units.is_empty() {
            el(&mut w, "UnitDefinitions", &[], false)?;
            for u in &info.units {
                el(&mut w, "Unit", &[("name", s(u.name))], false)?;
                let b = &u.base;
                let e = |x: i32| (x != 0).then(|| x.to_string());
                el(
                    &mut w,
                    "BaseUnit",
                    &[
                        ("kg", e(b.kg)),
                        ("m", e(b.m)),
                        ("s", e(b.s)),
                        ("A", e(b.a)),
                        ("K", e(b.k)),
                        ("mol", e(b.mol)),
                        ("cd", e(b.cd)),
                        ("rad", e(b.rad)),
                        ("factor", (b.factor != 1.0).then(|| num(b.factor))),
                        ("offset", (b.offset != 0.0).then(|| num(b.offset))),
                    ],
                    true,
                )?;
                end(&mut w, "Unit")?;
            }
            end(&mut w, "UnitDefinitions")?;
        }
        el(&mut w, "LogCategories", &[], false)?;
        for (n, d) in CATEGORIES {
            let d = match n.strip_prefix("logStatus") {
                Some(status) => format!("Calls that returned fmi3{status}"),
                None => d.to_string(),
            };
            el(
                &mut w,
                "Category",
                &[("name", s(n)), ("description", s(d))],
                true,
            )?;
        }
        end(&mut w, "LogCategories")?;
        let x = &info.experiment;
        el(
            &mut w,
            "DefaultExperiment",
            &[
                ("startTime", s(num(x.start))),
                ("stopTime", s(num(x.stop))),
                ("tolerance", s(num(x.tolerance))),
                ("stepSize", s(num(x.step))),
            ],
            true,
        )?;
        el(&mut w, "ModelVariables", &[], false)?;
        for var in &self.view.vars {
            self.variable(&mut w, var)?;
        }
        end(&mut w, "ModelVariables")?;
        self.structure(&mut w)?;
        end(&mut w, "fmiModelDescription")?;
        let mut text = String::from_utf8(w.into_inner()).map_err(|e| e.to_string())?;
        text.push('\n');
        Ok(text)
    }
}

fn document(info: &ModelInfo, token: &str) -> Result<String, String> {
    let view = View::new(info)?;
    Doc { info, view: &view }.write(token)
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
