//! The tippe top (TT): a sphere of radius `R` whose centre of mass is shifted
//! by `αR` from the geometric centre along the symmetry axis, gliding with
//! viscous friction `F_f = -μ g_n v_A` on the plane (section "Notation and a
//! model for the TT"; `a = R(α 3̂ - ẑ)` from the centre of mass to the contact
//! point).
//!
//! Transcribed: the explicit equations (ddth), (ddph), (dot_om), (nu_x),
//! (nu_y) with the normal force (g_n_TT_euler), the Euler-angle form
//! (EOM_TT_Euler_1)–(EOM_TT_Euler_5) as residuals, the Jellett integral and the
//! tumbling solutions (om_phi_equs). ERRATA.md lists none of these as
//! misprinted.

use crate::{EulerRates, EulerState};

/// The parameters of the tippe top (SI units).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Params {
    /// Mass `m` (kg).
    pub m: f64,
    /// Gravitational acceleration `g` (m/s²).
    pub g: f64,
    /// Radius `R` of the spherical body (m).
    pub R: f64,
    /// Eccentricity `α`: the centre of mass lies `αR` from the geometric centre.
    pub alpha: f64,
    /// Principal moment of inertia `I1 = I2` about the centre of mass (kg m²).
    pub I1: f64,
    /// Principal moment of inertia `I3` about the symmetry axis (kg m²).
    pub I3: f64,
    /// Viscous friction coefficient `μ` (s/m).
    pub mu: f64,
}

/// The normal force `g_n`, equation (g_n_TT_euler):
///
/// ```text
/// g_n = (m g I1 + m R α (cos θ (I1 φ̇² sin²θ + I1 θ̇²) - I3 φ̇ ω3 sin²θ))
///     / (I1 + m R² α² sin²θ - m R² α sin θ (1 - α cos θ) μ ν_x)
/// ```
pub fn g_n(p: &Params, s: &EulerState) -> f64 {
    let (sin, cos) = s.theta.sin_cos();
    g_n_at(p, s, sin, cos)
}

/// (g_n_TT_euler) at given `sin θ`, `cos θ`, so that [`rates`] computes them once.
#[inline]
fn g_n_at(p: &Params, st: &EulerState, s: f64, c: f64) -> f64 {
    let Params {
        m,
        g,
        R,
        alpha,
        I1,
        I3,
        mu,
    } = *p;
    let EulerState {
        theta_dot,
        phi_dot,
        omega3,
        nu_x,
        ..
    } = *st;
    (m * g * I1
        + m * R
            * alpha
            * (c * (I1 * phi_dot.powi(2) * s.powi(2) + I1 * theta_dot.powi(2))
                - I3 * phi_dot * omega3 * s.powi(2)))
        / (I1 + m * R.powi(2) * alpha.powi(2) * s.powi(2)
            - m * R.powi(2) * alpha * s * (1.0 - alpha * c) * mu * nu_x)
}

