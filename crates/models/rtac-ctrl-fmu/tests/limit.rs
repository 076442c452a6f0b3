//! The torque limit N_max is never exceeded, exactly: the limit acts on v inside the
//! controller (N_max / torque scale) and the map back to N rounds, so the reported N is
//! clipped against N_max as the user set it; checked at many limits, with and without
//! anti-windup.
#![allow(clippy::unwrap_used)]

use fmi2_host::{Fmu, Kind, OK};
use rtac_ctrl::RtacCtrlFmu;

static V: std::sync::LazyLock<rtac_ctrl::Refs> =
    std::sync::LazyLock::new(<RtacCtrlFmu as fmi2_export::Model>::refs);

/// q [m], q_dot [m/s], theta [rad], theta_dot [rad/s] far from the reference.
const MEAS: [f64; 4] = [0.02, 0.05, -0.5, 0.4];

/// N at MEAS with the limit `n_max` [N.m] (0: none).
fn torque_at(fmu: &Fmu, n_max: f64, anti_windup: bool) -> f64 {
    let i = fmu.instantiate("limit", Kind::CoSimulation, false).unwrap();
    assert_eq!(i.setup(None, 0.0, None), OK);
    assert_eq!(i.enter_init(), OK);
    assert_eq!(i.set_real(&[V.rig.limit], &[n_max]), OK);
    assert_eq!(i.set_boolean(&[V.rig.anti_windup], &[anti_windup]), OK);
    assert_eq!(i.exit_init(), OK);
    assert_eq!(i.set_real(&V.meas, &MEAS), OK);
    let mut n = [0.0];
    assert_eq!(i.get_real(&[V.torque], &mut n), OK);
    n[0]
}

#[test]
fn the_reported_torque_never_exceeds_n_max_at_any_of_200_limits() {
    let fmu = fmi2_testkit::load::<RtacCtrlFmu>("limit").unwrap();
    let free = torque_at(&fmu, 0.0, true).abs();
    assert!(
        free > 1e-3,
        "the test point does not load the limit: |N| = {free}"
    );
    let (mut acting, mut over, mut worst_gap) = (0, Vec::new(), 0.0f64);
    for k in 0..100 {
        let n_max = free * 10f64.powf(-4.0 + 4.5 * k as f64 / 99.0);
        for aw in [true, false] {
            let n = torque_at(&fmu, n_max, aw);
            if n.abs() > n_max || !n.is_finite() {
                over.push((n_max, aw, n));
            }
            if n_max < free {
                acting += 1;
                // N is recomputed from the limited u through v (measured gap: 1.3e-16 of the
                // unlimited torque, the rounding of its terms).
                let gap = (n_max - n.abs()) / free;
                worst_gap = fmi2_testkit::compare::max_nan(worst_gap, gap);
                assert!(
                    gap < 1e-15,
                    "N_max = {n_max:e}, anti-windup {aw}: |N| = {n:e}"
                );
            }
        }
    }
    eprintln!(
        "{acting} limits acted; largest gap below the limit, relative to the unlimited torque, {worst_gap:e}"
    );
    assert!(over.is_empty(), "|N| > N_max: {over:?}");
    assert!(acting > 150, "only {acting} of 200 limits acted");
}
