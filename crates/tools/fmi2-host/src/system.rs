//! A system of connected FMUs, as data: which FMUs, which output drives which input, the
//! named parameter cases. One description serves every master of the project (the
//! native runner, the Python master through its JSON form, the SSP writer of
//! `cargo xtask dist`), so a connection or a case is written once.

use serde::{Deserialize, Serialize};

/// An FMU in the system: the element name and the FMU's modelIdentifier.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Component {
    pub name: String,
    pub model_identifier: String,
}

/// One connection: an output of one component drives an input of another.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Connection {
    pub from: String,
    pub output: String,
    pub to: String,
    pub input: String,
}

/// One start value of a case: `variable` of `component` set to `value` (text, parsed
/// by the variable's type).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Setting {
    pub component: String,
    pub variable: String,
    pub value: String,
}

/// A named set of start values on top of the FMUs' defaults.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Case {
    pub name: String,
    pub description: String,
    pub settings: Vec<Setting>,
}

/// The system.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct System {
    pub name: String,
    pub description: String,
    pub components: Vec<Component>,
    pub connections: Vec<Connection>,
    /// The default experiment's stop time.
    pub stop_time: f64,
    pub cases: Vec<Case>,
}

impl System {
    /// The case called `name`, or which cases there are.
    pub fn case(&self, name: &str) -> Result<&Case, String> {
        self.cases.iter().find(|c| c.name == name).ok_or_else(|| {
            let names: Vec<&str> = self.cases.iter().map(|c| c.name.as_str()).collect();
            format!("case {name}: {} has cases {}", self.name, names.join(", "))
        })
    }

    /// The connections from component `from` to component `to`, as (output, input).
    pub fn between(&self, from: &str, to: &str) -> Vec<(&str, &str)> {
        self.connections
            .iter()
            .filter(|c| c.from == from && c.to == to)
            .map(|c| (c.output.as_str(), c.input.as_str()))
            .collect()
    }

    /// Check that every connection and setting names a component of the system.
    pub fn validate(&self) -> Result<(), String> {
        let known = |n: &str| self.components.iter().any(|c| c.name == n);
        for c in &self.connections {
            for n in [&c.from, &c.to] {
                if !known(n) {
                    return Err(format!("connection {c:?} names no component {n:?}"));
                }
            }
        }
        for case in &self.cases {
            for s in &case.settings {
                if !known(&s.component) {
                    return Err(format!(
                        "case {}: {} names no component",
                        case.name, s.component
                    ));
                }
            }
        }
        Ok(())
    }

    /// The JSON form (pretty, with a final line end), read by non-Rust masters.
    pub fn to_json(&self) -> Result<String, String> {
        serde_json::to_string_pretty(self)
            .map(|s| s + "\n")
            .map_err(|e| e.to_string())
    }

    pub fn from_json(text: &str) -> Result<System, String> {
        let s: System = serde_json::from_str(text).map_err(|e| format!("system JSON: {e}"))?;
        s.validate()?;
        Ok(s)
    }
}
