//! Generates the C header of the exported fmi2* functions (include/fmi2_exports.h) with
//! cbindgen into OUT_DIR, as crates/fmi/fmi2-export/cbindgen.toml specifies, from the export
//! layer's src/exports.rs and every file of src/exports/ (a new capability's file is
//! picked up without an edit here); tests/generated.rs checks the committed copy. Only with
//! the feature "header" (this package's default; see Cargo.toml).

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    #[cfg(feature = "header")]
    header();
}

#[cfg(feature = "header")]
fn header() {
    use std::path::PathBuf;
    let krate = PathBuf::from("crates/fmi/fmi2-export");
    let dir = krate.join("src/exports");
    let mut parts: Vec<PathBuf> = std::fs::read_dir(&dir)
        .map(|d| {
            d.filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|p| p.extension().is_some_and(|x| x == "rs"))
                .collect()
        })
        .unwrap_or_default();
    parts.sort();
    let mut srcs = vec![krate.join("src/exports.rs")];
    srcs.extend(parts);
    for p in srcs.iter().chain([&dir, &krate.join("cbindgen.toml")]) {
        println!("cargo:rerun-if-changed={}", p.display());
    }
    let fail = |what: String| -> ! {
        println!("cargo:warning={what}");
        std::process::exit(1);
    };
    let config = cbindgen::Config::from_file(krate.join("cbindgen.toml"))
        .unwrap_or_else(|e| fail(format!("crates/fmi/fmi2-export/cbindgen.toml: {e}")));
    let out = PathBuf::from(std::env::var_os("OUT_DIR").unwrap_or_default()).join("fmi2_exports.h");
    let mut builder = cbindgen::Builder::new().with_config(config);
    for src in &srcs {
        builder = builder.with_src(src);
    }
    match builder.generate() {
        Ok(b) => {
            b.write_to_file(&out);
        }
        Err(e) => fail(format!("cbindgen could not parse the exports: {e}")),
    }
    println!("cargo:rustc-env=FMI2_EXPORTS_HEADER={}", out.display());
}
