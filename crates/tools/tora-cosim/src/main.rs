//! tora-cosim: co-simulate the plant and controller FMUs in closed loop, natively.
//!
//! It treats the FMUs as any importer does: unzips them, reads modelDescription.xml,
//! passes its GUID to fmi2Instantiate (which checks it), dlopens the binaries, follows the
//! standard's calling sequence and connects variables by name (plant x1..x4 to the
//! controller's inputs, the controller's u back). Stops with the FMU's message on any
//! status worse than fmi2Warning, and prints the communication steps per second.
//!
//! usage: tora-cosim [--plant dist/tora_plant.fmu] [--ctrl dist/tora_ctrl.fmu] [--stop 300]
//!        [--step 0.01] [--tol T] [--order sequential|jacobi|feedthrough] [--out loop.csv]
//!        [--set plant.NAME=V]... [--set ctrl.NAME=V]... [--case 1|2] [--workdir DIR]
//!        [--derivatives]   (pass first-order derivatives both ways: inputs interpolated)

use core::ops::ControlFlow;
use fmi2_host::Fmu;
use fmi2_host::system::Setting;
use std::io::Write;
use std::time::Instant;
use tora_cosim::{Fmus, Loop, Options, Order, Role};

struct Args {
    plant: String,
    ctrl: String,
    stop: f64,
    step: f64,
    tol: Option<f64>,
    order: Order,
    derivatives: bool,
    out: Option<String>,
    /// The paper's case, applied before the --set settings.
    case: Option<String>,
    sets: Vec<Setting>,
    /// Unpack here and keep the files (for profilers); default: a temporary directory.
    workdir: Option<String>,
}

fn parse() -> Result<Args, String> {
    let mut a = Args {
        plant: "dist/tora_plant.fmu".into(),
        ctrl: "dist/tora_ctrl.fmu".into(),
        stop: 300.0,
        step: 0.01,
        tol: None,
        order: Order::Sequential,
        derivatives: false,
        out: None,
        case: None,
        sets: Vec::new(),
        workdir: None,
    };
    let mut it = std::env::args().skip(1);
    while let Some(k) = it.next() {
        let mut v = || it.next().ok_or(format!("{k} needs a value"));
        let num = |s: String| {
            s.parse::<f64>()
                .map_err(|_| format!("{k}: {s:?} is not a number"))
        };
        match k.as_str() {
            "--plant" => a.plant = v()?,
            "--ctrl" => a.ctrl = v()?,
            "--stop" => a.stop = num(v()?)?,
            "--step" => a.step = num(v()?)?,
            "--tol" => a.tol = Some(num(v()?)?),
            "--out" => a.out = Some(v()?),
            "--workdir" => a.workdir = Some(v()?),
            "--derivatives" => a.derivatives = true,
            "--order" => {
                a.order = match v()?.as_str() {
                    "sequential" => Order::Sequential,
                    "jacobi" => Order::Jacobi,
                    "feedthrough" => Order::Feedthrough,
                    "gauss-seidel" => {
                        return Err("--order gauss-seidel is now feedthrough (it reads u right \
                                    after setting the controller's inputs, which FMI 2.0 \
                                    Co-Simulation forbids); the conformant Gauss-Seidel is \
                                    sequential, the default"
                            .into());
                    }
                    o => return Err(format!("--order {o}: sequential, jacobi or feedthrough")),
                }
            }
            "--case" => a.case = Some(v()?),
            "--set" => {
                let s = v()?;
                let (lhs, val) = s
                    .split_once('=')
                    .ok_or(format!("--set {s}: expected fmu.name=value"))?;
                let (fmu, name) = lhs
                    .split_once('.')
                    .ok_or(format!("--set {s}: expected plant.name or ctrl.name"))?;
                Role::named(fmu).map_err(|e| format!("--set {s}: {e}"))?;
                a.sets.push(Setting {
                    component: fmu.into(),
                    variable: name.into(),
                    value: val.into(),
                });
            }
            "-h" | "--help" => {
                println!(
                    "{}",
                    include_str!("main.rs")
                        .lines()
                        .take(12)
                        .collect::<Vec<_>>()
                        .join("\n")
                );
                std::process::exit(0);
            }
            o => return Err(format!("unknown argument {o} (see --help)")),
        }
    }
    if !(a.step > 0.0 && a.stop > 0.0) {
        return Err("--step and --stop must be > 0".into());
    }
    Ok(a)
}

