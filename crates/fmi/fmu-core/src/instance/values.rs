//! Getting and setting variable values (FMI 2.0 sections 2.1.7, 3.2.3, 4.2.4): the lazy
//! outputs, the per-variable set rules and the range checks of the variable table.
use super::parts::set;
use super::{Instance, Slot, Status};
use crate::model::{Check, Need, Point, Values};
use crate::state::{Dialect, Num, State};
use crate::variables::{Causality, Initial, VarKind, Variability, Variable};

impl Instance {
    // ---- getters --------------------------------------------------------------------

    #[cfg_attr(target_os = "linux", unsafe(link_section = ".text.hot"))]
    pub(super) fn refresh_outputs(&mut self) -> Result<(), Status> {
        self.ensure_model()?;
        self.sync_sample();
        if !self.cache.outputs_valid {
            self.eval_here(Need::Outputs);
        }
        Ok(())
    }

    pub(super) fn refresh_derivatives(&mut self) -> Result<(), Status> {
        self.ensure_model()?;
        self.sync_sample();
        if !self.cache.derivs_valid {
            self.eval_here(Need::Derivatives);
        }
        Ok(())
    }

    /// The Real input at position `j` now: its value, continued along its ramp when it
    /// has an input derivative.
    pub(super) fn input_now(&self, j: usize) -> f64 {
        let vr = self.layout.real_inputs.get(j).copied().unwrap_or(u32::MAX);
        let base = self.live.values.real_at(vr);
        match (self.live.input_slopes.get(j), self.live.input_since.get(j)) {
            (Some(s), Some(since)) if *s != 0.0 => base + s * (self.live.t - since),
            _ => base,
        }
    }

    /// Evaluate the built model at the current point in f64: dx/dt into the cache and the
    /// outputs into the values, as `need` asks.
    #[cfg_attr(target_os = "linux", unsafe(link_section = ".text.hot"))]
    pub(super) fn eval_here(&mut self, need: Need) {
        let live = &self.live;
        // Held inputs are read where they are stored; ramps are evaluated now.
        let ramped = live.input_slopes.iter().any(|s| *s != 0.0);
        if ramped {
            let ramps = live.input_slopes.iter().zip(&live.input_since);
            let inputs = self.cache.u.iter_mut().zip(&self.layout.real_inputs);
            for ((u, vr), (s, since)) in inputs.zip(ramps) {
                *u = live.values.real_at(*vr) + s * (live.t - since);
            }
        }
        let Some(m) = self.built.model.as_deref() else {
            return;
        };
        if need == Need::Outputs && !ramped {
            // Held inputs: the outputs go straight into the values.
            let mut p = Point::storing(
                self.live.t,
                &self.live.x,
                &mut self.cache.dx,
                &mut self.live.values,
                &self.layout.io,
            )
            .with_discrete(&self.live.discrete);
            m.eval_f64(&mut p);
            self.cache.outputs_valid = true;
            return;
        }
        let mut p = Point::new(
            self.live.t,
            &self.live.x,
            &mut self.cache.dx,
            ramped.then_some(self.cache.u.as_slice()),
            &mut self.cache.y,
            &self.live.values,
            &self.layout.io,
            need,
        )
        .with_discrete(&self.live.discrete);
        m.eval_f64(&mut p);
        if need != Need::Outputs {
            self.cache.derivs_valid = true;
        }
        if need != Need::Derivatives {
            for (j, vr) in &self.layout.stored_outputs {
                if let Some(y) = self.cache.y.get(*j) {
                    self.live.values.set_real_at(*vr, *y);
                }
            }
            self.cache.outputs_valid = true;
        }
    }

    pub(super) fn unknown_vr(&mut self, ty: &str, vr: u32) -> Status {
        self.refuse(Status::Error, || {
            format!("unknown value reference {vr} for a variable of type {ty}")
        })
    }

    pub(super) fn var_name(&self, idx: usize) -> &str {
        self.info
            .variables
            .get(idx)
            .map_or("?", |v| v.name.as_str())
    }

