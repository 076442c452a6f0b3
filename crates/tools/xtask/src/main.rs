//! `cargo xtask dist`: build the release cdylibs and write `dist/<id>.fmu` for each FMU
//! (deterministic zips: sorted entries, fixed timestamps, no symlinks), plus an SSP file
//! `dist/<name>.ssp` for each system a crate declares (`[package.metadata.ssp]`).

use std::io::Write;

mod compat;
mod new_model;
mod ssp;
use std::path::{Path, PathBuf};
use std::process::Command;
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

/// An FMU crate of the workspace, as its `[package.metadata.fmu]` declares it.
struct FmuCrate {
    package: String,
    /// The name of the crate's cdylib (its `[lib]` name): FMI names the binary after the
    /// model identifier, so the identifier is read from there, and checked against the
    /// modelDescription.xml the crate writes.
    model_identifier: String,
    describe: String,
    /// The sub-directory of dist/ ("" for dist/ itself).
    dist_dir: String,
}

/// A system of FMUs, as its crate's `[package.metadata.ssp]` declares it: a binary that
/// writes the system's JSON (`fmi2_host::system::System`).
struct SspCrate {
    package: String,
    name: String,
    describe: String,
}

/// The workspace's packages, from cargo metadata.
fn workspace_packages(cargo: &str) -> Result<Vec<serde_json::Value>> {
    let out = Command::new(cargo)
        .current_dir(root())
        .args(["metadata", "--no-deps", "--format-version", "1"])
        .output()
        .map_err(|e| format!("cargo metadata: {e}"))?;
    if !out.status.success() {
        return Err(format!(
            "cargo metadata failed: {}",
            String::from_utf8_lossy(&out.stderr)
        ));
    }
    let meta: serde_json::Value =
        serde_json::from_slice(&out.stdout).map_err(|e| format!("cargo metadata: {e}"))?;
    Ok(meta["packages"].as_array().cloned().unwrap_or_default())
}

/// The string `k` of a metadata table of package `p`.
fn meta_field(p: &serde_json::Value, table: &str, k: &str) -> Result<String> {
    p["metadata"][table][k]
        .as_str()
        .map(str::to_string)
        .ok_or(format!(
            "{}: [package.metadata.{table}] needs a string {k}",
            p["name"]
        ))
}

/// Every system of the workspace's packages: a `[package.metadata.ssp]` table or an array
/// of them (`[[package.metadata.ssp]]`).
fn ssp_crates(packages: &[serde_json::Value]) -> Result<Vec<SspCrate>> {
    let mut out = Vec::new();
    for p in packages.iter().filter(|p| !p["metadata"]["ssp"].is_null()) {
        let meta = &p["metadata"]["ssp"];
        let tables = meta
            .as_array()
            .cloned()
            .unwrap_or_else(|| vec![meta.clone()]);
        for t in tables {
            let field = |k: &str| {
                t[k].as_str().map(str::to_string).ok_or(format!(
                    "{}: [package.metadata.ssp] needs a string {k}",
                    p["name"]
                ))
            };
            out.push(SspCrate {
                package: p["name"].as_str().unwrap_or_default().to_string(),
                name: field("name")?,
                describe: field("describe")?,
            });
        }
    }
    Ok(out)
}

/// Every workspace package with a `[package.metadata.fmu]` table, in the workspace order:
/// adding a model never edits this tool.
fn fmu_crates(packages: &[serde_json::Value]) -> Result<Vec<FmuCrate>> {
    let mut fmus = Vec::new();
    for p in packages {
        let m = &p["metadata"]["fmu"];
        if m.is_null() {
            continue;
        }
        fmus.push(FmuCrate {
            package: p["name"].as_str().unwrap_or_default().to_string(),
            model_identifier: cdylib_name(p)?,
            describe: meta_field(p, "fmu", "describe")?,
            dist_dir: m["dist-dir"].as_str().unwrap_or("").to_string(),
        });
    }
    if fmus.is_empty() {
        return Err("no workspace package declares [package.metadata.fmu]".into());
    }
    Ok(fmus)
}

