//! The Co-Simulation functions (chapter 4); the logic is in instance/cosim.rs.
#![allow(non_snake_case, clippy::missing_safety_doc)]

use super::*;

// ---- Co-Simulation ------------------------------------------------------------------

#[unsafe(no_mangle)]
#[cfg_attr(target_os = "linux", unsafe(link_section = ".text.hot"))]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    guarded(c, Call::DoStep, |inst| {
        inst.do_step(currentCommunicationPoint, communicationStepSize)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    // Only legal while a step is in progress, which never happens: the table refuses it.
    guarded(c, Call::CancelStep, |_| Status::Ok)
}

fn status_value<T>(
    c: fmi2Component,
    call: Call,
    s: fmi2StatusKind,
    value: *mut T,
    f: impl FnOnce(&mut Instance, StatusKind, &mut T) -> Status,
) -> fmi2Status {
    guarded(c, call, |inst| {
        // SAFETY: importer-provided pointer to one value.
        let Some(out) = (unsafe { arr_mut(value, 1) }).and_then(|v| v.first_mut()) else {
            return null_arg(inst, call, "value", 1);
        };
        f(inst, StatusKind::from_raw(s), out)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    status_value(c, Call::GetStatus, s, value, |i, k, _| {
        i.get_other_status(k)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    status_value(c, Call::GetRealStatus, s, value, |i, k, out| {
        i.get_real_status(k, out)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> fmi2Status {
    status_value(c, Call::GetIntegerStatus, s, value, |i, k, _| {
        i.get_other_status(k)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    status_value(c, Call::GetBooleanStatus, s, value, |i, k, out| {
        i.get_boolean_status(k, out)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    status_value(c, Call::GetStringStatus, s, value, |i, k, _| {
        i.get_other_status(k)
    })
}
