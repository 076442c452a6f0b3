//! The internal-model tracking controller of the primary system, Theorem 2,
//! eq. (controllerforpri), with S_a = diag(0, S) and the gains of Proposition 1 as
//! corrected in NOTES.md items 1-2.

use super::Design;

/// e_p = (C + aB)^T x_p - r, eq. (definition).
#[inline]
pub fn filtered_error(a: f64, x_p: &[f64; 4], r: f64) -> f64 {
    x_p[2] + a * x_p[3] - r
}

/// v_p = L2^T x_p + L3^T xi, eq. (controllerforpri).
#[inline]
pub fn v_p(d: &Design, xi: &[f64], x_p: &[f64; 4]) -> f64 {
    let l2x: f64 = d.l2.iter().zip(x_p).map(|(l, x)| l * x).sum();
    let l3xi: f64 = d.l3.iter().zip(xi).map(|(l, x)| l * x).sum();
    l2x + l3xi
}

/// xi' = S_a xi + L1 e_p, eq. (controllerforpri); xi[0] is the integrator (the 0 of S_a).
pub fn xi_derivatives(d: &Design, xi: &[f64], e_p: f64, dxi: &mut [f64]) {
    dxi.fill(0.0);
    dxi[0] = d.l1[0] * e_p;
    for i in 0..d.p.n_freq {
        let (a, b) = (xi[1 + 2 * i], xi[2 + 2 * i]);
        dxi[1 + 2 * i] = d.p.omega[i] * b + d.l1[1 + 2 * i] * e_p;
        dxi[2 + 2 * i] = -d.p.omega[i] * a + d.l1[2 + 2 * i] * e_p;
    }
}
