//! The .ssp of a system of FMUs (SSP 1.0): SystemStructure.ssd, written as XML events
//! (quick-xml), with the system's FMUs as resources, connected by name. One writer for
//! both FMI versions: the connectors come from each FMU's own modelDescription.xml.

use crate::{FmuCrate, Result, options};
use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, Event};
use quick_xml::{Reader, Writer, XmlVersion};
use std::io::Write;
use std::path::Path;
use zip::ZipWriter;

/// A variable of an FMU as a connector sees it: name, causality, SSP connector type.
struct Port {
    name: String,
    causality: String,
    ty: &'static str,
}

/// The SSP 1.0 connector type of an FMI 2.0 or 3.0 variable element.
fn ssp_type(element: &str) -> Option<&'static str> {
    match element {
        "Real" | "Float64" | "Float32" => Some("Real"),
        "Integer" | "Int32" | "Int8" | "Int16" | "UInt8" | "UInt16" | "UInt32" => Some("Integer"),
        "Boolean" => Some("Boolean"),
        "String" => Some("String"),
        _ => None,
    }
}

fn attr(e: &BytesStart, key: &str) -> Option<String> {
    e.attributes()
        .flatten()
        .find(|a| a.key.0 == key)
        .and_then(|a| {
            a.normalized_value(XmlVersion::Implicit1_0)
                .ok()
                .map(|v| v.into_owned())
        })
}

/// The inputs and outputs of the FMU at `fmu`: FMI 2.0 `<ScalarVariable>` with its type
/// child, or FMI 3.0's typed variable elements.
fn ports(fmu: &Path) -> Result<Vec<Port>> {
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
    let mut r = Reader::from_str(&xml);
    let mut out = Vec::new();
    let mut in_variables = false;
    // FMI 2.0: the ScalarVariable's name and causality, until its type child.
    let mut scalar: Option<(String, String)> = None;
    loop {
        let ev = r
            .read_event()
            .map_err(|e| format!("{}: {e}", fmu.display()))?;
        match &ev {
            Event::Start(e) | Event::Empty(e) => {
                let name = e.name();
                let tag = name.0;
                if tag == "ModelVariables" {
                    in_variables = true;
                } else if in_variables && tag == "ScalarVariable" {
                    scalar = Some((
                        attr(e, "name").unwrap_or_default(),
                        attr(e, "causality").unwrap_or_default(),
                    ));
                } else if in_variables && let Some(ty) = ssp_type(tag) {
                    let (n, c) = match scalar.take() {
                        Some(sc) => sc,
                        None => (
                            attr(e, "name").unwrap_or_default(),
                            attr(e, "causality").unwrap_or_default(),
                        ),
                    };
                    out.push(Port {
                        name: n,
                        causality: c,
                        ty,
                    });
                }
            }
            Event::End(e) if e.name().0 == "ModelVariables" => break,
            Event::Eof => break,
            _ => {}
        }
    }
    Ok(out)
}

type W = Writer<Vec<u8>>;

fn el(w: &mut W, name: &str, attrs: &[(&str, &str)], empty: bool) -> Result<()> {
    let mut e = BytesStart::new(name);
    for a in attrs {
        e.push_attribute(*a);
    }
    w.write_event(if empty {
        Event::Empty(e)
    } else {
        Event::Start(e)
    })
    .map_err(|e| e.to_string())
}

fn end(w: &mut W, name: &str) -> Result<()> {
    w.write_event(Event::End(BytesEnd::new(name)))
        .map_err(|e| e.to_string())
}

/// `out`: SystemStructure.ssd with the system's FMUs (from `fmu_dir`, the dist/ folder of
/// one FMI version), connected by name. Only connected variables get connectors: an
/// unconnected input connector invites a master to drive it (fmpy's SSP master does).
pub fn write_ssp(
    fmu_dir: &Path,
    fmus: &[FmuCrate],
    system: &fmi2_host::system::System,
    out: &Path,
) -> Result<()> {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))
        .map_err(|e| e.to_string())?;
    el(
        &mut w,
        "ssd:SystemStructureDescription",
        &[
            ("version", "1.0"),
            ("name", &system.name),
            ("generationTool", "tora-fmu xtask"),
            (
                "xmlns:ssc",
                "http://ssp-standard.org/SSP1/SystemStructureCommon",
            ),
            (
                "xmlns:ssd",
                "http://ssp-standard.org/SSP1/SystemStructureDescription",
            ),
        ],
        false,
    )?;
    el(
        &mut w,
        "ssd:System",
        &[("name", "loop"), ("description", &system.description)],
        false,
    )?;
    el(&mut w, "ssd:Elements", &[], false)?;
    let mut files = Vec::new();
    for comp in &system.components {
        let f = (fmus.iter())
            .find(|f| f.model_identifier == comp.model_identifier)
            .ok_or(format!(
                "system {}: no workspace crate builds the FMU {}",
                system.name, comp.model_identifier
            ))?;
        let file = format!("{}.fmu", f.model_identifier);
        let path = fmu_dir.join(&f.dist_dir).join(&file);
        let connected = |n: &str| {
            (system.connections.iter()).any(|c| {
                (c.from == comp.name && c.output == n) || (c.to == comp.name && c.input == n)
            })
        };
        let source = format!("resources/{file}");
        el(
            &mut w,
            "ssd:Component",
            &[
                ("name", &comp.name),
                ("type", "application/x-fmu-sharedlibrary"),
                ("source", &source),
            ],
            false,
        )?;
        el(&mut w, "ssd:Connectors", &[], false)?;
        for p in ports(&path)? {
            if matches!(p.causality.as_str(), "input" | "output") && connected(&p.name) {
                el(
                    &mut w,
                    "ssd:Connector",
                    &[("name", &p.name), ("kind", &p.causality)],
                    false,
                )?;
                el(&mut w, &format!("ssc:{}", p.ty), &[], true)?;
                end(&mut w, "ssd:Connector")?;
            }
        }
        end(&mut w, "ssd:Connectors")?;
        end(&mut w, "ssd:Component")?;
        files.push((source, path));
    }
    end(&mut w, "ssd:Elements")?;
    el(&mut w, "ssd:Connections", &[], false)?;
    for c in &system.connections {
        el(
            &mut w,
            "ssd:Connection",
            &[
                ("startElement", &c.from),
                ("startConnector", &c.output),
                ("endElement", &c.to),
                ("endConnector", &c.input),
            ],
            true,
        )?;
    }
    end(&mut w, "ssd:Connections")?;
    end(&mut w, "ssd:System")?;
    let stop = system.stop_time.to_string();
    el(
        &mut w,
        "ssd:DefaultExperiment",
        &[("startTime", "0"), ("stopTime", &stop)],
        true,
    )?;
    end(&mut w, "ssd:SystemStructureDescription")?;
    let mut ssd = w.into_inner();
    ssd.push(b'\n');
    let tmp = out.with_extension("part");
    let f = std::fs::File::create(&tmp).map_err(|e| e.to_string())?;
    let mut z = ZipWriter::new(f);
    let mut entries: Vec<(String, Vec<u8>)> = vec![("SystemStructure.ssd".into(), ssd)];
    for (name, p) in &files {
        entries.push((
            name.clone(),
            std::fs::read(p).map_err(|e| format!("{}: {e}", p.display()))?,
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
