//! The physical RTAC (Bupp, Bernstein, Coppola 1998) in SI units, and the normalization
//! and state/input transformation that turn it into the paper's model (Wan, Bernstein,
//! Coppola 1996; the paper's section 2 "after normalization and transformation";
//! `../shared/RTAC-NOTES.md`). Every map is derived here from the equations and tested
//! against them (tests below), not taken on trust.

use crate::{ParamError, Scalar};

/// The physical parameters: cart mass `m_cart` (M) [kg], rotor mass `m_rotor` (m) [kg],
/// eccentricity `e` [m], rotor inertia about its centre of mass `inertia` (I) [kg m^2],
/// spring constant `k` [N/m].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RtacParams {
    pub m_cart: f64,
    pub m_rotor: f64,
    pub e: f64,
    pub inertia: f64,
    pub k: f64,
}

impl RtacParams {
    /// From [M, m, e, I, k] in that order (the FMUs' parameter arrays).
    pub fn from_array([m_cart, m_rotor, e, inertia, k]: [f64; 5]) -> Self {
        RtacParams {
            m_cart,
            m_rotor,
            e,
            inertia,
            k,
        }
    }
}

impl Default for RtacParams {
    /// The benchmark's values (Bupp, Bernstein, Coppola 1998).
    fn default() -> Self {
        RtacParams {
            m_cart: 1.3608,
            m_rotor: 0.096,
            e: 0.0592,
            inertia: 0.0002175,
            k: 186.3,
        }
    }
}

impl RtacParams {
    /// Every parameter finite and > 0 (a rotor without eccentricity decouples: eps = 0,
    /// outside the paper's 0 < eps < 1).
    pub fn validate(&self, prefix: &str) -> Result<(), ParamError> {
        for (name, v) in [
            ("M", self.m_cart),
            ("m", self.m_rotor),
            ("e", self.e),
            ("I", self.inertia),
            ("k", self.k),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(ParamError::new(
                    format!("{prefix}{name}"),
                    v,
                    "a finite number > 0",
                ));
            }
        }
        Ok(())
    }

    /// M + m.
    pub fn total_mass(&self) -> f64 {
        self.m_cart + self.m_rotor
    }

    /// I + m e^2: the rotor's inertia about its axis.
    pub fn rotor_inertia(&self) -> f64 {
        self.inertia + self.m_rotor * self.e * self.e
    }

    /// eps = m e / sqrt((I + m e^2)(M + m)): the coupling, in (0, 1) for positive
    /// parameters (Cauchy-Schwarz: (m e)^2 < (I + m e^2)(M + m)).
    pub fn eps(&self) -> f64 {
        self.m_rotor * self.e / (self.rotor_inertia() * self.total_mass()).sqrt()
    }

    /// The spring's natural frequency sqrt(k / (M + m)) [rad/s]: the time scale of the
    /// normalization, tau = omega_n t.
    pub fn omega_n(&self) -> f64 {
        (self.k / self.total_mass()).sqrt()
    }

    /// xi = position_scale q: sqrt((M + m) / (I + m e^2)) [1/m].
    pub fn position_scale(&self) -> f64 {
        (self.total_mass() / self.rotor_inertia()).sqrt()
    }

    /// v = torque_scale N: (M + m) / (k (I + m e^2)) [1/(N m)].
    pub fn torque_scale(&self) -> f64 {
        self.total_mass() / (self.k * self.rotor_inertia())
    }

    /// w = force_scale F: (1 / k) sqrt((M + m) / (I + m e^2)) [1/N].
    pub fn force_scale(&self) -> f64 {
        self.position_scale() / self.k
    }
}

/// The physical equations, solved for the accelerations: state [q, q', theta, theta'] in
/// SI, torque N [N m] on the rotor, force F [N] on the cart:
///     (M + m) q'' + m e cos(theta) theta'' = -k q + m e theta'^2 sin(theta) + F
///     m e cos(theta) q'' + (I + m e^2) theta'' = N
/// (the benchmark's two equations with the coupling terms moved left; the determinant
/// (M + m)(I + m e^2) - (m e cos theta)^2 > 0 for positive parameters).
pub fn physical_derivatives<T: Scalar>(p: &RtacParams, x: &[T], torque: T, force: T, dx: &mut [T]) {
    let (s, co) = crate::trig::sin_cos(x[2]);
    let (a, j, me) = (p.total_mass(), p.rotor_inertia(), p.m_rotor * p.e);
    let rhs_q = x[0] * (-p.k) + x[3] * x[3] * s * me + force;
    let b = co * me;
    let det = -(b * b) + a * j;
    dx[0] = x[1];
    dx[1] = (rhs_q * j - b * torque) / det;
    dx[2] = x[3];
    dx[3] = (torque * a - b * rhs_q) / det;
}

