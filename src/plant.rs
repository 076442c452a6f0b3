//! The TORA / RTAC plant, eqs. (RTACmodel1)-(RTACmodel4), driven by the disturbance
//! exosystem of Assumption 2, eq. (RTACdisturbance), in the canonical form of NOTES.md
//! item 11.

use crate::{MAX_FREQ, ParamError, Scalar, c, check_freqs, gamma_of_cos};

/// The disturbance exosystem w' = S w, F_d = C_d^T w in canonical coordinates
/// (NOTES.md item 11): a bias state with zero dynamics, then for each frequency a 2x2
/// block omega_i [[0, 1], [-1, 0]], C_d = [1, 1, 0, 1, 0, ...].
#[derive(Debug, Clone, PartialEq)]
pub struct Exosystem {
    pub bias: f64,
    pub n_freq: usize,
    pub omega: [f64; MAX_FREQ],
    pub amp: [f64; MAX_FREQ],
    pub phase: [f64; MAX_FREQ],
}

impl Default for Exosystem {
    /// The paper's case 1: S = [[0, 2], [-2, 0]], w(0) = [0, 0.02], i.e. 0.02 sin 2t.
    fn default() -> Self {
        let mut omega = [0.0; MAX_FREQ];
        let mut amp = [0.0; MAX_FREQ];
        omega[0] = 2.0;
        amp[0] = 0.02;
        Exosystem {
            bias: 0.0,
            n_freq: 1,
            omega,
            amp,
            phase: [0.0; MAX_FREQ],
        }
    }
}

impl Exosystem {
    /// Number of exosystem states: the bias and two per frequency slot.
    pub const N_STATES: usize = 1 + 2 * MAX_FREQ;

    /// The exosystem of the given parameters (the FMUs' bias, n_freq, omega, amp, phase),
    /// validated; the error names the culprit.
    pub fn from_parts(
        bias: f64,
        n_freq: i32,
        omega: [f64; MAX_FREQ],
        amp: [f64; MAX_FREQ],
        phase: [f64; MAX_FREQ],
    ) -> Result<Self, ParamError> {
        let n = usize::try_from(n_freq).map_err(|_| {
            ParamError::new("n_freq", n_freq, format!("an integer in 0..{MAX_FREQ}"))
        })?;
        let e = Exosystem {
            bias,
            n_freq: n,
            omega,
            amp,
            phase,
        };
        e.validate()?;
        Ok(e)
    }

    /// The paper's case 2: omega = (2, 1.5), amplitudes 0.02 (NOTES.md item 11).
    pub fn paper_case2() -> Self {
        let mut e = Exosystem {
            n_freq: 2,
            ..Default::default()
        };
        e.omega[1] = 1.5;
        e.amp[1] = 0.02;
        e
    }

    pub fn validate(&self) -> Result<(), ParamError> {
        check_freqs(self.n_freq, &self.omega, "")?;
        if !self.bias.is_finite() {
            return Err(ParamError::new("bias", self.bias, "a finite number"));
        }
        for i in 0..self.n_freq {
            if !self.amp[i].is_finite() || self.amp[i] < 0.0 {
                return Err(ParamError::new(
                    format!("amp[{}]", i + 1),
                    self.amp[i],
                    "a finite amplitude >= 0",
                ));
            }
            if !self.phase[i].is_finite() {
                return Err(ParamError::new(
                    format!("phase[{}]", i + 1),
                    self.phase[i],
                    "a finite phase in rad",
                ));
            }
        }
        Ok(())
    }

    /// w(0) such that C_d^T w(t) = bias + sum amp_i sin(omega_i t + phase_i).
    pub fn initial_state(&self, w: &mut [f64]) {
        self.state_at(0.0, w);
    }

    /// The exact flow of w' = S w in absolute time: w[2i] = amp_i sin(omega_i t + phase_i),
    /// w[2i+1] = amp_i cos(omega_i t + phase_i), w[1] = bias (1-based as in the FMU).
    pub fn state_at(&self, t: f64, w: &mut [f64]) {
        w.fill(0.0);
        w[0] = self.bias;
        for i in 0..self.n_freq {
            let (s, c) = crate::trig::sin_cos(self.omega[i] * t + self.phase[i]);
            w[1 + 2 * i] = self.amp[i] * s;
            w[2 + 2 * i] = self.amp[i] * c;
        }
    }

