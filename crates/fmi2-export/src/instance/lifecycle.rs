//! The lifecycle of an instance (FMI 2.0 sections 2.1.6, 2.1.7): experiment setup,
//! initialization (building the model from its parameters), termination and reset.
use super::{Instance, Status};
use crate::state_machine::State;
use ode::Dopri5;

impl Instance {
    pub fn setup_experiment(&mut self, tol: Option<f64>, start: f64, stop: Option<f64>) -> Status {
        if let Some(tol) = tol {
            if !(tol.is_finite() && tol > 0.0 && tol < 1.0) {
                return self.report(
                    Status::Error,
                    &format!("fmi2SetupExperiment: tolerance {tol} is not in (0, 1)"),
                );
            }
            self.tolerance = tol;
        }
        if !start.is_finite() {
            return self.report(
                Status::Error,
                &format!("fmi2SetupExperiment: startTime {start} is not finite"),
            );
        }
        if let Some(stop) = stop
            && !(stop.is_finite() && stop >= start)
        {
            return self.report(
                Status::Error,
                &format!(
                    "fmi2SetupExperiment: stopTime {stop} is not a finite time >= startTime {start}"
                ),
            );
        }
        self.start_time = start;
        self.t = start;
        self.stop_time = stop;
        Status::Ok
    }

    pub fn enter_initialization_mode(&mut self) -> Status {
        self.event("entered initialization mode");
        Status::Ok
    }

    /// Build the model from the current parameters if they changed; in the instantiated
    /// and initialization states the states follow the parameters. Before initialization
    /// ends a refused design is fmi2Discard and changes no state, so that the importer can
    /// still correct the parameter (fmi2ExitInitializationMode then refuses it for good).
    pub(super) fn ensure_model(&mut self) -> Result<(), Status> {
        if self.model.is_some() && !self.model_dirty {
            return Ok(());
        }
        match self.build_model(self.initializing()) {
            Ok(()) => Ok(()),
            Err(e) if self.initializing() => Err(self.report(
                Status::Discard,
                &format!(
                    "{e} (not computed; fmi2ExitInitializationMode refuses it unless corrected)"
                ),
            )),
            Err(e) => Err(self.report(Status::Error, &e)),
        }
    }

    pub(super) fn initializing(&self) -> bool {
        matches!(self.state, State::Instantiated | State::InitializationMode)
    }

    /// Build the model from the current values; with `initial_state`, the states become
    /// the model's initial state at the current time.
    pub(super) fn build_model(&mut self, initial_state: bool) -> Result<(), String> {
        self.warnings.clear();
        let m = self.factory.build(&self.values, &mut self.warnings)?;
        if initial_state {
            m.initial_state(self.t, &self.values, &mut self.x);
        }
        self.nominals.clone_from(&self.table_nominals);
        m.nominals(&mut self.nominals);
        self.model = Some(m);
        self.model_dirty = false;
        self.outputs_valid = false;
        self.derivs_valid = false;
        Ok(())
    }

    pub fn exit_initialization_mode(&mut self) -> Status {
        if let Err(e) = self.build_model(true) {
            return self.report(Status::Error, &e);
        }
        let mut status = Status::Ok;
        for w in core::mem::take(&mut self.warnings) {
            status = self.report(Status::Warning, &w);
        }
        if let Some(i) = self.x.iter().position(|v| !v.is_finite()) {
            return self.report(
                Status::Error,
                &format!("initial state {} is not finite", self.state_name(i)),
            );
        }
        self.solver = Dopri5::new(self.x.len(), self.tolerance, self.tolerance);
        if let Err(s) = self.freeze_inactive_states() {
            return s;
        }
        self.last_successful_time = self.t;
        self.event(&format!("initialization done at t = {}", self.t));
        status
    }

    /// Let the integrator skip the states the model declares inactive, after checking that
    /// their derivatives are indeed zero at the initial state, and those it advances by
    /// their exact flow (Co-Simulation only).
    pub(super) fn freeze_inactive_states(&mut self) -> Result<(), Status> {
        let Some(m) = self.model.as_deref() else {
            return Ok(());
        };
        let mut active = vec![true; self.x.len()];
        m.active_states(&mut active);
        self.exact.fill(false);
        if !self.is_model_exchange() {
            m.exact_states(&mut self.exact);
        }
        self.exact_scratch = self
            .exact
            .iter()
            .any(|e| *e)
            .then(|| vec![0.0; self.x.len()]);
        if active.iter().all(|a| *a) && self.exact_scratch.is_none() {
            return Ok(());
        }
        m.derivatives(self.t, &self.x, &self.values, &mut self.dx);
        self.derivs_valid = false;
        if let Some(k) = active
            .iter()
            .zip(&self.dx)
            .position(|(a, d)| !*a && *d != 0.0)
        {
            let msg = format!(
                "internal error: state {} is declared inactive but changes",
                self.state_name(k)
            );
            return Err(self.report(Status::Error, &msg));
        }
        for (a, e) in active.iter_mut().zip(&self.exact) {
            *a = *a && !*e;
        }
        self.solver.set_active(&active);
        Ok(())
    }

    pub fn terminate(&mut self) -> Status {
        self.event(&format!("terminated at t = {}", self.t));
        Status::Ok
    }

    pub fn reset(&mut self) -> Status {
        self.values.clone_from(&self.start);
        self.model = None;
        self.model_dirty = true;
        self.x.fill(0.0);
        self.nominals.clone_from(&self.table_nominals);
        self.input_slopes.fill(0.0);
        self.exact.fill(false);
        self.exact_scratch = None;
        self.start_time = self.info.experiment.start;
        self.t = self.start_time;
        self.stop_time = None;
        self.tolerance = self.info.experiment.tolerance;
        self.outputs_valid = false;
        self.derivs_valid = false;
        self.last_successful_time = self.t;
        self.event("reset to the start values");
        Status::Ok
    }

    pub(super) fn state_name(&self, k: usize) -> String {
        self.info
            .states()
            .get(k)
            .and_then(|(s, _)| self.info.variables.get(*s))
            .map_or(format!("#{k}"), |v| v.name.clone())
    }
}