/// The paper's state x1..x4 (normalized time, transformed) from the physical state
/// [q, q', theta, theta'] (SI): xi = s q, xi' = s q' / omega_n, and
/// x1 = xi + eps sin theta, x2 = xi' + eps theta' cos theta / omega_n ... with d/dtau:
/// x2 = xi' + eps (dtheta/dtau) cos theta, x3 = theta, x4 = dtheta/dtau.
pub fn to_paper_state<T: Scalar>(p: &RtacParams, q: &[T], x: &mut [T]) {
    let (eps, wn, sc) = (p.eps(), p.omega_n(), p.position_scale());
    let (s, co) = crate::trig::sin_cos(q[2]);
    let xi = q[0] * sc;
    let xi_dot = q[1] * (sc / wn);
    let th_dot = q[3] * (1.0 / wn);
    x[0] = xi + s * eps;
    x[1] = xi_dot + th_dot * co * eps;
    x[2] = q[2];
    x[3] = th_dot;
}

/// The inverse of [`to_paper_state`].
pub fn from_paper_state<T: Scalar>(p: &RtacParams, x: &[T], q: &mut [T]) {
    let (eps, wn, sc) = (p.eps(), p.omega_n(), p.position_scale());
    let (s, co) = crate::trig::sin_cos(x[2]);
    let xi = x[0] - s * eps;
    let xi_dot = x[1] - x[3] * co * eps;
    q[0] = xi * (1.0 / sc);
    q[1] = xi_dot * (wn / sc);
    q[2] = x[2];
    q[3] = x[3] * wn;
}

/// The dimensionless torque v that the paper's input u stands for at the paper's state x
/// (RTAC-NOTES.md): v = (1 - eps^2 cos^2 x3) u - eps cos x3 (x1 - eps sin x3 (1 + x4^2)).
pub fn v_of_u<T: Scalar>(eps: f64, x: &[T], u: T) -> T {
    v_of_u_with(eps, crate::trig::sin_cos(x[2]), x, u)
}

/// [`v_of_u`] with (sin x3, cos x3) given (the controller has them from its own terms).
#[inline]
pub fn v_of_u_with<T: Scalar>(eps: f64, (s, co): (T, T), x: &[T], u: T) -> T {
    u * (-(co * co * (eps * eps)) + 1.0) - co * eps * (x[0] - s * eps * (x[3] * x[3] + 1.0))
}

/// The paper's u for a dimensionless torque v at the paper's state x (the inverse of
/// [`v_of_u`]; 1 - eps^2 cos^2 x3 >= 1 - eps^2 > 0).
pub fn u_of_v<T: Scalar>(eps: f64, x: &[T], v: T) -> T {
    u_of_v_with(eps, crate::trig::sin_cos(x[2]), x, v)
}

/// [`u_of_v`] with (sin x3, cos x3) given.
#[inline]
pub fn u_of_v_with<T: Scalar>(eps: f64, (s, co): (T, T), x: &[T], v: T) -> T {
    (co * eps * (x[0] - s * eps * (x[3] * x[3] + 1.0)) + v) / (-(co * co * (eps * eps)) + 1.0)
}

/// The torque N [N m] that the paper's input u stands for at the paper's state x:
/// N = v / torque_scale with v of [`v_of_u`].
pub fn torque_of_u<T: Scalar>(p: &RtacParams, x: &[T], u: T) -> T {
    torque_of_u_with(p, crate::trig::sin_cos(x[2]), x, u)
}

/// [`torque_of_u`] with (sin x3, cos x3) given.
#[inline]
pub fn torque_of_u_with<T: Scalar>(p: &RtacParams, sc: (T, T), x: &[T], u: T) -> T {
    v_of_u_with(p.eps(), sc, x, u) * (1.0 / p.torque_scale())
}

/// The paper's u for a torque N at the paper's state x (the inverse of [`torque_of_u`]).
pub fn u_of_torque<T: Scalar>(p: &RtacParams, x: &[T], torque: T) -> T {
    u_of_v(p.eps(), x, torque * p.torque_scale())
}

