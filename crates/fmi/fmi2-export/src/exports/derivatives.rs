//! fmi2GetDirectionalDerivative, fmi2SetRealInputDerivatives, fmi2GetRealOutputDerivatives
//! (sections 2.1.9, 4.2.1); the logic is in instance/derivatives.rs.
#![allow(non_snake_case, clippy::missing_safety_doc)]

use super::*;

// ---- derivatives (the logic is in instance/derivatives.rs) ---------------------------

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    vUnknown_ref: *const fmi2ValueReference,
    nUnknown: usize,
    vKnown_ref: *const fmi2ValueReference,
    nKnown: usize,
    dvKnown: *const fmi2Real,
    dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    const CALL: Call = Call::GetDirectionalDerivative;
    guarded(c, CALL, |inst| {
        // SAFETY: importer-provided arrays of the given lengths.
        let (Some(vu), Some(vk), Some(dk), Some(du)) = (unsafe {
            (
                arr(vUnknown_ref, nUnknown),
                arr(vKnown_ref, nKnown),
                arr(dvKnown, nKnown),
                arr_mut(dvUnknown, nUnknown),
            )
        }) else {
            return null_arg(
                inst,
                CALL,
                "vUnknown_ref, vKnown_ref, dvKnown or dvUnknown",
                nUnknown.max(nKnown),
            );
        };
        inst.get_directional_derivative(vu, vk, dk, du)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    const CALL: Call = Call::SetRealInputDerivatives;
    guarded(c, CALL, |inst| {
        // SAFETY: importer-provided arrays of nvr elements.
        let (Some(v), Some(o), Some(x)) =
            (unsafe { (arr(vr, nvr), arr(order, nvr), arr(value, nvr)) })
        else {
            return null_arg(inst, CALL, "vr, order or value", nvr);
        };
        inst.set_real_input_derivatives(v, o, x)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *mut fmi2Real,
) -> fmi2Status {
    const CALL: Call = Call::GetRealOutputDerivatives;
    guarded(c, CALL, |inst| {
        // SAFETY: importer-provided arrays of nvr elements.
        let (Some(v), Some(o), Some(x)) =
            (unsafe { (arr(vr, nvr), arr(order, nvr), arr_mut(value, nvr)) })
        else {
            return null_arg(inst, CALL, "vr, order or value", nvr);
        };
        inst.get_real_output_derivatives(v, o, x)
    })
}
