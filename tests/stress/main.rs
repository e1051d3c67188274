//! The stress test: thousands of seeded random valid bodies and initial
//! states, each integrated for 5 s. The ranges reach far past the paper's
//! tops: fast nutation and precession that throw the body off the plane
//! (lift-off), friction large enough that the equations are not defined at
//! the start (the denominator of g_n on the wrong side), and stiff runs.
//! Every run must end in one of the four outcomes the model allows
//! (completed, lift-off, invalid model, left the domain of its description:
//! a gliding top whose centre of mass comes down to the plane, a disk that
//! lands flat), with every kept sample finite, the
//! energy never increasing and the Jellett integral kept; the count of each
//! outcome is printed (`cargo test --release --test stress -- --nocapture`).

#[path = "../crosscheck/support.rs"]
mod support;

use std::collections::BTreeMap;
use std::f64::consts::PI;

use rand::Rng;
use rand::rngs::StdRng;
use support::rng;
use tt_model::simulate::{
    EulerEquations, InputError, Method, Options, Outcome, StopReason, VectorEquations, simulate,
};
use tt_model::{
    ContactBody, EccentricCylinder, EulerDiskGliding, GlidingHst, SpinningEgg, TippeTop, VectorForm,
};

/// How many runs of each body.
const RUNS_PER_BODY: usize = 500;

/// The simulated time of each run (s).
const T_END: f64 = 5.0;

/// The largest energy increase allowed, relative to |E(0)| + m g |a| (a bound
/// of the terms of E; friction only dissipates, so an increase is the solver's error).
const ENERGY_INCREASE: f64 = 1e-6;

/// The largest drift of the Jellett integral allowed over a run, relative to
/// |lambda(0)| + max |L| |a| (the size of the terms it sums).
const JELLETT_DRIFT: f64 = 1e-6;

/// The options of every run: the tolerances of `tt simulate` (rtol 1e-10,
/// atol 1e-12) and coarse samples.
fn options(method: Method) -> Options {
    Options {
        t_end: T_END,
        dt: 0.05,
        method,
        ..Options::default()
    }
}

/// A valid axisymmetric body's moments of inertia: I1 and I3 as fractions of
/// `m r^2` within the triangle inequality I3 <= 2 I1.
fn moments(r: &mut StdRng, m: f64, length: f64) -> (f64, f64) {
    let i1 = r.random_range(0.1..0.8) * m * length * length;
    let i3 = r.random_range(0.1..2.0) * i1;
    (i1, i3)
}

/// Friction from none through the paper's 0.3 to values where the model is
/// not defined at gliding states (mu of tens of s/m).
fn friction(r: &mut StdRng) -> f64 {
    match r.random_range(0..10) {
        0 => 0.0,
        1..=7 => r.random_range(0.0..2.0),
        _ => r.random_range(2.0..80.0),
    }
}

/// An initial state of a body in space: any inclination (the vector form has
/// no singularity); half of them spinning gently, like the paper's tops, and
/// half with nutation and precession rates that make the body jump.
fn spatial_state(r: &mut StdRng) -> [f64; 6] {
    let (theta_dot, phi_dot, nu) = if r.random_bool(0.5) {
        (30.0, 60.0, 0.5)
    } else {
        (2.0, 10.0, 0.1)
    };
    [
        r.random_range(0.0..PI),
        r.random_range(-theta_dot..theta_dot),
        r.random_range(-phi_dot..phi_dot),
        r.random_range(-300.0..300.0),
        r.random_range(-nu..nu),
        r.random_range(-nu..nu),
    ]
}

fn tippe_top(r: &mut StdRng) -> TippeTop {
    let m = r.random_range(0.005..0.2);
    let big_r = r.random_range(0.005..0.05);
    let (i1, i3) = moments(r, m, big_r);
    let values = [
        m,
        9.81,
        big_r,
        r.random_range(0.0..0.95),
        i1,
        i3,
        friction(r),
    ];
    TippeTop::from_parameters(&values).expect("the sampled parameters are valid")
}

