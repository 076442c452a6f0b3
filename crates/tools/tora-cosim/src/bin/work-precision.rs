//! Work-precision of the plant FMU: for tolerances 1e-3 .. 1e-10, the CPU time of the
//! packaged plant over 100 s of the held open-loop input u = 0.1 sin(0.7 t_k) with a
//! communication step of 1 (so that the internal steps, not the communication grid, set
//! the accuracy), its error against a tight independent solution (classical RK4 with
//! dt = 2.5e-4), and the right-hand-side evaluations of the same integrator.
//!
//! usage: work-precision <tora_plant.fmu> <reference.csv out>   (prints CSV rows)

use fmi2_host::{Fmu, Kind, OK};
use std::io::Write;
use std::time::Instant;
use tora_fmu::plant::{Plant, PlantParams};

const H: f64 = 1.0;
const N: usize = 100;

fn u(t: f64) -> f64 {
    0.1 * (0.7 * t).sin()
}

fn reference(plant: &Plant) -> Vec<[f64; 4]> {
    let n = Plant::N_STATES;
    let mut x = vec![0.0; n];
    plant.initial_state(&mut x);
    let mut k = [vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]];
    let mut tmp = vec![0.0; n];
    let mut out = Vec::with_capacity(N);
    let m = 4000;
    let dt = H / m as f64;
    for s in 0..N {
        let uk = u(s as f64 * H);
        for _ in 0..m {
            let [k1, k2, k3, k4] = &mut k;
            plant.derivatives(&x, uk, 0.0, k1);
            for i in 0..n {
                tmp[i] = x[i] + 0.5 * dt * k1[i];
            }
            plant.derivatives(&tmp, uk, 0.0, k2);
            for i in 0..n {
                tmp[i] = x[i] + 0.5 * dt * k2[i];
            }
            plant.derivatives(&tmp, uk, 0.0, k3);
            for i in 0..n {
                tmp[i] = x[i] + dt * k3[i];
            }
            plant.derivatives(&tmp, uk, 0.0, k4);
            for i in 0..n {
                x[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
            }
        }
        out.push([x[0], x[1], x[2], x[3]]);
    }
    out
}

fn main() {
    if let Err(e) = run() {
        eprintln!("work-precision: {e}");
        std::process::exit(1);
    }
}

fn run() -> Result<(), String> {
    let a: Vec<String> = std::env::args().collect();
    let (Some(fmu_path), Some(ref_out)) = (a.get(1), a.get(2)) else {
        return Err("usage: work-precision <tora_plant.fmu> <reference.csv>".into());
    };
    let plant = Plant::new(PlantParams::default()).map_err(|e| e.to_string())?;
    let xref = reference(&plant);
    let mut f = std::fs::File::create(ref_out).map_err(|e| e.to_string())?;
    writeln!(f, "time,x1,x2,x3,x4").map_err(|e| e.to_string())?;
    for (k, x) in xref.iter().enumerate() {
        writeln!(
            f,
            "{},{},{},{},{}",
            (k + 1) as f64 * H,
            x[0],
            x[1],
            x[2],
            x[3]
        )
        .map_err(|e| e.to_string())?;
    }
    let dir = std::env::temp_dir().join(format!("work-precision-{}", std::process::id()));
    let fmu = Fmu::unpack(fmu_path.as_ref(), &dir)?;
    let vu = fmu.desc.vr("u").ok_or("no u")?;
    let vx: Vec<u32> = ["x1", "x2", "x3", "x4"]
        .iter()
        .filter_map(|n| fmu.desc.vr(n))
        .collect();
    println!("method,tol,max_error,rhs_evals,cpu_s");
    for e in 3..=10 {
        let tol = 10f64.powi(-e);
        // The FMU through its C ABI: time and error, repeated until 0.2 s for a stable time
        // (single-threaded, so wall time is CPU time).
        let mut reps = 0;
        let mut err: f64 = 0.0;
        let mut stepping = 0.0;
        while reps < 3 || stepping < 0.2 {
            reps += 1;
            let i = fmu
                .instantiate("wp", Kind::CoSimulation, false)
                .map_err(|e| e.0)?;
            if i.init(Some(tol), None) != OK {
                return Err("init failed".into());
            }
            let mut x = [0.0; 4];
            let w0 = Instant::now();
            for (k, want) in xref.iter().enumerate() {
                let t = k as f64 * H;
                if i.set_real(&[vu], &[u(t)]) != OK
                    || i.do_step(t, H) != OK
                    || i.get_real(&vx, &mut x) != OK
                {
                    return Err(format!("step {k} failed: {:?}", i.log.take()));
                }
                for j in 0..4 {
                    err = tora_cosim::max_nan(err, (x[j] - want[j]).abs());
                }
            }
            stepping += w0.elapsed().as_secs_f64();
        }
        let cpu = stepping / f64::from(reps);
        // The same integrator directly, for its number of right-hand-side evaluations.
        let mut s = ode::Dopri5::new(Plant::N_STATES, tol, tol);
        let mut active = vec![true; Plant::N_STATES];
        plant.active_states(&mut active);
        s.set_active(&active);
        let mut x = vec![0.0; Plant::N_STATES];
        plant.initial_state(&mut x);
        for k in 0..N {
            let (t, uk) = (k as f64 * H, u(k as f64 * H));
            let rhs = |_t: f64, y: &[f64], dy: &mut [f64]| {
                plant.derivatives(y, uk, 0.0, dy);
                true
            };
            s.integrate(rhs, t, t + H, &mut x)
                .map_err(|e| e.to_string())?;
        }
        println!(
            "tora_plant FMU (DOPRI5),{tol:e},{err:e},{},{cpu:.3e}",
            s.stats.rhs_evals
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
    Ok(())
}
