//! The disturbance observer of Theorem 1, eq. (observer).
//!
//! w_hat lives in the canonical coordinates of NOTES.md item 11: slot i is the pair
//! (w_hat[2i], w_hat[2i+1]) with dynamics omega_i [[0, 1], [-1, 0]] and C_d picking the
//! first entry of each pair.

use super::ControllerParams;
use crate::{Scalar, c};

/// F_d hat = l1 C_d^T w_hat, eq. (observer); w_hat tends to w / l1 (NOTES.md item 6).
#[inline]
pub fn estimate<T: Scalar>(l1: f64, n_freq: usize, w_hat: &[T]) -> T {
    (0..n_freq).map(|i| w_hat[2 * i]).sum::<T>() * l1
}

/// Eq. (observer): w_hat' = S w_hat + l1 gamma C_d (x4_hat - x4),
/// x4_hat' = -l2 (x4_hat - x4) - l1 gamma C_d^T w_hat + u, with u the full applied control
/// (NOTES.md item 7). `z` is [w_hat, x4_hat]; `g` is gamma(x3).
pub fn derivatives<T: Scalar>(p: &ControllerParams, z: &[T], x4: T, g: T, u: T, dz: &mut [T]) {
    let m = 2 * crate::MAX_FREQ;
    let innov = z[m] - x4;
    dz[..m].fill(c(0.0));
    let mut cdw = c::<T>(0.0);
    for i in 0..p.n_freq {
        let (a, b) = (z[2 * i], z[2 * i + 1]);
        dz[2 * i] = b * p.omega[i] + g * p.l1 * innov;
        dz[2 * i + 1] = a * -p.omega[i];
        cdw += a;
    }
    dz[m] = innov * -p.l2 - g * p.l1 * cdw + u;
}