fn gliding_top(r: &mut StdRng) -> GlidingHst {
    let m = r.random_range(0.005..0.2);
    let l = r.random_range(0.005..0.05);
    let (i1, i3) = moments(r, m, l);
    let values = [m, 9.81, l, i1, i3, friction(r)];
    GlidingHst::from_parameters(&values).expect("the sampled parameters are valid")
}

fn cylinder(r: &mut StdRng) -> EccentricCylinder {
    let m = r.random_range(0.01..1.0);
    let big_r = r.random_range(0.01..0.1);
    let i = r.random_range(0.1..0.8) * m * big_r * big_r;
    let values = [m, 9.81, big_r, r.random_range(0.0..0.95), i, friction(r)];
    EccentricCylinder::from_parameters(&values).expect("the sampled parameters are valid")
}

fn egg(r: &mut StdRng) -> SpinningEgg {
    let m = r.random_range(0.005..0.2);
    let a = r.random_range(0.005..0.05);
    let b = a * r.random_range(1.0..2.0);
    let h = a * r.random_range(0.0..0.5);
    // a uniform spheroid's moments, varied
    let i1 = m * (a * a + b * b) / 5.0 * r.random_range(0.8..1.2);
    let i3: f64 = 2.0 * m * a * a / 5.0 * r.random_range(0.8..1.2);
    let i3 = i3.min(2.0 * i1);
    let values = [m, 9.81, a, b, h, i1, i3, friction(r)];
    SpinningEgg::from_parameters(&values).expect("the sampled parameters are valid")
}

fn disk(r: &mut StdRng) -> EulerDiskGliding {
    let m = r.random_range(0.005..0.5);
    let big_r = r.random_range(0.01..0.1);
    let (i1, i3) = moments(r, m, big_r);
    let values = [m, 9.81, big_r, i1, i3, friction(r)];
    EulerDiskGliding::from_parameters(&values).expect("the sampled parameters are valid")
}

/// How a run ended, for the counts.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum Kind {
    Completed,
    LiftOff,
    LiftOffAtStart,
    InvalidModel,
    InvalidModelAtStart,
    LeftDomain,
    LeftDomainAtStart,
}

impl Kind {
    const ALL: [Kind; 7] = [
        Kind::Completed,
        Kind::LiftOff,
        Kind::LiftOffAtStart,
        Kind::InvalidModel,
        Kind::InvalidModelAtStart,
        Kind::LeftDomain,
        Kind::LeftDomainAtStart,
    ];

    fn name(self) -> &'static str {
        match self {
            Kind::Completed => "completed",
            Kind::LiftOff => "lift-off",
            Kind::LiftOffAtStart => "lift-off at t = 0",
            Kind::InvalidModel => "invalid model",
            Kind::InvalidModelAtStart => "refused: g_n not defined at the start",
            Kind::LeftDomain => "left the domain",
            Kind::LeftDomainAtStart => "refused: outside the domain",
        }
    }
}

/// Runs with DOP853, and again with Radau5 if DOP853 finds the run stiff (as
/// a user of `tt simulate --method radau5` would); whether Radau5 was needed.
/// An initial state outside the domain, or where g_n is not defined, is
/// refused: the kind of refusal.
fn run_with_fallback(
    run: impl Fn(Method) -> Result<Outcome, InputError>,
) -> Result<(Outcome, bool), Kind> {
    let refused = |error: InputError| match error {
        InputError::OutsideDomain { .. } => Kind::LeftDomainAtStart,
        InputError::UndefinedAtStart { .. } => Kind::InvalidModelAtStart,
        other => panic!("the options are valid and the state finite: {other}"),
    };
    let outcome = run(Method::Dop853).map_err(refused)?;
    if matches!(outcome.stop, StopReason::Stiff { .. }) {
        Ok((run(Method::Radau5).map_err(refused)?, true))
    } else {
        Ok((outcome, false))
    }
}

