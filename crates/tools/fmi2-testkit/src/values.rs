//! Every settable Real of a model, driven with bad values through the C ABI: non-finite
//! values and values outside [min, max] are refused with fmi2Discard and a message that
//! names the variable and the value (and the range); the instance stays usable.
#![allow(clippy::panic, clippy::unwrap_used)]

use fmi2_export::{Causality, ModelInfo, VarKind};
use fmi2_host::{DISCARD, Fmu, Kind, OK};

/// Returns the number of (variable, bad value) pairs checked.
pub fn every_real_refuses_bad_values(fmu: &Fmu, info: &ModelInfo) -> usize {
    let i = fmu
        .instantiate("values", Kind::CoSimulation, false)
        .unwrap();
    let mut checked = 0;
    for v in &info.variables {
        let VarKind::Real { min, max, .. } = v.kind else {
            continue;
        };
        if !matches!(v.causality, Causality::Parameter | Causality::Input) {
            continue;
        }
        let mut bad = vec![
            (f64::NAN, "NaN".to_string()),
            (f64::INFINITY, "inf".into()),
            (f64::NEG_INFINITY, "-inf".into()),
        ];
        if let Some(m) = min {
            bad.push((m - 1.0 - m.abs(), "range".into()));
        }
        if let Some(m) = max {
            bad.push((m + 1.0 + m.abs(), "range".into()));
        }
        for (value, what) in bad {
            let s = i.set_real(&[v.vr], &[value]);
            let text: Vec<String> = i.log.take().into_iter().map(|m| m.text).collect();
            let text = text.join(" | ");
            assert_eq!(s, DISCARD, "{} = {value}: status {s}, log {text}", v.name);
            assert!(
                text.contains(&format!("{} = ", v.name)),
                "{}: the message does not name it: {text}",
                v.name
            );
            if what == "range" {
                assert!(
                    text.contains("range") || text.contains("not allowed"),
                    "{}: no range in: {text}",
                    v.name
                );
            } else {
                assert!(
                    text.contains(&what),
                    "{}: the message does not give the value: {text}",
                    v.name
                );
            }
            checked += 1;
        }
    }
    // Nothing bad got in: the defaults initialize and step.
    assert_eq!(i.init(None, None), OK, "{:?}", i.log.take());
    assert_eq!(i.do_step(0.0, 0.01), OK);
    checked
}
