//! tora-cosim: co-simulate the plant and controller FMUs in closed loop, natively.
//!
//! It treats the FMUs as any importer does: unzips them, reads modelDescription.xml,
//! passes its GUID to fmi2Instantiate (which checks it), dlopens the binaries, follows the
//! standard's calling sequence and connects variables by name (plant x1..x4 to the
//! controller's inputs, the controller's u back). Stops with the FMU's message on any
//! status worse than fmi2Warning, and prints the communication steps per second.
//!
//! usage: tora-cosim [--plant dist/tora_plant.fmu] [--ctrl dist/tora_ctrl.fmu] [--stop 300]
//!        [--step 0.01] [--tol T] [--order gauss-seidel|jacobi] [--out loop.csv]
//!        [--set plant.NAME=V]... [--set ctrl.NAME=V]... [--case 1|2] [--workdir DIR]

use fmi2_host::{Fmu, Instance, Kind, WARNING};
use std::io::Write;
use std::time::Instant;

const CONNECT: [&str; 4] = ["x1", "x2", "x3", "x4"];

struct Args {
    plant: String,
    ctrl: String,
    stop: f64,
    step: f64,
    tol: Option<f64>,
    jacobi: bool,
    out: Option<String>,
    sets: Vec<(String, String, String)>,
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
        jacobi: false,
        out: None,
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
            "--order" => {
                a.jacobi = match v()?.as_str() {
                    "jacobi" => true,
                    "gauss-seidel" => false,
                    o => return Err(format!("--order {o}: gauss-seidel or jacobi")),
                }
            }
            "--case" => match v()?.as_str() {
                "1" => {}
                "2" => {
                    for (fmu, n, val) in [
                        ("plant", "n_freq", "2"),
                        ("plant", "omega[2]", "1.5"),
                        ("plant", "amp[2]", "0.02"),
                    ] {
                        a.sets.push((fmu.into(), n.into(), val.into()));
                    }
                    a.sets.push(("ctrl".into(), "n_freq".into(), "2".into()));
                    a.sets
                        .push(("ctrl".into(), "omega[2]".into(), "1.5".into()));
                }
                c => return Err(format!("--case {c}: the paper has cases 1 and 2")),
            },
            "--set" => {
                let s = v()?;
                let (lhs, val) = s
                    .split_once('=')
                    .ok_or(format!("--set {s}: expected fmu.name=value"))?;
                let (fmu, name) = lhs
                    .split_once('.')
                    .ok_or(format!("--set {s}: expected plant.name or ctrl.name"))?;
                if fmu != "plant" && fmu != "ctrl" {
                    return Err(format!("--set {s}: the FMU is 'plant' or 'ctrl'"));
                }
                a.sets.push((fmu.into(), name.into(), val.into()));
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

fn check(i: &Instance, what: &str, s: u32) -> Result<(), String> {
    if s <= WARNING {
        return Ok(());
    }
    let msgs: Vec<String> = i.log.take().into_iter().map(|m| m.text).collect();
    Err(format!(
        "{what} returned status {s}: {}",
        if msgs.is_empty() {
            "(no message)".into()
        } else {
            msgs.join("; ")
        }
    ))
}

fn vr(fmu: &Fmu, name: &str) -> Result<u32, String> {
    fmu.desc
        .vr(name)
        .ok_or(format!("{} has no variable {name:?}", fmu.desc.model_name))
}

fn set_by_name(fmu: &Fmu, i: &Instance, name: &str, val: &str) -> Result<(), String> {
    let v = fmu
        .desc
        .variables
        .iter()
        .find(|v| v.0 == name)
        .ok_or(format!("{} has no variable {name:?}", fmu.desc.model_name))?;
    let s = match v.2.as_str() {
        "Real" => i.set_real(
            &[v.1],
            &[val
                .parse()
                .map_err(|_| format!("{name} = {val}: not a number"))?],
        ),
        "Integer" => i.set_integer(
            &[v.1],
            &[val
                .parse()
                .map_err(|_| format!("{name} = {val}: not an integer"))?],
        ),
        "Boolean" => i.set_boolean(&[v.1], &[matches!(val, "1" | "true")]),
        t => return Err(format!("{name} has type {t}, which --set does not handle")),
    };
    check(i, &format!("fmi2Set{}({name} = {val})", v.2), s)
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
    let p = plant
        .instantiate("plant", Kind::CoSimulation, false)
        .map_err(|e| e.0)?;
    let c = ctrl
        .instantiate("ctrl", Kind::CoSimulation, false)
        .map_err(|e| e.0)?;
    for i in [&p, &c] {
        check(i, "fmi2SetupExperiment", i.setup(a.tol, 0.0, Some(a.stop)))?;
    }
    for (which, name, val) in &a.sets {
        let (fmu, i) = if which == "plant" {
            (&plant, &p)
        } else {
            (&ctrl, &c)
        };
        set_by_name(fmu, i, name, val)?;
    }
    for i in [&p, &c] {
        check(i, "fmi2EnterInitializationMode", i.enter_init())?;
        check(i, "fmi2ExitInitializationMode", i.exit_init())?;
    }
    let p_out: Vec<u32> = CONNECT
        .iter()
        .map(|n| vr(&plant, n))
        .collect::<Result<_, _>>()?;
    let c_in: Vec<u32> = CONNECT
        .iter()
        .map(|n| vr(&ctrl, n))
        .collect::<Result<_, _>>()?;
    let (c_u, p_u) = ([vr(&ctrl, "u")?], [vr(&plant, "u")?]);
    let mut out = match &a.out {
        Some(path) => {
            let mut f = std::io::BufWriter::new(
                std::fs::File::create(path).map_err(|e| format!("{path}: {e}"))?,
            );
            writeln!(f, "time,x1,x2,x3,x4,u").map_err(|e| e.to_string())?;
            Some(f)
        }
        None => None,
    };
    let n = (a.stop / a.step).round() as u64;
    let (mut x, mut u) = ([0.0; 4], [0.0]);
    let started = Instant::now();
    for k in 0..=n {
        let t = k as f64 * a.step;
        check(&p, "fmi2GetReal", p.get_real(&p_out, &mut x))?;
        if a.jacobi {
            check(&c, "fmi2GetReal", c.get_real(&c_u, &mut u))?;
            check(&c, "fmi2SetReal", c.set_real(&c_in, &x))?;
        } else {
            check(&c, "fmi2SetReal", c.set_real(&c_in, &x))?;
            check(&c, "fmi2GetReal", c.get_real(&c_u, &mut u))?;
        }
        check(&p, "fmi2SetReal", p.set_real(&p_u, &u))?;
        if let Some(f) = out.as_mut() {
            writeln!(f, "{t},{},{},{},{},{}", x[0], x[1], x[2], x[3], u[0])
                .map_err(|e| e.to_string())?;
        }
        if k == n {
            break;
        }
        let (sp, sc) = (p.do_step(t, a.step), c.do_step(t, a.step));
        if sp > WARNING || sc > WARNING {
            check(&p, &format!("plant fmi2DoStep at t = {t}"), sp)?;
            check(&c, &format!("ctrl fmi2DoStep at t = {t}"), sc)?;
        }
    }
    let secs = started.elapsed().as_secs_f64();
    if let Some(mut f) = out {
        f.flush().map_err(|e| e.to_string())?;
    }
    let r = c.real("r");
    println!(
        "{n} communication steps of {} in {secs:.3} s: {:.0} steps/s; at t = {}: y = {:.6}, |y - r| = {:.3e}",
        a.step,
        n as f64 / secs,
        a.stop,
        x[2],
        (x[2] - r).abs()
    );
    for i in [&p, &c] {
        let _ = i.terminate();
    }
    drop((p, c));
    if a.workdir.is_none() {
        let _ = std::fs::remove_dir_all(&tmp);
    }
    Ok(())
}
