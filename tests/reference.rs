//! The math crate's monolithic closed loop of case 1 against the committed independent
//! reference (docs/reference/case1_ref.csv: scipy's DOP853 at rtol 1e-12 on a numpy
//! transcription of the paper's equations, python/tora/reference.py).
#![allow(clippy::unwrap_used, clippy::indexing_slicing)]

use tora_fmu::closed_loop::ClosedLoop;
use tora_fmu::controller::{Controller, ControllerParams};
use tora_fmu::plant::{Plant, PlantParams};

/// (time, [x1, x2, x3, x4, u]) rows of the reference.
fn reference() -> Vec<(f64, [f64; 5])> {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/docs/reference/case1_ref.csv"
    ))
    .unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("time,x1,x2,x3,x4,u"));
    lines
        .map(|l| {
            let v: Vec<f64> = l.split(',').map(|f| f.parse().unwrap()).collect();
            (v[0], [v[1], v[2], v[3], v[4], v[5]])
        })
        .collect()
}

#[test]
fn the_monolithic_loop_of_case_1_matches_the_independent_reference() {
    let rows = reference();
    assert_eq!(rows.len(), 151);
    let plant = Plant::new(PlantParams::default()).unwrap();
    let (ctrl, warnings) = Controller::new(ControllerParams::default(), 0.5).unwrap();
    assert!(warnings.is_empty(), "{warnings:?}");
    let mut lp = ClosedLoop::new(plant, ctrl, 0.5, 1e-11);
    let mut worst = [0.0f64; 5];
    for (t, want) in &rows {
        lp.advance(*t).unwrap();
        let mut ds = vec![0.0; lp.state.len()];
        let u = ClosedLoop::rhs(&lp.plant, &lp.ctrl, lp.r, &lp.state, &mut ds).u;
        let x = lp.x();
        let got = [x[0], x[1], x[2], x[3], u];
        for k in 0..5 {
            worst[k] = fmi2_testkit::compare::max_nan(worst[k], (got[k] - want[k]).abs());
        }
    }
    eprintln!("max |monolithic - reference| over 0..300 (x1..x4, u): {worst:?}");
    // Two independent integrations at tolerances 1e-11 and 1e-12 over 300 time units.
    for (k, w) in worst.iter().enumerate() {
        assert!(*w < 1e-7, "signal {k}: {w:e}");
    }
    // The reference itself tracks: |y - r| shrinks over the run (a wrong transcription
    // would not).
    let err = |i: usize| (rows[i].1[2] - 0.5).abs();
    assert!(err(150) < 1e-4 && err(150) < 0.01 * err(5));
}
