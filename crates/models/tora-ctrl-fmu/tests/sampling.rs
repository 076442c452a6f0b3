//! The sampled controller (sample_period > 0) through its C ABI: samples taken where the
//! master sets them, outputs held between samples and independent of how the master
//! splits a sample interval, sensor noise reproducible through rollback and the byte
//! form of FMU state, and the rig's parameters checked with the culprit named.
#![allow(clippy::unwrap_used)]

use fmi2_host::{ERROR, Fmu, Instance, Kind, OK, WARNING};
use tora_ctrl::CtrlFmu;

static V: std::sync::LazyLock<tora_ctrl::Refs> =
    std::sync::LazyLock::new(<CtrlFmu as fmi2_export::Model>::refs);

const T_S: f64 = 0.05;

fn load(tag: &str) -> Fmu {
    fmi2_testkit::load::<CtrlFmu>(tag).unwrap()
}

/// A plant-like measurement at time t (smooth, moving, every component nonzero).
fn measurement(t: f64) -> [f64; 4] {
    [
        0.1 * (1.3 * t).sin(),
        0.13 * (1.3 * t).cos(),
        0.5 * (1.0 - (-t).exp()),
        0.5 * (-t).exp(),
    ]
}

/// A Co-Simulation instance with the sample period and, optionally, noise.
fn sampled<'a>(fmu: &'a Fmu, name: &str, noise: f64) -> Instance<'a> {
    let i = fmu.instantiate(name, Kind::CoSimulation, false).unwrap();
    assert_eq!(i.setup(Some(1e-10), 0.0, None), OK);
    assert_eq!(i.enter_init(), OK);
    assert_eq!(i.set_real(&[V.rig.sample_period], &[T_S]), OK);
    if noise > 0.0 {
        assert_eq!(i.set_real(&V.rig.noise_sigma, &[noise; 4]), OK);
        assert_eq!(i.set_real(&V.rig.quantization, &[1e-4; 4]), OK);
    }
    assert_eq!(i.exit_init(), OK);
    i
}

/// Run `n` samples with `sub` communication steps per sample interval: at each sample the
/// master sets the measurement and reads u at once; between samples it only steps (and
/// checks that u holds). The u read at each sample.
fn run(i: &Instance, from: usize, n: usize, sub: usize) -> Vec<f64> {
    let h = T_S / sub as f64;
    let mut us = Vec::new();
    let mut y = [0.0];
    for k in from..from + n {
        let t_k = k as f64 * T_S;
        assert_eq!(i.set_real(&V.x, &measurement(t_k)), OK);
        assert_eq!(i.get_real(&[V.u], &mut y), OK);
        us.push(y[0]);
        for j in 0..sub {
            let t = t_k + j as f64 * h;
            assert_eq!(i.do_step(t, h), OK);
            if j + 1 < sub {
                let mut held = [0.0];
                assert_eq!(i.get_real(&[V.u], &mut held), OK);
                assert_eq!(held[0].to_bits(), y[0].to_bits(), "u moved between samples");
            }
        }
    }
    us
}

#[test]
fn fed_the_same_samples_the_outputs_are_bitwise_the_same_for_every_step_dividing_the_period() {
    let fmu = load("sampled-split");
    let whole = run(&sampled(&fmu, "whole", 0.0), 0, 200, 1);
    assert!(whole.iter().any(|u| *u != whole[0]), "u never changes");
    for sub in [2, 5] {
        let split = run(&sampled(&fmu, "split", 0.0), 0, 200, sub);
        let same = whole
            .iter()
            .zip(&split)
            .all(|(a, b)| a.to_bits() == b.to_bits());
        assert!(same, "h = T_s/{sub}: the outputs differ from h = T_s");
    }
}

