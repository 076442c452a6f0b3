//! Getting and setting variable values (FMI 2.0 sections 2.1.7, 3.2.3, 4.2.4): the lazy
//! outputs, the per-variable set rules and the range checks of the variable table.
use super::{Instance, Slot, Status, set};
use crate::model::Check;
use crate::state_machine::State;
use crate::sys;
use crate::variables::{Causality, Initial, VarKind, Variability, Variable};

impl Instance {
    // ---- getters --------------------------------------------------------------------

    pub(super) fn refresh_outputs(&mut self) -> Result<(), Status> {
        self.ensure_model()?;
        if !self.outputs_valid {
            if let Some(m) = self.model.as_deref() {
                m.outputs(self.t, &self.x, &mut self.values);
            }
            self.outputs_valid = true;
        }
        Ok(())
    }

    pub(super) fn refresh_derivatives(&mut self) -> Result<(), Status> {
        self.ensure_model()?;
        if !self.derivs_valid {
            if let Some(m) = self.model.as_deref() {
                m.derivatives(self.t, &self.x, &self.values, &mut self.dx);
            }
            self.derivs_valid = true;
        }
        Ok(())
    }

    pub(super) fn unknown_vr(&mut self, ty: &str, vr: u32) -> Status {
        self.report(
            Status::Error,
            &format!("unknown value reference {vr} for a variable of type {ty}"),
        )
    }

