//! The controller's step through FMI 3.0 against FMI 2.0, in one run: fmi2DoStep (the
//! built library, loaded as an importer does), fmi3DoStep, and the Event Mode round trip
//! of the feedthrough loop (fmi3EnterEventMode, set x1..x4, fmi3UpdateDiscreteStates, get
//! u, fmi3EnterStepMode, fmi3DoStep), h = 0.01; prints the ratios of this run.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use criterion::Criterion;
use fmi_sys::fmi3::*;
use fmi3_export::exports::cosim::*;
use fmi3_export::exports::*;
use std::ffi::CString;
use std::hint::black_box;

fn fmi3_instance(event_mode: bool) -> fmi3Instance {
    let info = fmu_core::described_model::<tora_ctrl::CtrlFmu>();
    let token = CString::new(fmi3_export::xml::token(&info).unwrap()).unwrap();
    // SAFETY: valid strings; no logger (NULL is allowed in FMI 3.0).
    let c = unsafe {
        fmi3InstantiateCoSimulation(
            c"bench".as_ptr(),
            token.as_ptr(),
            core::ptr::null(),
            false,
            false,
            event_mode,
            false,
            core::ptr::null(),
            0,
            core::ptr::null_mut(),
            None,
            None,
        )
    };
    assert!(!c.is_null());
    unsafe {
        assert_eq!(
            fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0),
            fmi3Status_fmi3OK
        );
        assert_eq!(fmi3ExitInitializationMode(c), fmi3Status_fmi3OK);
        if event_mode {
            assert_eq!(fmi3EnterStepMode(c), fmi3Status_fmi3OK);
        }
    }
    c
}

fn vr(name: &str) -> u32 {
    let info = <tora_ctrl::CtrlFmu as fmu_core::Model>::info();
    let view = fmi3_export::vars::View::new(&info).unwrap();
    view.vars.iter().find(|v| v.name == name).unwrap().vr
}

fn main() {
    let h = 0.01;
    let mut c = Criterion::default().configure_from_args();
    let group = "fmi3_ctrl";
    let mut g = c.benchmark_group(group);
    let fmu = fmi2_testkit::load::<tora_ctrl::CtrlFmu>("bench3").unwrap();
    let i2 = fmu
        .instantiate("bench", fmi2_host::Kind::CoSimulation, false)
        .map_err(|e| e.0)
        .unwrap();
    assert_eq!(i2.init(None, None), fmi2_host::OK);
    let mut t = 0.0;
    g.bench_function("fmi2_do_step", |b| {
        b.iter(|| {
            assert_eq!(i2.do_step(t, h), fmi2_host::OK);
            t += h;
        })
    });
    let c3 = fmi3_instance(false);
    let mut t = 0.0;
    let (mut ev, mut term, mut early, mut last) = (false, false, false, 0.0);
    g.bench_function("fmi3_do_step", |b| {
        b.iter(|| {
            let s =
                unsafe { fmi3DoStep(c3, t, h, true, &mut ev, &mut term, &mut early, &mut last) };
            assert_eq!(s, fmi3Status_fmi3OK);
            t += h;
        })
    });
    let e3 = fmi3_instance(true);
    let xs = [vr("x1"), vr("x2"), vr("x3"), vr("x4")];
    let u = [vr("u")];
    let mut t: f64 = 0.0;
    let mut flags = [false; 5];
    let mut next = 0.0;
    let mut out = [0.0];
    g.bench_function("fmi3_event_round_trip", |b| {
        b.iter(|| unsafe {
            assert_eq!(fmi3EnterEventMode(e3), fmi3Status_fmi3OK);
            let x = [0.01 * t.sin(), 0.0, 0.5 - 0.01 * t.cos(), 0.0];
            assert_eq!(
                fmi3SetFloat64(e3, xs.as_ptr(), 4, x.as_ptr(), 4),
                fmi3Status_fmi3OK
            );
            let [a, b2, c2, d, e] = &mut flags;
            assert_eq!(
                fmi3UpdateDiscreteStates(e3, a, b2, c2, d, e, &mut next),
                fmi3Status_fmi3OK
            );
            assert_eq!(
                fmi3GetFloat64(e3, u.as_ptr(), 1, out.as_mut_ptr(), 1),
                fmi3Status_fmi3OK
            );
            black_box(out);
            assert_eq!(fmi3EnterStepMode(e3), fmi3Status_fmi3OK);
            let s = fmi3DoStep(e3, t, h, true, &mut ev, &mut term, &mut early, &mut last);
            assert_eq!(s, fmi3Status_fmi3OK);
            t += h;
        })
    });
    g.finish();
    c.final_summary();
    fmi2_testkit::bench::report_ratio(group, "fmi3_do_step", "fmi2_do_step");
    fmi2_testkit::bench::report_ratio(group, "fmi3_event_round_trip", "fmi2_do_step");
    unsafe {
        fmi3FreeInstance(c3);
        fmi3FreeInstance(e3);
    }
}