#[test]
fn a_sample_inside_a_step_takes_the_input_held_there() {
    // One step over two sample periods with the input held: the same as two steps over
    // one period each with the same input, bitwise; the step says that the sample inside
    // it used the input held from its start (fmi2Warning, the sample named).
    let fmu = load("sampled-inside");
    let (a, b) = (sampled(&fmu, "a", 0.0), sampled(&fmu, "b", 0.0));
    let x = measurement(0.3);
    for i in [&a, &b] {
        assert_eq!(i.set_real(&V.x, &x), OK);
    }
    a.log.take();
    assert_eq!(a.do_step(0.0, 2.0 * T_S), WARNING);
    let m = a.log.take();
    assert!(
        m.iter().any(
            |m| m.text.contains("sample 1 at t = 0.05 lies inside the step")
                && m.text.contains("inputs held from the step's start")
        ),
        "{m:?}"
    );
    assert_eq!(b.do_step(0.0, T_S), OK);
    let mut held = [0.0; 2];
    assert_eq!(b.get_real(&[V.u], &mut held[..1]), OK);
    assert_eq!(b.do_step(T_S, T_S), OK);
    let (mut ua, mut ub) = ([0.0], [0.0]);
    assert_eq!(a.get_real(&[V.u], &mut ua), OK);
    assert_eq!(b.get_real(&[V.u], &mut ub), OK);
    assert_eq!(ua[0].to_bits(), ub[0].to_bits());
}

#[test]
fn noise_is_reproducible_through_rollback_and_the_serialized_state() {
    let fmu = load("sampled-noise");
    let i = sampled(&fmu, "noisy", 0.01);
    let first = run(&i, 0, 20, 2);
    let mut s = std::ptr::null_mut();
    assert_eq!(i.get_state(&mut s), OK);
    let bytes = i.serialize_state(s).unwrap();
    let after = run(&i, 20, 30, 2);
    // Rollback in the same instance.
    assert_eq!(i.set_state(s), OK);
    let again = run(&i, 20, 30, 2);
    assert_eq!(
        bits(&after),
        bits(&again),
        "rollback changed the noisy outputs"
    );
    // A fresh instance restored from the bytes.
    let j = sampled(&fmu, "restored", 0.01);
    let mut s2 = std::ptr::null_mut();
    assert_eq!(j.deserialize_state(&bytes, &mut s2), OK);
    assert_eq!(j.set_state(s2), OK);
    assert_eq!(bits(&after), bits(&run(&j, 20, 30, 2)));
    // The noise acts: a clean run differs, and the same seed in a new instance repeats.
    let clean = run(&sampled(&fmu, "clean", 0.0), 0, 20, 2);
    assert_ne!(bits(&first), bits(&clean));
    assert_eq!(
        bits(&first),
        bits(&run(&sampled(&fmu, "repeat", 0.01), 0, 20, 2))
    );
    for st in [&mut s, &mut s2] {
        assert_eq!(i.free_state(st), OK);
    }
}

/// The noise is the draw README documents, recomputed here from the generator itself:
/// sample k adds sigma_i times the i-th standard normal of ChaCha8 seeded with noise_seed,
/// stream k. A clean instance fed those noisy measurements gives bitwise the same u as
/// the noisy instance fed the clean ones.
#[test]
fn the_noise_of_sample_k_is_chacha8_seeded_with_noise_seed_on_stream_k() {
    use rand_chacha::ChaCha8Rng;
    use rand_chacha::rand_core::SeedableRng;
    use rand_distr::{Distribution, StandardNormal};
    let fmu = load("sampled-draw");
    let sigma = [2e-3, 1e-3, 3e-3, 4e-3];
    let seed = 1234;
    let noisy = fmu.instantiate("noisy", Kind::CoSimulation, false).unwrap();
    assert_eq!(noisy.setup(Some(1e-10), 0.0, None), OK);
    assert_eq!(noisy.enter_init(), OK);
    assert_eq!(noisy.set_real(&[V.rig.sample_period], &[T_S]), OK);
    assert_eq!(noisy.set_real(&V.rig.noise_sigma, &sigma), OK);
    assert_eq!(noisy.set_integer(&[V.rig.noise_seed], &[seed]), OK);
    assert_eq!(noisy.exit_init(), OK);
    let clean = sampled(&fmu, "clean", 0.0);
    let (mut a, mut b) = ([0.0], [0.0]);
    for k in 0..60u64 {
        let t_k = k as f64 * T_S;
        let x = measurement(t_k);
        let mut rng = ChaCha8Rng::seed_from_u64(seed as u64);
        rng.set_stream(k);
        let seen: [f64; 4] = core::array::from_fn(|i| {
            let n: f64 = StandardNormal.sample(&mut rng);
            x[i] + sigma[i] * n
        });
        assert_eq!(noisy.set_real(&V.x, &x), OK);
        assert_eq!(clean.set_real(&V.x, &seen), OK);
        assert_eq!(noisy.get_real(&[V.u], &mut a), OK);
        assert_eq!(clean.get_real(&[V.u], &mut b), OK);
        assert_eq!(
            a[0].to_bits(),
            b[0].to_bits(),
            "sample {k}: {} vs {}",
            a[0],
            b[0]
        );
        assert_eq!(noisy.do_step(t_k, T_S), OK);
        assert_eq!(clean.do_step(t_k, T_S), OK);
    }
}

fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

#[test]
fn rig_parameters_out_of_range_are_refused_with_the_culprit_named() {
    let fmu = load("sampled-bad");
    let cases: [(&[fmu_core::RealRef], f64, &str); 2] = [
        // Noise without samples: the sensors are read at the samples.
        (&V.rig.noise_sigma[..1], 0.01, "noise_sigma[1]"),
        (&V.rig.quantization[2..3], 0.001, "quantization[3]"),
    ];
    for (vr, v, name) in cases {
        let i = fmu.instantiate("bad", Kind::CoSimulation, true).unwrap();
        assert_eq!(i.setup(None, 0.0, None), OK);
        assert_eq!(i.enter_init(), OK);
        assert_eq!(i.set_real(vr, &[v]), OK);
        assert_eq!(i.exit_init(), ERROR, "{name}");
        let m = i.log.take();
        assert!(
            m.iter()
                .any(|m| m.text.contains(name) && m.text.contains("sample_period")),
            "{name}: {m:?}"
        );
    }
}

/// `run` from start time `t0`: the samples at t0 + k T_s, fed measurement(k T_s).
fn run_from(i: &Instance, t0: f64, n: usize) -> Vec<f64> {
    let mut us = Vec::new();
    let mut y = [0.0];
    for k in 0..n {
        assert_eq!(i.set_real(&V.x, &measurement(k as f64 * T_S)), OK);
        assert_eq!(i.get_real(&[V.u], &mut y), OK);
        us.push(y[0]);
        assert_eq!(i.do_step(t0 + k as f64 * T_S, T_S), OK);
    }
    us
}

#[test]
fn a_later_start_time_shifts_the_samples_and_nothing_else() {
    // t_k = start_time + k T_s: the controller is time-invariant, so from t0 = 3 the run
    // fed the same measurements gives the same u at each sample, to rounding (the
    // integrator's times near 3 round otherwise than near 0).
    let fmu = load("sampled-start");
    let at = |t0: f64| {
        let i = fmu.instantiate("t0", Kind::CoSimulation, false).unwrap();
        assert_eq!(i.setup(Some(1e-10), t0, None), OK);
        assert_eq!(i.enter_init(), OK);
        assert_eq!(i.set_real(&[V.rig.sample_period], &[T_S]), OK);
        assert_eq!(i.exit_init(), OK);
        let us = run_from(&i, t0, 60);
        assert!(
            i.log.take().iter().all(|m| m.status == OK),
            "a warning from t0 = {t0}"
        );
        us
    };
    let (zero, three) = (at(0.0), at(3.0));
    assert!(zero.iter().any(|u| *u != zero[0]));
    let scale = zero.iter().fold(0.0f64, |m, u| m.max(u.abs()));
    // NaN-propagating: a NaN difference fails the bound.
    let d = (zero.iter().zip(&three))
        .map(|(a, b)| (a - b).abs())
        .fold(0.0f64, |m, x| if x.is_nan() || x > m { x } else { m });
    eprintln!(
        "start 3 against start 0: max |du| / max |u| = {:.1e}",
        d / scale
    );
    // Measured 3.4e-15.
    assert!(d <= 2e-14 * scale, "{d:e}");
}

