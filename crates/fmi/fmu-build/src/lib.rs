//! What every model crate's build shares, whatever the FMI version. A model crate names
//! the two files here from its Cargo.toml instead of carrying copies: `model-build.rs`
//! (its build script) and `describe.rs` (its describe tool, run by the packager). Also the
//! drift check of committed generated files.

use std::path::{Path, PathBuf};

/// The linker version script: export fmi2* and fmi3* and nothing else.
const VERSION_SCRIPT: &str = include_str!("../fmi-exports.map");

/// The body of a model crate's build script: the export restriction, and
/// `OUT_DIR/bound_model.rs` naming the model type for the describe tool.
pub fn model_crate_build() {
    export_only_fmi_symbols();
    println!("cargo:rerun-if-changed=Cargo.toml");
    let (Some(dir), Some(out)) = (
        std::env::var_os("CARGO_MANIFEST_DIR").map(PathBuf::from),
        std::env::var_os("OUT_DIR").map(PathBuf::from),
    ) else {
        println!("cargo:warning=CARGO_MANIFEST_DIR or OUT_DIR is not set");
        return;
    };
    let alias = match bound_model(&dir.join("Cargo.toml")) {
        Ok(path) => format!("pub type Model = {path};\n"),
        // The describe tool then fails to compile with this message.
        Err(e) => format!("compile_error!({e:?});\n"),
    };
    if let Err(e) = std::fs::write(out.join("bound_model.rs"), alias) {
        println!("cargo:warning=cannot write {}: {e}", out.display());
    }
}

/// `::<lib name>::<model type>` of the model crate whose manifest is `manifest`: the lib
/// name (the model identifier) from `[lib] name` or the package name, the type from
/// `[package.metadata.fmu] model`.
pub fn bound_model(manifest: &Path) -> Result<String, String> {
    let text =
        std::fs::read_to_string(manifest).map_err(|e| format!("{}: {e}", manifest.display()))?;
    let doc: toml::Table = text
        .parse()
        .map_err(|e| format!("{}: {e}", manifest.display()))?;
    let package = doc.get("package").and_then(|p| p.as_table());
    let name = (doc.get("lib").and_then(|l| l.get("name")))
        .or_else(|| package.and_then(|p| p.get("name")))
        .and_then(|n| n.as_str())
        .map(|n| n.replace('-', "_"))
        .ok_or_else(|| format!("{}: no package name", manifest.display()))?;
    let model = (package.and_then(|p| p.get("metadata")))
        .and_then(|m| m.get("fmu"))
        .and_then(|f| f.get("model"))
        .and_then(|m| m.as_str())
        .ok_or_else(|| {
            format!(
                "{}: [package.metadata.fmu] needs model = \"<the type that implements \
                 fmu_core::Model>\"",
                manifest.display()
            )
        })?;
    Ok(format!("::{name}::{model}"))
}

/// Restrict the exported symbols of the cdylib to fmi2* and fmi3* (Linux: a linker
/// version script, written into OUT_DIR, so that no absolute build path ends up in a
/// shipped binary). For Windows, `cargo xtask dist` links through crates/tools/xtask/link-win64.sh,
/// which does the same with the DLL's export list.
pub fn export_only_fmi_symbols() {
    if !std::env::var("CARGO_CFG_TARGET_OS").is_ok_and(|os| os == "linux") {
        return;
    }
    let Some(out) = std::env::var_os("OUT_DIR").map(PathBuf::from) else {
        println!("cargo:warning=OUT_DIR is not set: the export restriction is skipped");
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

/// A writer of one FMI version's description files into a directory.
pub type DescribeFn = fn(&Path) -> Result<(), String>;

/// The body of the describe tool: `describe <dir> [flag]` runs the writer `writers` names
/// for `flag` ("" when there is none); exits with status 1 and the message when the table
/// is invalid, 2 on a usage error.
pub fn describe_main(writers: &[(&str, DescribeFn)]) {
    let mut args = std::env::args_os().skip(1);
    let Some(dir) = args.next().map(PathBuf::from) else {
        let flags: Vec<&str> = writers
            .iter()
            .map(|(f, _)| *f)
            .filter(|f| !f.is_empty())
            .collect();
        eprintln!("usage: describe <output directory> [{}]", flags.join("|"));
        std::process::exit(2);
    };
    let flag = args.next();
    let wanted = flag.as_ref().map_or(Some(""), |f| f.to_str());
    let result = match writers.iter().find(|(f, _)| Some(*f) == wanted) {
        Some((_, write)) => write(&dir),
        None => Err(format!("unknown option {flag:?}")),
    };
    if let Err(e) = result {
        eprintln!("{e}");
        std::process::exit(1);
    }
}

/// For a drift test: `committed` (a path relative to the workspace root) must hold exactly
/// `generated`. With `UPDATE_GENERATED=1` in the environment a stale copy is rewritten
/// (then review and commit it), and the test still fails: a run with the variable set
/// passes only where nothing was stale.
pub fn check_committed(committed: &str, generated: &str) -> Result<(), String> {
    let path = workspace_root().join(committed);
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

/// The workspace root of the crate under test: the nearest ancestor of its manifest
/// directory (CARGO_MANIFEST_DIR, set by cargo when it runs tests) that holds Cargo.lock.
/// Read at run time, so that no build path is compiled into a library.
fn workspace_root() -> PathBuf {
    let here = std::env::var_os("CARGO_MANIFEST_DIR")
        .map(PathBuf::from)
        .unwrap_or_default();
    here.ancestors()
        .find(|d| d.join("Cargo.lock").is_file())
        .map_or_else(|| here.clone(), Path::to_path_buf)
}

#[cfg(test)]
mod tests {
    use super::bound_model;

    fn manifest(text: &str) -> std::path::PathBuf {
        let dir = std::env::temp_dir().join(format!("fmu-build-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join(format!("{}.toml", text.len()));
        std::fs::write(&path, text).unwrap();
        path
    }

    #[test]
    fn the_bound_model_is_the_lib_name_and_the_metadata_type() {
        let m = manifest(
            "[package]\nname = \"tora-plant-fmu\"\n[package.metadata.fmu]\nmodel = \"PlantFmu\"\n\
             [lib]\nname = \"tora_plant\"\n",
        );
        assert_eq!(bound_model(&m).unwrap(), "::tora_plant::PlantFmu");
        let m = manifest("[package]\nname = \"my-model\"\n[package.metadata.fmu]\nmodel = \"M\"\n");
        assert_eq!(bound_model(&m).unwrap(), "::my_model::M");
    }

    #[test]
    fn a_crate_without_the_model_type_is_told_what_to_write() {
        let m = manifest("[package]\nname = \"x\"\n[package.metadata.fmu]\ndescribe = \"d\"\n");
        let e = bound_model(&m).unwrap_err();
        assert!(e.contains("[package.metadata.fmu] needs model = "), "{e}");
    }
}
