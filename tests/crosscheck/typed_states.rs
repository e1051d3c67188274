//! Runs started from typed states (`EulerState`, `VectorState`) against the
//! same runs started from slices: the samples agree bit for bit, in both
//! forms, and `Sample::euler_state` gives the state back.

use crate::support;

use support::{PAPER_START, paper_top};
use tt_model::simulate::{
    Dynamics, EulerEquations, InputError, Options, Sample, VectorEquations, simulate,
};
use tt_model::{
    EccentricCylinder, EulerState, PlanarState, RollingState, RollingTippeTop, VectorForm,
    VectorState,
};

fn options() -> Options {
    Options {
        t_end: 0.2,
        ..Options::default()
    }
}

fn start() -> EulerState {
    EulerState::from_slice(&PAPER_START)
}

/// The samples of two runs, bit for bit (`to_bits`, so that NaN = NaN).
fn assert_same(a: &[Sample], b: &[Sample]) {
    assert_eq!(a.len(), b.len());
    for (a, b) in a.iter().zip(b) {
        let bits = |s: &Sample| {
            let mut v: Vec<u64> = s.y.iter().map(|x| x.to_bits()).collect();
            v.extend(s.euler_state.to_array().map(f64::to_bits));
            v.extend([s.t, s.g_n, s.energy].map(f64::to_bits));
            v
        };
        assert_eq!(bits(a), bits(b), "at t = {}", a.t);
    }
}

#[test]
fn euler_form_from_an_euler_state_is_the_slice_run() {
    let form = EulerEquations::new(paper_top(0.3));
    let typed = simulate(&form, start(), &options()).unwrap();
    let sliced = simulate(&form, &PAPER_START, &options()).unwrap();
    assert_same(&typed.samples, &sliced.samples);
    assert_eq!(typed.samples.len(), 21);
    // the Euler form's state is the Euler state: exactly what was given, and back
    assert_eq!(typed.first.euler_state, start());
    assert_eq!(typed.first.y, PAPER_START);
    for s in &typed.samples {
        assert_eq!(s.euler_state, EulerState::from_slice(&s.y));
    }
}

#[test]
fn vector_form_from_an_euler_state_is_the_slice_run() {
    let top = paper_top(0.3);
    let form = VectorEquations::new(top);
    let y0 = top.euler_to_vector(&PAPER_START);
    let typed = simulate(&form, start(), &options()).unwrap();
    let sliced = simulate(&form, &y0, &options()).unwrap();
    assert_same(&typed.samples, &sliced.samples);
    assert_eq!(typed.first.y, y0);
    // from its own typed state too
    let vector = simulate(&form, VectorState::from_slice(&y0), &options()).unwrap();
    assert_same(&vector.samples, &sliced.samples);
    // the Euler state comes back from (L, e3, r') to rounding
    let back = typed.first.euler_state.to_array();
    for (b, s) in back.iter().zip(PAPER_START) {
        assert!((b - s).abs() <= 1e-12 * s.abs().max(1.0), "{back:?}");
    }
    assert!(back[2].abs() < 1e-9, "phi_dot = {}", back[2]);
    // the samples' Euler state is the form's
    for s in &typed.samples {
        assert_eq!(s.euler_state, form.euler_state(&s.y));
    }
}

#[test]
fn rolling_and_planar_bodies_take_their_own_euler_coordinates() {
    let top = paper_top(0.3);
    let rolling = RollingTippeTop {
        m: top.m,
        g: top.g,
        R: top.R,
        alpha: top.alpha,
        I1: top.I1,
        I3: top.I3,
    };
    let start = EulerState {
        theta: 0.1,
        omega3: 155.0,
        ..EulerState::default()
    };
    let typed = simulate(&VectorEquations::new(rolling), start, &options()).unwrap();
    let y0 = rolling.euler_to_vector(&[0.1, 0.0, 0.0, 155.0]);
    let sliced = simulate(&VectorEquations::new(rolling), &y0, &options()).unwrap();
    assert_same(&typed.samples, &sliced.samples);
    let euler = simulate(&EulerEquations::new(rolling), start, &options()).unwrap();
    assert_eq!(euler.first.y, [0.1, 0.0, 0.0, 155.0]);
    // the body's own state type gives the same runs, in both forms
    let own = RollingState {
        theta: 0.1,
        theta_dot: 0.0,
        phi_dot: 0.0,
        omega3: 155.0,
    };
    let vector_own = simulate(&VectorEquations::new(rolling), own, &options()).unwrap();
    assert_same(&vector_own.samples, &sliced.samples);
    let euler_own = simulate(&EulerEquations::new(rolling), own, &options()).unwrap();
    assert_same(&euler_own.samples, &euler.samples);

    let cylinder = EccentricCylinder {
        m: 0.1,
        g: 9.81,
        R: 0.05,
        alpha: 0.3,
        I: 1e-4,
        mu: 0.3,
    };
    let start = EulerState {
        theta: 0.5,
        theta_dot: 1.0,
        nu_x: 0.1,
        ..EulerState::default()
    };
    let typed = simulate(&EulerEquations::new(cylinder), start, &options()).unwrap();
    let sliced = simulate(&EulerEquations::new(cylinder), &[0.5, 1.0, 0.1], &options()).unwrap();
    assert_same(&typed.samples, &sliced.samples);
    assert_eq!(typed.first.euler_state, start);
    let own = PlanarState {
        theta: 0.5,
        theta_dot: 1.0,
        nu_x: 0.1,
    };
    let planar = simulate(&EulerEquations::new(cylinder), own, &options()).unwrap();
    assert_same(&planar.samples, &sliced.samples);
}

#[test]
fn a_coordinate_the_body_does_not_have_is_refused() {
    let top = paper_top(0.3);
    let rolling = RollingTippeTop {
        m: top.m,
        g: top.g,
        R: top.R,
        alpha: top.alpha,
        I1: top.I1,
        I3: top.I3,
    };
    let gliding = EulerState {
        nu_x: 0.1,
        ..start()
    };
    for error in [
        simulate(&VectorEquations::new(rolling), gliding, &options()).unwrap_err(),
        simulate(&EulerEquations::new(rolling), gliding, &options()).unwrap_err(),
    ] {
        assert!(
            matches!(error, InputError::NotInState { name: "nu_x", .. }),
            "{error}"
        );
        assert!(error.to_string().contains("nu_x = 0.1"), "{error}");
    }
    // the vector form's own state is not an Euler form's
    let error = simulate(
        &EulerEquations::new(top),
        VectorState::default(),
        &options(),
    )
    .unwrap_err();
    assert_eq!(
        error,
        InputError::WrongDimension {
            expected: 6,
            got: 8
        }
    );
}