    pub(super) fn var_name(&self, idx: usize) -> &str {
        self.info
            .variables
            .get(idx)
            .map_or("?", |v| v.name.as_str())
    }

    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Status {
        if let Err(s) = self.refresh_outputs() {
            return s;
        }
        let mut need_der = false;
        for vr in vrs {
            match self.slots.get(*vr as usize) {
                None => return self.unknown_vr("Real", *vr),
                Some(Slot::Derivative(_)) => need_der = true,
                _ => {}
            }
        }
        if need_der && let Err(s) = self.refresh_derivatives() {
            return s;
        }
        for (vr, o) in vrs.iter().zip(out.iter_mut()) {
            *o = match self.slots.get(*vr as usize) {
                Some(Slot::State(k)) => self.x.get(*k).copied().unwrap_or(f64::NAN),
                Some(Slot::Derivative(k)) => self.dx.get(*k).copied().unwrap_or(f64::NAN),
                _ => self.values.r(*vr),
            };
        }
        Status::Ok
    }

    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Status {
        for (vr, o) in vrs.iter().zip(out.iter_mut()) {
            match self.values.integer.get(*vr as usize) {
                Some(v) => *o = *v,
                None => return self.unknown_vr("Integer", *vr),
            }
        }
        Status::Ok
    }

    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [sys::fmi2Boolean]) -> Status {
        for (vr, o) in vrs.iter().zip(out.iter_mut()) {
            match self.values.boolean.get(*vr as usize) {
                Some(v) => *o = sys::fmi2Boolean::from(*v),
                None => return self.unknown_vr("Boolean", *vr),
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
        match self.state {
            State::Instantiated | State::InitializationMode => Ok(()),
            State::StepComplete | State::EventMode => {
                if is_input || v.variability == Variability::Tunable {
                    Ok(())
                } else {
                    Err(format!(
                        "{name} is a fixed parameter: it can only be set before fmi2ExitInitializationMode \
                         (FMI 2.0 sections 3.2.3 and 4.2.4); only inputs and tunable parameters can be set now"
                    ))
                }
            }
            State::ContinuousTimeMode => {
                if is_input && v.variability == Variability::Continuous {
                    Ok(())
                } else {
                    Err(format!(
                        "{name}: only continuous inputs can be set in continuous-time mode (FMI 2.0 section 3.2.3)"
                    ))
                }
            }
            s => Err(format!("no variable can be set in state {s:?}")),
        }
    }

    /// Does `vrs` (of the type whose table is `table`) name a parameter?
    pub(super) fn any_parameter(&self, table: &[usize], vrs: &[u32]) -> bool {
        vrs.iter().any(|vr| {
            table
                .get(*vr as usize)
                .and_then(|i| self.info.variables.get(*i))
                .is_some_and(|v| v.causality == Causality::Parameter)
        })
    }

    pub(super) fn after_set(&mut self, param_changed: bool) -> Status {
        self.outputs_valid = false;
        self.derivs_valid = false;
        if param_changed {
            self.model_dirty = true;
            if !self.initializing() {
                // A tunable parameter changed while simulating: check it now.
                if let Err(s) = self.ensure_model() {
                    return s;
                }
            }
        }
        Status::Ok
    }

    /// The table index of the `ty` variable `vr`, if it exists and may be set now; the
    /// one lookup and rule of every fmi2Set* call.
    fn settable_index(&mut self, ty: Ty, vr: u32) -> Result<usize, Status> {
        let table = match ty {
            Ty::Real => &self.real_var,
            Ty::Integer => &self.int_var,
            Ty::Boolean => &self.bool_var,
        };
        let Some(var) = table
            .get(vr as usize)
            .copied()
            .and_then(|i| self.info.variables.get(i).map(|v| (i, v)))
        else {
            return Err(self.unknown_vr(ty.name(), vr));
        };
        let (idx, var) = var;
        match self.settable(var) {
            Ok(()) => Ok(idx),
            Err(e) => Err(self.report(Status::Error, &format!("fmi2Set{}: {e}", ty.name()))),
        }
    }

    fn refuse_value(
        &mut self,
        ty: Ty,
        idx: usize,
        val: impl core::fmt::Display,
        why: &str,
    ) -> Status {
        let msg = format!(
            "fmi2Set{}: {} = {val} refused: {why}",
            ty.name(),
            self.var_name(idx)
        );
        self.report(Status::Discard, &msg)
    }

    pub fn set_real(&mut self, vrs: &[u32], vals: &[f64]) -> Status {
        let mut warning = None;
        // Check everything first, so that a refused call changes nothing.
        for (vr, val) in vrs.iter().zip(vals) {
            let idx = match self.settable_index(Ty::Real, *vr) {
                Ok(i) => i,
                Err(s) => return s,
            };
            if !val.is_finite() {
                return self.refuse_value(Ty::Real, idx, val, "the value must be finite");
            }
            let range = self.info.variables.get(idx).map(|v| v.check_range(*val));
            if let Some(Err(range)) = range {
                return self.refuse_value(
                    Ty::Real,
                    idx,
                    val,
                    &format!("outside its range {range}"),
                );
            }
            match self.factory.check_real(*vr, *val, &self.values) {
                Check::Ok => {}
                Check::Warn(w) => warning = Some(w),
                Check::Refuse(e) => {
                    return self.report(Status::Discard, &format!("fmi2SetReal: {e}"));
                }
            }
        }
        let param = self.any_parameter(&self.real_var, vrs);
        for (vr, val) in vrs.iter().zip(vals) {
            self.values.set_r(*vr, *val);
            // A new value without a new derivative is held over the next step.
            if let Some(j) = self.input_index(*vr) {
                set(&mut self.input_slopes, j, 0.0);
            }
        }
        match (self.after_set(param), warning) {
            (Status::Ok, Some(w)) => self.report(Status::Warning, &format!("fmi2SetReal: {w}")),
            (s, _) => s,
        }
    }

    pub fn set_integer(&mut self, vrs: &[u32], vals: &[i32]) -> Status {
        for (vr, val) in vrs.iter().zip(vals) {
            let idx = match self.settable_index(Ty::Integer, *vr) {
                Ok(i) => i,
                Err(s) => return s,
            };
            if let Some(VarKind::Integer { min, max, .. }) =
                self.info.variables.get(idx).map(|v| &v.kind)
                && (min.is_some_and(|m| *val < m) || max.is_some_and(|m| *val > m))
            {
                let why = format!(
                    "outside its range [{}, {}]",
                    min.unwrap_or(i32::MIN),
                    max.unwrap_or(i32::MAX)
                );
                return self.refuse_value(Ty::Integer, idx, val, &why);
            }
        }
        for (vr, val) in vrs.iter().zip(vals) {
            set(&mut self.values.integer, *vr as usize, *val);
        }
        self.after_set(self.any_parameter(&self.int_var, vrs))
    }

    pub fn set_boolean(&mut self, vrs: &[u32], vals: &[sys::fmi2Boolean]) -> Status {
        for vr in vrs {
            if let Err(s) = self.settable_index(Ty::Boolean, *vr) {
                return s;
            }
        }
        for (vr, val) in vrs.iter().zip(vals) {
            set(&mut self.values.boolean, *vr as usize, *val != 0);
        }
        self.after_set(self.any_parameter(&self.bool_var, vrs))
    }

    pub fn set_string(&mut self, vrs: &[u32]) -> Status {
        match vrs.first() {
            Some(vr) => self.unknown_vr("String", *vr),
            None => Status::Ok,
        }
    }
}

/// The value types of the set calls.
#[derive(Debug, Clone, Copy)]
enum Ty {
    Real,
    Integer,
    Boolean,
}

impl Ty {
    fn name(self) -> &'static str {
        match self {
            Ty::Real => "Real",
            Ty::Integer => "Integer",
            Ty::Boolean => "Boolean",
        }
    }
}
