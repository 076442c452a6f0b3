//! Directional derivatives with respect to parameters in Initialization Mode. FMI 2.0
//! section 2.2.8 (InitialUnknowns): there the knowns are the inputs and the variables with
//! initial="exact", so a master may ask how an initial output, state or state derivative
//! moves with a parameter (dx(t0)/dx0, d der(x2)/d eps). A parameter enters the model's
//! build (a controller's design, an exosystem's initial state), which is f64 code, so these
//! columns are differences of the rebuilt model: central, or one-sided of second order where
//! a step would leave the parameter's admissible values. Their error is about 1e-10
//! relative; the input columns stay exact (dual numbers).

use super::{Instance, Status};
use crate::model::Check;
use crate::variables::{Causality, Initial};

impl Instance {
    /// A Real parameter with initial="exact" (the default of a parameter).
    pub(super) fn is_exact_parameter(&self, vr: u32) -> bool {
        self.real_variable(vr).is_some_and(|v| {
            v.causality == Causality::Parameter && matches!(v.initial, None | Some(Initial::Exact))
        })
    }

    /// The unknowns' derivative along the parameter direction `dir` ((value reference,
    /// seed) pairs). The instance is left exactly as it was.
    pub(super) fn parameter_directional_derivative(
        &mut self,
        unknowns: &[u32],
        dir: &[(u32, f64)],
    ) -> Result<Vec<f64>, Status> {
        if let Some((vr, s)) = dir.iter().find(|(_, s)| !s.is_finite()) {
            let msg = format!("dvKnown {s} for vKnown_ref {vr} is not finite");
            return Err(self.report(Status::Error, &msg));
        }
        let size = dir.iter().map(|(_, s)| s.abs()).fold(0.0, f64::max);
        if size == 0.0 {
            return Ok(vec![0.0; unknowns.len()]);
        }
        let saved = self.live.clone();
        let scale = dir
            .iter()
            .map(|(vr, _)| saved.values.real_at(*vr).abs())
            .fold(1.0, f64::max);
        // cbrt(eps) balances the O(h^2) truncation against the O(eps/h) rounding.
        let h = f64::EPSILON.cbrt() * scale / size;
        let at = |this: &mut Self, k: f64| -> Option<Vec<f64>> {
            this.live.clone_from(&saved);
            for (vr, s) in dir {
                let value = saved.values.real_at(*vr) + k * h * s;
                if !this.admissible(*vr, value) {
                    return None;
                }
                this.live.values.set_real_at(*vr, value);
            }
            this.build_model(true).ok()?;
            let mut y = vec![0.0; unknowns.len()];
            (this.get_real(unknowns, &mut y) == Status::Ok).then_some(y)
        };
        // Central where both sides build, else forward or backward (3 points, order 2).
        let diff = match (at(self, 1.0), at(self, -1.0)) {
            (Some(p), Some(m)) => {
                Some(p.iter().zip(&m).map(|(a, b)| (a - b) / (2.0 * h)).collect())
            }
            (Some(p), None) => at(self, 0.0)
                .zip(at(self, 2.0))
                .map(|(z, p2)| one_sided(&z, &p, &p2, h)),
            (None, Some(m)) => at(self, 0.0)
                .zip(at(self, -2.0))
                .map(|(z, m2)| one_sided(&z, &m, &m2, -h)),
            (None, None) => None,
        };
        // Back to the instance as it was: its values, states and samples, and its build.
        self.live.clone_from(&saved);
        let rebuilt = self.build_model(false);
        if let Err(e) = rebuilt {
            return Err(self.report(Status::Error, &e));
        }
        let Some(d) = diff else {
            let names: Vec<String> = dir.iter().map(|(vr, _)| self.real_name(*vr)).collect();
            let msg = format!(
                "the derivative with respect to {} cannot be computed: the model cannot be \
                 built a step of {} away on either side",
                names.join(", "),
                crate::state::Num(h)
            );
            return Err(self.report(Status::Error, &msg));
        };
        if let Some((vr, _)) = unknowns.iter().zip(&d).find(|(_, v)| !v.is_finite()) {
            let msg = format!(
                "the derivative of vUnknown_ref {vr} with respect to the parameters is not finite"
            );
            return Err(self.report(Status::Error, &msg));
        }
        Ok(d)
    }

    /// Whether a set of `value` would be accepted: finite, in the variable's range and
    /// allowed by the model's own rule (a step must not leave the parameter's domain).
    fn admissible(&self, vr: u32, value: f64) -> bool {
        value.is_finite()
            && self
                .real_variable(vr)
                .is_some_and(|v| v.check_range(value).is_ok())
            && !matches!(
                self.factory.check_real(vr, value, &self.live.values),
                Check::Refuse(_)
            )
    }

    fn real_name(&self, vr: u32) -> String {
        self.real_variable(vr)
            .map_or_else(|| vr.to_string(), |v| v.name.clone())
    }
}

/// The second-order one-sided difference from f(0), f(h), f(2h) (h may be negative),
/// (-3 f0 + 4 f1 - f2) / 2h written as differences from f0, so that an unknown the
/// parameter does not move gets exactly 0 (-3a + 4a - a is an ulp off in floating point).
fn one_sided(f0: &[f64], f1: &[f64], f2: &[f64], h: f64) -> Vec<f64> {
    f0.iter()
        .zip(f1.iter().zip(f2))
        .map(|(a, (b, c))| (4.0 * (b - a) - (c - a)) / (2.0 * h))
        .collect()
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_one_sided_difference_of_a_constant_is_zero_and_of_a_quadratic_exact() {
        for a in [0.02, 0.1, 1.0 / 3.0, -7.3e5] {
            assert_eq!(super::one_sided(&[a], &[a], &[a], 6e-6), vec![0.0]);
        }
        // f(x) = 1 + 2x + 3x^2 at 0: f'(0) = 2, exact for a quadratic up to rounding.
        let f = |x: f64| 1.0 + 2.0 * x + 3.0 * x * x;
        let h = -0.125;
        let d = super::one_sided(&[f(0.0)], &[f(h)], &[f(2.0 * h)], h);
        assert_eq!(d, vec![2.0]);
    }
}
