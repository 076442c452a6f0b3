//! FMI 3.0's view of the variable table. The core declares scalars with FMI 2.0-style
//! value references per type; FMI 3.0 has one value reference space, arrays, and the
//! independent variable `time` (value reference 0). A run of scalars named `a[1]` ..
//! `a[n]` (or `der(a[1])` .. `der(a[n])`) with the same attributes becomes the array `a`
//! (`der(a)`) with `<Dimension start="n"/>`; everything else stays a scalar.

use fmu_core::{Causality, ModelInfo, VarKind, Variable};

/// The FMI 3.0 type of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Ty {
    Float64,
    Int32,
    Boolean,
}

impl Ty {
    pub fn of(v: &Variable) -> Ty {
        match v.kind {
            VarKind::Real { .. } => Ty::Float64,
            VarKind::Integer { .. } => Ty::Int32,
            VarKind::Boolean { .. } => Ty::Boolean,
        }
    }
    pub fn name(self) -> &'static str {
        match self {
            Ty::Float64 => "Float64",
            Ty::Int32 => "Int32",
            Ty::Boolean => "Boolean",
        }
    }
}

/// One FMI 3.0 variable: a scalar or an array of the core's scalars.
#[derive(Debug, Clone, PartialEq)]
pub struct Var3 {
    pub name: String,
    /// The FMI 3.0 value reference (0 is `time`).
    pub vr: u32,
    pub ty: Ty,
    /// The core's variables (indices into `ModelInfo::variables`), in element order; empty
    /// for `time`.
    pub elements: Vec<usize>,
    /// The core's value references of the elements (of type `ty`), in element order.
    pub core_vrs: Vec<u32>,
    pub array: bool,
}

/// The FMI 3.0 variables of a model, indexed by value reference.
#[derive(Debug, Clone, PartialEq)]
pub struct View {
    pub vars: Vec<Var3>,
    /// For each core Real / Integer / Boolean value reference: the FMI 3.0 variable.
    of_core: [Vec<u32>; 3],
}

/// `a[k]` -> ("a", k); `der(a[k])` -> ("der(a)", k).
fn element(name: &str) -> Option<(String, usize)> {
    if let Some(inner) = name.strip_prefix("der(").and_then(|n| n.strip_suffix(')')) {
        let (base, k) = element(inner)?;
        return Some((format!("der({base})"), k));
    }
    let open = name.rfind('[')?;
    let k = name.get(open + 1..)?.strip_suffix(']')?.parse().ok()?;
    Some((name.get(..open)?.to_string(), k))
}

/// Why element `b` cannot join the array that starts with `a`, if it cannot.
fn differs(a: &Variable, b: &Variable) -> Option<&'static str> {
    let attrs = |v: &Variable| match &v.kind {
        // Units may differ (x0 of states in m and rad): the array then has none, and its
        // description gives each element's.
        VarKind::Real { min, max, open, .. } => (Some((*min, *max, *open)), None),
        VarKind::Integer { min, max, .. } => (None, Some((*min, *max))),
        VarKind::Boolean { .. } => (None, None),
    };
    if Ty::of(a) != Ty::of(b) {
        Some("type")
    } else if a.causality != b.causality {
        Some("causality")
    } else if a.variability != b.variability {
        Some("variability")
    } else if a.initial != b.initial {
        Some("initial")
    } else if attrs(a) != attrs(b) {
        Some("min or max")
    } else if a.depends_on_states != b.depends_on_states {
        Some("dependence on the states")
    } else if a.derivative_of().is_some() != b.derivative_of().is_some() {
        Some("being a derivative")
    } else {
        None
    }
}

impl View {
    /// The view of `info`, or why its table does not map onto FMI 3.0.
    pub fn new(info: &ModelInfo) -> Result<View, String> {
        let mut vars = vec![Var3 {
            name: "time".into(),
            vr: 0,
            ty: Ty::Float64,
            elements: Vec::new(),
            core_vrs: Vec::new(),
            array: false,
        }];
        let v = &info.variables;
        let mut i = 0;
        while let Some(first) = v.get(i) {
            let mut elements = vec![i];
            let name = match element(&first.name) {
                Some((base, 1)) => {
                    while let Some(next) = v.get(i + elements.len()) {
                        match element(&next.name) {
                            Some((b, k)) if b == base && k == elements.len() + 1 => {
                                if let Some(what) = differs(first, next) {
                                    return Err(format!(
                                        "{} differs from {} in {what}: FMI 3.0 array {base} needs equal attributes",
                                        next.name, first.name
                                    ));
                                }
                                if next.vr != first.vr + elements.len() as u32 {
                                    return Err(format!(
                                        "the elements of {base} do not have consecutive value references"
                                    ));
                                }
                                elements.push(i + elements.len());
                            }
                            _ => break,
                        }
                    }
                    base
                }
                Some((base, k)) => {
                    return Err(format!(
                        "{} is element {k} of {base} without element 1 before it",
                        first.name
                    ));
                }
                None => first.name.clone(),
            };
            let array = element(&first.name).is_some();
            let core_vrs = elements
                .iter()
                .filter_map(|e| v.get(*e).map(|x| x.vr))
                .collect();
            vars.push(Var3 {
                name,
                vr: vars.len() as u32,
                ty: Ty::of(first),
                elements,
                core_vrs,
                array,
            });
            i += vars.last().map_or(1, |l| l.elements.len());
        }
        let mut of_core: [Vec<u32>; 3] = Default::default();
        for var in &vars {
            let Some(slot) = of_core.get_mut(var.ty as usize) else {
                continue;
            };
            for cvr in &var.core_vrs {
                let at = *cvr as usize;
                if slot.len() <= at {
                    slot.resize(at + 1, u32::MAX);
                }
                if let Some(s) = slot.get_mut(at) {
                    *s = var.vr;
                }
            }
        }
        Ok(View { vars, of_core })
    }

    /// The variable with FMI 3.0 value reference `vr`.
    pub fn get(&self, vr: u32) -> Option<&Var3> {
        self.vars.get(vr as usize)
    }

    /// The FMI 3.0 variable that holds the core's variable `core_vr` of type `ty`.
    pub fn of_core(&self, ty: Ty, core_vr: u32) -> Option<&Var3> {
        let vr = *self.of_core.get(ty as usize)?.get(core_vr as usize)?;
        self.get(vr)
    }

    /// The model's variables (without `time`).
    pub fn model_vars(&self) -> impl Iterator<Item = &Var3> {
        self.vars.iter().skip(1)
    }

    /// The Real inputs, as FMI 3.0 variables.
    pub fn is_input(&self, info: &ModelInfo, var: &Var3) -> bool {
        var.elements
            .first()
            .and_then(|e| info.variables.get(*e))
            .is_some_and(|v| v.causality == Causality::Input)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn element_names_parse() {
        assert_eq!(element("x0[3]"), Some(("x0".into(), 3)));
        assert_eq!(element("der(w[12])"), Some(("der(w)".into(), 12)));
        assert_eq!(element("x1"), None);
        assert_eq!(element("der(x1)"), None);
        assert_eq!(element("a[b]"), None);
    }
}