    #[cfg_attr(target_os = "linux", unsafe(link_section = ".text.hot"))]
    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Status {
        if self.live.state == State::Instantiated {
            return self.get_real_before_initialization(vrs, out);
        }
        if let Err(s) = self.refresh_outputs() {
            return s;
        }
        let mut need_der = false;
        for vr in vrs {
            match self.layout.slots.get(*vr as usize) {
                None => return self.unknown_vr("Real", *vr),
                Some(Slot::Derivative(_)) => need_der = true,
                _ => {}
            }
        }
        if need_der && let Err(s) = self.refresh_derivatives() {
            return s;
        }
        let mut finite = true;
        for (vr, o) in vrs.iter().zip(out.iter_mut()) {
            *o = match self.layout.slots.get(*vr as usize) {
                Some(Slot::State(k)) => self.live.x.get(*k).copied().unwrap_or(f64::NAN),
                Some(Slot::Derivative(k)) => self.cache.dx.get(*k).copied().unwrap_or(f64::NAN),
                Some(Slot::Input(j)) => self.input_now(*j),
                _ => self.live.values.real_at(*vr),
            };
            finite &= o.is_finite();
        }
        if !finite && let Some(bad) = self.non_finite("", vrs, out) {
            return bad;
        }
        Status::Ok
    }

    /// A value read that is not finite is never returned with OK: fmi2Discard /
    /// fmi3Discard naming it and the input that is largest in magnitude (where the
    /// equations overflow). None if every value is finite.
    #[cold]
    pub(super) fn non_finite(&self, what: &str, vrs: &[u32], vals: &[f64]) -> Option<Status> {
        let (vr, v) = vrs.iter().zip(vals).find(|(_, v)| !v.is_finite())?;
        let name = self.real_variable(*vr).map_or("?", |v| v.name.as_str());
        let largest = (0..self.layout.real_inputs.len())
            .map(|j| (j, self.input_now(j)))
            .max_by(|a, b| a.1.abs().total_cmp(&b.1.abs()));
        let culprit = match largest {
            Some((j, u)) => {
                let input = self
                    .layout
                    .real_inputs
                    .get(j)
                    .and_then(|vr| self.real_variable(*vr));
                format!(
                    "; the largest input is {} = {}: inputs this large make the equations overflow",
                    input.map_or("?", |v| v.name.as_str()),
                    Num(u)
                )
            }
            None => String::new(),
        };
        let of = if what.is_empty() {
            String::new()
        } else {
            format!("{what} ")
        };
        let msg = format!(
            "{of}{name} is {} at t = {}, not a finite number{culprit}; the call is discarded",
            Num(*v),
            Num(self.live.t)
        );
        Some(self.report(Status::Discard, &msg))
    }

    /// Before initialization (FMI 3.0 section 2.3.2 allows the getters in Instantiated):
    /// the value of each variable that has a start value, as it is now (its start, or
    /// what was set); nothing is evaluated. A variable computed only from Initialization
    /// Mode on has no value yet, and is refused by name.
    #[cold]
    fn get_real_before_initialization(&mut self, vrs: &[u32], out: &mut [f64]) -> Status {
        for (vr, o) in vrs.iter().zip(out.iter_mut()) {
            let Some(var) = self.real_variable(*vr) else {
                return self.unknown_vr("Real", *vr);
            };
            if !matches!(var.kind, VarKind::Real { start: Some(_), .. }) {
                let msg = format!(
                    "{} has no start value: it is computed from Initialization Mode on, so it \
                     has no value in Instantiated",
                    var.name
                );
                return self.report(Status::Error, &msg);
            }
            *o = self.live.values.real_at(*vr);
        }
        Status::Ok
    }

    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Status {
        self.get_values::<i32, i32>(vrs, out)
    }

