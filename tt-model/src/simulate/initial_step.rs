//! The first step size of a run, estimated as Hairer and Wanner do (Solving
//! ODE I, II.4) but safe where the rates are huge or not finite just past the
//! initial state: differential-equations 0.7.0's own estimate comes out as 0
//! there and the solver refuses to start ("Initial step size (0.0) cannot be
//! zero").

use crate::simulate::Dynamics;

/// The root-mean-square of `v_i / scale_i`.
fn rms(v: impl Iterator<Item = f64>, scale: &[f64]) -> f64 {
    let (sum, n) = v.zip(scale).fold((0.0, 0usize), |(s, n), (v, sc)| {
        (s + (v / sc).powi(2), n + 1)
    });
    (sum / n.max(1) as f64).sqrt()
}

/// The first step for a method of `order` on `model` from `y0` (whose rates
/// `f0` are finite) over `[0, t_end]`, with the tolerances `rtol`, `atol`:
/// `h` such that `h^order * max(|f0|, |f'|) = 0.01` in the weighted norm,
/// at most 100 times the explicit-Euler guess and `t_end`. Where the
/// explicit Euler trial state has non-finite rates, the guess is divided by
/// 10 until they are finite. Always finite and `> 0`: at least `1e-12 t_end`,
/// from where the solver's step control grows it.
pub(crate) fn initial_step<M: Dynamics + ?Sized>(
    model: &M,
    y0: &[f64],
    f0: &[f64],
    order: u32,
    (rtol, atol): (f64, f64),
    t_end: f64,
) -> f64 {
    let floor = 1e-12 * t_end;
    let scale: Vec<f64> = y0.iter().map(|y| atol + rtol * y.abs()).collect();
    let d0 = rms(y0.iter().copied(), &scale);
    let d1 = rms(f0.iter().copied(), &scale);
    let mut h = if d0 < 1e-5 || d1 < 1e-5 || !d1.is_finite() {
        1e-6
    } else {
        0.01 * d0 / d1
    }
    .min(t_end);
    let mut trial = vec![0.0; y0.len()];
    let mut f1 = vec![0.0; y0.len()];
    loop {
        for ((t, y), f) in trial.iter_mut().zip(y0).zip(f0) {
            *t = y + h * f;
        }
        model.rhs(&trial, &mut f1);
        if f1.iter().all(|v| v.is_finite()) || h <= floor {
            break;
        }
        h /= 10.0;
    }
    let d2 = rms(f1.iter().zip(f0).map(|(a, b)| a - b), &scale) / h;
    let largest = d1.max(d2);
    let h1 = if largest <= 1e-15 || !largest.is_finite() {
        (h * 1e-3).max(1e-6)
    } else {
        (0.01 / largest).powf(1.0 / f64::from(order))
    };
    let h = (100.0 * h).min(h1).min(t_end);
    if h.is_finite() && h > floor { h } else { floor }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// dy/dt = k y, with rates that overflow beyond |y| > limit.
    struct Growth {
        k: f64,
        limit: f64,
    }

    impl Dynamics for Growth {
        fn dim(&self) -> usize {
            1
        }
        fn rhs(&self, y: &[f64], dydt: &mut [f64]) {
            dydt[0] = if y[0].abs() > self.limit {
                f64::NAN
            } else {
                self.k * y[0]
            };
        }
        fn jacobian(&self, _y: &[f64], _jac: &mut [f64]) -> bool {
            false
        }
        fn normal_force(&self, _y: &[f64]) -> f64 {
            1.0
        }
        fn normal_force_denominator(&self, _y: &[f64]) -> f64 {
            1.0
        }
        fn energy(&self, _y: &[f64]) -> f64 {
            0.0
        }
        fn jellett(&self, _y: &[f64]) -> Option<f64> {
            None
        }
        fn euler_state(&self, _y: &[f64]) -> crate::EulerState {
            crate::EulerState::default()
        }
        fn axis_norm(&self, _y: &[f64]) -> Option<f64> {
            None
        }
    }

    #[test]
    fn follows_the_time_scale() {
        // y' = -1000 y: the time scale is 1e-3; an order-8 step for 1e-10
        // is a fraction of it.
        let model = Growth {
            k: -1000.0,
            limit: f64::INFINITY,
        };
        let h = initial_step(&model, &[1.0], &[-1000.0], 8, (1e-10, 1e-12), 10.0);
        assert!(h > 1e-6 && h <= 1e-3, "{h}");
    }

    #[test]
    fn steps_back_from_non_finite_rates() {
        // The Euler trial would leave |y| <= 1.001, where the rates are not finite.
        let model = Growth {
            k: 1e6,
            limit: 1.001,
        };
        // The first trial (h = 1e-8 from the weighted norms) is beyond; the
        // second (1e-9) is inside, and the result is at most 100 times it.
        let h = initial_step(&model, &[1.0], &[1e6], 8, (1e-10, 1e-12), 10.0);
        assert!(h > 0.0 && h <= 1.000001e-7, "{h}");
    }

    #[test]
    fn never_zero() {
        // Rates that are not finite anywhere but at y0: the floor.
        let model = Growth {
            k: 1.0,
            limit: -1.0,
        };
        let h = initial_step(&model, &[0.0], &[0.0], 8, (1e-10, 1e-12), 10.0);
        assert!(h > 0.0 && h.is_finite(), "{h}");
    }
}
