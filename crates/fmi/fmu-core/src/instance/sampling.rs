//! Sampled models (a digital controller): samples at t_k = start_time + k T, the discrete
//! state they write, Co-Simulation steps split at the sample instants, time events.
//!
//! When a sample is taken:
//! - where the importer handles events (Model Exchange, both versions; FMI 3.0
//!   Co-Simulation with eventModeUsed): at the time event, in the Event Mode entered at or
//!   after t_k, from the inputs set there, by fmi2NewDiscreteStates /
//!   fmi3UpdateDiscreteStates (FMI 3.0 section 2.3.5). Until then every output is the held
//!   sample k-1, and a further update at the same instant (event iteration, with inputs set
//!   again) computes sample k anew from them. A Co-Simulation step that ends at t_k asks
//!   for Event Mode (eventHandlingNeeded); an importer that steps on without it gets the
//!   sample taken at the start of its next step, and one whose step passes a sample instant
//!   gets that sample taken inside the step, with a warning.
//! - without Event Mode (FMI 2.0 Co-Simulation, FMI 3.0 without eventModeUsed): at its
//!   first use at or after t_k (a read of an output or a derivative, or the doStep that
//!   starts there), so that inputs set at t_k before that use are the samples: the master
//!   that sets the sampled measurements and reads the output at once sees the output
//!   computed from them.
//!
//! A sample instant inside a step takes the inputs there (held, along their derivatives,
//! or from the importer's Intermediate Update). In Initialization Mode every read
//! recomputes sample 0 from the current inputs without taking it. [`Model::sample`] writes
//! the discrete state from the sample's time, states and inputs alone, which is what lets
//! an event iteration recompute it.
//!
//! Co-Simulation integrates every sample interval from its start (the states saved at
//! the sample, with a restarted integrator): the states at t_(k+1), and so every output,
//! do not depend on how the master splits the interval into communication steps.
//!
//! [`Model::sample`]: crate::model::Model::sample
use super::{Instance, Status};
use crate::model::{Inputs, Sample};
use crate::state::Num;

/// Two times closer than this (relative, at least 1 absolute) are the same instant.
const SAME_INSTANT: f64 = 1e-9;

fn same_instant(a: f64, b: f64) -> bool {
    (a - b).abs() <= SAME_INSTANT * a.abs().max(b.abs()).max(1.0)
}

impl Instance {
    /// The sample period of the built model, if it is sampled.
    #[cfg_attr(target_os = "linux", unsafe(link_section = ".text.hot"))]
    pub(super) fn sample_period(&self) -> Option<f64> {
        self.built.model.as_deref().and_then(|m| m.sample_period())
    }

    /// t_k = start_time + k T (never accumulated).
    fn sample_time(&self, period: f64, k: u64) -> f64 {
        self.live.start_time + k as f64 * period
    }

    /// Size the discrete state for a new build (zeros where it grows) and start the
    /// samples from 0 at the current time (initialization).
    pub(super) fn start_samples(&mut self) {
        let n = self.built.model.as_deref().map_or(0, |m| m.discrete_len());
        self.live.discrete.resize(n, 0.0);
        self.live.next_sample = 0;
        self.live.segment_t = self.live.t;
        self.live.segment_x.clear();
        if self.sample_period().is_some() {
            // Only a sampled model has sample intervals (a continuous one snapshots none).
            self.live.segment_x.clone_from(&self.live.x);
            // Sample 0 as the inputs are now, until it is taken.
            self.compute_sample(0, None, false);
        }
    }

    /// Compute sample `k` at the current time from the Real inputs `u` (table order; None:
    /// the inputs now) into the discrete state; with `take`, it becomes the start of the
    /// sample interval.
    fn compute_sample(&mut self, k: u64, u: Option<&[f64]>, take: bool) {
        if u.is_none() {
            for j in 0..self.layout.real_inputs.len() {
                let v = self.input_now(j);
                if let Some(c) = self.cache.u.get_mut(j) {
                    *c = v;
                }
            }
        }
        let Some(m) = self.built.model.as_deref() else {
            return;
        };
        let u = u.unwrap_or(&self.cache.u);
        let mut s = Sample::new(
            (k, self.live.t),
            &self.live.x,
            u,
            &mut self.live.discrete,
            &self.live.values,
            &self.layout.io,
        );
        m.sample(&mut s);
        if take {
            self.live.next_sample = k + 1;
            // The interval starts at t_k itself, not at the master's rounding of it.
            let t_k = m
                .sample_period()
                .map_or(self.live.t, |p| self.sample_time(p, k));
            self.live.segment_t = t_k;
            self.live.segment_x.clone_from(&self.live.x);
        }
        self.cache.invalidate();
    }

