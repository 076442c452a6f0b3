//! Design checks and gains: A = A0 + B K^T + eps D (C + aB)^T (eq. RTACmodel_m_par), the
//! gains L1, L2, L3 of Proposition 1 as corrected in NOTES.md items 1-2, and the Hurwitz
//! conditions on A and A_a (eq. conditioncontrollerforpri).

use super::ControllerParams;
use crate::{MAX_FREQ, ParamError, check_freqs};
use nalgebra::DMatrix;

/// The paper's bound on b: 0 < b < 2(1 - 2|r|/pi) (Step 1 of Section 3.4; NOTES.md item 10).
#[inline]
pub fn b_bound(r: f64) -> f64 {
    2.0 * (1.0 - 2.0 * r.abs() / core::f64::consts::PI)
}

/// The warning when a new reference `r_new` (from `r_old`) leaves an explicitly set
/// backstepping gain `b` (0: the paper's rule, recomputed) at or above Theorem 3's bound.
pub fn b_warning(b: f64, r_old: f64, r_new: f64) -> Option<String> {
    (r_new != r_old && b != 0.0 && b >= b_bound(r_new)).then(|| {
        format!(
            "b = {b} is not below the bound 2(1 - 2|r|/pi) = {} for the new r = {r_new} (Theorem 3): \
             convergence is not guaranteed",
            b_bound(r_new)
        )
    })
}

/// A design is refused when max Re eig(A_a) > -MARGIN_RTOL ||A_a||_F: below that the sign
/// of the computed eigenvalue is rounding (with room for the sensitivity of the nearly
/// defective eigenvalues near +-j), and settling would take over 10^9 time units anyway.
pub const MARGIN_RTOL: f64 = 1e-10;
/// The 2 % settling time of the slowest mode is about 4 / |max Re eig(A_a)|.
pub const SETTLING_FACTOR: f64 = 4.0;
/// A design whose settling time exceeds this many time units gets a warning.
pub const SETTLING_WARN: f64 = 1e4;

/// A checked controller design.
#[derive(Debug, Clone, PartialEq)]
pub struct Design {
    pub p: ControllerParams,
    /// A = A0 + B K^T + eps D (C + aB)^T, row-major.
    pub a_mat: [[f64; 4]; 4],
    /// L1 = [1, C_d^T]^T (NOTES.md item 2); zero on unused slots.
    pub l1: [f64; 1 + 2 * MAX_FREQ],
    /// L2 = -(1/a) C - B - (1/a) H - K (NOTES.md item 1).
    pub l2: [f64; 4],
    /// L3 = -(1/a) L1 (NOTES.md item 2).
    pub l3: [f64; 1 + 2 * MAX_FREQ],
    /// max Re eig(A).
    pub max_re_a: f64,
    /// max Re eig(A_a).
    pub max_re_aa: f64,
}

fn positive(name: &str, v: f64) -> Result<(), ParamError> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(ParamError::new(name, v, "a finite number > 0"))
    }
}

