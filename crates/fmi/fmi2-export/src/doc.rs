//! documentation/index.html: the variable table and the model's equations.

use fmu_core::doc::{Page, esc};
use fmu_core::{ModelInfo, VarKind};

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
    let page = Page {
        title_suffix: "",
        intro: "",
        columns: &[
            "name",
            "vr",
            "type",
            "causality",
            "variability",
            "start",
            "range",
            "unit",
            "description",
        ],
        rows: &rows,
        binary_folder: |p| p.folder(false),
    };
    fmu_core::doc::index_html(info, &page)
}
