//! Co-Simulation: stepping with the embedded integrator.
use super::{Instance, Restorable, Status};
use crate::state::Num;

impl Instance {
    // ---- Co-Simulation --------------------------------------------------------------

    /// fmi2DoStep: integrate from the current communication point over `h` with the
    /// inputs held (or along their input derivatives), landing exactly on `t + h`.
    #[cfg_attr(target_os = "linux", unsafe(link_section = ".text.hot"))]
    pub fn do_step(&mut self, ccp: f64, h: f64) -> Status {
        self.do_step_with(ccp, h, None)
    }

    /// A step whose Real inputs `provider` gives at every evaluation time (FMI 3.0
    /// Intermediate Update), when there is one.
    #[cfg_attr(target_os = "linux", unsafe(link_section = ".text.hot"))]
    pub fn do_step_with(
        &mut self,
        ccp: f64,
        h: f64,
        provider: Option<crate::model::Provider<'_, '_>>,
    ) -> Status {
        let t = self.live.t;
        if !(h > 0.0 && h.is_finite()) {
            return self.refuse(Status::Error, || {
                format!(
                    "communicationStepSize = {} must be a finite number > 0",
                    Num(h)
                )
            });
        }
        let scale = t.abs().max(ccp.abs()).max(1.0);
        if !ccp.is_finite() || (ccp - t).abs() > 1e-9 * scale {
            return self.refuse(Status::Error, || {
                format!(
                    "currentCommunicationPoint = {} is not the FMU's time {}: steps must follow each other",
                    Num(ccp),
                    Num(t)
                )
            });
        }
        // The master's clock ends the step; the FMU's own (a rounding away) starts it, and
        // time never runs backwards.
        let t_end = ccp + h;
        if t_end <= t {
            return self.refuse(Status::Error, || {
                format!(
                    "the step from {} over {} would end at {}, not after the FMU's time {}: time cannot run backwards",
                    Num(ccp),
                    Num(h),
                    Num(t_end),
                    Num(t)
                )
            });
        }
        if let Some(stop) = self.live.stop_time
            && t_end > stop + 1e-9 * stop.abs().max(1.0)
        {
            return self.refuse(Status::Error, || {
                format!(
                    "the step would end at {}, past stopTime = {} of the experiment",
                    Num(t_end),
                    Num(stop)
                )
            });
        }
        if let Err(s) = self.ensure_model() {
            return s;
        }
        let Some(model) = self.built.model.as_deref() else {
            return self.report(Status::Error, "no model");
        };
        if self.solver.rtol != self.live.tolerance {
            self.solver.rtol = self.live.tolerance;
            self.solver.atol = self.live.tolerance;
        }
        if let Some(period) = self.sample_period() {
            self.sync_sample();
            let result = self.step_sampled(period, t_end, provider);
            return self.step_result(result, ccp, h, t_end);
        }
        // Inputs with derivatives follow their ramp from the time they were set.
        let Restorable {
            t,
            values,
            x,
            input_slopes,
            input_since,
            ..
        } = &mut self.live;
        let ramps = (input_slopes.iter().any(|s| *s != 0.0))
            .then_some((input_slopes.as_slice(), input_since.as_slice()));
        let inputs = crate::model::Inputs {
            vrs: &self.layout.real_inputs,
            u: &mut self.cache.u,
            ramps,
            provider,
        };
        let result = model.integrate(
            &mut self.solver,
            (*t, t_end),
            x,
            (values, &[]),
            &self.layout.io,
            inputs,
            self.built.exact_scratch.as_mut(),
        );
        self.step_result(result, ccp, h, t_end)
    }

    /// The status of a step that ended with `result`.
    #[cfg_attr(target_os = "linux", unsafe(link_section = ".text.hot"))]
    fn step_result(
        &mut self,
        result: Result<(), ode::Failure>,
        ccp: f64,
        h: f64,
        t_end: f64,
    ) -> Status {
        self.cache.invalidate();
        match result {
            Ok(()) => {
                self.live.t = t_end;
                self.live.last_successful_time = t_end;
                Status::Ok
            }
            Err(f) => {
                // A sampled model integrates from its interval's start: never report a
                // time before the step's.
                self.live.t = f.last_good_time().max(ccp);
                self.live.last_successful_time = self.live.t;
                self.solver.restart();
                let (name, reached) = (self.dialect.last_successful_time, self.live.t);
                self.refuse(Status::Discard, || {
                    format!(
                        "the step from {} over {} failed: {f}; {name} = {}",
                        Num(ccp),
                        Num(h),
                        Num(reached)
                    )
                })
            }
        }
    }

    /// The time the last step reached (fmi2LastSuccessfulTime, fmi3DoStep's
    /// lastSuccessfulTime).
    pub fn last_successful_time(&self) -> f64 {
        self.live.last_successful_time
    }
}
