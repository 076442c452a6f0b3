//! The variable table: every variable declared once, with everything modelDescription.xml
//! and the per-variable set rules need.

use crate::table::RealRef;
use crate::table::{Table, UNASSIGNED};

mod unit;
pub use unit::{BaseUnit, Unit};

/// Causality (FMI 2.0 section 2.2.7, FMI 3.0 section 2.4.7.4); absent means local.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(rename_all = "camelCase")
)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    #[default]
    Local,
    Independent,
}

/// Variability; absent means continuous.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(rename_all = "camelCase")
)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    #[default]
    Continuous,
}

/// Initial.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(rename_all = "camelCase")
)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

/// The type of a variable with its type-specific attributes.
#[derive(Debug, Clone, PartialEq)]
pub enum VarKind {
    Real {
        start: Option<f64>,
        min: Option<f64>,
        max: Option<f64>,
        unit: Option<Unit>,
        nominal: Option<f64>,
        /// For a derivative: the value reference of its state.
        derivative_of: Option<u32>,
        /// min and max are excluded (an open interval, as 0 < eps < 1): the XML says
        /// min and max, the set-time check refuses the bounds themselves.
        open: bool,
    },
    Integer {
        start: Option<i32>,
        min: Option<i32>,
        max: Option<i32>,
    },
    Boolean {
        start: Option<bool>,
    },
}

/// One scalar variable.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    pub name: String,
    pub vr: u32,
    pub kind: VarKind,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    pub description: String,
    /// For an output: the value references of the inputs it depends on directly.
    pub depends_on_inputs: Vec<u32>,
    /// For an output: whether it depends on the continuous states.
    pub depends_on_states: bool,
}

