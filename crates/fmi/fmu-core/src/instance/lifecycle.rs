//! The lifecycle of an instance (FMI 2.0 sections 2.1.6, 2.1.7): experiment setup,
//! initialization (building the model from its parameters), termination and reset.
use super::{Instance, Restorable, Status};
use crate::state::Num;
use crate::state::State;
use ode::Dopri5;

impl Instance {
    pub fn setup_experiment(&mut self, tol: Option<f64>, start: f64, stop: Option<f64>) -> Status {
        if let Some(tol) = tol {
            if !(tol.is_finite() && tol > 0.0 && tol < 1.0) {
                return self.report(
                    Status::Error,
                    &format!("tolerance {} is not in (0, 1)", Num(tol)),
                );
            }
            self.live.tolerance = tol;
        }
        if !start.is_finite() {
            return self.report(
                Status::Error,
                &format!("startTime {} is not finite", Num(start)),
            );
        }
        if let Some(stop) = stop
            && !(stop.is_finite() && stop >= start)
        {
            return self.report(
                Status::Error,
                &format!(
                    "stopTime {} is not a finite time >= startTime {}",
                    Num(stop),
                    Num(start)
                ),
            );
        }
        self.live.start_time = start;
        self.live.t = start;
        self.live.stop_time = stop;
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
    #[cfg_attr(target_os = "linux", unsafe(link_section = ".text.hot"))]
    pub(super) fn ensure_model(&mut self) -> Result<(), Status> {
        if self.built.current() {
            return Ok(());
        }
        match self.build_model(self.initializing()) {
            Ok(()) => Ok(()),
            Err(e) if self.initializing() => Err(self.report(
                Status::Discard,
                &format!(
                    "{e} (not computed; {} refuses it unless corrected)",
                    self.dialect.exit_initialization
                ),
            )),
            Err(e) => Err(self.report(Status::Error, &e)),
        }
    }

    pub(super) fn initializing(&self) -> bool {
        matches!(
            self.live.state,
            State::Instantiated | State::InitializationMode
        )
    }

    /// Build the model from the current values; with `initial_state`, the states become
    /// the model's initial state at the current time.
    pub(super) fn build_model(&mut self, initial_state: bool) -> Result<(), String> {
        self.built.warnings.clear();
        let m = self
            .factory
            .build(&self.live.values, &mut self.built.warnings)?;
        if initial_state {
            m.initial_state(self.live.t, &self.live.values, &mut self.live.x);
        }
        let n_discrete = m.discrete_len();
        self.built.nominals.clone_from(&self.layout.table_nominals);
        m.nominals(&mut self.built.nominals);
        self.built.model = Some(m);
        self.built.dirty = false;
        if initial_state {
            self.start_samples();
        } else {
            // A tunable parameter changed (or a state was restored): the samples go on.
            self.live.discrete.resize(n_discrete, 0.0);
        }
        self.cache.invalidate();
        Ok(())
    }

    pub fn exit_initialization_mode(&mut self) -> Status {
        if let Err(e) = self.build_model(true) {
            return self.report(Status::Error, &e);
        }
        let mut status = Status::Ok;
        for w in core::mem::take(&mut self.built.warnings) {
            status = self.report(Status::Warning, &w);
        }
        if let Some(i) = self.live.x.iter().position(|v| !v.is_finite()) {
            return self.report(
                Status::Error,
                &format!("initial state {} is not finite", self.state_name(i)),
            );
        }
        self.solver = Dopri5::new(self.live.x.len(), self.live.tolerance, self.live.tolerance);
        if let Err(s) = self.freeze_inactive_states() {
            return s;
        }
        self.live.last_successful_time = self.live.t;
        self.event(&format!("initialization done at t = {}", self.live.t));
        status
    }

    /// Let the integrator skip the states the model declares inactive, after checking that
    /// their derivatives are indeed zero at the initial state, and those it advances by
    /// their exact flow (Co-Simulation only).
    pub(super) fn freeze_inactive_states(&mut self) -> Result<(), Status> {
        let Some(m) = self.built.model.as_deref() else {
            return Ok(());
        };
        let mut active = vec![true; self.live.x.len()];
        m.active_states(&mut active);
        self.built.exact.fill(false);
        if !self.is_model_exchange() {
            m.exact_states(&mut self.built.exact);
        }
        self.built.exact_scratch = crate::model::ExactWork::new(&self.built.exact);
        if active.iter().all(|a| *a) && self.built.exact_scratch.is_none() {
            return Ok(());
        }
        self.eval_here(crate::model::Need::Derivatives);
        if let Some(k) = active
            .iter()
            .zip(&self.cache.dx)
            .position(|(a, d)| !*a && *d != 0.0)
        {
            let msg = format!(
                "internal error: state {} is declared inactive but changes",
                self.state_name(k)
            );
            return Err(self.report(Status::Error, &msg));
        }
        for (a, e) in active.iter_mut().zip(&self.built.exact) {
            *a = *a && !*e;
        }
        self.solver.set_active(&active);
        Ok(())
    }

    pub fn terminate(&mut self) -> Status {
        self.event(&format!("terminated at t = {}", self.live.t));
        Status::Ok
    }

    pub fn reset(&mut self) -> Status {
        // The FSM state moves by the call table (to Instantiated).
        let state = self.live.state;
        self.live = Restorable::fresh(&self.info, &self.layout);
        self.live.state = state;
        self.built.clear(&self.layout);
        self.cache.invalidate();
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
