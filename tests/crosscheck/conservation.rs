//! Along the generated flow the energy decays as dE/dt = -mu g_n |v_A|^2 and
//! the Jellett integral is constant: checked on the generated functions by
//! differentiating along the generated right-hand side, and exactly in the engine.

use crate::support;

use support::*;
use tt_model::{ContactBody, EulerState, GlidingHst, TippeTop};
use tt_symbolic::{Derivation, Description, Poly, RationalFn, Var};

fn speed_squared(s: &EulerState) -> f64 {
    s.nu_x * s.nu_x + s.nu_y * s.nu_y
}

/// The relative tolerance of the differentiated invariants, against |q| / h.
const TOLERANCE: f64 = 1e-9;

#[test]
fn tippe_top_energy_decays_as_minus_mu_g_n_v_a_squared() {
    let mut r = rng(0xE7);
    for case in 0..CASES {
        let body = random_tippe_top(&mut r);
        let state = random_state(&mut r);
        let (rate, scale) = rate_along(&body, &state.to_array(), |y| body.total_energy(y));
        let expected = -body.mu * body.g_n(&state) * speed_squared(&state);
        assert!(
            (rate - expected).abs() <= TOLERANCE * scale,
            "case {case}: dE/dt = {rate:e}, -mu g_n |v_A|^2 = {expected:e} (scale {scale:e})"
        );
    }
}

#[test]
fn jellett_integral_is_constant_along_the_flow() {
    let mut r = rng(0x1A);
    for case in 0..CASES {
        let body = random_tippe_top(&mut r);
        let state = random_state(&mut r);
        let (rate, scale) = rate_along(&body, &state.to_array(), |y| {
            body.jellett(&EulerState::from_slice(y))
        });
        // lambda itself may vanish by cancellation: measure against the size of its terms
        let (s, c) = state.theta.sin_cos();
        let terms = (body.R * body.I1 * state.phi_dot * s * s).abs()
            + (body.R * (body.alpha - c) * body.I3 * state.omega3).abs();
        let scale = scale / body.jellett(&state).abs() * terms;
        assert!(
            rate.abs() <= TOLERANCE * scale,
            "case {case}: d lambda/dt = {rate:e} (scale {scale:e})"
        );
        // and it is -L . a = R I1 phidot sin^2 th - R (alpha - cos th) I3 omega3
        let paper = tt_paper::tippe_top::jellett(&paper_tt(&body), &paper_state(&state));
        assert!(relative_difference(body.jellett(&state), paper, terms) < 1e-12);
    }
}

#[test]
fn gliding_top_energy_decays_and_l3_is_kept() {
    let mut r = rng(0x6E);
    for case in 0..CASES {
        let body = random_gliding_hst(&mut r);
        let state = random_state(&mut r);
        let (rate, scale) = rate_along(&body, &state.to_array(), |y| body.total_energy(y));
        let expected = -body.mu * body.g_n(&state) * speed_squared(&state);
        assert!(
            (rate - expected).abs() <= TOLERANCE * scale,
            "case {case}: {rate:e} vs {expected:e}"
        );
        // the gliding top's -L . a is l L3 = l I3 omega3
        let l3 = tt_paper::gliding_hst::l3(&paper_hst(&body), &paper_state(&state));
        assert!(relative_difference(body.jellett(&state), body.l * l3, 0.0) < 1e-12);
    }
}

#[test]
fn the_engine_proves_the_energy_balance_exactly() {
    for text in [TippeTop::description(), GlidingHst::description()] {
        let d = Derivation::new(
            Description::parse(text)
                .expect("parses")
                .check()
                .expect("checks"),
        )
        .expect("derives");
        let rate = d.rate_along_flow(&d.energy).expect("energy rate");
        let mu = Poly::param("mu");
        let g_n = d.solution.rational()[5].clone();
        let (nx, ny) = (
            Poly::var(Var::State(tt_symbolic::Coord::NuX)),
            Poly::var(Var::State(tt_symbolic::Coord::NuY)),
        );
        let v2 = &(&nx * &nx) + &(&ny * &ny);
        let expected = g_n.mul_poly(&(&mu * &v2)).neg();
        assert!(
            rate.equals(&expected),
            "dE/dt is not -mu g_n |v_A|^2 for {text}"
        );
        let jellett = d.jellett.clone().expect("jellett");
        assert!(d.rate_along_flow(&jellett).expect("rate").is_zero());
        assert!(!RationalFn::poly(jellett).is_zero());
    }
}