    /// Of [`Exosystem::state_at`] at `t`, only what F_d = C_d^T w reads (w[1] and the sine
    /// components; the cosine components keep whatever they held), from the state `w1` at
    /// `t1` as [`Exosystem::state_at`] wrote it: each frequency's pair rotated by
    /// omega_i (t - t1), sin(theta1 + d) = sin(theta1) cos(d) + cos(theta1) sin(d). An
    /// integrator stage lies within its step of `t1`, where cos(d) and sin(d) are short
    /// series: no range reduction of omega_i t per stage, the result the same to rounding.
    pub fn output_states_from(&self, t: f64, (t1, w1): (f64, &[f64]), w: &mut [f64]) {
        w[0] = self.bias;
        for i in 0..self.n_freq {
            let (s, c) = small_sin_cos(self.omega[i] * (t - t1));
            w[1 + 2 * i] = w1[1 + 2 * i] * c + w1[2 + 2 * i] * s;
        }
    }

    /// The natural scale of each state: |bias| for the bias state, amp_i for the pair of
    /// frequency i, 1 where that is 0 (a state identically 0 needs no scale).
    pub fn nominals(&self, nominal: &mut [f64]) {
        let scale = |v: f64| if v.abs() > 0.0 { v.abs() } else { 1.0 };
        nominal.fill(1.0);
        nominal[0] = scale(self.bias);
        for i in 0..self.n_freq {
            nominal[1 + 2 * i] = scale(self.amp[i]);
            nominal[2 + 2 * i] = scale(self.amp[i]);
        }
    }

    /// w' = S w, eq. (RTACdisturbance); unused frequency slots stay frozen.
    pub fn derivatives<T: Scalar>(&self, w: &[T], dw: &mut [T]) {
        dw.fill(c(0.0));
        for i in 0..self.n_freq {
            let (s, co) = (w[1 + 2 * i], w[2 + 2 * i]);
            dw[1 + 2 * i] = co * self.omega[i];
            dw[2 + 2 * i] = s * -self.omega[i];
        }
    }

    /// F_d = C_d^T w, eq. (RTACdisturbance).
    pub fn output<T: Scalar>(&self, w: &[T]) -> T {
        let mut f = w[0];
        for i in 0..self.n_freq {
            f += w[1 + 2 * i];
        }
        f
    }

    /// The closed form bias + sum amp_i sin(omega_i t + phase_i), for tests.
    pub fn closed_form(&self, t: f64) -> f64 {
        (0..self.n_freq)
            .map(|i| self.amp[i] * (self.omega[i] * t + self.phase[i]).sin())
            .sum::<f64>()
            + self.bias
    }
}

/// (sin d, cos d): for |d| <= 0.1 by their Taylor series to d^9 and d^10 (the first terms
/// left out, d^11/11! and d^12/12!, are below 3e-19 |d| and 3e-21: under half an ulp),
/// else by the library.
#[inline]
pub fn small_sin_cos(d: f64) -> (f64, f64) {
    if d.abs() > 0.1 {
        return crate::trig::sin_cos(d);
    }
    let d2 = d * d;
    let s = d
        * (1.0
            + d2 * (-1.0 / 6.0
                + d2 * (1.0 / 120.0 + d2 * (-1.0 / 5040.0 + d2 * (1.0 / 362_880.0)))));
    let c = 1.0
        + d2 * (-0.5
            + d2 * (1.0 / 24.0
                + d2 * (-1.0 / 720.0 + d2 * (1.0 / 40_320.0 + d2 * (-1.0 / 3_628_800.0)))));
    (s, c)
}

/// The plant's parameters.
#[derive(Debug, Clone, PartialEq)]
pub struct PlantParams {
    pub eps: f64,
    pub x0: [f64; 4],
    pub exo: Exosystem,
}

impl Default for PlantParams {
    /// The paper's Section 4: eps = 0.2, x0 = 0, case 1 disturbance.
    fn default() -> Self {
        PlantParams {
            eps: 0.2,
            x0: [0.0; 4],
            exo: Exosystem::default(),
        }
    }
}

/// The TORA plant with its exosystem: state [x1, x2, x3, x4, w...].
#[derive(Debug, Clone, PartialEq)]
pub struct Plant {
    pub p: PlantParams,
}

impl Plant {
    pub const N_STATES: usize = 4 + Exosystem::N_STATES;

