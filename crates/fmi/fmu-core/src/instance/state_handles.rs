//! The FMU-state functions at the C boundary, shared by every shell: the importer's state
//! handles checked (NULL, one of this library's, this FMU's, this interface's) and states
//! written into the importer's handle variable. `arg` is the argument's name as the
//! version's header spells it (FMUstate, FMUState).

use super::{FmuState, Instance, Status};
use core::ffi::c_void;

impl Instance {
    fn null(&self, arg: &str) -> Status {
        self.report(
            Status::Error,
            &format!("argument {arg} is NULL (or misaligned)"),
        )
    }

    /// The state behind `s`, if it is one of this FMU's, or a refusal that names `arg` and why.
    ///
    /// # Safety
    /// `s` is NULL or a pointer; only pointers that carry the state's magic are dereferenced
    /// as states.
    pub unsafe fn state_at<'a>(
        &self,
        arg: &str,
        s: *mut c_void,
    ) -> Result<&'a mut FmuState, Status> {
        // SAFETY: from_handle only dereferences handles that carry the state magic number.
        let Some(st) = (unsafe { FmuState::from_handle(s) }) else {
            let msg = format!("{arg} is NULL or not a state of this FMU (freed already?)");
            return Err(self.report(Status::Error, &msg));
        };
        match self.incompatible(st) {
            Some(why) => Err(self.report(Status::Error, &why)),
            None => Ok(st),
        }
    }

    /// Get*FMUState: the state into the object at `*s` if it is one of this FMU's (no
    /// allocation), else into a new object whose handle is written to `*s`.
    ///
    /// # Safety
    /// `s` is NULL or points to the importer's handle variable.
    pub unsafe fn get_state_into(&self, arg: &str, s: *mut *mut c_void) -> Status {
        if s.is_null() {
            return self.null(arg);
        }
        // SAFETY: s points to the importer's handle variable.
        let old = unsafe { *s };
        // SAFETY: as in state_at.
        match unsafe { FmuState::from_handle(old) } {
            Some(st) => match self.incompatible(st) {
                None => self.snapshot_into(st),
                Some(why) => {
                    let msg = format!("the {arg} given to overwrite: {why}");
                    return self.report(Status::Error, &msg);
                }
            },
            // SAFETY: s is valid for writing.
            None => unsafe { *s = Box::into_raw(self.get_fmu_state()).cast() },
        }
        Status::Ok
    }

    /// Set*FMUState.
    ///
    /// # Safety
    /// As [`Instance::state_at`].
    pub unsafe fn set_state_from(&mut self, arg: &str, s: *mut c_void) -> Status {
        // SAFETY: per the contract.
        match unsafe { self.state_at(arg, s) } {
            Ok(st) => self.set_fmu_state(st),
            Err(e) => e,
        }
    }

    /// Free*FMUState: NULL in `*s` is ignored; else the state is freed and `*s` cleared.
    ///
    /// # Safety
    /// `s` is NULL or points to the importer's handle variable.
    pub unsafe fn free_state_at(&self, arg: &str, s: *mut *mut c_void) -> Status {
        if s.is_null() {
            return self.null(arg);
        }
        // SAFETY: s points to the importer's handle variable.
        let h = unsafe { *s };
        if h.is_null() {
            return Status::Ok;
        }
        // SAFETY: as in state_at.
        match unsafe { self.state_at(arg, h) } {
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
    }

    /// SerializedFMUStateSize.
    ///
    /// # Safety
    /// As [`Instance::state_at`]; `size` NULL or writable.
    pub unsafe fn serialized_size_at(&self, arg: &str, s: *mut c_void, size: *mut usize) -> Status {
        if size.is_null() {
            return self.null("size");
        }
        // SAFETY: per the contract.
        match unsafe { self.state_at(arg, s) } {
            Ok(st) => {
                // SAFETY: size is valid for writing.
                unsafe { *size = self.serialized_size(st) };
                Status::Ok
            }
            Err(e) => e,
        }
    }

    /// SerializeFMUState into the importer's buffer of `n` bytes.
    ///
    /// # Safety
    /// As [`Instance::state_at`]; `bytes` NULL or `n` writable bytes.
    pub unsafe fn serialize_state_at(
        &self,
        arg: &str,
        s: *mut c_void,
        bytes: *mut u8,
        n: usize,
    ) -> Status {
        // SAFETY: per the contract.
        let st = match unsafe { self.state_at(arg, s) } {
            Ok(st) => st,
            Err(e) => return e,
        };
        // SAFETY: the importer's buffer.
        match unsafe { crate::boundary::arr_mut(bytes, n) } {
            Some(out) => self.serialize_fmu_state(st, out),
            None => self.null("serializedState"),
        }
    }

    /// DeserializeFMUState: into the object at `*s` if it is one of this library's, else a
    /// new object whose handle is written to `*s`.
    ///
    /// # Safety
    /// `bytes` NULL or `n` readable bytes; `s` NULL or the importer's handle variable.
    pub unsafe fn deserialize_state_into(
        &self,
        arg: &str,
        bytes: *const u8,
        n: usize,
        s: *mut *mut c_void,
    ) -> Status {
        if s.is_null() {
            return self.null(arg);
        }
        // SAFETY: the importer's buffer.
        let Some(blob) = (unsafe { crate::boundary::arr(bytes, n) }) else {
            return self.null("serializedState");
        };
        let new = match self.deserialize_fmu_state(blob) {
            Ok(st) => st,
            Err(e) => return e,
        };
        // SAFETY: s points to the importer's handle variable; as in state_at.
        match unsafe { FmuState::from_handle(*s) } {
            Some(st) => *st = *new,
            // SAFETY: s is valid for writing.
            None => unsafe { *s = Box::into_raw(new).cast() },
        }
        Status::Ok
    }
}
