//! The limit alpha R = -l, R -> 0 takes the tippe top to the gliding heavy
//! symmetric top: numerically, with first-order error, and symbolically in the
//! engine, on the descriptions the bodies were generated from.

#![allow(non_snake_case)]

use crate::support;

use support::*;
use tt_model::{ContactBody, GlidingHst, TippeTop};
use tt_symbolic::limit::{error_order, scaling_limit};
use tt_symbolic::{Derivation, Description, Poly, RationalFn, Var};

/// The tippe top with the gliding top's l, at radius `R` and alpha = -l/R.
fn stretched(hst: &GlidingHst, R: f64) -> TippeTop {
    TippeTop {
        m: hst.m,
        g: hst.g,
        R,
        alpha: -hst.l / R,
        I1: hst.I1,
        I3: hst.I3,
        mu: hst.mu,
    }
}

/// The largest relative difference of the rates, each against its own size.
fn distance(a: &tt_model::EulerRates, b: &tt_model::EulerRates, scale: f64) -> f64 {
    euler_rates(a)
        .into_iter()
        .zip(euler_rates(b))
        .map(|((_, x), (_, y))| relative_difference(x, y, scale))
        .fold(0.0, f64::max)
}

#[test]
fn tippe_top_tends_to_the_gliding_top_with_first_order_error() {
    let mut r = rng(0x11417);
    for case in 0..200 {
        let hst = random_gliding_hst(&mut r);
        let state = random_state(&mut r);
        let target = hst.rates(&state);
        // every component is measured against the largest rate (omega3' of the
        // gliding top vanishes, the tippe top's is O(R))
        let scale = euler_rates(&target)
            .iter()
            .map(|(_, v)| v.abs())
            .fold(0.0, f64::max);
        let R = 1e-3 * hst.l;
        let e1 = distance(&stretched(&hst, R).rates(&state), &target, scale);
        let e2 = distance(&stretched(&hst, R / 10.0).rates(&state), &target, scale);
        assert!(
            e1 < 1e-2,
            "case {case}: error {e1:e} at R = {R:e} is not small"
        );
        let ratio = e2 / e1;
        assert!(
            (0.07..0.13).contains(&ratio),
            "case {case}: error {e1:e} at R, {e2:e} at R/10: ratio {ratio} is not first order"
        );
    }
}

fn derivation<B: ContactBody>() -> Derivation {
    let d = Description::parse(B::description()).expect("the embedded description parses");
    Derivation::new(d.check().expect("and checks")).expect("and derives")
}

#[test]
fn the_symbolic_limit_of_the_tippe_top_is_the_gliding_top() {
    let tt = derivation::<TippeTop>();
    let hst = derivation::<GlidingHst>();
    assert_eq!(tt.solution.unknowns, hst.solution.unknowns);
    let alpha = Var::param("alpha");
    let radius = Var::param("R");
    let minus_l = -&Poly::param("l");
    let tt_solved = tt.solution.rational();
    let hst_solved = hst.solution.rational();
    for ((u, f), g) in tt.solution.unknowns.iter().zip(&tt_solved).zip(&hst_solved) {
        let lim =
            scaling_limit(f, &alpha, &minus_l, &radius).unwrap_or_else(|e| panic!("{u}: {e:?}"));
        assert!(
            lim.equals(g),
            "{u}: the limit of the tippe top's expression is not the gliding top's"
        );
        // and the error is of first order in R (or vanishes identically)
        if !f.sub(g).is_zero() {
            assert_eq!(error_order(f, g, &alpha, &minus_l, &radius), Some(1), "{u}");
        }
    }
    // The energy tends to the gliding top's, and so does the Jellett integral,
    // -L . a -> l L3, which for the gliding top is its conserved L3 times l.
    let e = scaling_limit(
        &RationalFn::poly(tt.energy.clone()),
        &alpha,
        &minus_l,
        &radius,
    )
    .expect("energy");
    assert!(e.equals(&RationalFn::poly(hst.energy.clone())));
    let tt_j = tt
        .jellett
        .clone()
        .expect("the tippe top has a Jellett integral");
    let hst_j = hst.jellett.clone().expect("the gliding top has one too");
    let j = scaling_limit(&RationalFn::poly(tt_j), &alpha, &minus_l, &radius).expect("jellett");
    assert!(j.equals(&RationalFn::poly(hst_j)));
}
