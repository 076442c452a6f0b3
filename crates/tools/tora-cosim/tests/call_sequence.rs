//! The native masters' calls, recorded call by call for each FMU, against FMI
//! 2.0 section 4.2.4 ("it is not allowed to call fmi2GetXXX functions after fmi2SetXXX
//! functions without an fmi2DoStep call in between", once initialized): the default
//! sequential order and Jacobi keep the rule (with a reference change and with
//! derivatives); the named feedthrough order breaks it, and the check sees that.

#![allow(clippy::unwrap_used, clippy::panic)]

mod common;

use core::ops::ControlFlow;
use tora_cosim::{Fmus, Loop, Options, Order, Role};

/// The first call the rule forbids, if any (the recording starts after initialization).
fn violation(calls: &[&str]) -> Option<usize> {
    let mut set_since_step = false;
    for (i, c) in calls.iter().enumerate() {
        if *c == "fmi2DoStep" {
            set_since_step = false;
        } else if c.starts_with("fmi2Set") {
            set_since_step = true;
        } else if c.starts_with("fmi2Get") && set_since_step {
            return Some(i);
        }
    }
    None
}

fn calls_of(order: Order, derivatives: bool) -> [Vec<&'static str>; 2] {
    let (plant, ctrl) = (
        common::load("tora_plant", "calls"),
        common::load("tora_ctrl", "calls"),
    );
    let fmus = Fmus {
        plant: &plant,
        ctrl: &ctrl,
    };
    let system = tora_cosim::system();
    let sets = fmus.case(&system, "1").unwrap();
    let opts = Options {
        order,
        derivatives,
        ..Options::default()
    };
    let mut lp = Loop::new(&system, fmus, &sets, opts).unwrap();
    lp.plant.record_calls();
    lp.ctrl.record_calls();
    let r = ctrl.desc.vr("r").unwrap();
    lp.run(0.1, 20, |lp, k| {
        if k == 10 {
            // A reference change mid-run, as tora-batch's points may make.
            assert_eq!(lp.ctrl.set_real(&[r], &[-0.2]), fmi2_host::OK);
        }
        ControlFlow::Continue(())
    })
    .unwrap();
    assert!(lp.sent(Role::Plant).iter().all(|v| v.is_finite()));
    [lp.plant.calls(), lp.ctrl.calls()]
}

#[test]
fn the_conformant_orders_never_read_after_setting_before_a_step() {
    for (order, d) in [
        (Order::Sequential, false),
        (Order::Sequential, true),
        (Order::Jacobi, false),
    ] {
        let [p, c] = calls_of(order, d);
        assert_eq!(c.iter().filter(|x| **x == "fmi2DoStep").count(), 20);
        assert_eq!(violation(&p), None, "{order:?} {d}: plant {p:?}");
        assert_eq!(violation(&c), None, "{order:?} {d}: ctrl {c:?}");
    }
}

#[test]
fn the_feedthrough_order_is_caught() {
    let [_, c] = calls_of(Order::Feedthrough, false);
    let i = violation(&c).expect("the feedthrough order reads u after setting x");
    assert_eq!(c[i], "fmi2GetReal");
}
