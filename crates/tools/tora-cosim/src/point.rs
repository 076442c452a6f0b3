//! One point of a robustness map: the closed loop of the two FMUs for one (case, r, eps)
//! and its figures (settling time, peak |u|, final error, status). The FMUs are unpacked
//! and loaded once by the caller; each point instantiates them afresh and sets every
//! parameter by name, as a user would.

use crate::{Fmus, Loop, LoopError, Options, Role, Set};
use core::ops::ControlFlow;
use fmi2_host::Fmu;

/// The line protocol of `tora-batch` (and of the Python sweep, which checks it against
/// `tora-batch --fields`): the fields of an input line, whitespace-separated, and of an
/// output line, tab-separated.
pub const INPUT_FIELDS: [&str; 14] = [
    "id",
    "case",
    "r",
    "eps",
    "omega",
    "horizon",
    "step",
    "settle_tol",
    "sample_period",
    "u_max",
    "anti_windup",
    "noise_sigma",
    "derivatives",
    "tolerance",
];
pub const OUTPUT_FIELDS: [&str; 6] = [
    "id",
    "status",
    "t_settle",
    "peak_abs_u",
    "final_abs_err",
    "message",
];

/// What a point asks for.
#[derive(Debug, Clone, PartialEq)]
pub struct Point {
    pub case: u32,
    pub r: f64,
    pub eps: f64,
    /// The first disturbance frequency, in the plant and in the internal model.
    pub omega: f64,
    pub horizon: f64,
    pub step: f64,
    pub settle_tol: f64,
    /// The rig (the controller's parameters of the same names; 0 / true / 0 are the
    /// paper's controller): its sample period, its limit on the torque v, whether it
    /// uses anti-windup, and the noise on each of its four sensors.
    pub sample_period: f64,
    pub u_max: f64,
    pub anti_windup: bool,
    pub noise_sigma: f64,
    /// The coupling: the conformant sequential scheme, with (true) or without the FMUs'
    /// first-order input derivatives passed both ways ([`Options::derivatives`]): at the
    /// same step far more accurate, so a map may take a coarser step.
    pub derivatives: bool,
    /// The FMUs' integration tolerance (fmi2SetupExperiment), or 0 for their default.
    pub tolerance: f64,
}

/// How a point ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Status {
    Ok,
    NotSettled,
    DesignRefused,
    Diverged,
    Failed,
}

impl Status {
    pub fn name(self) -> &'static str {
        match self {
            Status::Ok => "ok",
            Status::NotSettled => "not_settled",
            Status::DesignRefused => "design_refused",
            Status::Diverged => "diverged",
            Status::Failed => "failed",
        }
    }
}

/// What a point gives.
#[derive(Debug, Clone, PartialEq)]
pub struct Outcome {
    pub status: Status,
    /// The first communication point after which |y - r| < settle_tol to the end, if the
    /// band then holds for at least [`MIN_HOLD`] of the horizon (else the point has not
    /// settled: a last-moment dip into the band is not settling).
    pub t_settle: Option<f64>,
    pub peak_abs_u: f64,
    pub final_abs_err: f64,
    pub message: String,
}

/// The most communication steps one point takes (so that no point runs without bound; the
/// Python sweep refuses such grids before any work).
pub const MAX_STEPS: u64 = 100_000_000;

/// The share of the horizon the band must hold at its end for a point to count as settled.
pub const MIN_HOLD: f64 = 0.1;

/// The parameters of a point: the paper's case, then the point's own values.
pub fn settings(fmus: &Fmus<'_>, p: &Point) -> Result<Vec<Set>, LoopError> {
    let mut s = fmus.case(&crate::system(), &p.case.to_string())?;
    for (role, name, value) in [
        (Role::Plant, "eps", p.eps),
        (Role::Ctrl, "eps", p.eps),
        (Role::Ctrl, "r", p.r),
        (Role::Plant, "omega[1]", p.omega),
        (Role::Ctrl, "omega[1]", p.omega),
        (Role::Ctrl, "sample_period", p.sample_period),
        (Role::Ctrl, "u_max", p.u_max),
    ] {
        s.push(fmus.real(role, name, value)?);
    }
    if p.noise_sigma != 0.0 {
        for i in 1..=4 {
            s.push(fmus.real(Role::Ctrl, &format!("noise_sigma[{i}]"), p.noise_sigma)?);
        }
    }
    s.push(fmus.typed(&crate::Setting {
        component: Role::Ctrl.name().into(),
        variable: "anti_windup".into(),
        value: p.anti_windup.to_string(),
    })?);
    Ok(s)
}