    /// Before an evaluation: in Initialization Mode recompute sample 0; in Co-Simulation
    /// without Event Mode take the sample due now (the last one, if the time passed
    /// several: that only happens when a master sets the time past them, and is logged).
    #[cfg_attr(target_os = "linux", unsafe(link_section = ".text.hot"))]
    pub(super) fn sync_sample(&mut self) {
        let Some(period) = self.sample_period() else {
            return;
        };
        if self.initializing() {
            self.compute_sample(0, None, false);
            return;
        }
        if self.samples_in_event_mode() {
            return;
        }
        self.take_due_sample(period);
    }

    /// Take the sample due now, if one is.
    pub(super) fn take_due_sample(&mut self, period: f64) {
        let k = self.live.next_sample;
        let t_k = self.sample_time(period, k);
        if self.live.t < t_k && !same_instant(self.live.t, t_k) {
            return;
        }
        let due = self.due_index(period);
        if due > k {
            self.skipped(k, due);
        }
        self.compute_sample(due, None, true);
    }

    /// The index of the last sample at or before the current time.
    fn due_index(&self, period: f64) -> u64 {
        let n = ((self.live.t - self.live.start_time) / period + SAME_INSTANT).floor();
        if n > 0.0 { n as u64 } else { 0 }
    }

    fn skipped(&self, k: u64, due: u64) {
        let msg = format!(
            "samples {k}..{} were not taken (the time moved past them to {}); sample {due} is taken now",
            due - 1,
            Num(self.live.t)
        );
        self.report(Status::Warning, &msg);
    }

    /// The event update (fmi2NewDiscreteStates, fmi3UpdateDiscreteStates): take the
    /// sample due now, or, at the instant of the sample last taken (an event iteration),
    /// compute it again from the inputs as they are now; the next sample time, if the
    /// model is sampled.
    pub fn update_samples(&mut self) -> Option<f64> {
        let period = self.sample_period()?;
        let k = self.live.next_sample;
        let t_k = self.sample_time(period, k);
        if self.live.t >= t_k || same_instant(self.live.t, t_k) {
            let due = self.due_index(period);
            if due > k {
                self.skipped(k, due);
            }
            self.compute_sample(due, None, true);
        } else if let Some(last) = k.checked_sub(1)
            && same_instant(self.live.t, self.sample_time(period, last))
        {
            self.compute_sample(last, None, true);
        }
        Some(self.sample_time(period, self.live.next_sample))
    }

    /// A sample is due now and not taken: Co-Simulation with Event Mode asks the importer
    /// for Event Mode (fmi3DoStep's eventHandlingNeeded).
    pub fn sample_due(&self) -> bool {
        self.sample_period().is_some_and(|p| {
            let t_k = self.sample_time(p, self.live.next_sample);
            self.live.t >= t_k || same_instant(self.live.t, t_k)
        })
    }

