//! The per-step path (set inputs, fmi2DoStep, get outputs) through the layer's exported
//! functions never allocates nor frees, counted by a global allocator over 10^4 steps.

use fmi2_export::exports::*;
use fmi2_export::sys::*;
use tora_ctrl::{E_P, F_D_HAT, R, U, V_P, V_S, X};

#[global_allocator]
static COUNTING: fmi2_testkit::alloc::Counting = fmi2_testkit::alloc::Counting;

#[test]
fn ten_thousand_steps_allocate_nothing() {
    use fmi2_export::Model;
    let info = tora_ctrl::CtrlFmu::info();
    let guid = std::ffi::CString::new(fmi2_export::xml::guid(&info).unwrap()).unwrap();
    let sink = fmi2_host::LogSink::default();
    let cb = fmi2_host::callbacks(&sink);
    let dir = std::env::temp_dir().join(format!("no-alloc-ctrl-{}", std::process::id()));
    let uri = std::ffi::CString::new(fmi2_host::path_to_uri(&dir.join("resources"))).unwrap();
    // SAFETY: valid arguments throughout; the handle is freed at the end.
    unsafe {
        let c = fmi2Instantiate(
            c"p".as_ptr(),
            fmi2Type_fmi2CoSimulation,
            guid.as_ptr(),
            uri.as_ptr(),
            &cb,
            0,
            0,
        );
        assert!(!c.is_null(), "{:?}", sink.take());
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), 0);
        assert_eq!(fmi2EnterInitializationMode(c), 0);
        assert_eq!(fmi2ExitInitializationMode(c), 0);
        let ins = [X[0], X[1], X[2], X[3], R];
        let outs = [U, F_D_HAT, E_P, V_P, V_S, U];
        let mut y = [0.0; 6];
        let mut t: f64 = 0.0;
        let mut step = |k: u32| {
            let x = [
                0.01 * t.sin(),
                0.01 * t.cos(),
                0.5 * (1.0 - (-t).exp()),
                0.5 * (-t).exp(),
                0.5,
            ];
            assert_eq!(fmi2SetReal(c, ins.as_ptr(), 5, x.as_ptr()), 0);
            assert_eq!(fmi2DoStep(c, t, 0.01, 1), 0);
            t += 0.01;
            assert_eq!(fmi2GetReal(c, outs.as_ptr(), 6, y.as_mut_ptr()), 0);
            assert!(y.iter().all(|v| v.is_finite()), "step {k}");
        };
        for k in 0..100 {
            step(k);
        }
        let (allocs, frees, ()) = fmi2_testkit::alloc::count(|| {
            for k in 0..10_000 {
                step(k);
            }
        });
        assert_eq!((allocs, frees), (0, 0), "the per-step path allocated");
        // The counter does count: one Vec is one allocation and one free.
        let (a, f, ()) = fmi2_testkit::alloc::count(|| drop(std::hint::black_box(vec![1u8; 8])));
        assert_eq!((a, f), (1, 1));
        fmi2FreeInstance(c);
    }
}
