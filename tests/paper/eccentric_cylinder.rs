//! The gliding eccentric cylinder: a long cylinder of radius `R` whose centre
//! of mass is shifted by `αR` from its axis, rolling and gliding along `x̂`
//! with viscous friction `F_f = -μ g_n v_A`, `v_A = ν_x x̂` (section "The
//! gliding eccentric cylinder"; `a = R(α 3̂ - ẑ)` as for the TT).
//!
//! Transcribed: the form of (EOM_euler_cyl_1) solved w.r.t. the highest
//! derivatives, its `g_n` (printed after it), and the explicit solution of the
//! non-eccentric case `α = 0`. ERRATA.md lists (EOM_euler_cyl_1) and its `g_n`
//! as verified: they are the TT equations at `φ̇ = ω3 = ν_y = 0` with `I1 = I`.

use crate::{PlanarRates, PlanarState};

/// The parameters of the eccentric cylinder (SI units).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Params {
    /// Mass `m` (kg).
    pub m: f64,
    /// Gravitational acceleration `g` (m/s²).
    pub g: f64,
    /// Radius `R` of the cross-section (m).
    pub R: f64,
    /// Eccentricity `α`: the centre of mass lies `αR` from the axis.
    pub alpha: f64,
    /// Moment of inertia `I = I2` about the axis `2̂` through the centre of mass (kg m²).
    pub I: f64,
    /// Viscous friction coefficient `μ` (s/m).
    pub mu: f64,
}

/// The normal force of the eccentric cylinder (printed after the solved form of
/// (EOM_euler_cyl_1), "determined in the same way as (g_n_TT_euler)"):
///
/// ```text
/// g_n = (m g I + m R α I θ̇² cos θ)
///     / (I + m R² α² sin²θ - m R² α sin θ (1 - α cos θ) μ ν_x)
/// ```
pub fn g_n(p: &Params, s: &PlanarState) -> f64 {
    let (sin, cos) = s.theta.sin_cos();
    g_n_at(p, s, sin, cos)
}

/// The cylinder's `g_n` at given `sin θ`, `cos θ`, so that [`rates`] computes
/// them once.
#[inline]
fn g_n_at(p: &Params, st: &PlanarState, s: f64, c: f64) -> f64 {
    let Params {
        m,
        g,
        R,
        alpha,
        I,
        mu,
    } = *p;
    let PlanarState {
        theta_dot, nu_x, ..
    } = *st;
    (m * g * I + m * R * alpha * I * theta_dot.powi(2) * c)
        / (I + m * R.powi(2) * alpha.powi(2) * s.powi(2)
            - m * R.powi(2) * alpha * s * (1.0 - alpha * c) * mu * nu_x)
}

/// The right-hand side of the eccentric cylinder: (EOM_euler_cyl_1) in the
/// form "solved w.r.t. highest derivative", with [`g_n`] computed once:
///
/// ```text
/// θ̈   = R μ g_n ν_x / I (1 - α cos θ) - R α g_n / I sin θ
/// ν̇_x = R² α g_n / I sin θ (1 - α cos θ) - μ g_n ν_x / (m I) (I + m R² (1 - α cos θ)²)
///       - R α θ̇² sin θ
/// ```
pub fn rates(p: &Params, s: &PlanarState) -> PlanarRates {
    // `s` is sin θ below, as in the printed formulas; the state is `st`.
    let st = s;
    let Params {
        m, R, alpha, I, mu, ..
    } = *p;
    let PlanarState {
        theta,
        theta_dot,
        nu_x,
    } = *st;
    let (s, c) = theta.sin_cos();
    let g_n = g_n_at(p, st, s, c);

    let theta_ddot = R * mu * g_n * nu_x / I * (1.0 - alpha * c) - R * alpha * g_n / I * s;
    let nu_x_dot = R.powi(2) * alpha * g_n / I * s * (1.0 - alpha * c)
        - mu * g_n * nu_x / (m * I) * (I + m * R.powi(2) * (1.0 - alpha * c).powi(2))
        - R * alpha * theta_dot.powi(2) * s;

    PlanarRates {
        theta_ddot,
        nu_x_dot,
        g_n,
    }
}

