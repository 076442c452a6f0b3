//! What the tests of this crate share: the FMUs as this workspace's test build has them.

use fmi2_host::Fmu;

/// The cdylib `lib` of the test build with its committed modelDescription.xml, unpacked
/// under `tag`.
#[allow(clippy::unwrap_used)]
pub fn load(lib: &str, tag: &str) -> Fmu {
    let xml = std::fs::read_to_string(format!(
        "{}/../../../modelDescription/{lib}.xml",
        env!("CARGO_MANIFEST_DIR")
    ))
    .unwrap();
    fmi2_host::load_test_build(lib, &xml, tag).unwrap()
}
