//! For an FMU crate's build.rs: restrict the exported symbols of the cdylib to fmi2*.

/// The linker version script: export fmi2* and nothing else.
const VERSION_SCRIPT: &str = include_str!("../fmi2.map");

/// Call from build.rs: writes the linker version script `fmi2.map` into OUT_DIR and passes
/// it (Linux). The script's text is embedded rather than its source path, so that no
/// absolute build path ends up in a shipped binary. For Windows, `cargo xtask dist` links
/// through xtask/link-win64.sh, which does the same with the DLL's export list.
pub fn export_only_fmi2_symbols() {
    if !std::env::var("CARGO_CFG_TARGET_OS").is_ok_and(|os| os == "linux") {
        return;
    }
    let Some(out) = std::env::var_os("OUT_DIR").map(std::path::PathBuf::from) else {
        println!("cargo:warning=OUT_DIR is not set: the fmi2* export restriction is skipped");
        return;
    };
    let map = out.join("fmi2.map");
    if let Err(e) = std::fs::write(&map, VERSION_SCRIPT) {
        println!("cargo:warning=cannot write {}: {e}", map.display());
        return;
    }
    println!(
        "cargo:rustc-cdylib-link-arg=-Wl,--version-script={}",
        map.display()
    );
}

/// The body of an FMU crate's `describe` binary: write `modelDescription.xml` and
/// `documentation/index.html` of model `M` into the directory given as first argument.
/// The packager runs it; it exits with status 1 and a message when the table is invalid.
pub fn describe_main<M: fmu_core::Model>() {
    let info = M::info();
    let Some(dir) = std::env::args_os().nth(1).map(std::path::PathBuf::from) else {
        eprintln!("usage: describe <output directory>");
        std::process::exit(2);
    };
    let xml = match crate::xml::model_description(&info) {
        Ok(x) => x,
        Err(e) => {
            eprintln!("{}: invalid model description: {e}", info.model_identifier);
            std::process::exit(1);
        }
    };
    let doc = crate::doc::index_html(&info);
    let written = std::fs::create_dir_all(dir.join("documentation"))
        .and_then(|_| std::fs::write(dir.join("modelDescription.xml"), xml))
        .and_then(|_| std::fs::write(dir.join("documentation").join("index.html"), doc));
    if let Err(e) = written {
        eprintln!(
            "{}: cannot write into {}: {e}",
            info.model_identifier,
            dir.display()
        );
        std::process::exit(1);
    }
}

/// For a drift test: `committed` (a path relative to the workspace root) must hold exactly
/// `generated`. With `UPDATE_GENERATED=1` in the environment the committed copy is
/// rewritten instead (then review and commit it).
pub fn check_committed(committed: &str, generated: &str) -> Result<(), String> {
    let root = workspace_root();
    let path = root.join(committed);
    if std::env::var_os("UPDATE_GENERATED").is_some() {
        return std::fs::write(&path, generated).map_err(|e| format!("{}: {e}", path.display()));
    }
    let on_disk = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    if on_disk == generated {
        Ok(())
    } else {
        let line = on_disk
            .lines()
            .zip(generated.lines())
            .position(|(a, b)| a != b)
            .map_or(0, |i| i + 1);
        Err(format!(
            "{committed} is stale (first difference near line {line}): regenerate it with \
             `UPDATE_GENERATED=1 cargo test --workspace generated` and commit the result"
        ))
    }
}

/// The model description of `M`, checked against its committed copy
/// `modelDescription/<modelIdentifier>.xml`.
pub fn check_committed_description<M: fmu_core::Model>() -> Result<(), String> {
    let info = M::info();
    let xml = crate::xml::model_description(&info)?;
    check_committed(
        &format!("modelDescription/{}.xml", info.model_identifier),
        &xml,
    )
}

/// The workspace root of the crate under test: the nearest ancestor of its manifest
/// directory (CARGO_MANIFEST_DIR, set by cargo when it runs tests) that holds Cargo.lock.
/// Read at run time, so that no build path is compiled into the library.
fn workspace_root() -> std::path::PathBuf {
    let here = std::env::var_os("CARGO_MANIFEST_DIR")
        .map(std::path::PathBuf::from)
        .unwrap_or_default();
    here.ancestors()
        .find(|d| d.join("Cargo.lock").is_file())
        .map_or_else(|| here.clone(), std::path::Path::to_path_buf)
}
