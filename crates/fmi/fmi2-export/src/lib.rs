//! The FMI 2.0 shell over the version-independent core (`fmu-core`): a model declared once
//! as plain Rust (a variable table and a few functions, see [`Model`]) becomes a
//! Co-Simulation and Model Exchange FMU.
//!
//! The shell owns what is FMI 2.0's: the call table ([`state_machine`]), the C ABI
//! ([`exports`], behind the `exports` feature), the importer's logger callback
//! ([`logging`]), modelDescription.xml ([`xml`]) with a GUID that hashes its content, the
//! documentation and the platform folders. The instance itself (values, set rules,
//! stepping, FMU state, derivatives) is the core's. It knows nothing of any model.
#![deny(clippy::indexing_slicing)]

pub mod build_support;
pub mod doc;
#[cfg(feature = "exports")]
pub mod exports;
pub mod instance;
pub mod logging;
pub mod model;
pub mod state_machine;
pub mod xml;

pub use fmi_sys::fmi2 as sys;
pub use fmu_core::{Export, Exported};
pub use instance::Instance;
// The core's model-facing API, for the FMU crates and their tests.
pub use fmu_core::{
    About, Causality, Check, DefaultExperiment, Dual64, DynModel, Factory, FmuType, Initial, Model,
    ModelInfo, Need, Point, Scalar, State, StateBlock, Status, Table, Unit, Values, VarKind,
    Variability, Variable, units,
};
pub use fmu_core::{platforms, table, variables};

/// Bind one model type to the exported fmi2* functions of this cdylib. Use once, in the
/// FMU crate's lib.rs, with the `exports` feature of this crate turned on.
#[macro_export]
macro_rules! bind_model {
    ($model:ty) => {
        /// The model this FMU exports; resolved by the fmi2* functions at link time.
        #[unsafe(no_mangle)]
        pub fn bound_model_factory() -> &'static dyn $crate::Exported {
            static BOUND: $crate::Export<$model> = $crate::Export::new($crate::model::checked_guid);
            &BOUND
        }
    };
}
