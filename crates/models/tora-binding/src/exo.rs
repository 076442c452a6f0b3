//! The disturbance exosystem's pieces (Assumption 2): tora_plant and rtac_plant declare
//! and build it alike, in the paper's normalized units or scaled to SI, and hand its
//! exact flow to the layer through the same functions.

use fmu_core::{IntegerRef, RealRef, StateBlock, Table, Unit, Values, Variable, units};
use tora_fmu::MAX_FREQ;
use tora_fmu::plant::Exosystem;

/// The value references of the exosystem's parameters and states.
#[derive(Debug, Clone, Copy)]
pub struct ExoRefs {
    pub bias: RealRef,
    pub omega: [RealRef; MAX_FREQ],
    pub amp: [RealRef; MAX_FREQ],
    pub phase: [RealRef; MAX_FREQ],
    /// The states w (Assumption 2's canonical form).
    pub w: [RealRef; Exosystem::N_STATES],
    pub w_block: StateBlock<{ Exosystem::N_STATES }>,
    /// Integer.
    pub n_freq: IntegerRef,
}

/// The FMU's units of the exosystem: frequencies are the paper's times `omega_scale`,
/// forces the paper's divided by `force_scale`, in `force_unit` (none: normalized).
pub struct ExoUnits {
    pub omega_scale: f64,
    pub force_scale: f64,
    pub force_unit: Option<Unit>,
}

impl ExoRefs {
    /// Declare, in this order: bias, omega, amp, phase (the paper's case-1 disturbance in
    /// the FMU's units), the states w with their derivatives, and n_freq.
    pub fn declare(t: &mut Table, u: &ExoUnits) -> ExoRefs {
        let bias = t.add(
            Variable::parameter("bias", 0.0, "constant part of the disturbance force")
                .unit_if(u.force_unit),
        );
        let mut d = Exosystem::default();
        for i in 0..MAX_FREQ {
            d.omega[i] *= u.omega_scale;
            d.amp[i] /= u.force_scale;
        }
        let omega: [RealRef; MAX_FREQ] = t.array(|i| {
            Variable::parameter(
                format!("omega[{}]", i + 1),
                d.omega[i],
                &format!("frequency {} of F_d", i + 1),
            )
            .min(0.0)
            .unit(units::RAD_PER_S)
        });
        let amp: [RealRef; MAX_FREQ] = t.array(|i| {
            Variable::parameter(
                format!("amp[{}]", i + 1),
                d.amp[i],
                &format!("amplitude {} of F_d", i + 1),
            )
            .min(0.0)
            .unit_if(u.force_unit)
        });
        let phase: [RealRef; MAX_FREQ] = t.array(|i| {
            Variable::parameter(
                format!("phase[{}]", i + 1),
                d.phase[i],
                &format!("phase {} of F_d", i + 1),
            )
            .unit(units::RAD)
        });
        // Nominals at the default parameters (the layer gives the built model's: |bias| and
        // amp_i, NOTES.md item 11's scales).
        let mut nominal = [1.0; Exosystem::N_STATES];
        d.nominals(&mut nominal);
        let w: [RealRef; Exosystem::N_STATES] = t.array(|k| {
            let what = if k == 0 {
                "bias state".to_string()
            } else {
                format!("state {} of frequency {}", 2 - k % 2, k.div_ceil(2))
            };
            let s = Variable::state(format!("w[{}]", k + 1), &format!("exosystem {what}"))
                .unit_if(u.force_unit);
            if nominal[k] != 1.0 {
                s.nominal(nominal[k])
            } else {
                s
            }
        });
        let w_block = t.states(w);
        let n_freq = t.add(Variable::int_parameter(
            "n_freq",
            1,
            0,
            MAX_FREQ as i32,
            "number of active disturbance frequencies",
        ));
        ExoRefs {
            bias,
            omega,
            amp,
            phase,
            w,
            w_block,
            n_freq,
        }
    }

    /// The exosystem of the values, checked (Assumption 2), or why not.
    pub fn exosystem(&self, v: &Values) -> Result<Exosystem, String> {
        Exosystem::from_parts(
            v.r(self.bias),
            v.i(self.n_freq),
            self.omega.map(|vr| v.r(vr)),
            self.amp.map(|vr| v.r(vr)),
            self.phase.map(|vr| v.r(vr)),
        )
        .map_err(|e| e.to_string())
    }
}

/// The `Model` functions of the exosystem's states, from `|s| (exosystem, state range)`
/// of the FMU `s`: exact in Co-Simulation, its flow, its stages and its nominals.
#[macro_export]
macro_rules! forward_to_exosystem {
    (|$s:ident| ($exo:expr, $w:expr)) => {
        /// The exosystem is linear with a known flow: exact in Co-Simulation (no drift of
        /// F_d's amplitude or phase at any step or tolerance).
        fn exact_states(&self, exact: &mut [bool]) {
            let $s = self;
            for e in exact.get_mut($w).into_iter().flatten() {
                *e = true;
            }
        }

        fn exact_flow(&self, t: f64, x: &mut [f64]) {
            let $s = self;
            if let Some(w) = x.get_mut($w) {
                $exo.state_at(t, w);
            }
        }

        /// A stage's derivatives read the exosystem only through F_d: its terms rotated
        /// back from the step's end.
        fn exact_stage(&self, t: f64, (t1, x1): (f64, &[f64]), x: &mut [f64]) {
            let $s = self;
            let w = $w;
            if let (Some(w1), Some(w)) = (x1.get(w.clone()), x.get_mut(w)) {
                $exo.output_states_from(t, (t1, w1), w);
            }
        }

        fn nominals(&self, nominal: &mut [f64]) {
            let $s = self;
            if let Some(w) = nominal.get_mut($w) {
                $exo.nominals(w);
            }
        }
    };
}
