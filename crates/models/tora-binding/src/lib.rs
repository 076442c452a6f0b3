//! What the FMUs of the paper's models declare and build alike. Each FMU crate declares
//! its interface (inputs, outputs, units) around these pieces, in its own order:
//! [`ctrl`] for the two controller FMUs, [`exo`] for the disturbance exosystem of the two
//! plant FMUs.

pub mod ctrl;
pub mod exo;

pub use fmu_core;
