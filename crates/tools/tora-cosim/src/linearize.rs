//! Linearisation of the plant, the controller and their closed loop from the FMUs'
//! exact directional derivatives (fmi2GetDirectionalDerivative through the C ABI, Model
//! Exchange), at an operating point: by default the undisturbed equilibrium for r,
//! reached by co-simulating the loop with the disturbance switched off.

use crate::{Fmus, Loop, Options, Set, apply, check};
use core::ops::ControlFlow;
use fmi2_host::{Causality, Fmu, Instance, Kind};
use nalgebra::DMatrix;

/// A, B, C, D of one FMU at a point: states x, Real inputs u, Real outputs y.
#[derive(Debug, Clone)]
pub struct Abcd {
    pub states: Vec<String>,
    pub inputs: Vec<String>,
    pub outputs: Vec<String>,
    /// The outputs' values at the point.
    pub y: Vec<f64>,
    pub a: DMatrix<f64>,
    pub b: DMatrix<f64>,
    pub c: DMatrix<f64>,
    pub d: DMatrix<f64>,
}

/// The linearised closed loop: its states (plant x1..x4 and the controller's active
/// states), A, B, C, D from r to y, and the eigenvalues of A.
#[derive(Debug, Clone)]
pub struct ClosedLoopLin {
    pub states: Vec<String>,
    /// x' = A x + B r, y = C x + D r: input the reference r, output y = x3.
    pub a: DMatrix<f64>,
    pub b: DMatrix<f64>,
    pub c: DMatrix<f64>,
    pub d: DMatrix<f64>,
    pub eigenvalues: Vec<(f64, f64)>,
}

fn name_of(fmu: &Fmu, vr: u32) -> String {
    fmu.desc
        .variables
        .iter()
        .find(|v| v.value_reference == vr && v.real.is_some())
        .map_or(format!("#{vr}"), |v| v.name.clone())
}

/// The Jacobian of `unknowns` with respect to `knowns`, one directional derivative per
/// known (unit seeds).
fn jacobian(i: &Instance<'_>, unknowns: &[u32], knowns: &[u32]) -> Result<DMatrix<f64>, String> {
    let mut m = DMatrix::zeros(unknowns.len(), knowns.len());
    let mut col = vec![0.0; unknowns.len()];
    for k in 0..knowns.len() {
        // SAFETY: valid handle and arrays of the given lengths.
        let s = unsafe {
            i.fmu.lib.fmi2GetDirectionalDerivative(
                i.c,
                unknowns.as_ptr(),
                unknowns.len(),
                knowns[k..].as_ptr(),
                1,
                [1.0].as_ptr(),
                col.as_mut_ptr(),
            )
        };
        check(i, "fmi2GetDirectionalDerivative", s)?;
        m.set_column(k, &nalgebra::DVector::from_column_slice(&col));
    }
    Ok(m)
}

/// A, B, C, D of `fmu` in Model Exchange at states `x` and inputs `u` (by value
/// reference), after applying `sets` (typed settings of this FMU).
pub fn abcd(fmu: &Fmu, sets: &[Set], x: &[f64], u: &[(u32, f64)]) -> Result<Abcd, String> {
    let i = fmu
        .instantiate("linearize", Kind::ModelExchange, false)
        .map_err(|e| e.0)?;
    check(&i, "fmi2SetupExperiment", i.setup(None, 0.0, None))?;
    for s in sets {
        let (call, status) = apply(&i, s);
        check(&i, &format!("{call}({} = {:?})", s.name, s.value), status)?;
    }
    check(&i, "fmi2EnterInitializationMode", i.enter_init())?;
    check(&i, "fmi2ExitInitializationMode", i.exit_init())?;
    // SAFETY: valid handle and an array of the FMU's number of states.
    unsafe {
        check(
            &i,
            "fmi2EnterContinuousTimeMode",
            fmu.lib.fmi2EnterContinuousTimeMode(i.c),
        )?;
        let s = fmu.lib.fmi2SetContinuousStates(i.c, x.as_ptr(), x.len());
        check(&i, "fmi2SetContinuousStates", s)?;
    }
    for (vr, v) in u {
        check(&i, "fmi2SetReal", i.set_real(&[*vr], &[*v]))?;
    }
    let xs: Vec<u32> = fmu.desc.states.iter().map(|s| s.0).collect();
    let dxs: Vec<u32> = fmu.desc.states.iter().map(|s| s.1).collect();
    let (ins, outs) = (
        fmu.desc.reals(Causality::Input),
        fmu.desc.reals(Causality::Output),
    );
    let mut y = vec![0.0; outs.len()];
    check(&i, "fmi2GetReal", i.get_real(&outs, &mut y))?;
    let lin = Abcd {
        y,
        states: xs.iter().map(|v| name_of(fmu, *v)).collect(),
        inputs: ins.iter().map(|v| name_of(fmu, *v)).collect(),
        outputs: outs.iter().map(|v| name_of(fmu, *v)).collect(),
        a: jacobian(&i, &dxs, &xs)?,
        b: jacobian(&i, &dxs, &ins)?,
        c: jacobian(&i, &outs, &xs)?,
        d: jacobian(&i, &outs, &ins)?,
    };
    let _ = i.terminate();
    Ok(lin)
}

