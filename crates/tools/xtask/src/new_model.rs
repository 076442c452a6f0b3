//! `cargo xtask new-model NAME [--dist-dir DIR]`: a model crate `crates/models/NAME` from the
//! template in `crates/tools/xtask/templates/model` (a first-order lag), which `cargo xtask dist`
//! packages and every FMU-wide test collects with no other edit: the workspace takes
//! `crates/models/*`, the packager and the tests find FMU crates by their `[package.metadata.fmu]`.

use std::path::Path;

const CARGO_TOML: &str = include_str!("../templates/model/Cargo.toml.in");
const LIB_RS: &str = include_str!("../templates/model/src/lib.rs.in");

/// The words of a crate name ("my-lag" -> MyLag): the model's type.
fn type_name(name: &str) -> String {
    name.split(['-', '_'])
        .filter(|w| !w.is_empty())
        .map(|w| {
            let mut c = w.chars();
            c.next()
                .map(|f| f.to_ascii_uppercase().to_string() + c.as_str())
                .unwrap_or_default()
        })
        .collect()
}

/// Why `name` cannot be a model crate's name, if it cannot: a lowercase ASCII letter
/// first, then lowercase letters, digits, '-' or '_' (the model identifier is the name
/// with '_' for '-', and must be a C identifier: the FMU's binary and its symbols).
pub fn check_name(name: &str) -> Result<(), String> {
    let mut chars = name.chars();
    let first_ok = chars.next().is_some_and(|c| c.is_ascii_lowercase());
    let rest_ok =
        chars.all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '-' || c == '_');
    if first_ok && rest_ok {
        Ok(())
    } else {
        Err(format!(
            "{name:?} is not a model crate name: a lowercase letter, then lowercase letters, \
             digits, '-' or '_'"
        ))
    }
}

/// The two files of the crate, from the templates.
pub fn render(name: &str, dist_dir: Option<&str>) -> (String, String) {
    let ident = name.replace('-', "_");
    let ty = type_name(name);
    let (dist, dist_line) = match dist_dir {
        Some(d) => (format!("{d}/"), format!("dist-dir = \"{d}\"\n")),
        None => (String::new(), String::new()),
    };
    let fill = |t: &str| {
        t.replace("@PACKAGE@", name)
            .replace("@IDENT@", &ident)
            .replace("@TYPE@", &ty)
            .replace("@NAME@", &ty)
            .replace("@DIST_DIR@\n", &dist_line)
            .replace("@DIST@", &dist)
    };
    (fill(CARGO_TOML), fill(LIB_RS))
}

/// Write `crates/<name>` under `root`; refuses a name in use.
pub fn new_model(root: &Path, name: &str, dist_dir: Option<&str>) -> Result<(), String> {
    check_name(name)?;
    let dir = root.join("crates").join("models").join(name);
    if dir.exists() {
        return Err(format!("{} exists already", dir.display()));
    }
    let (toml, lib) = render(name, dist_dir);
    std::fs::create_dir_all(dir.join("src"))
        .and_then(|_| std::fs::write(dir.join("Cargo.toml"), toml))
        .and_then(|_| std::fs::write(dir.join("src").join("lib.rs"), lib))
        .map_err(|e| format!("{}: {e}", dir.display()))?;
    println!(
        "wrote {}: `cargo xtask dist` packages it as dist/{}{}.fmu",
        dir.display(),
        dist_dir.map(|d| format!("{d}/")).unwrap_or_default(),
        name.replace('-', "_")
    );
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_become_an_identifier_and_a_type() {
        assert_eq!(type_name("first-order_lag2"), "FirstOrderLag2");
        let (toml, lib) = render("my-lag", Some("extra"));
        assert!(toml.contains("name = \"my_lag\""), "{toml}");
        assert!(toml.contains("model = \"MyLag\""), "{toml}");
        assert!(toml.contains("dist-dir = \"extra\"\n"), "{toml}");
        assert!(toml.contains("dist/extra/my_lag.fmu"), "{toml}");
        assert!(lib.contains("pub struct MyLag {") && lib.contains("bind_model!(MyLag)"));
        assert!(!toml.contains('@') && !lib.contains('@'));
        let (toml, _) = render("lag", None);
        assert!(
            !toml.contains("dist-dir") && toml.contains("dist/lag.fmu"),
            "{toml}"
        );
    }

    #[test]
    fn a_name_that_is_no_c_identifier_is_refused() {
        for bad in ["", "My", "1lag", "lag.x", "lag x"] {
            assert!(check_name(bad).is_err(), "{bad:?}");
        }
        assert!(check_name("lag-2_b").is_ok());
    }
}
