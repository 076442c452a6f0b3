//! What a rig adds to the controller of Theorem 5: a sample period, a torque limit with
//! anti-windup, noisy and quantized sensors (RTAC-NOTES.md: "a torque limit is a limit on
//! v (or N), not on u"). The defaults add nothing: the paper's continuous controller,
//! bitwise.

use super::{Applied, Controller};
use crate::ParamError;
use rand_chacha::ChaCha8Rng;
use rand_chacha::rand_core::SeedableRng;
use rand_distr::{Distribution, StandardNormal};

/// The rig's settings, in the controller's own units (the FMU's time, the dimensionless
/// torque v of RTAC-NOTES.md, the sensors' units).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Rig {
    /// 0: continuous (the paper's); > 0: the controller samples its inputs, computes its
    /// output and holds it for this long.
    pub sample_period: f64,
    /// |v| <= v_max on the dimensionless torque v the output stands for; None: no limit.
    pub v_max: Option<f64>,
    /// With a limit: the observers see the applied control and the internal model
    /// integrates conditionally (see [`super::Applied`]); without: plain clipping.
    pub anti_windup: bool,
    /// Per sensor (the four measured states): the standard deviation of additive
    /// Gaussian noise and the quantization step (0: none), applied at each sample.
    pub noise_sigma: [f64; 4],
    pub quantization: [f64; 4],
    pub noise_seed: u64,
}

/// The names the FMU gives the rig's parameters, for the messages.
pub struct RigNames {
    pub limit: &'static str,
    /// The limit in the FMU's unit per unit of v.
    pub limit_per_v: f64,
    pub sensors: [&'static str; 4],
}

impl Rig {
    /// Every setting finite and in range; noise and quantization act at samples only.
    pub fn validate(&self, names: &RigNames) -> Result<(), ParamError> {
        if !(self.sample_period >= 0.0 && self.sample_period.is_finite()) {
            return Err(ParamError::new(
                "sample_period",
                self.sample_period,
                "0 (continuous) or a finite period > 0",
            ));
        }
        if let Some(v) = self.v_max
            && !(v > 0.0 && v.is_finite())
        {
            return Err(ParamError::new(
                names.limit,
                v * names.limit_per_v,
                "0 (no limit) or a finite limit > 0",
            ));
        }
        for (i, (s, q)) in self.noise_sigma.iter().zip(&self.quantization).enumerate() {
            for (what, v) in [("noise_sigma", s), ("quantization", q)] {
                if !(*v >= 0.0 && v.is_finite()) {
                    return Err(ParamError::new(
                        format!("{what}[{}]", i + 1),
                        v,
                        format!("a finite value >= 0 for sensor {}", names.sensors[i]),
                    ));
                }
                if *v > 0.0 && self.sample_period == 0.0 {
                    return Err(ParamError::new(
                        format!("{what}[{}]", i + 1),
                        v,
                        "0 while sample_period = 0: the sensors are read at the samples, so \
                         noise and quantization need sample_period > 0",
                    ));
                }
            }
        }
        Ok(())
    }

    /// Whether the sensors add anything.
    pub fn has_sensors(&self) -> bool {
        self.noise_sigma
            .iter()
            .chain(&self.quantization)
            .any(|v| *v > 0.0)
    }

    /// The measurement read at sample `k`: each sensor's value plus sigma_i times a
    /// standard normal draw, then rounded to a multiple of its quantization step. The
    /// draws of sample k are a function of (noise_seed, k) alone (ChaCha8 seeded with
    /// noise_seed, stream k): the same in every process, after any rollback, whatever
    /// samples were taken before.
    pub fn measure(&self, k: u64, x: &mut [f64; 4]) {
        if !self.has_sensors() {
            return;
        }
        let mut rng = ChaCha8Rng::seed_from_u64(self.noise_seed);
        rng.set_stream(k);
        for ((xi, s), q) in x.iter_mut().zip(&self.noise_sigma).zip(&self.quantization) {
            let n: f64 = StandardNormal.sample(&mut rng);
            if *s > 0.0 {
                *xi += s * n;
            }
            if *q > 0.0 {
                *xi = q * (*xi / q).round();
            }
        }
    }
}

/// Where a sample keeps its values in a sampled controller's discrete state: the sampled
/// measurement x (the paper's state) and reference r, and what the sample feeds the
/// controller's dynamics until the next ([`Applied`]).
const D_X: usize = 0;
const D_R: usize = 4;
const D_U: usize = 5;
const D_U_OBSERVED: usize = 6;
const D_VS_OBSERVED: usize = 7;
const D_HOLD: usize = 8;
/// The length of a sampled controller's discrete state.
pub const HELD_LEN: usize = 9;

impl Controller {
    /// Take a sample: the control law at the controller's state z with the sampled
    /// measurement x and reference r, held in `d` (length [`HELD_LEN`]).
    pub fn hold(&self, z: &[f64], x: &[f64; 4], r: f64, d: &mut [f64]) {
        let a = self.signals(z, x, r).applied;
        let hold = f64::from(u8::from(a.hold_internal_model));
        let vals = [
            x[0],
            x[1],
            x[2],
            x[3],
            r,
            a.u,
            a.u_observed,
            a.v_s_observed,
            hold,
        ];
        for (di, v) in d.iter_mut().zip(vals) {
            *di = v;
        }
    }
}

/// The sample held in `d` by [`Controller::hold`]: (x, r, what the dynamics are fed), or
/// None when `d` holds none (a continuous controller).
pub fn held(d: &[f64]) -> Option<([f64; 4], f64, Applied)> {
    let d: &[f64; HELD_LEN] = d.try_into().ok()?;
    let x = [d[D_X], d[D_X + 1], d[D_X + 2], d[D_X + 3]];
    let a = Applied {
        u: d[D_U],
        u_observed: d[D_U_OBSERVED],
        v_s_observed: d[D_VS_OBSERVED],
        hold_internal_model: d[D_HOLD] != 0.0,
    };
    Some((x, d[D_R], a))
}
