//! The monolithic closed loop (plant and controller as one ODE, no sampling) of the
//! paper's cases, printed as CSV: the reference the co-simulations are compared with.
//!
//! usage: tora-closed-loop [--case 1|2] [--stop T] [--dt D] [--tol TOL] [--r R] [--eps E]
//!        [--omega W] [--a A]   (W: the first disturbance frequency, in plant and internal model)

use tora_fmu::closed_loop::ClosedLoop;
use tora_fmu::controller::{Controller, ControllerParams};
use tora_fmu::plant::{Exosystem, Plant, PlantParams};

fn arg(args: &[String], name: &str, default: f64) -> Result<f64, String> {
    match args.iter().position(|a| a == name) {
        Some(i) => args
            .get(i + 1)
            .and_then(|v| v.parse().ok())
            .ok_or(format!("{name} needs a number")),
        None => Ok(default),
    }
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if let Err(e) = run(&args) {
        eprintln!("tora-closed-loop: {e}");
        std::process::exit(1);
    }
}

fn run(args: &[String]) -> Result<(), String> {
    let case = arg(args, "--case", 1.0)? as u32;
    let stop = arg(args, "--stop", 300.0)?;
    let dt = arg(args, "--dt", 0.01)?;
    let tol = arg(args, "--tol", 1e-10)?;
    let r = arg(args, "--r", 0.5)?;
    let eps = arg(args, "--eps", 0.2)?;
    let omega = arg(args, "--omega", 2.0)?;
    let a = arg(args, "--a", 1.0)?;
    let (mut exo, mut cp) = match case {
        1 => (Exosystem::default(), ControllerParams::default()),
        2 => (Exosystem::paper_case2(), ControllerParams::paper_case2()),
        c => return Err(format!("the paper has cases 1 and 2, not {c}")),
    };
    exo.omega[0] = omega;
    cp.omega[0] = omega;
    cp.eps = eps;
    cp.a = a;
    let plant = Plant::new(PlantParams {
        exo,
        eps,
        ..Default::default()
    })
    .map_err(|e| e.to_string())?;
    let (ctrl, _) = Controller::new(cp, r).map_err(|e| e.to_string())?;
    let mut cl = ClosedLoop::new(plant, ctrl, r, tol);
    println!("time,x1,x2,x3,x4,u");
    let n = (stop / dt).round() as u64;
    for k in 0..=n {
        let t = k as f64 * dt;
        if k > 0 {
            cl.advance(t).map_err(|e| e.to_string())?;
        }
        let x = cl.x();
        let mut ds = vec![0.0; cl.state.len()];
        let u = ClosedLoop::rhs(&cl.plant, &cl.ctrl, cl.r, &cl.state, &mut ds).u;
        println!("{t},{},{},{},{},{u}", x[0], x[1], x[2], x[3]);
    }
    Ok(())
}