impl Design {
    /// Check every design condition of Theorems 1-5 for reference `r` and build the gains.
    /// Returns warnings (an explicit b above the paper's bound) beside the design.
    pub fn new(p: ControllerParams, r: f64) -> Result<(Self, Vec<String>), ParamError> {
        let mut warnings = Vec::new();
        if !(p.eps > 0.0 && p.eps < 1.0) {
            return Err(ParamError::new("eps", p.eps, "the open interval (0, 1)"));
        }
        positive("a", p.a)?;
        positive("l1", p.l1)?;
        positive("l2", p.l2)?;
        for (i, k) in p.k.iter().enumerate() {
            if !k.is_finite() {
                return Err(ParamError::new(
                    format!("K[{}]", i + 1),
                    k,
                    "a finite number",
                ));
            }
        }
        let half_pi = core::f64::consts::FRAC_PI_2;
        if !(r.abs() < half_pi) {
            return Err(ParamError::new(
                "r",
                r,
                format!("|r| < pi/2 = {half_pi:.6} (Section 2)"),
            ));
        }
        check_freqs(p.n_freq, &p.omega, "")?;
        for i in 0..p.n_freq {
            let w = p.omega[i];
            let name = format!("omega[{}]", i + 1);
            if w <= 0.0 {
                return Err(ParamError::new(
                    name,
                    w,
                    "> 0 (the 0 eigenvalue is already the integrator of S_a)",
                ));
            }
            if (w - 1.0).abs() < 1e-6 {
                return Err(ParamError::new(
                    name,
                    w,
                    "any frequency but 1: S may not have eigenvalues +-j (Proposition 1, Remark 5)",
                ));
            }
            for j in 0..i {
                if (p.omega[j] - w).abs() < 1e-9 * w.max(1.0) {
                    return Err(ParamError::new(
                        name,
                        w,
                        format!("distinct from omega[{}] = {}", j + 1, p.omega[j]),
                    ));
                }
            }
        }
        if let Some(b) = p.b {
            positive("b", b)?;
            if b >= b_bound(r) {
                warnings.push(format!(
                    "b = {b} is not below the bound 2(1 - 2|r|/pi) = {} for r = {r} (Theorem 3): \
                     convergence is not guaranteed",
                    b_bound(r)
                ));
            }
        }
        let (eps, a, k) = (p.eps, p.a, p.k);
        let a_mat = [
            [0.0, 1.0, 0.0, 0.0],
            [-1.0, 0.0, eps, eps * a],
            [0.0, 0.0, 0.0, 1.0],
            [k[0], k[1], k[2], k[3]],
        ];
        let mut l1 = [0.0; 1 + 2 * MAX_FREQ];
        l1[0] = 1.0;
        for i in 0..p.n_freq {
            l1[1 + 2 * i] = 1.0;
        }
        let l3 = l1.map(|v| -v / a);
        // L2 = -(1/a) C - B - (1/a) H - K with C = e3, B = e4, H = [0, eps, 0, 1].
        let l2 = [
            -k[0],
            -eps / a - k[1],
            -1.0 / a - k[2],
            -1.0 - 1.0 / a - k[3],
        ];
        let am = DMatrix::from_fn(4, 4, |i, j| a_mat[i][j]);
        let max_re_a = max_real_eig(&am);
        if !(max_re_a < 0.0) {
            return Err(ParamError::new(
                "K",
                format!("{k:?}"),
                format!(
                    "gains making A = A0 + B K^T + eps D (C + aB)^T Hurwitz; max Re eig(A) = {max_re_a:.6}"
                ),
            ));
        }
        let d = Design {
            p,
            a_mat,
            l1,
            l2,
            l3,
            max_re_a,
            max_re_aa: 0.0,
        };
        let max_re_aa = max_real_eig(&d.a_a());
        if !(max_re_aa < 0.0) {
            return Err(ParamError::new(
                "omega",
                format!("{:?}", &d.p.omega[..d.p.n_freq]),
                format!("an internal model making A_a Hurwitz; max Re eig(A_a) = {max_re_aa:.6}"),
            ));
        }
        // A margin at rounding level is no margin: the computed sign means nothing and the
        // loop would not settle in any useful time.
        let margin_floor = MARGIN_RTOL * d.a_a().norm().max(1.0);
        if max_re_aa > -margin_floor {
            return Err(ParamError::new(
                "omega",
                format!("{:?}", &d.p.omega[..d.p.n_freq]),
                format!(
                    "an internal model making A_a Hurwitz by more than rounding: max Re eig(A_a) = \
                     {max_re_aa:.3e} is within {margin_floor:.1e} of the imaginary axis \
                     (a frequency too close to 1? Remark 5)"
                ),
            ));
        }
        let t_settle = SETTLING_FACTOR / -max_re_aa;
        if t_settle > SETTLING_WARN {
            warnings.push(format!(
                "the slowest designed mode decays like exp({max_re_aa:.3e} t): settling takes about \
                 4/|max Re eig(A_a)| = {t_settle:.3e} time units (more than {SETTLING_WARN:e})"
            ));
        }
        Ok((Design { max_re_aa, ..d }, warnings))
    }

