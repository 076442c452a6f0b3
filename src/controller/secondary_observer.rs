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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::controller::ControllerParams;

    // Away from a = 1, where L2 = 0 hides x_p hat's first two components and a ydot = ydot.
    const A: [f64; 3] = [0.3, 0.5, 2.0];

    #[test]
    fn the_primary_estimate_is_x_minus_the_secondary_estimate() {
        let (x, s) = ([0.4, -0.7, 1.1, 0.25], [0.1, 0.3, -0.2, 0.05]);
        let want = [0.4 - 0.1, -0.7 - 0.3, 1.1 + 0.2, 0.25 - 0.05];
        assert_eq!(primary_estimate(&x, &s), want);
    }

    #[test]
    fn phi_is_eps_sin_y_minus_eps_y_plus_a_ydot() {
        let (eps, y, yd): (f64, f64, f64) = (0.2, 0.6, -0.35);
        for a in A {
            let want = eps * y.sin() - eps * (y + a * yd);
            let got = phi2(eps, a, (y, y.sin()), yd);
            assert!((got - want).abs() < 1e-16, "a = {a}: {got} vs {want}");
        }
    }

    #[test]
    fn s2_dot_is_row_2_of_the_observer_through_the_design_matrix() {
        // NOTES.md item 3's closed form against A = A0 + B K^T + eps D (C + aB)^T as the
        // design builds it (row 2: -s1 + eps (s3 + a s4)), with the same phi difference.
        let s = [0.12, -0.4, 0.33, 0.9];
        let mut checked = 0;
        for a in A {
            let p = ControllerParams {
                a,
                ..Default::default()
            };
            let Ok((d, _)) = Design::new(p, 0.5) else {
                continue; // a design this test does not need to stabilise
            };
            let mut ds = [0.0; 4];
            derivatives(&d, &s, 0.0, 0.07, &mut ds);
            let closed: f64 = s2_dot(d.p.eps, a, &s, 0.07);
            assert!(
                (closed - ds[1]).abs() < 1e-15,
                "a = {a}: {closed} vs {}",
                ds[1]
            );
            let by_hand = -s[0] + d.p.eps * (s[2] + a * s[3]) + 0.07;
            assert!((closed - by_hand).abs() < 1e-15, "a = {a}");
            checked += 1;
        }
        assert!(
            checked >= 2,
            "only {checked} of the values of a gave a design"
        );
    }
}
