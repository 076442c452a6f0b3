//! The FMI 3.0 instance: the core's instance behind a C handle, with the guard of the
//! FMI 3.0 call table, the array view of the variables (FMI 3.0 value references to the
//! core's scalars) and what FMI 3.0 adds to the calls (value counts, Event Mode in
//! Co-Simulation, the flags of fmi3DoStep and fmi3UpdateDiscreteStates).

use crate::state_machine::{self, Call};
use crate::vars::{Ty, View};
use fmu_core::Exported;
use fmu_core::{Causality, Dialect, FmuType, Logger, Refusal, State, Status};

mod cosim;

/// FMI 3.0's names for what the core's messages refer to.
pub static DIALECT: Dialect = Dialect {
    standard: "FMI 3.0",
    last_successful_time: "lastSuccessfulTime",
    exit_initialization: "fmi3ExitInitializationMode",
    directional_flag: "providesDirectionalDerivatives",
    discard_restores: true,
};

/// The importer's intermediateUpdate callback and its environment (FMI 3.0 section 4.2.2).
#[derive(Clone, Copy)]
pub struct Callback {
    pub update: crate::sys::fmi3IntermediateUpdateCallback,
    pub env: crate::sys::fmi3InstanceEnvironment,
    /// The importer named inputs among requiredIntermediateVariables: it will set them.
    pub sets_inputs: bool,
}

/// An FMI 3.0 instance (behind a [`crate::handle::Handle`]).
pub struct Instance {
    core: fmu_core::Instance,
    callback: Option<Callback>,
    view: View,
    /// The importer handles events (fmi3InstantiateCoSimulation's eventModeUsed).
    event_mode_used: bool,
    /// Terminated by an fmi3Error (not by fmi3Terminate), until fmi3Reset: the refusals
    /// that follow say so.
    errored: bool,
    /// Work arrays of the array view (no allocation once grown).
    flat: Vec<u32>,
    flat2: Vec<u32>,
    time_at: Vec<usize>,
    buf: Vec<f64>,
    orders: Vec<i32>,
}

fmu_core::shell_instance!(Instance);

/// What a value reference list names for a call: every element of every variable.
enum Role {
    Value(Ty),
    Known,
    Unknown,
}

impl Instance {
    /// fmi3Instantiate*: check the instantiation token (FMI 3.0 section 2.3.1) and set up
    /// an instance.
    pub fn new(
        bound: &'static dyn Exported,
        fmu_type: FmuType,
        token: &str,
        log: Logger,
        event_mode_used: bool,
        callback: Option<Callback>,
    ) -> Result<Instance, Refusal> {
        let own = match bound.checked_id(token, "instantiationToken", "FMI 3.0 section 2.3.1") {
            Ok(id) => id,
            Err(msg) => return Err(Box::new((log, msg))),
        };
        let factory = bound.factory();
        let view = match View::new(&factory.info()) {
            Ok(v) => v,
            Err(e) => return Err(Box::new((log, e))),
        };
        let mut core = fmu_core::Instance::new(factory, fmu_type, own, &DIALECT, log);
        core.use_event_mode(event_mode_used && fmu_type == FmuType::CoSimulation);
        Ok(Instance {
            core,
            callback,
            view,
            event_mode_used,
            errored: false,
            flat: Vec::new(),
            flat2: Vec::new(),
            time_at: Vec::new(),
            buf: Vec::new(),
            orders: Vec::new(),
        })
    }

    /// The FMI 3.0 variables.
    pub fn view(&self) -> &View {
        &self.view
    }

    // ---- the array view ---------------------------------------------------------------

