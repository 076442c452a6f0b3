//! What a model provides, and its type-erased form used behind the C ABI.

use crate::table::Table;
use crate::variables::{About, ModelInfo};
use num_dual::Dual64;
use std::marker::PhantomData;
use std::sync::OnceLock;

/// The current values of all variables, indexed by value reference (one array per type;
/// value references are contiguous from 0 within each type).
#[derive(Debug, Default, PartialEq)]
pub struct Values {
    pub real: Vec<f64>,
    pub integer: Vec<i32>,
    pub boolean: Vec<bool>,
}

impl Clone for Values {
    fn clone(&self) -> Self {
        Values {
            real: self.real.clone(),
            integer: self.integer.clone(),
            boolean: self.boolean.clone(),
        }
    }
    /// Field by field, reusing the allocations (a derived Clone would allocate anew): FMU
    /// state snapshots and restores copy values this way on the simulation path.
    fn clone_from(&mut self, source: &Self) {
        self.real.clone_from(&source.real);
        self.integer.clone_from(&source.integer);
        self.boolean.clone_from(&source.boolean);
    }
}

impl Values {
    /// The Real with value reference `vr` (NaN if there is none).
    #[inline]
    pub fn r(&self, vr: u32) -> f64 {
        self.real.get(vr as usize).copied().unwrap_or(f64::NAN)
    }
    /// The Integer with value reference `vr` (0 if there is none).
    #[inline]
    pub fn i(&self, vr: u32) -> i32 {
        self.integer.get(vr as usize).copied().unwrap_or(0)
    }
    /// The Boolean with value reference `vr` (false if there is none).
    #[inline]
    pub fn b(&self, vr: u32) -> bool {
        self.boolean.get(vr as usize).copied().unwrap_or(false)
    }
    /// Set the Real `vr` (ignored if there is none).
    #[inline]
    pub fn set_r(&mut self, vr: u32, v: f64) {
        if let Some(slot) = self.real.get_mut(vr as usize) {
            *slot = v;
        }
    }
}

impl Values {
    /// The start values of every variable of a table (0 / false where none is given).
    pub fn start(info: &ModelInfo) -> Values {
        let mut v = Values::default();
        for var in &info.variables {
            let at = var.vr as usize;
            match var.kind {
                crate::variables::VarKind::Real { start, .. } => {
                    put(&mut v.real, at, start.unwrap_or(0.0))
                }
                crate::variables::VarKind::Integer { start, .. } => {
                    put(&mut v.integer, at, start.unwrap_or(0))
                }
                crate::variables::VarKind::Boolean { start } => {
                    put(&mut v.boolean, at, start.unwrap_or(false))
                }
            }
        }
        v
    }
}

fn put<T: Clone + Default>(v: &mut Vec<T>, at: usize, val: T) {
    if v.len() <= at {
        v.resize(at + 1, T::default());
    }
    if let Some(slot) = v.get_mut(at) {
        *slot = val;
    }
}

