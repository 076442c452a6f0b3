//! The FMU-state functions (FMI 3.0 section 2.2.7) and the partial derivatives (section
//! 2.2.11); the logic is the core's (instance/fmu_state.rs, instance/derivatives.rs).
#![allow(non_snake_case, clippy::missing_safety_doc)]

use super::*;
use fmu_core::FmuState;

/// The state object behind a handle, if it is one of this FMU's, or a refusal that names
/// the argument and why (every FMU-state call checks the owner).
fn state_arg<'a>(
    inst: &mut Instance,
    call: Call,
    s: fmi3FMUState,
) -> Result<&'a mut FmuState, Status> {
    // SAFETY: from_handle only dereferences handles that carry the state magic number.
    let Some(st) = (unsafe { FmuState::from_handle(s) }) else {
        let msg = format!(
            "{}: FMUState is NULL or not a state of this FMU (freed already?)",
            call.name
        );
        return Err(inst.report(Status::Error, &msg));
    };
    match inst.incompatible(st) {
        Some(why) => Err(inst.report(Status::Error, &format!("{}: {why}", call.name))),
        None => Ok(st),
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetFMUState(c: fmi3Instance, s: *mut fmi3FMUState) -> fmi3Status {
    const CALL: Call = Call::new("fmi3GetFMUState", Kind::FmuState);
    guarded(c, CALL, |inst| {
        if s.is_null() {
            return null_arg(inst, CALL, "FMUState", 1);
        }
        // SAFETY: s is a valid pointer to the importer's handle variable.
        let old = unsafe { *s };
        // SAFETY: as in state_arg.
        match unsafe { FmuState::from_handle(old) } {
            // An existing state object of this FMU: overwrite it, no allocation.
            Some(st) => match inst.incompatible(st) {
                None => inst.snapshot_into(st),
                Some(why) => {
                    let msg = format!("the FMUState given to overwrite: {why}");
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
pub unsafe extern "C" fn fmi3SetFMUState(c: fmi3Instance, s: fmi3FMUState) -> fmi3Status {
    const CALL: Call = Call::new("fmi3SetFMUState", Kind::FmuState);
    guarded(c, CALL, |inst| match state_arg(inst, CALL, s) {
        Ok(st) => inst.set_fmu_state(st),
        Err(e) => e,
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3FreeFMUState(c: fmi3Instance, s: *mut fmi3FMUState) -> fmi3Status {
    const CALL: Call = Call::new("fmi3FreeFMUState", Kind::FmuState);
    guarded(c, CALL, |inst| {
        if s.is_null() {
            return null_arg(inst, CALL, "FMUState", 1);
        }
        // SAFETY: s points to the importer's handle variable.
        let h = unsafe { *s };
        if h.is_null() {
            // FMI 3.0 section 2.2.7: freeing a NULL state is ignored.
            return Status::Ok;
        }
        match state_arg(inst, CALL, h) {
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
pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
    c: fmi3Instance,
    s: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    const CALL: Call = Call::new("fmi3SerializedFMUStateSize", Kind::FmuState);
    guarded(c, CALL, |inst| {
        let n = match state_arg(inst, CALL, s) {
            Ok(st) => inst.serialized_size(st),
            Err(e) => return e,
        };
        if put(size, n) {
            Status::Ok
        } else {
            null_arg(inst, CALL, "size", 1)
        }
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SerializeFMUState(
    c: fmi3Instance,
    s: fmi3FMUState,
    serializedState: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    const CALL: Call = Call::new("fmi3SerializeFMUState", Kind::FmuState);
    guarded(c, CALL, |inst| {
        let st = match state_arg(inst, CALL, s) {
            Ok(st) => st,
            Err(e) => return e,
        };
        // SAFETY: an importer-provided buffer of `size` bytes.
        match unsafe { arr_mut(serializedState, size) } {
            Some(out) => inst.serialize_fmu_state(st, out),
            None => null_arg(inst, CALL, "serializedState", size),
        }
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3DeserializeFMUState(
    c: fmi3Instance,
    serializedState: *const fmi3Byte,
    size: usize,
    s: *mut fmi3FMUState,
) -> fmi3Status {
    const CALL: Call = Call::new("fmi3DeserializeFMUState", Kind::FmuState);
    guarded(c, CALL, |inst| {
        if s.is_null() {
            return null_arg(inst, CALL, "FMUState", 1);
        }
        // SAFETY: an importer-provided buffer of `size` bytes.
        let Some(bytes) = (unsafe { arr(serializedState, size) }) else {
            return null_arg(inst, CALL, "serializedState", size);
        };
        match inst.deserialize_fmu_state(bytes) {
            Ok(st) => {
                // SAFETY: s is valid for writing.
                unsafe { *s = Box::into_raw(st).cast() };
                Status::Ok
            }
            Err(e) => e,
        }
    })
}

// ---- partial derivatives (section 2.2.11) -------------------------------------------------

macro_rules! partial {
    ($name:ident, $adjoint:expr) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(
            c: fmi3Instance,
            unknowns: *const fmi3ValueReference,
            nUnknowns: usize,
            knowns: *const fmi3ValueReference,
            nKnowns: usize,
            seed: *const fmi3Float64,
            nSeed: usize,
            sensitivity: *mut fmi3Float64,
            nSensitivity: usize,
        ) -> fmi3Status {
            const CALL: Call = Call::new(stringify!($name), Kind::PartialDerivative);
            guarded(c, CALL, |inst| {
                // SAFETY: importer-provided arrays of the given lengths.
                let (Some(u), Some(k), Some(sd), Some(out)) = (
                    unsafe { arr(unknowns, nUnknowns) },
                    unsafe { arr(knowns, nKnowns) },
                    unsafe { arr(seed, nSeed) },
                    unsafe { arr_mut(sensitivity, nSensitivity) },
                ) else {
                    return null_arg(
                        inst,
                        CALL,
                        "unknowns, knowns, seed or sensitivity",
                        nUnknowns,
                    );
                };
                inst.directional(u, k, sd, out, $adjoint)
            })
        }
    };
}

partial!(fmi3GetDirectionalDerivative, false);
partial!(fmi3GetAdjointDerivative, true);
