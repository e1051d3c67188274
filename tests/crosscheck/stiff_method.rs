//! The stiff method (`Method::Radau5`) against converged DOP853 references, in
//! the vector form that `tt simulate` integrates.
//!
//! "Agree" here: at every sample (every 0.01 s) and at the end, every
//! coordinate of the vector state (L, e3, r') differs from the reference's by
//! at most the bound times the scale of its block, the largest Euclidean norm
//! of that block (|L|, |e3| = 1, |r'|) over the reference's samples. The
//! references are DOP853 at rtol 1e-14, atol 1e-16; the runs under test use
//! atol = rtol / 100.
//!
//! Radau5 of differential-equations 0.7.0 with scalar tolerances ran at an
//! effective tolerance near 1e-3 whatever was asked (24 steps over the
//! default 12 s at rtol 1e-12, ending at theta = 0.0145 instead of 3.1401),
//! and stopped with a false vanishing denominator at mu = 1e5; its stale LU
//! factors made the step size collapse at atol = rtol / 100. Both are fixed
//! in the vendored crate (docs/integration.md).

use crate::support;

use support::{PAPER_START, paper_top};
use tt_model::simulate::{
    Dynamics, Method, Options, Outcome, StopReason, VectorEquations, simulate,
};
use tt_model::{TippeTop, VectorForm};

/// The tolerances under test.
const TOLERANCES: [f64; 4] = [1e-6, 1e-8, 1e-10, 1e-12];

/// A vector-form run of `top` from the paper's start, as `tt simulate` makes it.
fn run(top: TippeTop, method: Method, rtol: f64, atol: f64, t_end: f64) -> Outcome {
    let y0 = top.euler_to_vector(&PAPER_START);
    let options = Options {
        t_end,
        rtol,
        atol,
        method,
        ..Options::default()
    };
    simulate(&VectorEquations::new(top), &y0, &options).expect("valid inputs")
}

/// The converged reference.
fn reference(top: TippeTop, t_end: f64) -> Outcome {
    let outcome = run(top, Method::Dop853, 1e-14, 1e-16, t_end);
    assert_eq!(outcome.stop, StopReason::Completed, "{}", outcome.stop);
    outcome
}

/// The blocks of the vector state: L, e3, r'.
const BLOCKS: [std::ops::Range<usize>; 3] = [0..3, 3..6, 6..8];

/// The largest norm of each block over the reference's samples.
fn scales(reference: &Outcome) -> [f64; 3] {
    BLOCKS.map(|block| {
        reference
            .samples
            .iter()
            .map(|s| s.y[block.clone()].iter().map(|v| v * v).sum::<f64>().sqrt())
            .fold(0.0, f64::max)
    })
}

/// The largest difference of `a` and `b`, coordinate by coordinate, relative
/// to the scale of its block.
fn deviation(scale: &[f64; 3], a: &[f64], b: &[f64]) -> f64 {
    BLOCKS
        .iter()
        .zip(scale)
        .flat_map(|(block, scale)| block.clone().map(move |i| (a[i] - b[i]).abs() / scale))
        .fold(0.0, f64::max)
}

/// The largest deviation of `outcome` from `reference` over the samples at
/// `t <= until`, and at the end (if the two runs end at the same time).
fn deviations(outcome: &Outcome, reference: &Outcome, until: f64) -> (f64, Option<f64>) {
    let scale = scales(reference);
    let samples = outcome
        .samples
        .iter()
        .zip(&reference.samples)
        .take_while(|(s, _)| s.t <= until + 1e-9)
        .map(|(s, r)| {
            assert_eq!(s.t, r.t);
            deviation(&scale, &s.y, &r.y)
        })
        .fold(0.0, f64::max);
    let end = (outcome.last.t == reference.last.t)
        .then(|| deviation(&scale, &outcome.last.y, &reference.last.y));
    (samples, end)
}

