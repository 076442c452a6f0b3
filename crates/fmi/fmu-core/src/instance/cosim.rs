//! Co-Simulation: stepping with the embedded integrator.
use super::{Instance, Restorable, Status};
use crate::state::Num;

/// What a Co-Simulation step changes (the time, the states, the samples, the integrator's
/// memory), saved at its start where a discarded step must leave the FMU as it was.
#[derive(Default)]
pub(super) struct StepStart {
    t: f64,
    last_successful_time: f64,
    x: Vec<f64>,
    discrete: Vec<f64>,
    next_sample: u64,
    segment_t: f64,
    segment_x: Vec<f64>,
    memory: ode::Memory,
}

impl StepStart {
    fn save(&mut self, live: &Restorable, solver: &ode::Dopri5) {
        self.t = live.t;
        self.last_successful_time = live.last_successful_time;
        self.x.clone_from(&live.x);
        self.discrete.clone_from(&live.discrete);
        self.next_sample = live.next_sample;
        self.segment_t = live.segment_t;
        self.segment_x.clone_from(&live.segment_x);
        self.memory = solver.memory();
    }

    fn restore(&self, live: &mut Restorable, solver: &mut ode::Dopri5) {
        live.t = self.t;
        live.last_successful_time = self.last_successful_time;
        live.x.clone_from(&self.x);
        live.discrete.clone_from(&self.discrete);
        live.next_sample = self.next_sample;
        live.segment_t = self.segment_t;
        live.segment_x.clone_from(&self.segment_x);
        solver.set_memory(self.memory);
    }
}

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
        if self.dialect.discard_restores {
            self.step_start.save(&self.live, &self.solver);
        }
        if let Some(period) = self.sample_period() {
            // A sample due at the step's start and not taken yet (without Event Mode, or an
            // importer that skipped it) is taken now.
            self.take_due_sample(period);
            let result = self.step_sampled(period, t_end, provider);
            let warned = matches!(result, Ok(true));
            let s = self.step_result(result.map(|_| ()), ccp, h, t_end);
            return if warned { s.max(Status::Warning) } else { s };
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
                let reached = f.last_good_time().max(ccp);
                let name = self.dialect.last_successful_time;
                if self.dialect.discard_restores {
                    // FMI 3.0: the FMU is as before the call, so that the importer can
                    // retry with a smaller step; lastSuccessfulTime says how far it got.
                    self.step_start.restore(&mut self.live, &mut self.solver);
                    self.live.last_successful_time = reached;
                    let t = self.live.t;
                    return self.refuse(Status::Discard, || {
                        format!(
                            "the step from {} over {} failed: {f}; {name} = {}; the FMU is as \
                             before the call, at t = {} (FMI 3.0 section 2.2.4): retry with \
                             a smaller step",
                            Num(ccp),
                            Num(h),
                            Num(reached),
                            Num(t)
                        )
                    });
                }
                self.live.t = reached;
                self.live.last_successful_time = reached;
                self.solver.restart();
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
