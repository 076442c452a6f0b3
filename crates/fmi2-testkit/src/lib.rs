//! Test and bench kit for FMUs built on fmi2-export: conformance runs generated from the
//! layer's state table, randomized call sequences, and criterion helpers.

pub mod bench;
pub mod conformance;
pub mod derivatives;
pub mod random;

pub use conformance::Spec;
pub mod alloc;
pub mod threads;
pub mod values;
