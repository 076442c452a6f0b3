//! The Model Exchange interface (FMI 2.0 chapter 3): time, continuous states, derivatives,
//! nominals, event indicators and the mode changes.
use super::{Instance, Status};

impl Instance {
    // ---- Model Exchange -------------------------------------------------------------

    pub fn set_time(&mut self, t: f64) -> Status {
        if !t.is_finite() {
            return self.report(
                Status::Error,
                &format!("time {} is not finite", crate::state::Num(t)),
            );
        }
        self.live.t = t;
        self.cache.invalidate();
        Status::Ok
    }

    pub(super) fn check_n(&mut self, n: usize) -> Result<(), Status> {
        if n == self.live.x.len() {
            Ok(())
        } else {
            Err(self.report(
                Status::Error,
                &format!(
                    "nx = {n}, but the FMU has {} continuous states",
                    self.live.x.len()
                ),
            ))
        }
    }

    pub fn set_continuous_states(&mut self, x: &[f64]) -> Status {
        if let Err(s) = self.check_n(x.len()) {
            return s;
        }
        if let Some(i) = x.iter().position(|v| !v.is_finite()) {
            let msg = format!(
                "{} = {} is not finite",
                self.state_name(i),
                x.get(i).copied().unwrap_or(0.0)
            );
            return self.report(Status::Error, &msg);
        }
        self.live.x.copy_from_slice(x);
        self.cache.invalidate();
        Status::Ok
    }

    pub fn get_continuous_states(&mut self, out: &mut [f64]) -> Status {
        if let Err(s) = self.check_n(out.len()).and_then(|_| self.ensure_model()) {
            return s;
        }
        out.copy_from_slice(&self.live.x);
        Status::Ok
    }

    pub fn get_derivatives(&mut self, out: &mut [f64]) -> Status {
        if let Err(s) = self
            .check_n(out.len())
            .and_then(|_| self.refresh_derivatives())
        {
            return s;
        }
        if let Some(i) = self.cache.dx.iter().position(|v| !v.is_finite()) {
            // Discard, not Error: a variable-step solver retries with a smaller step.
            let msg = format!(
                "the derivative of {} is not finite at t = {}",
                self.state_name(i),
                self.live.t
            );
            return self.report(Status::Discard, &msg);
        }
        out.copy_from_slice(&self.cache.dx);
        Status::Ok
    }

    pub fn get_nominals(&mut self, out: &mut [f64]) -> Status {
        if let Err(s) = self.check_n(out.len()) {
            return s;
        }
        // The model's own scales once it is built (at the latest when initialization
        // ends), the table's before.
        out.copy_from_slice(&self.built.nominals);
        Status::Ok
    }

    pub fn get_event_indicators(&mut self, n: usize) -> Status {
        if n != 0 {
            return self.report(
                Status::Error,
                &format!("ni = {n}, but the FMU has 0 event indicators"),
            );
        }
        Status::Ok
    }

    pub fn enter_event_mode(&mut self) -> Status {
        Status::Ok
    }

    pub fn enter_continuous_time_mode(&mut self) -> Status {
        Status::Ok
    }
}
