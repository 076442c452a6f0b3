//! The TORA benchmark plant and the additive-state-decomposition (ASD) tracking
//! controller of Quan & Cai, "Additive-State-Decomposition-Based Tracking Control for
//! TORA Benchmark" (`../shared/paper/`), as plain Rust: no FFI, no unsafe.
//!
//! Where the paper has misprints, the code follows `shared/paper/NOTES.md` and says which
//! item it applies. The FMI layer (`crates/fmi/fmi2-export`) and the FMU crates bind these
//! models; nothing here knows about FMI.

// `!(x < bound)` on purpose: a NaN parameter must fail every check.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod closed_loop;
pub mod controller;
pub mod plant;
pub mod rtac;
pub mod trig;

/// The largest number of disturbance frequencies a plant or controller accepts.
pub const MAX_FREQ: usize = 8;

/// The default experiment both FMUs declare (one place for both), as [start time, stop
/// time, tolerance, step size]: 10 time units at a step of 0.01, with a tolerance that
/// keeps the integration error far below the tracking error. 1000 steps: fmpy, which
/// doubles the output interval until at most 1000 steps remain, then runs the declared one.
pub const DEFAULT_EXPERIMENT: [f64; 4] = [0.0, 10.0, 1e-8, 0.01];

/// A parameter or design condition that does not hold, with the culprit named.
#[derive(Debug, Clone, PartialEq)]
pub struct ParamError {
    /// The variable name, as in the FMU's modelDescription.xml.
    pub name: String,
    /// The offending value, printed.
    pub value: String,
    /// What is allowed, in words.
    pub allowed: String,
}

impl ParamError {
    pub fn new(
        name: impl Into<String>,
        value: impl core::fmt::Display,
        allowed: impl Into<String>,
    ) -> Self {
        ParamError {
            name: name.into(),
            value: value.to_string(),
            allowed: allowed.into(),
        }
    }
}

impl core::fmt::Display for ParamError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write!(
            f,
            "{} = {} is not allowed: {}",
            self.name, self.value, self.allowed
        )
    }
}

impl std::error::Error for ParamError {}

/// gamma(x3) = eps cos x3 / (1 - eps^2 cos^2 x3), the coupling of F_d into x4 (eq. RTACmodel4).
#[inline]
pub fn gamma<T: Scalar>(eps: f64, x3: T) -> T {
    gamma_of_cos(eps, trig::cos(x3))
}

/// gamma from c = cos x3.
#[inline]
pub fn gamma_of_cos<T: Scalar>(eps: f64, c: T) -> T {
    // eps c / (1 - eps^2 c^2), in the f64 operation order of the scalar formula.
    c * eps / (-(c * (eps * eps) * c) + 1.0)
}

/// The number type the equations are written in: f64 for simulation, or a dual number
/// (num-dual) for exact forward-mode derivatives of the same code.
pub trait Scalar: num_dual::DualNum<Primitive = f64> + Copy {}
impl<T: num_dual::DualNum<Primitive = f64> + Copy> Scalar for T {}

/// The constant `v` as a `T`.
#[inline]
pub fn c<T: Scalar>(v: f64) -> T {
    T::from(v)
}

/// Check a frequency list: `n_freq` in 0..=MAX_FREQ and every used omega finite and >= 0.
pub(crate) fn check_freqs(
    n_freq: usize,
    omega: &[f64; MAX_FREQ],
    prefix: &str,
) -> Result<(), ParamError> {
    if n_freq > MAX_FREQ {
        return Err(ParamError::new(
            format!("{prefix}n_freq"),
            n_freq,
            format!("an integer in 0..{MAX_FREQ}"),
        ));
    }
    for (i, w) in omega.iter().enumerate().take(n_freq) {
        if !w.is_finite() || *w < 0.0 {
            return Err(ParamError::new(
                format!("{prefix}omega[{}]", i + 1),
                w,
                "a finite frequency >= 0",
            ));
        }
    }
    Ok(())
}
