//! FMU state through the C ABI (FMI 2.0 section 2.1.8), on the layer's test model: a
//! rollback is bitwise, states are independent objects, a serialized state continues in a
//! fresh instance, and every kind of bad blob is refused with the check that failed.

mod common;

use fmi2_host::{ERROR, Instance, Kind, OK};
use fmu_core::STATE_FORMAT_VERSION;

/// The value references, as the table hands them out.
static R: std::sync::LazyLock<testmodel::Refs> =
    std::sync::LazyLock::new(<testmodel::Oscillator as fmi2_export::Model>::refs);

type State = fmi_sys::fmi2::fmi2FMUstate;

fn null() -> State {
    std::ptr::null_mut()
}

/// Steps of 0.05 from t with the input u = sin(3 t_k); the state (x, v) after each.
fn run(i: &Instance<'_>, t0: f64, n: u32) -> Vec<[u64; 3]> {
    (0..n)
        .map(|k| {
            let t = t0 + f64::from(k) * 0.05;
            assert_eq!(i.set_real(&[R.u], &[(3.0 * t).sin()]), OK);
            assert_eq!(i.do_step(t, 0.05), OK);
            let (_, lst) = i.last_successful_time();
            [i.real("x").to_bits(), i.real("v").to_bits(), lst.to_bits()]
        })
        .collect()
}

#[test]
fn a_rollback_repeats_the_run_bitwise() {
    let fmu = common::load("rollback");
    let i = fmu.instantiate("osc", Kind::CoSimulation, false).unwrap();
    assert_eq!(i.set_real(&[R.omega], &[2.5]), OK);
    assert_eq!(i.init(Some(1e-7), None), OK);
    run(&i, 0.0, 40);
    let mut s = null();
    assert_eq!(i.get_state(&mut s), OK);
    let first = run(&i, 2.0, 40);
    assert_eq!(i.set_state(s), OK);
    let again = run(&i, 2.0, 40);
    assert_eq!(first, again);
    // Taking the state again into the same object, then rolling back once more.
    assert_eq!(i.set_state(s), OK);
    assert_eq!(i.get_state(&mut s), OK);
    assert_eq!(run(&i, 2.0, 40), first);
    assert_eq!(i.free_state(&mut s), OK);
    assert!(s.is_null());
}

/// A get into an object that holds an older state overwrites all of it: the object is
/// taken at t = 1, the run goes on to t = 3, the same object is taken again, and setting
/// it returns to t = 3, not to t = 1 (nor to a mix of both).
#[test]
fn a_get_into_an_existing_object_replaces_the_older_state() {
    let fmu = common::load("reuse");
    let i = fmu.instantiate("osc", Kind::CoSimulation, false).unwrap();
    assert_eq!(i.init(None, None), OK);
    run(&i, 0.0, 20);
    let mut s = null();
    assert_eq!(i.get_state(&mut s), OK);
    run(&i, 1.0, 40);
    let taken = s;
    assert_eq!(i.get_state(&mut s), OK);
    assert_eq!(s, taken, "a get into an existing object must reuse it");
    let first = run(&i, 3.0, 20);
    assert_eq!(i.set_state(s), OK);
    assert_eq!(run(&i, 3.0, 20), first);
    assert_eq!(i.free_state(&mut s), OK);
}

#[test]
fn states_are_independent_objects_freed_in_any_order_and_shared_between_instances() {
    let fmu = common::load("objects");
    let a = fmu.instantiate("a", Kind::CoSimulation, false).unwrap();
    let b = fmu.instantiate("b", Kind::CoSimulation, false).unwrap();
    assert_eq!(a.init(None, None), OK);
    assert_eq!(b.init(None, None), OK);
    let mut states = Vec::new();
    let mut t = 0.0;
    for _ in 0..3 {
        let mut s = null();
        assert_eq!(a.get_state(&mut s), OK);
        states.push((t, s, a.real("x")));
        run(&a, t, 10);
        t += 0.5;
    }
    // Set the middle one into the other instance: it continues from there.
    let (t1, s1, x1) = states[1];
    assert_eq!(b.set_state(s1), OK);
    assert_eq!(b.real("x"), x1);
    assert_eq!(run(&b, t1, 10), {
        assert_eq!(a.set_state(s1), OK);
        run(&a, t1, 10)
    });
    // Free in another order than taken; NULL is fine; a freed handle is refused.
    for k in [2, 0, 1] {
        let stale = states[k].1;
        assert_eq!(a.free_state(&mut states[k].1), OK);
        assert!(states[k].1.is_null());
        let mut again = stale;
        assert_eq!(a.free_state(&mut again), ERROR);
    }
    let mut n = null();
    assert_eq!(a.free_state(&mut n), OK);
    assert!(
        a.log
            .take()
            .iter()
            .any(|m| m.text.contains("not a state of this FMU"))
    );
}

