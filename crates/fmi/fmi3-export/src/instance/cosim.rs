//! Co-Simulation and Event Mode of the FMI 3.0 instance: fmi3DoStep with Intermediate
//! Update, and the Event Mode calls.

use super::{Callback, Instance};
use fmu_core::Status;

impl Instance {
    // ---- Co-Simulation ------------------------------------------------------------------

    /// fmi3DoStep. With the importer's intermediateUpdate callback (and inputs among its
    /// requiredIntermediateVariables), the FMU enters Intermediate Update Mode before every
    /// evaluation of its equations, at the evaluation's time, and uses the inputs the
    /// importer sets there (FMI 3.0 section 4.2.2: the input approximation of FMI 2.0's
    /// input derivatives, evaluated by the importer); else the inputs are held.
    pub fn do_step3(&mut self, ccp: f64, h: f64, shared: &crate::handle::Intermediate) -> Status {
        let Some(Callback {
            update: Some(update),
            env,
            sets_inputs: true,
        }) = self.callback
        else {
            return self.core.do_step(ccp, h);
        };
        shared.load(self);
        let mut refusals: Vec<String> = Vec::new();
        let mut provider = |t: f64, u: &mut [f64]| -> bool {
            let (mut early, mut early_time) = (false, 0.0);
            shared.set_open(true);
            // SAFETY: the importer's callback with its own environment; the FMU offers no
            // early return (canReturnEarly = false) and no intermediate outputs.
            unsafe {
                update(
                    env,
                    t,
                    true,
                    false,
                    false,
                    false,
                    &mut early,
                    &mut early_time,
                )
            };
            shared.set_open(false);
            if let Some(m) = shared.take_refusal() {
                refusals.push(m);
            }
            shared.read(u);
            true
        };
        let s = self.core.do_step_with(ccp, h, Some(&mut provider));
        // The values set last stay set (an intermediate set is a set): the inputs at the
        // communication point are where the importer's approximation ended.
        let mut u = vec![0.0; self.core.n_real_inputs()];
        shared.read(&mut u);
        let mut status = s.max(self.core.hold_inputs(&u));
        for m in refusals {
            status = status.max(self.report(
                Status::Warning,
                &format!("{m} (the step went on with the inputs before it)"),
            ));
        }
        status
    }

    /// fmi3DoStep's eventHandlingNeeded: with eventModeUsed, a step that reached a sample
    /// instant asks for Event Mode, where the sample is taken.
    pub fn event_handling_needed(&self) -> bool {
        self.event_mode_used && self.core.sample_due()
    }

    // ---- Event Mode ---------------------------------------------------------------------

    /// fmi3EnterEventMode. In Co-Simulation only if the importer said it handles events.
    pub fn enter_event_mode3(&mut self) -> Status {
        if !self.is_model_exchange() && !self.event_mode_used {
            return self.report(
                Status::Error,
                "eventModeUsed = false at fmi3InstantiateCoSimulation: Event Mode must not be \
                 entered (FMI 3.0 section 4.2.1)",
            );
        }
        self.core.enter_event_mode()
    }

    /// fmi3EnterStepMode: Event Mode ends; nothing to compute.
    pub fn enter_step_mode(&mut self) -> Status {
        Status::Ok
    }

    /// fmi3UpdateDiscreteStates: a sampled model takes the sample due now and reports
    /// the next as a time event; otherwise nothing is discrete. No further iteration is
    /// needed. ([discreteStatesNeedUpdate, terminateSimulation, nominalsChanged,
    /// valuesChanged, nextEventTimeDefined], nextEventTime.)
    pub fn update_discrete_states(&mut self) -> ([bool; 5], f64) {
        match self.core.update_samples() {
            Some(t_next) => ([false, false, false, false, true], t_next),
            None => ([false; 5], 0.0),
        }
    }
}