    /// Fill `flat` (or `flat2` with `second`) with the core's value references of every
    /// element of `vrs`, checking each against `role`; the number of values.
    fn flatten(&mut self, vrs: &[u32], role: Role, second: bool) -> Result<usize, Status> {
        let me = self.is_model_exchange();
        // In Initialization Mode the knowns are the inputs and the exact parameters (the
        // core checks which, and says so), as in FMI 2.0.
        let init = self.state() == State::InitializationMode;
        let info = self.core.model_info();
        let mut out = core::mem::take(if second {
            &mut self.flat2
        } else {
            &mut self.flat
        });
        out.clear();
        self.time_at.clear();
        let mut n = 0;
        let mut bad = None;
        for vr in vrs {
            let Some(var) = self.view.get(*vr) else {
                bad = Some(format!("unknown value reference {vr}"));
                break;
            };
            let first = var.elements.first().and_then(|e| info.variables.get(*e));
            let ok = match (&role, first) {
                (Role::Value(ty), _) => *ty == var.ty,
                (Role::Known, Some(v)) => {
                    v.causality == Causality::Input
                        || (init && v.causality == Causality::Parameter)
                        || (me
                            && v.derivative_of().is_none()
                            && info.states().iter().any(|(s, _)| var.elements.contains(s)))
                }
                (Role::Unknown, Some(v)) => {
                    v.causality == Causality::Output || v.derivative_of().is_some()
                }
                (_, None) => false,
            };
            if !ok {
                bad = Some(match role {
                    Role::Value(ty) => format!(
                        "value reference {vr} is {} of type {}, not {}",
                        var.name,
                        var.ty.name(),
                        ty.name()
                    ),
                    Role::Known => format!(
                        "known {vr} ({}) is not an input{}",
                        var.name,
                        if init {
                            " or a parameter (Initialization Mode)"
                        } else if me {
                            " or a continuous state"
                        } else {
                            ""
                        }
                    ),
                    Role::Unknown => format!(
                        "unknown {vr} ({}) is not an output or a state derivative",
                        var.name
                    ),
                });
                break;
            }
            if var.vr == 0 {
                self.time_at.push(n);
                n += 1;
            } else {
                out.extend_from_slice(&var.core_vrs);
                n += var.core_vrs.len();
            }
        }
        *(if second {
            &mut self.flat2
        } else {
            &mut self.flat
        }) = out;
        match bad {
            Some(msg) => Err(self.report(Status::Error, &msg)),
            None => Ok(n),
        }
    }

    fn count(&mut self, what: &str, given: usize, needed: usize) -> Result<(), Status> {
        if given == needed {
            Ok(())
        } else {
            let msg = format!(
                "{what} = {given}, but the value references name {needed} values (FMI 3.0 section 2.2.6: arrays count each element)"
            );
            Err(self.report(Status::Error, &msg))
        }
    }

    pub fn get_float64(&mut self, vrs: &[u32], out: &mut [f64]) -> Status {
        let n = match self.flatten(vrs, Role::Value(Ty::Float64), false) {
            Ok(n) => n,
            Err(s) => return s,
        };
        if let Err(s) = self.count("nValues", out.len(), n) {
            return s;
        }
        let flat = core::mem::take(&mut self.flat);
        let status = if self.time_at.is_empty() {
            self.core.get_real(&flat, out)
        } else {
            // `time` among the references: the other values through a buffer.
            let mut buf = core::mem::take(&mut self.buf);
            buf.clear();
            buf.resize(flat.len(), 0.0);
            let s = self.core.get_real(&flat, &mut buf);
            let t = self.core.time();
            let mut vals = buf.iter();
            for (i, o) in out.iter_mut().enumerate() {
                *o = if self.time_at.contains(&i) {
                    t
                } else {
                    vals.next().copied().unwrap_or(f64::NAN)
                };
            }
            self.buf = buf;
            s
        };
        self.flat = flat;
        status
    }

    pub fn set_float64(&mut self, vrs: &[u32], vals: &[f64]) -> Status {
        let n = match self.flatten(vrs, Role::Value(Ty::Float64), false) {
            Ok(n) => n,
            Err(s) => return s,
        };
        if !self.time_at.is_empty() {
            return self.report(
                Status::Error,
                "time (value reference 0) is the independent variable: it cannot be set",
            );
        }
        if let Err(s) = self.count("nValues", vals.len(), n) {
            return s;
        }
        let flat = core::mem::take(&mut self.flat);
        let s = self.core.set_real(&flat, vals);
        self.flat = flat;
        s
    }

    pub fn get_int32(&mut self, vrs: &[u32], out: &mut [i32]) -> Status {
        self.with_flat(vrs, Ty::Int32, out.len(), |c, f| c.get_integer(f, out))
    }

