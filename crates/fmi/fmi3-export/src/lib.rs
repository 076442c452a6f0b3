//! The FMI 3.0 shell over the version-independent core (`fmu-core`): a model declared once
//! as plain Rust (see `fmu_core::Model`) becomes an FMI 3.0 FMU with Co-Simulation (with
//! Event Mode, in which the importer may use direct feedthrough) and Model Exchange.
//!
//! The shell owns what is FMI 3.0's: the call table ([`state_machine`]), the C ABI
//! ([`exports`], behind the `exports` feature), the importer's log callback
//! ([`logging`]), the array view of the variables ([`vars`]), modelDescription.xml
//! ([`xml`]) with an instantiation token that hashes its content. The instance itself is
//! the core's. It knows nothing of any model and shares no code path with `fmi2-export`
//! but the core.
#![deny(clippy::indexing_slicing)]

pub mod build_support;
pub mod doc;
#[cfg(feature = "exports")]
pub mod exports;
pub mod handle;
pub mod instance;
pub mod logging;
pub mod model;
pub mod state_machine;
pub mod vars;
pub mod xml;

pub use fmi_sys::fmi3 as sys;
pub use fmu_core::{Export, Exported};
pub use instance::Instance;

/// Bind one model type to the exported fmi3* functions of this cdylib. Use once, in the
/// FMU crate's lib.rs, with the `exports` feature of this crate turned on.
#[macro_export]
macro_rules! bind_model {
    ($model:ty) => {
        /// The model this FMU exports through FMI 3.0; resolved by the fmi3* functions.
        #[unsafe(no_mangle)]
        pub fn bound_fmi3_model() -> &'static dyn $crate::Exported {
            static BOUND: $crate::Export<$model> =
                $crate::Export::new($crate::model::checked_token);
            &BOUND
        }
    };
}
