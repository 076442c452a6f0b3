//! documentation/index.html of the FMI 3.0 FMU: the FMI 3.0 variables (arrays with their
//! dimensions) and the model's equations.

use crate::vars::View;
use fmu_core::doc::{Page, esc};
use fmu_core::{ModelInfo, VarKind};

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
    let page = Page {
        title_suffix: " (FMI 3.0)",
        intro: "<p>FMI 3.0 Co-Simulation (with Event Mode: an importer that instantiates with \
                eventModeUsed may enter Event Mode at a communication point, set inputs and read \
                the outputs that depend on them directly) and Model Exchange. Value reference 0 \
                is <code>time</code>.</p>\n",
        columns: &[
            "name",
            "vr",
            "type",
            "causality",
            "variability",
            "start",
            "unit",
            "description (of the first element)",
        ],
        rows: &rows,
        binary_folder: |p| p.folder(true),
    };
    fmu_core::doc::index_html(info, &page)
}
