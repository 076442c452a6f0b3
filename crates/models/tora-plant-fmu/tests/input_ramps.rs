//! Input derivatives (fmi2SetRealInputDerivatives, order 1) through the C ABI: the ramp set
//! at t_k is continued from t_k until the master sets the input again, never re-based at a
//! communication point, against the closed form of the plant's equations.
//! With eps = 1e-12 and no disturbance, x4' = u (eq. RTACmodel4), so u = 1 + 2t set once
//! at t = 0 gives x4(t) = t + t^2, however the master splits time.

#![allow(clippy::unwrap_used)]

use fmi2_export::Model;
use fmi2_host::{Instance, Kind, OK};
use tora_plant::PlantFmu;

static R: std::sync::LazyLock<tora_plant::Refs> = std::sync::LazyLock::new(PlantFmu::refs);

fn quiet_plant(i: &Instance) {
    assert_eq!(i.set_real(&[R.eps], &[1e-12]), OK);
    for a in R.exo.amp {
        assert_eq!(i.set_real(&[a], &[0.0]), OK);
    }
    assert_eq!(i.init(None, None), OK);
}

fn x4(i: &Instance) -> f64 {
    let mut v = [0.0];
    assert_eq!(i.get_real(&[R.x[3]], &mut v), OK);
    v[0]
}

#[test]
fn a_ramp_set_once_is_continued_over_every_later_step() {
    let fmu = fmi2_testkit::load::<PlantFmu>("ramps").unwrap();
    for n in [1, 2, 4, 10, 100] {
        let i = fmu.instantiate("plant", Kind::CoSimulation, false).unwrap();
        quiet_plant(&i);
        assert_eq!(i.set_real(&[R.u], &[1.0]), OK);
        assert_eq!(i.set_input_derivatives(&[R.u], &[2.0]), OK);
        let h = 1.0 / n as f64;
        for k in 0..n {
            assert_eq!(i.do_step(k as f64 * h, h), OK);
        }
        // The integral of 1 + 2t over [0, 1] (it was 2 / 1.5 / 1.25 / 1.1 / 1.01).
        assert!((x4(&i) - 2.0).abs() < 1e-9, "{n} steps: x4(1) = {}", x4(&i));
        // Between steps the FMU reports the input it applies: u(1) = 3.
        let mut u = [0.0];
        assert_eq!(i.get_real(&[R.u], &mut u), OK);
        assert!((u[0] - 3.0).abs() < 1e-12, "{n} steps: u(1) = {}", u[0]);
        // A new value without a derivative is held from then on: x4(2) = 2 + 5.
        assert_eq!(i.set_real(&[R.u], &[5.0]), OK);
        for k in 0..n {
            assert_eq!(i.do_step(1.0 + k as f64 * h, h), OK);
        }
        assert!((x4(&i) - 7.0).abs() < 1e-9, "{n} steps: x4(2) = {}", x4(&i));
    }
}

/// A derivative set later starts its ramp from the input's value then: u = 1 held over
/// [0, 1], then u' = 2 from t = 1: x4(2) = 1 + (1 + 1) = 3 (the integral of 1 + 2(t - 1)).
#[test]
fn a_derivative_set_later_ramps_from_the_value_then() {
    let fmu = fmi2_testkit::load::<PlantFmu>("ramps_later").unwrap();
    let i = fmu.instantiate("plant", Kind::CoSimulation, false).unwrap();
    quiet_plant(&i);
    assert_eq!(i.set_real(&[R.u], &[1.0]), OK);
    for k in 0..4 {
        assert_eq!(i.do_step(k as f64 * 0.25, 0.25), OK);
    }
    assert_eq!(i.set_input_derivatives(&[R.u], &[2.0]), OK);
    for k in 0..4 {
        assert_eq!(i.do_step(1.0 + k as f64 * 0.25, 0.25), OK);
    }
    assert!((x4(&i) - 3.0).abs() < 1e-9, "x4(2) = {}", x4(&i));
}
