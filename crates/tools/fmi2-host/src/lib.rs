//! A minimal FMI 2.0 importer: unpack an FMU, read what it needs of modelDescription.xml,
//! check the GUID, dlopen the binary and call it the way C importers do, with a logger
//! that records every message per instance.
#![allow(clippy::missing_safety_doc)]

use fmi_sys::fmi2 as sys;
use std::ffi::{CStr, CString, c_char, c_void};
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// The value references of one FMI 2.0 type, as an importer passes them: raw numbers (what
/// the XML gives) or the typed references a model's table handed out (a test of that
/// model), so that a Real reference cannot reach the Integer or Boolean functions.
pub trait Vrs<T> {
    fn numbers(&self) -> &[u32];
}

/// The types of [`Vrs`].
pub enum Real {}
pub enum Integer {}
pub enum Boolean {}

/// One element of a [`Vrs`] of type `T`.
pub trait VrOf<T>: Sized {
    fn numbers(refs: &[Self]) -> &[u32];
}

impl<T> VrOf<T> for u32 {
    fn numbers(refs: &[u32]) -> &[u32] {
        refs
    }
}

// A table's typed reference is an element of its own type's arrays only.
macro_rules! typed_vr {
    ($($ty:ident => $r:ident),*) => {$(
        impl VrOf<$ty> for fmu_core::$r {
            fn numbers(refs: &[Self]) -> &[u32] {
                fmu_core::$r::numbers(refs)
            }
        }
    )*};
}
typed_vr!(Real => RealRef, Integer => IntegerRef, Boolean => BooleanRef);

impl<T, E: VrOf<T>> Vrs<T> for [E] {
    fn numbers(&self) -> &[u32] {
        E::numbers(self)
    }
}

impl<T, E: VrOf<T>, const N: usize> Vrs<T> for [E; N] {
    fn numbers(&self) -> &[u32] {
        E::numbers(self)
    }
}

impl<T, E: VrOf<T>> Vrs<T> for Vec<E> {
    fn numbers(&self) -> &[u32] {
        E::numbers(self)
    }
}

pub use sys::Fmi2Binding;

pub mod system;

/// One message the FMU logged.
#[derive(Debug, Clone, PartialEq)]
pub struct Message {
    pub status: u32,
    pub category: String,
    pub text: String,
}

/// Where an instance's messages go; its address is the componentEnvironment.
#[derive(Debug, Default)]
pub struct LogSink {
    pub messages: Mutex<Vec<Message>>,
    /// Echo messages to stderr.
    pub echo: bool,
    /// Keep the format string as the message, unformatted.
    pub raw: bool,
}