/// Runs Radau5 at each tolerance over `t_end` and checks that it completes
/// and agrees with `reference` to within `bound(rtol)` over the samples at
/// `t <= until` (and at the end if `until >= t_end`).
fn check(mu: f64, t_end: f64, reference: &Outcome, until: f64, bound: impl Fn(f64) -> f64) {
    let mut previous_steps = 0;
    for rtol in TOLERANCES {
        let outcome = run(paper_top(mu), Method::Radau5, rtol, rtol * 1e-2, t_end);
        assert_eq!(
            outcome.stop,
            StopReason::Completed,
            "mu = {mu}, rtol {rtol:e}: {}",
            outcome.stop
        );
        assert_eq!(outcome.samples.len(), (t_end / 0.01).round() as usize + 1);
        assert!(outcome.samples.len() >= reference.samples.len());
        assert!(outcome.stats.jacobian_evaluations > 0);
        // A tighter tolerance takes more steps (the scalar tolerances of the
        // library ran every tolerance at about 1e-3, with the same steps).
        assert!(outcome.stats.accepted_steps > previous_steps);
        previous_steps = outcome.stats.accepted_steps;
        let (samples, end) = deviations(&outcome, reference, until);
        let end = if until >= t_end {
            end.expect("both runs end at t_end")
        } else {
            0.0
        };
        eprintln!(
            "mu = {mu}, t <= {until} s, rtol {rtol:e}: {} steps, samples {samples:.1e} ({:.0} rtol), end {}",
            outcome.stats.accepted_steps,
            samples / rtol,
            if until >= t_end {
                format!("{end:.1e} ({:.0} rtol)", end / rtol)
            } else {
                "-".into()
            }
        );
        let bound = bound(rtol);
        assert!(
            samples <= bound && end <= bound,
            "mu = {mu}, rtol {rtol:e}: deviation {samples:e} (samples), {end:e} (end) > {bound:e}"
        );
    }
}

/// The default top over its first second (2 to 33 rtol measured; DOP853: 3
/// to 4). Over the whole 12 s the samples during the rise (3 to 6 s) are off
/// by 6e3 to 2e4 rtol for DOP853 and 3e4 to 3e5 rtol for Radau5 (theta,
/// omega3 and the gliding velocity relative to their largest values): the
/// rise amplifies the local errors.
#[test]
fn radau5_agrees_with_converged_dop853_on_the_default_top() {
    let reference = reference(paper_top(0.3), 1.0);
    check(0.3, 1.0, &reference, 1.0, |rtol| 100.0 * rtol);
}

/// mu = 50 over 2 s (it has risen to theta = 1.98 by then). The rise from
/// 1.2 s on amplifies local errors some 1e4-fold: DOP853 itself, at the same
/// tolerances, ends 2e3 to 5e3 rtol from the reference, Radau5 9e3 to 1e5
/// rtol (its global error goes as rtol^(5/6) under Hairer's tolerance
/// transformation). So: 100 rtol over the first 0.5 s (2 to 34 rtol
/// measured), 1e6 rtol over the whole run and at its end.
#[test]
fn radau5_agrees_with_converged_dop853_at_mu_50() {
    let reference = reference(paper_top(50.0), 2.0);
    check(50.0, 2.0, &reference, 0.5, |rtol| 100.0 * rtol);
    check(50.0, 2.0, &reference, 2.0, |rtol| 1e6 * rtol);
}

/// mu = 1e5 over 1 s: the denominator of g_n stays near -1 (a run with the
/// library's scalar tolerances stopped with a false InvalidModel). DOP853 is
/// limited by stability there (350,000 steps a second whatever the
/// tolerance, 16 s in a debug build): the reference covers the first 0.2 s.
#[test]
fn radau5_completes_and_agrees_with_converged_dop853_at_mu_1e5() {
    let top = paper_top(1e5);
    let reference = reference(top, 0.2);
    // Radau5 runs the whole second, compared over the reference's 0.2 s.
    check(1e5, 1.0, &reference, 0.2, |rtol| 100.0 * rtol);
    let outcome = run(top, Method::Radau5, 1e-10, 1e-12, 1.0);
    for sample in &outcome.samples {
        assert!(
            (sample.g_n_denominator + 1.0).abs() < 0.05,
            "t = {}: {}",
            sample.t,
            sample.g_n_denominator
        );
    }
}

