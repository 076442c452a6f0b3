//! What co-simulation costs, measured side by side in one run on the packaged FMUs
//! (dist/, from `cargo xtask dist`):
//! - the co-simulated loop of the two FMUs (h = 0.01, default tolerance 1e-8) against the
//!   monolithic Rust closed loop (one ODE, same tolerance, stopping at the same 0.01 grid)
//!   over the same 10 time units (set-up excluded from both);
//! - fmi2SetReal of the controller's inputs plus fmi2GetReal of u: ns per step.
#![allow(clippy::unwrap_used)]

use core::ops::ControlFlow;
use criterion::{BatchSize, Criterion};
use fmi2_host::{Causality, Fmu, OK};
use std::path::Path;
use tora_cosim::{Fmus, Loop, Options, Role};
use tora_fmu::closed_loop::ClosedLoop;
use tora_fmu::controller::{Controller, ControllerParams};
use tora_fmu::plant::{Plant, PlantParams};

const H: f64 = 0.01;
const HORIZON: f64 = 10.0;

fn main() {
    // TORA_DIST: another build's FMUs (python/tora/tools/loop_vs_baseline.py, run by scripts/bench.sh,
    // compares a baseline this way).
    let dist = std::env::var_os("TORA_DIST")
        .map(std::path::PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../dist"));
    let tmp = std::env::temp_dir().join(format!("tora-bench-{}", std::process::id()));
    let (Ok(plant), Ok(ctrl)) = (
        Fmu::unpack(&dist.join("tora_plant.fmu"), &tmp.join("p")),
        Fmu::unpack(&dist.join("tora_ctrl.fmu"), &tmp.join("c")),
    ) else {
        eprintln!("dist/*.fmu missing: run `cargo xtask dist` first (scripts/bench.sh does)");
        std::process::exit(1);
    };
    let mut c = Criterion::default().configure_from_args();
    let system = tora_cosim::system();
    let fmus = Fmus {
        plant: &plant,
        ctrl: &ctrl,
    };
    let n = (HORIZON / H).round() as u64;
    {
        let mut g = c.benchmark_group("closed_loop_10s");
        g.sample_size(20);
        for (name, derivatives) in [("cosim_fmus", false), ("cosim_fmus_derivatives", true)] {
            g.bench_function(name, |b| {
                b.iter_batched(
                    || {
                        let opts = Options {
                            derivatives,
                            ..Options::default()
                        };
                        Loop::new(&system, fmus, &[], opts).unwrap()
                    },
                    |mut lp| {
                        lp.run(H, n, |_, _| ControlFlow::Continue(())).unwrap();
                        lp.sent(Role::Plant)[2]
                    },
                    BatchSize::LargeInput,
                )
            });
        }
        g.bench_function("monolithic", |b| {
            b.iter_batched(
                || {
                    let p = Plant::new(PlantParams::default()).unwrap();
                    let (ctrl, _) = Controller::new(ControllerParams::default(), 0.5).unwrap();
                    ClosedLoop::new(p, ctrl, 0.5, 1e-8)
                },
                |mut cl| {
                    for k in 1..=n {
                        cl.advance(k as f64 * H).unwrap();
                    }
                    cl.x()[2]
                },
                BatchSize::LargeInput,
            )
        });
        g.finish();
    }
    {
        let mut g = c.benchmark_group("set_get_per_step");
        let lp = Loop::new(&system, fmus, &[], Options::default()).unwrap();
        let (vin, vu) = ([0u32, 1, 2, 3, 4], [fmi2_host_vr(&ctrl, "u")]);
        let mut u = [0.0];
        let mut k = 0.0f64;
        g.bench_function("ctrl_set5_get1", |b| {
            b.iter(|| {
                k += 1e-6;
                let x = [k, 0.0, 0.5, 0.0, 0.5];
                assert_eq!(lp.ctrl.set_real(&vin, &x), OK);
                assert_eq!(lp.ctrl.get_real(&vu, &mut u), OK);
                u[0]
            })
        });
        g.finish();
    }
    {
        // FMU state of each FMU mid-run: fmi2GetFMUstate into an existing object, and
        // fmi2SetFMUstate (a rollback with unchanged parameters: no model rebuild).
        let mut g = c.benchmark_group("fmu_state");
        let mut lp = Loop::new(&system, fmus, &[], Options::default()).unwrap();
        lp.run(H, 1000, |_, _| ControlFlow::Continue(())).unwrap();
        for (name, i) in [("plant", &lp.plant), ("ctrl", &lp.ctrl)] {
            let mut st: fmi_sys::fmi2::fmi2FMUstate = std::ptr::null_mut();
            if i.get_state(&mut st) != OK {
                // Another build's FMUs (TORA_DIST) may not snapshot mid-run.
                println!("RATIO fmu_state: {name} refused fmi2GetFMUstate mid-run");
                continue;
            }
            g.bench_function(format!("{name}_get"), |b| {
                b.iter(|| assert_eq!(i.get_state(&mut st), OK))
            });
            g.bench_function(format!("{name}_set"), |b| {
                b.iter(|| assert_eq!(i.set_state(st), OK))
            });
            let bytes = i.serialize_state(st).unwrap();
            println!(
                "RATIO fmu_state: {name} serialized state = {} bytes",
                bytes.len()
            );
            assert_eq!(i.free_state(&mut st), OK);
        }
        g.finish();
    }
    {
        // One fmi2GetDirectionalDerivative of every output with respect to every input
        // (one dual-number evaluation of the model), mid-run.
        let mut g = c.benchmark_group("directional_derivative");
        let lp = Loop::new(&system, fmus, &[], Options::default()).unwrap();
        for (name, fmu, i) in [("plant", &plant, &lp.plant), ("ctrl", &ctrl, &lp.ctrl)] {
            let ins: Vec<u32> = fmu.desc.reals(Causality::Input);
            let outs: Vec<u32> = fmu.desc.reals(Causality::Output);
            let seed = vec![1.0; ins.len()];
            let mut out = vec![0.0; outs.len()];
            let mut call = || {
                // SAFETY: valid handle and arrays of the given lengths.
                unsafe {
                    fmu.lib.fmi2GetDirectionalDerivative(
                        i.c,
                        outs.as_ptr(),
                        outs.len(),
                        ins.as_ptr(),
                        ins.len(),
                        seed.as_ptr(),
                        out.as_mut_ptr(),
                    )
                }
            };
            let first = call();
            if first != OK {
                // Another build's FMUs (TORA_DIST) may not differentiate in Co-Simulation.
                println!("RATIO directional_derivative: {name} refused it (status {first})");
                continue;
            }
            g.bench_function(name, |b| b.iter(|| assert_eq!(call(), OK)));
        }
        g.finish();
    }
    c.final_summary();
    fmi2_testkit::bench::report_ratio("closed_loop_10s", "cosim_fmus_derivatives", "cosim_fmus");
    for f in ["plant", "ctrl"] {
        if let Some(ns) = fmi2_testkit::bench::mean_ns("directional_derivative", f) {
            println!(
                "RATIO directional_derivative: {f}, all outputs along one input direction = {ns:.0} ns"
            );
        }
    }
    for f in ["plant_get", "plant_set", "ctrl_get", "ctrl_set"] {
        if let Some(ns) = fmi2_testkit::bench::mean_ns("fmu_state", f) {
            println!("RATIO fmu_state: {f} = {ns:.0} ns");
        }
    }
    fmi2_testkit::bench::report_ratio("closed_loop_10s", "cosim_fmus", "monolithic");
    if let Some(ns) = fmi2_testkit::bench::mean_ns("set_get_per_step", "ctrl_set5_get1") {
        println!(
            "RATIO set_get_per_step: fmi2SetReal(x1..x4, r) + fmi2GetReal(u) = {ns:.1} ns per step"
        );
    }
    let _ = std::fs::remove_dir_all(&tmp);
}

fn fmi2_host_vr(f: &Fmu, name: &str) -> u32 {
    f.desc.vr(name).unwrap()
}