impl Variable {
    fn new(name: impl Into<String>, kind: VarKind, c: Causality, v: Variability, d: &str) -> Self {
        Variable {
            name: name.into(),
            vr: UNASSIGNED,
            kind,
            causality: c,
            variability: v,
            initial: None,
            description: d.to_string(),
            depends_on_inputs: Vec::new(),
            depends_on_states: false,
        }
    }
    fn real_kind(start: Option<f64>) -> VarKind {
        VarKind::Real {
            start,
            min: None,
            max: None,
            unit: None,
            nominal: None,
            derivative_of: None,
            open: false,
        }
    }
    /// A fixed Real parameter with a start value.
    pub fn parameter(name: impl Into<String>, start: f64, d: &str) -> Self {
        let mut v = Self::new(
            name,
            Self::real_kind(Some(start)),
            Causality::Parameter,
            Variability::Fixed,
            d,
        );
        v.initial = Some(Initial::Exact);
        v
    }
    /// A fixed Integer parameter with a start value and a range.
    pub fn int_parameter(
        name: impl Into<String>,
        start: i32,
        min: i32,
        max: i32,
        d: &str,
    ) -> IntegerVariable {
        let kind = VarKind::Integer {
            start: Some(start),
            min: Some(min),
            max: Some(max),
        };
        let mut v = Self::new(name, kind, Causality::Parameter, Variability::Fixed, d);
        v.initial = Some(Initial::Exact);
        IntegerVariable(v)
    }
    /// A fixed Boolean parameter.
    pub fn bool_parameter(name: impl Into<String>, start: bool, d: &str) -> BooleanVariable {
        let mut v = Self::new(
            name,
            VarKind::Boolean { start: Some(start) },
            Causality::Parameter,
            Variability::Fixed,
            d,
        );
        v.initial = Some(Initial::Exact);
        BooleanVariable(v)
    }
    /// A continuous Real input.
    pub fn input(name: impl Into<String>, start: f64, d: &str) -> Self {
        Self::new(
            name,
            Self::real_kind(Some(start)),
            Causality::Input,
            Variability::Continuous,
            d,
        )
    }
    /// A continuous Real output, calculated from the states and the inputs it depends on.
    pub fn output(name: impl Into<String>, d: &str) -> Self {
        let mut v = Self::new(
            name,
            Self::real_kind(None),
            Causality::Output,
            Variability::Continuous,
            d,
        );
        v.initial = Some(Initial::Calculated);
        v.depends_on_states = true;
        v
    }
    /// A continuous state that is not an output, calculated at initialization.
    pub fn state(name: impl Into<String>, d: &str) -> Self {
        let mut v = Self::new(
            name,
            Self::real_kind(None),
            Causality::Local,
            Variability::Continuous,
            d,
        );
        v.initial = Some(Initial::Calculated);
        v
    }
    /// The derivative of the state with value reference `state`.
    pub fn derivative(name: impl Into<String>, state: RealRef, d: &str) -> Self {
        let mut v = Self::state(name, d);
        if let VarKind::Real { derivative_of, .. } = &mut v.kind {
            *derivative_of = Some(state.vr());
        }
        v
    }
    /// Set min and max (Real).
    pub fn range(mut self, lo: f64, hi: f64) -> Self {
        if let VarKind::Real { min, max, .. } = &mut self.kind {
            *min = Some(lo);
            *max = Some(hi);
        }
        self
    }
    /// Set the nominal value (Real): the natural scale importers use for tolerances.
    pub fn nominal(mut self, n: f64) -> Self {
        if let VarKind::Real { nominal, .. } = &mut self.kind {
            *nominal = Some(n);
        }
        self
    }
    /// Set an open range lo < value < hi (Real): the one rule for the XML's min and max,
    /// the check at every set and its message.
    pub fn open_range(mut self, lo: f64, hi: f64) -> Self {
        if let VarKind::Real { min, max, open, .. } = &mut self.kind {
            *min = Some(lo);
            *max = Some(hi);
            *open = true;
        }
        self
    }
    /// A Real that must be > 0 (a mass, a gain): the XML declares the smallest positive
    /// double as min, the check refuses 0 and below.
    pub fn positive(mut self) -> Self {
        if let VarKind::Real { min, max, open, .. } = &mut self.kind {
            *min = Some(0.0);
            *max = None;
            *open = true;
        }
        self
    }
    /// The range rule of a Real: `Err` with the interval when `value` is outside it.
    pub fn check_range(&self, value: f64) -> Result<(), String> {
        let VarKind::Real { min, max, open, .. } = self.kind else {
            return Ok(());
        };
        let below = min.is_some_and(|m| if open { value <= m } else { value < m });
        let above = max.is_some_and(|m| if open { value >= m } else { value > m });
        if below || above {
            Err(range_text(min, max, open))
        } else {
            Ok(())
        }
    }
    /// The range rule of an Integer: `Err` with the interval when `value` is outside it.
    pub fn check_integer_range(&self, value: i32) -> Result<(), String> {
        match self.kind {
            VarKind::Integer { min, max, .. }
                if min.is_some_and(|m| value < m) || max.is_some_and(|m| value > m) =>
            {
                Err(format!(
                    "[{}, {}]",
                    min.unwrap_or(i32::MIN),
                    max.unwrap_or(i32::MAX)
                ))
            }
            _ => Ok(()),
        }
    }
    /// Set min (Real).
    pub fn min(mut self, lo: f64) -> Self {
        if let VarKind::Real { min, .. } = &mut self.kind {
            *min = Some(lo);
        }
        self
    }
    /// Set the unit (Real); the table declares every unit its variables use.
    pub fn unit(mut self, u: Unit) -> Self {
        if let VarKind::Real { unit, .. } = &mut self.kind {
            *unit = Some(u);
        }
        self
    }
    /// Set the unit if there is one (Real): for arrays whose elements differ.
    pub fn unit_if(self, u: Option<Unit>) -> Self {
        match u {
            Some(u) => self.unit(u),
            None => self,
        }
    }
    /// Declare the direct feedthrough of an output: the inputs it depends on.
    pub fn depends_on(mut self, inputs: &[RealRef]) -> Self {
        self.depends_on_inputs = inputs.iter().map(|r| r.vr()).collect();
        self
    }
    /// For an output that does not depend on the states.
    pub fn without_states(mut self) -> Self {
        self.depends_on_states = false;
        self
    }
    /// Make a parameter tunable.
    pub fn tunable(mut self) -> Self {
        self.variability = Variability::Tunable;
        self
    }
    pub fn is_real(&self) -> bool {
        matches!(self.kind, VarKind::Real { .. })
    }
    pub fn derivative_of(&self) -> Option<u32> {
        match self.kind {
            VarKind::Real { derivative_of, .. } => derivative_of,
            _ => None,
        }
    }
    /// The type name used in messages.
    pub fn type_name(&self) -> &'static str {
        match self.kind {
            VarKind::Real { .. } => "Real",
            VarKind::Integer { .. } => "Integer",
            VarKind::Boolean { .. } => "Boolean",
        }
    }
}

