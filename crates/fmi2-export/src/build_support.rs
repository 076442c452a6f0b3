//! For an FMU crate's build.rs: restrict the exported symbols of the cdylib to fmi2*.

/// Call from build.rs: passes the linker version script `fmi2.map` of this crate.
pub fn export_only_fmi2_symbols() {
    let map = concat!(env!("CARGO_MANIFEST_DIR"), "/fmi2.map");
    println!("cargo:rerun-if-changed={map}");
    if std::env::var("CARGO_CFG_TARGET_OS").is_ok_and(|os| os == "linux") {
        println!("cargo:rustc-cdylib-link-arg=-Wl,--version-script={map}");
    }
}
