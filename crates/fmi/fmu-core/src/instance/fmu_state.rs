//! FMU state (FMI 2.0 section 2.1.8): a snapshot of everything an instance needs to
//! continue identically, for every model of the layer, and its portable byte form.
//!
//! The snapshot holds the time and experiment settings, the FSM state, every variable
//! value (parameters, inputs, outputs), the continuous states and the integrator's memory
//! (step-size proposal, controller error, statistics). The built model is not copied: it is
//! a pure function of the parameters, so restoring rebuilds it only when the parameters
//! differ from the live ones. Caches (outputs, derivatives, a model's own memoised terms)
//! are pure functions of what is restored and are recomputed. A run that restores a
//! snapshot is therefore bitwise the run that took it.
//!
//! Byte form, all integers and floats little-endian (ARCHITECTURE.md):
//! ```text
//! "FMUSTATE"  8 bytes    magic
//! version     u32        STATE_FORMAT_VERSION
//! id          u16 + utf8 model identifier
//! guid        u16 + utf8 GUID of modelDescription.xml
//! length      u64        payload bytes
//! payload     see `write_payload`
//! checksum    32 bytes   SHA-256 of everything before it
//! ```

use super::persist::{Persist, Reader, Writer, restorable, size_of};
use super::{FmuType, Instance, Restorable, Status};
use crate::model::Values;
use sha2::{Digest, Sha256};

/// The version of the byte form written; blobs of another version are refused. The
/// payload is [`Saved`] in its field order (the version changes whenever that order or a
/// field's form does).
pub const STATE_FORMAT_VERSION: u32 = 3;
const MAGIC: &[u8; 8] = b"FMUSTATE";
const CHECKSUM_LEN: usize = 32;
/// "fmustate": the first word of every state object of this layer.
const HANDLE_MAGIC: u64 = u64::from_be_bytes(*b"fmustate");

restorable! {
    /// What a snapshot holds: the payload of the byte form, in this order.
    struct Saved {
        fmu_type: FmuType,
        /// The model was built from `live.values` (false: it will be built when needed).
        model_built: bool,
        live: Restorable,
        /// The integrator's memory: step proposal, controller error, statistics.
        solver: ode::Memory,
    }
}

/// A snapshot of an instance (the object behind an fmi2FMUstate).
#[repr(C)]
#[derive(Debug, Clone)]
pub struct FmuState {
    magic: u64,
    /// Which model type took it (the bound factory), so another FMU's state is refused.
    factory: *const (),
    saved: Saved,
}

// A plain data snapshot; the factory pointer is only compared, never dereferenced.
unsafe impl Send for FmuState {}

/// The object of type `T` behind a C handle, if the handle is not NULL, is aligned for `T`
/// and its first word is `magic` (the check of every handle an FMI shell hands out).
///
/// # Safety
/// `T` must be `repr(C)` with a `u64` magic as its first field, and `p` NULL or a pointer to
/// a live `T` or to at least 8 readable bytes of another object.
pub unsafe fn tagged<'a, T>(p: *mut core::ffi::c_void, magic: u64) -> Option<&'a mut T> {
    if p.is_null() || !(p as usize).is_multiple_of(core::mem::align_of::<T>()) {
        return None;
    }
    // SAFETY: per the contract above.
    unsafe {
        if core::ptr::read(p as *const u64) != magic {
            return None;
        }
        Some(&mut *(p as *mut T))
    }
}

/// The shared [`tagged`]: for a `T` whose magic is a `Cell<u64>` (the handle may be
/// reached again while a call on it runs, so it is never borrowed exclusively as a whole).
///
/// # Safety
/// As for [`tagged`].
pub unsafe fn tagged_ref<'a, T>(p: *mut core::ffi::c_void, magic: u64) -> Option<&'a T> {
    if p.is_null() || !(p as usize).is_multiple_of(core::mem::align_of::<T>()) {
        return None;
    }
    // SAFETY: per the contract above.
    unsafe {
        if core::ptr::read_volatile(p as *const u64) != magic {
            return None;
        }
        Some(&*(p as *const T))
    }
}

