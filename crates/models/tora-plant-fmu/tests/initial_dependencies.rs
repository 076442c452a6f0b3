//! The InitialUnknowns' dependencies the FMU declares are those of the paper's equations
//! (RTACmodel1-4, RTACdisturbance; the exosystem's w(0) = amp_i sin/cos(phase_i), written
//! out here, not read from the code): x' = (x2, -x1 + eps sin x3 + F_d, x4,
//! u - gamma(eps, x3) F_d), F_d = bias + sum_{i <= n_freq} w_sin_i + F_ext.

use fmi2_testkit::dependencies::{names as set, of};
use std::collections::BTreeSet;

#[test]
fn each_initial_unknown_depends_on_what_the_equations_say() {
    let info = fmu_core::described_model::<tora_plant::PlantFmu>();
    let deps = |u: &str| of(&info, u);
    let mut disturbance = set(&["F_ext", "bias", "n_freq"]);
    for i in 1..=8 {
        disturbance.insert(format!("amp[{i}]"));
        disturbance.insert(format!("phase[{i}]"));
    }
    for i in 1..=4 {
        assert_eq!(deps(&format!("x{i}")), set(&[&format!("x0[{i}]")]));
    }
    assert_eq!(deps("der(x1)"), set(&["x0[2]"]));
    assert_eq!(deps("der(x3)"), set(&["x0[4]"]));
    let x2: BTreeSet<String> = set(&["eps", "x0[1]", "x0[3]"])
        .union(&disturbance)
        .cloned()
        .collect();
    assert_eq!(deps("der(x2)"), x2);
    let x4: BTreeSet<String> = set(&["u", "eps", "x0[3]"])
        .union(&disturbance)
        .cloned()
        .collect();
    assert_eq!(deps("der(x4)"), x4);
    assert_eq!(deps("y"), set(&["x0[3]"]));
    assert_eq!(deps("F_d"), disturbance);
    assert_eq!(deps("w[1]"), set(&["bias"]));
    assert_eq!(deps("der(w[1])"), set(&[]));
    for i in 1..=8 {
        let (a, p, o) = (
            format!("amp[{i}]"),
            format!("phase[{i}]"),
            format!("omega[{i}]"),
        );
        for k in [2 * i, 2 * i + 1] {
            assert_eq!(deps(&format!("w[{k}]")), set(&[&a, &p, "n_freq"]), "w[{k}]");
            assert_eq!(
                deps(&format!("der(w[{k}])")),
                set(&[&o, &a, &p, "n_freq"]),
                "der(w[{k}])"
            );
        }
    }
}
