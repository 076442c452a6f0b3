//! What a model provides, and its type-erased form used behind the C ABI.

use crate::table::{RealRef, Table};
use crate::variables::{About, ModelInfo};
use num_dual::Dual64;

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
    fn check_real(_r: &Self::Refs, _vr: RealRef, _value: f64, _current: &Values) -> Check {
        Check::Ok
    }
    /// The continuous states at the start time `t`.
    fn initial_state(&self, t: f64, v: &Values, x: &mut [f64]);
    /// The model's equations, written once over the scalar: dx/dt = f(t, x, u, p) and the
    /// outputs y = g(t, x, u, p), read and written through `p` by value reference. The
    /// layer calls it with f64 to simulate and with dual numbers for exact directional and
    /// output derivatives (declare `ModelInfo::exact_derivatives`).
    fn eval<S: Scalar>(&self, p: &mut Point<'_, S>);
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
    /// What an integrator stage at time `t` needs of the exact states: those the
    /// derivatives of the other states read. The integrator holds the exact states frozen
    /// (their own derivatives are not used) and sets them all with [`Model::exact_flow`]
    /// at the end of a step, so a model may write only part of them here. `end` is the
    /// span's end t1 with the states as [`Model::exact_flow`] wrote them there: a stage
    /// lies before it, by at most the span, and may be computed from it (a rotation back
    /// rather than a sine of the absolute time, say). Default: all, from `t`.
    fn exact_stage(&self, t: f64, end: (f64, &[f64]), x: &mut [f64]) {
        let _ = end;
        self.exact_flow(t, x)
    }
    /// The natural scale of each state for this build, as the FMU reports it (importers
    /// scale their absolute tolerances by it). `nominal` arrives holding the table's values.
    fn nominals(&self, _nominal: &mut [f64]) {}
    /// The sample period of a sampled model (a digital controller, say), or None for a
    /// continuous one. A sampled model takes a sample at t_k = start + k T ([`Model::sample`]):
    /// it writes its discrete state (sampled inputs, values it holds until the next
    /// sample), which every evaluation then reads ([`Point::discrete`]). Between samples
    /// its derivatives and outputs must depend on the inputs only through the discrete
    /// state: Co-Simulation integrates each sample interval from its start, so that the
    /// result at a sample does not depend on how the importer splits the interval.
    fn sample_period(&self) -> Option<f64> {
        None
    }
    /// The length of the discrete state of this build.
    fn discrete_len(&self) -> usize {
        0
    }
    /// Take sample `s.k` at time `s.t`: the inputs and continuous states now in, the
    /// discrete state out, written from them alone (not from the discrete state before):
    /// an event iteration computes the same sample again from inputs set anew.
    fn sample(&self, _s: &mut Sample<'_>) {}
}

/// The verdict of [`Model::check_real`].
#[derive(Debug, Clone, PartialEq)]
pub enum Check {
    Ok,
    /// Accept the value, but return a warning with this message.
    Warn(String),
    /// Refuse the value: discard with this message.
    Refuse(String),
}

impl Check {
    /// A warning with the message if there is one, else Ok.
    pub fn warn_if(message: Option<String>) -> Check {
        message.map_or(Check::Ok, Check::Warn)
    }
}

/// What fills the Real inputs at an evaluation time during a step (FMI 3.0 Intermediate
/// Update: the importer sets them from its own approximation); `false` fails the step.
pub type Provider<'a, 'p> = &'a mut (dyn FnMut(f64, &mut [f64]) -> bool + 'p);

/// The Real inputs over a Co-Simulation step: their value references, the array the
/// evaluation reads them from, and their slopes when they are interpolated (input
/// derivatives, order 1: u(t) = u(t_k) + slope (t - t_k), t_k the time they were set), or
/// a provider that gives them at every evaluation time.
pub struct Inputs<'a, 'p> {
    pub vrs: &'a [u32],
    pub u: &'a mut [f64],
    /// (slopes, t_k of each input), or None when the inputs are held.
    pub ramps: Option<(&'a [f64], &'a [f64])>,
    /// Called before every evaluation with its time (overrides `ramps`).
    pub provider: Option<Provider<'a, 'p>>,
}