/// The right-hand side of the TT: equations (ddth), (ddph), (dot_om), (nu_x)
/// and (nu_y), with `g_n` from (g_n_TT_euler) computed once:
///
/// ```text
/// θ̈   = sin θ / I1 (I1 φ̇² cos θ - I3 ω3 φ̇ - R α g_n) + R μ g_n ν_x / I1 (1 - α cos θ)
/// φ̈   = (I3 θ̇ ω3 - 2 I1 θ̇ φ̇ cos θ - μ g_n ν_y R (α - cos θ)) / (I1 sin θ)
/// ω̇3  = -μ g_n ν_y R sin θ / I3
/// ν̇_x = R sin θ / I1 (φ̇ ω3 (I3 (1 - α cos θ) - I1) + g_n R α (1 - α cos θ)
///                     - I1 α (θ̇² + φ̇² sin²θ))
///       - μ g_n ν_x / (m I1) (I1 + m R² (1 - α cos θ)²) + φ̇ ν_y
/// ν̇_y = -μ g_n ν_y / (m I1 I3) (I1 I3 + m R² I3 (α - cos θ)² + m R² I1 sin²θ)
///       + ω3 θ̇ R / I1 (I3 (α - cos θ) + I1 cos θ) - φ̇ ν_x
/// ```
///
/// Singular at `sin θ = 0` (the Euler-angle form, see ERRATA.md) and where the
/// denominator of `g_n` vanishes.
pub fn rates(p: &Params, s: &EulerState) -> EulerRates {
    // `s` is sin θ below, as in the printed formulas; the state is `st`.
    let st = s;
    let Params {
        m,
        R,
        alpha,
        I1,
        I3,
        mu,
        ..
    } = *p;
    let EulerState {
        theta,
        theta_dot,
        phi_dot,
        omega3,
        nu_x,
        nu_y,
    } = *st;
    let (s, c) = theta.sin_cos();
    let g_n = g_n_at(p, st, s, c);

    // (ddth)
    let theta_ddot = s / I1 * (I1 * phi_dot.powi(2) * c - I3 * omega3 * phi_dot - R * alpha * g_n)
        + R * mu * g_n * nu_x / I1 * (1.0 - alpha * c);
    // (ddph)
    let phi_ddot = (I3 * theta_dot * omega3
        - 2.0 * I1 * theta_dot * phi_dot * c
        - mu * g_n * nu_y * R * (alpha - c))
        / (I1 * s);
    // (dot_om)
    let omega3_dot = -(mu * g_n * nu_y * R * s) / I3;
    // (nu_x)
    let nu_x_dot = R * s / I1
        * (phi_dot * omega3 * (I3 * (1.0 - alpha * c) - I1) + g_n * R * alpha * (1.0 - alpha * c)
            - I1 * alpha * (theta_dot.powi(2) + phi_dot.powi(2) * s.powi(2)))
        - mu * g_n * nu_x / (m * I1) * (I1 + m * R.powi(2) * (1.0 - alpha * c).powi(2))
        + phi_dot * nu_y;
    // (nu_y)
    let nu_y_dot = -mu * g_n * nu_y / (m * I1 * I3)
        * (I1 * I3 + m * R.powi(2) * I3 * (alpha - c).powi(2) + m * R.powi(2) * I1 * s.powi(2))
        + omega3 * theta_dot * R / I1 * (I3 * (alpha - c) + I1 * c)
        - phi_dot * nu_x;

    EulerRates {
        theta_ddot,
        phi_ddot,
        omega3_dot,
        nu_x_dot,
        nu_y_dot,
        g_n,
    }
}

/// The Jellett integral (section "Notation and a model for the TT", after
/// (g_n_TT_euler)):
/// `λ = -L · a = R I1 φ̇ sin²θ - R (α - cos θ) I3 ω3`.
pub fn jellett(p: &Params, s: &EulerState) -> f64 {
    let Params {
        R, alpha, I1, I3, ..
    } = *p;
    let EulerState {
        theta,
        phi_dot,
        omega3,
        ..
    } = *s;
    let (s, c) = theta.sin_cos();
    R * I1 * phi_dot * s.powi(2) - R * (alpha - c) * I3 * omega3
}

/// The tumbling solution at inclination `theta`, equation (om_phi_equs) with
/// the upper sign:
///
/// ```text
/// φ̇  =  sqrt(m R α g / (I3 (α - cos θ) + I1 cos θ))
/// ω3 = -(α - cos θ) sqrt(m R α g / (I3 (α - cos θ) + I1 cos θ))
/// ```
///
/// Returns `Some((φ̇, ω3))`, or `None` where the radicand is negative or not
/// finite (no real tumbling solution at this `θ`; for `1 - α < I1/I3 < 1 + α`,
/// (gamma_interval), there is one for every `θ ∈ (0, π)`). The lower sign is
/// `(-φ̇, -ω3)`. With `θ̇ = ν_x = ν_y = 0` this state is an equilibrium of
/// [`rates`] with `g_n = m g`.
pub fn tumbling(p: &Params, theta: f64) -> Option<(f64, f64)> {
    let Params {
        m,
        g,
        R,
        alpha,
        I1,
        I3,
        ..
    } = *p;
    let c = theta.cos();
    let radicand = m * R * alpha * g / (I3 * (alpha - c) + I1 * c);
    if !(radicand >= 0.0 && radicand.is_finite()) {
        return None;
    }
    let root = radicand.sqrt();
    let phi_dot = root;
    let omega3 = -(alpha - c) * root;
    Some((phi_dot, omega3))
}