/// The name of package `p`'s cdylib target.
fn cdylib_name(p: &serde_json::Value) -> Result<String> {
    let targets = p["targets"].as_array().cloned().unwrap_or_default();
    targets
        .iter()
        .find(|t| {
            t["kind"]
                .as_array()
                .is_some_and(|k| k.iter().any(|x| x == "cdylib"))
        })
        .and_then(|t| t["name"].as_str())
        .map(str::to_string)
        .ok_or(format!(
            "{}: [package.metadata.fmu] is set, but the crate has no cdylib target",
            p["name"]
        ))
}

type Result<T> = std::result::Result<T, String>;

/// One FMI version the FMUs ship in: its crate feature (also the prefix of its
/// functions), the describe tool's flag, where its archives go below dist/.
struct Version {
    feature: &'static str,
    fmi_version: &'static str,
    describe_flag: &'static [&'static str],
    dist_dir: &'static str,
    /// How many functions the standard's header declares.
    n_functions: usize,
}

const VERSIONS: [Version; 2] = [
    Version {
        feature: "fmi2",
        fmi_version: "2.0",
        describe_flag: &[],
        dist_dir: "",
        n_functions: 44,
    },
    Version {
        feature: "fmi3",
        fmi_version: "3.0",
        describe_flag: &["--fmi3"],
        dist_dir: "fmi3",
        n_functions: 75,
    },
];

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let r = match (
        args.first().map(String::as_str),
        args.get(1).map(String::as_str),
    ) {
        (Some("dist"), None) => dist(Mode::Full),
        (Some("new-model"), Some(name)) => match (args.get(2).map(String::as_str), args.get(3)) {
            (None, _) => new_model::new_model(&root(), name, None),
            (Some("--dist-dir"), Some(d)) => new_model::new_model(&root(), name, Some(d)),
            _ => Err(USAGE.into()),
        },
        (Some("dist"), Some("--quick")) => match args.get(2).map(String::as_str) {
            None => dist(Mode::Quick { fmi3: false }),
            Some("--fmi3") => dist(Mode::Quick { fmi3: true }),
            Some(_) => Err(USAGE.into()),
        },
        _ => Err(USAGE.into()),
    };
    if let Err(e) = r {
        eprintln!("xtask: {e}");
        std::process::exit(1);
    }
}

const USAGE: &str = "usage: cargo xtask dist [--quick [--fmi3]] | new-model NAME [--dist-dir DIR]
  dist          every FMU for every platform (linux64, aarch64-linux for glibc 2.17, win64) and both FMI
                versions, the SSPs and the compatibility folder
  dist --quick  the FMI 2.0 FMUs for this machine only (linux64, release build) and their
                SSPs: what ./scripts/demo.sh needs, in a fraction of the time
  dist --quick --fmi3
                the same for FMI 3.0 (dist/fmi3/; the Python master builds it on first use)
  new-model NAME [--dist-dir DIR]
                a model crate crates/models/NAME (a first-order lag to start from) that dist
                packages as dist/[DIR/]NAME.fmu and every FMU-wide test checks";

/// What `dist` builds.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Mode {
    Full,
    /// linux64 for this machine, one FMI version.
    Quick {
        fmi3: bool,
    },
}

/// The workspace root: the nearest ancestor of this crate that holds Cargo.lock.
fn root() -> PathBuf {
    let here = Path::new(env!("CARGO_MANIFEST_DIR"));
    here.ancestors()
        .find(|d| d.join("Cargo.lock").is_file())
        .unwrap_or(here)
        .to_path_buf()
}

fn run(cmd: &mut Command) -> Result<()> {
    let st = cmd
        .status()
        .map_err(|e| format!("cannot run {cmd:?}: {e}"))?;
    if st.success() {
        Ok(())
    } else {
        Err(format!("{cmd:?} failed with {st}"))
    }
}

fn target_dir() -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root().join("target"))
}

/// The cargo profile of shipped binaries: release without debug info, stripped
/// (Cargo.toml); `release` keeps debug info for benchmarks and profiling.
const PROFILE: &str = "dist";

/// A tool on PATH (or in the project's venv), or a message that says how to get it.
fn tool(name: &str, how: &str) -> Result<PathBuf> {
    let venv = root().join(".venv").join("bin").join(name);
    if venv.is_file() {
        return Ok(venv);
    }
    let path = std::env::var_os("PATH").unwrap_or_default();
    std::env::split_paths(&path)
        .map(|d| d.join(name))
        .find(|p| p.is_file())
        .ok_or_else(|| format!("{name} is not installed: {how}"))
}

