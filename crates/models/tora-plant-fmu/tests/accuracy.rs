//! Co-Simulation accuracy of the plant FMU through its C ABI: with tolerance 1e-10, under
//! a held open-loop input u = 0.1 sin(0.7 t_k), the trajectory matches an independent
//! solution (classical RK4 on a fine grid of the paper's equations written here, not the
//! FMU's Dormand-Prince nor the math crate's right-hand side) to 1e-8 over
//! 100 s, for communication steps 1e-3, 1e-2, 0.1 and an irregular sequence.

#![allow(clippy::unwrap_used)]

use fmi2_host::{Kind, OK};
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

/// Eqs. (RTACmodel1)-(RTACmodel4) of the paper, written here from the paper (not the
/// math crate's `Plant`), with the disturbance of its case 1 in closed form,
/// F_d = 0.02 sin 2t, and eps = 0.2: the FMU's defaults.
fn paper_rhs(t: f64, x: &[f64; 4], u: f64) -> [f64; 4] {
    let eps = 0.2;
    let f_d = 0.02 * (2.0 * t).sin();
    let c3 = x[2].cos();
    [
        x[1],
        -x[0] + eps * x[2].sin() + f_d,
        x[3],
        u - eps * c3 / (1.0 - eps * eps * c3 * c3) * f_d,
    ]
}

fn rk4_reference(steps: &[f64], u: impl Fn(f64) -> f64) -> Vec<[f64; 4]> {
    let mut x = [0.0; 4];
    let mut out = Vec::with_capacity(steps.len());
    let mut t = 0.0;
    let axpy = |x: &[f64; 4], a: f64, k: &[f64; 4]| core::array::from_fn(|i| x[i] + a * k[i]);
    for &h in steps {
        let uk = u(t);
        let m = (h / 2.5e-4).ceil() as usize;
        let dt = h / m as f64;
        for j in 0..m {
            let s = t + j as f64 * dt;
            let k1 = paper_rhs(s, &x, uk);
            let k2 = paper_rhs(s + 0.5 * dt, &axpy(&x, 0.5 * dt, &k1), uk);
            let k3 = paper_rhs(s + 0.5 * dt, &axpy(&x, 0.5 * dt, &k2), uk);
            let k4 = paper_rhs(s + dt, &axpy(&x, dt, &k3), uk);
            for i in 0..4 {
                x[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
            }
        }
        t += h;
        out.push(x);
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
