//! Co-Simulation accuracy of the plant FMU through its C ABI: with tolerance 1e-10, under
//! a held open-loop input u = 0.1 sin(0.7 t_k), the trajectory matches an independent
//! solution (classical RK4 on a fine grid, not the FMU's Dormand-Prince) to 1e-8 over
//! 100 s, for communication steps 1e-3, 1e-2, 0.1 and an irregular sequence.

#![allow(clippy::unwrap_used)]

use fmi2_host::{Kind, OK};
use tora_fmu::plant::{Plant, PlantParams};
use tora_plant::PlantFmu;

/// The value references, as the table hands them out.
static R: std::sync::LazyLock<tora_plant::Refs> =
    std::sync::LazyLock::new(<PlantFmu as fmi2_export::Model>::refs);

fn steps_regular(h: f64, t_end: f64) -> Vec<f64> {
    let n = (t_end / h).round() as usize;
    vec![h; n]
}

/// A deterministic irregular sequence in [1e-3, 0.3], trimmed to end at t_end.
fn steps_irregular(t_end: f64) -> Vec<f64> {
    let mut s = 12345u64;
    let mut v = Vec::new();
    let mut t = 0.0;
    while t < t_end {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        let r = (s >> 11) as f64 / (1u64 << 53) as f64;
        let h = (1e-3 + 0.299 * r * r).min(t_end - t);
        v.push(h);
        t += h;
    }
    v
}

fn rk4_reference(steps: &[f64], u: impl Fn(f64) -> f64) -> Vec<[f64; 4]> {
    let plant = Plant::new(PlantParams::default()).unwrap();
    let n = Plant::N_STATES;
    let mut x = vec![0.0; n];
    plant.initial_state(&mut x);
    let (mut k1, mut k2, mut k3, mut k4, mut tmp) = (
        vec![0.0; n],
        vec![0.0; n],
        vec![0.0; n],
        vec![0.0; n],
        vec![0.0; n],
    );
    let mut out = Vec::with_capacity(steps.len());
    let mut t = 0.0;
    for &h in steps {
        let uk = u(t);
        let m = (h / 2.5e-4).ceil() as usize;
        let dt = h / m as f64;
        for _ in 0..m {
            plant.derivatives(&x, uk, 0.0, &mut k1);
            for i in 0..n {
                tmp[i] = x[i] + 0.5 * dt * k1[i];
            }
            plant.derivatives(&tmp, uk, 0.0, &mut k2);
            for i in 0..n {
                tmp[i] = x[i] + 0.5 * dt * k2[i];
            }
            plant.derivatives(&tmp, uk, 0.0, &mut k3);
            for i in 0..n {
                tmp[i] = x[i] + dt * k3[i];
            }
            plant.derivatives(&tmp, uk, 0.0, &mut k4);
            for i in 0..n {
                x[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
            }
        }
        t += h;
        out.push([x[0], x[1], x[2], x[3]]);
    }
    out
}

fn max_error(tag: &str, steps: &[f64]) -> f64 {
    let fmu = fmi2_testkit::load::<PlantFmu>(tag).unwrap();
    let i = fmu.instantiate("plant", Kind::CoSimulation, false).unwrap();
    assert_eq!(i.init(Some(1e-10), None), OK);
    let u = |t: f64| 0.1 * (0.7 * t).sin();
    let reference = rk4_reference(steps, u);
    let mut t = 0.0;
    let mut worst: f64 = 0.0;
    let mut x = [0.0; 4];
    for (h, want) in steps.iter().zip(&reference) {
        assert_eq!(i.set_real(&[R.u], &[u(t)]), OK);
        assert_eq!(i.do_step(t, *h), OK);
        t += h;
        assert_eq!(i.get_real(&R.x, &mut x), OK);
        for k in 0..4 {
            worst = fmi2_testkit::compare::max_nan(worst, (x[k] - want[k]).abs());
        }
    }
    worst
}

#[test]
fn matches_an_independent_solution_to_1e_8_for_regular_steps() {
    for h in [1e-3, 1e-2, 0.1] {
        let e = max_error(&format!("h{h}"), &steps_regular(h, 100.0));
        eprintln!("plant CS accuracy, h = {h}: max |x - x_ref| = {e:.2e}");
        assert!(e < 1e-8, "h = {h}: max error {e:e}");
    }
}

#[test]
fn matches_an_independent_solution_to_1e_8_for_irregular_steps() {
    let steps = steps_irregular(100.0);
    assert!(steps.len() > 300);
    let e = max_error("irregular", &steps);
    eprintln!("plant CS accuracy, irregular steps: max |x - x_ref| = {e:.2e}");
    assert!(e < 1e-8, "irregular: max error {e:e}");
}
