//! A point is settled only if |y - r| stays in the band for the last
//! `MIN_HOLD` (10 %) of the horizon: case 1, r = -1.2, eps = 0.2, band 1e-3, h = 0.01
//! enters the band just before t = 300 (it was reported ok with t_settle 299.5) and settles
//! for good later (373.74 in the issue, with the feedthrough order; 380.13 with the
//! sequential order the runner uses now); two long horizons give the same settling time.

#![allow(clippy::unwrap_used)]

mod common;

use tora_cosim::point::{MIN_HOLD, Point, Status, run};

fn point(horizon: f64) -> Point {
    Point {
        case: 1,
        r: -1.2,
        eps: 0.2,
        omega: 2.0,
        horizon,
        step: 0.01,
        settle_tol: 0.001,
        sample_period: 0.0,
        u_max: 0.0,
        anti_windup: true,
        noise_sigma: 0.0,
        derivatives: false,
        tolerance: 0.0,
    }
}

#[test]
fn a_last_moment_dip_into_the_band_is_not_settling() {
    let (plant, ctrl) = (
        common::load("tora_plant", "settle"),
        common::load("tora_ctrl", "settle"),
    );
    let long = run(&plant, &ctrl, &point(1500.0));
    assert_eq!(long.status, Status::Ok, "{long:?}");
    let t_true = long.t_settle.unwrap();
    assert!(t_true < 1500.0 * (1.0 - MIN_HOLD));
    // The settling time does not depend on the horizon once the band holds long enough.
    let mid = run(&plant, &ctrl, &point(800.0));
    assert_eq!(mid.t_settle, Some(t_true), "{mid:?}");
    // It lies past 300, so over 300 the dip into the band is not settling.
    assert!(t_true > 300.0, "{long:?}");
    let short = run(&plant, &ctrl, &point(300.0));
    assert_eq!(short.status, Status::NotSettled, "{short:?}");
    assert_eq!(short.t_settle, None);
}

/// A point never runs without bound: more than `MAX_STEPS` communication steps
/// (horizon 1e300, or step 1e-300) is a failed point with the reason, at once.
#[test]
fn a_point_of_unbounded_work_fails_at_once() {
    let (plant, ctrl) = (
        common::load("tora_plant", "unbounded"),
        common::load("tora_ctrl", "unbounded"),
    );
    for (horizon, step) in [(1e300, 0.01), (20.0, 1e-300), (1e11, 0.01)] {
        let o = run(
            &plant,
            &ctrl,
            &Point {
                horizon,
                step,
                ..point(20.0)
            },
        );
        assert_eq!(o.status, Status::Failed, "{o:?}");
        assert!(
            o.message
                .contains("communication steps: a point takes 1 to 1e8"),
            "{o:?}"
        );
    }
}