/// What a Co-Simulation step of a model with exact states ([`Model::exact_states`])
/// needs beyond the integrator, sized once per build: the anchor of its stages and where
/// the exact states sit.
#[derive(Debug, Clone)]
pub struct ExactWork {
    /// The exact states at the end of the span (only those are written): the anchor of
    /// every stage, and the step's result.
    end: Vec<f64>,
    /// The runs of consecutive exact states (the step's result is copied a run at once).
    exact: Vec<core::ops::Range<usize>>,
}

impl ExactWork {
    /// For the states marked `exact`; None if there are none.
    pub fn new(exact: &[bool]) -> Option<ExactWork> {
        let mut runs: Vec<core::ops::Range<usize>> = Vec::new();
        for i in (exact.iter().enumerate()).filter_map(|(i, e)| e.then_some(i)) {
            match runs.last_mut() {
                Some(r) if r.end == i => r.end = i + 1,
                _ => runs.push(i..i + 1),
            }
        }
        (!runs.is_empty()).then(|| ExactWork {
            end: vec![0.0; exact.len()],
            exact: runs,
        })
    }

    /// The anchor: the exact flow at `t1`, computed before the step so that no stage
    /// needs a flow from the absolute time.
    fn anchor<M: Model>(&mut self, m: &M, t1: f64) {
        Model::exact_flow(m, t1, &mut self.end);
    }

    /// A stage at `t` of a span ending at `t1`: the exact states the derivatives read,
    /// written into the stage's own state (the integrator never advances them, see
    /// [`ode::Dopri5::integrate_staged`]).
    #[inline(always)]
    fn stage<M: Model>(&self, m: &M, (t, t1): (f64, f64), x: &mut [f64]) {
        Model::exact_stage(m, t, (t1, &self.end), x);
    }

    /// After the span (or its failure at `t_end` before `t1`): the exact states of `x` at
    /// the time it reached.
    fn finish<M: Model>(&self, m: &M, t_end: f64, t1: f64, x: &mut [f64]) {
        if t_end != t1 {
            return Model::exact_flow(m, t_end, x);
        }
        for r in &self.exact {
            if let (Some(to), Some(from)) = (x.get_mut(r.clone()), self.end.get(r.clone())) {
                to.copy_from_slice(from);
            }
        }
    }
}

/// Integrate a built model from `t0` to `t1` with its Real inputs held at their values in
/// `v`, outside an instance (tests and tools; allocates its work arrays).
pub fn integrate_held(
    m: &dyn DynModel,
    info: &ModelInfo,
    solver: &mut ode::Dopri5,
    (t0, t1): (f64, f64),
    x: &mut [f64],
    v: &Values,
) -> Result<(), ode::Failure> {
    let (inputs, outputs) = (info.real_inputs(), info.real_outputs());
    let io = IoMap::new(&inputs, &outputs, v.real.len());
    let mut u = vec![0.0; inputs.len()];
    let held = Inputs {
        vrs: &inputs,
        u: &mut u,
        ramps: None,
        provider: None,
    };
    m.integrate(solver, (t0, t1), x, (v, &[]), &io, held, None)
}

