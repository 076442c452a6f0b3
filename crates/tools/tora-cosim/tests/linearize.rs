//! The closed loop linearised from the FMUs' directional derivatives against an
//! independent computation: central finite differences of the math crate's monolithic
//! closed-loop right-hand side at the same operating point, paper case 1.

#![allow(clippy::unwrap_used)]

mod common;

use nalgebra::DMatrix;
use tora_cosim::linearize::{abcd, close_loop, settle};
use tora_cosim::{Fmus, Role};
use tora_fmu::closed_loop::ClosedLoop;
use tora_fmu::controller::{Controller, ControllerParams};
use tora_fmu::plant::{Exosystem, Plant, PlantParams};

#[test]
fn the_slowest_closed_loop_mode_matches_finite_differences_of_the_monolithic_loop() {
    let (plant, ctrl) = (
        common::load("tora_plant", "linearize"),
        common::load("tora_ctrl", "linearize"),
    );
    let r = 0.5;
    let fmus = Fmus {
        plant: &plant,
        ctrl: &ctrl,
    };
    let p_sets = vec![fmus.real(Role::Plant, "amp[1]", 0.0).unwrap()];
    let c_sets = vec![fmus.real(Role::Ctrl, "r", r).unwrap()];
    let loop_sets = [p_sets.clone(), c_sets.clone()].concat();
    let (xp, xc) = settle(&plant, &ctrl, &loop_sets, 2000.0, 0.05).unwrap();
    // The controller's inputs x1..x4 at the plant's state, by name (as an importer connects).
    let xin: Vec<(u32, f64)> = (0..4)
        .map(|k| (ctrl.desc.vr(&format!("x{}", k + 1)).unwrap(), xp[k]))
        .collect();
    let lc = abcd(&ctrl, &c_sets, &xc, &xin).unwrap();
    let lp = abcd(&plant, &p_sets, &xp, &[(plant.desc.vr("u").unwrap(), 0.0)]).unwrap();
    let cl = close_loop(&lp, &lc).unwrap();
    let slowest = cl.eigenvalues[0];

    // The independent computation: the monolithic loop of the math crate (plant and
    // controller as one ODE), Jacobian by central differences at the same point.
    let exo = Exosystem {
        amp: [0.0; tora_fmu::MAX_FREQ],
        ..Exosystem::default()
    };
    let p = Plant::new(PlantParams {
        exo,
        ..PlantParams::default()
    })
    .unwrap();
    let (c, _) = Controller::new(ControllerParams::default(), r).unwrap();
    let s: Vec<f64> = [xp.clone(), xc.clone()].concat();
    let n = s.len();
    let mut ds = vec![0.0; n];
    ClosedLoop::rhs(&p, &c, r, &s, &mut ds);
    assert!(
        ds.iter().all(|v| v.abs() < 1e-9),
        "not an equilibrium: {ds:?}"
    );
    let mut jac = DMatrix::zeros(n, n);
    for k in 0..n {
        let h = 1e-6 * s[k].abs().max(1.0);
        let (mut up, mut dn) = (s.clone(), s.clone());
        up[k] += h;
        dn[k] -= h;
        let (mut fu, mut fd) = (vec![0.0; n], vec![0.0; n]);
        ClosedLoop::rhs(&p, &c, r, &up, &mut fu);
        ClosedLoop::rhs(&p, &c, r, &dn, &mut fd);
        for i in 0..n {
            jac[(i, k)] = (fu[i] - fd[i]) / (2.0 * h);
        }
    }
    // The same states: x1..x4 and the controller's active ones (its own declaration).
    let mut active = vec![true; tora_fmu::controller::N_STATES];
    c.active_states(&mut active);
    let keep: Vec<usize> = (0..4)
        .chain(
            (0..active.len())
                .filter(|i| active[*i])
                .map(|i| Plant::N_STATES + i),
        )
        .collect();
    assert_eq!(keep.len(), cl.states.len(), "{:?}", cl.states);
    let j = DMatrix::from_fn(keep.len(), keep.len(), |a, b| jac[(keep[a], keep[b])]);
    let diff = (&j - &cl.a)
        .iter()
        .map(|v| v.abs())
        .fold(0.0, fmi2_testkit::compare::max_nan);
    let max_re = j
        .complex_eigenvalues()
        .iter()
        .map(|z| z.re)
        .fold(f64::NEG_INFINITY, fmi2_testkit::compare::max_nan);
    eprintln!(
        "slowest closed-loop eigenvalue: from directional derivatives {:.9} {:+.9}j, from finite differences {max_re:.9} (differ by {:.1e}; design max Re eig(A_a) differs by {:.1e}); max |J_ad - J_fd| = {diff:.2e}",
        slowest.0,
        slowest.1,
        (slowest.0 - max_re).abs(),
        (slowest.0 - c.d.max_re_aa).abs()
    );
    // Central differences at h = 1e-6: truncation ~1e-12, rounding ~1e-10 (3.4e-11 measured).
    assert!(diff < 1e-9, "{diff:e}");
    assert!(
        (slowest.0 - max_re).abs() < 1e-10,
        "{} vs {max_re}",
        slowest.0
    );
    // Tracking: the closed loop's steady-state gain from r to y is 1 (internal model).
    let x_ss = cl.a.clone().lu().solve(&cl.b).unwrap();
    let gain = (&cl.d - &cl.c * x_ss)[(0, 0)];
    assert!((gain - 1.0).abs() < 1e-9, "DC gain r -> y = {gain}");
    // And it is the design's max Re eig(A_a) of case 1 (NOTES.md item 4).
    assert!(
        (slowest.0 - c.d.max_re_aa).abs() < 1e-12,
        "{} vs {}",
        slowest.0,
        c.d.max_re_aa
    );
}
