//! An instance in parts: the layout built once from the model's declarations, the
//! restorable state (what an FMU state snapshot holds), the built model with what is
//! derived from it, and the caches. A new piece of state is one field in one of them.

use super::derivatives::DualWork;
use super::persist::restorable;
use crate::model::{DynModel, IoMap, Values};
use crate::state::{Dialect, State};
use crate::variables::{Causality, ModelInfo, VarKind};

/// Where a Real value lives.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Slot {
    Stored,
    /// A Real input: its position among the inputs (its value now may follow a ramp).
    Input(usize),
    State(usize),
    Derivative(usize),
}

/// What the declarations fix for every instance of a model: maps from value references
/// to table entries, states and input/output positions, and the start values.
pub(super) struct Layout {
    /// The start values of the table (what fmi2Reset returns to).
    pub start: Values,
    pub slots: Vec<Slot>,
    /// Index into info.variables, per Real / Integer / Boolean value reference.
    pub real_var: Vec<usize>,
    pub int_var: Vec<usize>,
    pub bool_var: Vec<usize>,
    /// The value references of the parameters (what a model build depends on), per type.
    pub params: Params,
    /// Value references of the Real inputs and outputs, in table order.
    pub real_inputs: Vec<u32>,
    pub real_outputs: Vec<u32>,
    /// Per Real value reference: its position in real_inputs / real_outputs.
    pub io: IoMap,
    /// The outputs that are continuous states: (output position, state index). The layer
    /// fills them; the model writes only what it computes.
    pub state_outputs: Vec<(usize, usize)>,
    /// The other outputs: (output position, value reference), stored in the values.
    pub stored_outputs: Vec<(usize, u32)>,
    /// The nominals of the table, before the model refines them.
    pub table_nominals: Vec<f64>,
    /// Per table index: the states in which the variable may be set (the per-variable
    /// rule of sections 3.2.3 and 4.2.4, evaluated once; see values.rs `set_rule`).
    pub settable_in: Vec<u16>,
}

impl Layout {
    pub fn new(info: &ModelInfo, dialect: &Dialect) -> Layout {
        let index = |ty: &str| {
            let mut m = Vec::new();
            for (i, v) in info.variables.iter().enumerate() {
                if v.type_name() == ty {
                    grow(&mut m, v.vr as usize, usize::MAX);
                    set(&mut m, v.vr as usize, i);
                }
            }
            m
        };
        let (real_var, int_var, bool_var) = (index("Real"), index("Integer"), index("Boolean"));
        let n_real = real_var.len();
        let states = info.states();
        let mut slots = vec![Slot::Stored; n_real];
        let mut table_nominals = vec![1.0; states.len()];
        for (k, (si, di)) in states.iter().enumerate() {
            if let Some(v) = info.variables.get(*si) {
                set(&mut slots, v.vr as usize, Slot::State(k));
                if let VarKind::Real {
                    nominal: Some(nom), ..
                } = v.kind
                {
                    set(&mut table_nominals, k, nom);
                }
            }
            if let Some(v) = info.variables.get(*di) {
                set(&mut slots, v.vr as usize, Slot::Derivative(k));
            }
        }
        let (real_inputs, real_outputs) = (info.real_inputs(), info.real_outputs());
        for (j, vr) in real_inputs.iter().enumerate() {
            set(&mut slots, *vr as usize, Slot::Input(j));
        }
        let state_outputs = (real_outputs.iter().enumerate())
            .filter_map(|(j, vr)| match slots.get(*vr as usize) {
                Some(Slot::State(k)) => Some((j, *k)),
                _ => None,
            })
            .collect();
        let stored_outputs = (real_outputs.iter().enumerate())
            .filter(|(_, vr)| matches!(slots.get(**vr as usize), Some(Slot::Stored)))
            .map(|(j, vr)| (j, *vr))
            .collect();
        Layout {
            start: Values::start(info),
            slots,
            params: Params::of(info),
            io: IoMap::new(&real_inputs, &real_outputs, n_real),
            state_outputs,
            stored_outputs,
            real_inputs,
            real_outputs,
            real_var,
            int_var,
            bool_var,
            table_nominals,
            settable_in: (info.variables.iter())
                .map(|v| super::values::settable_in(v, dialect))
                .collect(),
        }
    }

    pub fn n_states(&self) -> usize {
        self.table_nominals.len()
    }
}

/// The value references of the parameters, one list per type (fmi2SetFMUstate compares
/// them with a snapshot's to decide whether the model must be rebuilt).
#[derive(Default)]
pub(super) struct Params {
    pub real: Vec<u32>,
    pub integer: Vec<u32>,
    pub boolean: Vec<u32>,
}

impl Params {
    fn of(info: &ModelInfo) -> Params {
        let mut p = Params::default();
        for v in info.variables.iter() {
            if v.causality != Causality::Parameter {
                continue;
            }
            match v.kind {
                VarKind::Real { .. } => p.real.push(v.vr),
                VarKind::Integer { .. } => p.integer.push(v.vr),
                VarKind::Boolean { .. } => p.boolean.push(v.vr),
            }
        }
        p
    }