/// `<DefaultExperiment>`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DefaultExperiment {
    pub start: f64,
    pub stop: f64,
    pub tolerance: f64,
    pub step: f64,
}

impl DefaultExperiment {
    /// From [start time, stop time, tolerance, step size].
    pub const fn from_array([start, stop, tolerance, step]: [f64; 4]) -> Self {
        DefaultExperiment {
            start,
            stop,
            tolerance,
            step,
        }
    }
}

/// What a model says of itself besides its variables: the rest of modelDescription.xml.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct About {
    pub model_name: &'static str,
    pub model_identifier: &'static str,
    pub description: &'static str,
    pub version: &'static str,
    pub experiment: DefaultExperiment,
    /// The model's equations as an HTML fragment, for documentation/index.html.
    pub equations_html: &'static str,
    /// The model implements [`crate::Model::eval_dual`]: the FMU then provides exact
    /// directional derivatives and first-order output derivatives.
    pub exact_derivatives: bool,
}

/// Everything about a model that goes into modelDescription.xml and the documentation.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelInfo {
    pub model_name: &'static str,
    pub model_identifier: &'static str,
    pub description: &'static str,
    pub version: &'static str,
    pub units: Vec<Unit>,
    pub experiment: DefaultExperiment,
    pub variables: Vec<Variable>,
    /// The model's equations as an HTML fragment, for documentation/index.html.
    pub equations_html: &'static str,
    /// The model implements [`crate::Model::eval_dual`]: the FMU then provides exact
    /// directional derivatives and first-order output derivatives.
    pub exact_derivatives: bool,
    /// The knowns each initial unknown depends on (variable indices), as
    /// [`crate::instance::probe_initial_dependencies`] found them; None: not probed, and
    /// [`ModelInfo::initial_dependencies`] declares the safe superset.
    pub initial_knowns: Option<Vec<(usize, Vec<usize>)>>,
}

/// The id of a generated document (FMI 2.0's GUID, FMI 3.0's instantiation token): a
/// SHA-256 of `text`, cut to 128 bits and written as {8-4-4-4-12} hex digits.
pub fn content_id(text: &str) -> String {
    use sha2::{Digest, Sha256};
    let d = Sha256::digest(text.as_bytes());
    let h: String = d.iter().take(16).map(|b| format!("{b:02x}")).collect();
    let p = |a: usize, b: usize| h.get(a..b).unwrap_or("");
    format!(
        "{{{}-{}-{}-{}-{}}}",
        p(0, 8),
        p(8, 12),
        p(12, 16),
        p(16, 20),
        p(20, 32)
    )
}

/// An Integer variable being declared ([`Variable::int_parameter`]): [`crate::Table::add`]
/// hands out an [`IntegerRef`] for it.
#[derive(Debug, Clone, PartialEq)]
pub struct IntegerVariable(pub Variable);

/// A Boolean variable being declared ([`Variable::bool_parameter`]): [`crate::Table::add`]
/// hands out a [`BooleanRef`] for it.
#[derive(Debug, Clone, PartialEq)]
pub struct BooleanVariable(pub Variable);

impl IntegerVariable {
    /// Changeable after initialization.
    pub fn tunable(self) -> Self {
        IntegerVariable(self.0.tunable())
    }
}