    /// Booleans in the C type of the FMI version (fmi2Boolean is an int, fmi3Boolean a bool).
    pub fn get_boolean<C: Repr<bool>>(&mut self, vrs: &[u32], out: &mut [C]) -> Status {
        self.get_values::<bool, C>(vrs, out)
    }

    /// The stored values of type `T` (Reals have their own path: states, derivatives and
    /// lazily computed outputs).
    fn get_values<T: StoredType, C: Repr<T>>(&mut self, vrs: &[u32], out: &mut [C]) -> Status {
        for (vr, o) in vrs.iter().zip(out.iter_mut()) {
            match T::stored(&self.live.values).get(*vr as usize) {
                Some(v) => *o = C::from_value(*v),
                None => return self.unknown_vr(T::NAME, *vr),
            }
        }
        Status::Ok
    }

    /// This layer's models have no String variables: any value reference is unknown.
    pub fn get_string(&mut self, vrs: &[u32]) -> Status {
        match vrs.first() {
            Some(vr) => self.unknown_vr("String", *vr),
            None => Status::Ok,
        }
    }

    // ---- setters --------------------------------------------------------------------

    /// The per-variable rule of sections 3.2.3 and 4.2.4: may `v` be set now?
    pub fn settable(&self, v: &Variable) -> Result<(), String> {
        set_rule(v, self.live.state, self.dialect)
    }

    pub(super) fn after_set(&mut self, param_changed: bool) -> Status {
        self.cache.invalidate();
        if param_changed {
            self.built.dirty = true;
            if !self.initializing() {
                // A tunable parameter changed while simulating: check it now.
                if let Err(s) = self.ensure_model() {
                    return s;
                }
            }
        }
        Status::Ok
    }

    /// The table index of the `T` variable `vr`, if it exists and may be set now; the
    /// one lookup and rule of every fmi2Set* call.
    fn settable_index<T: ValueType>(&mut self, vr: u32) -> Result<usize, Status> {
        let Some(var) = T::variables(self)
            .get(vr as usize)
            .copied()
            .and_then(|i| self.info.variables.get(i).map(|v| (i, v)))
        else {
            return Err(self.unknown_vr(T::NAME, vr));
        };
        let (idx, var) = var;
        // The rule, precomputed per state (Layout::settable_in); its text only when refused.
        let mask = self.layout.settable_in.get(idx).copied().unwrap_or(0);
        if mask & state_bit(self.live.state) != 0 {
            return Ok(idx);
        }
        match self.settable(var) {
            Ok(()) => Ok(idx),
            Err(e) => Err(self.refuse(Status::Error, || e)),
        }
    }

    /// Every fmi2Set* call: check every value first (the variable may be set now, the
    /// value is allowed, the model's cross-variable rule), so that a refused call changes
    /// nothing; then store them all. `Err` if refused, else the status after the set.
    fn set_values<T: ValueType, C: Repr<T>>(
        &mut self,
        vrs: &[u32],
        vals: &[C],
    ) -> Result<Status, Status> {
        let mut warning = None;
        let mut param = false;
        for (vr, c) in vrs.iter().zip(vals) {
            let idx = self.settable_index::<T>(*vr)?;
            let val = C::value(*c);
            let var = self.info.variables.get(idx);
            param |= var.is_some_and(|v| v.causality == Causality::Parameter);
            if let Some(Err(why)) = var.map(|v| T::check(v, val)) {
                let name = self.var_name(idx);
                return Err(
                    self.refuse(Status::Discard, || format!("{name} = {val} refused: {why}"))
                );
            }
            match T::model_check(self, *vr, val) {
                Check::Ok => {}
                Check::Warn(w) => warning = Some(w),
                Check::Refuse(e) => return Err(self.refuse(Status::Discard, || e)),
            }
        }
        for (vr, c) in vrs.iter().zip(vals) {
            set(
                T::stored_mut(&mut self.live.values),
                *vr as usize,
                C::value(*c),
            );
        }
        Ok(match (self.after_set(param), warning) {
            (Status::Ok, Some(w)) => self.report(Status::Warning, &w),
            (s, _) => s,
        })
    }

