//! The invariant monitors of `tt_model::simulate`, through its public API:
//! models whose monitored quantities are given functions of time.

use tt_model::simulate::{Dynamics, Method, Options, StopReason, simulate};

/// A clock, y = [t] with dy/dt = 1 (which both methods integrate exactly),
/// whose energy is the given function of t.
struct Clock {
    energy: fn(f64) -> f64,
}

impl Dynamics for Clock {
    fn dim(&self) -> usize {
        1
    }
    fn rhs(&self, _y: &[f64], dydt: &mut [f64]) {
        dydt[0] = 1.0;
    }
    fn jacobian(&self, _y: &[f64], jac: &mut [f64]) -> bool {
        jac[0] = 0.0;
        true
    }
    fn normal_force(&self, _y: &[f64]) -> f64 {
        1.0
    }
    fn normal_force_denominator(&self, _y: &[f64]) -> f64 {
        1.0
    }
    fn energy(&self, y: &[f64]) -> f64 {
        (self.energy)(y[0])
    }
    fn jellett(&self, _y: &[f64]) -> Option<f64> {
        None
    }
    fn euler_state(&self, _y: &[f64]) -> tt_model::EulerState {
        tt_model::EulerState {
            theta: 0.1,
            ..Default::default()
        }
    }
    fn axis_norm(&self, _y: &[f64]) -> Option<f64> {
        None
    }
}

/// The energy increase is measured from the running minimum, not from E(0):
/// E falls from 1 to 0.5 at t = 0.5, then rises to 0.8 at t = 1. It never
/// exceeds E(0) = 1, yet it rose by 0.3 over its minimum, which is what
/// friction cannot do and what the monitor must report (and 0.3 / |E(0)|
/// relative).
///
/// The samples are at k * 0.1, among them the minimum t = 0.5 and the end
/// t = 1 exactly, and the clock's state is exact: the only error is the
/// rounding of E at those times, a few ulps of 1, hence the tolerance 1e-12.
#[test]
fn the_energy_increase_is_measured_from_the_running_minimum() {
    let clock = Clock {
        energy: |t| {
            if t <= 0.5 {
                1.0 - t
            } else {
                0.5 + 0.6 * (t - 0.5)
            }
        },
    };
    for method in [Method::Dop853, Method::Radau5] {
        let options = Options {
            t_end: 1.0,
            dt: 0.1,
            method,
            ..Options::default()
        };
        let outcome = simulate(&clock, &[0.0], &options).expect("valid");
        assert_eq!(outcome.stop, StopReason::Completed, "{method}");
        assert_eq!(outcome.samples.len(), 11, "{method}");
        let m = &outcome.monitors;
        assert!(
            (m.energy_increase - 0.3).abs() < 1e-12,
            "{method}: energy increase {} (expected 0.3, the rise over the minimum 0.5)",
            m.energy_increase
        );
        assert!(
            (m.energy_increase_relative - 0.3).abs() < 1e-12,
            "{method}: relative energy increase {}",
            m.energy_increase_relative
        );
    }
}

/// An energy that only falls is no increase; one that rises from the start
/// is measured from E(0), its first minimum.
#[test]
fn a_falling_energy_is_no_increase_and_a_rising_one_counts_from_the_start() {
    let options = Options {
        t_end: 1.0,
        dt: 0.1,
        ..Options::default()
    };
    let falling = Clock {
        energy: |t| 2.0 - t * t,
    };
    let outcome = simulate(&falling, &[0.0], &options).expect("valid");
    assert_eq!(outcome.monitors.energy_increase, 0.0);
    let rising = Clock {
        energy: |t| 2.0 + 0.25 * t,
    };
    let outcome = simulate(&rising, &[0.0], &options).expect("valid");
    let m = &outcome.monitors;
    assert!(
        (m.energy_increase - 0.25).abs() < 1e-12,
        "{}",
        m.energy_increase
    );
    assert!(
        (m.energy_increase_relative - 0.125).abs() < 1e-12,
        "{}",
        m.energy_increase_relative
    );
}