    /// Validate the parameters (eps in (0, 1), exosystem as in [`Exosystem::validate`]).
    pub fn new(p: PlantParams) -> Result<Self, ParamError> {
        if !(p.eps > 0.0 && p.eps < 1.0) {
            return Err(ParamError::new(
                "eps",
                p.eps,
                "the open interval (0, 1) (paper, after eq. RTACmodel4)",
            ));
        }
        for (i, v) in p.x0.iter().enumerate() {
            if !v.is_finite() {
                return Err(ParamError::new(
                    format!("x0[{}]", i + 1),
                    v,
                    "a finite number",
                ));
            }
        }
        p.exo.validate()?;
        Ok(Plant { p })
    }

    /// Clear `active[i]` for the states that never change: the bias state and the unused
    /// frequency slots of the exosystem.
    pub fn active_states(&self, active: &mut [bool]) {
        let used = 4 + 1 + 2 * self.p.exo.n_freq;
        for (i, a) in active.iter_mut().enumerate().take(Self::N_STATES) {
            *a = i < 4 || (5..used).contains(&i);
        }
    }

    pub fn initial_state(&self, x: &mut [f64]) {
        self.initial_state_at(0.0, x);
    }

    /// The state at start time `t0`: x0 for the cart and rotor, and the exosystem at its
    /// value in absolute time, so that F_d(t) = bias + sum amp_i sin(omega_i t + phase_i)
    /// from any start time.
    pub fn initial_state_at(&self, t0: f64, x: &mut [f64]) {
        x[..4].copy_from_slice(&self.p.x0);
        self.p.exo.state_at(t0, &mut x[4..Self::N_STATES]);
    }

    /// The exosystem states (all but x1..x4): their flow is known exactly.
    pub fn exosystem_states(&self) -> core::ops::Range<usize> {
        4..Self::N_STATES
    }

    /// The disturbance actually applied: exosystem output plus the external force.
    pub fn disturbance<T: Scalar>(&self, x: &[T], f_ext: T) -> T {
        self.p.exo.output(&x[4..Self::N_STATES]) + f_ext
    }

    /// Eqs. (RTACmodel1)-(RTACmodel4) and (RTACdisturbance): the full state derivative, in
    /// any scalar type (f64, or dual numbers for exact derivatives).
    pub fn derivatives<T: Scalar>(&self, x: &[T], u: T, f_ext: T, dx: &mut [T]) {
        let f_d = self.disturbance(x, f_ext);
        cart_derivatives(self.p.eps, x, u, f_d, dx);
        self.p
            .exo
            .derivatives(&x[4..Self::N_STATES], &mut dx[4..Self::N_STATES]);
    }
}

/// Eqs. (RTACmodel1)-(RTACmodel4): the cart and the rotor under torque u and force F_d.
#[inline]
pub fn cart_derivatives<T: Scalar>(eps: f64, x: &[T], u: T, f_d: T, dx: &mut [T]) {
    let (s3, c3) = crate::trig::sin_cos(x[2]);
    dx[0] = x[1];
    dx[1] = -x[0] + s3 * eps + f_d;
    dx[2] = x[3];
    dx[3] = u - gamma_of_cos(eps, c3) * f_d;
}

#[cfg(test)]
mod tests {
    use super::*;
    use ode::Dopri5;

    #[test]
    fn exosystem_keeps_amplitude_and_phase_over_1000s() {
        let mut exo = Exosystem::paper_case2();
        exo.phase[0] = 0.3;
        exo.n_freq = 3;
        exo.omega[2] = 0.37;
        exo.amp[2] = 1.3;
        exo.phase[2] = -1.0;
        let mut w = [0.0; Exosystem::N_STATES];
        exo.initial_state(&mut w);
        let mut s = Dopri5::new(w.len(), 1e-13, 1e-15);
        s.integrate(
            |_, w, dw| {
                exo.derivatives(w, dw);
                true
            },
            0.0,
            1000.0,
            &mut w,
        )
        .unwrap();
        let err = (exo.output(&w) - exo.closed_form(1000.0)).abs();
        assert!(err < 1e-9, "exosystem error after 1000 s: {err:e}");
    }

    #[test]
    fn small_sin_cos_is_the_library_to_rounding() {
        // Against the library's sin and cos on both sides of the switch at 0.1.
        for k in -2000..=2000 {
            let d = k as f64 * 1e-4 + 1e-7;
            let (s, c) = small_sin_cos(d);
            assert!(
                (s - d.sin()).abs() <= 2.0 * f64::EPSILON * d.abs(),
                "sin {d}"
            );
            assert!((c - d.cos()).abs() <= 2.0 * f64::EPSILON, "cos {d}");
        }
    }

