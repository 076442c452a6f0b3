//! The torque limit is never exceeded, exactly: at many limits (not one that happens to
//! round trip through u -> v), the reported v is within u_max, and at it up to the
//! rounding of v recomputed from the limited u when the limit acts, with and without
//! anti-windup.
#![allow(clippy::unwrap_used)]

use fmi2_host::{Fmu, Kind, OK};
use tora_ctrl::CtrlFmu;

static V: std::sync::LazyLock<tora_ctrl::Refs> =
    std::sync::LazyLock::new(<CtrlFmu as fmi2_export::Model>::refs);

/// Inputs far from the reference, so that the unlimited |v| is large.
const X: [f64; 4] = [0.3, 0.2, -0.5, 0.4];

/// v at X with the limit `u_max` (0: none).
fn v_at(fmu: &Fmu, u_max: f64, anti_windup: bool) -> f64 {
    let i = fmu.instantiate("limit", Kind::CoSimulation, false).unwrap();
    assert_eq!(i.setup(None, 0.0, None), OK);
    assert_eq!(i.enter_init(), OK);
    assert_eq!(i.set_real(&[V.rig.limit], &[u_max]), OK);
    assert_eq!(i.set_boolean(&[V.rig.anti_windup], &[anti_windup]), OK);
    assert_eq!(i.exit_init(), OK);
    assert_eq!(i.set_real(&V.x, &X), OK);
    let mut v = [0.0];
    assert_eq!(i.get_real(&[V.v], &mut v), OK);
    v[0]
}

#[test]
fn the_reported_v_never_exceeds_u_max_at_any_of_200_limits() {
    let fmu = fmi2_testkit::load::<CtrlFmu>("limit").unwrap();
    let free = v_at(&fmu, 0.0, true).abs();
    assert!(
        free > 0.1,
        "the test point does not load the limit: |v| = {free}"
    );
    let (mut acting, mut over, mut worst_gap) = (0, Vec::new(), 0.0f64);
    for k in 0..100 {
        // From 1e-4 |v| to 3 |v|: most limits act, some do not.
        let u_max = free * 10f64.powf(-4.0 + 4.5 * k as f64 / 99.0);
        for aw in [true, false] {
            let v = v_at(&fmu, u_max, aw);
            if v.abs() > u_max || !v.is_finite() {
                over.push((u_max, aw, v));
            }
            if u_max < free {
                acting += 1;
                // v is recomputed from the limited u (measured gap: 6.9e-17 of the
                // unlimited torque, the rounding of its terms).
                let gap = (u_max - v.abs()) / free;
                worst_gap = fmi2_testkit::compare::max_nan(worst_gap, gap);
                assert!(
                    gap < 1e-15,
                    "u_max = {u_max:e}, anti-windup {aw}: |v| = {v:e}"
                );
            }
        }
    }
    eprintln!(
        "{acting} limits acted; largest gap below the limit, relative to the unlimited torque, {worst_gap:e}"
    );
    assert!(over.is_empty(), "|v| > u_max: {over:?}");
    assert!(acting > 150, "only {acting} of 200 limits acted");
}
