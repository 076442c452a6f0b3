//! documentation/index.html of the FMI 3.0 FMU: the FMI 3.0 variables (arrays with their
//! dimensions) and the model's equations.

use crate::vars::View;
use fmu_core::{ModelInfo, VarKind};

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The FMU's documentation page, generated from the same table as the XML.
pub fn index_html(info: &ModelInfo, view: &View) -> String {
    let mut rows = String::new();
    for var in view.model_vars() {
        let elems: Vec<_> = (var.elements.iter())
            .filter_map(|e| info.variables.get(*e))
            .collect();
        let Some(first) = elems.first() else { continue };
        let start: Vec<String> = (elems.iter())
            .filter_map(|v| match v.kind {
                VarKind::Real { start, .. } => start.map(|s| s.to_string()),
                VarKind::Integer { start, .. } => start.map(|s| s.to_string()),
                VarKind::Boolean { start } => start.map(|s| s.to_string()),
            })
            .collect();
        let unit = match first.kind {
            VarKind::Real { unit, .. } => unit.map_or("", |u| u.name),
            _ => "",
        };
        let dims = if var.array {
            format!("[{}]", elems.len())
        } else {
            String::new()
        };
        rows.push_str(&format!(
            "<tr><td><code>{}{}</code></td><td>{}</td><td>{}</td><td>{:?}</td><td>{:?}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            esc(&var.name),
            dims,
            var.vr,
            var.ty.name(),
            first.causality,
            first.variability,
            esc(&start.join(" ")),
            esc(unit),
            esc(&first.description)
        ));
    }
    let mut platforms = String::new();
    for p in fmu_core::platforms::PLATFORMS {
        platforms.push_str(&format!(
            "<li><code>binaries/{}</code>: {}</li>\n",
            p.fmi3_name,
            esc(p.runs_on)
        ));
    }
    format!(
        "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>{name} (FMI 3.0)</title>\
         <style>body{{font-family:sans-serif;max-width:70em;margin:auto}}td,th{{border:1px solid #ccc;padding:2px 6px}}table{{border-collapse:collapse}}</style>\
         </head><body>\n<h1>{name} (FMI 3.0)</h1>\n<p>{desc}</p>\n\
         <p>FMI 3.0 Co-Simulation (with Event Mode: an importer that instantiates with \
         eventModeUsed may enter Event Mode at a communication point, set inputs and read the \
         outputs that depend on them directly) and Model Exchange. Value reference 0 is \
         <code>time</code>.</p>\n<h2>Equations</h2>\n{eq}\n<h2>Variables</h2>\n\
         <table><tr><th>name</th><th>vr</th><th>type</th><th>causality</th><th>variability</th><th>start</th><th>unit</th><th>description (of the first element)</th></tr>\n{rows}</table>\n\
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