#[test]
fn a_serialized_state_continues_bitwise_in_a_fresh_instance_with_default_parameters() {
    let fmu = common::load("serial");
    let a = fmu.instantiate("a", Kind::CoSimulation, false).unwrap();
    assert_eq!(a.set_real(&[R.omega], &[2.5]), OK);
    assert_eq!(a.init(Some(1e-7), None), OK);
    run(&a, 0.0, 40);
    let mut s = null();
    assert_eq!(a.get_state(&mut s), OK);
    let blob = a.serialize_state(s).unwrap();
    let want = run(&a, 2.0, 40);
    // Instantiated only, default omega = 1: the blob brings omega = 2.5 and everything else.
    let b = fmu.instantiate("b", Kind::CoSimulation, false).unwrap();
    let mut s2 = null();
    assert_eq!(b.deserialize_state(&blob, &mut s2), OK);
    assert_eq!(b.set_state(s2), OK);
    assert_eq!(b.real("omega"), 2.5);
    assert_eq!(run(&b, 2.0, 40), want);
    // The same bytes again from the copy.
    assert_eq!(b.serialize_state(s2).unwrap(), blob);
    assert_eq!(a.free_state(&mut s), OK);
    assert_eq!(b.free_state(&mut s2), OK);
}

#[test]
fn model_exchange_state_restores_time_states_and_mode() {
    let fmu = common::load("me-state");
    let i = fmu.instantiate("osc", Kind::ModelExchange, false).unwrap();
    assert_eq!(i.init(None, None), OK);
    let l = &fmu.lib;
    let (mut x, mut dx, mut dx2) = ([0.0; 2], [0.0; 2], [0.0; 2]);
    let mut s = null();
    // SAFETY: valid handle and arrays of the FMU's 2 states.
    unsafe {
        assert_eq!(l.fmi2EnterContinuousTimeMode(i.c), OK);
        assert_eq!(l.fmi2SetTime(i.c, 1.5), OK);
        assert_eq!(l.fmi2SetContinuousStates(i.c, [0.3, -0.7].as_ptr(), 2), OK);
        assert_eq!(l.fmi2GetDerivatives(i.c, dx.as_mut_ptr(), 2), OK);
        assert_eq!(i.get_state(&mut s), OK);
        assert_eq!(l.fmi2SetContinuousStates(i.c, [9.0, 9.0].as_ptr(), 2), OK);
        assert_eq!(l.fmi2EnterEventMode(i.c), OK);
        assert_eq!(i.set_state(s), OK);
        // Back in Continuous-Time Mode: setting states is legal again.
        assert_eq!(l.fmi2GetContinuousStates(i.c, x.as_mut_ptr(), 2), OK);
        assert_eq!(x, [0.3, -0.7]);
        assert_eq!(l.fmi2GetDerivatives(i.c, dx2.as_mut_ptr(), 2), OK);
        assert_eq!(dx, dx2);
        assert_eq!(l.fmi2SetContinuousStates(i.c, [0.1, 0.1].as_ptr(), 2), OK);
    }
    // A Model Exchange state does not fit a Co-Simulation instance.
    let cs = fmu.instantiate("cs", Kind::CoSimulation, false).unwrap();
    assert_eq!(cs.set_state(s), ERROR);
    assert!(
        cs.log
            .take()
            .iter()
            .any(|m| m.text.contains("ModelExchange instance"))
    );
    assert_eq!(i.free_state(&mut s), OK);
}

/// Rewrite bytes [at, at + new.len()) of a blob.
fn patched(blob: &[u8], at: usize, new: &[u8]) -> Vec<u8> {
    let mut b = blob.to_vec();
    b[at..at + new.len()].copy_from_slice(new);
    b
}

