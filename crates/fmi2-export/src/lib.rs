//! A generic FMI 2.0 export layer: a model declared once as plain Rust (a variable table
//! and a few functions, see [`Model`]) becomes a Co-Simulation and Model Exchange FMU.
//!
//! The layer owns everything FMI: the state machine ([`state_machine`], one table), the
//! C ABI ([`exports`], behind the `exports` feature), logging ([`logging`]), the values of
//! the variables and the per-variable set rules ([`instance`]), the embedded integrator
//! for Co-Simulation (the `ode` crate), and modelDescription.xml ([`xml`]) with a GUID
//! that hashes its content. It knows nothing of any particular model.
#![deny(clippy::indexing_slicing)]

pub mod build_support;
pub mod doc;
#[cfg(feature = "exports")]
pub mod exports;
pub mod instance;
pub mod logging;
pub mod model;
pub mod platforms;
pub mod state_machine;
pub mod table;
pub mod uri;
pub mod variables;
pub mod xml;

pub use fmi_sys::fmi2 as sys;
pub use instance::{FmuType, Instance, Status};
pub use model::{Bind, Check, DynModel, Factory, Model, Values};
/// The dual number of [`Model::eval_dual`] (forward-mode automatic differentiation).
pub use num_dual::Dual64;
pub use table::{Table, units};
pub use variables::{
    About, Causality, DefaultExperiment, Initial, ModelInfo, Unit, VarKind, Variability, Variable,
};

/// Bind one model type to the exported fmi2* functions of this cdylib. Use once, in the
/// FMU crate's lib.rs, with the `exports` feature of this crate turned on.
#[macro_export]
macro_rules! bind_model {
    ($model:ty) => {
        /// The model this FMU exports; resolved by the fmi2* functions at link time.
        #[unsafe(no_mangle)]
        pub fn bound_model_factory() -> &'static dyn $crate::Factory {
            static FACTORY: $crate::Bind<$model> = $crate::Bind::new();
            &FACTORY
        }
    };
}