impl LogSink {
    pub fn take(&self) -> Vec<Message> {
        self.messages
            .lock()
            .map(|mut m| std::mem::take(&mut *m))
            .unwrap_or_default()
    }
    pub fn len(&self) -> usize {
        self.messages.lock().map(|m| m.len()).unwrap_or(0)
    }
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

unsafe extern "C" {
    fn fmi2_host_logger(
        env: sys::fmi2ComponentEnvironment,
        instance: sys::fmi2String,
        status: sys::fmi2Status,
        category: sys::fmi2String,
        fmt: sys::fmi2String,
        ...
    );
    fn fmi2_host_raw_logger(
        env: sys::fmi2ComponentEnvironment,
        instance: sys::fmi2String,
        status: sys::fmi2Status,
        category: sys::fmi2String,
        fmt: sys::fmi2String,
        ...
    );
}

fn cstr(p: *const c_char) -> String {
    if p.is_null() {
        "(NULL)".into()
    } else {
        // SAFETY: the FMU passes NUL-terminated strings.
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }
}

/// Called by logger.c with the formatted message.
#[unsafe(no_mangle)]
extern "C" fn fmi2_host_log(
    env: *mut c_void,
    instance: *const c_char,
    status: i32,
    cat: *const c_char,
    msg: *const c_char,
) {
    let _ = std::panic::catch_unwind(|| {
        if env.is_null() {
            eprintln!(
                "[{}] logger called with a NULL componentEnvironment: {}",
                cstr(instance),
                cstr(msg)
            );
            return;
        }
        // SAFETY: env is the LogSink we passed at fmi2Instantiate.
        let sink = unsafe { &*(env as *const LogSink) };
        let m = Message {
            status: status as u32,
            category: cstr(cat),
            text: cstr(msg),
        };
        if sink.echo {
            eprintln!(
                "[{}] {} {}: {}",
                cstr(instance),
                m.status,
                m.category,
                m.text
            );
        }
        if let Ok(mut v) = sink.messages.lock() {
            v.push(m);
        }
    });
}

/// The callback struct for an instance whose messages go to `sink`.
pub fn callbacks(sink: &LogSink) -> sys::fmi2CallbackFunctions {
    sys::fmi2CallbackFunctions {
        logger: Some(if sink.raw {
            fmi2_host_raw_logger
        } else {
            fmi2_host_logger
        }),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: sink as *const LogSink as *mut c_void,
    }
}

/// One ScalarVariable as the importer reads it: the exporter's own schema type.
pub use fmi2_schema::{Causality, ScalarVariable};

/// What the importer reads from modelDescription.xml (through `fmi2-schema`, the types
/// the exporter writes with).
#[derive(Debug, Clone)]
pub struct Description {
    pub guid: String,
    pub model_name: String,
    pub cs_identifier: Option<String>,
    pub me_identifier: Option<String>,
    pub variables: Vec<ScalarVariable>,
    /// The continuous states as (state value reference, derivative value reference), in
    /// the order of the state vector (the derivatives' order in the table).
    pub states: Vec<(u32, u32)>,
}

impl Description {
    pub fn parse(xml: &str) -> Result<Self, String> {
        let doc = fmi2_schema::from_xml(xml)?;
        let variables = doc.model_variables.scalar_variable;
        let mut states = Vec::new();
        for v in &variables {
            if let Some(of) = v.derivative() {
                let state = of
                    .checked_sub(1)
                    .and_then(|i| variables.get(i))
                    .ok_or(format!(
                        "{} is the derivative of variable {of}, which does not exist",
                        v.name
                    ))?;
                states.push((state.value_reference, v.value_reference));
            }
        }
        Ok(Description {
            guid: doc.guid,
            model_name: doc.model_name,
            cs_identifier: doc.co_simulation.map(|c| c.model_identifier),
            me_identifier: doc.model_exchange.map(|m| m.model_identifier),
            states,
            variables,
        })
    }

    /// The value references of the Reals of causality `c`, in table order.
    pub fn reals(&self, c: Causality) -> Vec<u32> {
        self.variables
            .iter()
            .filter(|v| v.real.is_some() && v.causality == c)
            .map(|v| v.value_reference)
            .collect()
    }

    /// The value reference of the variable called `name`.
    pub fn vr(&self, name: &str) -> Option<u32> {
        self.variables
            .iter()
            .find(|v| v.name == name)
            .map(|v| v.value_reference)
    }
}

/// A loaded FMU binary with its description.
pub struct Fmu {
    pub lib: Fmi2Binding,
    pub desc: Description,
    /// The directory the FMU is unpacked in (holds modelDescription.xml and resources/).
    pub dir: PathBuf,
}

/// Interface to instantiate.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    ModelExchange,
    CoSimulation,
}

/// Percent-encode a path into a file:/// URI.
pub fn path_to_uri(p: &Path) -> String {
    let mut s = String::from("file://");
    for b in p.to_string_lossy().as_bytes() {
        if b.is_ascii_alphanumeric() || b"/-_.~".contains(b) {
            s.push(*b as char);
        } else {
            s.push_str(&format!("%{b:02X}"));
        }
    }
    s
}

impl Fmu {
    /// Load an unpacked FMU directory.
    pub fn from_dir(dir: &Path) -> Result<Self, String> {
        let xml = std::fs::read_to_string(dir.join("modelDescription.xml"))
            .map_err(|e| format!("{}: {e}", dir.join("modelDescription.xml").display()))?;
        let desc = Description::parse(&xml)?;
        let id = desc
            .cs_identifier
            .clone()
            .or(desc.me_identifier.clone())
            .ok_or("no modelIdentifier")?;
        let so = dir
            .join("binaries")
            .join("linux64")
            .join(format!("{id}.so"));
        Self::load(&so, desc, dir)
    }

