//! The gliding heavy symmetric top (HST): an axisymmetric top touching the
//! plane at a point `A` at distance `l` from its centre of mass along the
//! symmetry axis (`a = -l 3̂`), gliding with viscous friction
//! `F_f = -μ g_n v_A` (section "The gliding HST").
//!
//! Transcribed: the normal force printed just before (EOM_gHST_Euler_1), the
//! explicit equations (EOM_gHST_Euler_1)–(EOM_gHST_Euler_5), the integral
//! `L_3 = I3 ω3` and the function `L_z`. ERRATA.md lists them as verified.
//! They are the limit `R α = -l`, `R → 0` of the tippe top's equations.

use crate::{EulerRates, EulerState};

/// The parameters of the gliding HST (SI units).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Params {
    /// Mass `m` (kg).
    pub m: f64,
    /// Gravitational acceleration `g` (m/s²).
    pub g: f64,
    /// Distance `l` from the centre of mass to the contact point `A` (m).
    pub l: f64,
    /// Principal moment of inertia `I1 = I2` about the centre of mass (kg m²).
    pub I1: f64,
    /// Principal moment of inertia `I3` about the symmetry axis (kg m²).
    pub I3: f64,
    /// Viscous friction coefficient `μ` (s/m).
    pub mu: f64,
}

/// The normal force `g_n` of the gliding HST (the equation printed just before
/// (EOM_gHST_Euler_1)):
///
/// ```text
/// g_n = (m g I1 - m l (cos θ (I1 φ̇² sin²θ + I1 θ̇²) - I3 φ̇ ω3 sin²θ))
///     / (I1 + m l² sin²θ + m l² μ ν_x cos θ sin θ)
/// ```
pub fn g_n(p: &Params, s: &EulerState) -> f64 {
    let (sin, cos) = s.theta.sin_cos();
    g_n_at(p, s, sin, cos)
}

/// The gliding HST's `g_n` at given `sin θ`, `cos θ`, so that [`rates`]
/// computes them once.
#[inline]
fn g_n_at(p: &Params, st: &EulerState, s: f64, c: f64) -> f64 {
    let Params {
        m,
        g,
        l,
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
        - m * l
            * (c * (I1 * phi_dot.powi(2) * s.powi(2) + I1 * theta_dot.powi(2))
                - I3 * phi_dot * omega3 * s.powi(2)))
        / (I1 + m * l.powi(2) * s.powi(2) + m * l.powi(2) * mu * nu_x * c * s)
}

