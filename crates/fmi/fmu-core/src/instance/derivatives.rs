//! Exact derivatives (FMI 2.0 sections 2.1.9, 4.2.1): directional derivatives of outputs
//! and state derivatives, output derivatives for a Co-Simulation master, and the input
//! derivatives the layer interpolates with over a step. All come from one dual-number
//! evaluation of the model's own equations (`Model::eval` in dual numbers, forward-mode automatic
//! differentiation), never from finite differences.

use super::parts::set;
use super::{Instance, Slot, Status};
use crate::model::{Need, Point};
use num_dual::Dual64;

/// Preallocated dual-number work arrays: states, Real inputs, state derivatives, Real
/// outputs. No call allocates.
pub(super) struct DualWork {
    x: Vec<Dual64>,
    u: Vec<Dual64>,
    dx: Vec<Dual64>,
    y: Vec<Dual64>,
}

impl DualWork {
    pub(super) fn new(n_x: usize, n_u: usize, n_y: usize) -> Self {
        let z = Dual64::from(0.0);
        DualWork {
            x: vec![z; n_x],
            u: vec![z; n_u],
            dx: vec![z; n_x],
            y: vec![z; n_y],
        }
    }
}

impl Instance {
    fn require_exact(&mut self) -> Result<(), Status> {
        if self.info.exact_derivatives {
            return Ok(());
        }
        let msg = format!(
            "not supported: modelDescription.xml declares {}=\"false\" and \
             maxOutputDerivativeOrder=\"0\"",
            self.dialect.directional_flag
        );
        Err(self.report(Status::Error, &msg))
    }

    /// Load the current point into the dual work arrays, with zero dual parts.
    fn load_point(&mut self) {
        for (d, v) in self.cache.dual.x.iter_mut().zip(&self.live.x) {
            *d = Dual64::new(*v, 0.0);
        }
        for j in 0..self.cache.dual.u.len() {
            let u = self.input_now(j);
            if let Some(d) = self.cache.dual.u.get_mut(j) {
                *d = Dual64::new(u, 0.0);
            }
        }
    }

    /// One dual evaluation of the model at the loaded point: dx/dt, the outputs, or both.
    fn eval_dual(&mut self, t: Dual64, need: Need) {
        let Some(m) = self.built.model.as_deref() else {
            return;
        };
        let w = &mut self.cache.dual;
        let mut p = Point::new(
            t,
            &w.x,
            &mut w.dx,
            Some(&w.u),
            &mut w.y,
            &self.live.values,
            &self.layout.io,
            need,
        )
        .with_discrete(&self.live.discrete);
        m.eval_dual(&mut p);
        // The outputs that are states are the states.
        for (j, k) in &self.layout.state_outputs {
            if let (Some(y), Some(x)) = (w.y.get_mut(*j), w.x.get(*k)) {
                *y = *x;
            }
        }
    }

    /// What an evaluation must compute for `unknowns`: a model may compute its outputs and
    /// its derivatives apart (the controllers do), so asking for one only halves the cost.
    fn needed_for(&self, unknowns: &[u32]) -> Need {
        let (mut outputs, mut derivatives) = (false, false);
        for vr in unknowns {
            outputs |= self.output_index(*vr).is_some();
            derivatives |= matches!(
                self.layout.slots.get(*vr as usize),
                Some(Slot::Derivative(_))
            );
        }
        match (outputs, derivatives) {
            (true, true) => Need::All,
            (false, true) => Need::Derivatives,
            _ => Need::Outputs,
        }
    }

    /// fmi2GetDirectionalDerivative: dv_unknown = J dv_known, with J the Jacobian of the
    /// unknowns with respect to the knowns. After initialization (FMI 2.0 section 2.1.9) the
    /// unknowns are the Real outputs and the state derivatives, the knowns the Real inputs
    /// and, in Model Exchange, the continuous states. In Initialization Mode (section 2.2.8,
    /// InitialUnknowns) the unknowns also include the states, and the knowns are the inputs
    /// and the parameters with initial="exact" (see `init_derivatives`).
    pub fn get_directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> Status {
        let s = self.directional_derivative(unknowns, knowns, dv_known, dv_unknown);
        if s <= Status::Warning
            && let Some(bad) = self.non_finite("the derivative of", unknowns, dv_unknown)
        {
            return bad;
        }
        s
    }

    fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> Status {
        if let Err(s) = self.require_exact().and_then(|_| self.ensure_model()) {
            return s;
        }
        let init = self.initializing();
        self.sync_sample();
        self.load_point();
        let me = self.is_model_exchange();
        let mut params: Vec<(u32, f64)> = Vec::new();
        for (vr, seed) in knowns.iter().zip(dv_known) {
            let j = self.input_index(*vr);
            match (j, self.layout.slots.get(*vr as usize)) {
                (Some(j), _) => {
                    if let Some(d) = self.cache.dual.u.get_mut(j) {
                        d.eps += *seed;
                    }
                }
                (None, Some(Slot::State(k))) if me && !init => {
                    if let Some(d) = self.cache.dual.x.get_mut(*k) {
                        d.eps += *seed;
                    }
                }
                _ if init && self.is_exact_parameter(*vr) => params.push((*vr, *seed)),
                _ => {
                    let msg = if init {
                        format!(
                            "vKnown_ref {vr} is not a known of Initialization Mode: a Real input \
                             or a Real parameter with initial=\"exact\" (FMI 2.0 section 2.2.8, \
                             InitialUnknowns)"
                        )
                    } else {
                        format!(
                            "vKnown_ref {vr} is not a Real input{}",
                            if me { " or a continuous state" } else { "" }
                        )
                    };
                    return self.report(Status::Error, &msg);
                }
            }
        }
        let need = self.needed_for(unknowns);
        self.eval_dual(Dual64::new(self.live.t, 0.0), need);
        for (vr, out) in unknowns.iter().zip(dv_unknown.iter_mut()) {
            let j = self.output_index(*vr);
            *out = match (j, self.layout.slots.get(*vr as usize)) {
                (Some(j), _) => self.cache.dual.y.get(j).map_or(f64::NAN, |d| d.eps),
                // State derivatives are unknowns in both interfaces (FMI 2.0 section 2.1.9:
                // <Derivatives> of ModelStructure; in Co-Simulation with the states held).
                (None, Some(Slot::Derivative(k))) => {
                    self.cache.dual.dx.get(*k).map_or(f64::NAN, |d| d.eps)
                }
                // The states are InitialUnknowns; they follow the parameters, not the inputs.
                (None, Some(Slot::State(_))) if init => 0.0,
                _ => {
                    let msg = format!(
                        "vUnknown_ref {vr} is not a Real output{} or a state derivative",
                        if init { ", a continuous state" } else { "" }
                    );
                    return self.report(Status::Error, &msg);
                }
            };
        }
        if params.is_empty() {
            return Status::Ok;
        }
        match self.parameter_directional_derivative(unknowns, &params) {
            Ok(d) => {
                for (o, v) in dv_unknown.iter_mut().zip(d) {
                    *o += v;
                }
                Status::Ok
            }
            Err(s) => s,
        }
    }

    /// fmi3GetAdjointDerivative: dv_known = J^T dv_unknown, with J the Jacobian of
    /// [`Self::get_directional_derivative`], built one column per known (one dual
    /// evaluation each: exact, as the forward derivatives are).
    pub fn get_adjoint_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        dv_unknown: &[f64],
        dv_known: &mut [f64],
    ) -> Status {
        let mut column = vec![0.0; unknowns.len()];
        for (kvr, out) in knowns.iter().zip(dv_known.iter_mut()) {
            let s = self.get_directional_derivative(
                unknowns,
                core::slice::from_ref(kvr),
                &[1.0],
                &mut column,
            );
            if s != Status::Ok {
                return s;
            }
            *out = column.iter().zip(dv_unknown).map(|(c, v)| c * v).sum();
        }
        Status::Ok
    }

    /// fmi2SetRealInputDerivatives (order 1): over the next steps the inputs follow
    /// u(t) = u(t_k) + u'(t - t_k), until a new value is set.
    pub fn set_real_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> Status {
        for ((vr, order), v) in vrs.iter().zip(orders).zip(values) {
            let Some(j) = self.input_index(*vr) else {
                let msg = format!("value reference {vr} is not a Real input");
                return self.report(Status::Error, &msg);
            };
            if *order != 1 {
                let msg = format!(
                    "order {order} for {}: only order 1 is supported \
                     (inputs are interpolated linearly)",
                    self.input_name(j)
                );
                return self.report(Status::Error, &msg);
            }
            if !v.is_finite() {
                let msg = format!(
                    "der({}) = {v} refused: it must be finite",
                    self.input_name(j)
                );
                return self.report(Status::Discard, &msg);
            }
        }
        for (vr, v) in vrs.iter().zip(values) {
            if let Some(j) = self.input_index(*vr) {
                // The ramp starts now, from the input's value now (continuous).
                let now = self.input_now(j);
                self.live.values.set_real_at(*vr, now);
                set(&mut self.live.input_since, j, self.live.t);
                set(&mut self.live.input_slopes, j, *v);
            }
        }
        self.cache.invalidate();
        Status::Ok
    }

    fn input_name(&self, j: usize) -> String {
        let vr = self.layout.real_inputs.get(j).copied().unwrap_or(u32::MAX);
        self.real_variable(vr)
            .map_or(format!("#{vr}"), |v| v.name.clone())
    }

    /// fmi2GetRealOutputDerivatives (order 1): the exact time derivative of each output at
    /// the communication point, along the model's own dynamics and the inputs' derivatives.
    pub fn get_real_output_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        out: &mut [f64],
    ) -> Status {
        if let Err(s) = self
            .require_exact()
            .and_then(|_| self.refresh_derivatives())
        {
            return s;
        }
        if let Some(o) = orders.iter().find(|o| **o != 1) {
            let msg =
                format!("order {o}: modelDescription.xml declares maxOutputDerivativeOrder=\"1\"");
            return self.report(Status::Error, &msg);
        }
        self.load_point();
        for (d, dxi) in self.cache.dual.x.iter_mut().zip(&self.cache.dx) {
            d.eps = *dxi;
        }
        for (d, s) in self.cache.dual.u.iter_mut().zip(&self.live.input_slopes) {
            d.eps = *s;
        }
        self.eval_dual(Dual64::new(self.live.t, 1.0), Need::Outputs);
        for (vr, o) in vrs.iter().zip(out.iter_mut()) {
            let Some(j) = self.output_index(*vr) else {
                let msg = format!("value reference {vr} is not a Real output");
                return self.report(Status::Error, &msg);
            };
            *o = self.cache.dual.y.get(j).map_or(f64::NAN, |d| d.eps);
            if !o.is_finite() {
                let msg = format!("the derivative of output {vr} is not finite");
                return self.report(Status::Discard, &msg);
            }
        }
        Status::Ok
    }
}