fn main() {
    if let Err(e) = run() {
        eprintln!("tora-cosim: {e}");
        std::process::exit(1);
    }
}

fn run() -> Result<(), String> {
    let a = parse()?;
    let tmp = match &a.workdir {
        Some(d) => std::path::PathBuf::from(d),
        None => std::env::temp_dir().join(format!("tora-cosim-{}", std::process::id())),
    };
    let plant = Fmu::unpack(a.plant.as_ref(), &tmp.join("plant"))?;
    let ctrl = Fmu::unpack(a.ctrl.as_ref(), &tmp.join("ctrl"))?;
    let fmus = Fmus {
        plant: &plant,
        ctrl: &ctrl,
    };
    let system = tora_cosim::system();
    let mut sets = match &a.case {
        Some(c) => fmus.case(&system, c)?,
        None => Vec::new(),
    };
    for s in &a.sets {
        sets.push(fmus.typed(s)?);
    }
    let opts = Options {
        tol: a.tol,
        stop: Some(a.stop),
        order: a.order,
        derivatives: a.derivatives,
    };
    let mut lp = Loop::new(&system, fmus, &sets, opts)?;
    let names = |r: Role| -> Vec<&str> {
        let other = if r == Role::Plant {
            Role::Ctrl
        } else {
            Role::Plant
        };
        (system.between(r.name(), other.name()).into_iter())
            .map(|(o, _)| o)
            .collect()
    };
    let header: Vec<&str> = names(Role::Plant)
        .into_iter()
        .chain(names(Role::Ctrl))
        .collect();
    let y_at = lp.position(&system, Role::Plant, "x3")?;
    let mut out = match &a.out {
        Some(path) => {
            let mut f = std::io::BufWriter::new(
                std::fs::File::create(path).map_err(|e| format!("{path}: {e}"))?,
            );
            writeln!(f, "time,{}", header.join(",")).map_err(|e| e.to_string())?;
            Some(f)
        }
        None => None,
    };
    let n = (a.stop / a.step).round() as u64;
    let started = Instant::now();
    let mut written = Ok(());
    lp.run(a.step, n, |lp, _| {
        if let Some(f) = out.as_mut() {
            let mut w = write!(f, "{}", lp.t);
            for v in lp.sent(Role::Plant).iter().chain(lp.sent(Role::Ctrl)) {
                w = w.and_then(|()| write!(f, ",{v}"));
            }
            if let Err(e) = w.and_then(|()| writeln!(f)) {
                written = Err(e.to_string());
                return ControlFlow::Break(());
            }
        }
        ControlFlow::Continue(())
    })?;
    written?;
    let secs = started.elapsed().as_secs_f64();
    if let Some(mut f) = out {
        f.flush().map_err(|e| e.to_string())?;
    }
    let r = lp.ctrl.real("r");
    let y = lp.sent(Role::Plant).get(y_at).copied().unwrap_or(f64::NAN);
    println!(
        "{n} communication steps of {} in {secs:.3} s: {:.0} steps/s; at t = {}: y = {:.6}, |y - r| = {:.3e}",
        a.step,
        n as f64 / secs,
        a.stop,
        y,
        (y - r).abs()
    );
    let _ = (lp.plant.terminate(), lp.ctrl.terminate());
    drop(lp);
    if a.workdir.is_none() {
        let _ = std::fs::remove_dir_all(&tmp);
    }
    Ok(())
}
