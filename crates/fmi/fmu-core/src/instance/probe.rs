//! Which knowns each initial unknown depends on, read from the model itself, for
//! ModelStructure's InitialUnknowns (FMI 2.0 section 2.2.8, FMI 3.0 section 2.4.8). An
//! importer that builds its initialization problem from the declared dependencies
//! (OMSimulator) needs the inputs exact, or it sees algebraic loops the equations do not
//! have; declaring the parameters exactly tells it what a parameter change recomputes.
//!
//! The table cannot say which parameter enters which initial value (a parameter enters the
//! model's build: a controller's design, an exosystem's initial state), so the instance is
//! asked: in Initialization Mode, at a few generic points, the derivative of every initial
//! unknown along every input (exact: dual numbers) and the change of every unknown when a
//! parameter changes. A dependency is declared where any point shows one. A parameter that
//! does not enter the computation of an unknown leaves it bitwise unchanged, so no rounding
//! noise adds a dependency; the generic points (every Real parameter moved off its default,
//! zeros included, every Integer at its largest declared value in one of them, every
//! value of a small Integer range and both of a Boolean tried) keep a dependency from vanishing by accident (a sin(x3) at x3 = 0, an
//! unused frequency slot, noise switched off). Where the model cannot be probed (no exact
//! derivatives, a default point that does not build, points beyond the first few that find
//! more) the declaration falls back to the superset.

use super::{FmuType, Instance};
use crate::logging::{Category, Logger, Sink};
use crate::model::Factory;
use crate::state::{Dialect, State, Status};
use crate::variables::{ModelInfo, VarKind};

/// The names of no FMI version: the probe's messages go nowhere.
static PROBE: Dialect = Dialect {
    standard: "FMI",
    last_successful_time: "lastSuccessfulTime",
    exit_initialization: "ExitInitializationMode",
    directional_flag: "providesDirectionalDerivative",
    discard_restores: true,
};

struct Quiet;

impl Sink for Quiet {
    fn emit(&self, _status: Status, _category: Category, _msg: &str) {}
}

/// How the knowns are moved off their defaults at one probe point.
#[derive(Clone, Copy)]
struct Point {
    /// The relative move of Real knowns (the absolute move of a zero one).
    step: f64,
    zeros: Zeros,
    /// Integers at their largest declared value (else their default plus one).
    discrete: bool,
}

/// Which Real parameters whose default is 0 are moved: zero often means off (no limit, no
/// noise, continuous time), and one switched on can hide another's effect (a torque
/// limit saturates the output the noise would move), so each is also switched on alone.
#[derive(Clone, Copy, PartialEq)]
enum Zeros {
    None,
    All,
    Only(usize),
}

/// How many of [`points`] come first; the others check that they found everything.
const CORE_POINTS: usize = 3;

/// The probe points: the defaults moved; every zero switched on with the Integers at their
/// largest; the Integers at their largest; then, to check, two more moves of the
/// defaults and each zero parameter alone.
fn points(info: &ModelInfo, knowns: &[usize]) -> Vec<Point> {
    let mut out = vec![
        Point {
            step: 0.0137,
            zeros: Zeros::None,
            discrete: false,
        },
        Point {
            step: 0.0219,
            zeros: Zeros::All,
            discrete: true,
        },
        Point {
            step: 0.0173,
            zeros: Zeros::None,
            discrete: true,
        },
        Point {
            step: 0.0291,
            zeros: Zeros::None,
            discrete: false,
        },
        Point {
            step: 0.0347,
            zeros: Zeros::All,
            discrete: true,
        },
    ];
    for k in knowns {
        let zero_parameter = info.variables.get(*k).is_some_and(|v| {
            v.causality != crate::variables::Causality::Input
                && matches!(v.kind, VarKind::Real { start, .. } if start.unwrap_or(0.0) == 0.0)
        });
        if zero_parameter {
            out.push(Point {
                step: 0.0137,
                zeros: Zeros::Only(*k),
                discrete: false,
            });
        }
    }
    out
}