impl FmuState {
    /// The state object behind a handle, if it is one of ours.
    ///
    /// # Safety
    /// `p` must be NULL or a pointer returned by fmi2GetFMUstate or
    /// fmi2DeSerializeFMUstate of this library and not yet freed.
    pub unsafe fn from_handle<'a>(p: *mut core::ffi::c_void) -> Option<&'a mut FmuState> {
        // SAFETY: per the contract above; FmuState is repr(C) with the magic first.
        unsafe { tagged(p, HANDLE_MAGIC) }
    }

    /// Mark the object as freed, so a stale handle is refused.
    pub fn invalidate(&mut self) {
        self.magic = 0;
    }
}

impl Instance {
    fn factory_id(&self) -> *const () {
        self.factory as *const dyn crate::model::Factory as *const ()
    }

    fn saved(&self) -> Saved {
        Saved {
            fmu_type: self.fmu_type,
            model_built: self.built.current(),
            live: self.live.clone(),
            solver: self.solver.memory(),
        }
    }

    /// fmi2GetFMUstate: a new snapshot (allocates once).
    pub fn get_fmu_state(&self) -> Box<FmuState> {
        Box::new(FmuState {
            magic: HANDLE_MAGIC,
            factory: self.factory_id(),
            saved: self.saved(),
        })
    }

    /// fmi2GetFMUstate into an existing snapshot of this FMU: no allocation.
    pub fn snapshot_into(&self, s: &mut FmuState) {
        s.factory = self.factory_id();
        let Saved {
            fmu_type,
            model_built,
            live,
            solver,
        } = &mut s.saved;
        *fmu_type = self.fmu_type;
        *model_built = self.built.current();
        live.clone_from(&self.live);
        *solver = self.solver.memory();
    }

    /// Why `s` cannot be used with this instance (another FMU's, another interface's, other
    /// dimensions), if it cannot: every FMU-state call checks it.
    pub fn incompatible(&self, s: &FmuState) -> Option<String> {
        if !core::ptr::eq(s.factory, self.factory_id()) {
            return Some(format!(
                "the FMU state was taken from another FMU, not from {}",
                self.info.model_identifier
            ));
        }
        if s.saved.fmu_type != self.fmu_type {
            return Some(format!(
                "the FMU state was taken from a {:?} instance; this one is {:?}",
                s.saved.fmu_type, self.fmu_type
            ));
        }
        let dims = |v: &Values, x: &[f64], d: &[f64]| {
            (
                v.real.len(),
                v.integer.len(),
                v.boolean.len(),
                x.len(),
                d.len(),
            )
        };
        let (theirs, ours) = (&s.saved.live, &self.live);
        if dims(&theirs.values, &theirs.x, &theirs.input_slopes)
            != dims(&ours.values, &ours.x, &ours.input_slopes)
            || theirs.input_since.len() != ours.input_since.len()
        {
            return Some("the FMU state has other dimensions than this FMU".into());
        }
        None
    }

    /// fmi2SetFMUstate: continue exactly from the snapshot. No allocation unless the
    /// parameters differ and the model must be rebuilt.
    pub fn set_fmu_state(&mut self, s: &FmuState) -> Status {
        if let Some(why) = self.incompatible(s) {
            return self.report(Status::Error, &why);
        }
        let saved = &s.saved;
        let rebuild = saved.model_built
            && !(self.built.current()
                && self
                    .layout
                    .params
                    .same(&self.live.values, &saved.live.values));
        self.live.clone_from(&saved.live);
        self.cache.invalidate();
        if rebuild {
            if let Err(e) = self.build_model(false) {
                return self.report(
                    Status::Error,
                    &format!("the model cannot be built from the state's parameters: {e}"),
                );
            }
            self.built.warnings.clear();
            if !self.initializing()
                && let Err(st) = self.freeze_inactive_states()
            {
                return st;
            }
        } else if !saved.model_built {
            self.built.dirty = true;
        }
        self.solver.rtol = self.live.tolerance;
        self.solver.atol = self.live.tolerance;
        self.solver.set_memory(saved.solver);
        Status::Ok
    }

