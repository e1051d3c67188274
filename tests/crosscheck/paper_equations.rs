//! The generated right-hand sides against the paper's explicit equations,
//! transcribed by hand in `tests/paper` (the independent cross-check), and
//! against right-hand sides from an independent derivation
//! (`tests/data/rhs-cases.json`).

use crate::support;

use support::*;
use tt_model::{ContactBody, EulerState, GlidingHst, TippeTop};

/// Relative difference allowed between the generated code and the transcription.
const TOLERANCE: f64 = 1e-10;

#[test]
fn tippe_top_equals_ddth_to_nu_y_with_g_n_tt_euler() {
    let mut r = rng(0x7070);
    let mut worst = 0.0f64;
    for case in 0..CASES {
        let body = random_tippe_top(&mut r);
        let state = random_state(&mut r);
        let generated = body.rates(&state);
        let paper = tt_paper::tippe_top::rates(&paper_tt(&body), &paper_state(&state));
        for ((name, a), (_, b)) in euler_rates(&generated)
            .into_iter()
            .zip(paper_euler_rates(&paper))
        {
            let d = relative_difference(a, b, 0.0);
            assert!(
                d <= TOLERANCE,
                "case {case} {body:?} {state:?}: {name} generated {a} paper {b} ({d:e})"
            );
            worst = worst.max(d);
        }
        let g_n = tt_paper::tippe_top::g_n(&paper_tt(&body), &paper_state(&state));
        assert!(relative_difference(body.g_n(&state), g_n, 0.0) <= TOLERANCE);
    }
    println!("tippe top: worst relative difference {worst:e} over {CASES} cases");
}

#[test]
fn gliding_hst_equals_eom_ghst_euler_1_to_5() {
    let mut r = rng(0x6157);
    let mut worst = 0.0f64;
    for case in 0..CASES {
        let body = random_gliding_hst(&mut r);
        let state = random_state(&mut r);
        let generated = body.rates(&state);
        let paper = tt_paper::gliding_hst::rates(&paper_hst(&body), &paper_state(&state));
        for ((name, a), (_, b)) in euler_rates(&generated)
            .into_iter()
            .zip(paper_euler_rates(&paper))
        {
            let d = relative_difference(a, b, 0.0);
            assert!(
                d <= TOLERANCE,
                "case {case}: {name} generated {a} paper {b} ({d:e})"
            );
            worst = worst.max(d);
        }
    }
    println!("gliding HST: worst relative difference {worst:e} over {CASES} cases");
}

#[test]
fn eccentric_cylinder_equals_the_solved_eom_euler_cyl_1() {
    let mut r = rng(0xC711);
    let mut worst = 0.0f64;
    for case in 0..CASES {
        let body = random_cylinder(&mut r);
        let state = random_planar_state(&mut r);
        let generated = body.rates(&state);
        let paper = tt_paper::eccentric_cylinder::rates(
            &paper_cylinder(&body),
            &paper_planar_state(&state),
        );
        let expected = [
            ("theta_ddot", paper.theta_ddot),
            ("nu_x_dot", paper.nu_x_dot),
            ("g_n", paper.g_n),
        ];
        for ((name, a), (_, b)) in planar_rates(&generated).into_iter().zip(expected) {
            let d = relative_difference(a, b, 0.0);
            assert!(
                d <= TOLERANCE,
                "case {case}: {name} generated {a} paper {b} ({d:e})"
            );
            worst = worst.max(d);
        }
    }
    println!("eccentric cylinder: worst relative difference {worst:e} over {CASES} cases");
}

fn state_of(case: &tt_paper::reference::ReferenceCase) -> EulerState {
    let s = &case.state;
    EulerState {
        theta: s.theta,
        theta_dot: s.theta_dot,
        phi_dot: s.phi_dot,
        omega3: s.omega3,
        nu_x: s.nu_x,
        nu_y: s.nu_y,
    }
}

fn params_in_order<B: ContactBody>(case: &tt_paper::reference::ReferenceCase) -> Vec<f64> {
    B::PARAMETERS
        .iter()
        .map(|p| {
            *case
                .params
                .get(*p)
                .unwrap_or_else(|| panic!("reference case lacks {p}"))
        })
        .collect()
}

#[test]
fn both_tops_reproduce_the_independent_derivation() {
    let tt_cases = tt_paper::reference::tippe_top_cases();
    let hst_cases = tt_paper::reference::gliding_hst_cases();
    assert!(!tt_cases.is_empty() && !hst_cases.is_empty());
    for case in &tt_cases {
        let body =
            TippeTop::from_parameters(&params_in_order::<TippeTop>(case)).expect("parameters");
        let got = body.rates(&state_of(case));
        for ((name, a), (_, b)) in euler_rates(&got)
            .into_iter()
            .zip(paper_euler_rates(&case.rates))
        {
            let d = relative_difference(a, b, 0.0);
            assert!(
                d <= TOLERANCE,
                "tippe top {name}: generated {a}, reference {b} ({d:e})"
            );
        }
    }
    for case in &hst_cases {
        let body =
            GlidingHst::from_parameters(&params_in_order::<GlidingHst>(case)).expect("parameters");
        let got = body.rates(&state_of(case));
        for ((name, a), (_, b)) in euler_rates(&got)
            .into_iter()
            .zip(paper_euler_rates(&case.rates))
        {
            let d = relative_difference(a, b, 0.0);
            assert!(
                d <= TOLERANCE,
                "gliding top {name}: generated {a}, reference {b} ({d:e})"
            );
        }
    }
}

#[test]
fn the_slice_interface_agrees_with_the_typed_one() {
    let mut r = rng(0x511CE);
    for _ in 0..100 {
        let body = random_tippe_top(&mut r);
        let state = random_state(&mut r);
        let y = state.to_array();
        let mut dydt = [0.0; 6];
        body.rhs(&y, &mut dydt);
        let rates = body.rates(&state);
        assert_eq!(
            dydt,
            [
                state.theta_dot,
                rates.theta_ddot,
                rates.phi_ddot,
                rates.omega3_dot,
                rates.nu_x_dot,
                rates.nu_y_dot
            ]
        );
        let mut out = vec![0.0; TippeTop::OUTPUTS.len()];
        body.outputs(&y, &mut out);
        assert_eq!(out[5], rates.g_n);
        assert_eq!(out[6], body.energy(&state));
        assert_eq!(out[7], body.jellett(&state));
        assert_eq!(body.normal_force(&y), body.g_n(&state));
        assert_eq!(TippeTop::from_parameters(&body.parameters()), Ok(body));
        // the prepared body computes the same rates, to the last bit or nearly
        let prepared = body.prepare();
        for ((name, a), (_, b)) in euler_rates(&prepared.rates(&state))
            .into_iter()
            .zip(euler_rates(&rates))
        {
            assert!(
                relative_difference(a, b, 0.0) <= 1e-14,
                "{name}: prepared {a}, direct {b}"
            );
        }
        let mut prepared_dydt = [0.0; 6];
        tt_model::PreparedBody::rhs(&prepared, &y, &mut prepared_dydt);
        assert_eq!(prepared_dydt[0], dydt[0]);
    }
}
