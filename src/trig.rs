//! The trigonometry of the equations, by the `libm` crate (pure Rust): the same bits on
//! every platform, sin and cos of one argument with one range reduction, and fewer
//! instructions than the platform's libm on the per-step paths.
//!
//! Generic over the scalar with the first-order chain rule: exact for f64 and for the
//! first-order dual numbers (`Dual64`) the FMUs differentiate with, not for higher-order
//! ones.

use crate::Scalar;

/// The derivative part of `x` (0 in f64), which the chain rule scales.
#[inline(always)]
fn tangent<T: Scalar>(x: T) -> T {
    x - T::from(x.re())
}

/// (sin x, cos x).
#[inline]
pub fn sin_cos<T: Scalar>(x: T) -> (T, T) {
    let (s, c) = libm::sincos(x.re());
    if T::NDERIV == 0 {
        return (T::from(s), T::from(c));
    }
    let dx = tangent(x);
    (dx * c + s, dx * -s + c)
}

/// sin x: [`sin_cos`]'s sine (one trigonometric routine on the per-step paths; sin, cos
/// and sincos each would be code of their own in the instruction cache).
#[inline]
pub fn sin<T: Scalar>(x: T) -> T {
    sin_cos(x).0
}

/// cos x: [`sin_cos`]'s cosine.
#[inline]
pub fn cos<T: Scalar>(x: T) -> T {
    sin_cos(x).1
}

/// atan x.
#[inline]
pub fn atan<T: Scalar>(x: T) -> T {
    let (re, a) = (x.re(), libm::atan(x.re()));
    if T::NDERIV == 0 {
        return T::from(a);
    }
    tangent(x) * (1.0 / (1.0 + re * re)) + a
}

#[cfg(test)]
mod tests {
    use super::*;
    use num_dual::Dual64;

    /// Arguments of every size the models meet: angles, and omega t up to 1e4.
    fn args() -> impl Iterator<Item = f64> {
        (-400..=400)
            .map(|k| k as f64 * 0.01 + 1e-3)
            .chain((0..200).map(|k| k as f64 * 53.7 - 3000.0))
    }

    #[test]
    fn values_are_the_platform_s_to_an_ulp() {
        // Two independent libraries, each within an ulp of the truth, are within two of each other.
        let ulp = |v: f64| 2.0 * f64::EPSILON * v.abs().max(f64::MIN_POSITIVE);
        for x in args() {
            let (s, c) = sin_cos(x);
            assert!((s - x.sin()).abs() <= ulp(x.sin()), "sin {x}");
            assert!((c - x.cos()).abs() <= ulp(x.cos()), "cos {x}");
            assert_eq!((sin(x), cos(x)), (s, c), "sin_cos and sin, cos at {x}");
            assert!((atan(x) - x.atan()).abs() <= ulp(x.atan()), "atan {x}");
        }
    }

    #[test]
    fn dual_numbers_carry_the_derivatives() {
        for x in args() {
            let d = Dual64::new(x, 1.0);
            let (s, c) = sin_cos(d);
            assert_eq!((s.re, c.re), sin_cos(x));
            assert_eq!((s.eps, c.eps), (libm::cos(x), -libm::sin(x)));
            assert_eq!((sin(d).eps, cos(d).eps), (libm::cos(x), -libm::sin(x)));
            assert_eq!(atan(d).eps, 1.0 / (1.0 + x * x));
            assert_eq!(atan(d).re, atan(x));
        }
        // A seed other than 1 scales the derivative.
        let (s, _) = sin_cos(Dual64::new(0.3, 2.5));
        assert_eq!(s.eps, 2.5 * libm::cos(0.3));
    }
}
