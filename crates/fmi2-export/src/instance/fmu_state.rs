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
//! "FMI2STAT"  8 bytes    magic
//! version     u32        STATE_FORMAT_VERSION
//! id          u16 + utf8 model identifier
//! guid        u16 + utf8 GUID of modelDescription.xml
//! length      u64        payload bytes
//! payload     see `write_payload`
//! checksum    32 bytes   SHA-256 of everything before it
//! ```

use super::{FmuType, Instance, Status};
use crate::model::Values;
use crate::state_machine::State;
use crate::variables::VarKind;
use sha2::{Digest, Sha256};

/// The version of the byte form written; blobs of a newer version are refused.
pub const STATE_FORMAT_VERSION: u32 = 1;
const MAGIC: &[u8; 8] = b"FMI2STAT";
const CHECKSUM_LEN: usize = 32;
/// "fmi2stat": the first word of every state object of this layer.
const HANDLE_MAGIC: u64 = u64::from_be_bytes(*b"fmi2stat");

/// A snapshot of an instance (the object behind an fmi2FMUstate).
#[repr(C)]
#[derive(Debug, Clone)]
pub struct FmuState {
    magic: u64,
    /// Which model type took it (the bound factory), so another FMU's state is refused.
    factory: *const (),
    fmu_type: FmuType,
    state: State,
    t: f64,
    start_time: f64,
    stop_time: Option<f64>,
    tolerance: f64,
    last_successful_time: f64,
    /// The model was built from `values` (false: it will be built when needed).
    model_built: bool,
    values: Values,
    x: Vec<f64>,
    /// The input derivatives for the next steps (fmi2SetRealInputDerivatives).
    input_slopes: Vec<f64>,
    solver: ode::Memory,
}

// A plain data snapshot; the factory pointer is only compared, never dereferenced.
unsafe impl Send for FmuState {}

impl FmuState {
    /// The state object behind a handle, if it is one of ours.
    ///
    /// # Safety
    /// `p` must be NULL or a pointer returned by fmi2GetFMUstate or
    /// fmi2DeSerializeFMUstate of this library and not yet freed.
    pub unsafe fn from_handle<'a>(p: *mut core::ffi::c_void) -> Option<&'a mut FmuState> {
        if p.is_null() || !(p as usize).is_multiple_of(core::mem::align_of::<FmuState>()) {
            return None;
        }
        let s = p as *mut FmuState;
        // SAFETY: per the contract above; the first field is the magic (repr(C)).
        unsafe {
            if core::ptr::read(s as *const u64) != HANDLE_MAGIC {
                return None;
            }
            Some(&mut *s)
        }
    }

    /// Mark the object as freed, so a stale handle is refused.
    pub fn invalidate(&mut self) {
        self.magic = 0;
    }
}

fn state_code(s: State) -> u8 {
    State::ALL.iter().position(|x| *x == s).unwrap_or(0) as u8
}

fn type_code(t: FmuType) -> u8 {
    match t {
        FmuType::ModelExchange => 0,
        FmuType::CoSimulation => 1,
    }
}

impl Instance {
    fn factory_id(&self) -> *const () {
        self.factory as *const dyn crate::model::Factory as *const ()
    }

    /// fmi2GetFMUstate: a new snapshot (allocates once).
    pub fn get_fmu_state(&self) -> Box<FmuState> {
        let mut s = Box::new(FmuState {
            magic: HANDLE_MAGIC,
            factory: self.factory_id(),
            fmu_type: self.fmu_type,
            state: self.state,
            t: 0.0,
            start_time: 0.0,
            stop_time: None,
            tolerance: 0.0,
            last_successful_time: 0.0,
            model_built: false,
            values: Values::default(),
            x: Vec::new(),
            input_slopes: Vec::new(),
            solver: ode::Memory::default(),
        });
        self.snapshot_into(&mut s);
        s
    }