/// The analytic Jacobian of the vector form, which Radau5 uses in Newton's
/// iteration and in its error estimate, against central differences of the
/// right-hand side at states along the runs above (the best of a few
/// difference steps, relative to the size of the Jacobian's row).
#[test]
fn the_vector_jacobian_is_right_along_the_runs() {
    for (mu, t_end) in [(0.3, 12.0), (50.0, 2.0), (1e5, 0.05)] {
        let top = paper_top(mu);
        let form = VectorEquations::new(top);
        let outcome = run(top, Method::Dop853, 1e-10, 1e-12, t_end);
        assert_eq!(outcome.stop, StopReason::Completed);
        let n = form.dim();
        for sample in outcome.samples.iter().step_by(20) {
            let y = &sample.y;
            let mut jac = vec![0.0; n * n];
            assert!(form.jacobian(y, &mut jac));
            for j in 0..n {
                let mut best = vec![f64::INFINITY; n];
                for step in [1e-4, 1e-5, 1e-6, 1e-7] {
                    let h = step * y[j].abs().max(1e-4);
                    let (mut plus, mut minus) = (y.clone(), y.clone());
                    plus[j] += h;
                    minus[j] -= h;
                    let (mut f_plus, mut f_minus) = (vec![0.0; n], vec![0.0; n]);
                    form.rhs(&plus, &mut f_plus);
                    form.rhs(&minus, &mut f_minus);
                    for i in 0..n {
                        let difference = (f_plus[i] - f_minus[i]) / (2.0 * h);
                        let row = jac[i * n..(i + 1) * n]
                            .iter()
                            .fold(f64::MIN_POSITIVE, |a, b| a.max(b.abs()));
                        best[i] = best[i].min((difference - jac[i * n + j]).abs() / row);
                    }
                }
                for (i, error) in best.iter().enumerate() {
                    assert!(
                        *error < 1e-6,
                        "mu = {mu}, t = {}: d f{i} / d y{j} off by {error:e}",
                        sample.t
                    );
                }
            }
        }
    }
}

/// The default 12 s run, whose rise a tolerance of about 1e-3 (what the
/// library's scalar tolerances amounted to) misses, at the tolerances of the
/// bug report and at atol = rtol / 100, where the library's stale LU factors
/// made the step size collapse near t = 5 s: it completes, inverted, and
/// ends where DOP853 does (the inverted state attracts, so the end agrees
/// better than the samples during the rise).
#[test]
fn radau5_inverts_the_default_top_over_12_s() {
    let top = paper_top(0.3);
    let reference = reference(top, 12.0);
    let scale = scales(&reference);
    eprintln!("scales of L, e3, r': {scale:?}");
    for (rtol, atol) in [(1e-8, 1e-10), (1e-12, 1e-12)] {
        let outcome = run(top, Method::Radau5, rtol, atol, 12.0);
        assert_eq!(
            outcome.stop,
            StopReason::Completed,
            "rtol {rtol:e}: {}",
            outcome.stop
        );
        let end = deviation(&scale, &outcome.last.y, &reference.last.y);
        eprintln!(
            "mu = 0.3, 12 s, rtol {rtol:e}, atol {atol:e}: {} steps, theta(12 s) = {}, end {end:.1e} ({:.0} rtol)",
            outcome.stats.accepted_steps,
            outcome.last.theta(),
            end / rtol
        );
        assert!((outcome.last.theta() - reference.last.theta()).abs() < 1e-6);
        // atol = 1e-12 is 2e-9 of the largest |L| (5.0e-4 N m s): it controls L then.
        let bound = 100.0 * rtol.max(atol / scale.iter().fold(f64::INFINITY, |a, &b| a.min(b)));
        assert!(end < bound, "rtol {rtol:e}: {end:e} > {bound:e}");
    }
}