/// PATH with the project's venv first (cargo-zigbuild runs `python3 -m ziglang`).
fn path_with_venv() -> std::ffi::OsString {
    let mut dirs = vec![root().join(".venv").join("bin")];
    if let Some(p) = std::env::var_os("PATH") {
        dirs.extend(std::env::split_paths(&p));
    }
    std::env::join_paths(dirs).unwrap_or_default()
}

/// rustc flags for shipped binaries: no absolute build paths (the workspace and the cargo
/// registry are remapped), as 0x1f-separated CARGO_ENCODED_RUSTFLAGS (paths may hold spaces).
fn remap_flags() -> String {
    let cargo_home = std::env::var_os("CARGO_HOME")
        .map(PathBuf::from)
        .or_else(|| std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".cargo")))
        .unwrap_or_default();
    [
        format!("--remap-path-prefix={}=/cargo", cargo_home.display()),
        format!("--remap-path-prefix={}=/build", root().display()),
    ]
    .join("\u{1f}")
}

/// `cargo zigbuild --target <target>` of the workspace (cargo-zigbuild from the venv),
/// run from target/zigbuild-cwd: cargo-zigbuild hands zig's include flags to bindgen
/// (fmi-sys), and zig writes them relative to the working directory when its lib dir (in
/// .venv) lies below it, while the build script runs elsewhere. From a directory that does
/// not contain the venv they are absolute.
fn zigbuild_command(root: &Path, target: &str) -> Result<Command> {
    let zb = tool(
        "cargo-zigbuild",
        "pip install cargo-zigbuild ziglang (pinned in python/requirements.txt; \
         scripts/bootstrap.sh installs them into .venv)",
    )?;
    let cwd = target_dir().join("zigbuild-cwd");
    std::fs::create_dir_all(&cwd).map_err(|e| format!("{}: {e}", cwd.display()))?;
    let mut c = Command::new(zb);
    c.current_dir(cwd)
        .arg("zigbuild")
        .arg("--manifest-path")
        .arg(root.join("Cargo.toml"))
        .args(["--target", target]);
    Ok(c)
}

/// Build the FMU cdylibs for one platform; returns the directory that holds them.
fn build_platform(
    cargo: &str,
    p: &fmu_core::platforms::Platform,
    fmus: &[FmuCrate],
    v: &Version,
    quick: bool,
) -> Result<PathBuf> {
    let root = root();
    if quick {
        // This machine's target, in the release profile the describe tools already built
        // the dependencies for: no cross toolchain, no second dependency build.
        let mut c = Command::new(cargo);
        c.current_dir(&root).args(["build", "--release", "--lib"]);
        c.args(["--no-default-features", "--features", v.feature]);
        for f in fmus {
            c.args(["-p", &f.package]);
        }
        run(&mut c)?;
        return Ok(target_dir().join("release"));
    }
    use fmu_core::platforms::Toolchain;
    let mut cmd = match p.toolchain {
        Toolchain::Zig { glibc } => {
            // An old glibc: zig's linker against the manylinux2014 baseline.
            zigbuild_command(&root, &format!("{}.{glibc}", p.rust_target))?
        }
        Toolchain::MinGw => {
            tool(
                "x86_64-w64-mingw32-gcc",
                "apt-get install gcc-mingw-w64-x86-64-win32 (scripts/bootstrap.sh does)",
            )?;
            let mut c = Command::new(cargo);
            c.args(["build", "--target", p.rust_target]);
            let key = p.rust_target.to_uppercase().replace('-', "_");
            c.env(
                format!("CARGO_TARGET_{key}_LINKER"),
                Path::new(env!("CARGO_MANIFEST_DIR")).join("link-win64.sh"),
            );
            // bindgen (fmi-sys) needs gcc's own headers for this target (WIN64-NOTES.md).
            if let Some(inc) = mingw_gcc_include() {
                c.env(
                    format!(
                        "BINDGEN_EXTRA_CLANG_ARGS_{}",
                        p.rust_target.replace('-', "_")
                    ),
                    format!("-I{}", inc.display()),
                );
            }
            c
        }
        Toolchain::MacOs { min_os } => {
            // zig compiles the C parts and serves bindgen; rust-lld links (link-macos.sh).
            let mut c = zigbuild_command(&root, p.rust_target)?;
            let key = p.rust_target.to_uppercase().replace('-', "_");
            c.env(
                format!("CARGO_TARGET_{key}_LINKER"),
                Path::new(env!("CARGO_MANIFEST_DIR")).join("link-macos.sh"),
            )
            .env("RUST_LLD", rust_lld()?)
            .env("MACOS_TBD_DIR", macos_tbd_dir()?)
            .env("MACOSX_DEPLOYMENT_TARGET", min_os);
            c
        }
    };
    if !matches!(p.toolchain, Toolchain::Zig { .. } | Toolchain::MacOs { .. }) {
        cmd.current_dir(&root);
    }
    let mut rustflags = remap_flags();
    if matches!(p.toolchain, Toolchain::MacOs { .. }) {
        // rustc passes ld64 arguments; the linker strips (before lld signs the arm64 slice).
        rustflags.push_str("\u{1f}-Clinker-flavor=ld64.lld\u{1f}-Cstrip=none");
    }
    cmd.env("PATH", path_with_venv())
        .env("CARGO_ENCODED_RUSTFLAGS", rustflags)
        .args(["--profile", PROFILE, "--lib"]);
    // One FMI version's C ABI per binary: the crate feature of that version only.
    cmd.args(["--no-default-features", "--features", v.feature]);
    for f in fmus {
        cmd.args(["-p", &f.package]);
    }
    run(&mut cmd)?;
    Ok(target_dir().join(p.rust_target).join(PROFILE))
}