    /// A_a = [[S_a, L1 (C + aB)^T], [B L3^T, A + B L2^T]], eq. (conditioncontrollerforpri),
    /// over the used frequency slots only.
    pub fn a_a(&self) -> DMatrix<f64> {
        let m = 1 + 2 * self.p.n_freq;
        let n = m + 4;
        let mut aa = DMatrix::zeros(n, n);
        for i in 0..self.p.n_freq {
            aa[(1 + 2 * i, 2 + 2 * i)] = self.p.omega[i];
            aa[(2 + 2 * i, 1 + 2 * i)] = -self.p.omega[i];
        }
        for i in 0..m {
            // (C + aB)^T = [0, 0, 1, a]
            aa[(i, m + 2)] = self.l1[i];
            aa[(i, m + 3)] = self.l1[i] * self.p.a;
            aa[(m + 3, i)] = self.l3[i];
        }
        for i in 0..4 {
            for j in 0..4 {
                aa[(m + i, m + j)] = self.a_mat[i][j] + if i == 3 { self.l2[j] } else { 0.0 };
            }
        }
        aa
    }

    /// The eigenvalues of A, as (re, im) pairs.
    pub fn eig_a(&self) -> Vec<(f64, f64)> {
        let am = DMatrix::from_fn(4, 4, |i, j| self.a_mat[i][j]);
        am.complex_eigenvalues()
            .iter()
            .map(|c| (c.re, c.im))
            .collect()
    }
}

