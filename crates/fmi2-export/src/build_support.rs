//! For an FMU crate's build.rs: restrict the exported symbols of the cdylib to fmi2* and fmi3*.

/// The linker version script: export fmi2* and fmi3* and nothing else.
const VERSION_SCRIPT: &str = include_str!("../fmi-exports.map");

/// Call from build.rs: writes the linker version script `fmi-exports.map` into OUT_DIR and passes
/// it (Linux). The script's text is embedded rather than its source path, so that no
/// absolute build path ends up in a shipped binary. For Windows, `cargo xtask dist` links
/// through xtask/link-win64.sh, which does the same with the DLL's export list.
pub fn export_only_fmi_symbols() {
    if !std::env::var("CARGO_CFG_TARGET_OS").is_ok_and(|os| os == "linux") {
        return;
    }
    let Some(out) = std::env::var_os("OUT_DIR").map(std::path::PathBuf::from) else {
        println!(
            "cargo:warning=OUT_DIR is not set: the fmi2* and fmi3* export restriction is skipped"
        );
        return;
    };
    let map = out.join("fmi-exports.map");
    if let Err(e) = std::fs::write(&map, VERSION_SCRIPT) {
        println!("cargo:warning=cannot write {}: {e}", map.display());
        return;
    }
    println!(
        "cargo:rustc-cdylib-link-arg=-Wl,--version-script={}",
        map.display()
    );
}

/// The body of an FMU crate's `describe` binary: `describe <dir>` writes the FMI 2.0
/// `modelDescription.xml` and `documentation/index.html` of model `M` into `dir`;
/// `describe <dir> <flag>` runs the writer `other` names for `flag` instead (another FMI
/// version's shell, for example `("--fmi3", fmi3_export::build_support::describe_into::<M>)`).
/// The packager runs it; it exits with status 1 and a message when the table is invalid.
pub fn describe_main<M: fmu_core::Model>(other: &[(&str, DescribeFn)]) {
    let mut args = std::env::args_os().skip(1);
    let Some(dir) = args.next().map(std::path::PathBuf::from) else {
        eprintln!("usage: describe <output directory> [--fmi3]");
        std::process::exit(2);
    };
    let result = match args.next() {
        None => describe_into::<M>(&dir),
        Some(flag) => match other.iter().find(|(f, _)| flag.to_str() == Some(*f)) {
            Some((_, write)) => write(&dir),
            None => Err(format!("unknown option {flag:?}")),
        },
    };
    if let Err(e) = result {
        eprintln!("{e}");
        std::process::exit(1);
    }
}

/// A writer of one FMI version's description files into a directory.
pub type DescribeFn = fn(&std::path::Path) -> Result<(), String>;

/// Write the FMI 2.0 `modelDescription.xml` and `documentation/index.html` of `M` into `dir`.
pub fn describe_into<M: fmu_core::Model>(dir: &std::path::Path) -> Result<(), String> {
    let info = fmu_core::described_model::<M>();
    let id = info.model_identifier;
    let xml = crate::xml::model_description(&info)
        .map_err(|e| format!("{id}: invalid model description: {e}"))?;
    let doc = crate::doc::index_html(&info);
    std::fs::create_dir_all(dir.join("documentation"))
        .and_then(|_| std::fs::write(dir.join("modelDescription.xml"), xml))
        .and_then(|_| std::fs::write(dir.join("documentation").join("index.html"), doc))
        .map_err(|e| format!("{id}: cannot write into {}: {e}", dir.display()))
}

/// For a drift test: `committed` (a path relative to the workspace root) must hold exactly
/// `generated`. With `UPDATE_GENERATED=1` in the environment a stale copy is rewritten
/// (then review and commit it), and the test still fails: a run with the variable set
/// passes only where nothing was stale.
pub fn check_committed(committed: &str, generated: &str) -> Result<(), String> {
    let root = workspace_root();
    let path = root.join(committed);
    let on_disk = std::fs::read_to_string(&path).ok();
    if on_disk.as_deref() == Some(generated) {
        return Ok(());
    }
    if std::env::var_os("UPDATE_GENERATED").is_some() {
        std::fs::write(&path, generated).map_err(|e| format!("{}: {e}", path.display()))?;
        return Err(format!(
            "{committed} was stale and is rewritten (UPDATE_GENERATED is set): review and \
             commit it; the next run passes"
        ));
    }
    let on_disk = on_disk.ok_or_else(|| format!("{}: cannot read it", path.display()))?;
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

/// The model description of `M`, checked against its committed copy
/// `modelDescription/<modelIdentifier>.xml`.
pub fn check_committed_description<M: fmu_core::Model>() -> Result<(), String> {
    let info = fmu_core::described_model::<M>();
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
