//! tora-linearize: the A, B, C, D matrices of the plant FMU, of the controller FMU and of
//! their closed loop, from the FMUs' exact directional derivatives (Model Exchange, C ABI),
//! at the undisturbed equilibrium for r (reached by co-simulating the loop with the
//! disturbance off), and the closed loop's eigenvalues.
//!
//! usage: tora-linearize [--plant dist/tora_plant.fmu] [--ctrl dist/tora_ctrl.fmu]
//!        [--r 0.5] [--case 1|2] [--settle 3000] [--out results/linearization]
//! writes <out>.json (everything) and <out>_{plant,ctrl,loop}_A.csv ... ; prints the
//! closed-loop eigenvalues, slowest first.

use fmi2_host::Fmu;
use nalgebra::DMatrix;
use std::fmt::Write as _;
use tora_cosim::linearize::{Abcd, abcd, close_loop, settle};
use tora_cosim::{Fmus, Role, Set};

/// The usage, as the head of this file says it.
const USAGE: &str =
    "usage: tora-linearize [--plant dist/tora_plant.fmu] [--ctrl dist/tora_ctrl.fmu]
       [--r 0.5] [--case 1|2] [--settle 3000] [--out results/linearization]
writes <out>.json (everything) and <out>_{plant,ctrl,loop}_A.csv ... ; prints the
closed-loop eigenvalues, slowest first.";

fn main() {
    if let Err(e) = run() {
        eprintln!("tora-linearize: {e}");
        std::process::exit(1);
    }
}

fn json_matrix(m: &DMatrix<f64>) -> String {
    let rows: Vec<String> = (0..m.nrows())
        .map(|r| {
            let v: Vec<String> = (0..m.ncols()).map(|c| format!("{:e}", m[(r, c)])).collect();
            format!("[{}]", v.join(","))
        })
        .collect();
    format!("[{}]", rows.join(","))
}

fn json_names(v: &[String]) -> String {
    let q: Vec<String> = v.iter().map(|s| format!("{s:?}")).collect();
    format!("[{}]", q.join(","))
}

fn csv(path: &str, m: &DMatrix<f64>) -> Result<(), String> {
    let mut s = String::new();
    for r in 0..m.nrows() {
        let v: Vec<String> = (0..m.ncols()).map(|c| format!("{:e}", m[(r, c)])).collect();
        let _ = writeln!(s, "{}", v.join(","));
    }
    std::fs::write(path, s).map_err(|e| format!("{path}: {e}"))
}

fn lin_json(l: &Abcd) -> String {
    format!(
        "{{\"states\":{},\"inputs\":{},\"outputs\":{},\"A\":{},\"B\":{},\"C\":{},\"D\":{}}}",
        json_names(&l.states),
        json_names(&l.inputs),
        json_names(&l.outputs),
        json_matrix(&l.a),
        json_matrix(&l.b),
        json_matrix(&l.c),
        json_matrix(&l.d)
    )
}