    /// fmi2GetFMUstate into an existing snapshot of this FMU: no allocation.
    pub fn snapshot_into(&self, s: &mut FmuState) {
        s.factory = self.factory_id();
        s.fmu_type = self.fmu_type;
        s.state = self.state;
        s.t = self.t;
        s.start_time = self.start_time;
        s.stop_time = self.stop_time;
        s.tolerance = self.tolerance;
        s.last_successful_time = self.last_successful_time;
        s.model_built = self.model.is_some() && !self.model_dirty;
        s.values.clone_from(&self.values);
        s.x.clone_from(&self.x);
        s.input_slopes.clone_from(&self.input_slopes);
        s.solver = self.solver.memory();
    }

    /// Why `s` cannot be set into this instance, if it cannot.
    fn incompatible(&self, s: &FmuState) -> Option<String> {
        if !core::ptr::eq(s.factory, self.factory_id()) {
            return Some(format!(
                "the FMU state was taken from another FMU, not from {}",
                self.info.model_identifier
            ));
        }
        if s.fmu_type != self.fmu_type {
            return Some(format!(
                "the FMU state was taken from a {:?} instance; this one is {:?}",
                s.fmu_type, self.fmu_type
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
        if dims(&s.values, &s.x, &s.input_slopes) != dims(&self.values, &self.x, &self.input_slopes)
        {
            return Some("the FMU state has other dimensions than this FMU".into());
        }
        None
    }

    fn same_parameters(&self, v: &Values) -> bool {
        self.params.iter().all(|&i| {
            let Some(var) = self.info.variables.get(i) else {
                return true;
            };
            let at = var.vr as usize;
            match var.kind {
                VarKind::Real { .. } => {
                    self.values.real.get(at).map(|a| a.to_bits())
                        == v.real.get(at).map(|b| b.to_bits())
                }
                VarKind::Integer { .. } => self.values.integer.get(at) == v.integer.get(at),
                VarKind::Boolean { .. } => self.values.boolean.get(at) == v.boolean.get(at),
            }
        })
    }

    /// fmi2SetFMUstate: continue exactly from the snapshot. No allocation unless the
    /// parameters differ and the model must be rebuilt.
    pub fn set_fmu_state(&mut self, s: &FmuState) -> Status {
        if let Some(why) = self.incompatible(s) {
            return self.report(Status::Error, &format!("fmi2SetFMUstate: {why}"));
        }
        let rebuild = s.model_built
            && !(self.model.is_some() && !self.model_dirty && self.same_parameters(&s.values));
        self.values.clone_from(&s.values);
        self.x.clone_from(&s.x);
        self.input_slopes.clone_from(&s.input_slopes);
        self.t = s.t;
        self.start_time = s.start_time;
        self.stop_time = s.stop_time;
        self.tolerance = s.tolerance;
        self.last_successful_time = s.last_successful_time;
        self.outputs_valid = false;
        self.derivs_valid = false;
        if rebuild {
            if let Err(e) = self.build_model(false) {
                return self.report(
                    Status::Error,
                    &format!("fmi2SetFMUstate: the model cannot be built from the state's parameters: {e}"),
                );
            }
            self.warnings.clear();
            if !matches!(s.state, State::Instantiated | State::InitializationMode)
                && let Err(st) = self.freeze_inactive_states()
            {
                return st;
            }
        } else if !s.model_built {
            self.model_dirty = true;
        }
        self.solver.rtol = self.tolerance;
        self.solver.atol = self.tolerance;
        self.solver.set_memory(s.solver);
        self.state = s.state;
        Status::Ok
    }

    /// fmi2SerializedFMUstateSize.
    pub fn serialized_size(&self, s: &FmuState) -> usize {
        header_len(self.info.model_identifier, self.guid()) + payload_len(s) + CHECKSUM_LEN
    }

    fn guid(&self) -> &str {
        self.factory.guid().unwrap_or("")
    }

    /// fmi2SerializeFMUstate into `out` (at least [`Instance::serialized_size`] bytes).
    pub fn serialize_fmu_state(&self, s: &FmuState, out: &mut [u8]) -> Status {
        if let Some(why) = self.incompatible(s) {
            return self.report(Status::Error, &format!("fmi2SerializeFMUstate: {why}"));
        }
        let need = self.serialized_size(s);
        let Some(out) = out.get_mut(..need) else {
            let msg = format!(
                "fmi2SerializeFMUstate: size = {} is too small: fmi2SerializedFMUstateSize gives {need}",
                out.len()
            );
            return self.report(Status::Error, &msg);
        };
        let mut w = Writer { out, at: 0 };
        w.bytes(MAGIC);
        w.u32(STATE_FORMAT_VERSION);
        w.str16(self.info.model_identifier);
        w.str16(self.guid());
        w.u64(payload_len(s) as u64);
        write_payload(&mut w, s);
        let end = w.at;
        let digest = Sha256::digest(w.out.get(..end).unwrap_or(&[]));
        w.bytes(&digest);
        Status::Ok
    }

    /// fmi2DeSerializeFMUstate: a snapshot from bytes, after checking each part; a refused
    /// blob changes nothing (the message says which check failed).
    pub fn deserialize_fmu_state(&self, bytes: &[u8]) -> Result<Box<FmuState>, Status> {
        self.parse(bytes)
            .map_err(|why| self.report(Status::Error, &format!("fmi2DeSerializeFMUstate: {why}")))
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
        let version = r.u32().ok_or("truncated before the format version")?;
        if version > STATE_FORMAT_VERSION {
            return Err(format!(
                "format version {version} is newer than this FMU reads ({STATE_FORMAT_VERSION})"
            ));
        }
        if version == 0 {
            return Err("format version 0 does not exist".into());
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
        let len = r.u64().ok_or("truncated before the payload length")? as usize;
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
        let mut s = self.get_fmu_state();
        read_payload(&mut r, &mut s).ok_or("the payload is malformed")?;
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

fn payload_len(s: &FmuState) -> usize {
    let counted = |n: usize, size: usize| 4 + n * size;
    4 + 8 * 5
        + 8 * 2
        + 8 * 3
        + counted(s.values.real.len(), 8)
        + counted(s.values.integer.len(), 4)
        + counted(s.values.boolean.len(), 1)
        + counted(s.x.len(), 8)
        + counted(s.input_slopes.len(), 8)
}

/// The payload, in this order: fmu type, FSM state, model built, stop time defined (u8
/// each); t, start time, stop time, tolerance, last successful time; the integrator's
/// proposed step and last error (f64); its accepted, rejected steps and evaluations (u64);
/// then Reals, Integers, Booleans (u8), continuous states and input derivatives, each a
/// u32 count + values.
fn write_payload(w: &mut Writer<'_>, s: &FmuState) {
    w.bytes(&[
        type_code(s.fmu_type),
        state_code(s.state),
        u8::from(s.model_built),
        u8::from(s.stop_time.is_some()),
    ]);
    for v in [
        s.t,
        s.start_time,
        s.stop_time.unwrap_or(0.0),
        s.tolerance,
        s.last_successful_time,
        s.solver.h_next,
        s.solver.err_old,
    ] {
        w.f64(v);
    }
    for v in [
        s.solver.stats.accepted,
        s.solver.stats.rejected,
        s.solver.stats.rhs_evals,
    ] {
        w.u64(v);
    }
    w.u32(s.values.real.len() as u32);
    s.values.real.iter().for_each(|v| w.f64(*v));
    w.u32(s.values.integer.len() as u32);
    s.values
        .integer
        .iter()
        .for_each(|v| w.bytes(&v.to_le_bytes()));
    w.u32(s.values.boolean.len() as u32);
    s.values
        .boolean
        .iter()
        .for_each(|v| w.bytes(&[u8::from(*v)]));
    w.u32(s.x.len() as u32);
    s.x.iter().for_each(|v| w.f64(*v));
    w.u32(s.input_slopes.len() as u32);
    s.input_slopes.iter().for_each(|v| w.f64(*v));
}

fn read_payload(r: &mut Reader<'_>, s: &mut FmuState) -> Option<()> {
    let flags = r.take(4)?;
    let (ty, st, built, stop) = (
        *flags.first()?,
        *flags.get(1)?,
        *flags.get(2)?,
        *flags.get(3)?,
    );
    s.fmu_type = match ty {
        0 => FmuType::ModelExchange,
        1 => FmuType::CoSimulation,
        _ => return None,
    };
    s.state = *State::ALL.get(st as usize)?;
    s.model_built = match built {
        0 => false,
        1 => true,
        _ => return None,
    };
    s.t = r.f64()?;
    s.start_time = r.f64()?;
    let stop_time = r.f64()?;
    s.stop_time = match stop {
        0 => None,
        1 => Some(stop_time),
        _ => return None,
    };
    s.tolerance = r.f64()?;
    s.last_successful_time = r.f64()?;
    s.solver.h_next = r.f64()?;
    s.solver.err_old = r.f64()?;
    s.solver.stats.accepted = r.u64()?;
    s.solver.stats.rejected = r.u64()?;
    s.solver.stats.rhs_evals = r.u64()?;
    let n = r.u32()? as usize;
    s.values.real = (0..n).map(|_| r.f64()).collect::<Option<_>>()?;
    let n = r.u32()? as usize;
    s.values.integer = (0..n)
        .map(|_| {
            r.take(4)
                .and_then(|b| b.try_into().ok())
                .map(i32::from_le_bytes)
        })
        .collect::<Option<_>>()?;
    let n = r.u32()? as usize;
    s.values.boolean = (0..n)
        .map(|_| match r.take(1)?.first()? {
            0 => Some(false),
            1 => Some(true),
            _ => None,
        })
        .collect::<Option<_>>()?;
    let n = r.u32()? as usize;
    s.x = (0..n).map(|_| r.f64()).collect::<Option<_>>()?;
    let n = r.u32()? as usize;
    s.input_slopes = (0..n).map(|_| r.f64()).collect::<Option<_>>()?;
    Some(())
}

struct Writer<'a> {
    out: &'a mut [u8],
    at: usize,
}

impl Writer<'_> {
    fn bytes(&mut self, b: &[u8]) {
        let end = self.at + b.len();
        if let Some(dst) = self.out.get_mut(self.at..end) {
            dst.copy_from_slice(b);
        }
        self.at = end;
    }
    fn u32(&mut self, v: u32) {
        self.bytes(&v.to_le_bytes());
    }
    fn u64(&mut self, v: u64) {
        self.bytes(&v.to_le_bytes());
    }
    fn f64(&mut self, v: f64) {
        self.bytes(&v.to_le_bytes());
    }
    fn str16(&mut self, s: &str) {
        self.bytes(&(s.len() as u16).to_le_bytes());
        self.bytes(s.as_bytes());
    }
}

struct Reader<'a> {
    b: &'a [u8],
    at: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> Option<&'a [u8]> {
        let s = self.b.get(self.at..self.at.checked_add(n)?)?;
        self.at += n;
        Some(s)
    }
    fn u32(&mut self) -> Option<u32> {
        self.take(4)?.try_into().ok().map(u32::from_le_bytes)
    }
    fn u64(&mut self) -> Option<u64> {
        self.take(8)?.try_into().ok().map(u64::from_le_bytes)
    }
    fn f64(&mut self) -> Option<f64> {
        self.take(8)?.try_into().ok().map(f64::from_le_bytes)
    }
    fn str16(&mut self) -> Option<&'a str> {
        let n = u16::from_le_bytes(self.take(2)?.try_into().ok()?) as usize;
        core::str::from_utf8(self.take(n)?).ok()
    }
}