/// gcc's include directory for the MinGW target (its version is not fixed).
fn mingw_gcc_include() -> Option<PathBuf> {
    let base = Path::new("/usr/lib/gcc/x86_64-w64-mingw32");
    let mut dirs: Vec<PathBuf> = std::fs::read_dir(base)
        .ok()?
        .filter_map(|e| e.ok().map(|e| e.path().join("include")))
        .filter(|p| p.is_dir())
        .collect();
    dirs.sort();
    dirs.pop()
}

/// The committed copy of a generated modelDescription.xml, `modelDescription/<id>.xml`
/// (FMI 3.0 under `fmi3/`), rewritten when it differs: a change of a variable table shows
/// in `git status`, and tests/test_generated.py fails until it is reviewed and committed.
fn write_committed_copy(root: &Path, v: &Version, id: &str, xml: &str) -> Result<()> {
    let dir = root.join("modelDescription").join(v.dist_dir);
    let path = dir.join(format!("{id}.xml"));
    if std::fs::read_to_string(&path).ok().as_deref() == Some(xml) {
        return Ok(());
    }
    std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    std::fs::write(&path, xml).map_err(|e| format!("{}: {e}", path.display()))?;
    println!("rewrote {} (review and commit it)", path.display());
    Ok(())
}

fn dist(mode: Mode) -> Result<()> {
    let quick = matches!(mode, Mode::Quick { .. });
    if quick && !cfg!(all(target_os = "linux", target_arch = "x86_64")) {
        return Err("dist --quick builds linux64 FMUs on an x86_64 Linux machine only".into());
    }
    let root = root();
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    // The describe tools run on this machine; the FMU binaries are never loaded here.
    let packages = workspace_packages(&cargo)?;
    let fmus = fmu_crates(&packages)?;
    let systems = ssp_crates(&packages)?;
    let mut describe = Command::new(&cargo);
    describe.current_dir(&root).args(["build", "--release"]);
    for (package, bin) in fmus
        .iter()
        .map(|f| (&f.package, &f.describe))
        .chain(systems.iter().map(|s| (&s.package, &s.describe)))
    {
        describe.args(["-p", package, "--bin", bin]);
    }
    run(&mut describe)?;
    let release = target_dir().join("release");
    let dist = root.join("dist");
    let versions: &[Version] = match mode {
        Mode::Full => &VERSIONS,
        Mode::Quick { fmi3: false } => &VERSIONS[..1],
        Mode::Quick { fmi3: true } => &VERSIONS[1..],
    };
    let platforms: Vec<&fmu_core::platforms::Platform> = (fmu_core::platforms::PLATFORMS.iter())
        .filter(|p| !quick || p.rust_target == "x86_64-unknown-linux-gnu")
        .collect();
    if quick {
        let v = versions.first().map_or("", |v| v.fmi_version);
        println!(
            "dist --quick: FMI {v}, linux64 for this machine only (cargo xtask dist builds all)"
        );
    }
    for v in versions {
        // Build every platform, copying each binary into its FMU's stage at once (the
        // next version's build overwrites the cargo output).
        let stages: Vec<PathBuf> = (fmus.iter())
            .map(|f| {
                target_dir()
                    .join("fmu-stage")
                    .join(v.feature)
                    .join(&f.model_identifier)
            })
            .collect();
        for stage in &stages {
            let _ = std::fs::remove_dir_all(stage);
            std::fs::create_dir_all(stage).map_err(|e| e.to_string())?;
        }
        for p in &platforms {
            // A platform this version names no folder for is not built for it.
            let Some(folder) = p.folder(v.feature == "fmi3") else {
                continue;
            };
            let dir = build_platform(&cargo, p, &fmus, v, quick)?;
            for (f, stage) in fmus.iter().zip(&stages) {
                let id = &f.model_identifier;
                let bin_dir = stage.join("binaries").join(folder);
                std::fs::create_dir_all(&bin_dir).map_err(|e| e.to_string())?;
                let from = dir.join(format!("{}{id}.{}", p.lib_prefix, p.lib_ext));
                let to = bin_dir.join(format!("{id}.{}", p.lib_ext));
                if to.exists() && p.lib_ext == "dylib" {
                    // A second architecture for the same folder (FMI 2.0's darwin64): one
                    // universal file of both slices (their code signatures survive).
                    let slice = stage.join(format!("{id}.{}.{}", p.rust_target, p.lib_ext));
                    std::fs::rename(&to, &slice).map_err(|e| e.to_string())?;
                    run(Command::new(lipo()?)
                        .arg("-create")
                        .arg(&slice)
                        .arg(&from)
                        .arg("-output")
                        .arg(&to))?;
                    std::fs::remove_file(&slice).map_err(|e| e.to_string())?;
                } else {
                    std::fs::copy(&from, &to).map_err(|e| format!("{}: {e}", from.display()))?;
                }
                check_exports(&to, v, quick)?;
            }
        }
        for (f, stage) in fmus.iter().zip(&stages) {
            let (id, describe) = (&f.model_identifier, &f.describe);
            let mut d = Command::new(release.join(describe));
            d.arg(stage).args(v.describe_flag);
            run(&mut d)?;
            let md = stage.join("modelDescription.xml");
            let xml = std::fs::read_to_string(&md).map_err(|e| format!("{}: {e}", md.display()))?;
            if !xml.contains(&format!("modelIdentifier=\"{id}\"")) {
                return Err(format!(
                    "{}: modelDescription.xml does not declare modelIdentifier=\"{id}\", the name of its cdylib",
                    f.package
                ));
            }
            if !xml.contains(&format!("fmiVersion=\"{}\"", v.fmi_version)) {
                return Err(format!(
                    "{}: modelDescription.xml is not FMI {}",
                    f.package, v.fmi_version
                ));
            }
            write_committed_copy(&root, v, id, &xml)?;
            let out_dir = dist.join(v.dist_dir).join(&f.dist_dir);
            std::fs::create_dir_all(&out_dir).map_err(|e| e.to_string())?;
            let out = out_dir.join(format!("{id}.fmu"));
            write_zip(stage, &out)?;
            println!("wrote {}", out.display());
            if v.feature == "fmi2" && !quick {
                let work = target_dir().join("compat-work");
                compat::write(&dist, &out, id, env!("CARGO_PKG_VERSION"), &work)?;
            }
        }
    }
    for sys in &systems {
        let json = target_dir().join(format!("{}.system.json", sys.name));
        run(Command::new(release.join(&sys.describe)).arg(&json))?;
        let text =
            std::fs::read_to_string(&json).map_err(|e| format!("{}: {e}", json.display()))?;
        let system = fmi2_host::system::System::from_json(&text)?;
        // One .ssp per FMI version, of that version's FMUs.
        for v in versions {
            let dir = dist.join(v.dist_dir);
            let ssp = dir.join(format!("{}.ssp", sys.name));
            ssp::write_ssp(&dir, &fmus, &system, &ssp)?;
            println!("wrote {}", ssp.display());
        }
    }
    Ok(())
}

