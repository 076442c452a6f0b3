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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::controller::ControllerParams;
    use fmi2_testkit::compare::max_nan;

    #[test]
    fn the_filtered_error_is_c_plus_a_b_transposed_x_minus_r_away_from_a_1() {
        // C = e3, B = e4: (C + aB)^T x = x3 + a x4 (eq. (definition)).
        let x = [0.3, -1.2, 0.7, 2.5];
        for a in [0.25, 0.5, 1.0, 3.0] {
            let want = 0.7 + a * 2.5 - 0.4;
            let got = filtered_error(a, &x, 0.4);
            assert!((got - want).abs() < 1e-15, "a = {a}: {got} vs {want}");
        }
    }

    /// Theorem 2's conclusion on the primary system itself, eq. (RTACprimary1),
    /// x_p' = A x_p + B v_p + g(t), integrated here by RK4: with a = 0.5 and four
    /// frequencies in the internal model, a disturbance made of a constant and a sinusoid at
    /// each frequency, entering x2 and x4 as d and phi do, leaves y_p -> r and y_p' -> 0.
    #[test]
    fn theorem_2_the_primary_system_tracks_r_against_every_internal_model_frequency() {
        let mut p = ControllerParams {
            a: 0.5,
            n_freq: 4,
            ..Default::default()
        };
        p.omega[..4].copy_from_slice(&[2.0, 1.5, 3.0, 0.7]);
        let r = 0.3;
        let d = Design::new(p, r)
            .map(|(d, _)| d)
            .unwrap_or_else(|e| panic!("{e}"));
        let m = 1 + 2 * d.p.n_freq;
        let g = |t: f64| -> [f64; 4] {
            let s = 0.05
                + 0.04 * (2.0 * t).sin()
                + 0.03 * (1.5 * t + 0.4).cos()
                + 0.02 * (3.0 * t).sin()
                + 0.05 * (0.7 * t + 1.0).sin();
            // Where D F_d and phi enter (x2, x4): y_p' = x4 stays exact.
            [0.0, s, 0.0, 0.5 * s]
        };
        let rhs = |t: f64, z: &[f64]| -> Vec<f64> {
            let (xi, x) = z.split_at(m);
            let x: [f64; 4] = [x[0], x[1], x[2], x[3]];
            let mut dz = vec![0.0; m + 4];
            let e_p = filtered_error(d.p.a, &x, r);
            xi_derivatives(&d, xi, e_p, &mut dz[..m]);
            let v = v_p(&d, xi, &x);
            let gt = g(t);
            for i in 0..4 {
                let ax: f64 = (0..4).map(|j| d.a_mat[i][j] * x[j]).sum();
                dz[m + i] = ax + if i == 3 { v } else { 0.0 } + gt[i];
            }
            dz
        };
        let (h, n) = (0.01, 300_000);
        let mut z = vec![0.0; m + 4];
        let (mut worst_late, mut moved) = (0.0f64, 0.0f64);
        for k in 0..n {
            let t = k as f64 * h;
            let k1 = rhs(t, &z);
            let y2: Vec<f64> = z.iter().zip(&k1).map(|(z, k)| z + 0.5 * h * k).collect();
            let k2 = rhs(t + 0.5 * h, &y2);
            let y3: Vec<f64> = z.iter().zip(&k2).map(|(z, k)| z + 0.5 * h * k).collect();
            let k3 = rhs(t + 0.5 * h, &y3);
            let y4: Vec<f64> = z.iter().zip(&k3).map(|(z, k)| z + h * k).collect();
            let k4 = rhs(t + h, &y4);
            for i in 0..z.len() {
                z[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
            }
            let (y, yd) = (z[m + 2], z[m + 3]);
            moved = max_nan(moved, (y - r).abs());
            if k >= n - 10_000 {
                worst_late = max_nan(worst_late, max_nan((y - r).abs(), yd.abs()));
            }
        }
        println!(
            "max Re eig(A_a) {:.4}, |y_p - r| up to {moved:.3}, over the last 100: {worst_late:.2e}",
            d.max_re_aa
        );
        assert!(moved > 0.1, "the primary system never left r: {moved}");
        assert!(worst_late < 5e-9, "{worst_late:e}"); // measured 5.5e-10 (RK4 at h = 0.01)
    }
}