/// The paper's F_d for a physical force F [N]: w = force_scale F.
pub fn fd_of_force<T: Scalar>(p: &RtacParams, force: T) -> T {
    force * p.force_scale()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plant::cart_derivatives;

    fn p() -> RtacParams {
        RtacParams::default()
    }

    #[test]
    fn benchmark_values_give_the_papers_eps_and_the_spring_frequency() {
        let p = p();
        assert!((p.eps() - 0.200).abs() < 5e-4, "eps {}", p.eps());
        assert!(
            (p.omega_n() - 11.31).abs() < 5e-3,
            "omega_n {}",
            p.omega_n()
        );
    }

    #[test]
    fn the_accelerations_satisfy_the_benchmarks_two_equations() {
        let p = p();
        let x: [f64; 4] = [0.01, -0.2, 0.7, 3.0];
        let (n, f) = (0.05f64, -0.3f64);
        let mut dx = [0.0f64; 4];
        physical_derivatives(&p, &x, n, f, &mut dx);
        let (qdd, thdd) = (dx[1], dx[3]);
        let me = p.m_rotor * p.e;
        let eq1 =
            p.total_mass() * qdd + p.k * x[0] + me * (thdd * x[2].cos() - x[3] * x[3] * x[2].sin())
                - f;
        let eq2 = p.rotor_inertia() * thdd + me * qdd * x[2].cos() - n;
        assert!(eq1.abs() < 1e-12 && eq2.abs() < 1e-12, "{eq1:e} {eq2:e}");
    }

    #[test]
    fn the_state_map_round_trips() {
        let p = p();
        let q: [f64; 4] = [0.012, -0.31, 1.1, -2.5];
        let (mut x, mut back) = ([0.0f64; 4], [0.0f64; 4]);
        to_paper_state(&p, &q, &mut x);
        from_paper_state(&p, &x, &mut back);
        for (a, b) in q.iter().zip(back) {
            assert!((a - b).abs() < 1e-14 * a.abs().max(1.0), "{q:?} {back:?}");
        }
        let u = 0.37f64;
        let n = torque_of_u(&p, &x, u);
        assert!((u_of_torque(&p, &x, n) - u).abs() < 1e-14);
    }

    /// The heart of the mapping: along the physical equations, the transformed state
    /// moves as the paper's model says (dx/dtau = the paper's right-hand side with the
    /// paper's u and F_d), at random states, torques and forces.
    #[test]
    fn the_transformed_physical_flow_is_the_papers_model() {
        let p = p();
        let wn = p.omega_n();
        let mut seed = 7u64;
        let mut rnd = |lo: f64, hi: f64| {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            lo + (hi - lo) * ((seed >> 11) as f64 / (1u64 << 53) as f64)
        };
        for _ in 0..200 {
            let q = [
                rnd(-0.05, 0.05),
                rnd(-1.0, 1.0),
                rnd(-3.0, 3.0),
                rnd(-20.0, 20.0),
            ];
            let (n, f) = (rnd(-0.1, 0.1), rnd(-2.0, 2.0));
            // d/dt of the transformed state by the chain rule, with duals: x(q(t)).
            let mut dq = [0.0f64; 4];
            physical_derivatives(&p, &q, n, f, &mut dq);
            let qd: Vec<num_dual::Dual64> = q
                .iter()
                .zip(dq)
                .map(|(a, b)| num_dual::Dual64::new(*a, b))
                .collect();
            let mut xd = [num_dual::Dual64::from(0.0); 4];
            to_paper_state(&p, &qd, &mut xd);
            let x: Vec<f64> = xd.iter().map(|d| d.re).collect();
            let dx_dtau: Vec<f64> = xd.iter().map(|d| d.eps / wn).collect();
            // The paper's right-hand side.
            let u = u_of_torque(&p, &x, n);
            let mut paper = [0.0f64; 4];
            cart_derivatives(p.eps(), &x, u, fd_of_force(&p, f), &mut paper);
            for k in 0..4 {
                let scale = paper[k].abs().max(1.0);
                assert!(
                    (dx_dtau[k] - paper[k]).abs() < 1e-10 * scale,
                    "k {k}: {dx_dtau:?} vs {paper:?}"
                );
            }
        }
    }

    #[test]
    fn from_array_reads_m_cart_m_rotor_e_inertia_k_in_that_order() {
        let p = RtacParams::from_array([1.0, 2.0, 3.0, 4.0, 5.0]);
        assert_eq!(
            (p.m_cart, p.m_rotor, p.e, p.inertia, p.k),
            (1.0, 2.0, 3.0, 4.0, 5.0)
        );
    }

    #[test]
    fn a_parameter_that_is_not_finite_and_positive_is_refused_by_name() {
        assert_eq!(p().validate("plant."), Ok(()));
        // The smallest positive double is accepted: the rule is > 0, not a range.
        let tiny = RtacParams::from_array([f64::MIN_POSITIVE; 5]);
        assert_eq!(tiny.validate(""), Ok(()));
        for (i, name) in ["M", "m", "e", "I", "k"].into_iter().enumerate() {
            for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
                let mut a = [1.3608, 0.096, 0.0592, 0.0002175, 186.3];
                a[i] = bad;
                let e = RtacParams::from_array(a).validate("plant.").unwrap_err();
                assert_eq!(e.name, format!("plant.{name}"), "{bad}");
                assert!(e.to_string().contains("a finite number > 0"), "{e}");
            }
        }
    }
}
