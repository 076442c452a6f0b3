//! A counting global allocator, for tests that assert the per-step path never allocates.
//! Install it in a test binary with `#[global_allocator]`; it counts per thread, so the
//! test harness's other threads do not disturb the count.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

thread_local! {
    static ALLOCS: Cell<u64> = const { Cell::new(0) };
    static FREES: Cell<u64> = const { Cell::new(0) };
}

pub struct Counting;

// SAFETY: forwards to the system allocator; only counts.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, l: Layout) -> *mut u8 {
        let _ = ALLOCS.try_with(|c| c.set(c.get() + 1));
        // SAFETY: same contract as the caller's.
        unsafe { System.alloc(l) }
    }
    unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
        let _ = FREES.try_with(|c| c.set(c.get() + 1));
        // SAFETY: same contract as the caller's.
        unsafe { System.dealloc(p, l) }
    }
    unsafe fn realloc(&self, p: *mut u8, l: Layout, n: usize) -> *mut u8 {
        let _ = ALLOCS.try_with(|c| c.set(c.get() + 1));
        let _ = FREES.try_with(|c| c.set(c.get() + 1));
        // SAFETY: same contract as the caller's.
        unsafe { System.realloc(p, l, n) }
    }
}

/// Allocations and frees made on this thread while running `f`.
pub fn count<R>(f: impl FnOnce() -> R) -> (u64, u64, R) {
    let (a0, f0) = (ALLOCS.with(Cell::get), FREES.with(Cell::get));
    let r = f();
    (ALLOCS.with(Cell::get) - a0, FREES.with(Cell::get) - f0, r)
}

/// The exported functions of the FMU under test, as linked into the test binary.
pub struct Exports {
    pub instantiate: fmi_sys::fmi2::fmi2InstantiateTYPE,
    pub setup: fmi_sys::fmi2::fmi2SetupExperimentTYPE,
    pub enter: fmi_sys::fmi2::fmi2EnterInitializationModeTYPE,
    pub exit: fmi_sys::fmi2::fmi2ExitInitializationModeTYPE,
    pub set_real: fmi_sys::fmi2::fmi2SetRealTYPE,
    pub get_real: fmi_sys::fmi2::fmi2GetRealTYPE,
    pub do_step: fmi_sys::fmi2::fmi2DoStepTYPE,
    pub free: fmi_sys::fmi2::fmi2FreeInstanceTYPE,
    pub get_state: fmi_sys::fmi2::fmi2GetFMUstateTYPE,
    pub set_state: fmi_sys::fmi2::fmi2SetFMUstateTYPE,
    pub free_state: fmi_sys::fmi2::fmi2FreeFMUstateTYPE,
    pub set_input_derivatives: fmi_sys::fmi2::fmi2SetRealInputDerivativesTYPE,
    pub get_output_derivatives: fmi_sys::fmi2::fmi2GetRealOutputDerivativesTYPE,
}