/// A model: its variable table and its equations. Everything FMI is the layer's.
pub trait Model: Sized + Send + 'static {
    /// The value references the table handed out, as the model keeps them (a struct of
    /// `u32`s and `[u32; N]`s, say): what `declare` returns.
    type Refs: Copy + Send + Sync + 'static;
    /// Everything in modelDescription.xml except the variables.
    const ABOUT: About;
    /// Declare every variable in `t` (the one source of truth of the XML, the set rules
    /// and the documentation) and return the references it handed out.
    fn declare(t: &mut Table) -> Self::Refs;
    /// The model's description: [`Model::ABOUT`] with the declared table.
    fn info() -> ModelInfo {
        let mut t = Table::new();
        Self::declare(&mut t);
        ModelInfo::new(Self::ABOUT, t)
    }
    /// The value references, as [`Model::declare`] hands them out.
    fn refs() -> Self::Refs {
        Self::declare(&mut Table::new())
    }
    /// Validate the parameters in `v` and precompute from them; called when
    /// initialization ends and when a tunable parameter changes. `Err` names the culprit.
    fn build(r: &Self::Refs, v: &Values, warnings: &mut Vec<String>) -> Result<Self, String>;
    /// A check beyond the table's range of a Real about to be set to `value` (a condition
    /// that involves other variables, read from `current`). Runs on every set.
    fn check_real(_r: &Self::Refs, _vr: u32, _value: f64, _current: &Values) -> Check {
        Check::Ok
    }
    /// The continuous states at the start time `t` (fmi2SetupExperiment's startTime).
    fn initial_state(&self, t: f64, v: &Values, x: &mut [f64]);
    /// dx/dt = f(t, x, inputs, parameters).
    fn derivatives(&self, t: f64, x: &[f64], v: &Values, dx: &mut [f64]);
    /// Write the outputs and calculated locals into `v`.
    fn outputs(&self, t: f64, x: &[f64], v: &mut Values);
    /// Mark the states this build never changes (derivative identically zero, for example
    /// unused slots of a fixed-size state vector) by setting `active[i] = false`; the
    /// Co-Simulation integrator then skips them. Default: all states active.
    fn active_states(&self, _active: &mut [bool]) {}
    /// Mark the states whose exact flow the model knows (an autonomous linear exosystem,
    /// say) with `exact[i] = true`. In Co-Simulation the layer never integrates them: it
    /// sets them with [`Model::exact_flow`] in every stage and at every communication
    /// point, so they carry no integration error at any step size, tolerance or horizon.
    /// Model Exchange keeps them as ordinary states. Default: none.
    fn exact_states(&self, _exact: &mut [bool]) {}
    /// Write the exact value at time `t` of the states marked by [`Model::exact_states`].
    fn exact_flow(&self, _t: f64, _x: &mut [f64]) {}
    /// The natural scale of each state for this build, as
    /// fmi2GetNominalsOfContinuousStates reports it (importers scale their absolute
    /// tolerances by it). `nominal` arrives holding the table's values.
    fn nominals(&self, _nominal: &mut [f64]) {}
    /// The model's equations in dual numbers, for exact derivatives (forward-mode
    /// automatic differentiation; declare `ModelInfo::exact_derivatives`): from the states
    /// `x` and the Real inputs `u` (in the order of `ModelInfo::real_inputs`), write
    /// dx/dt into `dx` and the Real outputs into `y` (order of `ModelInfo::real_outputs`);
    /// parameters come from `v`. The layer seeds the dual parts and reads the
    /// derivatives from them. Default: not provided.
    fn eval_dual(
        &self,
        _t: Dual64,
        _x: &[Dual64],
        _u: &[Dual64],
        _v: &Values,
        _dx: &mut [Dual64],
        _y: &mut [Dual64],
    ) {
    }
}

/// The verdict of [`Model::check_real`].
#[derive(Debug, Clone, PartialEq)]
pub enum Check {
    Ok,
    /// Accept the value, but return fmi2Warning with this message.
    Warn(String),
    /// Refuse the value: fmi2Discard with this message.
    Refuse(String),
}

/// A built model, type-erased.
pub trait DynModel: Send {
    fn initial_state(&self, t: f64, v: &Values, x: &mut [f64]);
    fn derivatives(&self, t: f64, x: &[f64], v: &Values, dx: &mut [f64]);
    fn outputs(&self, t: f64, x: &[f64], v: &mut Values);
    fn active_states(&self, active: &mut [bool]);
    fn exact_states(&self, exact: &mut [bool]);
    fn exact_flow(&self, t: f64, x: &mut [f64]);
    fn nominals(&self, nominal: &mut [f64]);
    fn eval_dual(
        &self,
        t: Dual64,
        x: &[Dual64],
        u: &[Dual64],
        v: &Values,
        dx: &mut [Dual64],
        y: &mut [Dual64],
    );
    /// Integrate from t0 to t1 with the inputs in `v` held (or interpolated, with
    /// `interp`). Here, not in the caller, so that the right-hand side is called
    /// statically (and inlined) by the integrator: one dynamic call per step instead of
    /// one per evaluation. With `exact`, the states of [`Model::exact_states`] are set from
    /// their flow in every stage (through `exact`, a work array of the state's length) and
    /// at the end.
    #[allow(clippy::too_many_arguments)]
    fn integrate(
        &self,
        solver: &mut ode::Dopri5,
        t0: f64,
        t1: f64,
        x: &mut [f64],
        v: &Values,
        exact: Option<&mut [f64]>,
        interp: Option<Interpolation<'_>>,
    ) -> Result<(), ode::Failure>;
}

