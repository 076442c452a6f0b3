//! What an FMI 3.0 instance handle points to. The importer's intermediateUpdate callback
//! (FMI 3.0 section 4.2.2) calls back into the FMU while fmi3DoStep runs, so the handle
//! is never borrowed exclusively as a whole: it holds the magic, a busy flag, the
//! Intermediate Update inputs (cells, reachable during a step), and the instance in an
//! `UnsafeCell` that exactly one call at a time borrows mutably. A call that arrives while
//! another runs on the same handle never touches the instance: in Intermediate Update
//! Mode fmi3SetFloat64 of an input goes to the cells, anything else is refused.

use crate::instance::Instance;
use core::cell::{Cell, RefCell, UnsafeCell};
use fmu_core::Status;

/// "fmi3inst": the first word of every handle of this shell, checked on every call.
const MAGIC: u64 = u64::from_be_bytes(*b"fmi3inst");

#[repr(C)]
pub struct Handle {
    magic: Cell<u64>,
    busy: Cell<bool>,
    pub intermediate: Intermediate,
    inst: UnsafeCell<Instance>,
}

/// The inputs the importer sets from its intermediateUpdate callback.
pub struct Intermediate {
    /// In Intermediate Update Mode, with intermediateVariableSetRequested.
    open: Cell<bool>,
    /// Per Real input position: the value the importer set last, or the held one.
    inputs: Box<[Cell<f64>]>,
    /// Per FMI 3.0 value reference: the Real input positions of its elements, if it is an
    /// input.
    positions: Vec<Option<Box<[usize]>>>,
    /// Why the last re-entrant call was refused, to be logged once the step's borrow ends.
    refused: RefCell<Option<String>>,
}

impl Intermediate {
    fn new(inst: &Instance) -> Intermediate {
        let positions = (inst.view().vars.iter())
            .map(|v| {
                let p: Option<Vec<usize>> = (v.vr != 0)
                    .then(|| v.core_vrs.iter().map(|c| inst.input_position(*c)).collect())
                    .flatten();
                p.map(Vec::into_boxed_slice)
            })
            .collect();
        Intermediate {
            open: Cell::new(false),
            inputs: (0..inst.n_real_inputs()).map(|_| Cell::new(0.0)).collect(),
            positions,
            refused: RefCell::new(None),
        }
    }

    /// Before a step: the cells hold the inputs' values now.
    pub fn load(&self, inst: &Instance) {
        for (j, c) in self.inputs.iter().enumerate() {
            c.set(inst.real_input_now(j));
        }
    }

    /// The values for an evaluation: the cells.
    pub fn read(&self, u: &mut [f64]) {
        for (ui, c) in u.iter_mut().zip(self.inputs.iter()) {
            *ui = c.get();
        }
    }

    pub fn set_open(&self, open: bool) {
        self.open.set(open);
    }

    pub fn take_refusal(&self) -> Option<String> {
        self.refused.borrow_mut().take()
    }

    fn refuse(&self, status: Status, msg: String) -> Status {
        *self.refused.borrow_mut() = Some(msg);
        status
    }

    /// fmi3SetFloat64 from the importer's callback during fmi3DoStep.
    pub fn set(&self, vrs: &[u32], vals: &[f64]) -> Status {
        if !self.open.get() {
            return self.refuse(
                Status::Error,
                "fmi3SetFloat64 called while another call on this instance runs, outside \
                 Intermediate Update Mode"
                    .into(),
            );
        }
        let mut n = 0;
        for vr in vrs {
            match self.positions.get(*vr as usize) {
                Some(Some(p)) => n += p.len(),
                _ => {
                    let msg = format!(
                        "fmi3SetFloat64 in Intermediate Update Mode: value reference {vr} is not \
                         an input with intermediateUpdate=\"true\""
                    );
                    return self.refuse(Status::Error, msg);
                }
            }
        }
        if n != vals.len() {
            let msg = format!(
                "fmi3SetFloat64 in Intermediate Update Mode: nValues = {}, but the value \
                 references name {n} values",
                vals.len()
            );
            return self.refuse(Status::Error, msg);
        }
        if let Some(v) = vals.iter().find(|v| !v.is_finite()) {
            let msg = format!(
                "fmi3SetFloat64 in Intermediate Update Mode: {v} refused, inputs must be finite"
            );
            return self.refuse(Status::Discard, msg);
        }
        let mut it = vals.iter();
        for vr in vrs {
            if let Some(Some(p)) = self.positions.get(*vr as usize) {
                for j in p.iter() {
                    if let (Some(c), Some(v)) = (self.inputs.get(*j), it.next()) {
                        c.set(*v);
                    }
                }
            }
        }
        Status::Ok
    }

    /// Any other call while one runs on this instance.
    pub fn refuse_reentrant(&self, call: &str) -> Status {
        let msg = format!(
            "{call} called while another call on this instance runs (from one of the importer's \
             callbacks): in Intermediate Update Mode only fmi3SetFloat64 of the inputs is allowed \
             (FMI 3.0 section 4.2.2)"
        );
        self.refuse(Status::Error, msg)
    }
}

/// The exclusive use of a handle's instance by one call; ends when dropped.
pub struct Busy<'a> {
    h: &'a Handle,
}

impl Busy<'_> {
    /// The instance (one per call: the guard hands it out once).
    pub fn instance(&mut self) -> &mut Instance {
        // SAFETY: `busy` is set while this guard lives, so no other Busy exists for this
        // handle and nothing else borrows the instance.
        unsafe { &mut *self.h.inst.get() }
    }
}

impl Drop for Busy<'_> {
    fn drop(&mut self) {
        self.h.busy.set(false);
    }
}

impl Handle {
    pub fn new(inst: Instance) -> Box<Handle> {
        let intermediate = Intermediate::new(&inst);
        Box::new(Handle {
            magic: Cell::new(MAGIC),
            busy: Cell::new(false),
            intermediate,
            inst: UnsafeCell::new(inst),
        })
    }

    /// The handle behind a C pointer, if it is one of ours.
    ///
    /// # Safety
    /// `c` must be NULL or a pointer returned by fmi3Instantiate* of this library and not
    /// yet freed (the magic number catches most other pointers).
    pub unsafe fn from_ptr<'a>(c: *mut core::ffi::c_void) -> Option<&'a Handle> {
        // SAFETY: per the contract above; Handle is repr(C) with the magic first.
        unsafe { fmu_core::tagged_ref(c, MAGIC) }
    }

    /// The instance for one call, unless a call on this handle already runs.
    pub fn enter(&self) -> Option<Busy<'_>> {
        if self.busy.replace(true) {
            return None;
        }
        Some(Busy { h: self })
    }

    pub fn is_busy(&self) -> bool {
        self.busy.get()
    }

    /// Mark the handle as freed, so a later call with the stale pointer is refused.
    pub fn invalidate(&self) {
        self.magic.set(0);
    }
}
