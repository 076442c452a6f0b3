//! The backstepping stabiliser of the secondary system, eq. (RTAC_controlforsecon), with
//! the true time derivative of psi (NOTES.md item 3).

use super::ControllerParams;
use super::secondary_observer::s2_dot;
use crate::Scalar;

/// v_s = x3s' - 2 x4s' - K^T x_s - psi dot, eq. (RTAC_controlforsecon), evaluated on the
/// observer state s = x_s hat; psi dot is the exact derivative along the observer dynamics
/// (NOTES.md item 3), so it contains no v_s and there is no algebraic loop.
/// `sin_r` = sin r and `phi_diff` = phi2(y, ydot) - phi2(r, 0) are passed in because they
/// only change with the measurement and the reference.
pub fn v_s<T: Scalar>(p: &ControllerParams, b: T, s: &[T; 4], r: T, sin_r: T, phi_diff: T) -> T {
    let eps = p.eps;
    let q = s[1] * s[1] + 1.0;
    let (sin_sr, cos_sr) = crate::trig::sin_cos(s[2] + r);
    // f = -s1 + eps sin(s3 + r) - eps sin r, psi = b f / (1 + s2^2).
    let f = -s[0] + sin_sr * eps - sin_r * eps;
    let psi = b * f / q;
    // eq. (RTAC_Transfer): x3s' = x3s + b atan x2s; eq. (Secondarysubsys2def1).
    let x3p = s[2] + b * crate::trig::atan(s[1]);
    let x4p = x3p + s[3] + psi;
    let s2d = s2_dot(eps, p.a, s, phi_diff);
    let psi_dot = -(b * 2.0) * s[1] * f * s2d / (q * q) + b * (-s[1] + cos_sr * eps * s[3]) / q;
    let ks: T = p.k.iter().zip(s).map(|(k, s)| *s * *k).sum();
    x3p - x4p * 2.0 - ks - psi_dot
}