/// rust-lld of the toolchain that builds (rustup ships it with every toolchain).
fn rust_lld() -> Result<PathBuf> {
    let out = Command::new("rustc")
        .args(["--print", "sysroot"])
        .output()
        .map_err(|e| format!("rustc --print sysroot: {e}"))?;
    let sysroot = PathBuf::from(String::from_utf8_lossy(&out.stdout).trim());
    let host = if cfg!(target_arch = "aarch64") {
        "aarch64-unknown-linux-gnu"
    } else {
        "x86_64-unknown-linux-gnu"
    };
    let lld = sysroot.join("lib/rustlib").join(host).join("bin/rust-lld");
    if lld.is_file() {
        Ok(lld)
    } else {
        Err(format!(
            "{} is missing (rustup component llvm-tools? it ships with rustc)",
            lld.display()
        ))
    }
}

/// A directory holding libSystem.tbd for both macOS architectures: zig's (in .venv), with
/// the `arm64e.x1-*` targets LLD does not know removed and `arm64e-` read as `arm64-` (zig's
/// file names no plain arm64; the FMU binaries are arm64).
fn macos_tbd_dir() -> Result<PathBuf> {
    let venv_lib = root().join(".venv").join("lib");
    let zig_tbd = std::fs::read_dir(&venv_lib)
        .map_err(|e| format!("{}: {e}", venv_lib.display()))?
        .filter_map(|e| e.ok())
        .map(|e| {
            e.path()
                .join("site-packages/ziglang/lib/libc/darwin/libSystem.tbd")
        })
        .find(|p| p.is_file())
        .ok_or("zig's libSystem.tbd is missing: pip install ziglang (scripts/bootstrap.sh does)")?;
    let text =
        std::fs::read_to_string(&zig_tbd).map_err(|e| format!("{}: {e}", zig_tbd.display()))?;
    let edited = edit_tbd(&text);
    let dir = target_dir().join("macos-tbd");
    std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    std::fs::write(dir.join("libSystem.tbd"), edited).map_err(|e| e.to_string())?;
    Ok(dir)
}