    #[test]
    fn stage_values_from_the_end_of_the_step_are_the_closed_form() {
        // A rotation back from w(t1) gives the closed form at any t of the step, also for
        // steps too long for the series.
        let mut exo = Exosystem::paper_case2();
        exo.bias = 0.3;
        exo.phase[1] = -0.7;
        let (mut w1, mut w) = ([0.0; Exosystem::N_STATES], [0.0; Exosystem::N_STATES]);
        for (t1, h) in [(250.0, 0.01), (3.0, 0.5), (1e4, 2.0)] {
            exo.state_at(t1, &mut w1);
            for j in 0..=10 {
                let t = t1 - h * j as f64 / 10.0;
                exo.output_states_from(t, (t1, &w1), &mut w);
                let err = (exo.output(&w) - exo.closed_form(t)).abs();
                // sin(omega t) itself is only known to ~omega t ulp at t = 1e4.
                assert!(err < 4e-16 * t1.max(1.0), "t = {t}: {err:e}");
            }
        }
    }

    #[test]
    fn eps_zero_limit_is_a_forced_harmonic_oscillator() {
        // With eps = 0 (outside the FMU's range, but the equations allow it), x1'' + x1 = F_d.
        // F_d = A sin(w t), x(0) = 0: x1 = A/(1-w^2) (sin wt - w sin t).
        let plant = Plant {
            p: PlantParams {
                eps: 0.0,
                ..Default::default()
            },
        };
        let mut x = [0.0; Plant::N_STATES];
        plant.initial_state(&mut x);
        let mut s = Dopri5::new(x.len(), 1e-12, 1e-14);
        s.integrate(
            |_, x, dx| {
                plant.derivatives(x, 0.1, 0.0, dx);
                true
            },
            0.0,
            50.0,
            &mut x,
        )
        .unwrap();
        let (a, w, t) = (0.02, 2.0, 50.0f64);
        let x1 = a / (1.0 - w * w) * ((w * t).sin() - w * t.sin());
        assert!((x[0] - x1).abs() < 1e-9, "{} vs {x1}", x[0]);
        // The rotor is a double integrator of u = 0.1.
        assert!((x[2] - 0.05 * t * t).abs() < 1e-8);
    }

    #[test]
    fn parameters_are_checked_with_names() {
        let e = Plant::new(PlantParams {
            eps: 1.0,
            ..Default::default()
        })
        .unwrap_err();
        assert_eq!(e.name, "eps");
        assert!(e.to_string().contains("(0, 1)"), "{e}");
        let mut p = PlantParams::default();
        p.exo.n_freq = 9;
        assert_eq!(Plant::new(p).unwrap_err().name, "n_freq");
        let mut p = PlantParams::default();
        p.exo.omega[0] = f64::NAN;
        assert_eq!(Plant::new(p).unwrap_err().name, "omega[1]");
        let mut p = PlantParams::default();
        p.exo.amp[0] = -1.0;
        assert_eq!(Plant::new(p).unwrap_err().name, "amp[1]");
    }

    #[test]
    fn from_parts_keeps_the_parameters_and_accepts_a_zero_amplitude() {
        let (mut omega, mut amp, mut phase) = ([0.0; MAX_FREQ], [0.0; MAX_FREQ], [0.0; MAX_FREQ]);
        omega[..2].copy_from_slice(&[0.7, 3.1]);
        amp[..2].copy_from_slice(&[0.0, 0.4]);
        phase[..2].copy_from_slice(&[0.2, -1.1]);
        let e = Exosystem::from_parts(-0.05, 2, omega, amp, phase).unwrap();
        assert_eq!((e.bias, e.n_freq), (-0.05, 2));
        assert_eq!((e.omega, e.amp, e.phase), (omega, amp, phase));
        // F_d(t) = -0.05 + 0 sin(0.7 t + 0.2) + 0.4 sin(3.1 t - 1.1).
        let t = 1.9f64;
        assert!((e.closed_form(t) - (-0.05 + 0.4 * (3.1 * t - 1.1).sin())).abs() < 1e-16);
        let err = Exosystem::from_parts(0.0, -1, omega, amp, phase).unwrap_err();
        assert_eq!(err.name, "n_freq");
        amp[1] = -1e-300;
        assert_eq!(
            Exosystem::from_parts(0.0, 2, omega, amp, phase)
                .unwrap_err()
                .name,
            "amp[2]"
        );
    }