    /// fmi2SerializedFMUstateSize.
    pub fn serialized_size(&self, s: &FmuState) -> usize {
        header_len(self.info.model_identifier, self.guid()) + size_of(&s.saved) + CHECKSUM_LEN
    }

    fn guid(&self) -> &str {
        self.token
    }

    /// fmi2SerializeFMUstate into `out` (at least [`Instance::serialized_size`] bytes).
    pub fn serialize_fmu_state(&self, s: &FmuState, out: &mut [u8]) -> Status {
        if let Some(why) = self.incompatible(s) {
            return self.report(Status::Error, &why);
        }
        let need = self.serialized_size(s);
        let Some(out) = out.get_mut(..need) else {
            let msg = format!(
                "size = {} is too small: the serialized size is {need}",
                out.len()
            );
            return self.report(Status::Error, &msg);
        };
        let mut w = Writer { out, at: 0 };
        w.bytes(MAGIC);
        STATE_FORMAT_VERSION.put(&mut w);
        w.str16(self.info.model_identifier);
        w.str16(self.guid());
        (size_of(&s.saved) as u64).put(&mut w);
        s.saved.put(&mut w);
        let end = w.at;
        let digest = Sha256::digest(w.out.get(..end).unwrap_or(&[]));
        w.bytes(&digest);
        Status::Ok
    }

    /// fmi2DeSerializeFMUstate: a snapshot from bytes, after checking each part; a refused
    /// blob changes nothing (the message says which check failed).
    pub fn deserialize_fmu_state(&self, bytes: &[u8]) -> Result<Box<FmuState>, Status> {
        self.parse(bytes)
            .map_err(|why| self.report(Status::Error, &why))
    }

    fn parse(&self, bytes: &[u8]) -> Result<Box<FmuState>, String> {
        if bytes.is_empty() {
            return Err("the serialized FMU state is empty".into());
        }
        let mut r = Reader { b: bytes, at: 0 };
        let magic = r.take(MAGIC.len());
        if magic != Some(MAGIC.as_slice()) {
            return Err("not a serialized FMU state of this layer (wrong magic)".into());
        }
        let version = u32::get(&mut r).ok_or("truncated before the format version")?;
        if version > STATE_FORMAT_VERSION {
            return Err(format!(
                "format version {version} is newer than this FMU reads ({STATE_FORMAT_VERSION})"
            ));
        }
        if version < STATE_FORMAT_VERSION {
            return Err(format!(
                "format version {version} is older than this FMU reads ({STATE_FORMAT_VERSION}): \
                 the state was saved by an earlier build"
            ));
        }
        let id = r.str16().ok_or("truncated in the model identifier")?;
        if id != self.info.model_identifier {
            return Err(format!(
                "the state is of model {id:?}, not {:?}",
                self.info.model_identifier
            ));
        }
        let guid = r.str16().ok_or("truncated in the GUID")?;
        if guid != self.guid() {
            return Err(format!(
                "the state's GUID {guid:?} is not this FMU's {:?} (another build of the model)",
                self.guid()
            ));
        }
        let len = u64::get(&mut r).ok_or("truncated before the payload length")? as usize;
        let body_end = r.at.checked_add(len).ok_or("payload length overflows")?;
        let expected = body_end
            .checked_add(CHECKSUM_LEN)
            .ok_or("payload length overflows")?;
        if bytes.len() != expected {
            return Err(format!(
                "{} bytes, but the header announces {expected} (truncated or padded)",
                bytes.len()
            ));
        }
        let (body, sum) = (bytes.get(..body_end), bytes.get(body_end..));
        if body.map(|b| Sha256::digest(b).to_vec()) != sum.map(<[u8]>::to_vec) {
            return Err("the checksum does not match: the blob is corrupted".into());
        }
        let saved = Saved::get(&mut r).ok_or("the payload is malformed")?;
        let s = Box::new(FmuState {
            magic: HANDLE_MAGIC,
            factory: self.factory_id(),
            saved,
        });
        if r.at != body_end {
            return Err("the payload is longer than its content".into());
        }
        if let Some(why) = self.incompatible(&s) {
            return Err(why);
        }
        Ok(s)
    }
}

