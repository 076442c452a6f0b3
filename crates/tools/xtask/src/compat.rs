//! Compatibility information in the layout of the FMI cross-check (the FMI project's
//! vendor repositories): dist/compat/fmus/2.0/{cs,me}/{linux64,win64}/tora-fmu/<version>/
//! <Model>/ with the FMU, a reference result from a real run, its options, the inputs and
//! a ReadMe.txt. The reference is the FMU itself run through its C ABI (the linux64
//! binary, loaded as an importer does) in Co-Simulation at its DefaultExperiment, with its
//! inputs held at their start values; at most 10 outputs.

use crate::Result;
use fmi2_host::{Causality, Fmu, Kind, OK};
use std::fmt::Write as _;
use std::path::Path;

/// The exporting tool's name in the layout.
const TOOL: &str = "tora-fmu";
/// The cross-check's limit on the reference's variables.
const MAX_VARIABLES: usize = 10;

fn num(v: f64) -> String {
    format!("{v:?}")
}

/// The reference run: time and the first 10 Real outputs at every step of the default experiment.
fn reference(
    fmu: &Fmu,
    names: &[String],
    vrs: &[u32],
    start: f64,
    stop: f64,
    step: f64,
    tol: f64,
) -> Result<String> {
    let i = fmu
        .instantiate("reference", Kind::CoSimulation, false)
        .map_err(|e| e.0)?;
    if i.setup(Some(tol), start, Some(stop)) != OK || i.enter_init() != OK || i.exit_init() != OK {
        return Err(format!(
            "{}: initialization failed: {:?}",
            fmu.desc.model_name,
            i.log.take()
        ));
    }
    let n = ((stop - start) / step).round() as u64;
    let mut csv = format!(
        "\"time\",{}\n",
        names
            .iter()
            .map(|n| format!("\"{n}\""))
            .collect::<Vec<_>>()
            .join(",")
    );
    let mut y = vec![0.0; vrs.len()];
    for k in 0..=n {
        let t = start + k as f64 * step;
        if i.get_real(vrs, &mut y) != OK {
            return Err(format!(
                "{}: fmi2GetReal failed at t = {t}",
                fmu.desc.model_name
            ));
        }
        let _ = writeln!(
            csv,
            "{},{}",
            num(t),
            y.iter().map(|v| num(*v)).collect::<Vec<_>>().join(",")
        );
        if k < n && i.do_step(t, step) != OK {
            return Err(format!(
                "{}: fmi2DoStep failed at t = {t}: {:?}",
                fmu.desc.model_name,
                i.log.take()
            ));
        }
    }
    let _ = i.terminate();
    Ok(csv)
}

/// Write the compatibility folders of the FMI 2.0 FMU at `fmu_path` (identifier `id`).
pub fn write(dist: &Path, fmu_path: &Path, id: &str, version: &str, work: &Path) -> Result<()> {
    let xml = {
        let f =
            std::fs::File::open(fmu_path).map_err(|e| format!("{}: {e}", fmu_path.display()))?;
        let mut z = zip::ZipArchive::new(f).map_err(|e| e.to_string())?;
        let mut s = String::new();
        std::io::Read::read_to_string(
            &mut z
                .by_name("modelDescription.xml")
                .map_err(|e| e.to_string())?,
            &mut s,
        )
        .map_err(|e| e.to_string())?;
        s
    };
    let doc = fmi2_schema::from_xml(&xml)?;
    let x = doc
        .default_experiment
        .ok_or(format!("{id}: no DefaultExperiment"))?;
    let (start, stop) = (
        x.start_time.unwrap_or(0.0),
        x.stop_time.ok_or(format!("{id}: no stopTime"))?,
    );
    let (step, tol) = (
        x.step_size.ok_or(format!("{id}: no stepSize"))?,
        x.tolerance.unwrap_or(1e-6),
    );
    let vars = &doc.model_variables.scalar_variable;
    let outputs: Vec<_> = vars
        .iter()
        .filter(|v| v.real.is_some() && v.causality == Causality::Output)
        .take(MAX_VARIABLES)
        .collect();
    let inputs: Vec<_> = vars
        .iter()
        .filter(|v| v.real.is_some() && v.causality == Causality::Input)
        .collect();
    let names: Vec<String> = outputs.iter().map(|v| v.name.clone()).collect();
    let vrs: Vec<u32> = outputs.iter().map(|v| v.value_reference).collect();
    let fmu = Fmu::unpack(fmu_path, &work.join(id))?;
    let ref_csv = reference(&fmu, &names, &vrs, start, stop, step, tol)?;
    let opt = format!(
        "StepSize,{}\nStartTime,{}\nStopTime,{}\nRelTol,{}\n",
        num(step),
        num(start),
        num(stop),
        num(tol)
    );
    let in_csv = (!inputs.is_empty()).then(|| {
        let header: Vec<String> = inputs.iter().map(|v| format!("\"{}\"", v.name)).collect();
        let starts: Vec<String> = inputs
            .iter()
            .map(|v| num(v.real.as_ref().and_then(|r| r.start).unwrap_or(0.0)))
            .collect();
        format!(
            "\"time\",{}\n{},{}\n{},{}\n",
            header.join(","),
            num(start),
            starts.join(","),
            num(stop),
            starts.join(",")
        )
    });
    for ty in ["cs", "me"] {
        for platform in ["linux64", "win64"] {
            let dir = dist
                .join("compat")
                .join("fmus")
                .join("2.0")
                .join(ty)
                .join(platform)
                .join(TOOL)
                .join(version)
                .join(id);
            let _ = std::fs::remove_dir_all(&dir);
            std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
            let put = |name: String, text: &str| {
                std::fs::write(dir.join(&name), text)
                    .map_err(|e| format!("{}: {e}", dir.join(&name).display()))
            };
            std::fs::copy(fmu_path, dir.join(format!("{id}.fmu"))).map_err(|e| e.to_string())?;
            put(format!("{id}_ref.csv"), &ref_csv)?;
            put(format!("{id}_ref.opt"), &opt)?;
            if let Some(inp) = &in_csv {
                put(format!("{id}_in.csv"), inp)?;
            }
            let readme = format!(
                "{id} {version}, exported by {TOOL} (https://github.com/ - the tora-fmu repository).\n\n\
                 {id}_ref.csv: the FMU itself in Co-Simulation through its C ABI (the linux64 binary loaded as an\n\
                 importer does; cargo xtask dist), from {start} to {stop} at communication step {step}, tolerance\n\
                 {tol}, every input held at its start value ({id}_in.csv), recording the first {} Real outputs.\n\
                 The same reference holds for {ty} on {platform}: the binaries are built from the same source and\n\
                 checked against each other (tests/test_win64.py, tests/test_fmpy_simulate.py).\n",
                names.len()
            );
            put("ReadMe.txt".into(), &readme)?;
        }
    }
    Ok(())
}