    /// Load a binary with a given description, `dir` standing for the unpacked FMU.
    pub fn load(so: &Path, desc: Description, dir: &Path) -> Result<Self, String> {
        // SAFETY: loading a shared library runs its initialisers; FMUs are trusted here.
        let lib = unsafe { Fmi2Binding::new(so) }
            .map_err(|e| format!("cannot load {}: {e}", so.display()))?;
        Ok(Fmu {
            lib,
            desc,
            dir: dir.to_path_buf(),
        })
    }

    /// Unpack `fmu` (a zip) into `into` and load it.
    pub fn unpack(fmu: &Path, into: &Path) -> Result<Self, String> {
        let f = std::fs::File::open(fmu).map_err(|e| format!("{}: {e}", fmu.display()))?;
        let mut z = zip::ZipArchive::new(f).map_err(|e| format!("{}: {e}", fmu.display()))?;
        z.extract(into)
            .map_err(|e| format!("unpacking {}: {e}", fmu.display()))?;
        std::fs::create_dir_all(into.join("resources")).map_err(|e| e.to_string())?;
        Self::from_dir(into)
    }

    pub fn resource_uri(&self) -> String {
        path_to_uri(&self.dir.join("resources"))
    }

    /// fmi2Instantiate with the description's GUID; messages go to a fresh sink.
    pub fn instantiate(
        &self,
        name: &str,
        kind: Kind,
        logging_on: bool,
    ) -> Result<Instance<'_>, (String, Vec<Message>)> {
        self.instantiate_with(
            name,
            kind,
            &self.desc.guid,
            Some(&self.resource_uri()),
            logging_on,
        )
    }

    /// fmi2Instantiate with explicit GUID and resource location.
    pub fn instantiate_with(
        &self,
        name: &str,
        kind: Kind,
        guid: &str,
        resources: Option<&str>,
        logging_on: bool,
    ) -> Result<Instance<'_>, (String, Vec<Message>)> {
        self.instantiate_logging(name, kind, guid, resources, logging_on, false)
    }

    /// fmi2Instantiate with a logger that keeps the format string as the message, without
    /// formatting it (as importers whose logger prints the raw string do).
    pub fn instantiate_raw_logger(
        &self,
        name: &str,
        kind: Kind,
    ) -> Result<Instance<'_>, (String, Vec<Message>)> {
        let uri = self.resource_uri();
        self.instantiate_logging(name, kind, &self.desc.guid, Some(&uri), false, true)
    }

    fn instantiate_logging(
        &self,
        name: &str,
        kind: Kind,
        guid: &str,
        resources: Option<&str>,
        logging_on: bool,
        raw: bool,
    ) -> Result<Instance<'_>, (String, Vec<Message>)> {
        let sink = Box::new(LogSink {
            echo: std::env::var_os("FMI2_HOST_ECHO").is_some(),
            raw,
            ..Default::default()
        });
        let cb = callbacks(&sink);
        let (n, g) = (
            CString::new(name).unwrap_or_default(),
            CString::new(guid).unwrap_or_default(),
        );
        let loc = resources.map(|r| CString::new(r).unwrap_or_default());
        let ty = match kind {
            Kind::ModelExchange => sys::fmi2Type_fmi2ModelExchange,
            Kind::CoSimulation => sys::fmi2Type_fmi2CoSimulation,
        };
        // SAFETY: valid C strings and callback struct for the duration of the call.
        let c = unsafe {
            self.lib.fmi2Instantiate(
                n.as_ptr(),
                ty,
                g.as_ptr(),
                loc.as_ref().map_or(std::ptr::null(), |l| l.as_ptr()),
                &cb,
                0,
                sys::fmi2Boolean::from(logging_on),
            )
        };
        if c.is_null() {
            let msgs = sink.take();
            return Err((format!("fmi2Instantiate returned NULL: {msgs:?}"), msgs));
        }
        Ok(Instance {
            calls: core::cell::RefCell::new(None),
            fmu: self,
            c,
            log: sink,
        })
    }
}