#[test]
fn bad_blobs_are_refused_with_the_failed_check_and_change_nothing() {
    let fmu = common::load("badblob");
    let i = fmu.instantiate("osc", Kind::CoSimulation, false).unwrap();
    let twin = fmu.instantiate("twin", Kind::CoSimulation, false).unwrap();
    assert_eq!(i.init(None, None), OK);
    assert_eq!(twin.init(None, None), OK);
    let mut s = null();
    assert_eq!(i.get_state(&mut s), OK);
    let blob = i.serialize_state(s).unwrap();
    assert_eq!(i.free_state(&mut s), OK);
    let id_at = 8 + 4 + 2; // magic, version, id length
    let guid_at = id_at + "testmodel".len() + 2;
    let payload_at = guid_at + 38 + 8;
    // The header names the model and its GUID, the one of the XML (a build's identity).
    assert_eq!(&blob[id_at..id_at + 9], b"testmodel");
    assert_eq!(&blob[guid_at..guid_at + 38], fmu.desc.guid.as_bytes());
    let mut flipped = blob.clone();
    flipped[payload_at + 20] ^= 0x40;
    let newer = format!("format version {} is newer", STATE_FORMAT_VERSION + 1);
    let older = format!("format version {} is older", STATE_FORMAT_VERSION - 1);
    let cases: Vec<(&str, Vec<u8>, &str)> = vec![
        ("empty", Vec::new(), "is empty"),
        (
            "truncated",
            blob[..blob.len() - 5].to_vec(),
            "truncated or padded",
        ),
        (
            "truncated header",
            blob[..10].to_vec(),
            "truncated before the format version",
        ),
        (
            "padded",
            [blob.clone(), vec![0]].concat(),
            "truncated or padded",
        ),
        ("corrupted", flipped, "checksum does not match"),
        ("magic", patched(&blob, 0, b"XXXXXXXX"), "wrong magic"),
        (
            "newer",
            patched(&blob, 8, &(STATE_FORMAT_VERSION + 1).to_le_bytes()),
            &newer,
        ),
        (
            "older",
            patched(&blob, 8, &(STATE_FORMAT_VERSION - 1).to_le_bytes()),
            &older,
        ),
        (
            "model",
            patched(&blob, id_at, b"fmi2_othermode"),
            "not \"testmodel\"",
        ),
        (
            "guid",
            patched(&blob, guid_at + 1, b"0000"),
            "another build of the model",
        ),
    ];
    for (what, bad, want) in cases {
        let mut s = null();
        assert_eq!(i.deserialize_state(&bad, &mut s), ERROR, "{what}");
        assert!(s.is_null(), "{what}: a state object was created");
        let m = i.log.take();
        assert!(
            m.iter().any(|m| m.status == ERROR && m.text.contains(want)),
            "{what}: {m:?}"
        );
    }
    // Nothing changed: the instance steps on exactly like its untouched twin.
    assert_eq!(run(&i, 0.0, 20), run(&twin, 0.0, 20));
    // A NULL blob with a length is refused too, without a crash.
    let mut s = null();
    // SAFETY: a deliberately NULL buffer with a nonzero length.
    let st = unsafe {
        fmu.lib
            .fmi2DeSerializeFMUstate(i.c, std::ptr::null(), 10, &mut s)
    };
    assert_eq!(st, ERROR);
}

/// A state whose parameters differ from the instance's brings its own model back: taken
/// at t = 1 with omega = 1, set into the instance after a reset and an initialization
/// with omega = 2, it goes on along cos t (x0 = 1, u = 0), not along the omega = 2 flow.
#[test]
fn a_state_with_other_parameters_brings_its_model_back() {
    let fmu = common::load("params");
    let i = fmu.instantiate("osc", Kind::CoSimulation, false).unwrap();
    assert_eq!(i.init(Some(1e-10), None), OK);
    for k in 0..20 {
        assert_eq!(i.do_step(f64::from(k) * 0.05, 0.05), OK);
    }
    let mut s = null();
    assert_eq!(i.get_state(&mut s), OK);
    assert_eq!(i.reset(), OK);
    assert_eq!(i.set_real(&[R.omega], &[2.0]), OK);
    assert_eq!(i.init(Some(1e-10), None), OK);
    assert_eq!(i.set_state(s), OK);
    assert_eq!(i.real("omega"), 1.0);
    for k in 20..40 {
        assert_eq!(i.do_step(f64::from(k) * 0.05, 0.05), OK);
    }
    let x = i.real("x");
    // At tolerance 1e-10: measured 1.6e-11.
    assert!(
        (x - 2f64.cos()).abs() < 1e-10,
        "x {x} vs cos 2 = {}",
        2f64.cos()
    );
    assert_eq!(i.free_state(&mut s), OK);
}

/// A state taken before the model was built (Instantiated, omega = 2) brings back its
/// parameters for the model built next, even after a model of other parameters was built
/// in between (omega = 3): in Initialization Mode der(v) = -omega^2 x0 = -4.
#[test]
fn a_state_taken_before_the_model_existed_gets_its_own_model() {
    let fmu = common::load("unbuilt");
    let i = fmu.instantiate("osc", Kind::CoSimulation, false).unwrap();
    assert_eq!(i.set_real(&[R.omega], &[2.0]), OK);
    let mut s = null();
    assert_eq!(i.get_state(&mut s), OK);
    assert_eq!(i.set_real(&[R.omega], &[3.0]), OK);
    assert_eq!(i.setup(None, 0.0, None), OK);
    assert_eq!(i.enter_init(), OK);
    assert_eq!(i.real("der(v)"), -9.0);
    assert_eq!(i.set_state(s), OK);
    assert_eq!(i.setup(None, 0.0, None), OK);
    assert_eq!(i.enter_init(), OK);
    assert_eq!(i.real("der(v)"), -4.0);
    assert_eq!(i.free_state(&mut s), OK);
}
