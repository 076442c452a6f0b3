//! Test and bench kit for FMUs built on fmi2-export: conformance runs generated from the
//! layer's state table, randomized call sequences, and criterion helpers.

pub mod bench;
pub mod compare;
pub mod conformance;
pub mod dependencies;
pub mod derivatives;
pub mod random;
pub mod standard;

pub use conformance::Spec;
pub mod alloc;
pub mod threads;
pub mod values;

/// The calling crate's own cdylib of model `M` (built next to the test binary), loaded as
/// an unpacked FMU whose modelDescription.xml is generated from `M`'s table, in a fresh
/// directory named after `tag`. The library is named after the modelIdentifier, as FMI
/// requires.
pub fn load<M: fmi2_export::Model>(tag: &str) -> Result<fmi2_host::Fmu, String> {
    let info = fmu_core::described_model::<M>();
    let xml = fmi2_export::xml::model_description(&info)?;
    fmi2_host::load_test_build(info.model_identifier, &xml, tag)
}