    #[cfg_attr(target_os = "linux", unsafe(link_section = ".text.hot"))]
    pub fn set_real(&mut self, vrs: &[u32], vals: &[f64]) -> Status {
        let status = self.set_values::<f64, f64>(vrs, vals);
        if status.is_ok() {
            // A new value without a new derivative is held from now on.
            for vr in vrs {
                if let Some(j) = self.input_index(*vr) {
                    set(&mut self.live.input_slopes, j, 0.0);
                    set(&mut self.live.input_since, j, self.live.t);
                }
            }
        }
        status.unwrap_or_else(|s| s)
    }

    /// Store `u` (by Real input position) as the inputs' values, held from now on: what the
    /// importer set last during a step (FMI 3.0 Intermediate Update) stays set after it.
    pub fn hold_inputs(&mut self, u: &[f64]) -> Status {
        let vrs = core::mem::take(&mut self.layout.real_inputs);
        let n = u.len().min(vrs.len());
        let s = self.set_real(vrs.get(..n).unwrap_or(&[]), u.get(..n).unwrap_or(&[]));
        self.layout.real_inputs = vrs;
        s
    }

    pub fn set_integer(&mut self, vrs: &[u32], vals: &[i32]) -> Status {
        self.set_values::<i32, i32>(vrs, vals).unwrap_or_else(|s| s)
    }

    pub fn set_boolean<C: Repr<bool>>(&mut self, vrs: &[u32], vals: &[C]) -> Status {
        self.set_values::<bool, C>(vrs, vals).unwrap_or_else(|s| s)
    }

    pub fn set_string(&mut self, vrs: &[u32]) -> Status {
        match vrs.first() {
            Some(vr) => self.unknown_vr("String", *vr),
            None => Status::Ok,
        }
    }
}

/// How a C ABI passes a value of type `T` (fmi2Boolean is an int, fmi3Boolean a bool).
pub trait Repr<T>: Copy {
    fn value(self) -> T;
    fn from_value(v: T) -> Self;
}

impl<T: Copy> Repr<T> for T {
    fn value(self) -> T {
        self
    }
    fn from_value(v: T) -> T {
        v
    }
}

impl Repr<bool> for i32 {
    fn value(self) -> bool {
        self != 0
    }
    fn from_value(v: bool) -> i32 {
        i32::from(v)
    }
}

/// A variable type of the get and set calls: where its values are stored and what a set
/// must check beyond the per-variable rule.
trait ValueType: Copy + core::fmt::Display {
    const NAME: &'static str;
    fn stored_mut(v: &mut Values) -> &mut [Self];
    /// The table index of each value reference of this type.
    fn variables(i: &Instance) -> &[usize];
    /// The value's own rule (the variable's range): `Err` says why it is refused.
    fn check(_v: &Variable, _value: Self) -> Result<(), String> {
        Ok(())
    }
    /// The model's rule that joins variables (Reals only).
    fn model_check(_i: &Instance, _vr: u32, _value: Self) -> Check {
        Check::Ok
    }
}

impl ValueType for f64 {
    const NAME: &'static str = "Real";
    fn stored_mut(v: &mut Values) -> &mut [f64] {
        &mut v.real
    }
    fn variables(i: &Instance) -> &[usize] {
        &i.layout.real_var
    }
    #[cfg_attr(target_os = "linux", unsafe(link_section = ".text.hot"))]
    fn check(v: &Variable, value: f64) -> Result<(), String> {
        if !value.is_finite() {
            return Err("the value must be finite".into());
        }
        v.check_range(value)
            .map_err(|range| format!("outside its range {range}"))
    }
    fn model_check(i: &Instance, vr: u32, value: f64) -> Check {
        i.factory.check_real(vr, value, &i.live.values)
    }
}

