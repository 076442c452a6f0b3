//! The id function of this shell's binding (the core's `Export`): the guid of the model's
//! modelDescription.xml, after checking the table.

use fmu_core::ModelInfo;

/// The guid of a valid table, or why the table is invalid.
pub fn checked_guid(info: &ModelInfo) -> Result<String, String> {
    info.validate()?;
    crate::xml::guid(info)
}
