//! fmi2GetFMUstate and the other FMU-state functions (section 2.1.8); the logic is in
//! instance/fmu_state.rs.
#![allow(non_snake_case, clippy::missing_safety_doc)]

use super::*;

// ---- FMU state (section 2.1.8; the handles are checked in fmu-core's state_handles.rs) --

/// The argument's name in the FMI 2.0 headers.
const ARG: &str = "FMUstate";

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, s: *mut fmi2FMUstate) -> fmi2Status {
    // SAFETY: s is NULL or the importer's handle variable.
    guarded(c, Call::GetFMUstate, |inst| unsafe {
        inst.get_state_into(ARG, s)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, s: fmi2FMUstate) -> fmi2Status {
    // SAFETY: only handles that carry the state magic are dereferenced.
    guarded(c, Call::SetFMUstate, |inst| unsafe {
        inst.set_state_from(ARG, s)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeFMUstate(c: fmi2Component, s: *mut fmi2FMUstate) -> fmi2Status {
    // SAFETY: s is NULL or the importer's handle variable.
    guarded(c, Call::FreeFMUstate, |inst| unsafe {
        inst.free_state_at(ARG, s)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    s: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    // SAFETY: as above; size is NULL or writable.
    guarded(c, Call::SerializedFMUstateSize, |inst| unsafe {
        inst.serialized_size_at(ARG, s, size)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    s: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    // SAFETY: as above; bytes is the importer's buffer of size bytes.
    guarded(c, Call::SerializeFMUstate, |inst| unsafe {
        inst.serialize_state_at(ARG, s, bytes.cast::<u8>(), size)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    s: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: as above.
    guarded(c, Call::DeSerializeFMUstate, |inst| unsafe {
        inst.deserialize_state_into(ARG, bytes.cast::<u8>(), size, s)
    })
}