impl ValueType for i32 {
    const NAME: &'static str = "Integer";
    fn stored_mut(v: &mut Values) -> &mut [i32] {
        &mut v.integer
    }
    fn variables(i: &Instance) -> &[usize] {
        &i.layout.int_var
    }
    fn check(v: &Variable, value: i32) -> Result<(), String> {
        v.check_integer_range(value)
            .map_err(|range| format!("outside its range {range}"))
    }
}

impl ValueType for bool {
    const NAME: &'static str = "Boolean";
    fn stored_mut(v: &mut Values) -> &mut [bool] {
        &mut v.boolean
    }
    fn variables(i: &Instance) -> &[usize] {
        &i.layout.bool_var
    }
}

/// A type whose get reads the stored values alone (a Real has its own path in get_real:
/// states, derivatives, inputs along their ramps, lazily computed outputs).
trait StoredType: ValueType {
    fn stored(v: &Values) -> &[Self];
}

impl StoredType for i32 {
    fn stored(v: &Values) -> &[i32] {
        &v.integer
    }
}

impl StoredType for bool {
    fn stored(v: &Values) -> &[bool] {
        &v.boolean
    }
}

/// The per-variable rule of sections 3.2.3 and 4.2.4: may `v` be set in `state`? `Err`
/// says why not, in the terms of `dialect`. Out of line: a set that is allowed asks the
/// precomputed mask (Layout::settable_in), not this.
#[inline(never)]
pub(super) fn set_rule(v: &Variable, state: State, dialect: &Dialect) -> Result<(), String> {
    let name = &v.name;
    if v.variability == Variability::Constant {
        return Err(format!("{name} is a constant and cannot be set"));
    }
    let is_param = v.causality == Causality::Parameter;
    let is_input = v.causality == Causality::Input;
    let has_start = matches!(v.initial, Some(Initial::Exact) | Some(Initial::Approx));
    if !(is_input || (is_param && has_start)) {
        return Err(format!(
            "{name} has causality {:?}: only inputs and parameters can be set",
            v.causality
        ));
    }
    match state {
        State::Instantiated | State::InitializationMode => Ok(()),
        State::StepComplete | State::StepMode | State::EventMode => {
            if is_input || v.variability == Variability::Tunable {
                Ok(())
            } else {
                Err(format!(
                    "{name} is a fixed parameter: it can only be set before {} \
                     ({}); only inputs and tunable parameters can be set now",
                    dialect.exit_initialization, dialect.standard
                ))
            }
        }
        State::ContinuousTimeMode => {
            if is_input && v.variability == Variability::Continuous {
                Ok(())
            } else {
                Err(format!(
                    "{name}: only continuous inputs can be set in Continuous-Time Mode ({})",
                    dialect.standard
                ))
            }
        }
        s => Err(format!("no variable can be set in state {s:?}")),
    }
}

/// The bit of `state` in a mask of states.
pub(super) fn state_bit(state: State) -> u16 {
    1 << state as u16
}

