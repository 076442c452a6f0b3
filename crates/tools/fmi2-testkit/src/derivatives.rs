//! Checks of an FMU's exact derivatives through its C ABI, against central finite
//! differences of the FMU's own values (an independent second method), at random points.

use crate::random::Rng;
use fmi2_export::ModelInfo;
use fmi2_host::{Fmu, Instance, Kind, OK};

/// The value references the checks use, from the model's table.
pub struct Vrs {
    pub states: Vec<u32>,
    pub derivatives: Vec<u32>,
    pub inputs: Vec<u32>,
    pub outputs: Vec<u32>,
}

impl Vrs {
    pub fn of(info: &ModelInfo) -> Vrs {
        let st = info.states();
        let vr = |i: usize| info.variables.get(i).map_or(u32::MAX, |v| v.vr);
        Vrs {
            states: st.iter().map(|(s, _)| vr(*s)).collect(),
            derivatives: st.iter().map(|(_, d)| vr(*d)).collect(),
            inputs: info.real_inputs(),
            outputs: info.real_outputs(),
        }
    }
}

/// The Jacobian of `unknowns` with respect to `knowns` by fmi2GetDirectionalDerivative
/// with unit seeds; rows are unknowns.
#[allow(clippy::unwrap_used, clippy::panic)]
pub fn jacobian(
    i: &Instance<'_>,
    unknowns: &(impl fmi2_host::Vrs<fmi2_host::Real> + ?Sized),
    knowns: &(impl fmi2_host::Vrs<fmi2_host::Real> + ?Sized),
) -> Vec<Vec<f64>> {
    let unknowns = unknowns.numbers();
    let knowns = knowns.numbers();
    let mut cols = Vec::new();
    for k in 0..knowns.len() {
        let seed: Vec<f64> = (0..knowns.len())
            .map(|j| f64::from(u8::from(j == k)))
            .collect();
        cols.push(directional(i, unknowns, knowns, &seed));
    }
    (0..unknowns.len())
        .map(|r| cols.iter().map(|c| c[r]).collect())
        .collect()
}

/// One fmi2GetDirectionalDerivative call.
#[allow(clippy::panic)]
pub fn directional(
    i: &Instance<'_>,
    unknowns: &(impl fmi2_host::Vrs<fmi2_host::Real> + ?Sized),
    knowns: &(impl fmi2_host::Vrs<fmi2_host::Real> + ?Sized),
    seed: &[f64],
) -> Vec<f64> {
    let unknowns = unknowns.numbers();
    let knowns = knowns.numbers();
    let mut out = vec![f64::NAN; unknowns.len()];
    // SAFETY: valid handle and arrays of the given lengths.
    let s = unsafe {
        i.fmu.lib.fmi2GetDirectionalDerivative(
            i.c,
            unknowns.as_ptr(),
            unknowns.len(),
            knowns.as_ptr(),
            knowns.len(),
            seed.as_ptr(),
            out.as_mut_ptr(),
        )
    };
    if s != OK {
        panic!(
            "fmi2GetDirectionalDerivative returned {s}: {:?}",
            i.log.take()
        );
    }
    out
}

fn get(i: &Instance<'_>, vrs: &[u32]) -> Vec<f64> {
    let mut v = vec![f64::NAN; vrs.len()];
    assert_eq!(i.get_real(vrs, &mut v), OK, "{:?}", i.log.take());
    v
}

/// Set known `vr` (a state through fmi2SetContinuousStates, else an input) to `value`.
fn set_known(i: &Instance<'_>, v: &Vrs, x: &mut [f64], vr: u32, value: f64) {
    if let Some(k) = v.states.iter().position(|s| *s == vr) {
        x[k] = value;
        // SAFETY: valid handle and the FMU's number of states.
        let s = unsafe { i.fmu.lib.fmi2SetContinuousStates(i.c, x.as_ptr(), x.len()) };
        assert_eq!(s, OK);
    } else {
        assert_eq!(i.set_real(&[vr], &[value]), OK, "{:?}", i.log.take());
    }
}

