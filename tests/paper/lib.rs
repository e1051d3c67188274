//! Hand transcription of the explicit equations of N. Rutstam, "Tippe Top
//! Equations and Equations for the Related Mechanical Systems", SIGMA 8 (2012)
//! 019 (`shared/paper/tippe-top-equations.tex`).
//!
//! This crate is the independent cross-check the test suite and the
//! benchmarks compare the generated equations of motion against. Every
//! function transcribes one printed formula as it stands (in the corrected
//! form where `shared/paper/ERRATA.md` lists a misprint; none of the formulas
//! transcribed here is among the misprints), names the paper's `\label` in its
//! documentation and keeps the paper's symbols (`R`, `I1`, `I3`, ...). The
//! transcriptions are deliberately plain: `sin θ` and `cos θ` are computed once
//! per function and the normal force `g_n` once per right-hand side, with no
//! further hand optimisation, so that they also serve as the speed baseline.
//!
//! Units are SI, angles in radians. The state of a body in space is
//! `(θ, θ̇, φ̇, ω3, ν_x, ν_y)` ([`EulerState`]); that of the planar eccentric
//! cylinder is `(θ, θ̇, ν_x)` ([`PlanarState`]).
//!
//! - [`tippe_top`]: the tippe top (TT), (ddth)–(nu_y) with (g_n_TT_euler),
//!   the Euler-angle form (EOM_TT_Euler_1)–(EOM_TT_Euler_5), the Jellett
//!   integral and the tumbling solutions (om_phi_equs).
//! - [`gliding_hst`]: the gliding heavy symmetric top,
//!   (EOM_gHST_Euler_1)–(EOM_gHST_Euler_5) with its `g_n`, `L_3` and `L_z`.
//! - [`eccentric_cylinder`]: the gliding eccentric cylinder, the solved form of
//!   (EOM_euler_cyl_1) with its `g_n` and the exponential solution for `α = 0`.
//! - [`reference`](mod@reference): the reference right-hand sides of `tests/data/rhs-cases.json`.
#![allow(non_snake_case)]
#![warn(missing_docs)]
// The README's Rust examples run as this crate's doctests, where a warning
// (a lint a user's crate would show, an unused import) is an error; only
// dead code is allowed, as the examples define bodies they do not all use.
#![doc(test(attr(deny(warnings), allow(dead_code))))]

/// The README's Rust examples, compiled and run by `cargo test --doc`.
#[cfg(doctest)]
#[doc = include_str!("../../README.md")]
pub struct ReadmeExamples;

pub mod eccentric_cylinder;
pub mod gliding_hst;
pub mod reference;
pub mod rolling_tippe_top;
pub mod tippe_top;

/// The state `(θ, θ̇, φ̇, ω3, ν_x, ν_y)` of an axisymmetric body in space in the
/// paper's Euler-angle variables (section "Notation and a model for the TT":
/// `ω = -φ̇ sin θ 1̂ + θ̇ 2̂ + ω3 3̂`, `v_A = ν_x cos θ 1̂ + ν_y 2̂ + ν_x sin θ 3̂`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EulerState {
    /// Inclination `θ` of the symmetry axis `3̂` from the vertical `ẑ` (rad).
    pub theta: f64,
    /// `θ̇` (rad/s).
    pub theta_dot: f64,
    /// Precession rate `φ̇` (rad/s).
    pub phi_dot: f64,
    /// `ω3 = ψ̇ + φ̇ cos θ`, the `3̂`-component of the angular velocity (rad/s).
    pub omega3: f64,
    /// `ν_x`, the component of the gliding velocity `v_A` along `2̂ × ẑ` (m/s).
    pub nu_x: f64,
    /// `ν_y`, the component of the gliding velocity `v_A` along `2̂` (m/s).
    pub nu_y: f64,
}

/// The highest derivatives `(θ̈, φ̈, ω̇3, ν̇_x, ν̇_y)` of an [`EulerState`] and the
/// normal force `g_n` they were computed with.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EulerRates {
    /// `θ̈` (rad/s²).
    pub theta_ddot: f64,
    /// `φ̈` (rad/s²).
    pub phi_ddot: f64,
    /// `ω̇3` (rad/s²).
    pub omega3_dot: f64,
    /// `ν̇_x` (m/s²).
    pub nu_x_dot: f64,
    /// `ν̇_y` (m/s²).
    pub nu_y_dot: f64,
    /// The normal reaction force `g_n` (N).
    pub g_n: f64,
}

/// The state `(θ, θ̇, ν_x)` of the planar eccentric cylinder (section "The
/// gliding eccentric cylinder": `ω = θ̇ 2̂`, `v_A = ν_x x̂`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlanarState {
    /// Angle `θ` between `ẑ` and `3̂` (rad).
    pub theta: f64,
    /// `θ̇` (rad/s).
    pub theta_dot: f64,
    /// Gliding velocity `ν_x` of the contact point along `x̂` (m/s).
    pub nu_x: f64,
}

/// The highest derivatives `(θ̈, ν̇_x)` of a [`PlanarState`] and the normal force
/// `g_n` they were computed with.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlanarRates {
    /// `θ̈` (rad/s²).
    pub theta_ddot: f64,
    /// `ν̇_x` (m/s²).
    pub nu_x_dot: f64,
    /// The normal reaction force `g_n` (N).
    pub g_n: f64,
}

/// Shared helpers of the unit tests: a seeded RNG and the relative error.
#[cfg(test)]
pub(crate) mod test_support {
    use rand::rngs::StdRng;
    use rand::{Rng, SeedableRng};

    /// The seeded generator every test draws from (reproducible runs).
    pub fn rng(seed: u64) -> StdRng {
        StdRng::seed_from_u64(seed)
    }

    /// Uniform in `[lo, hi)`.
    pub fn uniform(rng: &mut StdRng, lo: f64, hi: f64) -> f64 {
        rng.random_range(lo..hi)
    }

    /// Uniform in `[lo, hi)` with a random sign.
    pub fn signed(rng: &mut StdRng, lo: f64, hi: f64) -> f64 {
        let magnitude = uniform(rng, lo, hi);
        if rng.random_bool(0.5) {
            magnitude
        } else {
            -magnitude
        }
    }

    /// A random state in the ranges of the tests: `θ ∈ [0.2, π - 0.2]`, angular
    /// velocities of magnitude 1–50 rad/s, gliding velocities up to 0.1 m/s.
    pub fn euler_state(rng: &mut StdRng) -> crate::EulerState {
        crate::EulerState {
            theta: uniform(rng, 0.2, std::f64::consts::PI - 0.2),
            theta_dot: signed(rng, 1.0, 50.0),
            phi_dot: signed(rng, 1.0, 50.0),
            omega3: signed(rng, 1.0, 50.0),
            nu_x: uniform(rng, -0.1, 0.1),
            nu_y: uniform(rng, -0.1, 0.1),
        }
    }

    /// `|a - b| / |b|`, or `|a|` where `b == 0`.
    pub fn rel_err(a: f64, b: f64) -> f64 {
        if b == 0.0 {
            a.abs()
        } else {
            (a - b).abs() / b.abs()
        }
    }
}