/// An instance; freed on drop.
pub struct Instance<'a> {
    pub fmu: &'a Fmu,
    pub c: sys::fmi2Component,
    pub log: Box<LogSink>,
    /// The names of the calls made, in order, while recording ([`Instance::record_calls`]).
    calls: core::cell::RefCell<Option<Vec<&'static str>>>,
}

// The standard allows an instance to be used from one thread at a time, any thread.
unsafe impl Send for Instance<'_> {}

pub const OK: u32 = sys::fmi2Status_fmi2OK;
pub const WARNING: u32 = sys::fmi2Status_fmi2Warning;
pub const DISCARD: u32 = sys::fmi2Status_fmi2Discard;
pub const ERROR: u32 = sys::fmi2Status_fmi2Error;
pub const FATAL: u32 = sys::fmi2Status_fmi2Fatal;

impl Instance<'_> {
    fn l(&self) -> &Fmi2Binding {
        &self.fmu.lib
    }
    /// From now on, keep the name of every call made through this instance (a master's
    /// call sequence, for the tests that check it against the standard).
    pub fn record_calls(&self) {
        *self.calls.borrow_mut() = Some(Vec::new());
    }
    /// The calls recorded so far.
    pub fn calls(&self) -> Vec<&'static str> {
        self.calls.borrow().clone().unwrap_or_default()
    }
    fn note(&self, call: &'static str) {
        if let Some(c) = self.calls.borrow_mut().as_mut() {
            c.push(call);
        }
    }
    pub fn setup(&self, tol: Option<f64>, start: f64, stop: Option<f64>) -> u32 {
        self.note("fmi2SetupExperiment");
        // SAFETY: valid handle.
        unsafe {
            self.l().fmi2SetupExperiment(
                self.c,
                i32::from(tol.is_some()),
                tol.unwrap_or(0.0),
                start,
                i32::from(stop.is_some()),
                stop.unwrap_or(0.0),
            )
        }
    }
    pub fn enter_init(&self) -> u32 {
        self.note("fmi2EnterInitializationMode");
        // SAFETY: valid handle.
        unsafe { self.l().fmi2EnterInitializationMode(self.c) }
    }
    pub fn exit_init(&self) -> u32 {
        self.note("fmi2ExitInitializationMode");
        // SAFETY: valid handle.
        unsafe { self.l().fmi2ExitInitializationMode(self.c) }
    }
    /// setup + enter + exit initialization with the given tolerance, start 0.
    pub fn init(&self, tol: Option<f64>, stop: Option<f64>) -> u32 {
        self.setup(tol, 0.0, stop)
            .max(self.enter_init())
            .max(self.exit_init())
    }
    #[cfg_attr(target_os = "linux", unsafe(link_section = ".text.hot"))]
    pub fn set_real(&self, vr: &(impl Vrs<Real> + ?Sized), v: &[f64]) -> u32 {
        let vr = vr.numbers();
        self.note("fmi2SetReal");
        assert_eq!(vr.len(), v.len());
        // SAFETY: arrays of matching length.
        unsafe {
            self.l()
                .fmi2SetReal(self.c, vr.as_ptr(), vr.len(), v.as_ptr())
        }
    }
    pub fn set_integer(&self, vr: &(impl Vrs<Integer> + ?Sized), v: &[i32]) -> u32 {
        let vr = vr.numbers();
        self.note("fmi2SetInteger");
        assert_eq!(vr.len(), v.len());
        // SAFETY: arrays of matching length.
        unsafe {
            self.l()
                .fmi2SetInteger(self.c, vr.as_ptr(), vr.len(), v.as_ptr())
        }
    }
    pub fn set_boolean(&self, vr: &(impl Vrs<Boolean> + ?Sized), v: &[bool]) -> u32 {
        let vr = vr.numbers();
        self.note("fmi2SetBoolean");
        let b: Vec<i32> = v.iter().map(|&x| i32::from(x)).collect();
        // SAFETY: arrays of matching length.
        unsafe {
            self.l()
                .fmi2SetBoolean(self.c, vr.as_ptr(), vr.len(), b.as_ptr())
        }
    }
    #[cfg_attr(target_os = "linux", unsafe(link_section = ".text.hot"))]
    pub fn get_real(&self, vr: &(impl Vrs<Real> + ?Sized), out: &mut [f64]) -> u32 {
        let vr = vr.numbers();
        self.note("fmi2GetReal");
        assert_eq!(vr.len(), out.len());
        // SAFETY: arrays of matching length.
        unsafe {
            self.l()
                .fmi2GetReal(self.c, vr.as_ptr(), vr.len(), out.as_mut_ptr())
        }
    }
    pub fn get_integer(&self, vr: &(impl Vrs<Integer> + ?Sized), out: &mut [i32]) -> u32 {
        let vr = vr.numbers();
        self.note("fmi2GetInteger");
        assert_eq!(vr.len(), out.len());
        // SAFETY: arrays of matching length.
        unsafe {
            self.l()
                .fmi2GetInteger(self.c, vr.as_ptr(), vr.len(), out.as_mut_ptr())
        }
    }
    /// Booleans as the C ABI passes them (fmi2Boolean: an int, fmi2True = 1).
    pub fn get_boolean(&self, vr: &(impl Vrs<Boolean> + ?Sized), out: &mut [i32]) -> u32 {
        let vr = vr.numbers();
        self.note("fmi2GetBoolean");
        assert_eq!(vr.len(), out.len());
        // SAFETY: arrays of matching length.
        unsafe {
            self.l()
                .fmi2GetBoolean(self.c, vr.as_ptr(), vr.len(), out.as_mut_ptr())
        }
    }
    /// One Real by name (panics in tests if unknown).
    pub fn real(&self, name: &str) -> f64 {
        let vr = self.fmu.desc.vr(name).unwrap_or(u32::MAX);
        let mut v = [f64::NAN];
        let s = self.get_real(&[vr], &mut v);
        if s > WARNING {
            return f64::NAN;
        }
        v[0]
    }
    #[cfg_attr(target_os = "linux", unsafe(link_section = ".text.hot"))]
    pub fn do_step(&self, t: f64, h: f64) -> u32 {
        self.note("fmi2DoStep");
        // SAFETY: valid handle.
        unsafe { self.l().fmi2DoStep(self.c, t, h, 1) }
    }
    pub fn last_successful_time(&self) -> (u32, f64) {
        self.note("fmi2GetRealStatus");
        let mut t = f64::NAN;
        // SAFETY: valid handle and out pointer.
        let s = unsafe {
            self.l()
                .fmi2GetRealStatus(self.c, sys::fmi2StatusKind_fmi2LastSuccessfulTime, &mut t)
        };
        (s, t)
    }
    pub fn terminate(&self) -> u32 {
        self.note("fmi2Terminate");
        // SAFETY: valid handle.
        unsafe { self.l().fmi2Terminate(self.c) }
    }
    pub fn reset(&self) -> u32 {
        self.note("fmi2Reset");
        // SAFETY: valid handle.
        unsafe { self.l().fmi2Reset(self.c) }
    }
    /// fmi2GetRealOutputDerivatives of order 1 (at most 8 outputs at once).
    pub fn get_output_derivatives(&self, vr: &(impl Vrs<Real> + ?Sized), out: &mut [f64]) -> u32 {
        let vr = vr.numbers();
        self.note("fmi2GetRealOutputDerivatives");
        assert!(vr.len() == out.len() && vr.len() <= 8);
        // SAFETY: arrays of matching length.
        unsafe {
            self.l().fmi2GetRealOutputDerivatives(
                self.c,
                vr.as_ptr(),
                vr.len(),
                [1; 8].as_ptr(),
                out.as_mut_ptr(),
            )
        }
    }
    /// fmi2SetRealInputDerivatives of order 1 (at most 8 inputs at once).
    pub fn set_input_derivatives(&self, vr: &(impl Vrs<Real> + ?Sized), v: &[f64]) -> u32 {
        let vr = vr.numbers();
        self.note("fmi2SetRealInputDerivatives");
        assert!(vr.len() == v.len() && vr.len() <= 8);
        // SAFETY: arrays of matching length.
        unsafe {
            self.l().fmi2SetRealInputDerivatives(
                self.c,
                vr.as_ptr(),
                vr.len(),
                [1; 8].as_ptr(),
                v.as_ptr(),
            )
        }
    }
    /// fmi2GetFMUstate into `state` (NULL: a new state object).
    pub fn get_state(&self, state: &mut sys::fmi2FMUstate) -> u32 {
        self.note("fmi2GetFMUstate");
        // SAFETY: valid handle and pointer to the handle variable.
        unsafe { self.l().fmi2GetFMUstate(self.c, state) }
    }
    // The FMU validates state handles (a magic number) before it uses them, as it does
    // instance handles; these wrappers pass them through like the C API does.
    #[allow(clippy::not_unsafe_ptr_arg_deref)]
    pub fn set_state(&self, state: sys::fmi2FMUstate) -> u32 {
        self.note("fmi2SetFMUstate");
        // SAFETY: valid handle; the FMU checks the state handle.
        unsafe { self.l().fmi2SetFMUstate(self.c, state) }
    }
    pub fn free_state(&self, state: &mut sys::fmi2FMUstate) -> u32 {
        self.note("fmi2FreeFMUstate");
        // SAFETY: valid handle and pointer to the handle variable.
        unsafe { self.l().fmi2FreeFMUstate(self.c, state) }
    }
    /// fmi2SerializedFMUstateSize + fmi2SerializeFMUstate.
    #[allow(clippy::not_unsafe_ptr_arg_deref)]
    pub fn serialize_state(&self, state: sys::fmi2FMUstate) -> Result<Vec<u8>, u32> {
        self.note("fmi2SerializedFMUstateSize");
        let mut n = 0usize;
        // SAFETY: valid handle, out pointer and a buffer of the announced size.
        unsafe {
            let s = self.l().fmi2SerializedFMUstateSize(self.c, state, &mut n);
            if s != OK {
                return Err(s);
            }
            let mut buf = vec![0u8; n];
            let s = self
                .l()
                .fmi2SerializeFMUstate(self.c, state, buf.as_mut_ptr().cast(), n);
            if s != OK {
                return Err(s);
            }
            Ok(buf)
        }
    }
    /// fmi2DeSerializeFMUstate into `state` (NULL: a new state object).
    pub fn deserialize_state(&self, bytes: &[u8], state: &mut sys::fmi2FMUstate) -> u32 {
        self.note("fmi2DeSerializeFMUstate");
        // SAFETY: valid handle, a buffer of bytes.len() bytes and the handle variable.
        unsafe {
            self.l()
                .fmi2DeSerializeFMUstate(self.c, bytes.as_ptr().cast(), bytes.len(), state)
        }
    }
}

