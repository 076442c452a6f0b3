//! fmi2DoStep (h = 0.01, default tolerance) through the C ABI of the built shared library,
//! loaded as an importer does, against stepping the same model directly in Rust with the
//! same integrator and tolerance. Prints the ratio measured in this run.
#![allow(clippy::unwrap_used)]

use criterion::Criterion;
use fmi2_export::{Model, Values};
use fmi2_host::{Kind, OK};
use std::hint::black_box;
use tora_ctrl::CtrlFmu;

const H: f64 = 0.01;

fn main() {
    let mut c = Criterion::default().configure_from_args();
    let info = CtrlFmu::info();
    let tol = info.experiment.tolerance;
    let values = Values::start(&info);
    let model = CtrlFmu::build(&values, &mut Vec::new()).unwrap();
    let n = info.states().len();
    let group = "do_step_ctrl";
    let mut g = c.benchmark_group(group);
    {
        let mut x = vec![0.0; n];
        model.initial_state(&values, &mut x);
        let mut solver = ode::Dopri5::new(n, tol, tol);
        let mut t = 0.0;
        g.bench_function("direct", |b| {
            b.iter(|| {
                solver
                    .integrate(
                        |t, x, dx| {
                            model.derivatives(t, x, &values, dx);
                            true
                        },
                        t,
                        t + H,
                        &mut x,
                    )
                    .unwrap();
                t += H;
                black_box(&x);
            })
        });
    }
    let xml = fmi2_export::xml::model_description(&info).unwrap();
    let fmu = fmi2_host::load_test_build("tora_ctrl", &xml, "bench").unwrap();
    {
        let i = fmu.instantiate("bench", Kind::CoSimulation, false).unwrap();
        assert_eq!(i.init(None, None), OK);
        let mut t = 0.0;
        g.bench_function("c_abi", |b| {
            b.iter(|| {
                assert_eq!(i.do_step(t, H), OK);
                t += H;
            })
        });
    }
    g.finish();
    c.final_summary();
    fmi2_host::bench::report_ratio(group, "c_abi", "direct");
}