    pub fn set_int32(&mut self, vrs: &[u32], vals: &[i32]) -> Status {
        self.with_flat(vrs, Ty::Int32, vals.len(), |c, f| c.set_integer(f, vals))
    }

    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [bool]) -> Status {
        self.with_flat(vrs, Ty::Boolean, out.len(), |c, f| c.get_boolean(f, out))
    }

    pub fn set_boolean(&mut self, vrs: &[u32], vals: &[bool]) -> Status {
        self.with_flat(vrs, Ty::Boolean, vals.len(), |c, f| c.set_boolean(f, vals))
    }

    fn with_flat(
        &mut self,
        vrs: &[u32],
        ty: Ty,
        n_values: usize,
        f: impl FnOnce(&mut fmu_core::Instance, &[u32]) -> Status,
    ) -> Status {
        let n = match self.flatten(vrs, Role::Value(ty), false) {
            Ok(n) => n,
            Err(s) => return s,
        };
        if let Err(s) = self.count("nValues", n_values, n) {
            return s;
        }
        let flat = core::mem::take(&mut self.flat);
        let s = f(&mut self.core, &flat);
        self.flat = flat;
        s
    }

    /// A get or set of a type this FMU has no variable of: nothing to do for an empty
    /// list, else the first reference is refused with what it is.
    pub fn no_variables_of(&mut self, ty: &str, vrs: &[u32]) -> Status {
        let Some(vr) = vrs.first() else {
            return Status::Ok;
        };
        let msg = match self.view.get(*vr) {
            Some(v) => format!(
                "value reference {vr} is {} of type {}, not {ty}",
                v.name,
                v.ty.name()
            ),
            None => format!("unknown value reference {vr}: this FMU has no variable of type {ty}"),
        };
        self.report(Status::Error, &msg)
    }

    // ---- derivatives --------------------------------------------------------------------

    pub fn directional(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
        adjoint: bool,
    ) -> Status {
        let nu = match self.flatten(unknowns, Role::Unknown, false) {
            Ok(n) => n,
            Err(s) => return s,
        };
        let nk = match self.flatten(knowns, Role::Known, true) {
            Ok(n) => n,
            Err(s) => return s,
        };
        let (ns, no) = if adjoint { (nu, nk) } else { (nk, nu) };
        if let Err(s) = self
            .count("nSeed", seed.len(), ns)
            .and_then(|_| self.count("nSensitivity", out.len(), no))
        {
            return s;
        }
        let (u, k) = (
            core::mem::take(&mut self.flat),
            core::mem::take(&mut self.flat2),
        );
        let s = if adjoint {
            self.core.get_adjoint_derivative(&u, &k, seed, out)
        } else {
            self.core.get_directional_derivative(&u, &k, seed, out)
        };
        (self.flat, self.flat2) = (u, k);
        s
    }

    /// fmi3GetOutputDerivatives: the orders are per value reference, the values per
    /// element.
    pub fn output_derivatives(&mut self, vrs: &[u32], orders: &[i32], out: &mut [f64]) -> Status {
        let n = match self.flatten(vrs, Role::Unknown, false) {
            Ok(n) => n,
            Err(s) => return s,
        };
        if let Err(s) = self.count("nValues", out.len(), n) {
            return s;
        }
        let mut ord = core::mem::take(&mut self.orders);
        ord.clear();
        for (vr, o) in vrs.iter().zip(orders) {
            let len = self.view.get(*vr).map_or(0, |v| v.core_vrs.len());
            ord.extend(core::iter::repeat_n(*o, len));
        }
        let flat = core::mem::take(&mut self.flat);
        let s = self.core.get_real_output_derivatives(&flat, &ord, out);
        (self.flat, self.orders) = (flat, ord);
        s
    }
}

impl fmu_core::boundary::Guard for Instance {
    type Call = Call;

    /// The state-machine guard: is `call` legal now? If not, log which rule it breaks.
    fn enter(&mut self, call: Call) -> Result<(), Status> {
        self.core.enter_call(call.name);
        let me = self.is_model_exchange();
        let state = self.state();
        if state_machine::allowed(call.kind, state, me) {
            return Ok(());
        }
        if state == State::Fatal {
            return Err(Status::Fatal);
        }
        let (section, iface) = if me {
            ("3.2", "Model Exchange")
        } else {
            ("4.2", "Co-Simulation")
        };
        let part_of =
            state_machine::rule_of(call.kind).is_some_and(|r| (if me { r.me } else { r.cs }) != 0);
        let why = if part_of && self.errored && state == State::Terminated {
            "not allowed after an earlier error (the instance is Terminated, FMI 3.0 section \
             2.3.1: fmi3Error leads to Terminated; fmi3Reset or fmi3FreeInstance are what is left)"
                .to_string()
        } else if part_of {
            format!("not allowed in state {state:?} (FMI 3.0 sections 2.3 and {section})")
        } else {
            format!("not part of the {iface} interface this instance was created for")
        };
        Err(self.report(Status::Error, &why))
    }

    /// The end of a call: the state the call table gives for `call` and `status`.
    fn finish(&mut self, call: Call, status: Status) -> Status {
        if let Some(rule) = state_machine::rule_of(call.kind) {
            let next = rule.after(
                self.state(),
                status,
                self.is_model_exchange(),
                self.event_mode_used,
            );
            self.core.set_state(next);
            if status == Status::Error {
                self.errored = true;
            } else if next == State::Instantiated {
                self.errored = false;
            }
        }
        status
    }

    /// An illegal call or a panic: fmi3Error, so Terminated (FMI 3.0 section 2.3.1).
    fn fail(&mut self) {
        if self.state() != State::Fatal {
            self.core.set_state(State::Terminated);
            self.errored = true;
        }
    }

    /// A panic inside the model or the layer, caught at the C boundary.
    fn panicked(&mut self, call: Call, what: &str) -> Status {
        let msg = format!(
            "{}: internal error: {what}; the instance is now terminated",
            call.name
        );
        self.report(Status::Error, &msg)
    }
}