/// zig's libSystem.tbd as LLD reads it for x86_64 and arm64: every `arm64e.x1-*` target
/// taken out of its list (with the comma that separated it), `arm64e-` read as `arm64-`.
fn edit_tbd(text: &str) -> String {
    let mut out = text.to_string();
    for token in ["arm64e.x1-macos", "arm64e.x1-maccatalyst"] {
        while let Some(i) = out.find(token) {
            let after = i + token.len();
            let rest = &out[after..];
            let skip = rest.len() - rest.trim_start().len();
            if rest.trim_start().starts_with(',') {
                // "token, next": drop the token, its comma and the spaces after it.
                let comma = after + skip + 1;
                let spaces = out[comma..].len() - out[comma..].trim_start_matches(' ').len();
                out.replace_range(i..comma + spaces, "");
            } else {
                // "prev, token ]": drop the comma before it too.
                let before = out[..i].trim_end();
                let start = before.strip_suffix(',').map_or(before.len(), str::len);
                out.replace_range(start..after, "");
            }
        }
    }
    out.replace("arm64e-", "arm64-")
}

/// llvm-lipo (Debian's llvm package names it with its version).
fn lipo() -> Result<PathBuf> {
    for name in [
        "llvm-lipo",
        "llvm-lipo-19",
        "llvm-lipo-16",
        "llvm-lipo-15",
        "llvm-lipo-14",
    ] {
        if let Ok(p) = tool(name, "") {
            return Ok(p);
        }
    }
    Err("llvm-lipo is missing: apt-get install llvm (scripts/bootstrap.sh does)".into())
}