/// The knowns each initial unknown of the model of `factory` depends on, as (unknown,
/// knowns) variable indices in table order, or None where the model cannot be probed.
pub fn probe_initial_dependencies(
    factory: &'static dyn Factory,
    info: &ModelInfo,
) -> Option<Vec<(usize, Vec<usize>)>> {
    if !info.exact_derivatives {
        return None;
    }
    let unknowns = info.initial_unknowns();
    let knowns = info.initial_knowns();
    let real = |i: &usize| info.variables.get(*i).is_some_and(|v| v.is_real());
    if !unknowns.iter().all(real) {
        return None;
    }
    let mut found: Vec<Vec<bool>> = vec![vec![false; knowns.len()]; unknowns.len()];
    let mut first = None;
    let all = points(info, &knowns);
    for (n, point) in all.iter().enumerate() {
        let mut inst = Instance::new(
            factory,
            FmuType::CoSimulation,
            "",
            &PROBE,
            Logger::new(Box::new(Quiet), false),
        );
        let ok = inst.probe_point(info, &unknowns, &knowns, *point, &mut found);
        // The first point (the defaults, moved a little) must have worked: the others
        // alone might miss what the defaults use.
        if n == 0 && !ok {
            return None;
        }
        if n + 1 == CORE_POINTS {
            first = Some(found.clone());
        }
    }
    // Converged: the points beyond the first three found no dependency those had not.
    // Else the model's knowns gate each other in ways a few points cannot settle (a
    // controller whose initial output moves with a gain, or an input, only once some
    // switch is on), and the safe superset is declared.
    if first.as_ref() != Some(&found) {
        return None;
    }
    Some(
        unknowns
            .iter()
            .zip(&found)
            .map(|(u, row)| {
                let deps = (knowns.iter().zip(row))
                    .filter(|(_, on)| **on)
                    .map(|(k, _)| *k)
                    .collect();
                (*u, deps)
            })
            .collect(),
    )
}

impl Instance {
    /// Move the knowns as `point` says, enter Initialization Mode and mark in `found` the
    /// knowns each unknown moves with; false (and `found` untouched) if this point does not
    /// build or a query fails.
    fn probe_point(
        &mut self,
        info: &ModelInfo,
        unknowns: &[usize],
        knowns: &[usize],
        point: Point,
        found: &mut [Vec<bool>],
    ) -> bool {
        if self.setup_experiment(None, 0.0, None) != Status::Ok {
            return false;
        }
        let var = |i: usize| info.variables.get(i);
        for (n, k) in knowns.iter().enumerate() {
            let Some(v) = var(*k) else { return false };
            // A different move per known, so that no two cancel by symmetry.
            let step = point.step * (1.0 + 0.37 * (n % 7) as f64);
            match v.kind {
                VarKind::Real { start, .. } => {
                    let s = start.unwrap_or(0.0);
                    // Inputs always (a zero input hides every gain it meets), a zero
                    // parameter only where the point's `zeros` says (zero often means off: no limit,
                    // no noise, continuous time, and moving it can hide other dependencies).
                    let input = v.causality == crate::variables::Causality::Input;
                    let moved_here = match point.zeros {
                        Zeros::None => false,
                        Zeros::All => true,
                        Zeros::Only(z) => z == *k,
                    };
                    if s == 0.0 && !moved_here && !input {
                        continue;
                    }
                    let moved = if s == 0.0 { step } else { s * (1.0 + step) };
                    // The other side where this one is refused (a bound, a design rule).
                    if self.set_real(&[v.vr], &[moved]) != Status::Ok {
                        let other = if s == 0.0 { -step } else { s * (1.0 - step) };
                        let _ = self.set_real(&[v.vr], &[other]);
                    }
                }
                VarKind::Integer { start, max, .. } if point.discrete => {
                    let s = start.unwrap_or(0);
                    let up = max.unwrap_or(s.saturating_add(1));
                    if self.set_integer(&[v.vr], &[up]) != Status::Ok {
                        let _ = self.set_integer(&[v.vr], &[s.saturating_sub(1)]);
                    }
                }
                _ => {}
            }
        }
        self.set_state(State::InitializationMode);
        if self.enter_initialization_mode() != Status::Ok {
            return false;
        }
        let uvrs: Vec<u32> = unknowns
            .iter()
            .filter_map(|i| var(*i))
            .map(|v| v.vr)
            .collect();
        let mut base = vec![0.0; uvrs.len()];
        if self.get_real(&uvrs, &mut base) != Status::Ok {
            return false;
        }
        let mut marks = vec![vec![false; knowns.len()]; unknowns.len()];
        let mut d = vec![0.0; uvrs.len()];
        for (j, k) in knowns.iter().enumerate() {
            let Some(v) = var(*k) else { return false };
            let input = v.causality == crate::variables::Causality::Input;
            let moved = match v.kind {
                VarKind::Real { .. } if input => {
                    if self.get_directional_derivative(&uvrs, &[v.vr], &[1.0], &mut d) != Status::Ok
                    {
                        return false;
                    }
                    d.iter().map(|x| *x != 0.0).collect::<Vec<_>>()
                }
                _ => match self.changed_by_parameter(v, &uvrs, &base) {
                    Some(m) => m,
                    None => return false,
                },
            };
            for (row, m) in marks.iter_mut().zip(moved) {
                if let Some(cell) = row.get_mut(j) {
                    *cell |= m;
                }
            }
        }
        for (row, m) in found.iter_mut().zip(marks) {
            for (cell, x) in row.iter_mut().zip(m) {
                *cell |= x;
            }
        }
        true
    }

