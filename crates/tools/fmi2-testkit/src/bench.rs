//! criterion helpers: compare two ways of doing the same work and print the ratio of the
//! same run.
use std::path::PathBuf;

fn criterion_dir() -> PathBuf {
    // target/<profile>/deps/<bench> -> target/criterion
    let exe = std::env::current_exe().unwrap_or_default();
    exe.ancestors()
        .nth(3)
        .map(|t| t.join("criterion"))
        .unwrap_or_default()
}

/// The time (ns) per iteration criterion reports for `group/id` in this run: its slope
/// estimate (the figure it prints), or the mean where there is no slope.
pub fn mean_ns(group: &str, id: &str) -> Option<f64> {
    let dir = criterion_dir().join(group.replace('/', "_")).join(id);
    let s = std::fs::read_to_string(dir.join("new").join("estimates.json")).ok()?;
    estimate(&s, "\"slope\":{").or_else(|| estimate(&s, "\"mean\":{"))
}

fn estimate(s: &str, key: &str) -> Option<f64> {
    let rest = s.get(s.find(key)?..)?;
    let pe = rest.find("\"point_estimate\":")? + "\"point_estimate\":".len();
    let tail = rest.get(pe..)?;
    tail.get(..tail.find([',', '}'])?)?.trim().parse().ok()
}

/// Print `group: id_a / id_b = ratio` from this run's estimates and return it.
pub fn report_ratio(group: &str, a: &str, b: &str) -> Option<f64> {
    let (ta, tb) = (mean_ns(group, a)?, mean_ns(group, b)?);
    let r = ta / tb;
    println!("RATIO {group}: {a} / {b} = {r:.3}  ({ta:.1} ns vs {tb:.1} ns per iteration)");
    Some(r)
}

/// Bench fmi2DoStep (step `h`, the model's default tolerance) of model `M` through the
/// C ABI of its cdylib, loaded as an importer does ([`crate::load`]), against stepping the
/// same model directly in Rust with the same integrator and tolerance; print the ratio
/// measured in this run.
pub fn do_step_vs_direct<M: fmi2_export::Model>(tag: &str, h: f64) -> Result<(), String> {
    use criterion::Criterion;
    use fmi2_host::{Kind, OK};
    use std::hint::black_box;
    let mut c = Criterion::default().configure_from_args();
    let info = M::info();
    let tol = info.experiment.tolerance;
    let values = fmi2_export::Values::start(&info);
    let model = M::build(&M::refs(), &values, &mut Vec::new())?;
    let n = info.states().len();
    let group = format!("do_step_{tag}");
    let mut g = c.benchmark_group(&group);
    let mut x = vec![0.0; n];
    model.initial_state(0.0, &values, &mut x);
    let mut solver = ode::Dopri5::new(n, tol, tol);
    // The same integrator set-up as the layer's: skip the states the model declares frozen
    // and those it advances by their exact flow.
    let mut active = vec![true; n];
    model.active_states(&mut active);
    let mut exact = vec![false; n];
    model.exact_states(&mut exact);
    for (a, e) in active.iter_mut().zip(&exact) {
        *a = *a && !*e;
    }
    solver.set_active(&active);
    let mut scratch = fmu_core::ExactWork::new(&exact);
    let (inputs, outputs) = (info.real_inputs(), info.real_outputs());
    let io = fmu_core::IoMap::new(&inputs, &outputs, values.real.len());
    let mut u = vec![0.0; inputs.len()];
    let mut t = 0.0;
    g.bench_function("direct", |b| {
        b.iter(|| {
            let r = fmi2_export::DynModel::integrate(
                &model,
                &mut solver,
                (t, t + h),
                &mut x,
                (&values, &[]),
                &io,
                fmu_core::Inputs {
                    vrs: &inputs,
                    u: &mut u,
                    ramps: None,
                    provider: None,
                },
                scratch.as_mut(),
            );
            if r.is_err() {
                std::process::abort();
            }
            t += h;
            black_box(&x);
        })
    });
    let fmu = crate::load::<M>("bench")?;
    let i = fmu
        .instantiate("bench", Kind::CoSimulation, false)
        .map_err(|e| e.0)?;
    if i.init(None, None) != OK {
        return Err(format!("initialization failed: {:?}", i.log.take()));
    }
    let mut t = 0.0;
    g.bench_function("c_abi", |b| {
        b.iter(|| {
            if i.do_step(t, h) != OK {
                std::process::abort();
            }
            t += h;
        })
    });
    g.finish();
    c.final_summary();
    report_ratio(&group, "c_abi", "direct");
    Ok(())
}