/// Drive an FMU through its exported functions: initialize, 100 warm-up steps, then count
/// the allocations and frees of `steps` steps of (set `inputs` to `input(t)`, fmi2DoStep
/// with h, get `outputs`). Requires [`Counting`] as the test binary's global allocator.
#[allow(clippy::unwrap_used, clippy::panic)]
pub fn per_step_allocations(
    f: &Exports,
    guid: &str,
    inputs: &(impl fmi2_host::Vrs<fmi2_host::Real> + ?Sized),
    input: fn(f64, &mut [f64]),
    outputs: &(impl fmi2_host::Vrs<fmi2_host::Real> + ?Sized),
    h: f64,
    steps: u32,
) -> (u64, u64) {
    let inputs = inputs.numbers();
    let outputs = outputs.numbers();
    let (
        Some(instantiate),
        Some(setup),
        Some(enter),
        Some(exit),
        Some(set_real),
        Some(get_real),
        Some(do_step),
        Some(free),
    ) = (
        f.instantiate,
        f.setup,
        f.enter,
        f.exit,
        f.set_real,
        f.get_real,
        f.do_step,
        f.free,
    )
    else {
        panic!("an exported function is missing")
    };
    let guid = std::ffi::CString::new(guid).unwrap();
    let sink = fmi2_host::LogSink::default();
    let cb = fmi2_host::callbacks(&sink);
    let dir = std::env::temp_dir().join(format!("per-step-alloc-{}", std::process::id()));
    let uri = std::ffi::CString::new(fmi2_host::path_to_uri(&dir.join("resources"))).unwrap();
    let mut u = vec![0.0; inputs.len()];
    let mut y = vec![0.0; outputs.len()];
    // SAFETY: valid arguments throughout; the instance is freed at the end.
    unsafe {
        let c = instantiate(
            c"alloc".as_ptr(),
            fmi_sys::fmi2::fmi2Type_fmi2CoSimulation,
            guid.as_ptr(),
            uri.as_ptr(),
            &cb,
            0,
            0,
        );
        assert!(!c.is_null(), "{:?}", sink.take());
        assert_eq!(setup(c, 0, 0.0, 0.0, 0, 0.0), 0);
        assert_eq!(enter(c), 0);
        assert_eq!(exit(c), 0);
        let clock = Cell::new(0.0);
        // With `interp`, each step also passes input derivatives (interpolated inputs).
        let interp = Cell::new(false);
        let orders = vec![1; inputs.len().max(outputs.len())];
        let slopes = vec![0.01; inputs.len()];
        let mut step = |k: u32| {
            let t = clock.get();
            input(t, &mut u);
            assert_eq!(
                set_real(c, inputs.as_ptr(), inputs.len(), u.as_ptr()),
                0,
                "step {k}"
            );
            if interp.get()
                && let Some(set_der) = f.set_input_derivatives
            {
                let s = set_der(
                    c,
                    inputs.as_ptr(),
                    inputs.len(),
                    orders.as_ptr(),
                    slopes.as_ptr(),
                );
                assert_eq!(s, 0, "fmi2SetRealInputDerivatives");
            }
            assert_eq!(do_step(c, t, h, 1), 0, "step {k}");
            clock.set(t + h);
            assert_eq!(
                get_real(c, outputs.as_ptr(), outputs.len(), y.as_mut_ptr()),
                0,
                "step {k}"
            );
            assert!(y.iter().all(|v| v.is_finite()), "step {k}");
        };
        for k in 0..100 {
            step(k);
        }
        let (allocs, frees, ()) = count(|| (0..steps).for_each(&mut step));
        // The counter does count: one Vec is one allocation and one free.
        let (a, fr, ()) = count(|| drop(std::hint::black_box(vec![1u8; 8])));
        assert_eq!((a, fr), (1, 1), "the counting allocator is not installed");
        // FMU state: getting a new one allocates; getting into it again, and setting it
        // (a rollback: set, then the same steps again), allocate nothing.
        if let (Some(get_state), Some(set_state), Some(free_state)) =
            (f.get_state, f.set_state, f.free_state)
        {
            let mut st: fmi_sys::fmi2::fmi2FMUstate = std::ptr::null_mut();
            let (a, _, s) = count(|| get_state(c, &mut st));
            assert_eq!(s, 0);
            assert!(a >= 1, "a new state object is an allocation");
            let t0 = clock.get();
            let (a2, f2, ()) = count(|| {
                for _ in 0..10 {
                    assert_eq!(get_state(c, &mut st), 0);
                    (0..10).for_each(&mut step);
                    assert_eq!(set_state(c, st), 0);
                    clock.set(t0);
                }
            });
            assert_eq!(
                (a2, f2),
                (0, 0),
                "get into an existing state / set state allocated"
            );
            assert_eq!(free_state(c, &mut st), 0);
            assert!(st.is_null());
        }
        // Interpolated inputs and output derivatives: still nothing allocated.
        if let Some(get_der) = f.get_output_derivatives {
            interp.set(true);
            let mut dy = vec![0.0; outputs.len()];
            let (a3, f3, ()) = count(|| {
                for k in 0..1000 {
                    step(k);
                    let s = get_der(
                        c,
                        outputs.as_ptr(),
                        outputs.len(),
                        orders.as_ptr(),
                        dy.as_mut_ptr(),
                    );
                    assert_eq!(s, 0, "fmi2GetRealOutputDerivatives");
                }
            });
            assert_eq!((a3, f3), (0, 0), "steps with interpolated inputs allocated");
        }
        free(c);
        (allocs, frees)
    }
}

/// An [`Exports`] of the fmi2* functions linked into this binary.
#[macro_export]
macro_rules! linked_exports {
    () => {
        $crate::alloc::Exports {
            instantiate: Some(fmi2_export::exports::fmi2Instantiate),
            setup: Some(fmi2_export::exports::fmi2SetupExperiment),
            enter: Some(fmi2_export::exports::fmi2EnterInitializationMode),
            exit: Some(fmi2_export::exports::fmi2ExitInitializationMode),
            set_real: Some(fmi2_export::exports::fmi2SetReal),
            get_real: Some(fmi2_export::exports::fmi2GetReal),
            do_step: Some(fmi2_export::exports::fmi2DoStep),
            free: Some(fmi2_export::exports::fmi2FreeInstance),
            get_state: Some(fmi2_export::exports::fmi2GetFMUstate),
            set_state: Some(fmi2_export::exports::fmi2SetFMUstate),
            free_state: Some(fmi2_export::exports::fmi2FreeFMUstate),
            set_input_derivatives: Some(fmi2_export::exports::fmi2SetRealInputDerivatives),
            get_output_derivatives: Some(fmi2_export::exports::fmi2GetRealOutputDerivatives),
        }
    };
}
