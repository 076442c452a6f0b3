//! The physical plant FMU through its C ABI against the benchmark's two equations written
//! here (Bupp, Bernstein, Coppola 1998), away from the benchmark's parameters:
//!     (M + m) q'' + m e cos(theta) theta'' = -k q + m e theta'^2 sin(theta) + F
//!     m e cos(theta) q'' + (I + m e^2) theta'' = N
//! with F = bias + amp sin(omega t + phase) + F_ext. The states start at the x0 set.
#![allow(clippy::unwrap_used)]

use fmi2_host::{DISCARD, Kind, OK};
use rtac_plant::RtacPlantFmu;

#[test]
fn the_derivatives_satisfy_the_benchmarks_equations_at_the_initial_state() {
    let fmu = fmi2_testkit::load::<RtacPlantFmu>("equations").unwrap();
    let vr = |n: &str| fmu.desc.vr(n).unwrap();
    let (m_cart, m, e, inertia, k) = (2.0, 0.2, 0.05, 3e-4, 150.0);
    let (bias, amp, omega, phase) = (0.3, 0.4, 3.0, 0.2);
    let (n, f_ext) = (0.05, -0.3);
    let q0 = [0.01, -0.2, 0.7, 3.0];
    for kind in [Kind::CoSimulation, Kind::ModelExchange] {
        let i = fmu.instantiate("plant", kind, false).unwrap();
        let names = [
            "M", "m", "e", "I", "k", "bias", "amp[1]", "omega[1]", "phase[1]",
        ];
        let values = [m_cart, m, e, inertia, k, bias, amp, omega, phase];
        for (name, v) in names.iter().zip(values) {
            assert_eq!(i.set_real(&[vr(name)], &[v]), OK, "{name}");
        }
        for (name, v) in ["q0", "q_dot0", "theta0", "theta_dot0"].iter().zip(q0) {
            assert_eq!(i.set_real(&[vr(name)], &[v]), OK, "{name}");
        }
        assert_eq!(i.set_real(&[vr("N"), vr("F_ext")], &[n, f_ext]), OK);
        assert_eq!(i.setup(None, 0.0, None).max(i.enter_init()), OK);
        let get = |name: &str| i.real(name);
        let x = ["q", "q_dot", "theta", "theta_dot"].map(get);
        assert_eq!(x, q0, "the states start at x0");
        let force = bias + amp * phase.sin() + f_ext;
        assert!((get("F_d") - force).abs() < 1e-15, "F_d {}", get("F_d"));
        assert_eq!((get("der(q)"), get("der(theta)")), (q0[1], q0[3]));
        let (qdd, thdd) = (get("der(q_dot)"), get("der(theta_dot)"));
        let (c, s) = (q0[2].cos(), q0[2].sin());
        let eq1 =
            (m_cart + m) * qdd + m * e * c * thdd + k * q0[0] - m * e * q0[3] * q0[3] * s - force;
        let eq2 = m * e * c * qdd + (inertia + m * e * e) * thdd - n;
        // Terms of size about 1: measured 1.9e-16 and 0.
        assert!(eq1.abs() < 1e-15 && eq2.abs() < 1e-15, "{eq1:e} {eq2:e}");
    }
}

#[test]
fn an_initial_state_that_is_not_finite_is_refused_by_name() {
    let fmu = fmi2_testkit::load::<RtacPlantFmu>("x0").unwrap();
    let i = fmu.instantiate("plant", Kind::CoSimulation, false).unwrap();
    let theta0 = fmu.desc.vr("theta0").unwrap();
    assert_eq!(i.set_real(&[theta0], &[f64::INFINITY]), DISCARD);
    let log = i.log.take();
    assert!(
        log.iter().any(|m| m.text.contains("theta0 = inf")),
        "{log:?}"
    );
    // Nothing changed: the instance initializes at the start value.
    assert_eq!(i.init(None, None), OK);
    assert_eq!(i.real("theta"), 0.0);
}
