//! tora-batch: run many closed-loop points on the two FMUs in one process (unpacked and
//! loaded once), for the robustness maps of `python -m tora.sweep`: one point per input
//! line, one result per output line, in input order.
//!
//! usage: tora-batch [--plant dist/tora_plant.fmu] [--ctrl dist/tora_ctrl.fmu] < points
//!        tora-batch --fields    (the line protocol, for the Python sweep's check)
//! input line:  id case r eps omega horizon step settle_tol sample_period u_max anti_windup
//!              noise_sigma derivatives tolerance                 (whitespace-separated)
//! output line: id TAB status TAB t_settle TAB peak_abs_u TAB final_abs_err TAB message
//! (t_settle empty when the loop does not settle; numbers in shortest round-trip form)

use fmi2_host::Fmu;
use std::io::{BufRead, Write};
use tora_cosim::point::{INPUT_FIELDS, OUTPUT_FIELDS, Point, run};

const USAGE: &str =
    "usage: tora-batch [--plant dist/tora_plant.fmu] [--ctrl dist/tora_ctrl.fmu] < points
       tora-batch --fields
one point per input line (whitespace-separated), one result per output line (tab-separated);
--fields prints the fields of both";

fn main() {
    if let Err(e) = main_() {
        eprintln!("tora-batch: {e}");
        std::process::exit(1);
    }
}

fn parse(line: &str) -> Result<(String, Point), String> {
    let f: Vec<&str> = line.split_whitespace().collect();
    let [
        id,
        case,
        r,
        eps,
        omega,
        horizon,
        step,
        tol,
        period,
        u_max,
        aw,
        noise,
        derivatives,
        tolerance,
    ] = f.as_slice()
    else {
        return Err(format!(
            "expected {} fields ({}): {line:?}",
            INPUT_FIELDS.len(),
            INPUT_FIELDS.join(" ")
        ));
    };
    let num = |s: &str, what: &str| {
        s.parse::<f64>()
            .map_err(|_| format!("{what} = {s:?} is not a number"))
    };
    let flag = |s: &str, what: &str| match s {
        "1" | "true" | "True" => Ok(true),
        "0" | "false" | "False" => Ok(false),
        _ => Err(format!("{what} = {s:?} is not 1 or 0")),
    };
    Ok((
        id.to_string(),
        Point {
            case: case
                .parse()
                .map_err(|_| format!("case = {case:?} is not 1 or 2"))?,
            r: num(r, "r")?,
            eps: num(eps, "eps")?,
            omega: num(omega, "omega")?,
            horizon: num(horizon, "horizon")?,
            step: num(step, "step")?,
            settle_tol: num(tol, "settle_tol")?,
            sample_period: num(period, "sample_period")?,
            u_max: num(u_max, "u_max")?,
            anti_windup: flag(aw, "anti_windup")?,
            noise_sigma: num(noise, "noise_sigma")?,
            derivatives: flag(derivatives, "derivatives")?,
            tolerance: num(tolerance, "tolerance")?,
        },
    ))
}

fn main_() -> Result<(), String> {
    let (mut plant, mut ctrl) = (
        "dist/tora_plant.fmu".to_string(),
        "dist/tora_ctrl.fmu".to_string(),
    );
    let mut it = std::env::args().skip(1);
    while let Some(k) = it.next() {
        match k.as_str() {
            "--plant" => plant = it.next().ok_or("--plant needs a value")?,
            "--ctrl" => ctrl = it.next().ok_or("--ctrl needs a value")?,
            "--fields" => {
                println!("input {}", INPUT_FIELDS.join(" "));
                println!("output {}", OUTPUT_FIELDS.join(" "));
                return Ok(());
            }
            "-h" | "--help" => {
                println!("{USAGE}");
                return Ok(());
            }
            o => return Err(format!("unknown option {o}\n{USAGE}")),
        }
    }
    let tmp = std::env::temp_dir().join(format!("tora-batch-{}", std::process::id()));
    let p = Fmu::unpack(std::path::Path::new(&plant), &tmp.join("p"))?;
    let c = Fmu::unpack(std::path::Path::new(&ctrl), &tmp.join("c"))?;
    let stdout = std::io::stdout();
    let mut out = stdout.lock();
    for line in std::io::stdin().lock().lines() {
        let line = line.map_err(|e| e.to_string())?;
        if line.trim().is_empty() {
            continue;
        }
        let (id, point) = parse(&line)?;
        let o = run(&p, &c, &point);
        let msg: String = o
            .message
            .chars()
            .map(|ch| if ch.is_control() { ' ' } else { ch })
            .collect();
        writeln!(
            out,
            "{id}\t{}\t{}\t{}\t{}\t{msg}",
            o.status.name(),
            o.t_settle.map(|t| t.to_string()).unwrap_or_default(),
            o.peak_abs_u,
            o.final_abs_err
        )
        .and_then(|()| out.flush())
        .map_err(|e| e.to_string())?;
    }
    let _ = std::fs::remove_dir_all(&tmp);
    Ok(())
}