/// The right-hand side of the gliding HST: equations (EOM_gHST_Euler_1)–
/// (EOM_gHST_Euler_5), with [`g_n`] computed once:
///
/// ```text
/// θ̈   = 1/I1 (I1 φ̇² sin θ cos θ - I3 ω3 φ̇ sin θ + l μ g_n ν_x cos θ + l g_n sin θ)
/// φ̈   = 1/(I1 sin θ) (I3 ω3 θ̇ - 2 I1 θ̇ φ̇ cos θ + l μ g_n ν_y)
/// ω̇3  = 0
/// ν̇_x = l sin θ / I1 (I3 ω3 φ̇ cos θ + I1 (θ̇² + φ̇² sin²θ) - l g_n cos θ)
///       - μ g_n ν_x / (m I1) (I1 + m l² cos²θ) + ν_y φ̇
/// ν̇_y = -l I3 ω3 θ̇ / I1 - (I1 + m l²) / (m I1) μ g_n ν_y - ν_x φ̇
/// ```
pub fn rates(p: &Params, s: &EulerState) -> EulerRates {
    // `s` is sin θ below, as in the printed formulas; the state is `st`.
    let st = s;
    let Params {
        m, l, I1, I3, mu, ..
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

    // (EOM_gHST_Euler_1)
    let theta_ddot = 1.0 / I1
        * (I1 * phi_dot.powi(2) * s * c - I3 * omega3 * phi_dot * s
            + l * mu * g_n * nu_x * c
            + l * g_n * s);
    // (EOM_gHST_Euler_2)
    let phi_ddot = 1.0 / (I1 * s)
        * (I3 * omega3 * theta_dot - 2.0 * I1 * theta_dot * phi_dot * c + l * mu * g_n * nu_y);
    // (EOM_gHST_Euler_3)
    let omega3_dot = 0.0;
    // (EOM_gHST_Euler_4)
    let nu_x_dot = l * s / I1
        * (I3 * omega3 * phi_dot * c + I1 * (theta_dot.powi(2) + phi_dot.powi(2) * s.powi(2))
            - l * g_n * c)
        - mu * g_n * nu_x / (m * I1) * (I1 + m * l.powi(2) * c.powi(2))
        + nu_y * phi_dot;
    // (EOM_gHST_Euler_5)
    let nu_y_dot = -l * I3 * omega3 * theta_dot / I1
        - (I1 + m * l.powi(2)) / (m * I1) * mu * g_n * nu_y
        - nu_x * phi_dot;

    EulerRates {
        theta_ddot,
        phi_ddot,
        omega3_dot,
        nu_x_dot,
        nu_y_dot,
        g_n,
    }
}

/// The integral of motion `L_3 = I3 ω3` of the gliding HST (after
/// (EOM_gHST_Euler_5)).
pub fn l3(p: &Params, s: &EulerState) -> f64 {
    p.I3 * s.omega3
}

/// `L_z = I1* φ̇ sin²θ + I3 ω3 cos θ`, `I1* = I1 + m l²` (after
/// (EOM_gHST_Euler_5)): the vertical angular momentum about `A`, an integral
/// for the HST with fixed `A` but not for the gliding one, where
/// `dL_z/dt = I3 sin θ / I1 m l² ω3 θ̇ + I1* sin θ / I1 l μ g_n ν_y`.
pub fn lz(p: &Params, s: &EulerState) -> f64 {
    let I1_star = p.I1 + p.m * p.l.powi(2);
    let (sin, cos) = s.theta.sin_cos();
    I1_star * s.phi_dot * sin.powi(2) + p.I3 * s.omega3 * cos
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_support::{euler_state, rel_err, rng, uniform};
    use crate::tippe_top;
    use rand::rngs::StdRng;

    /// A random gliding HST: `l` of the order of a TT's `R`, inertias ~ m l².
    fn random_params(rng: &mut StdRng) -> Params {
        let m = uniform(rng, 0.01, 0.05);
        let l = uniform(rng, 0.003, 0.03);
        Params {
            m,
            g: 9.81,
            l,
            I1: uniform(rng, 0.3, 0.5) * m * 4e-4,
            I3: uniform(rng, 0.3, 0.5) * m * 4e-4,
            mu: uniform(rng, 0.0, 1.0),
        }
    }

    /// (2) `rates` reproduces the gliding-HST cases of `rhs-cases.json`.
    #[test]
    fn rates_reproduce_reference_cases() {
        let cases = crate::reference::gliding_hst_cases();
        assert!(!cases.is_empty());
        for (i, case) in cases.iter().enumerate() {
            let q = &case.params;
            let p = Params {
                m: q["m"],
                g: q["g"],
                l: q["l"],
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
                assert!(ok, "gliding_hst case {i}: {name} = {a:e}, reference {b:e}");
            }
        }
    }

    /// The printed `dL_z/dt` agrees with the derivative of [`lz`] along [`rates`]:
    /// `d/dt L_z = I1* (φ̈ sin²θ + 2 φ̇ θ̇ sin θ cos θ) + I3 (ω̇3 cos θ - ω3 θ̇ sin θ)`.
    #[test]
    fn lz_derivative_is_the_printed_one() {
        let mut rng = rng(0x5eed_0101);
        for case in 0..1000 {
            let p = random_params(&mut rng);
            let st = euler_state(&mut rng);
            let r = rates(&p, &st);
            let (s, c) = st.theta.sin_cos();
            let i1s = p.I1 + p.m * p.l * p.l;
            let along = [
                i1s * r.phi_ddot * s * s,
                2.0 * i1s * st.phi_dot * st.theta_dot * s * c,
                p.I3 * r.omega3_dot * c,
                -p.I3 * st.omega3 * st.theta_dot * s,
            ];
            let printed = [
                p.I3 * s / p.I1 * p.m * p.l * p.l * st.omega3 * st.theta_dot,
                i1s * s / p.I1 * p.l * p.mu * r.g_n * st.nu_y,
            ];
            let scale: f64 = along.iter().chain(&printed).map(|t| t.abs()).sum();
            let diff = along.iter().sum::<f64>() - printed.iter().sum::<f64>();
            assert!(
                diff.abs() <= 1e-10 * scale,
                "case {case}: {diff:e} / {scale:e}"
            );
            assert_eq!(l3(&p, &st), p.I3 * st.omega3);
            let lz_terms = [i1s * st.phi_dot * s * s, p.I3 * st.omega3 * c];
            let lz_scale = lz_terms[0].abs() + lz_terms[1].abs();
            assert!((lz(&p, &st) - lz_terms[0] - lz_terms[1]).abs() <= 1e-14 * lz_scale);
        }
    }

    /// The limit `R α = -l`, `R → 0` of the TT equations is the gliding HST,
    /// with error O(R) (ERRATA.md: verified).
    #[test]
    fn tippe_top_limit_is_the_gliding_hst() {
        let mut rng = rng(0x5eed_0102);
        let (mut worst1, mut worst_ratio) = (0.0_f64, 0.0_f64);
        for case in 0..200 {
            let p = random_params(&mut rng);
            let st = euler_state(&mut rng);
            let want = rates(&p, &st);
            let err_at = |R: f64| {
                let tt = tippe_top::Params {
                    m: p.m,
                    g: p.g,
                    R,
                    alpha: -p.l / R,
                    I1: p.I1,
                    I3: p.I3,
                    mu: p.mu,
                };
                let got = tippe_top::rates(&tt, &st);
                [
                    rel_err(got.theta_ddot, want.theta_ddot),
                    rel_err(got.phi_ddot, want.phi_ddot),
                    (got.omega3_dot - want.omega3_dot).abs()
                        / (p.l * p.mu * want.g_n * st.nu_y / p.I3).abs(),
                    rel_err(got.nu_x_dot, want.nu_x_dot),
                    rel_err(got.nu_y_dot, want.nu_y_dot),
                    rel_err(got.g_n, want.g_n),
                ]
                .into_iter()
                .fold(0.0_f64, f64::max)
            };
            let (e1, e2) = (err_at(1e-7), err_at(1e-8));
            worst1 = worst1.max(e1);
            worst_ratio = worst_ratio.max(e2 / e1);
            // O(R): at R = 1e-7 the error is at most ~5e-4 (loose: some
            // components nearly cancel), and it falls with R.
            assert!(e1 < 5e-3, "case {case}: relative error {e1:e} at R = 1e-7");
            assert!(
                e2 < 0.2 * e1 + 1e-9,
                "case {case}: error does not fall like R: {e1:e} -> {e2:e}"
            );
        }
        println!(
            "TT -> gliding HST: worst error {worst1:e} at R = 1e-7, worst ratio {worst_ratio:e} from R = 1e-7 to 1e-8"
        );
    }
}