/// Central differences of `unknowns` with respect to `knowns` at the current point, with
/// the states of the point in `x`.
pub fn central_differences(
    i: &Instance<'_>,
    v: &Vrs,
    x: &mut [f64],
    unknowns: &(impl fmi2_host::Vrs<fmi2_host::Real> + ?Sized),
    knowns: &(impl fmi2_host::Vrs<fmi2_host::Real> + ?Sized),
) -> Vec<Vec<f64>> {
    let unknowns = unknowns.numbers();
    let knowns = knowns.numbers();
    let mut cols = Vec::new();
    for &k in knowns {
        let v0 = get(i, &[k])[0];
        let h = 1e-6 * v0.abs().max(1.0);
        set_known(i, v, x, k, v0 + h);
        let up = get(i, unknowns);
        set_known(i, v, x, k, v0 - h);
        let down = get(i, unknowns);
        set_known(i, v, x, k, v0);
        cols.push(
            up.iter()
                .zip(&down)
                .map(|(a, b)| (a - b) / (2.0 * h))
                .collect::<Vec<_>>(),
        );
    }
    (0..unknowns.len())
        .map(|r| cols.iter().map(|c: &Vec<f64>| c[r]).collect())
        .collect()
}

/// The largest |a - b| / max(1, |b|) over two matrices.
pub fn max_rel_diff(a: &[Vec<f64>], b: &[Vec<f64>]) -> f64 {
    a.iter()
        .flatten()
        .zip(b.iter().flatten())
        .map(|(x, y)| (x - y).abs() / y.abs().max(1.0))
        .fold(0.0, crate::compare::max_nan)
}

/// An instance at a random point: Model Exchange in Continuous-Time Mode with random
/// states, or Co-Simulation after initialization; random inputs in both. `prepare` sets
/// parameters before initialization; `ranges` gives each state's and input's range.
#[allow(clippy::unwrap_used)]
pub fn at_random_point<'a>(
    fmu: &'a Fmu,
    kind: Kind,
    v: &Vrs,
    rng: &mut Rng,
    prepare: &dyn Fn(&Instance<'_>),
    state_range: (f64, f64),
    input_range: &dyn Fn(usize) -> (f64, f64),
) -> (Instance<'a>, Vec<f64>) {
    let i = fmu.instantiate("derivatives", kind, false).unwrap();
    prepare(&i);
    assert_eq!(i.init(None, None), OK, "{:?}", i.log.take());
    let x: Vec<f64> = (0..v.states.len())
        .map(|_| rng.uniform(state_range.0, state_range.1))
        .collect();
    if kind == Kind::ModelExchange {
        // SAFETY: valid handle and arrays of the FMU's number of states.
        unsafe {
            assert_eq!(i.fmu.lib.fmi2EnterContinuousTimeMode(i.c), OK);
            assert_eq!(
                i.fmu.lib.fmi2SetContinuousStates(i.c, x.as_ptr(), x.len()),
                OK
            );
        }
    }
    for (j, vr) in v.inputs.iter().enumerate() {
        let (lo, hi) = input_range(j);
        assert_eq!(
            i.set_real(&[*vr], &[rng.uniform(lo, hi)]),
            OK,
            "{:?}",
            i.log.take()
        );
    }
    (i, x)
}

/// Classical fourth-order Runge-Kutta for x' = f(t, x) from t = 0 over n steps to t_end:
/// the independent reference solution of tests written from a model's equations.
pub fn rk4<const N: usize>(
    f: impl Fn(f64, &[f64; N]) -> [f64; N],
    x0: [f64; N],
    t_end: f64,
    n: usize,
) -> [f64; N] {
    let dt = t_end / n as f64;
    let mut x = x0;
    for k in 0..n {
        let t = k as f64 * dt;
        let k1 = f(t, &x);
        let k2 = f(
            t + dt / 2.0,
            &core::array::from_fn(|j| x[j] + dt / 2.0 * k1[j]),
        );
        let k3 = f(
            t + dt / 2.0,
            &core::array::from_fn(|j| x[j] + dt / 2.0 * k2[j]),
        );
        let k4 = f(t + dt, &core::array::from_fn(|j| x[j] + dt * k3[j]));
        for j in 0..N {
            x[j] += dt / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
        }
    }
    x
}