    #[test]
    fn case_2_is_two_sines_of_amplitude_0_02_at_2_and_1_5() {
        let e = Exosystem::paper_case2();
        for t in [0.3, 7.0, 41.5f64] {
            let want = 0.02 * (2.0 * t).sin() + 0.02 * (1.5 * t).sin();
            assert!((e.closed_form(t) - want).abs() < 1e-17, "t = {t}");
        }
    }

    #[test]
    fn at_max_freq_every_state_slot_is_used() {
        // The bias and MAX_FREQ = 8 sine/cosine pairs.
        assert_eq!(Exosystem::N_STATES, 17);
        assert_eq!(Plant::N_STATES, 21);
        let mut e = Exosystem {
            n_freq: MAX_FREQ,
            ..Default::default()
        };
        for i in 0..MAX_FREQ {
            (e.omega[i], e.amp[i], e.phase[i]) = (0.5 + i as f64, 0.01 * (i + 1) as f64, 0.1);
        }
        let mut w = vec![0.0; Exosystem::N_STATES];
        e.state_at(2.5, &mut w);
        assert!((e.output(&w) - e.closed_form(2.5)).abs() < 1e-15);
        // The last pair is frequency 8's: 0.08 (sin, cos)(7.5 * 2.5 + 0.1).
        let th = 7.5f64 * 2.5 + 0.1;
        assert!((w[15] - 0.08 * th.sin()).abs() < 1e-15 && (w[16] - 0.08 * th.cos()).abs() < 1e-15);
    }

    #[test]
    fn the_nominals_are_the_bias_and_amplitude_magnitudes_or_1() {
        let mut e = Exosystem {
            bias: -0.3,
            n_freq: 3,
            ..Default::default()
        };
        e.amp[..3].copy_from_slice(&[0.02, 0.0, 1.3]);
        let mut nominal = [7.0; Exosystem::N_STATES];
        e.nominals(&mut nominal);
        let mut want = [1.0; Exosystem::N_STATES];
        want[..7].copy_from_slice(&[0.3, 0.02, 0.02, 1.0, 1.0, 1.3, 1.3]);
        assert_eq!(nominal, want);
        e.bias = 0.0;
        e.nominals(&mut nominal);
        assert_eq!(nominal[0], 1.0);
    }

    #[test]
    fn active_states_are_the_cart_and_the_used_frequency_pairs() {
        let mut p = PlantParams {
            exo: Exosystem::paper_case2(),
            ..Default::default()
        };
        (p.exo.n_freq, p.exo.omega[2], p.exo.amp[2]) = (3, 0.5, 0.01);
        let plant = Plant::new(p).unwrap();
        let mut active = [true; Plant::N_STATES];
        plant.active_states(&mut active);
        // x1..x4, not the bias, the three pairs of omega = 2, 1.5, 0.5, none of the rest.
        let mut want = [false; Plant::N_STATES];
        for i in [0, 1, 2, 3, 5, 6, 7, 8, 9, 10] {
            want[i] = true;
        }
        assert_eq!(active, want);
    }

    #[test]
    fn the_disturbance_is_the_exosystem_output_plus_the_external_force() {
        let plant = Plant::new(PlantParams::default()).unwrap();
        let mut x = [0.0; Plant::N_STATES];
        plant.initial_state_at(0.4, &mut x);
        // F_d = 0.02 sin(0.8) + f_ext; it enters x2' = -x1 + eps sin x3 + F_d.
        let f = plant.disturbance(&x, 0.125);
        assert!((f - (0.02 * 0.8f64.sin() + 0.125)).abs() < 1e-16, "{f}");
        let mut dx = [0.0; Plant::N_STATES];
        plant.derivatives(&x, 0.0, 0.125, &mut dx);
        assert_eq!(dx[1], f);
    }

    #[test]
    fn small_cos_rounds_as_the_library_does_nearly_everywhere() {
        // The cosine series' last term, d^10/10!, is below a quarter of an ulp: it decides
        // the rounding. Of 20 001 points in [-0.1, 0.1], measured: 30 cosines differ from
        // libm's by an ulp (with that term's sign flipped: 912).
        let mut off = 0;
        for k in -10_000..=10_000 {
            let d = k as f64 * 1e-5 + 1e-8;
            off += usize::from(small_sin_cos(d).1 != libm::cos(d));
        }
        assert!(off <= 100, "{off} of 20 001 differ");
    }
}
