//! fmi2GetFMUstate and the other FMU-state functions (section 2.1.8); the logic is in
//! instance/fmu_state.rs.
#![allow(non_snake_case, clippy::missing_safety_doc)]

use super::*;

// ---- FMU state (section 2.1.8; the logic is in instance/fmu_state.rs) ---------------

/// The state object behind a handle, if it is one of this FMU's, or a refusal that names
/// the argument and why (every FMU-state call checks the owner).
fn state_arg<'a>(
    inst: &mut Instance,
    call: Call,
    s: fmi2FMUstate,
) -> Result<&'a mut FmuState, Status> {
    // SAFETY: from_handle only dereferences handles that carry the state magic number.
    let Some(st) = (unsafe { FmuState::from_handle(s) }) else {
        let msg = format!(
            "{}: FMUstate is NULL or not a state of this FMU (freed already?)",
            call.name()
        );
        return Err(inst.report(Status::Error, &msg));
    };
    match inst.incompatible(st) {
        Some(why) => Err(inst.report(Status::Error, &format!("{}: {why}", call.name()))),
        None => Ok(st),
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, s: *mut fmi2FMUstate) -> fmi2Status {
    guarded(c, Call::GetFMUstate, |inst| {
        if s.is_null() {
            return null_arg(inst, Call::GetFMUstate, "FMUstate", 1);
        }
        // SAFETY: s is a valid pointer to the importer's handle variable.
        let old = unsafe { *s };
        // SAFETY: as in state_arg.
        match unsafe { FmuState::from_handle(old) } {
            // An existing state object of this FMU: overwrite it, no allocation.
            Some(st) => match inst.incompatible(st) {
                None => inst.snapshot_into(st),
                Some(why) => {
                    let msg = format!("fmi2GetFMUstate: the FMUstate given to overwrite: {why}");
                    return inst.report(Status::Error, &msg);
                }
            },
            // SAFETY: s is valid for writing.
            None => unsafe { *s = Box::into_raw(inst.get_fmu_state()).cast() },
        }
        Status::Ok
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, s: fmi2FMUstate) -> fmi2Status {
    guarded(c, Call::SetFMUstate, |inst| {
        match state_arg(inst, Call::SetFMUstate, s) {
            Ok(st) => inst.set_fmu_state(st),
            Err(e) => e,
        }
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeFMUstate(c: fmi2Component, s: *mut fmi2FMUstate) -> fmi2Status {
    guarded(c, Call::FreeFMUstate, |inst| {
        if s.is_null() {
            return null_arg(inst, Call::FreeFMUstate, "FMUstate", 1);
        }
        // SAFETY: s is a valid pointer to the importer's handle variable.
        let h = unsafe { *s };
        if h.is_null() {
            return Status::Ok; // freeing NULL is a no-op
        }
        match state_arg(inst, Call::FreeFMUstate, h) {
            Ok(st) => {
                st.invalidate();
                // SAFETY: created by Box::into_raw in this library and freed only here (its
                // magic is now cleared, so a second free is refused).
                drop(unsafe { Box::from_raw(h.cast::<FmuState>()) });
                // SAFETY: s is valid for writing.
                unsafe { *s = core::ptr::null_mut() };
                Status::Ok
            }
            Err(e) => e,
        }
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    s: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    guarded(c, Call::SerializedFMUstateSize, |inst| {
        if size.is_null() {
            return null_arg(inst, Call::SerializedFMUstateSize, "size", 1);
        }
        match state_arg(inst, Call::SerializedFMUstateSize, s) {
            Ok(st) => {
                // SAFETY: size is valid for writing.
                unsafe { *size = inst.serialized_size(st) };
                Status::Ok
            }
            Err(e) => e,
        }
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    s: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    guarded(c, Call::SerializeFMUstate, |inst| {
        let st = match state_arg(inst, Call::SerializeFMUstate, s) {
            Ok(st) => st,
            Err(e) => return e,
        };
        // SAFETY: importer-provided buffer of size bytes.
        let Some(out) = (unsafe { arr_mut(bytes.cast::<u8>(), size) }) else {
            return null_arg(inst, Call::SerializeFMUstate, "serializedState", size);
        };
        inst.serialize_fmu_state(st, out)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    s: *mut fmi2FMUstate,
) -> fmi2Status {
    guarded(c, Call::DeSerializeFMUstate, |inst| {
        if s.is_null() {
            return null_arg(inst, Call::DeSerializeFMUstate, "FMUstate", 1);
        }
        // SAFETY: importer-provided buffer of size bytes.
        let Some(blob) = (unsafe { arr(bytes.cast::<u8>(), size) }) else {
            return null_arg(inst, Call::DeSerializeFMUstate, "serializedState", size);
        };
        let new = match inst.deserialize_fmu_state(blob) {
            Ok(n) => n,
            Err(e) => return e,
        };
        // SAFETY: s is a valid pointer to the importer's handle variable.
        let old = unsafe { *s };
        // SAFETY: as in state_arg.
        match unsafe { FmuState::from_handle(old) } {
            Some(st) => *st = *new,
            // SAFETY: s is valid for writing.
            None => unsafe { *s = Box::into_raw(new).cast() },
        }
        Status::Ok
    })
}
