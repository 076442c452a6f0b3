//! `cargo xtask dist`: build the release cdylibs and write `dist/<id>.fmu` for each FMU
//! (deterministic zips: sorted entries, fixed timestamps, no symlinks), plus the SSP
//! system `dist/tora_loop.ssp` that connects plant and controller by name.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

/// (cargo package, model identifier, describe binary, output sub-directory of dist/)
const FMUS: &[(&str, &str, &str, &str)] = &[
    ("tora-plant-fmu", "tora_plant", "describe-tora-plant", ""),
    ("tora-ctrl-fmu", "tora_ctrl", "describe-tora-ctrl", ""),
    (
        "fmi2-testmodel",
        "fmi2_testmodel",
        "describe-fmi2-testmodel",
        "testmodel",
    ),
];

type Result<T> = std::result::Result<T, String>;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let r = match args.first().map(String::as_str) {
        Some("dist") => dist(),
        _ => Err("usage: cargo xtask dist".into()),
    };
    if let Err(e) = r {
        eprintln!("xtask: {e}");
        std::process::exit(1);
    }
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .map(Path::to_path_buf)
        .unwrap_or_default()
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

fn dist() -> Result<()> {
    let root = root();
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let mut build = Command::new(&cargo);
    build.current_dir(&root).args(["build", "--release"]);
    for (pkg, ..) in FMUS {
        build.args(["-p", pkg]);
    }
    run(&mut build)?;
    let release = target_dir().join("release");
    let dist = root.join("dist");
    std::fs::create_dir_all(&dist).map_err(|e| e.to_string())?;
    for (_, id, describe, sub) in FMUS {
        let stage = target_dir().join("fmu-stage").join(id);
        let _ = std::fs::remove_dir_all(&stage);
        let bin_dir = stage.join("binaries").join("linux64");
        std::fs::create_dir_all(&bin_dir).map_err(|e| e.to_string())?;
        run(Command::new(release.join(describe)).arg(&stage))?;
        let so = release.join(format!("lib{id}.so"));
        std::fs::copy(&so, bin_dir.join(format!("{id}.so")))
            .map_err(|e| format!("{}: {e}", so.display()))?;
        check_exports(&bin_dir.join(format!("{id}.so")))?;
        let out_dir = dist.join(sub);
        std::fs::create_dir_all(&out_dir).map_err(|e| e.to_string())?;
        let out = out_dir.join(format!("{id}.fmu"));
        write_zip(&stage, &out)?;
        println!("wrote {}", out.display());
    }
    let ssp = dist.join("tora_loop.ssp");
    write_ssp(&dist, &ssp)?;
    println!("wrote {}", ssp.display());
    Ok(())
}

