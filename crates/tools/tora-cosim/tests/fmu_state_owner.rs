//! Every FMU-state call checks the state's owner: the controller refuses a
//! plant state in fmi2FreeFMUstate and fmi2SerializedFMUstateSize (it freed it and said OK)
//! as it did in fmi2SetFMUstate and fmi2SerializeFMUstate, and the plant's state survives.

#![allow(clippy::unwrap_used)]

mod common;

use fmi2_host::{ERROR, Kind, OK};

#[test]
fn another_fmus_state_is_refused_by_every_fmu_state_call() {
    let (plant, ctrl) = (
        common::load("tora_plant", "owner"),
        common::load("tora_ctrl", "owner"),
    );
    let p = plant
        .instantiate("plant", Kind::CoSimulation, false)
        .unwrap();
    let c = ctrl.instantiate("ctrl", Kind::CoSimulation, false).unwrap();
    for i in [&p, &c] {
        assert_eq!(i.init(None, None), OK);
    }
    let mut st = std::ptr::null_mut();
    assert_eq!(p.get_state(&mut st), OK);
    let mut size = 0usize;
    // SAFETY: valid handles; st is a live state object of the plant.
    unsafe {
        assert_eq!(
            ctrl.lib.fmi2SerializedFMUstateSize(c.c, st, &mut size),
            ERROR
        );
    }
    assert_eq!(c.set_state(st), ERROR);
    assert!(c.serialize_state(st).is_err());
    let mut theirs = st;
    assert_eq!(c.free_state(&mut theirs), ERROR);
    assert_eq!(theirs, st, "the handle was cleared: the state was freed");
    let mut into = st;
    assert_eq!(
        c.get_state(&mut into),
        ERROR,
        "overwrote another FMU's state"
    );
    let text: Vec<String> = c.log.take().into_iter().map(|m| m.text).collect();
    assert!(text.iter().all(|m| m.contains("another FMU")), "{text:?}");
    // The plant's state is intact: the plant restores and frees it.
    assert_eq!(p.set_state(st), OK);
    assert!(p.serialize_state(st).is_ok());
    assert_eq!(p.free_state(&mut st), OK);
}