    /// The parameters have the same values (bitwise for Reals) in `a` and `b`.
    pub fn same(&self, a: &Values, b: &Values) -> bool {
        fn all<T, K: PartialEq>(vrs: &[u32], a: &[T], b: &[T], key: impl Fn(&T) -> K) -> bool {
            let at = |v: &[T], vr: u32| v.get(vr as usize).map(&key);
            vrs.iter().all(|&vr| at(a, vr) == at(b, vr))
        }
        all(&self.real, &a.real, &b.real, |x| x.to_bits())
            && all(&self.integer, &a.integer, &b.integer, |x| *x)
            && all(&self.boolean, &a.boolean, &b.boolean, |x| *x)
    }
}

restorable! {
    /// Everything an FMU state restores besides the integrator's memory, declared once:
    /// the macro derives its copy, comparison and byte form from this list.
    pub struct Restorable {
        /// Written only by the call table's transitions (`finish`, `fail`) and by
        /// fmi2SetFMUstate's restore.
        pub state: State,
        pub t: f64,
        pub start_time: f64,
        pub stop_time: Option<f64>,
        pub tolerance: f64,
        pub last_successful_time: f64,
        /// Every variable value (parameters, inputs, outputs), by value reference.
        pub values: Values,
        /// The continuous states.
        pub x: Vec<f64>,
        /// d/dt of each Real input (input derivatives, order 1): the input is
        /// u(t) = value + slope (t - since) until it is set again, never re-based at a
        /// communication point.
        pub input_slopes: Vec<f64>,
        /// The time each Real input's value and slope were set.
        pub input_since: Vec<f64>,
        /// A sampled model's discrete state (what its last sample computed).
        pub discrete: Vec<f64>,
        /// The index of the next sample to take (t_k = start_time + k T).
        pub next_sample: u64,
        /// The time and continuous states of the last sample: Co-Simulation integrates
        /// each sample interval from there (see sampling.rs). Empty for a continuous model.
        pub segment_t: f64,
        pub segment_x: Vec<f64>,
    }
}

impl Restorable {
    /// A fresh instance (fmi2Instantiate, fmi2Reset).
    pub(super) fn fresh(info: &ModelInfo, layout: &Layout) -> Restorable {
        let start = info.experiment.start;
        Restorable {
            state: State::Instantiated,
            t: start,
            start_time: start,
            stop_time: None,
            tolerance: info.experiment.tolerance,
            last_successful_time: start,
            values: layout.start.clone(),
            x: vec![0.0; layout.n_states()],
            input_slopes: vec![0.0; layout.real_inputs.len()],
            input_since: vec![start; layout.real_inputs.len()],
            discrete: Vec::new(),
            next_sample: 0,
            segment_t: start,
            segment_x: Vec::new(),
        }
    }
}

/// The model built from the parameters, and what is derived from that build.
pub(super) struct Built {
    pub model: Option<Box<dyn DynModel>>,
    /// Parameters changed since the model was built.
    pub dirty: bool,
    pub nominals: Vec<f64>,
    /// The states the model advances by their exact flow in Co-Simulation.
    pub exact: Vec<bool>,
    /// Work arrays for the exact flow (None when the model has no exact states).
    pub exact_scratch: Option<crate::model::ExactWork>,
    /// Warnings of the last build, reported when initialization ends.
    pub warnings: Vec<String>,
}

impl Built {
    pub fn none(layout: &Layout) -> Built {
        Built {
            model: None,
            dirty: true,
            nominals: layout.table_nominals.clone(),
            exact: vec![false; layout.n_states()],
            exact_scratch: None,
            warnings: Vec::new(),
        }
    }

    /// Forget the model (fmi2Reset), reusing the allocations.
    pub fn clear(&mut self, layout: &Layout) {
        self.model = None;
        self.dirty = true;
        self.nominals.clone_from(&layout.table_nominals);
        self.exact.fill(false);
        self.exact_scratch = None;
        self.warnings.clear();
    }

    /// The model, if it is built from the current parameters.
    pub fn current(&self) -> bool {
        self.model.is_some() && !self.dirty
    }
}

/// What is recomputed from the restorable state on demand.
pub(super) struct Cache {
    pub dx: Vec<f64>,
    /// The outputs in `values` and `dx` are those of the current point.
    pub outputs_valid: bool,
    pub derivs_valid: bool,
    /// The Real inputs and outputs of an f64 evaluation, in table order.
    pub u: Vec<f64>,
    pub y: Vec<f64>,
    /// Work arrays of the dual-number evaluations (derivatives.rs).
    pub dual: DualWork,
}

impl Cache {
    pub fn new(layout: &Layout) -> Cache {
        let n = layout.n_states();
        Cache {
            dx: vec![0.0; n],
            outputs_valid: false,
            derivs_valid: false,
            u: vec![0.0; layout.real_inputs.len()],
            y: vec![0.0; layout.real_outputs.len()],
            dual: DualWork::new(n, layout.real_inputs.len(), layout.real_outputs.len()),
        }
    }

    /// The point changed: outputs and derivatives are recomputed when next read.
    pub fn invalidate(&mut self) {
        self.outputs_valid = false;
        self.derivs_valid = false;
    }
}

fn grow<T: Clone>(v: &mut Vec<T>, at: usize, fill: T) {
    if v.len() <= at {
        v.resize(at + 1, fill);
    }
}

pub(super) fn set<T>(v: &mut [T], at: usize, val: T) {
    if let Some(s) = v.get_mut(at) {
        *s = val;
    }
}