impl BooleanVariable {
    /// Changeable after initialization.
    pub fn tunable(self) -> Self {
        BooleanVariable(self.0.tunable())
    }
}

impl VarKind {
    /// The min and max the XML declares: the smallest and largest accepted values, so that
    /// an open bound (0 < eps < 1) is declared as the double next to it (FMI has no open
    /// interval; an importer that sets the declared min must not be refused).
    pub fn declared_range(&self) -> (Option<f64>, Option<f64>) {
        match *self {
            VarKind::Real { min, max, open, .. } if open => {
                (min.map(f64::next_up), max.map(f64::next_down))
            }
            VarKind::Real { min, max, .. } => (min, max),
            _ => (None, None),
        }
    }
}

/// "[lo, hi]" or "(lo, hi)", with -inf / inf for a missing bound.
pub fn range_text(min: Option<f64>, max: Option<f64>, open: bool) -> String {
    let (l, r) = if open { ('(', ')') } else { ('[', ']') };
    format!(
        "{l}{}, {}{r}",
        min.map_or("-inf".to_string(), |m| m.to_string()),
        max.map_or("inf".to_string(), |m| m.to_string())
    )
}

impl ModelInfo {
    /// A model's description and its declared table.
    pub fn new(about: About, table: Table) -> Self {
        let (variables, units) = table.finish();
        ModelInfo {
            model_name: about.model_name,
            model_identifier: about.model_identifier,
            description: about.description,
            version: about.version,
            units,
            experiment: about.experiment,
            variables,
            equations_html: about.equations_html,
            exact_derivatives: about.exact_derivatives,
            initial_knowns: None,
        }
    }

    /// The continuous states as (state variable index, derivative variable index) pairs,
    /// in the order of the derivatives in the table (the order of the state vector).
    pub fn states(&self) -> Vec<(usize, usize)> {
        let mut out = Vec::new();
        for (di, d) in self.variables.iter().enumerate() {
            if let Some(svr) = d.derivative_of()
                && let Some(si) = self
                    .variables
                    .iter()
                    .position(|v| v.is_real() && v.vr == svr)
            {
                out.push((si, di));
            }
        }
        out
    }

    /// The value references of the Real inputs, in table order (the `u` of
    /// [`crate::Model::eval_dual`]).
    pub fn real_inputs(&self) -> Vec<u32> {
        self.real_of(Causality::Input)
    }

    /// The value references of the Real outputs, in table order (the `y` of
    /// [`crate::Model::eval_dual`]).
    pub fn real_outputs(&self) -> Vec<u32> {
        self.real_of(Causality::Output)
    }

    fn real_of(&self, c: Causality) -> Vec<u32> {
        self.variables
            .iter()
            .filter(|v| v.is_real() && v.causality == c)
            .map(|v| v.vr)
            .collect()
    }

    /// The initial unknowns (FMI 2.0 section 2.2.8, FMI 3.0 section 2.4.8), as variable
    /// indices in table order: outputs and states with initial calculated or approx, the
    /// calculated parameters and the state derivatives.
    pub fn initial_unknowns(&self) -> Vec<usize> {
        let states = self.states();
        (self.variables.iter().enumerate())
            .filter(|(i, v)| {
                let calc = matches!(v.initial, Some(Initial::Calculated) | Some(Initial::Approx));
                (v.causality == Causality::Output && calc)
                    || v.causality == Causality::CalculatedParameter
                    || (states.iter().any(|(s, _)| s == i) && calc)
                    || states.iter().any(|(_, d)| d == i)
            })
            .map(|(i, _)| i)
            .collect()
    }

    /// The knowns of initialization: the inputs and the variables with initial = "exact"
    /// (a parameter's default), as variable indices in table order.
    pub fn initial_knowns(&self) -> Vec<usize> {
        (self.variables.iter().enumerate())
            .filter(|(_, v)| {
                v.causality == Causality::Input
                    || (v.causality == Causality::Parameter
                        && matches!(v.initial, None | Some(Initial::Exact)))
            })
            .map(|(i, _)| i)
            .collect()
    }