fn max_real_eig(m: &DMatrix<f64>) -> f64 {
    if m.iter().any(|v| !v.is_finite()) {
        return f64::NAN;
    }
    m.complex_eigenvalues()
        .iter()
        .map(|c| c.re)
        // NaN-propagating (f64::max would drop a NaN eigenvalue and pass the check).
        .fold(
            f64::NEG_INFINITY,
            |m, x| if x.is_nan() || x > m { x } else { m },
        )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn design(p: ControllerParams) -> Design {
        Design::new(p, 0.5).unwrap().0
    }

    #[test]
    fn eigenvalues_of_a_match_notes_item_4() {
        let d = design(ControllerParams::default());
        assert!((d.max_re_a - -0.0099980).abs() < 1e-6, "{}", d.max_re_a);
        let mut e = d.eig_a();
        e.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
        let want = [
            (-1.0, 0.0),
            (-0.9800041, 0.0),
            (-0.0099980, -1.0101010),
            (-0.0099980, 1.0101010),
        ];
        // A is 4x4: four eigenvalues (a zip over a shorter list would check nothing).
        assert_eq!(e.len(), want.len(), "{e:?}");
        for (g, w) in e.iter().zip(want) {
            assert!(
                (g.0 - w.0).abs() < 1e-6 && (g.1 - w.1).abs() < 1e-6,
                "{e:?}"
            );
        }
    }

    #[test]
    fn l2_vanishes_for_a_equal_1() {
        let d = design(ControllerParams::default());
        assert!(d.l2.iter().all(|v| v.abs() < 1e-15), "{:?}", d.l2);
        assert_eq!(d.l3[0], -1.0);
        assert_eq!(d.l1[1], 1.0);
        assert_eq!(d.l1[2], 0.0);
    }

    #[test]
    fn a_a_max_real_part_matches_notes_item_4() {
        let d1 = design(ControllerParams::default());
        assert!(
            (d1.max_re_aa - -0.018618).abs() < 1e-6,
            "case 1: {}",
            d1.max_re_aa
        );
        let d2 = design(ControllerParams::paper_case2());
        assert!(
            (d2.max_re_aa - -0.008376).abs() < 1e-6,
            "case 2: {}",
            d2.max_re_aa
        );
    }

    #[test]
    fn corrected_l2_keeps_a_a_stable_for_a_below_1() {
        // NOTES.md item 1: only L2 = ... - K (not - K/a) keeps A_a Hurwitz for a = 0.25, 0.5.
        for a in [0.25, 0.5, 2.0] {
            let p = ControllerParams {
                a,
                ..Default::default()
            };
            let (d, _) = Design::new(p, 0.5).unwrap();
            assert!(d.max_re_aa < 0.0, "a = {a}: {}", d.max_re_aa);
        }
    }

    #[test]
    fn frequency_one_is_refused_with_remark_5() {
        let mut p = ControllerParams::default();
        p.omega[0] = 1.0;
        let e = Design::new(p, 0.5).unwrap_err();
        assert_eq!(e.name, "omega[1]");
        assert!(e.allowed.contains("Remark 5"), "{e}");
    }

    #[test]
    fn a_margin_at_rounding_level_is_refused_and_a_slow_design_warned() {
        // omega = 1.000002 passes Remark 5's 1e-6 band, but max Re eig(A_a) = -2.8e-13.
        let mut p = ControllerParams::default();
        p.omega[0] = 1.000002;
        let e = Design::new(p.clone(), 0.5).unwrap_err();
        assert_eq!(e.name, "omega");
        assert!(e.allowed.contains("max Re eig(A_a) = -2.8"), "{e}");
        // omega = 1.01: margin -7.2e-6, a settling time of about 5.6e5: accepted, warned.
        p.omega[0] = 1.01;
        let (d, w) = Design::new(p, 0.5).unwrap();
        assert!((d.max_re_aa - -7.175e-6).abs() < 1e-8, "{}", d.max_re_aa);
        assert_eq!(w.len(), 1, "{w:?}");
        assert!(
            w[0].contains("settling takes about") && w[0].contains("5.575e5"),
            "{}",
            w[0]
        );
        // The paper's cases are neither refused nor warned.
        for p in [ControllerParams::default(), ControllerParams::paper_case2()] {
            let (_, w) = Design::new(p, 0.5).unwrap();
            assert!(w.is_empty(), "{w:?}");
        }
    }

    #[test]
    fn bad_parameters_are_named() {
        let e = Design::new(
            ControllerParams {
                a: 0.0,
                ..Default::default()
            },
            0.5,
        )
        .unwrap_err();
        assert_eq!(e.name, "a");
        let e = Design::new(ControllerParams::default(), 1.6).unwrap_err();
        assert_eq!(e.name, "r");
        let mut p = ControllerParams::paper_case2();
        p.omega[1] = 2.0;
        let e = Design::new(p, 0.5).unwrap_err();
        assert!(e.allowed.contains("distinct"), "{e}");
        let e = Design::new(
            ControllerParams {
                k: [0.0, 0.0, 1.0, 1.0],
                ..Default::default()
            },
            0.5,
        )
        .unwrap_err();
        assert!(e.allowed.contains("max Re eig(A)"), "{e}");
    }

    #[test]
    fn explicit_b_above_bound_warns_with_the_bound() {
        let p = ControllerParams {
            b: Some(1.5),
            ..Default::default()
        };
        let (_, w) = Design::new(p, 0.5).unwrap();
        assert_eq!(w.len(), 1);
        assert!(w[0].contains("2(1 - 2|r|/pi) = 1"), "{}", w[0]);
        // The paper's own choice is 0.75 times the bound.
        assert!((0.75 * b_bound(0.5) - 1.5 * (1.0 - 1.0 / core::f64::consts::PI)).abs() < 1e-15);
    }

    /// b_warning: only an explicit b (not 0), only for a changed r, only at or above the
    /// bound 2(1 - 2|r|/pi) of the new r, and the message names b, the bound and r.
    #[test]
    fn a_new_r_warns_only_when_it_puts_an_explicit_b_at_or_above_the_bound() {
        // r = 0.25: bound 2(1 - 0.5/pi) = 1.681690...
        let bound = b_bound(0.25);
        assert!((bound - 2.0 * (1.0 - 0.5 / core::f64::consts::PI)).abs() < 1e-15);
        let w = b_warning(1.7, 0.5, 0.25).unwrap();
        assert!(w.starts_with("b = 1.7 is not below the bound"), "{w}");
        assert!(
            w.contains(&format!("= {bound} for the new r = 0.25")),
            "{w}"
        );
        // Exactly at the bound warns (Theorem 3 needs b strictly below it).
        assert!(b_warning(bound, 0.5, 0.25).is_some());
        // Just below the bound, b = 0 (the paper's rule, recomputed) and an unchanged r: none.
        assert_eq!(b_warning(1.68, 0.5, 0.25), None);
        assert_eq!(b_warning(0.0, 0.5, 1.5), None);
        assert_eq!(b_warning(1.7, 0.25, 0.25), None);
        // The bound uses |r|: a negative r is the same.
        assert!(b_warning(1.7, 0.5, -0.25).is_some());
        assert_eq!(b_warning(1.68, 0.5, -0.25), None);
    }
}