/// The states in which `v` may be set, as a mask of [`state_bit`]s.
pub(super) fn settable_in(v: &Variable, dialect: &Dialect) -> u16 {
    (State::ALL.iter())
        .filter(|s| set_rule(v, **s, dialect).is_ok())
        .fold(0, |m, s| m | state_bit(*s))
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::{set_rule, settable_in, state_bit};
    use crate::state::{Dialect, State};
    use crate::variables::{Causality, Initial, Variability, Variable};

    static D: Dialect = Dialect {
        standard: "FMI 2.0",
        last_successful_time: "fmi2LastSuccessfulTime",
        exit_initialization: "fmi2ExitInitializationMode",
        directional_flag: "providesDirectionalDerivative",
        discard_restores: false,
    };

    /// The rule of FMI 2.0 sections 3.2.3 and 4.2.4 (and FMI 3.0's for Step Mode), written
    /// out per state in the order of `State::ALL`: Instantiated, Initialization Mode, Event
    /// Mode, Continuous-Time Mode, Step Complete, Step In Progress, Step Failed, Step
    /// Canceled, Terminated, Error, Fatal, Step Mode. (A parameter has initial = exact in
    /// FMI 2.0's table of allowed combinations, so approx is not a row.)
    #[test]
    fn each_kind_of_variable_is_settable_in_the_states_the_standard_lists() {
        let continuous_input = Variable::input("u", 0.0, "");
        let mut discrete_input = Variable::input("ud", 0.0, "");
        discrete_input.variability = Variability::Discrete;
        let fixed = Variable::parameter("p", 1.0, "");
        let tunable = Variable::parameter("q", 1.0, "").tunable();
        let mut calculated = Variable::parameter("c", 1.0, "");
        calculated.causality = Causality::CalculatedParameter;
        calculated.initial = Some(Initial::Calculated);
        let mut no_start = Variable::parameter("n", 1.0, "");
        no_start.initial = Some(Initial::Calculated);
        let mut constant = Variable::parameter("k", 1.0, "");
        constant.variability = Variability::Constant;
        let output = Variable::output("y", "");
        let local = Variable::state("x", "");
        let (t, f) = (true, false);
        #[rustfmt::skip]
        let table: [(&Variable, [bool; 12]); 9] = [
            (&continuous_input, [t, t, t, t, t, f, f, f, f, f, f, t]),
            (&discrete_input,   [t, t, t, f, t, f, f, f, f, f, f, t]),
            (&fixed,            [t, t, f, f, f, f, f, f, f, f, f, f]),
            (&tunable,          [t, t, t, f, t, f, f, f, f, f, f, t]),
            (&calculated,       [f; 12]),
            (&no_start,         [f; 12]),
            (&constant,         [f; 12]),
            (&output,           [f; 12]),
            (&local,            [f; 12]),
        ];
        for (v, row) in table {
            let mask = settable_in(v, &D);
            for (s, want) in State::ALL.iter().zip(row) {
                let got = set_rule(v, *s, &D);
                assert_eq!(got.is_ok(), want, "{} in {s:?}: {got:?}", v.name);
                // The precomputed mask says the same.
                assert_eq!(
                    mask & state_bit(*s) != 0,
                    want,
                    "{} in {s:?}: mask {mask:#x}",
                    v.name
                );
                if let Err(e) = got {
                    assert!(e.contains(&v.name) || e.contains("no variable"), "{e}");
                }
            }
        }
    }

    /// Each refusal says why, in the terms of the dialect.
    #[test]
    fn a_refused_set_says_why() {
        let fixed = Variable::parameter("p", 1.0, "");
        let e = set_rule(&fixed, State::StepComplete, &D).unwrap_err();
        assert!(
            e.contains("p is a fixed parameter")
                && e.contains("before fmi2ExitInitializationMode (FMI 2.0)"),
            "{e}"
        );
        let mut constant = Variable::parameter("k", 1.0, "");
        constant.variability = Variability::Constant;
        let e = set_rule(&constant, State::Instantiated, &D).unwrap_err();
        assert!(e.contains("k is a constant"), "{e}");
        let e = set_rule(&Variable::output("y", ""), State::Instantiated, &D).unwrap_err();
        assert!(e.contains("y has causality Output"), "{e}");
        let tunable = Variable::parameter("q", 1.0, "").tunable();
        let e = set_rule(&tunable, State::ContinuousTimeMode, &D).unwrap_err();
        assert!(e.contains("only continuous inputs"), "{e}");
        let e = set_rule(&tunable, State::Terminated, &D).unwrap_err();
        assert!(
            e.contains("no variable can be set in state Terminated"),
            "{e}"
        );
    }

    /// Every state has its own bit of a mask.
    #[test]
    fn each_state_has_its_own_bit() {
        let bits: Vec<u16> = State::ALL.iter().map(|s| state_bit(*s)).collect();
        for (n, b) in bits.iter().enumerate() {
            assert_eq!(b.count_ones(), 1, "{:?}", State::ALL[n]);
            assert_eq!(bits.iter().filter(|c| *c == b).count(), 1);
        }
    }
}