    /// The knowns an initial unknown (variable index `i`) depends on, as variable indices
    /// in table order: those the model was probed to depend on
    /// ([`ModelInfo::initial_knowns`]), or else the safe superset: every exact parameter,
    /// and the inputs as the table declares them (an output's direct dependencies, every
    /// input for a state derivative, none for a state).
    pub fn initial_dependencies(&self, i: usize) -> Vec<usize> {
        if let Some(found) = &self.initial_knowns {
            return (found.iter().find(|(u, _)| *u == i)).map_or_else(Vec::new, |(_, d)| d.clone());
        }
        let Some(u) = self.variables.get(i) else {
            return Vec::new();
        };
        let inputs: Vec<usize> = if u.derivative_of().is_some() {
            (self.variables.iter().enumerate())
                .filter(|(_, v)| v.causality == Causality::Input)
                .map(|(k, _)| k)
                .collect()
        } else {
            (u.depends_on_inputs.iter())
                .filter_map(|vr| self.real_index(*vr))
                .collect()
        };
        let mut deps: Vec<usize> = (self.initial_knowns().into_iter())
            .filter(|k| {
                self.variables
                    .get(*k)
                    .is_some_and(|v| v.causality == Causality::Parameter)
            })
            .chain(inputs)
            .collect();
        deps.sort_unstable();
        deps.dedup();
        deps
    }

    /// The index of the Real with value reference `vr`.
    pub fn real_index(&self, vr: u32) -> Option<usize> {
        self.variables
            .iter()
            .position(|v| v.is_real() && v.vr == vr)
    }

    /// Check the table's consistency: unique names, value references contiguous from 0
    /// per type, derivatives that point to Reals, dependencies that point to inputs,
    /// units declared, start values within min/max.
    pub fn validate(&self) -> Result<(), String> {
        let mut names = std::collections::HashSet::new();
        for v in &self.variables {
            if !names.insert(v.name.as_str()) {
                return Err(format!("variable name {:?} is used twice", v.name));
            }
        }
        if let Some(v) = self.variables.iter().find(|v| v.vr == UNASSIGNED) {
            return Err(format!(
                "{} has no value reference: it was declared as a {} with the reference of \
                 another type (declare an Integer with Variable::int_parameter, a Boolean with \
                 Variable::bool_parameter)",
                v.name,
                v.type_name()
            ));
        }
        for ty in ["Real", "Integer", "Boolean"] {
            let mut vrs: Vec<u32> = self
                .variables
                .iter()
                .filter(|v| v.type_name() == ty)
                .map(|v| v.vr)
                .collect();
            vrs.sort_unstable();
            for (i, vr) in vrs.iter().enumerate() {
                if *vr as usize != i {
                    return Err(format!(
                        "{ty} value references are not 0..{}: found {vr} at {i}",
                        vrs.len()
                    ));
                }
            }
        }
        for v in &self.variables {
            if let Some(s) = v.derivative_of()
                && self.real_index(s).is_none()
            {
                return Err(format!("{} is the derivative of unknown Real {s}", v.name));
            }
            for d in &v.depends_on_inputs {
                let ok = self
                    .variables
                    .iter()
                    .any(|i| i.vr == *d && i.is_real() && i.causality == Causality::Input);
                if !ok {
                    return Err(format!(
                        "output {} depends on {d}, which is not a Real input",
                        v.name
                    ));
                }
            }
            if let VarKind::Real { start, unit, .. } = &v.kind {
                if let Some(u) = unit
                    && !self.units.contains(u)
                {
                    return Err(format!(
                        "{} uses the unit {}, which the table does not declare so",
                        v.name, u.name
                    ));
                }
                if let Some(s) = start
                    && v.check_range(*s).is_err()
                {
                    return Err(format!("start {s} of {} is outside [min, max]", v.name));
                }
            }
        }
        Ok(())
    }
}

#[cfg(test)]
pub(crate) mod tests;