/// The operating point: co-simulate the loop with `sets` for `settle` time units at
/// step `h`; returns the plant's and the controller's states there.
pub fn settle(
    plant: &Fmu,
    ctrl: &Fmu,
    sets: &[Set],
    settle: f64,
    h: f64,
) -> Result<(Vec<f64>, Vec<f64>), String> {
    let opts = Options {
        tol: Some(1e-10),
        derivatives: true,
        ..Options::default()
    };
    let mut lp = Loop::new(&crate::system(), Fmus { plant, ctrl }, sets, opts)?;
    let n = (settle / h).round() as u64;
    // n steps, to t = n h, where the states are read.
    lp.run(h, n, |_, _| ControlFlow::Continue(()))?;
    let read = |fmu: &Fmu, i: &Instance<'_>| -> Result<Vec<f64>, String> {
        let vrs: Vec<u32> = fmu.desc.states.iter().map(|s| s.0).collect();
        let mut x = vec![0.0; vrs.len()];
        check(i, "fmi2GetReal", i.get_real(&vrs, &mut x))?;
        Ok(x)
    };
    Ok((read(plant, &lp.plant)?, read(ctrl, &lp.ctrl)?))
}

/// Connect the two linearisations as the loop does (plant x1..x4 -> controller inputs
/// x1..x4, controller u -> plant u; r and F_ext held) and keep the states that take part:
/// the plant's x1..x4 (the exosystem is autonomous and off) and the controller states that
/// are not frozen (a zero row and a zero column: unused frequency slots).
pub fn close_loop(p: &Abcd, c: &Abcd) -> Result<ClosedLoopLin, String> {
    let pos = |v: &[String], n: &str| {
        v.iter()
            .position(|s| s == n)
            .ok_or(format!("no variable {n} in the linearisation"))
    };
    let (np, nc) = (p.states.len(), c.states.len());
    // The connections as the system declares them: plant outputs to controller inputs,
    // and the one controller output back to the plant.
    let system = crate::system();
    let [(c_out, p_in)] = system.between(crate::CTRL, crate::PLANT)[..] else {
        return Err("the linearised loop needs exactly one controller output to the plant".into());
    };
    let (p_u, c_u) = (pos(&p.inputs, p_in)?, pos(&c.outputs, c_out)?);
    let mut px = Vec::new();
    let mut cx = Vec::new();
    for (out, input) in system.between(crate::PLANT, crate::CTRL) {
        px.push(pos(&p.outputs, out)?);
        cx.push(pos(&c.inputs, input)?);
    }
    // x_c' = A_c z + B_c[:, x] C_p[x, :] x_p ;  u = C_c[u, :] z + D_c[u, x] C_p[x, :] x_p.
    let n = np + nc;
    let mut a = DMatrix::zeros(n, n);
    for r in 0..np {
        for k in 0..np {
            let mut v = p.a[(r, k)];
            for (pj, cj) in px.iter().zip(&cx) {
                v += p.b[(r, p_u)] * c.d[(c_u, *cj)] * p.c[(*pj, k)];
            }
            a[(r, k)] = v;
        }
        for k in 0..nc {
            a[(r, np + k)] = p.b[(r, p_u)] * c.c[(c_u, k)];
        }
    }
    for r in 0..nc {
        for k in 0..np {
            a[(np + r, k)] = (px.iter().zip(&cx))
                .map(|(pj, cj)| c.b[(r, *cj)] * p.c[(*pj, k)])
                .sum();
        }
        for k in 0..nc {
            a[(np + r, np + k)] = c.a[(r, k)];
        }
    }
    let keep: Vec<usize> = (0..n)
        .filter(|&i| {
            if i < np {
                i < 4
            } else {
                a.row(i).iter().any(|v| *v != 0.0) || a.column(i).iter().any(|v| *v != 0.0)
            }
        })
        .collect();
    let ar = DMatrix::from_fn(keep.len(), keep.len(), |r, k| a[(keep[r], keep[k])]);
    // The reference enters through the controller: its B column and the feedthrough to u;
    // y = x3 leaves the plant through its C row (no feedthrough from r to y).
    let c_r = pos(&c.inputs, "r")?;
    let p_y = pos(&p.outputs, "y")?;
    let b_full: Vec<f64> = (0..n)
        .map(|i| {
            if i < np {
                p.b[(i, p_u)] * c.d[(c_u, c_r)]
            } else {
                c.b[(i - np, c_r)]
            }
        })
        .collect();
    let br = DMatrix::from_fn(keep.len(), 1, |r, _| b_full[keep[r]]);
    let cr = DMatrix::from_fn(1, keep.len(), |_, k| {
        if keep[k] < np {
            p.c[(p_y, keep[k])]
        } else {
            0.0
        }
    });
    let dr = DMatrix::from_element(1, 1, p.d[(p_y, p_u)] * c.d[(c_u, c_r)]);
    let names = keep
        .iter()
        .map(|&i| {
            if i < np {
                format!("plant.{}", p.states[i])
            } else {
                format!("ctrl.{}", c.states[i - np])
            }
        })
        .collect();
    let mut eig: Vec<(f64, f64)> = ar
        .complex_eigenvalues()
        .iter()
        .map(|z| (z.re, z.im))
        .collect();
    eig.sort_by(|x, y| y.0.total_cmp(&x.0).then(x.1.total_cmp(&y.1)));
    Ok(ClosedLoopLin {
        states: names,
        a: ar,
        b: br,
        c: cr,
        d: dr,
        eigenvalues: eig,
    })
}
