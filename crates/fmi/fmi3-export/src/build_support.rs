//! For the shared describe tool (crates/fmi/fmu-build/describe.rs): the FMI 3.0 modelDescription.xml
//! and documentation.

/// Write the FMI 3.0 `modelDescription.xml` and `documentation/index.html` of model `M`
/// into `dir`.
pub fn describe_into<M: fmu_core::Model>(dir: &std::path::Path) -> Result<(), String> {
    let info = fmu_core::described_model::<M>();
    let id = info.model_identifier;
    let xml = crate::xml::model_description(&info)
        .map_err(|e| format!("{id}: invalid model description: {e}"))?;
    let view = crate::vars::View::new(&info)?;
    let doc = crate::doc::index_html(&info, &view);
    std::fs::create_dir_all(dir.join("documentation"))
        .and_then(|_| std::fs::write(dir.join("modelDescription.xml"), xml))
        .and_then(|_| std::fs::write(dir.join("documentation").join("index.html"), doc))
        .map_err(|e| format!("{id}: cannot write into {}: {e}", dir.display()))
}