impl Drop for Instance<'_> {
    fn drop(&mut self) {
        // SAFETY: the handle came from fmi2Instantiate and is freed once.
        unsafe { self.fmu.lib.fmi2FreeInstance(self.c) }
    }
}

/// For `cargo test` of an FMU crate: load the crate's own cdylib (built next to the test
/// binary, in target/<profile>/deps) as an unpacked FMU whose modelDescription.xml is
/// `xml`, in a fresh temporary directory named after `tag`.
pub fn load_test_build(lib_name: &str, xml: &str, tag: &str) -> Result<Fmu, String> {
    let exe = std::env::current_exe().map_err(|e| e.to_string())?;
    let so = exe
        .parent()
        .ok_or("no parent of the test binary")?
        .join(format!("lib{lib_name}.so"));
    // One directory per call: tests of one binary run in parallel and may share a tag.
    static CALLS: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);
    let n = CALLS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let dir = std::env::temp_dir().join(format!(
        "fmi2-host-{lib_name}-{}-{tag}-{n}",
        std::process::id()
    ));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(dir.join("resources")).map_err(|e| e.to_string())?;
    std::fs::write(dir.join("modelDescription.xml"), xml).map_err(|e| e.to_string())?;
    Fmu::load(&so, Description::parse(xml)?, &dir)
}
