//! The physical controller's design checks through its C ABI: Remark 5 in physical terms
//! (an internal-model frequency at the spring's natural frequency sqrt(k / (M + m)) is the
//! paper's frequency 1, refused) applies to the frequencies in use, not to unused slots.
#![allow(clippy::unwrap_used)]

use fmi2_host::{ERROR, Kind, OK};
use rtac_ctrl::RtacCtrlFmu;
use tora_fmu::rtac::RtacParams;

static V: std::sync::LazyLock<rtac_ctrl::Refs> =
    std::sync::LazyLock::new(<RtacCtrlFmu as fmi2_export::Model>::refs);

#[test]
fn the_springs_frequency_is_refused_where_it_is_used() {
    let fmu = fmi2_testkit::load::<RtacCtrlFmu>("remark5").unwrap();
    // The benchmark's parameters are the FMU's start values: sqrt(186.3 / 1.4568) rad/s.
    let wn = RtacParams::default().omega_n();
    let init = |n_freq: i32, slot: usize| {
        let i = fmu.instantiate("ctrl", Kind::CoSimulation, false).unwrap();
        assert_eq!(i.set_integer(&[V.ctrl.n_freq], &[n_freq]), OK);
        assert_eq!(i.set_real(&[V.ctrl.omega[slot]], &[wn]), OK);
        let s = i.init(None, None);
        let log: Vec<String> = i.log.take().into_iter().map(|m| m.text).collect();
        (s, log.join("\n"))
    };
    // In use (slot 1 of one frequency, slot 2 of two): refused, named.
    for (n_freq, slot) in [(1, 0), (2, 1)] {
        let (s, log) = init(n_freq, slot);
        assert_eq!(s, ERROR, "n_freq {n_freq}, omega[{}]", slot + 1);
        assert!(
            log.contains(&format!("omega[{}]", slot + 1))
                && log.contains("the spring's natural frequency"),
            "{log}"
        );
    }
    // An unused slot (omega[2] with one frequency) may hold any value.
    assert_eq!(init(1, 1).0, OK);
}
