//! The one comparison of numbers every test uses: a maximum that propagates NaN (f64::max
//! drops it, so `errors.fold(0.0, f64::max) < tol` would pass on NaN).

/// The larger of `a` and `b`, or NaN if either is NaN.
pub fn max_nan(a: f64, b: f64) -> f64 {
    if a.is_nan() || b.is_nan() {
        f64::NAN
    } else {
        a.max(b)
    }
}

/// The largest of `errors` (0 for none), or NaN if any is NaN.
pub fn worst(errors: impl IntoIterator<Item = f64>) -> f64 {
    errors.into_iter().fold(0.0, max_nan)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nan_is_never_dropped() {
        assert!(worst([1e-20, f64::NAN, 1e-30]).is_nan());
        assert!(worst([f64::NAN]).is_nan());
        let fails_tol = worst([0.1, f64::NAN]) >= 1.0 || worst([0.1, f64::NAN]).is_nan();
        assert!(fails_tol, "a NaN error must fail `< tol`");
        assert_eq!(worst([1e-3, 2e-3]), 2e-3);
        assert_eq!(worst([]), 0.0);
        // What it replaces: f64::max drops the NaN.
        assert_eq!([1e-3, f64::NAN].into_iter().fold(0.0, f64::max), 1e-3);
    }
}