/// Only the version's fmi2* or fmi3* symbols may be exported (FMI 2.0 section 2.1, FMI 3.0
/// section 2.5.1.1; avoids clashes between FMUs):
/// nm -D for an ELF, llvm-nm for each slice of a Mach-O, the PE export table (objdump -p)
/// for a DLL.
///
/// A quick build links with the system's GNU ld, which keeps the model binding
/// (`bound_*`) exported: rustc lists it by name, and an exact name outranks the version
/// script's pattern. The shipped builds (zig's lld, MinGW with link-win64.sh) hide it; a
/// quick build is allowed it, and says so.
fn check_exports(lib: &Path, v: &Version, quick: bool) -> Result<()> {
    let is_dll = lib.extension().is_some_and(|e| e == "dll");
    let is_dylib = lib.extension().is_some_and(|e| e == "dylib");
    let out = if is_dll {
        Command::new("x86_64-w64-mingw32-objdump")
            .arg("-p")
            .arg(lib)
            .output()
    } else if is_dylib {
        // Every slice's external defined symbols (Mach-O names carry a leading '_').
        Command::new("llvm-nm")
            .args(["-gU", "--arch=all"])
            .arg(lib)
            .output()
    } else {
        Command::new("nm")
            .args(["-D", "--defined-only"])
            .arg(lib)
            .output()
    };
    let out = out.map_err(|e| format!("cannot list the exports of {}: {e}", lib.display()))?;
    let text = String::from_utf8_lossy(&out.stdout);
    let names: Vec<&str> = if is_dll {
        // "[   3] fmi2DoStep" lines after "[Ordinal/Name Pointer] Table".
        text.split("[Ordinal/Name Pointer] Table")
            .nth(1)
            .unwrap_or("")
            .lines()
            .skip(1)
            .map_while(|l| l.trim().strip_prefix('[').map(str::trim))
            .filter_map(|l| l.split(']').nth(1).map(str::trim))
            .collect()
    } else {
        // "address T name" lines (nm's per-slice headers have another shape).
        text.lines()
            .filter_map(|l| match l.split_whitespace().collect::<Vec<_>>()[..] {
                [_, kind, name] if kind.len() == 1 => Some(if is_dylib {
                    name.strip_prefix('_').unwrap_or(name)
                } else {
                    name
                }),
                _ => None,
            })
            .collect()
    };
    let binding = |s: &str| quick && s.starts_with("bound_");
    if names.iter().any(|s| binding(s)) {
        println!(
            "note: {} also exports its model binding (GNU ld; cargo xtask dist hides it)",
            lib.display()
        );
    }
    let bad: Vec<&&str> = (names.iter())
        .filter(|s| !s.starts_with(v.feature) && !binding(s))
        .collect();
    if names.len() < v.n_functions {
        Err(format!(
            "{} exports only {} {} functions",
            lib.display(),
            names.len(),
            v.feature
        ))
    } else if bad.is_empty() {
        Ok(())
    } else {
        Err(format!(
            "{} exports non-FMI symbols: {bad:?}",
            lib.display()
        ))
    }
}

/// Every regular file below `dir`, as sorted relative paths with '/' separators.
fn files(dir: &Path) -> Result<Vec<String>> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).map_err(|e| format!("{}: {e}", d.display()))? {
            let e = e.map_err(|e| e.to_string())?;
            let ft = e.file_type().map_err(|e| e.to_string())?;
            let p = e.path();
            if ft.is_symlink() {
                return Err(format!(
                    "{}: symlinks are not allowed in an FMU (FMI 2.0.4)",
                    p.display()
                ));
            } else if ft.is_dir() {
                stack.push(p);
            } else if let Ok(rel) = p.strip_prefix(dir) {
                let parts: Vec<String> = rel
                    .components()
                    .map(|c| c.as_os_str().to_string_lossy().into_owned())
                    .collect();
                out.push(parts.join("/"));
            }
        }
    }
    out.sort();
    Ok(out)
}

pub(crate) fn options() -> SimpleFileOptions {
    SimpleFileOptions::default()
        .compression_method(CompressionMethod::Deflated)
        .last_modified_time(DateTime::default())
        .unix_permissions(0o644)
}

