//! The version-independent core of an FMU. A model is declared once as plain Rust (a
//! variable table and a few functions, see [`Model`]); an [`Instance`] of it holds the
//! values, the continuous states, time, the embedded integrator, the FMU state and the
//! exact derivatives, and applies the per-variable set rules. It knows no C ABI, no call
//! table and no XML: an FMI shell (the `fmi2-export` crate for FMI 2.0) adds those, and
//! prefixes the core's messages with the name of the call it is in.
#![deny(clippy::indexing_slicing)]

pub mod boundary;
pub mod doc;
pub mod instance;
pub mod logging;
pub mod model;
pub mod platforms;
pub mod state;
pub mod table;
pub mod variables;

pub use instance::{
    FmuState, FmuType, Instance, Restorable, STATE_FORMAT_VERSION, tagged, tagged_ref,
};
pub use logging::{Category, Logger, Sink};
pub use model::{
    Bind, Check, DynModel, ExactWork, Export, Exported, Factory, Inputs, IoMap, Model, Need, Point,
    Provider, Sample, Scalar, Values, described, described_model,
};
/// The dual number of [`Model::eval_dual`] (forward-mode automatic differentiation).
pub use num_dual::Dual64;
pub use state::{Dialect, Num, State, Status};
pub use table::{BooleanRef, Declared, IntegerRef, RealRef, StateBlock, Table, units};
pub use variables::{
    About, Causality, DefaultExperiment, Initial, ModelInfo, Unit, VarKind, Variability, Variable,
};

/// The error of a shell's instantiation: the logger (to report with) and the reason.
pub type Refusal = Box<(Logger, String)>;

/// A shell's instance is the core's [`Instance`] (its field `core`) behind the shell's
/// handle: `Deref` and `DerefMut` to it, so every call the shell does not handle itself is
/// the core's.
#[macro_export]
macro_rules! shell_instance {
    ($t:ty) => {
        impl ::core::ops::Deref for $t {
            type Target = $crate::Instance;
            fn deref(&self) -> &$crate::Instance {
                &self.core
            }
        }
        impl ::core::ops::DerefMut for $t {
            fn deref_mut(&mut self) -> &mut $crate::Instance {
                &mut self.core
            }
        }
    };
}
