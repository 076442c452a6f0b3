//! Instances are independent: the same runs in parallel threads and one after another give
//! bitwise identical results.
#![allow(clippy::unwrap_used, clippy::panic)]

use fmi2_host::{Fmu, Instance, Kind, OK};

/// One run: instantiate, `setup(instance, index)`, initialize, `steps` steps of `h`, and
/// the bits of `outputs` after each step.
fn one_run(
    fmu: &Fmu,
    index: usize,
    setup: fn(&Instance, usize),
    outputs: &[u32],
    steps: usize,
    h: f64,
) -> Vec<u64> {
    let i = fmu
        .instantiate(&format!("thread{index}"), Kind::CoSimulation, false)
        .unwrap();
    setup(&i, index);
    assert_eq!(i.init(None, None), OK, "{:?}", i.log.take());
    let mut y = vec![0.0; outputs.len()];
    let mut bits = Vec::with_capacity(steps * outputs.len());
    let mut t = 0.0;
    for _ in 0..steps {
        assert_eq!(i.do_step(t, h), OK);
        t += h;
        assert_eq!(i.get_real(outputs, &mut y), OK);
        bits.extend(y.iter().map(|v| v.to_bits()));
    }
    bits
}

/// Run `n` differently set-up instances in `n` threads and again sequentially; returns
/// the number of values compared (all must be bitwise equal, else panic).
pub fn parallel_equals_sequential(
    fmu: &Fmu,
    n: usize,
    setup: fn(&Instance, usize),
    outputs: &(impl fmi2_host::Vrs<fmi2_host::Real> + ?Sized),
    steps: usize,
    h: f64,
) -> usize {
    let outputs = outputs.numbers();
    let parallel: Vec<Vec<u64>> = std::thread::scope(|s| {
        let hs: Vec<_> = (0..n)
            .map(|k| s.spawn(move || one_run(fmu, k, setup, outputs, steps, h)))
            .collect();
        hs.into_iter().map(|h| h.join().unwrap()).collect()
    });
    let mut compared = 0;
    for (k, par) in parallel.iter().enumerate() {
        let seq = one_run(fmu, k, setup, outputs, steps, h);
        assert!(
            seq == *par,
            "instance {k}: the threaded run differs from the sequential one"
        );
        compared += seq.len();
    }
    // The setups differ, so the runs must too (otherwise the test proves little).
    assert!(
        n < 2 || parallel[0] != parallel[1],
        "setup() does not make the runs differ"
    );
    compared
}