    /// Which unknowns change (bitwise) when the parameter `v` changes; the value is put
    /// back. A Real parameter moves by 1e-3 relative (absolute from 0) to one side or the
    /// other: the set and the rebuild are deterministic, so a changed bit is a dependency
    /// (the parameter columns of the directional derivative are differences that can show
    /// an ulp of the rebuild's rounding). None if the value cannot be read or put back.
    fn changed_by_parameter(
        &mut self,
        v: &crate::variables::Variable,
        uvrs: &[u32],
        base: &[f64],
    ) -> Option<Vec<bool>> {
        // What changed, after a change the model accepted; a value it refuses (a build
        // that fails) shows nothing, a panic (a model's injected fault) everything.
        let read = |this: &mut Self| -> Vec<bool> {
            let mut y = vec![0.0; uvrs.len()];
            // Caught and kept off stderr, as inside any FMI call.
            crate::boundary::install_quiet_panic_hook();
            let got = crate::boundary::contained(|| this.get_real(uvrs, &mut y));
            match got {
                Ok(Status::Ok) => (y.iter().zip(base))
                    .map(|(a, b)| a.to_bits() != b.to_bits())
                    .collect(),
                Ok(_) => vec![false; uvrs.len()],
                Err(_) => vec![true; uvrs.len()],
            }
        };
        match v.kind {
            VarKind::Real { .. } => {
                let mut now = [0.0];
                (self.get_real(&[v.vr], &mut now) == Status::Ok).then_some(())?;
                let [s] = now;
                let d = if s == 0.0 { 1e-3 } else { 1e-3 * s.abs() };
                let out = if self.set_real(&[v.vr], &[s + d]) == Status::Ok
                    || self.set_real(&[v.vr], &[s - d]) == Status::Ok
                {
                    read(self)
                } else {
                    vec![false; uvrs.len()]
                };
                (self.set_real(&[v.vr], &[s]) == Status::Ok).then_some(())?;
                Some(out)
            }
            VarKind::Integer { min, max, .. } => {
                let mut now = [0];
                (self.get_integer(&[v.vr], &mut now) == Status::Ok).then_some(())?;
                let [s] = now;
                // Every value of a small range (a count of active slots changes each slot
                // at a different value), else one either side.
                let tried: Vec<i32> = match (min, max) {
                    (Some(lo), Some(hi)) if hi.saturating_sub(lo) <= 32 => (lo..=hi).collect(),
                    _ => vec![s.saturating_add(1), s.saturating_sub(1)],
                };
                let mut out = vec![false; uvrs.len()];
                for x in tried.into_iter().filter(|x| *x != s) {
                    if self.set_integer(&[v.vr], &[x]) == Status::Ok {
                        for (o, m) in out.iter_mut().zip(read(self)) {
                            *o |= m;
                        }
                    }
                }
                (self.set_integer(&[v.vr], &[s]) == Status::Ok).then_some(())?;
                Some(out)
            }
            VarKind::Boolean { .. } => {
                let mut now = [false];
                (self.get_boolean(&[v.vr], &mut now) == Status::Ok).then_some(())?;
                let [s] = now;
                let out = if self.set_boolean(&[v.vr], &[!s]) == Status::Ok {
                    read(self)
                } else {
                    vec![false; uvrs.len()]
                };
                (self.set_boolean(&[v.vr], &[s]) == Status::Ok).then_some(())?;
                Some(out)
            }
        }
    }
}
