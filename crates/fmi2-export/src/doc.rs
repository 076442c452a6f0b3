//! documentation/index.html: the variable table and the model's equations.

use fmu_core::{ModelInfo, VarKind};

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The FMU's documentation page, generated from the same table as the XML.
pub fn index_html(info: &ModelInfo) -> String {
    let mut rows = String::new();
    for v in &info.variables {
        let (start, range, unit) = match &v.kind {
            VarKind::Real {
                start,
                min,
                max,
                unit,
                open,
                ..
            } => (
                start.map(|s| format!("{s}")).unwrap_or_default(),
                match (min, max) {
                    (None, None) => String::new(),
                    (a, b) => fmu_core::variables::range_text(*a, *b, *open),
                },
                unit.map_or("", |u| u.name),
            ),
            VarKind::Integer { start, min, max } => (
                start.map(|s| s.to_string()).unwrap_or_default(),
                format!(
                    "[{}, {}]",
                    min.map_or("".into(), |v| v.to_string()),
                    max.map_or("".into(), |v| v.to_string())
                ),
                "",
            ),
            VarKind::Boolean { start } => (
                start.map(|s| s.to_string()).unwrap_or_default(),
                String::new(),
                "",
            ),
        };
        rows.push_str(&format!(
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{:?}</td><td>{:?}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            esc(&v.name),
            v.vr,
            v.type_name(),
            v.causality,
            v.variability,
            esc(&start),
            esc(&range),
            esc(unit),
            esc(&v.description)
        ));
    }
    let mut platforms = String::new();
    for p in fmu_core::platforms::PLATFORMS {
        platforms.push_str(&format!(
            "<li><code>binaries/{}</code>: {}</li>\n",
            p.fmi_name,
            esc(p.runs_on)
        ));
    }
    format!(
        "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>{name}</title>\
         <style>body{{font-family:sans-serif;max-width:70em;margin:auto}}td,th{{border:1px solid #ccc;padding:2px 6px}}table{{border-collapse:collapse}}</style>\
         </head><body>\n<h1>{name}</h1>\n<p>{desc}</p>\n<h2>Equations</h2>\n{eq}\n<h2>Variables</h2>\n\
         <table><tr><th>name</th><th>vr</th><th>type</th><th>causality</th><th>variability</th><th>start</th><th>range</th><th>unit</th><th>description</th></tr>\n{rows}</table>\n\
         <p>Default experiment: {t0} to {t1}, step {h}, tolerance {tol}.</p>\n\
         <h2>Platforms</h2>\n<ul>\n{platforms}</ul>\n</body></html>\n",
        name = esc(info.model_name),
        desc = esc(info.description),
        eq = info.equations_html,
        t0 = info.experiment.start,
        t1 = info.experiment.stop,
        h = info.experiment.step,
        tol = info.experiment.tolerance,
    )
}
