//! The layer's probe of the InitialUnknowns' dependencies (fmu-core instance/probe.rs) on
//! two models built to defeat a probe that looks too little: gains that only show where
//! an input or a parameter whose default is 0 is moved off it, an Integer that gates a
//! parameter at its largest value, a Boolean, and a switch that hides another parameter
//! whenever both are moved. The expected dependencies are read off the equations here.
#![allow(clippy::unwrap_used)]

use fmi2_testkit::dependencies::{names as set, of as deps};
use fmu_core::{
    About, BooleanRef, DefaultExperiment, IntegerRef, Model, Point, RealRef, Scalar, Table, Values,
    Variable,
};

const fn about(name: &'static str) -> About {
    About {
        model_name: name,
        model_identifier: name,
        description: "a model of the probe's tests",
        version: "0",
        experiment: DefaultExperiment {
            start: 0.0,
            stop: 1.0,
            tolerance: 1e-8,
            step: 0.1,
        },
        equations_html: "",
        exact_derivatives: true,
    }
}

/// y1 = q u, y2 = p q, y3 = q if n = 3 else 0, y4 = flag, y5 = n, y6 = 1 if m >= 3 else 0
/// (a slot active from a count of 3 on), with u = 0, p = 0, q = 2, n = 0 (range 0..3),
/// m = 0 (range 0..5), flag = false by default; one state x' = 0.
struct Gains {
    q: f64,
    y2: f64,
    y3: f64,
    y4: f64,
    y5: f64,
    y6: f64,
    r: GainRefs,
}

#[derive(Clone, Copy)]
struct GainRefs {
    u: RealRef,
    y: [RealRef; 6],
    p: RealRef,
    q: RealRef,
    n: IntegerRef,
    m: IntegerRef,
    flag: BooleanRef,
}

impl Model for Gains {
    type Refs = GainRefs;
    const ABOUT: About = about("gains");
    fn declare(t: &mut Table) -> GainRefs {
        let x = t.add(Variable::state("x", ""));
        t.add(Variable::derivative("der(x)", x, ""));
        let u = t.add(Variable::input("u", 0.0, ""));
        let y1 = t.add(Variable::output("y1", "").depends_on(&[u]).without_states());
        let y = [
            y1,
            t.add(Variable::output("y2", "").without_states()),
            t.add(Variable::output("y3", "").without_states()),
            t.add(Variable::output("y4", "").without_states()),
            t.add(Variable::output("y5", "").without_states()),
            t.add(Variable::output("y6", "").without_states()),
        ];
        let p = t.add(Variable::parameter("p", 0.0, ""));
        let q = t.add(Variable::parameter("q", 2.0, ""));
        let n = t.add(Variable::int_parameter("n", 0, 0, 3, ""));
        let m = t.add(Variable::int_parameter("m", 0, 0, 5, ""));
        let flag = t.add(Variable::bool_parameter("flag", false, ""));
        GainRefs {
            u,
            y,
            p,
            q,
            n,
            m,
            flag,
        }
    }
    fn build(r: &GainRefs, v: &Values, _w: &mut Vec<String>) -> Result<Self, String> {
        let (p, q, n, flag) = (v.r(r.p), v.r(r.q), v.i(r.n), v.b(r.flag));
        Ok(Gains {
            q,
            y2: p * q,
            y3: if n == 3 { q } else { 0.0 },
            y4: if flag { 1.0 } else { 0.0 },
            y5: f64::from(n),
            y6: if v.i(r.m) >= 3 { 1.0 } else { 0.0 },
            r: *r,
        })
    }
    fn initial_state(&self, _t: f64, _v: &Values, x: &mut [f64]) {
        x[0] = 0.0;
    }
    fn eval<S: Scalar>(&self, p: &mut Point<'_, S>) {
        let u = p.input(self.r.u);
        let (_, dx) = p.x_dx();
        dx[0] = S::from(0.0);
        let [y1, y2, y3, y4, y5, y6] = self.r.y;
        p.output(y1, u * self.q);
        let rest = [
            (y2, self.y2),
            (y3, self.y3),
            (y4, self.y4),
            (y5, self.y5),
            (y6, self.y6),
        ];
        for (y, v) in rest {
            p.output(y, S::from(v));
        }
    }
}

#[test]
fn the_probe_finds_gains_that_show_only_off_the_defaults() {
    let info = fmu_core::described_model::<Gains>();
    assert!(info.initial_knowns.is_some(), "the probe gave up");
    assert_eq!(deps(&info, "y1"), set(&["q", "u"]));
    assert_eq!(deps(&info, "y2"), set(&["p", "q"]));
    assert_eq!(deps(&info, "y3"), set(&["n", "q"]));
    assert_eq!(deps(&info, "y4"), set(&["flag"]));
    assert_eq!(deps(&info, "y5"), set(&["n"]));
    // Neither m's default 0 nor its largest 5 moved by one changes y6: every value is tried.
    assert_eq!(deps(&info, "y6"), set(&["m"]));
}

/// y = b where a = 0, else 0 (a switch a that hides b once on), with a = b = 0 by default:
/// moving both off 0 hides b, moving neither hides a; only b alone (a point beyond the
/// first three) shows that y moves with a. The probe then declares the safe superset,
/// the knowns a and b.
struct Gate {
    a: f64,
    b: f64,
    r: GateRefs,
}

#[derive(Clone, Copy)]
struct GateRefs {
    y: RealRef,
    a: RealRef,
    b: RealRef,
}

impl Model for Gate {
    type Refs = GateRefs;
    const ABOUT: About = about("gate");
    fn declare(t: &mut Table) -> GateRefs {
        let x = t.add(Variable::state("x", ""));
        t.add(Variable::derivative("der(x)", x, ""));
        let y = t.add(Variable::output("y", "").without_states());
        let a = t.add(Variable::parameter("a", 0.0, ""));
        let b = t.add(Variable::parameter("b", 0.0, ""));
        GateRefs { y, a, b }
    }
    fn build(r: &GateRefs, v: &Values, _w: &mut Vec<String>) -> Result<Self, String> {
        Ok(Gate {
            a: v.r(r.a),
            b: v.r(r.b),
            r: *r,
        })
    }
    fn initial_state(&self, _t: f64, _v: &Values, x: &mut [f64]) {
        x[0] = 0.0;
    }
    fn eval<S: Scalar>(&self, p: &mut Point<'_, S>) {
        let (_, dx) = p.x_dx();
        dx[0] = S::from(0.0);
        let y = if self.a == 0.0 { self.b } else { 0.0 };
        p.output(self.r.y, S::from(y));
    }
}

#[test]
fn where_the_first_points_miss_a_dependency_the_probe_declares_the_superset() {
    let info = fmu_core::described_model::<Gate>();
    assert!(info.initial_knowns.is_none(), "the probe did not give up");
    assert_eq!(deps(&info, "y"), set(&["a", "b"]));
}