/// Checks one run of a body of weight `weight` (m g) whose contact vector is
/// at most `contact_length` long; how it ended.
fn check(what: &str, outcome: &Outcome, weight: f64, contact_length: f64) -> Kind {
    let undefined_at_end = matches!(outcome.stop, StopReason::InvalidModel { .. });
    for (i, sample) in outcome.samples.iter().enumerate() {
        // g_n is not defined at the final state where its denominator vanished
        let last = i + 1 == outcome.samples.len();
        assert!(
            sample.y.iter().all(|v| v.is_finite())
                && (sample.g_n.is_finite() || (last && undefined_at_end))
                && sample.energy.is_finite()
                && sample.jellett.is_none_or(f64::is_finite),
            "{what}: a sample is not finite: {sample:?}"
        );
    }
    let at_start = outcome.stop.time() == Some(0.0);
    let kind = match (&outcome.stop, at_start) {
        (StopReason::Completed, _) => Kind::Completed,
        (StopReason::LiftOff { .. }, false) => Kind::LiftOff,
        (StopReason::LiftOff { .. }, true) => Kind::LiftOffAtStart,
        (StopReason::InvalidModel { .. }, false) => Kind::InvalidModel,

        (StopReason::LeftDomain { .. }, false) => Kind::LeftDomain,

        (other, _) => panic!("{what}: the run ended with {}: {other}", other.kind()),
    };
    if let StopReason::LiftOff { t, .. } = outcome.stop {
        // located where g_n reaches 0 from above, not at a pole of g_n
        assert!(
            t == 0.0 || outcome.last.g_n.abs() <= 1e-6 * outcome.samples[0].g_n.abs().max(1e-3),
            "{what}: lift-off at t = {t} with g_n = {}",
            outcome.last.g_n
        );
    }
    // friction only dissipates: any increase is the solver's error, which
    // scales with the terms of E = T + V; |V| <= m g |a|, so T <= |E(0)| + m g |a|
    let energy_scale =
        outcome.samples.first().map_or(0.0, |s| s.energy.abs()) + weight * contact_length;
    assert!(
        outcome.monitors.energy_increase <= ENERGY_INCREASE * energy_scale,
        "{what}: the energy increased by {:e} J (scale {energy_scale:e} J)",
        outcome.monitors.energy_increase
    );
    // the Jellett integral -L . a: its error scales with |L| |a|, not with
    // lambda itself (which may be near 0)
    if let Some(lambda0) = outcome.samples.first().and_then(|s| s.jellett) {
        let largest_l = outcome
            .samples
            .iter()
            .map(|s| (s.y[0].powi(2) + s.y[1].powi(2) + s.y[2].powi(2)).sqrt())
            .fold(0.0, f64::max);
        let drift = outcome
            .samples
            .iter()
            .filter_map(|s| s.jellett)
            .map(|lambda| (lambda - lambda0).abs())
            .fold(0.0, f64::max);
        let scale = lambda0.abs() + largest_l * contact_length;
        assert!(
            drift <= JELLETT_DRIFT * scale,
            "{what}: the Jellett integral drifted by {drift:e} (scale {scale:e})"
        );
    }
    kind
}

