//! documentation/index.html around a version's variable table: the page both shells write
//! (the model's name and description, its equations, the default experiment, the
//! platforms), with the rows and the notes that are the version's own.

use crate::platforms::{PLATFORMS, Platform};
use crate::variables::ModelInfo;

/// `s` with the HTML special characters escaped.
pub fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// A version's part of the page.
pub struct Page<'a> {
    /// After the model's name in the title and heading (" (FMI 3.0)").
    pub title_suffix: &'a str,
    /// HTML after the description (notes on the interface), or "".
    pub intro: &'a str,
    /// The variable table's column headings and rows (`<tr>...</tr>` each).
    pub columns: &'a [&'a str],
    pub rows: &'a str,
    /// The folder of a platform's binary in this version's layout.
    pub binary_folder: fn(&Platform) -> Option<&'static str>,
}

/// The documentation page of `info` with the version's part `p`.
pub fn index_html(info: &ModelInfo, p: &Page<'_>) -> String {
    let mut platforms = String::new();
    // Platforms sharing a folder (FMI 2.0's darwin64: one universal file) are one line.
    let mut listed: Vec<(&str, Vec<&str>)> = Vec::new();
    for (pl, folder) in PLATFORMS
        .iter()
        .filter_map(|pl| Some((pl, (p.binary_folder)(pl)?)))
    {
        match listed.iter_mut().find(|(f, _)| *f == folder) {
            Some((_, runs_on)) => runs_on.push(pl.runs_on),
            None => listed.push((folder, vec![pl.runs_on])),
        }
    }
    for (folder, runs_on) in listed {
        platforms.push_str(&format!(
            "<li><code>binaries/{folder}</code>: {}</li>\n",
            esc(&runs_on.join("; "))
        ));
    }
    let head: String = p.columns.iter().map(|c| format!("<th>{c}</th>")).collect();
    format!(
        "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>{name}{suffix}</title>\
         <style>body{{font-family:sans-serif;max-width:70em;margin:auto}}td,th{{border:1px solid #ccc;padding:2px 6px}}table{{border-collapse:collapse}}</style>\
         </head><body>\n<h1>{name}{suffix}</h1>\n<p>{desc}</p>\n{intro}<h2>Equations</h2>\n{eq}\n<h2>Variables</h2>\n\
         <table><tr>{head}</tr>\n{rows}</table>\n\
         <p>Default experiment: {t0} to {t1}, step {h}, tolerance {tol}.</p>\n\
         <h2>Platforms</h2>\n<ul>\n{platforms}</ul>\n</body></html>\n",
        name = esc(info.model_name),
        suffix = p.title_suffix,
        desc = esc(info.description),
        intro = p.intro,
        eq = info.equations_html,
        rows = p.rows,
        t0 = info.experiment.start,
        t1 = info.experiment.stop,
        h = info.experiment.step,
        tol = info.experiment.tolerance,
    )
}