/// A built model, type-erased.
pub trait DynModel: Send {
    fn initial_state(&self, t: f64, v: &Values, x: &mut [f64]);
    fn eval_f64(&self, p: &mut Point<'_, f64>);
    fn eval_dual(&self, p: &mut Point<'_, Dual64>);
    fn active_states(&self, active: &mut [bool]);
    fn exact_states(&self, exact: &mut [bool]);
    fn exact_flow(&self, t: f64, x: &mut [f64]);
    fn nominals(&self, nominal: &mut [f64]);
    fn sample_period(&self) -> Option<f64>;
    fn discrete_len(&self) -> usize;
    fn sample(&self, s: &mut Sample<'_>);
    /// Integrate from t0 to t1 with the inputs of `inputs` (held, or interpolated). Here,
    /// not in the caller, so that the right-hand side is called statically (and inlined)
    /// by the integrator: one dynamic call per step instead of one per evaluation. With
    /// `exact`, the states of [`Model::exact_states`] are set from their flow in every
    /// stage (through `exact`'s work arrays) and at the end.
    /// `values` are the stored values and the discrete state.
    #[allow(clippy::too_many_arguments)]
    fn integrate(
        &self,
        solver: &mut ode::Dopri5,
        span: (f64, f64),
        x: &mut [f64],
        values: (&Values, &[f64]),
        io: &IoMap,
        inputs: Inputs<'_, '_>,
        exact: Option<&mut ExactWork>,
    ) -> Result<(), ode::Failure>;
}

impl<M: Model> DynModel for M {
    fn initial_state(&self, t: f64, v: &Values, x: &mut [f64]) {
        Model::initial_state(self, t, v, x)
    }
    fn eval_f64(&self, p: &mut Point<'_, f64>) {
        Model::eval(self, p)
    }
    fn eval_dual(&self, p: &mut Point<'_, Dual64>) {
        Model::eval(self, p)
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
    fn sample_period(&self) -> Option<f64> {
        Model::sample_period(self)
    }
    fn discrete_len(&self) -> usize {
        Model::discrete_len(self)
    }
    fn sample(&self, s: &mut Sample<'_>) {
        Model::sample(self, s)
    }
    #[cfg_attr(target_os = "linux", unsafe(link_section = ".text.hot"))]
    fn integrate(
        &self,
        solver: &mut ode::Dopri5,
        (t0, t1): (f64, f64),
        x: &mut [f64],
        (v, d): (&Values, &[f64]),
        io: &IoMap,
        inputs: Inputs<'_, '_>,
        mut exact: Option<&mut ExactWork>,
    ) -> Result<(), ode::Failure> {
        let Inputs {
            vrs,
            u,
            ramps,
            mut provider,
        } = inputs;
        let mut no_outputs: [f64; 0] = [];
        if exact.is_none() && ramps.is_none() && provider.is_none() {
            // The common case, kept monomorphic and branch-free: held inputs are read
            // where they are stored.
            let rhs = |t: f64, x: &[f64], dx: &mut [f64]| {
                let mut p = Point::new(t, x, dx, None, &mut no_outputs, v, io, Need::Derivatives)
                    .with_discrete(d);
                Model::eval(self, &mut p);
                true
            };
            return solver.integrate(rhs, t0, t1, x);
        }
        if let (Some(work), None, None) = (exact.as_deref_mut(), ramps, provider.as_ref()) {
            // The Co-Simulation case of a model with exact states: held inputs again, the
            // exact states written into a copy of the stage's x.
            work.anchor(self, t1);
            let work = &*work;
            let rhs = |t: f64, x: &mut [f64], dx: &mut [f64]| {
                work.stage(self, (t, t1), x);
                let mut p = Point::new(t, x, dx, None, &mut no_outputs, v, io, Need::Derivatives)
                    .with_discrete(d);
                Model::eval(self, &mut p);
                true
            };
            let r = solver.integrate_staged(rhs, t0, t1, x);
            work.finish(self, reached(&r, t1), t1, x);
            return r;
        }
        if let Some(work) = exact.as_deref_mut() {
            work.anchor(self, t1);
        }
        let rhs = |t: f64, x: &mut [f64], dx: &mut [f64]| {
            let u: Option<&[f64]> = match (provider.as_mut(), ramps) {
                (Some(give), _) => {
                    if !give(t, u) {
                        return false;
                    }
                    Some(u)
                }
                (None, Some((slopes, since))) => {
                    for (((ui, vr), s), tk) in u.iter_mut().zip(vrs).zip(slopes).zip(since) {
                        *ui = v.real_at(*vr) + s * (t - tk);
                    }
                    Some(u)
                }
                (None, None) => None,
            };
            if let Some(work) = exact.as_deref() {
                work.stage(self, (t, t1), x);
            }
            let mut p =
                Point::new(t, x, dx, u, &mut no_outputs, v, io, Need::Derivatives).with_discrete(d);
            Model::eval(self, &mut p);
            true
        };
        let r = solver.integrate_staged(rhs, t0, t1, x);
        if let Some(work) = exact {
            work.finish(self, reached(&r, t1), t1, x);
        }
        r
    }
}

/// The time an integration to `t1` reached.
fn reached(r: &Result<(), ode::Failure>, t1: f64) -> f64 {
    match r {
        Ok(()) => t1,
        Err(f) => f.last_good_time(),
    }
}

mod bind;
mod point;
pub use bind::{Bind, Export, Exported, Factory, described, described_model};
pub use point::{IoMap, Need, Point, Sample, Scalar, Values};
