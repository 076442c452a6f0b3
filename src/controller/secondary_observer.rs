//! The additive-state-decomposition observer of Theorem 4, eq. (systemobserver).

use super::Design;
use crate::Scalar;

/// x_p hat = x - x_s hat, eq. (systemobserver).
#[inline]
pub fn primary_estimate<T: Scalar>(x: &[T; 4], x_s: &[T; 4]) -> [T; 4] {
    [x[0] - x_s[0], x[1] - x_s[1], x[2] - x_s[2], x[3] - x_s[3]]
}

/// phi(y, ydot) = [0, eps sin y - eps (y + a ydot), 0, 0]^T, second component only.
/// `sin_y` = sin y is passed in: the caller has it from one sincos with cos y.
#[inline]
pub fn phi2<T: Scalar>(eps: f64, a: f64, (y, sin_y): (T, T), ydot: T) -> T {
    sin_y * eps - (y + ydot * a) * eps
}

/// Row 2 of eq. (systemobserver): the only row where phi enters; it is s2 dot of NOTES.md
/// item 3. `phi_diff` = phi2(y, ydot) - phi2(r, 0) with y = x3, ydot = x4 measured (item 8).
#[inline]
pub fn s2_dot<T: Scalar>(eps: f64, a: f64, s: &[T; 4], phi_diff: T) -> T {
    -s[0] + (s[2] + s[3] * a) * eps + phi_diff
}

/// Eq. (systemobserver): x_s hat' = A x_s hat + B v_s + phi(y, ydot) - phi(r, 0).
pub fn derivatives<T: Scalar>(d: &Design, s: &[T; 4], v_s: T, phi_diff: T, ds: &mut [T]) {
    for (i, row) in d.a_mat.iter().enumerate() {
        ds[i] = row.iter().zip(s).map(|(a, s)| *s * *a).sum();
    }
    ds[1] += phi_diff;
    ds[3] += v_s;
}