/// Run one point. A refused design or a diverging loop is an outcome, not an error.
pub fn run(plant: &Fmu, ctrl: &Fmu, p: &Point) -> Outcome {
    let failed = |status: Status, message: String| Outcome {
        status,
        t_settle: None,
        peak_abs_u: f64::NAN,
        final_abs_err: f64::NAN,
        message,
    };
    let fmus = Fmus { plant, ctrl };
    let system = crate::system();
    let sets = match settings(&fmus, p) {
        Ok(s) => s,
        Err(e) => return failed(Status::Failed, e.to_string()),
    };
    let opts = Options {
        derivatives: p.derivatives,
        tol: (p.tolerance > 0.0).then_some(p.tolerance),
        ..Options::default()
    };
    let mut lp = match Loop::new(&system, fmus, &sets, opts) {
        Ok(lp) => lp,
        // The controller checks the design when initialization ends (Theorems 1-5).
        Err(e) if e.is_refused_design() => return failed(Status::DesignRefused, e.to_string()),
        Err(e) => return failed(Status::Failed, e.to_string()),
    };
    let (y_at, u_at) = match (
        lp.position(&system, Role::Plant, "x3"),
        lp.position(&system, Role::Ctrl, "u"),
    ) {
        (Ok(y), Ok(u)) => (y, u),
        (Err(e), _) | (_, Err(e)) => return failed(Status::Failed, e.to_string()),
    };
    let steps = p.horizon / p.step;
    if !(steps.is_finite() && steps >= 1.0 && steps <= MAX_STEPS as f64) {
        return failed(
            Status::Failed,
            format!(
                "horizon {:e} over step {:e} is {steps:e} communication steps: a point takes 1 to {MAX_STEPS:e}",
                p.horizon, p.step
            ),
        );
    }
    let n = steps.round() as u64;
    let (mut peak, mut last_bad, mut err) = (0.0f64, None, f64::NAN);
    let mut diverged_at = None;
    let ran = lp.run(p.step, n, |lp, k| {
        let (x, u) = (lp.sent(Role::Plant), lp.sent(Role::Ctrl));
        let y = x.get(y_at).copied().unwrap_or(f64::NAN);
        err = (y - p.r).abs();
        peak = crate::max_nan(peak, u.get(u_at).copied().unwrap_or(f64::NAN).abs());
        if err.is_nan() || err >= p.settle_tol {
            last_bad = Some(k);
        }
        if !err.is_finite() || x.iter().any(|v| v.abs() > 1e3) {
            diverged_at = Some(lp.t);
            return ControlFlow::Break(());
        }
        ControlFlow::Continue(())
    });
    let diverged = |message: String| Outcome {
        peak_abs_u: peak,
        final_abs_err: err,
        ..failed(Status::Diverged, message)
    };
    match ran {
        // A step that fails (the FMU's integrator gives up) is the loop diverging.
        Err(
            e @ LoopError::Call {
                call: "fmi2DoStep", ..
            },
        ) => return diverged(e.to_string()),
        Err(e) => return failed(Status::Failed, e.to_string()),
        Ok(()) => {}
    }
    if let Some(t) = diverged_at {
        return diverged(format!("the loop diverged at t = {t}"));
    }
    let t_settle = match last_bad {
        None => Some(0.0),
        Some(k) if k < n => Some((k + 1) as f64 * p.step),
        Some(_) => None,
    }
    .filter(|t| p.horizon - t >= MIN_HOLD * p.horizon);
    Outcome {
        status: if t_settle.is_some() {
            Status::Ok
        } else {
            Status::NotSettled
        },
        t_settle,
        peak_abs_u: peak,
        final_abs_err: err,
        message: String::new(),
    }
}