fn run() -> Result<(), String> {
    let mut plant_path = "dist/tora_plant.fmu".to_string();
    let mut ctrl_path = "dist/tora_ctrl.fmu".to_string();
    let (mut r, mut case, mut t_settle, mut out) =
        (0.5, 1, 3000.0, "results/linearization".to_string());
    let mut it = std::env::args().skip(1);
    while let Some(k) = it.next() {
        let mut v = || it.next().ok_or(format!("{k} needs a value"));
        match k.as_str() {
            "--plant" => plant_path = v()?,
            "--ctrl" => ctrl_path = v()?,
            "--r" => r = v()?.parse().map_err(|_| "--r: not a number")?,
            "--case" => case = v()?.parse().map_err(|_| "--case: 1 or 2")?,
            "--settle" => t_settle = v()?.parse().map_err(|_| "--settle: not a number")?,
            "--out" => out = v()?,
            "-h" | "--help" => {
                println!("{USAGE}");
                return Ok(());
            }
            o => return Err(format!("unknown option {o}\n{USAGE}")),
        }
    }
    let tmp = std::env::temp_dir().join(format!("tora-linearize-{}", std::process::id()));
    let plant = Fmu::unpack(std::path::Path::new(&plant_path), &tmp.join("p"))?;
    let ctrl = Fmu::unpack(std::path::Path::new(&ctrl_path), &tmp.join("c"))?;
    // The paper's case (internal model), the reference, and no disturbance.
    let fmus = Fmus {
        plant: &plant,
        ctrl: &ctrl,
    };
    let mut p_sets = vec![fmus.real(Role::Plant, "bias", 0.0)?];
    for k in 1..=tora_fmu::MAX_FREQ {
        p_sets.push(fmus.real(Role::Plant, &format!("amp[{k}]"), 0.0)?);
    }
    let mut c_sets = Vec::new();
    for s in fmus.case(&tora_cosim::system(), &case.to_string())? {
        // The disturbance stays off: only the frequencies of the case.
        match s.component {
            Role::Plant if !s.name.starts_with("amp") => p_sets.push(s),
            Role::Plant => {}
            Role::Ctrl => c_sets.push(s),
        }
    }
    c_sets.push(fmus.real(Role::Ctrl, "r", r)?);
    let loop_sets: Vec<Set> = p_sets.iter().chain(&c_sets).cloned().collect();
    let (xp, xc) = settle(&plant, &ctrl, &loop_sets, t_settle, 0.05)?;
    // The controller's inputs at the plant's outputs, as the system connects them.
    let system = tora_cosim::system();
    let xin: Vec<(u32, f64)> = (system.between(tora_cosim::PLANT, tora_cosim::CTRL).iter())
        .map(|(out, input)| {
            let at = plant
                .desc
                .states
                .iter()
                .position(|s| Some(s.0) == plant.desc.vr(out));
            let v = at
                .and_then(|k| xp.get(k).copied())
                .ok_or(format!("plant output {out} is not a state"))?;
            ctrl.desc
                .vr(input)
                .map(|vr| (vr, v))
                .ok_or(format!("the controller has no input {input}"))
        })
        .collect::<Result<_, String>>()?;
    let lc = abcd(&ctrl, &c_sets, &xc, &xin)?;
    // The control at the point, for the plant's linearisation there.
    let u_eq = lc
        .outputs
        .iter()
        .position(|n| n == "u")
        .and_then(|k| lc.y.get(k).copied())
        .ok_or("the controller has no output u")?;
    let lp = abcd(
        &plant,
        &p_sets,
        &xp,
        &[(plant.desc.vr("u").ok_or("the plant has no input u")?, u_eq)],
    )?;
    let cl = close_loop(&lp, &lc)?;
    if let Some(dir) = std::path::Path::new(&out).parent() {
        std::fs::create_dir_all(dir).map_err(|e| e.to_string())?;
    }
    for (tag, l) in [("plant", &lp), ("ctrl", &lc)] {
        for (m, name) in [(&l.a, "A"), (&l.b, "B"), (&l.c, "C"), (&l.d, "D")] {
            csv(&format!("{out}_{tag}_{name}.csv"), m)?;
        }
    }
    for (m, name) in [(&cl.a, "A"), (&cl.b, "B"), (&cl.c, "C"), (&cl.d, "D")] {
        csv(&format!("{out}_loop_{name}.csv"), m)?;
    }
    let eig: Vec<String> = cl
        .eigenvalues
        .iter()
        .map(|(re, im)| format!("[{re:e},{im:e}]"))
        .collect();
    let json = format!(
        "{{\"case\":{case},\"r\":{r},\"operating_point\":{{\"plant\":{:?},\"ctrl\":{:?},\"u\":{u_eq:e}}},\
         \"plant\":{},\"ctrl\":{},\"loop\":{{\"states\":{},\"inputs\":[\"r\"],\"outputs\":[\"y\"],\"A\":{},\"B\":{},\"C\":{},\"D\":{},\"eigenvalues\":[{}]}}}}\n",
        xp,
        xc,
        lin_json(&lp),
        lin_json(&lc),
        json_names(&cl.states),
        json_matrix(&cl.a),
        json_matrix(&cl.b),
        json_matrix(&cl.c),
        json_matrix(&cl.d),
        eig.join(",")
    );
    std::fs::write(format!("{out}.json"), json).map_err(|e| e.to_string())?;
    println!(
        "case {case}, r = {r}: undisturbed equilibrium after {t_settle} time units: x = [{:.6}, {:.2e}, {:.6}, {:.2e}], u = {u_eq:.3e}",
        xp[0], xp[1], xp[2], xp[3]
    );
    println!(
        "plant A {}x{}, controller A {}x{}; closed loop over {} states:",
        lp.a.nrows(),
        lp.a.ncols(),
        lc.a.nrows(),
        lc.a.ncols(),
        cl.states.len()
    );
    for (re, im) in &cl.eigenvalues {
        println!("  {re:+.6} {im:+.6}j");
    }
    println!(
        "slowest closed-loop mode: max Re = {:.6}; wrote {out}.json and CSVs",
        cl.eigenvalues.first().map_or(f64::NAN, |e| e.0)
    );
    let _ = std::fs::remove_dir_all(&tmp);
    Ok(())
}