    /// A Co-Simulation step of a sampled model from the current time to `t_end`: each
    /// piece of a sample interval integrated from the interval's start, the samples
    /// inside the step taken with the inputs there. Whether a sample inside the step was
    /// taken with inputs merely held from the step's start (reported as a warning). The
    /// work of one call is bounded as the integrator's is ([`ode::MAX_STEPS_PER_CALL`],
    /// internal steps and samples together). Out of line: a continuous model's doStep
    /// never takes this path.
    #[inline(never)]
    pub(super) fn step_sampled(
        &mut self,
        period: f64,
        t_end: f64,
        mut provider: Option<crate::model::Provider<'_, '_>>,
    ) -> Result<bool, ode::Failure> {
        let held = provider.is_none() && self.live.input_slopes.iter().all(|s| *s == 0.0);
        let mut warned = false;
        let work = |s: &ode::Dopri5| s.stats.accepted + s.stats.rejected;
        let (work0, mut samples) = (work(&self.solver), 0u64);
        loop {
            let t_k = self.sample_time(period, self.live.next_sample);
            let at_sample = same_instant(t_k, t_end);
            let inside = t_k < t_end && !at_sample;
            let to = if inside { t_k } else { t_end };
            // A step that ends at a sample ends at t_k exactly, whatever the master's
            // rounding of its time: the interval is integrated over [t_(k-1), t_k].
            self.integrate_segment(if at_sample { t_k } else { to })?;
            self.live.t = to;
            if !inside {
                return Ok(warned);
            }
            samples += 1;
            if samples + (work(&self.solver) - work0) > ode::MAX_STEPS_PER_CALL {
                return Err(ode::Failure::TooManySteps { t: to });
            }
            // A sample inside the step: the inputs at t_k.
            let k = self.live.next_sample;
            let mut u = core::mem::take(&mut self.cache.u);
            let ok = match provider.as_mut() {
                Some(give) => give(to, &mut u),
                None => {
                    for (j, c) in u.iter_mut().enumerate() {
                        *c = self.input_now(j);
                    }
                    true
                }
            };
            if !ok {
                self.cache.u = u;
                return Err(ode::Failure::RhsFailed { t: to });
            }
            self.compute_sample(k, Some(&u), true);
            self.cache.u = u;
            if self.event_mode_used {
                self.inside_step(k, to);
                warned = true;
            } else if held && !warned {
                self.held_inside_step(k, to);
                warned = true;
            }
        }
    }

    #[cold]
    fn held_inside_step(&self, k: u64, t_k: f64) {
        let msg = format!(
            "sample {k} at t = {} lies inside the step and was taken with the inputs held \
             from the step's start, not their values at t_k: step to the sample instants \
             (a step that divides sample_period), or give input derivatives",
            Num(t_k)
        );
        self.report(Status::Warning, &msg);
    }

    #[cold]
    fn inside_step(&self, k: u64, t_k: f64) {
        let msg = format!(
            "sample {k} at t = {} lies inside the step and was taken there with the inputs \
             held from the step's start: with eventModeUsed, end the step at nextEventTime \
             (fmi3UpdateDiscreteStates) so that the sample is taken in Event Mode from the \
             inputs set there (FMI 3.0 section 2.3.5)",
            Num(t_k)
        );
        self.report(Status::Warning, &msg);
    }

    /// The states at `to` from those of the current sample interval's start, with a
    /// restarted integrator and the inputs held (the model reads its discrete state).
    fn integrate_segment(&mut self, to: f64) -> Result<(), ode::Failure> {
        if self.live.segment_x.len() != self.live.x.len() {
            // No interval started (a model sampled without start_samples: never with the
            // fixed sample periods of today's models): it starts here.
            self.live.segment_t = self.live.t;
            self.live.segment_x.clone_from(&self.live.x);
        }
        self.live.x.clone_from(&self.live.segment_x);
        let t0 = self.live.segment_t;
        if to <= t0 {
            return Ok(());
        }
        let Some(model) = self.built.model.as_deref() else {
            return Ok(());
        };
        self.solver.restart();
        let inputs = Inputs {
            vrs: &self.layout.real_inputs,
            u: &mut self.cache.u,
            ramps: None,
            provider: None,
        };
        model.integrate(
            &mut self.solver,
            (t0, to),
            &mut self.live.x,
            (&self.live.values, &self.live.discrete),
            &self.layout.io,
            inputs,
            self.built.exact_scratch.as_mut(),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::same_instant;

    #[test]
    fn two_times_are_one_instant_within_1e_9_relative_and_1e_9_absolute_below_1() {
        // Near 0 the bound is absolute (1e-9), above 1 relative: at t = 1e6 a master's
        // accumulated 1e-4 is still the sample instant, 2e-3 is not.
        assert!(same_instant(0.0, 1e-9) && !same_instant(0.0, 2e-9));
        assert!(same_instant(0.05, 0.05 + 9e-10) && !same_instant(0.05, 0.05 + 2e-9));
        assert!(same_instant(1e6, 1e6 + 1e-4) && !same_instant(1e6, 1e6 + 2e-3));
        assert!(same_instant(-1e6, -1e6 - 1e-4));
    }
}
