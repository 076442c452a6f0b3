//! The internal-model tracking controller of the primary system, Theorem 2,
//! eq. (controllerforpri), with S_a = diag(0, S) and the gains of Proposition 1 as
//! corrected in NOTES.md items 1-2.

use super::Design;
use crate::{Scalar, c};

/// e_p = (C + aB)^T x_p - r, eq. (definition).
#[inline]
pub fn filtered_error<T: Scalar>(a: f64, x_p: &[T; 4], r: T) -> T {
    x_p[2] + x_p[3] * a - r
}

/// v_p = L2^T x_p + L3^T xi, eq. (controllerforpri).
#[inline]
pub fn v_p<T: Scalar>(d: &Design, xi: &[T], x_p: &[T; 4]) -> T {
    let l2x: T = d.l2.iter().zip(x_p).map(|(l, x)| *x * *l).sum();
    // The integrator and the used frequency slots: the unused ones are 0 (and their
    // gains too), which would add nothing.
    let used = 1 + 2 * d.p.n_freq;
    let l3xi: T = (d.l3.iter().zip(xi).take(used)).map(|(l, x)| *x * *l).sum();
    l2x + l3xi
}

/// xi' = S_a xi + L1 e_p, eq. (controllerforpri); xi[0] is the integrator (the 0 of S_a).
pub fn xi_derivatives<T: Scalar>(d: &Design, xi: &[T], e_p: T, dxi: &mut [T]) {
    dxi.fill(c(0.0));
    dxi[0] = e_p * d.l1[0];
    for i in 0..d.p.n_freq {
        let (a, b) = (xi[1 + 2 * i], xi[2 + 2 * i]);
        dxi[1 + 2 * i] = b * d.p.omega[i] + e_p * d.l1[1 + 2 * i];
        dxi[2 + 2 * i] = a * -d.p.omega[i] + e_p * d.l1[2 + 2 * i];
    }
}
