//! For an FMU crate's build.rs: restrict the exported symbols of the cdylib to fmi2*.

/// Call from build.rs: passes the linker version script `fmi2.map` of this crate.
pub fn export_only_fmi2_symbols() {
    let map = concat!(env!("CARGO_MANIFEST_DIR"), "/fmi2.map");
    println!("cargo:rerun-if-changed={map}");
    if std::env::var("CARGO_CFG_TARGET_OS").is_ok_and(|os| os == "linux") {
        println!("cargo:rustc-cdylib-link-arg=-Wl,--version-script={map}");
    }
}

/// The body of an FMU crate's `describe` binary: write `modelDescription.xml` and
/// `documentation/index.html` of model `M` into the directory given as first argument.
/// The packager runs it; it exits with status 1 and a message when the table is invalid.
pub fn describe_main<M: crate::Model>() {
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
pub fn check_committed_description<M: crate::Model>() -> Result<(), String> {
    let info = M::info();
    let xml = crate::xml::model_description(&info)?;
    check_committed(
        &format!("modelDescription/{}.xml", info.model_identifier),
        &xml,
    )
}

fn workspace_root() -> std::path::PathBuf {
    // This crate lives in <root>/crates/fmi2-export.
    let here = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    here.parent()
        .and_then(|p| p.parent())
        .map_or_else(|| here.to_path_buf(), |p| p.to_path_buf())
}