#[test]
fn model_exchange_past_several_samples_takes_the_last_and_names_the_skipped() {
    // An importer that integrates past sample instants without stopping at nextEventTime:
    // the event update takes the last sample due and says which were not taken.
    let fmu = load("sampled-me");
    let i = fmu.instantiate("me", Kind::ModelExchange, false).unwrap();
    assert_eq!(i.setup(Some(1e-10), 0.0, None), OK);
    assert_eq!(i.enter_init(), OK);
    assert_eq!(i.set_real(&[V.rig.sample_period], &[T_S]), OK);
    assert_eq!(i.exit_init(), OK);
    let mut ev = fmi_sys::fmi2::fmi2EventInfo::default();
    // SAFETY: a valid instance in Event Mode, then Continuous-Time Mode.
    unsafe {
        assert_eq!(fmu.lib.fmi2NewDiscreteStates(i.c, &mut ev), OK);
        assert_eq!((ev.nextEventTimeDefined, ev.nextEventTime), (1, T_S));
        assert_eq!(fmu.lib.fmi2EnterContinuousTimeMode(i.c), OK);
        assert_eq!(fmu.lib.fmi2SetTime(i.c, 3.5 * T_S), OK);
        assert_eq!(fmu.lib.fmi2EnterEventMode(i.c), OK);
        i.log.take();
        assert_eq!(fmu.lib.fmi2NewDiscreteStates(i.c, &mut ev), OK);
    }
    let m = i.log.take();
    assert!(
        m.iter().any(|m| m.status == WARNING
            && m.text.contains("samples 1..2 were not taken")
            && m.text.contains("sample 3 is taken now")),
        "{m:?}"
    );
    assert_eq!(ev.nextEventTime, 4.0 * T_S);
}

#[test]
fn between_samples_the_controller_states_evolve() {
    // With the same measurement at every sample, u still moves from sample to sample: the
    // observers and the internal model integrate over each interval.
    let fmu = load("sampled-evolve");
    let i = sampled(&fmu, "evolve", 0.0);
    let mut us = Vec::new();
    let mut y = [0.0];
    for k in 0..20 {
        assert_eq!(i.set_real(&V.x, &measurement(0.7)), OK);
        assert_eq!(i.get_real(&[V.u], &mut y), OK);
        us.push(y[0]);
        assert_eq!(i.do_step(k as f64 * T_S, T_S), OK);
    }
    assert!(us.windows(2).all(|w| w[0] != w[1]), "{us:?}");
}

#[test]
fn a_sample_inside_a_step_with_input_derivatives_takes_the_ramp_there_without_a_warning() {
    // The inputs are known at t_k along their derivatives: no warning, and the sample is
    // that of a run that sets the ramp's value at t_k.
    let fmu = load("sampled-ramp");
    let (a, b) = (sampled(&fmu, "a", 0.0), sampled(&fmu, "b", 0.0));
    let (x, dx) = (measurement(0.3), [0.1, -0.2, 0.3, 0.05]);
    assert_eq!(a.set_real(&V.x, &x), OK);
    assert_eq!(a.set_input_derivatives(&V.x, &dx), OK);
    a.log.take();
    assert_eq!(a.do_step(0.0, 2.0 * T_S), OK, "{:?}", a.log.take());
    assert_eq!(b.set_real(&V.x, &x), OK);
    assert_eq!(b.do_step(0.0, T_S), OK);
    let at_t1: Vec<f64> = x.iter().zip(&dx).map(|(x, d)| x + d * T_S).collect();
    assert_eq!(b.set_real(&V.x, &at_t1), OK);
    let mut u = [0.0];
    assert_eq!(b.get_real(&[V.u], &mut u), OK);
    assert_eq!(b.do_step(T_S, T_S), OK);
    // Sample 2, read at t_2: a's inputs along the ramp there, b's set to that value.
    let at_t2: Vec<f64> = x.iter().zip(&dx).map(|(x, d)| x + d * 2.0 * T_S).collect();
    assert_eq!(b.set_real(&V.x, &at_t2), OK);
    let (mut ua, mut ub) = ([0.0], [0.0]);
    assert_eq!(a.get_real(&[V.u], &mut ua), OK);
    assert_eq!(b.get_real(&[V.u], &mut ub), OK);
    assert_eq!(ua[0].to_bits(), ub[0].to_bits(), "{ua:?} {ub:?}");
}