fn header_len(id: &str, guid: &str) -> usize {
    MAGIC.len() + 4 + 2 + id.len() + 2 + guid.len() + 8
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state::State;

    fn sample() -> Saved {
        Saved {
            fmu_type: FmuType::CoSimulation,
            model_built: true,
            live: Restorable {
                state: State::StepComplete,
                t: 1.5,
                start_time: 0.5,
                stop_time: Some(9.0),
                tolerance: 1e-6,
                last_successful_time: 1.25,
                values: Values {
                    real: vec![1.0, -2.0, 3.5],
                    integer: vec![7],
                    boolean: vec![true, false],
                },
                x: vec![0.1, 0.2],
                input_slopes: vec![0.0, 4.0],
                input_since: vec![0.5, 1.0],
                discrete: vec![0.25, -1.0, 2.0],
                next_sample: 3,
                segment_t: 1.0,
                segment_x: vec![0.05, 0.15],
            },
            solver: ode::Memory {
                h_next: 0.01,
                err_old: 0.3,
                stats: ode::Stats {
                    accepted: 10,
                    rejected: 2,
                    rhs_evals: 70,
                },
            },
        }
    }

    fn round_trip(s: &Saved) -> Option<Saved> {
        let mut buf = vec![0u8; size_of(s)];
        let mut w = Writer {
            out: &mut buf,
            at: 0,
        };
        s.put(&mut w);
        let mut r = Reader { b: &buf, at: 0 };
        let back = Saved::get(&mut r)?;
        (r.at == buf.len()).then_some(back)
    }

    /// Every field of the restorable state, alone, survives the copy of a rollback and
    /// the byte form, and is seen by the comparison (so no field can be left out).
    #[test]
    fn every_field_of_the_restorable_state_is_rolled_back_and_serialized() {
        let base = sample();
        assert_eq!(round_trip(&base).as_ref(), Some(&base));
        let n_live = Restorable::FIELDS.len();
        assert_eq!(n_live, 14, "a new field: this test covers it by itself");
        let mut covered = 0;
        for i in 0..Saved::FIELDS.len() + n_live {
            let mut s = base.clone();
            let field = if i < Saved::FIELDS.len() {
                assert!(s.perturb_field(i));
                Saved::FIELDS[i]
            } else {
                assert!(s.live.perturb_field(i - Saved::FIELDS.len()));
                Restorable::FIELDS[i - Saved::FIELDS.len()]
            };
            assert_ne!(s, base, "{field}: a change is not seen by the comparison");
            let mut rolled_back = base.clone();
            rolled_back.clone_from(&s);
            assert_eq!(rolled_back, s, "{field}: not copied by a rollback");
            assert_eq!(round_trip(&s).as_ref(), Some(&s), "{field}: not serialized");
            covered += 1;
        }
        assert_eq!(covered, Saved::FIELDS.len() + n_live);
        assert!(!base.clone().perturb_field(Saved::FIELDS.len()));
    }

    #[test]
    fn a_truncated_or_inflated_payload_is_refused() {
        let s = sample();
        let mut buf = vec![0u8; size_of(&s)];
        s.put(&mut Writer {
            out: &mut buf,
            at: 0,
        });
        for cut in [1, 8, buf.len() / 2, buf.len() - 1] {
            let mut r = Reader {
                b: buf.get(..cut).unwrap_or(&[]),
                at: 0,
            };
            assert!(Saved::get(&mut r).is_none(), "cut at {cut}");
        }
        // A count far beyond the bytes left allocates nothing and is refused.
        // fmu type, model built, FSM state; t, start; stop (flag + value); tolerance, last.
        let at_reals = 3 + 8 * 2 + 9 + 8 * 2;
        let mut big = buf.clone();
        if let Some(c) = big.get_mut(at_reals..at_reals + 4) {
            c.copy_from_slice(&u32::MAX.to_le_bytes());
        }
        assert!(Saved::get(&mut Reader { b: &big, at: 0 }).is_none());
    }
}