/// Only fmi2* symbols may be exported (FMI 2.0 section 2.1; avoids clashes between FMUs).
fn check_exports(so: &Path) -> Result<()> {
    let out = Command::new("nm")
        .args(["-D", "--defined-only"])
        .arg(so)
        .output();
    let Ok(out) = out else {
        eprintln!(
            "xtask: nm not found, exported symbols of {} not checked",
            so.display()
        );
        return Ok(());
    };
    let text = String::from_utf8_lossy(&out.stdout);
    let bad: Vec<&str> = text
        .lines()
        .filter_map(|l| l.split_whitespace().nth(2))
        .filter(|s| !s.starts_with("fmi2"))
        .collect();
    if bad.is_empty() {
        Ok(())
    } else {
        Err(format!("{} exports non-FMI symbols: {bad:?}", so.display()))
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

fn options() -> SimpleFileOptions {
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

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// One ssd:Component for an FMU, with connectors for the variables in `connected`
/// (declared with the causality of the FMU). Only connected ones are listed: an unconnected
/// input connector invites a master to drive it (fmpy's SSP master does).
fn component(name: &str, fmu: &Path, connected: &[&str]) -> Result<String> {
    let f = std::fs::File::open(fmu).map_err(|e| format!("{}: {e}", fmu.display()))?;
    let mut z = zip::ZipArchive::new(f).map_err(|e| e.to_string())?;
    let mut xml = String::new();
    std::io::Read::read_to_string(
        &mut z
            .by_name("modelDescription.xml")
            .map_err(|e| e.to_string())?,
        &mut xml,
    )
    .map_err(|e| e.to_string())?;
    let d = fmi2_host::Description::parse(&xml)?;
    let mut c = format!(
        "    <ssd:Component name=\"{name}\" type=\"application/x-fmu-sharedlibrary\" source=\"resources/{}\">\n      <ssd:Connectors>\n",
        fmu.file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default()
    );
    for (n, _, ty, causality) in &d.variables {
        if (causality == "input" || causality == "output") && connected.contains(&n.as_str()) {
            c.push_str(&format!(
                "        <ssd:Connector name=\"{}\" kind=\"{causality}\"><ssc:{ty}/></ssd:Connector>\n",
                esc(n)
            ));
        }
    }
    c.push_str("      </ssd:Connectors>\n    </ssd:Component>\n");
    Ok(c)
}

/// The signals of the loop: plant x1..x4 to the controller, its u back.
const LOOP_SIGNALS: [&str; 5] = ["x1", "x2", "x3", "x4", "u"];

/// dist/tora_loop.ssp: SystemStructure.ssd with both FMUs, connected by name (SSP 1.0).
fn write_ssp(dist: &Path, out: &Path) -> Result<()> {
    let plant = dist.join("tora_plant.fmu");
    let ctrl = dist.join("tora_ctrl.fmu");
    let mut conns = String::new();
    for x in ["x1", "x2", "x3", "x4"] {
        conns.push_str(&format!(
            "      <ssd:Connection startElement=\"plant\" startConnector=\"{x}\" endElement=\"ctrl\" endConnector=\"{x}\"/>\n"
        ));
    }
    conns.push_str("      <ssd:Connection startElement=\"ctrl\" startConnector=\"u\" endElement=\"plant\" endConnector=\"u\"/>\n");
    let ssd = format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n\
<ssd:SystemStructureDescription version=\"1.0\" name=\"tora_loop\" generationTool=\"tora-fmu xtask\"\n\
    xmlns:ssc=\"http://ssp-standard.org/SSP1/SystemStructureCommon\"\n\
    xmlns:ssd=\"http://ssp-standard.org/SSP1/SystemStructureDescription\">\n\
  <ssd:System name=\"loop\" description=\"TORA plant under the ASD tracking controller (Quan &amp; Cai, Theorem 5)\">\n\
    <ssd:Elements>\n{}{}    </ssd:Elements>\n    <ssd:Connections>\n{conns}    </ssd:Connections>\n  </ssd:System>\n\
  <ssd:DefaultExperiment startTime=\"0\" stopTime=\"300\"/>\n\
</ssd:SystemStructureDescription>\n",
        component("plant", &plant, &LOOP_SIGNALS)?,
        component("ctrl", &ctrl, &LOOP_SIGNALS)?
    );
    let tmp = out.with_extension("part");
    let f = std::fs::File::create(&tmp).map_err(|e| e.to_string())?;
    let mut z = ZipWriter::new(f);
    let mut entries: Vec<(String, Vec<u8>)> =
        vec![("SystemStructure.ssd".into(), ssd.into_bytes())];
    for p in [&ctrl, &plant] {
        let name = p
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        entries.push((
            format!("resources/{name}"),
            std::fs::read(p).map_err(|e| e.to_string())?,
        ));
    }
    entries.sort();
    for (name, data) in entries {
        z.start_file(name.as_str(), options())
            .map_err(|e| e.to_string())?;
        z.write_all(&data).map_err(|e| e.to_string())?;
    }
    z.finish().map_err(|e| e.to_string())?;
    std::fs::rename(&tmp, out).map_err(|e| e.to_string())
}