/// A deterministic zip of `dir`: sorted entries, 1980-01-01 timestamps, mode 0644.
fn write_zip(dir: &Path, out: &Path) -> Result<()> {
    let tmp = out.with_extension("part");
    let f = std::fs::File::create(&tmp).map_err(|e| format!("{}: {e}", tmp.display()))?;
    let mut z = ZipWriter::new(f);
    for rel in files(dir)? {
        let data = std::fs::read(dir.join(&rel)).map_err(|e| e.to_string())?;
        z.start_file(rel.as_str(), options())
            .map_err(|e| e.to_string())?;
        z.write_all(&data).map_err(|e| e.to_string())?;
    }
    z.finish().map_err(|e| e.to_string())?;
    std::fs::rename(&tmp, out).map_err(|e| e.to_string())
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used, clippy::expect_used)]
    use super::*;
    use std::io::Read;

    #[test]
    fn the_tbd_loses_the_arm64e_x1_targets_and_reads_arm64e_as_arm64() {
        let zig = "targets:         [ x86_64-macos, x86_64-maccatalyst, arm64e-macos, arm64e-maccatalyst, \n                   arm64e.x1-macos, arm64e.x1-maccatalyst ]\nx: [ arm64e.x1-macos, x86_64-macos ]\n";
        assert_eq!(
            edit_tbd(zig),
            "targets:         [ x86_64-macos, x86_64-maccatalyst, arm64-macos, arm64-maccatalyst ]\nx: [ x86_64-macos ]\n"
        );
    }

    /// A scratch folder of its own below the target directory, removed first.
    fn scratch(name: &str) -> PathBuf {
        let d = target_dir().join("xtask-tests").join(name);
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    #[test]
    fn an_fmu_archive_is_deterministic_sorted_and_holds_every_file() {
        let d = scratch("zip");
        let src = d.join("fmu");
        for (rel, body) in [
            ("modelDescription.xml", "<x/>"),
            ("binaries/linux64/m.so", "elf"),
            ("binaries/win64/m.dll", "pe"),
            ("documentation/index.html", "<p/>"),
        ] {
            let p = src.join(rel);
            std::fs::create_dir_all(p.parent().unwrap()).unwrap();
            std::fs::write(p, body).unwrap();
        }
        let (a, b) = (d.join("a.fmu"), d.join("b.fmu"));
        write_zip(&src, &a).unwrap();
        // The same tree written again, its files touched in another order: the same bytes.
        std::fs::write(src.join("binaries/win64/m.dll"), "pe").unwrap();
        write_zip(&src, &b).unwrap();
        assert_eq!(std::fs::read(&a).unwrap(), std::fs::read(&b).unwrap());
        let mut z = zip::ZipArchive::new(std::fs::File::open(&a).unwrap()).unwrap();
        let names: Vec<String> = (0..z.len())
            .map(|i| z.by_index(i).unwrap().name().unwrap().to_string())
            .collect();
        assert_eq!(
            names,
            [
                "binaries/linux64/m.so",
                "binaries/win64/m.dll",
                "documentation/index.html",
                "modelDescription.xml"
            ]
        );
        let mut body = String::new();
        z.by_name("binaries/linux64/m.so")
            .unwrap()
            .read_to_string(&mut body)
            .unwrap();
        assert_eq!(body, "elf");
        let e = z.by_index(0).unwrap();
        assert_eq!(e.unix_mode().map(|m| m & 0o777), Some(0o644));
        assert_eq!(e.last_modified(), Some(zip::DateTime::default()));
    }

    #[cfg(unix)]
    #[test]
    fn a_symlink_in_an_fmu_tree_is_refused_by_name() {
        let d = scratch("symlink");
        std::fs::write(d.join("real"), "x").unwrap();
        std::os::unix::fs::symlink(d.join("real"), d.join("link")).unwrap();
        let e = files(&d).unwrap_err();
        assert!(
            e.contains("link") && e.contains("symlinks are not allowed"),
            "{e}"
        );
    }

    #[test]
    fn each_fmi_version_has_its_folder_its_feature_and_its_function_count() {
        let v: Vec<_> = VERSIONS
            .iter()
            .map(|v| (v.feature, v.fmi_version, v.dist_dir, v.n_functions))
            .collect();
        // FMI 2.0: 44 functions (fmi2Functions.h), the archives in dist/; FMI 3.0: 75
        // (fmi3Functions.h), in dist/fmi3/.
        assert_eq!(v, [("fmi2", "2.0", "", 44), ("fmi3", "3.0", "fmi3", 75)]);
    }
}
