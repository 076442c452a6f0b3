//! One point of a robustness map: the closed loop of the two FMUs for one (case, r, eps)
//! and its figures (settling time, peak |u|, final error, status). The FMUs are unpacked
//! and loaded once by the caller; each point instantiates them afresh and sets every
//! parameter by name, as a user would.

use crate::Loop;
use fmi2_host::Fmu;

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
    /// The first communication point after which |y - r| < settle_tol to the end.
    pub t_settle: Option<f64>,
    pub peak_abs_u: f64,
    pub final_abs_err: f64,
    pub message: String,
}

/// The parameters of a point, by name: (fmu, variable, value).
pub fn settings(p: &Point) -> Result<Vec<(String, String, String)>, String> {
    let mut s: Vec<(String, String, String)> = vec![
        ("plant".into(), "eps".into(), p.eps.to_string()),
        ("ctrl".into(), "eps".into(), p.eps.to_string()),
        ("ctrl".into(), "r".into(), p.r.to_string()),
        ("plant".into(), "omega[1]".into(), p.omega.to_string()),
        ("ctrl".into(), "omega[1]".into(), p.omega.to_string()),
    ];
    s.extend(crate::paper_case(&p.case.to_string())?);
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
    let sets = match settings(p) {
        Ok(s) => s,
        Err(e) => return failed(Status::Failed, e),
    };
    let mut lp = match Loop::new(plant, ctrl, &sets, None, None, false) {
        Ok(lp) => lp,
        // The controller checks the design when initialization ends (Theorems 1-5).
        Err(e) if e.contains("fmi2ExitInitializationMode") => {
            return failed(Status::DesignRefused, e);
        }
        Err(e) => return failed(Status::Failed, e),
    };
    let n = (p.horizon / p.step).round() as u64;
    let (mut peak, mut last_bad, mut err) = (0.0f64, None, f64::NAN);
    for k in 0..=n {
        lp.t = k as f64 * p.step;
        if let Err(e) = lp.exchange() {
            return failed(Status::Failed, e);
        }
        err = (lp.x[2] - p.r).abs();
        peak = peak.max(lp.u[0].abs());
        if err.is_nan() || err >= p.settle_tol {
            last_bad = Some(k);
        }
        if !err.is_finite() || lp.x.iter().any(|v| v.abs() > 1e3) {
            return Outcome {
                peak_abs_u: peak,
                final_abs_err: err,
                ..failed(
                    Status::Diverged,
                    format!("the loop diverged at t = {}", lp.t),
                )
            };
        }
        if k < n
            && let Err(e) = lp.step(p.step)
        {
            return Outcome {
                peak_abs_u: peak,
                final_abs_err: err,
                ..failed(Status::Diverged, e)
            };
        }
    }
    let t_settle = match last_bad {
        None => Some(0.0),
        Some(k) if k < n => Some((k + 1) as f64 * p.step),
        Some(_) => None,
    };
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