/// The explicit solution of the non-eccentric cylinder, **valid for `α = 0`
/// only** (`p.alpha` is ignored; there `g_n = m g` and `μ` is constant), from
/// the section "The gliding eccentric cylinder", case a):
///
/// ```text
/// ν_x(t) = ν_x(0) exp(-(I + m R²)/I μ g t)
/// θ̇(t)  = -m R / (I + m R²) ν_x(0) exp(-(I + m R²)/I μ g t)
///          + 1/(I + m R²) (m R ν_x(0) + (I + m R²) θ̇(0))
/// ```
///
/// Returns `(ν_x(t), θ̇(t))` from `ν_x(0) = nu_x0`, `θ̇(0) = theta_dot0`.
pub fn exponential_solution(p: &Params, nu_x0: f64, theta_dot0: f64, t: f64) -> (f64, f64) {
    let Params { m, g, R, I, mu, .. } = *p;
    let decay = (-(I + m * R.powi(2)) / I * mu * g * t).exp();
    let nu_x = nu_x0 * decay;
    let theta_dot = -m * R / (I + m * R.powi(2)) * nu_x0 * decay
        + 1.0 / (I + m * R.powi(2)) * (m * R * nu_x0 + (I + m * R.powi(2)) * theta_dot0);
    (nu_x, theta_dot)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_support::{rel_err, rng, signed, uniform};
    use crate::{EulerState, tippe_top};
    use rand::rngs::StdRng;

    fn random_params(rng: &mut StdRng) -> Params {
        let m = uniform(rng, 0.01, 0.05);
        let R = uniform(rng, 0.01, 0.03);
        Params {
            m,
            g: 9.81,
            R,
            alpha: uniform(rng, 0.1, 0.5),
            I: uniform(rng, 0.3, 0.5) * m * R * R,
            mu: uniform(rng, 0.0, 1.0),
        }
    }

    fn random_state(rng: &mut StdRng) -> PlanarState {
        PlanarState {
            theta: uniform(rng, 0.2, std::f64::consts::PI - 0.2),
            theta_dot: signed(rng, 1.0, 50.0),
            nu_x: uniform(rng, -0.1, 0.1),
        }
    }

    /// The solved form satisfies (EOM_euler_cyl_1), both components.
    #[test]
    fn rates_solve_eom_euler_cyl_1() {
        let mut rng = rng(0x5eed_0201);
        for case in 0..1000 {
            let p = random_params(&mut rng);
            let st = random_state(&mut rng);
            let r = rates(&p, &st);
            let (s, c) = st.theta.sin_cos();
            // I θ̈ = R μ g_n ν_x (1 - α cos θ) - R α g_n sin θ
            let t1 = [
                p.I * r.theta_ddot,
                -p.R * p.mu * r.g_n * st.nu_x,
                p.R * p.mu * r.g_n * st.nu_x * p.alpha * c,
                p.R * p.alpha * r.g_n * s,
            ];
            // m ν̇_x + m R θ̈ (1 - α cos θ) + m R α θ̇² sin θ = -μ g_n ν_x
            let t2 = [
                p.m * r.nu_x_dot,
                p.m * p.R * r.theta_ddot,
                -p.m * p.R * r.theta_ddot * p.alpha * c,
                p.m * p.R * p.alpha * st.theta_dot * st.theta_dot * s,
                p.mu * r.g_n * st.nu_x,
            ];
            for (k, t) in [&t1[..], &t2[..]].into_iter().enumerate() {
                let scale: f64 = t.iter().map(|x| x.abs()).sum();
                let sum: f64 = t.iter().sum();
                assert!(
                    sum.abs() <= 1e-10 * scale,
                    "case {case}: component {k} of (EOM_euler_cyl_1): {sum:e} / {scale:e}"
                );
            }
        }
    }

    /// The cylinder is the TT at `φ̇ = ω3 = ν_y = 0` with `I1 = I`, a set the TT
    /// flow leaves invariant (ERRATA.md: verified).
    #[test]
    fn tippe_top_reduces_to_the_cylinder() {
        let mut rng = rng(0x5eed_0202);
        for case in 0..1000 {
            let p = random_params(&mut rng);
            let st = random_state(&mut rng);
            let tt = tippe_top::Params {
                m: p.m,
                g: p.g,
                R: p.R,
                alpha: p.alpha,
                I1: p.I,
                I3: uniform(&mut rng, 0.3, 0.5) * p.m * p.R * p.R,
                mu: p.mu,
            };
            let s3 = EulerState {
                theta: st.theta,
                theta_dot: st.theta_dot,
                phi_dot: 0.0,
                omega3: 0.0,
                nu_x: st.nu_x,
                nu_y: 0.0,
            };
            let want = rates(&p, &st);
            let got = tippe_top::rates(&tt, &s3);
            assert_eq!(got.phi_ddot, 0.0, "case {case}");
            assert_eq!(got.omega3_dot, 0.0, "case {case}");
            assert_eq!(got.nu_y_dot, 0.0, "case {case}");
            assert!(rel_err(got.g_n, want.g_n) <= 1e-13, "case {case}: g_n");
            let scale_th = p.R * want.g_n.abs() / p.I * (1.0 + p.mu * st.nu_x.abs());
            assert!(
                (got.theta_ddot - want.theta_ddot).abs() <= 1e-13 * scale_th,
                "case {case}: θ̈ {:e} vs {:e}, scale {scale_th:e}",
                got.theta_ddot,
                want.theta_ddot
            );
            let scale_nu = p.R * scale_th
                + p.mu * want.g_n.abs() * st.nu_x.abs() / p.m
                + p.R * st.theta_dot * st.theta_dot;
            assert!(
                (got.nu_x_dot - want.nu_x_dot).abs() <= 1e-13 * scale_nu,
                "case {case}: ν̇_x {:e} vs {:e}, scale {scale_nu:e}",
                got.nu_x_dot,
                want.nu_x_dot
            );
        }
    }

    /// The exponential solution solves the `α = 0` equations: it starts at the
    /// initial values, its derivative is `rates` (by a central difference), and
    /// `m R ν_x + (I + m R²) θ̇` is constant.
    #[test]
    fn exponential_solution_solves_the_alpha_zero_case() {
        let mut rng = rng(0x5eed_0203);
        for case in 0..200 {
            let p = Params {
                alpha: 0.0,
                ..random_params(&mut rng)
            };
            let (nu0, td0) = (uniform(&mut rng, -0.1, 0.1), signed(&mut rng, 1.0, 50.0));
            let (nu_start, td_start) = exponential_solution(&p, nu0, td0, 0.0);
            assert!(rel_err(nu_start, nu0) <= 1e-15 && rel_err(td_start, td0) <= 1e-14);
            let k = (p.I + p.m * p.R * p.R) / p.I * p.mu * p.g;
            let t = uniform(&mut rng, 0.0, 3.0) / k.max(1e-3);
            let (nu, td) = exponential_solution(&p, nu0, td0, t);
            let momentum0 = p.m * p.R * nu0 + (p.I + p.m * p.R * p.R) * td0;
            let momentum = p.m * p.R * nu + (p.I + p.m * p.R * p.R) * td;
            assert!(rel_err(momentum, momentum0) <= 1e-12, "case {case}");

            let r = rates(
                &p,
                &PlanarState {
                    theta: uniform(&mut rng, 0.0, 6.0),
                    theta_dot: td,
                    nu_x: nu,
                },
            );
            assert!(rel_err(r.g_n, p.m * p.g) <= 1e-15, "g_n = m g at α = 0");
            let h = 1e-4 / k.max(1e-3);
            let (nu_p, td_p) = exponential_solution(&p, nu0, td0, t + h);
            let (nu_m, td_m) = exponential_solution(&p, nu0, td0, t - h);
            let dnu = (nu_p - nu_m) / (2.0 * h);
            let dtd = (td_p - td_m) / (2.0 * h);
            let scale = (k * nu).abs() + 1e-300;
            assert!((dnu - r.nu_x_dot).abs() <= 1e-6 * scale, "case {case}: ν̇_x");
            assert!(
                (dtd - r.theta_ddot).abs() <= 1e-6 * scale * p.m * p.R / p.I + 1e-9 * td.abs(),
                "case {case}: θ̈ {dtd:e} vs {:e}",
                r.theta_ddot
            );
        }
    }
}