/// The residuals `lhs - rhs` of the Euler-angle form of the TT equations,
/// (EOM_TT_Euler_1)–(EOM_TT_Euler_5), at state `s` for the given rates `r`
/// (their `g_n` included: the five equations do not determine `g_n`, so check
/// `r.g_n` against [`g_n`] separately):
///
/// ```text
/// [1] -I1 φ̈ sin θ - 2 I1 φ̇ θ̇ cos θ + I3 ω3 θ̇ - R (α - cos θ) μ g_n ν_y
/// [2] I1 θ̈ - I1 φ̇² sin θ cos θ + I3 ω3 φ̇ sin θ
///       - (-R α g_n sin θ + R μ g_n ν_x (1 - α cos θ))
/// [3] I3 ω̇3 - (-R μ g_n ν_y sin θ)
/// [4] m (ν̇_x - φ̇ ν_y + R (θ̈ (1 - α cos θ) + α θ̇² sin θ
///        + φ̇ sin θ (φ̇ (α - cos θ) + ω3))) - (-μ g_n ν_x)
/// [5] m (ν̇_y + φ̇ ν_x - R (sin θ (φ̈ (α - cos θ) + ω̇3)
///        + θ̇ cos θ (2 φ̇ (α - cos θ) + ω3))) - (-μ g_n ν_y)
/// ```
pub fn euler_form_residuals(p: &Params, s: &EulerState, r: &EulerRates) -> [f64; 5] {
    let Params {
        m,
        R,
        alpha,
        I1,
        I3,
        mu,
        ..
    } = *p;
    let EulerState {
        theta,
        theta_dot,
        phi_dot,
        omega3,
        nu_x,
        nu_y,
    } = *s;
    let EulerRates {
        theta_ddot,
        phi_ddot,
        omega3_dot,
        nu_x_dot,
        nu_y_dot,
        g_n,
    } = *r;
    let (s, c) = theta.sin_cos();

    // (EOM_TT_Euler_1)
    let r1 = (-I1 * phi_ddot * s - 2.0 * I1 * phi_dot * theta_dot * c + I3 * omega3 * theta_dot)
        - R * (alpha - c) * mu * g_n * nu_y;
    // (EOM_TT_Euler_2)
    let r2 = (I1 * theta_ddot - I1 * phi_dot.powi(2) * s * c + I3 * omega3 * phi_dot * s)
        - (-R * alpha * g_n * s + R * mu * g_n * nu_x * (1.0 - alpha * c));
    // (EOM_TT_Euler_3)
    let r3 = I3 * omega3_dot - (-R * mu * g_n * nu_y * s);
    // (EOM_TT_Euler_4)
    let r4 = m
        * (nu_x_dot - phi_dot * nu_y
            + R * (theta_ddot * (1.0 - alpha * c)
                + alpha * theta_dot.powi(2) * s
                + phi_dot * s * (phi_dot * (alpha - c) + omega3)))
        - (-mu * g_n * nu_x);
    // (EOM_TT_Euler_5)
    let r5 = m
        * (nu_y_dot + phi_dot * nu_x
            - R * (s * (phi_ddot * (alpha - c) + omega3_dot)
                + theta_dot * c * (2.0 * phi_dot * (alpha - c) + omega3)))
        - (-mu * g_n * nu_y);

    [r1, r2, r3, r4, r5]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_support::{euler_state, rel_err, rng, uniform};
    use rand::rngs::StdRng;

    /// A random TT in the ranges of the tests.
    fn random_params(rng: &mut StdRng) -> Params {
        let m = uniform(rng, 0.01, 0.05);
        let R = uniform(rng, 0.01, 0.03);
        Params {
            m,
            g: 9.81,
            R,
            alpha: uniform(rng, 0.1, 0.5),
            I1: uniform(rng, 0.3, 0.5) * m * R * R,
            I3: uniform(rng, 0.3, 0.5) * m * R * R,
            mu: uniform(rng, 0.0, 1.0),
        }
    }

    /// The terms of (EOM_TT_Euler_1)–(EOM_TT_Euler_5), every product
    /// multiplied out, as `lhs - rhs`: the scale of each residual is the sum of
    /// their magnitudes.
    fn euler_form_terms(p: &Params, st: &EulerState, r: &EulerRates) -> [Vec<f64>; 5] {
        let Params {
            m,
            R,
            alpha: a,
            I1,
            I3,
            mu,
            ..
        } = *p;
        let EulerState {
            theta,
            theta_dot: td,
            phi_dot: pd,
            omega3: w,
            nu_x: nx,
            nu_y: ny,
        } = *st;
        let EulerRates {
            theta_ddot: tdd,
            phi_ddot: pdd,
            omega3_dot: wd,
            nu_x_dot: nxd,
            nu_y_dot: nyd,
            g_n: gn,
        } = *r;
        let (s, c) = theta.sin_cos();
        [
            vec![
                -I1 * pdd * s,
                -2.0 * I1 * pd * td * c,
                I3 * w * td,
                -R * a * mu * gn * ny,
                R * c * mu * gn * ny,
            ],
            vec![
                I1 * tdd,
                -I1 * pd * pd * s * c,
                I3 * w * pd * s,
                R * a * gn * s,
                -R * mu * gn * nx,
                R * mu * gn * nx * a * c,
            ],
            vec![I3 * wd, R * mu * gn * ny * s],
            vec![
                m * nxd,
                -m * pd * ny,
                m * R * tdd,
                -m * R * tdd * a * c,
                m * R * a * td * td * s,
                m * R * pd * pd * s * a,
                -m * R * pd * pd * s * c,
                m * R * pd * s * w,
                mu * gn * nx,
            ],
            vec![
                m * nyd,
                m * pd * nx,
                -m * R * s * pdd * a,
                m * R * s * pdd * c,
                -m * R * s * wd,
                -2.0 * m * R * td * c * pd * a,
                2.0 * m * R * td * c * pd * c,
                -m * R * td * c * w,
                mu * gn * ny,
            ],
        ]
    }

    /// (1) At 1000 random states and parameter sets the rates of (ddth)–(nu_y)
    /// solve (EOM_TT_Euler_1)–(EOM_TT_Euler_5) to relative 1e-10.
    #[test]
    fn rates_solve_the_euler_form() {
        let mut rng = rng(0x5eed_0001);
        let mut worst = 0.0_f64;
        for case in 0..1000 {
            let p = random_params(&mut rng);
            let st = euler_state(&mut rng);
            let r = rates(&p, &st);
            assert_eq!(r.g_n, g_n(&p, &st), "g_n of rates is (g_n_TT_euler)");
            let residuals = euler_form_residuals(&p, &st, &r);
            let terms = euler_form_terms(&p, &st, &r);
            for (k, (res, terms)) in residuals.iter().zip(terms.iter()).enumerate() {
                let sum: f64 = terms.iter().sum();
                let scale: f64 = terms.iter().map(|t| t.abs()).sum();
                assert!(scale > 0.0, "case {case}: equation {} has no terms", k + 1);
                // The expanded terms and the printed grouping are the same equation.
                assert!(
                    (sum - res).abs() <= 1e-13 * scale,
                    "case {case}: expanded terms of (EOM_TT_Euler_{}) disagree",
                    k + 1
                );
                let rel = res.abs() / scale;
                worst = worst.max(rel);
                assert!(
                    rel <= 1e-10,
                    "case {case}: (EOM_TT_Euler_{}) residual {res:e}, relative {rel:e}\n{p:?}\n{st:?}\n{r:?}",
                    k + 1
                );
            }
        }
        println!("worst relative residual of (EOM_TT_Euler_1..5): {worst:e}");
    }

    /// (2) `rates` reproduces the tippe-top cases of `rhs-cases.json`.
    #[test]
    fn rates_reproduce_reference_cases() {
        let cases = crate::reference::tippe_top_cases();
        assert!(!cases.is_empty());
        for (i, case) in cases.iter().enumerate() {
            let q = &case.params;
            let p = Params {
                m: q["m"],
                g: q["g"],
                R: q["R"],
                alpha: q["alpha"],
                I1: q["I1"],
                I3: q["I3"],
                mu: q["mu"],
            };
            let got = rates(&p, &case.state);
            let want = case.rates;
            for (name, a, b) in [
                ("theta_ddot", got.theta_ddot, want.theta_ddot),
                ("phi_ddot", got.phi_ddot, want.phi_ddot),
                ("omega3_dot", got.omega3_dot, want.omega3_dot),
                ("nu_x_dot", got.nu_x_dot, want.nu_x_dot),
                ("nu_y_dot", got.nu_y_dot, want.nu_y_dot),
                ("g_n", got.g_n, want.g_n),
            ] {
                let ok = if b == 0.0 {
                    a.abs() <= 1e-12
                } else {
                    rel_err(a, b) <= 1e-10
                };
                assert!(ok, "tippe_top case {i}: {name} = {a:e}, reference {b:e}");
            }
        }
    }

    /// (3) The tumbling solution (om_phi_equs) satisfies (om_phi_rel) to
    /// relative 1e-12, and is an equilibrium of the full equations with
    /// `g_n = m g`.
    #[test]
    fn tumbling_satisfies_om_phi_rel() {
        let mut rng = rng(0x5eed_0003);
        let mut checked = 0;
        for _ in 0..1000 {
            let mut p = random_params(&mut rng);
            // Also parameters outside (gamma_interval), where some θ have no solution.
            p.I1 = uniform(&mut rng, 0.1, 0.9) * p.m * p.R * p.R;
            let theta = uniform(&mut rng, 0.01, std::f64::consts::PI - 0.01);
            let c = theta.cos();
            let denominator = p.I3 * (p.alpha - c) + p.I1 * c;
            let Some((phi_dot, omega3)) = tumbling(&p, theta) else {
                assert!(denominator <= 0.0, "None although the radicand is positive");
                continue;
            };
            assert!(denominator > 0.0);
            checked += 1;
            // ω3 + φ̇ (α - cos θ) = 0
            let t1 = [omega3, phi_dot * (p.alpha - c)];
            let scale1: f64 = t1.iter().map(|t| t.abs()).sum();
            assert!((t1[0] + t1[1]).abs() <= 1e-12 * scale1);
            // I3 φ̇ ω3 - I1 φ̇² cos θ = -m R α g
            let t2 = [
                p.I3 * phi_dot * omega3,
                -p.I1 * phi_dot * phi_dot * c,
                p.m * p.R * p.alpha * p.g,
            ];
            let scale2: f64 = t2.iter().map(|t| t.abs()).sum();
            assert!((t2[0] + t2[1] + t2[2]).abs() <= 1e-12 * scale2);

            // The lower sign solves (om_phi_rel) too, and both are equilibria.
            for sign in [1.0, -1.0] {
                let st = EulerState {
                    theta,
                    theta_dot: 0.0,
                    phi_dot: sign * phi_dot,
                    omega3: sign * omega3,
                    nu_x: 0.0,
                    nu_y: 0.0,
                };
                let r = rates(&p, &st);
                assert!(rel_err(r.g_n, p.m * p.g) <= 1e-12, "g_n = m g");
                let angular = phi_dot * phi_dot + p.m * p.R * p.alpha * p.g / p.I1;
                assert!(r.theta_ddot.abs() <= 1e-12 * angular);
                assert_eq!(r.phi_ddot, 0.0);
                assert_eq!(r.omega3_dot, 0.0);
                assert!(r.nu_x_dot.abs() <= 1e-12 * p.R * angular);
                assert_eq!(r.nu_y_dot, 0.0);
            }
        }
        assert!(checked > 500, "too few real tumbling solutions: {checked}");
    }

    /// The tumbling solutions exist for every θ when (gamma_interval) holds.
    #[test]
    fn tumbling_exists_inside_gamma_interval() {
        // The parameters of the paper's figures: γ = 235/250 = 0.94, α = 0.3.
        let (m, R) = (0.02, 0.02);
        let p = Params {
            m,
            g: 9.81,
            R,
            alpha: 0.3,
            I1: 235.0 / 625.0 * m * R * R,
            I3: 2.0 / 5.0 * m * R * R,
            mu: 0.3,
        };
        for k in 1..1000 {
            let theta = std::f64::consts::PI * f64::from(k) / 1000.0;
            assert!(tumbling(&p, theta).is_some(), "θ = {theta}");
        }
        // γ = 1.5 > 1 + α: no solution near θ = π (cos θ = -1: I3 (α + 1) - I1 < 0).
        let q = Params {
            I1: 1.5 * p.I3,
            ..p
        };
        assert!(tumbling(&q, std::f64::consts::PI - 0.01).is_none());
        assert!(tumbling(&q, 0.01).is_some());
    }

    /// The Jellett integral is constant along the flow:
    /// `dλ/dt = R I1 (φ̈ sin²θ + 2 φ̇ θ̇ sin θ cos θ) - R I3 (θ̇ sin θ ω3 + (α - cos θ) ω̇3) = 0`.
    #[test]
    fn jellett_is_conserved() {
        let mut rng = rng(0x5eed_0004);
        for _ in 0..1000 {
            let p = random_params(&mut rng);
            let st = euler_state(&mut rng);
            let r = rates(&p, &st);
            let (s, c) = st.theta.sin_cos();
            let terms = [
                p.R * p.I1 * r.phi_ddot * s * s,
                2.0 * p.R * p.I1 * st.phi_dot * st.theta_dot * s * c,
                -p.R * p.I3 * st.theta_dot * s * st.omega3,
                -p.R * p.I3 * p.alpha * r.omega3_dot,
                p.R * p.I3 * c * r.omega3_dot,
            ];
            let scale: f64 = terms.iter().map(|t| t.abs()).sum();
            let sum: f64 = terms.iter().sum();
            assert!(
                sum.abs() <= 1e-10 * scale,
                "dλ/dt = {sum:e}, scale {scale:e}"
            );
            // and the function is the printed one
            let lambda = jellett(&p, &st);
            let expected = p.R * (p.I1 * st.phi_dot * s * s - p.I3 * st.omega3 * (p.alpha - c));
            assert!(rel_err(lambda, expected) <= 1e-12);
        }
    }

    /// The total energy `E = 1/2 m |ṡ|² + 1/2 ω · L + m g s · ẑ` in the state
    /// variables, components in the frame `K = (x̂, ŷ, ẑ)`:
    /// `ṡ = v_A - ω × a`, `a = R (α sin θ x̂ + (α cos θ - 1) ẑ)`.
    fn energy(p: &Params, st: &EulerState) -> f64 {
        let (s, c) = st.theta.sin_cos();
        let xi = p.I3 * st.omega3 - p.I1 * st.phi_dot * c;
        // ω and L in K (section "Equations in Euler angles with respect to K",
        // with misprint 1 of ERRATA.md corrected: L_y = I1 θ̇).
        let w = [
            (st.omega3 - st.phi_dot * c) * s,
            st.theta_dot,
            st.phi_dot + c * (st.omega3 - st.phi_dot * c),
        ];
        let l = [xi * s, p.I1 * st.theta_dot, p.I1 * st.phi_dot + c * xi];
        let a = [p.R * p.alpha * s, 0.0, p.R * (p.alpha * c - 1.0)];
        let wxa = [
            w[1] * a[2] - w[2] * a[1],
            w[2] * a[0] - w[0] * a[2],
            w[0] * a[1] - w[1] * a[0],
        ];
        let v = [st.nu_x - wxa[0], st.nu_y - wxa[1], -wxa[2]];
        let s_z = p.R * (1.0 - p.alpha * c);
        0.5 * p.m * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2])
            + 0.5 * (w[0] * l[0] + w[1] * l[1] + w[2] * l[2])
            + p.m * p.g * s_z
    }

    /// `dE/dt = -μ g_n |v_A|²` (ERRATA.md: verified): unlike the residuals of
    /// the Euler form, this checks `g_n` itself, since it uses the vertical
    /// equation `m s̈_z = g_n - m g`. The time derivative of `E` along the
    /// rates is taken by a Richardson-extrapolated central difference.
    #[test]
    fn energy_dissipation_checks_g_n() {
        let mut rng = rng(0x5eed_0005);
        let mut worst = 0.0_f64;
        for case in 0..200 {
            let p = random_params(&mut rng);
            let st = euler_state(&mut rng);
            let r = rates(&p, &st);
            let along = |h: f64| EulerState {
                theta: st.theta + h * st.theta_dot,
                theta_dot: st.theta_dot + h * r.theta_ddot,
                phi_dot: st.phi_dot + h * r.phi_ddot,
                omega3: st.omega3 + h * r.omega3_dot,
                nu_x: st.nu_x + h * r.nu_x_dot,
                nu_y: st.nu_y + h * r.nu_y_dot,
            };
            let d = |h: f64| (energy(&p, &along(h)) - energy(&p, &along(-h))) / (2.0 * h);
            let h = 1e-5;
            let de_dt = (4.0 * d(h / 2.0) - d(h)) / 3.0;
            let expected = -p.mu * r.g_n * (st.nu_x * st.nu_x + st.nu_y * st.nu_y);
            // Scale: the rate of the kinetic energy of the spin, |I3 ω3 ω̇3| + |I1 θ̇ θ̈| + ...
            let scale = (p.I3 * st.omega3 * r.omega3_dot).abs()
                + (p.I1 * st.theta_dot * r.theta_ddot).abs()
                + (p.I1 * st.phi_dot * r.phi_ddot).abs()
                + expected.abs();
            worst = worst.max((de_dt - expected).abs() / scale);
            assert!(
                (de_dt - expected).abs() <= 1e-7 * scale,
                "case {case}: dE/dt = {de_dt:e}, -μ g_n |v_A|² = {expected:e}, scale {scale:e}"
            );
        }
        println!("worst relative error of dE/dt = -μ g_n |v_A|²: {worst:e}");
    }
}
