//! What a model's equations read and write: the values of all variables, where the Real
//! inputs and outputs sit, one evaluation point (generic over the scalar) and one sample of
//! a sampled model.

use crate::table::{BooleanRef, IntegerRef, RealRef};
use crate::variables::ModelInfo;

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
        crate::instance::persist::Persist::copy_from(self, source);
    }
}

impl Values {
    /// The Real `r` (NaN if the table has no such Real).
    #[inline]
    pub fn r(&self, r: RealRef) -> f64 {
        self.real_at(r.vr())
    }
    /// The Integer `i` (0 if the table has no such Integer).
    #[inline]
    pub fn i(&self, i: IntegerRef) -> i32 {
        self.integer.get(i.vr() as usize).copied().unwrap_or(0)
    }
    /// The Boolean `b` (false if the table has no such Boolean).
    #[inline]
    pub fn b(&self, b: BooleanRef) -> bool {
        self.boolean.get(b.vr() as usize).copied().unwrap_or(false)
    }
    /// The Real numbered `vr` (NaN if there is none): for the layer, which reads by the
    /// numbers an importer passes.
    #[inline]
    pub fn real_at(&self, vr: u32) -> f64 {
        self.real.get(vr as usize).copied().unwrap_or(f64::NAN)
    }
    /// Set the Real numbered `vr` (ignored if there is none).
    #[inline]
    pub fn set_real_at(&mut self, vr: u32, v: f64) {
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

/// The number type a model's equations are written in: f64 to simulate, a num-dual dual
/// number for exact forward-mode derivatives of the same code.
pub trait Scalar: num_dual::DualNum<Primitive = f64> + Copy {}
impl<T: num_dual::DualNum<Primitive = f64> + Copy> Scalar for T {}

/// Where the Real inputs and outputs sit in an evaluation's arrays: built once per model
/// from the declarations (value reference -> position in table order).
#[derive(Debug, Clone, Default)]
pub struct IoMap {
    /// Per Real value reference: its position among the inputs / outputs, or NONE.
    input_of: Vec<u32>,
    output_of: Vec<u32>,
}

const NONE: u32 = u32::MAX;

impl IoMap {
    /// From the Real inputs and outputs in table order, for `n_real` Real references.
    pub fn new(inputs: &[u32], outputs: &[u32], n_real: usize) -> IoMap {
        let pos = |vrs: &[u32]| {
            let mut m = vec![NONE; n_real];
            for (j, vr) in vrs.iter().enumerate() {
                if let Some(s) = m.get_mut(*vr as usize) {
                    *s = j as u32;
                }
            }
            m
        };
        IoMap {
            input_of: pos(inputs),
            output_of: pos(outputs),
        }
    }
    /// The position of Real `vr` among the inputs, if it is one.
    #[inline]
    pub fn input(&self, vr: u32) -> Option<usize> {
        let j = self.input_of.get(vr as usize).copied().unwrap_or(NONE);
        (j != NONE).then_some(j as usize)
    }
    /// The position of Real `vr` among the outputs, if it is one.
    #[inline]
    pub fn output(&self, vr: u32) -> Option<usize> {
        let j = self.output_of.get(vr as usize).copied().unwrap_or(NONE);
        (j != NONE).then_some(j as usize)
    }
}

/// What an evaluation must produce.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Need {
    /// dx/dt only (the integrator's right-hand side).
    Derivatives,
    /// The outputs only (a read of the outputs between steps).
    Outputs,
    /// dx/dt and the outputs (the dual evaluations of exact derivatives).
    All,
}

/// One evaluation point of a model, generic over the scalar: the model reads the states,
/// inputs and parameters and writes the state derivatives and the outputs, each variable
/// by its value reference (never by its position in the table).
pub struct Point<'a, S> {
    t: S,
    x: &'a [S],
    dx: &'a mut [S],
    /// The Real inputs in table order (positions from `io`); None: they are their stored
    /// values (held inputs in f64, read without a copy).
    u: Option<&'a [S]>,
    /// The Real outputs in table order.
    y: &'a mut [S],
    values: Vals<'a>,
    io: &'a IoMap,
    need: Need,
    /// The discrete state of a sampled model (what its last sample computed): constants
    /// of the evaluation.
    d: &'a [f64],
}

