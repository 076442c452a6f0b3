//! The FMU-state functions (FMI 3.0 section 2.2.7) and the partial derivatives (section
//! 2.2.11); the logic is the core's (instance/fmu_state.rs, instance/derivatives.rs).
#![allow(non_snake_case, clippy::missing_safety_doc)]

use super::*;

/// The argument's name in the FMI 3.0 headers.
const ARG: &str = "FMUState";

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetFMUState(c: fmi3Instance, s: *mut fmi3FMUState) -> fmi3Status {
    const CALL: Call = Call::new("fmi3GetFMUState", Kind::FmuState);
    // SAFETY: s is NULL or the importer's handle variable.
    guarded(c, CALL, |inst| unsafe { inst.get_state_into(ARG, s) })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetFMUState(c: fmi3Instance, s: fmi3FMUState) -> fmi3Status {
    const CALL: Call = Call::new("fmi3SetFMUState", Kind::FmuState);
    // SAFETY: only handles that carry the state magic are dereferenced.
    guarded(c, CALL, |inst| unsafe { inst.set_state_from(ARG, s) })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3FreeFMUState(c: fmi3Instance, s: *mut fmi3FMUState) -> fmi3Status {
    const CALL: Call = Call::new("fmi3FreeFMUState", Kind::FmuState);
    // SAFETY: s is NULL or the importer's handle variable.
    guarded(c, CALL, |inst| unsafe { inst.free_state_at(ARG, s) })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
    c: fmi3Instance,
    s: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    const CALL: Call = Call::new("fmi3SerializedFMUStateSize", Kind::FmuState);
    // SAFETY: as above; size is NULL or writable.
    guarded(c, CALL, |inst| unsafe {
        inst.serialized_size_at(ARG, s, size)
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
    // SAFETY: as above; the importer's buffer of size bytes.
    guarded(c, CALL, |inst| unsafe {
        inst.serialize_state_at(ARG, s, serializedState, size)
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
    // SAFETY: as above.
    guarded(c, CALL, |inst| unsafe {
        inst.deserialize_state_into(ARG, serializedState, size, s)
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