impl<M: Model> DynModel for M {
    fn initial_state(&self, t: f64, v: &Values, x: &mut [f64]) {
        Model::initial_state(self, t, v, x)
    }
    fn derivatives(&self, t: f64, x: &[f64], v: &Values, dx: &mut [f64]) {
        Model::derivatives(self, t, x, v, dx)
    }
    fn outputs(&self, t: f64, x: &[f64], v: &mut Values) {
        Model::outputs(self, t, x, v)
    }
    fn active_states(&self, active: &mut [bool]) {
        Model::active_states(self, active)
    }
    fn exact_states(&self, exact: &mut [bool]) {
        Model::exact_states(self, exact)
    }
    fn exact_flow(&self, t: f64, x: &mut [f64]) {
        Model::exact_flow(self, t, x)
    }
    fn nominals(&self, nominal: &mut [f64]) {
        Model::nominals(self, nominal)
    }
    fn eval_dual(
        &self,
        t: Dual64,
        x: &[Dual64],
        u: &[Dual64],
        v: &Values,
        dx: &mut [Dual64],
        y: &mut [Dual64],
    ) {
        Model::eval_dual(self, t, x, u, v, dx, y)
    }
    fn integrate(
        &self,
        solver: &mut ode::Dopri5,
        t0: f64,
        t1: f64,
        x: &mut [f64],
        v: &Values,
        mut exact: Option<&mut [f64]>,
        mut interp: Option<Interpolation<'_>>,
    ) -> Result<(), ode::Failure> {
        if exact.is_none() && interp.is_none() {
            // The common case, kept monomorphic and branch-free.
            let rhs = |t: f64, x: &[f64], dx: &mut [f64]| {
                Model::derivatives(self, t, x, v, dx);
                true
            };
            return solver.integrate(rhs, t0, t1, x);
        }
        if let Some(ip) = interp.as_mut() {
            ip.scratch.clone_from(v);
        }
        let rhs = |t: f64, x: &[f64], dx: &mut [f64]| {
            let vt: &Values = match interp.as_mut() {
                Some(ip) => {
                    for (vr, slope) in ip.vrs.iter().zip(ip.slopes) {
                        ip.scratch.set_r(*vr, v.r(*vr) + slope * (t - t0));
                    }
                    ip.scratch
                }
                None => v,
            };
            match exact.as_deref_mut() {
                Some(scratch) => {
                    // The solver holds the exact states frozen at their value at t0.
                    for (s, xi) in scratch.iter_mut().zip(x) {
                        *s = *xi;
                    }
                    Model::exact_flow(self, t, scratch);
                    Model::derivatives(self, t, scratch, vt, dx);
                }
                None => Model::derivatives(self, t, x, vt, dx),
            }
            true
        };
        let r = solver.integrate(rhs, t0, t1, x);
        if exact.is_some() {
            let t_end = match &r {
                Ok(()) => t1,
                Err(f) => f.last_good_time(),
            };
            Model::exact_flow(self, t_end, x);
        }
        r
    }
}

/// Inputs interpolated over a Co-Simulation step (fmi2SetRealInputDerivatives, order 1):
/// u(t) = u(t0) + slope (t - t0) for the Reals `vrs`, evaluated into `scratch`.
pub struct Interpolation<'a> {
    pub vrs: &'a [u32],
    pub slopes: &'a [f64],
    pub scratch: &'a mut Values,
}

/// A model type, type-erased: what an FMI shell's exported functions are bound to.
pub trait Factory: Sync {
    fn info(&self) -> ModelInfo;
    fn build(&self, v: &Values, warnings: &mut Vec<String>) -> Result<Box<dyn DynModel>, String>;
    fn check_real(&self, vr: u32, value: f64, current: &Values) -> Check;
}

/// The [`Factory`] of model type `M`.
pub struct Bind<M: Model> {
    model: PhantomData<fn() -> M>,
    /// The model's value references, declared once (plain integers: nothing to free when
    /// the library is unloaded).
    refs: OnceLock<M::Refs>,
}

impl<M: Model> Bind<M> {
    pub const fn new() -> Self {
        Bind {
            model: PhantomData,
            refs: OnceLock::new(),
        }
    }
}

impl<M: Model> Default for Bind<M> {
    fn default() -> Self {
        Self::new()
    }
}

impl<M: Model> Factory for Bind<M> {
    fn info(&self) -> ModelInfo {
        M::info()
    }
    fn build(&self, v: &Values, warnings: &mut Vec<String>) -> Result<Box<dyn DynModel>, String> {
        M::build(self.refs.get_or_init(M::refs), v, warnings)
            .map(|m| Box::new(m) as Box<dyn DynModel>)
    }
    fn check_real(&self, vr: u32, value: f64, current: &Values) -> Check {
        M::check_real(self.refs.get_or_init(M::refs), vr, value, current)
    }
}