#[test]
fn the_samples_inside_one_step_count_towards_its_work_bound() {
    // sample_period 1e-6 (the shortest allowed) over a step of 1: 10^6 samples, more work
    // than one call may do: discarded with the bound named, at the time reached.
    let fmu = load("sampled-bound");
    let i = fmu.instantiate("bound", Kind::CoSimulation, false).unwrap();
    assert_eq!(i.setup(Some(1e-6), 0.0, None), OK);
    assert_eq!(i.enter_init(), OK);
    assert_eq!(i.set_real(&[V.rig.sample_period], &[1e-6]), OK);
    assert_eq!(i.exit_init(), OK);
    assert_eq!(i.set_real(&V.x, &measurement(0.3)), OK);
    // An ordinary step first: the bound is per call, not per instance.
    assert_eq!(i.do_step(0.0, 0.01), WARNING); // samples inside, inputs held
    i.log.take();
    assert_eq!(i.do_step(0.01, 1.0), fmi2_host::DISCARD);
    let m = i.log.take();
    assert!(
        m.iter().any(|m| m.text.contains(&format!(
            "more than the {} internal steps one call may take",
            ode::MAX_STEPS_PER_CALL
        ))),
        "{m:?}"
    );
    // Each sample interval takes one integrator step here, so the bound is reached after
    // about MAX_STEPS_PER_CALL / 2 samples of the call: at t = 0.01 + 0.25.
    let (_, reached) = i.last_successful_time();
    eprintln!("work bound reached at t = {reached}");
    assert!((reached - 0.26).abs() < 1e-3, "{reached}");
}

/// FMU states restored across the sample period: a sampled controller's state (samples
/// held) restored into a continuous-time one (sample_period = 0, none held) makes it the
/// sampled one, holding the same samples, and the other way round; each then runs as the
/// original does, bit for bit.
#[test]
fn a_state_restored_across_the_sample_period_runs_as_the_original() {
    // The measurement set and u read every 0.025, 20 steps from t = 0.
    let steps = |i: &Instance, from: usize| -> Vec<u64> {
        let mut us = Vec::new();
        let mut u = [0.0];
        for k in from..from + 20 {
            let t = k as f64 * 0.025;
            assert_eq!(i.set_real(&V.x, &measurement(t)), OK);
            assert_eq!(i.get_real(&[V.u], &mut u), OK);
            us.push(u[0].to_bits());
            assert_eq!(i.do_step(t, 0.025), OK);
        }
        us
    };
    let fmu = load("across-sample-period");
    let continuous = |name: &str| {
        let c = fmu.instantiate(name, Kind::CoSimulation, false).unwrap();
        assert_eq!(c.init(Some(1e-10), None), OK);
        c
    };
    // Sampled into continuous, after 20 steps (samples held).
    let a = sampled(&fmu, "sampled", 0.0);
    steps(&a, 0);
    let mut s = std::ptr::null_mut();
    assert_eq!(a.get_state(&mut s), OK);
    let c = continuous("into-continuous");
    assert_eq!(c.set_state(s), OK, "{:?}", c.log.take());
    assert_eq!(steps(&c, 20), steps(&a, 20));
    assert_eq!(a.free_state(&mut s), OK);
    // Continuous into sampled.
    let b = continuous("continuous");
    assert_eq!(b.get_state(&mut s), OK);
    let d = sampled(&fmu, "into-sampled", 0.0);
    steps(&d, 0);
    assert_eq!(d.set_state(s), OK, "{:?}", d.log.take());
    assert_eq!(steps(&d, 0), steps(&b, 0));
    assert_eq!(b.free_state(&mut s), OK);
}