impl<'a, S: Scalar> Point<'a, S> {
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    pub fn new(
        t: S,
        x: &'a [S],
        dx: &'a mut [S],
        u: Option<&'a [S]>,
        y: &'a mut [S],
        values: &'a Values,
        io: &'a IoMap,
        need: Need,
    ) -> Self {
        Point {
            t,
            x,
            dx,
            u,
            y,
            values: Vals::Shared(values),
            io,
            need,
            d: &[],
        }
    }
    /// The point with the discrete state `d` of a sampled model.
    #[inline(always)]
    pub fn with_discrete(mut self, d: &'a [f64]) -> Self {
        self.d = d;
        self
    }
    /// The discrete state (see [`Model::sample`]); empty for a continuous model.
    #[inline(always)]
    pub fn discrete(&self) -> &[f64] {
        self.d
    }
    /// Time.
    #[inline]
    pub fn t(&self) -> S {
        self.t
    }
    /// The continuous states, in the order of the table's state blocks.
    #[inline]
    pub fn x(&self) -> &[S] {
        self.x
    }
    /// The states and their derivatives to write, at once (for equations on slices).
    #[inline(always)]
    pub fn x_dx(&mut self) -> (&[S], &mut [S]) {
        (self.x, self.dx)
    }
    /// The Real input `r` (NaN if `r` is not an input).
    #[inline(always)]
    pub fn input(&self, r: RealRef) -> S {
        let vr = r.vr();
        let Some(u) = self.u else {
            return S::from(self.values.real_at(vr));
        };
        // One load and one bounds check: NONE is past the end of u.
        let j = self.io.input_of.get(vr as usize).copied().unwrap_or(NONE);
        match u.get(j as usize) {
            Some(u) => *u,
            None => S::from(f64::NAN),
        }
    }
    /// The parameter (or any stored Real) `r`: a constant of the evaluation.
    #[inline]
    pub fn param(&self, r: RealRef) -> f64 {
        self.values.real_at(r.vr())
    }
    /// Whether the outputs are wanted.
    #[inline]
    pub fn wants_outputs(&self) -> bool {
        self.need != Need::Derivatives
    }
    /// Whether dx/dt is wanted (when not, what is written to it is not read).
    #[inline]
    pub fn wants_derivatives(&self) -> bool {
        self.need != Need::Outputs
    }
    /// Set the Real output `vr` (ignored when outputs are not wanted). Outputs that are
    /// continuous states are the layer's to fill.
    #[inline]
    pub fn output(&mut self, r: RealRef, v: S) {
        let vr = r.vr();
        if let Vals::Exclusive(store) = &mut self.values {
            // An f64 point that stores its outputs by reference (v.re() is v).
            store.set_real_at(vr, v.re());
            return;
        }
        if let Some(y) = self.io.output(vr).and_then(|j| self.y.get_mut(j)) {
            *y = v;
        }
    }
}

impl<'a> Point<'a, f64> {
    /// An f64 point of held inputs that reads the inputs and parameters from `values` and
    /// stores the outputs into them by value reference (no copy through an output array).
    pub fn storing(
        t: f64,
        x: &'a [f64],
        dx: &'a mut [f64],
        values: &'a mut Values,
        io: &'a IoMap,
    ) -> Self {
        Point {
            t,
            x,
            dx,
            u: None,
            y: &mut [],
            values: Vals::Exclusive(values),
            io,
            need: Need::Outputs,
            d: &[],
        }
    }
}

/// The values a point reads parameters (and held inputs) from; exclusive when it stores
/// its f64 outputs into them too.
enum Vals<'a> {
    Shared(&'a Values),
    Exclusive(&'a mut Values),
}

impl Vals<'_> {
    #[inline(always)]
    fn real_at(&self, vr: u32) -> f64 {
        match self {
            Vals::Shared(v) => v.real_at(vr),
            Vals::Exclusive(v) => v.real_at(vr),
        }
    }
}

/// One sample of a sampled model ([`Model::sample`]).
pub struct Sample<'a> {
    /// The sample's index, counted from 0 at the start time.
    pub k: u64,
    pub t: f64,
    /// The continuous states.
    pub x: &'a [f64],
    /// The discrete state to write (it holds the previous sample's).
    pub d: &'a mut [f64],
    u: &'a [f64],
    values: &'a Values,
    io: &'a IoMap,
}

impl<'a> Sample<'a> {
    /// A sample with the Real inputs `u` (table order) at time `t`.
    pub fn new(
        (k, t): (u64, f64),
        x: &'a [f64],
        u: &'a [f64],
        d: &'a mut [f64],
        values: &'a Values,
        io: &'a IoMap,
    ) -> Self {
        Sample {
            k,
            t,
            x,
            d,
            u,
            values,
            io,
        }
    }
    /// The Real input `r` at the sample (NaN if `r` is not an input).
    pub fn input(&self, r: RealRef) -> f64 {
        (self.io.input(r.vr()).and_then(|j| self.u.get(j)))
            .copied()
            .unwrap_or(f64::NAN)
    }
    /// A parameter.
    pub fn param(&self, r: RealRef) -> f64 {
        self.values.r(r)
    }
}