/// One seeded case: a body, a state, a run; how it ended, and whether it
/// needed Radau5.
fn case(body: usize, seed: u64) -> (Kind, bool) {
    let mut r = rng(seed);
    match body {
        0 => {
            let top = tippe_top(&mut r);
            let y0 = top.euler_to_vector(&spatial_state(&mut r));
            let (outcome, radau) = match run_with_fallback(|method| {
                simulate(&VectorEquations::new(top), &y0, &options(method))
            }) {
                Ok(run) => run,
                Err(refused) => return (refused, false),
            };
            let what = format!("tippe top {top:?} from {y0:?}");
            let kind = check(&what, &outcome, top.m * top.g, top.R * (1.0 + top.alpha));
            (kind, radau)
        }
        1 => {
            let top = gliding_top(&mut r);
            let y0 = top.euler_to_vector(&spatial_state(&mut r));
            let (outcome, radau) = match run_with_fallback(|method| {
                simulate(&VectorEquations::new(top), &y0, &options(method))
            }) {
                Ok(run) => run,
                Err(refused) => return (refused, false),
            };
            let what = format!("gliding top {top:?} from {y0:?}");
            (check(&what, &outcome, top.m * top.g, top.l), radau)
        }
        3 => {
            let egg = egg(&mut r);
            let y0 = egg.euler_to_vector(&spatial_state(&mut r));
            let (outcome, radau) = match run_with_fallback(|method| {
                simulate(&VectorEquations::new(egg), &y0, &options(method))
            }) {
                Ok(run) => run,
                Err(refused) => return (refused, false),
            };
            let what = format!("egg {egg:?} from {y0:?}");
            (check(&what, &outcome, egg.m * egg.g, egg.b + egg.h), radau)
        }
        4 => {
            let disk = disk(&mut r);
            let y0 = disk.euler_to_vector(&spatial_state(&mut r));
            let (outcome, radau) = match run_with_fallback(|method| {
                simulate(&VectorEquations::new(disk), &y0, &options(method))
            }) {
                Ok(run) => run,
                Err(refused) => return (refused, false),
            };
            let what = format!("disk {disk:?} from {y0:?}");
            (check(&what, &outcome, disk.m * disk.g, disk.R), radau)
        }
        _ => {
            let c = cylinder(&mut r);
            let y0 = [
                r.random_range(-PI..PI),
                r.random_range(-40.0..40.0),
                r.random_range(-1.0..1.0),
            ];
            let (outcome, radau) = match run_with_fallback(|method| {
                simulate(&EulerEquations::new(c), &y0, &options(method))
            }) {
                Ok(run) => run,
                Err(refused) => return (refused, false),
            };
            let what = format!("cylinder {c:?} from {y0:?}");
            (
                check(&what, &outcome, c.m * c.g, c.R * (1.0 + c.alpha)),
                radau,
            )
        }
    }
}

#[test]
fn random_bodies_end_in_an_outcome_the_model_allows() {
    let bodies = [
        "tippe top",
        "gliding top",
        "eccentric cylinder",
        "spinning egg",
        "gliding disk",
    ];
    let jobs: Vec<(usize, u64)> = (0..bodies.len())
        .flat_map(|b| (0..RUNS_PER_BODY as u64).map(move |k| (b, 0x5_7e55 + 10_000 * b as u64 + k)))
        .collect();
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let started = std::time::Instant::now();
    let results: Vec<(usize, Kind, bool)> = std::thread::scope(|scope| {
        let workers: Vec<_> = (0..threads)
            .map(|w| {
                let jobs = &jobs;
                scope.spawn(move || {
                    jobs.iter()
                        .skip(w)
                        .step_by(threads)
                        .map(|&(body, seed)| {
                            let (kind, radau) = case(body, seed);
                            (body, kind, radau)
                        })
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        workers
            .into_iter()
            .flat_map(|w| w.join().expect("a run panicked"))
            .collect()
    });
    let mut counts: BTreeMap<(usize, Kind), usize> = BTreeMap::new();
    let mut radau = [0usize; 5];
    for &(body, kind, stiff) in &results {
        *counts.entry((body, kind)).or_default() += 1;
        radau[body] += usize::from(stiff);
    }
    let count = |body: usize, kind: Kind| counts.get(&(body, kind)).copied().unwrap_or(0);
    println!(
        "{} runs of {T_END} s in {:.1} s ({threads} threads):",
        results.len(),
        started.elapsed().as_secs_f64()
    );
    for (b, name) in bodies.iter().enumerate() {
        let line: Vec<String> = Kind::ALL
            .iter()
            .map(|&kind| format!("{} {}", kind.name(), count(b, kind)))
            .collect();
        println!(
            "  {name}: {}; stiff, run again with Radau5: {}",
            line.join(", "),
            radau[b]
        );
    }
    assert_eq!(results.len(), jobs.len());
    assert!(results.len() >= 2000);
    // the ranges reach every outcome, for the bodies in space at least; a
    // denominator of g_n that vanishes in mid-run is rare (1 in 2100 runs of
    // the first three bodies): the unit tests of tt_model::simulate::run
    // make it happen on purpose
    for kind in Kind::ALL.into_iter().filter(|&k| k != Kind::InvalidModel) {
        let n: usize = [0, 1, 3, 4].iter().map(|&b| count(b, kind)).sum();
        assert!(n > 0, "no run ended in {}: the ranges miss it", kind.name());
    }
}
