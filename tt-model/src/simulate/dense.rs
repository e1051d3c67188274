//! The state inside the last accepted step, from the solver's dense output.
//!
//! The library's DOP853 interpolant is Hairer's continuous extension of
//! order 7 (the vendored `differential-equations` evaluates its order-7 part
//! at s, as Hairer's `contd8` does; the published 0.7.0 evaluates it at 1 - s,
//! which left it accurate to about third order: see docs/upstream.md). The
//! unit test `run::tests::dense_output_is_accurate` guards it.

use differential_equations::interpolate::Interpolation;

use crate::simulate::system::Buffer;

/// The dense output over one accepted step `[t_prev, t_curr]`, and the
/// rates at its ends.
pub(crate) struct Dense<'r, Y: Buffer, I: Interpolation<f64, Y> + ?Sized> {
    interpolator: &'r mut I,
    t_prev: f64,
    t_curr: f64,
    y_prev: &'r Y,
    y_curr: &'r Y,
    f_prev: &'r [f64],
    f_curr: &'r [f64],
}

impl<'r, Y: Buffer, I: Interpolation<f64, Y> + ?Sized> Dense<'r, Y, I> {
    /// The step from `(t_prev, y_prev)`, where the rates are `f_prev`, to
    /// `(t_curr, y_curr)`, where they are `f_curr`.
    pub(crate) fn new(
        interpolator: &'r mut I,
        (t_prev, y_prev, f_prev): (f64, &'r Y, &'r [f64]),
        (t_curr, y_curr, f_curr): (f64, &'r Y, &'r [f64]),
    ) -> Self {
        Dense {
            interpolator,
            t_prev,
            t_curr,
            y_prev,
            y_curr,
            f_prev,
            f_curr,
        }
    }

    /// The rates at the step's end.
    pub(crate) fn rates_at_end(&self) -> &'r [f64] {
        self.f_curr
    }

    /// The cubic Hermite interpolant through the ends and their rates, at
    /// the middle of the step: `(y0 + y1) / 2 + h (f0 - f1) / 8`. It needs
    /// nothing of the solver (DOP853's order-7 dense output needs three more
    /// right-hand sides, which the solver computes only when a step is
    /// interpolated), and is within `h^4 |y''''| / 384` of the solution: the
    /// recorder's screen for the middle of a step whose event functions all
    /// stay far from their bad side, not a value any event is located on.
    pub(crate) fn hermite_middle(&self) -> Y {
        let mut y = self.y_prev.clone();
        let eighth = 0.125 * (self.t_curr - self.t_prev);
        let ends = self.y_prev.as_ref().iter().zip(self.y_curr.as_ref());
        let rates = self.f_prev.iter().zip(self.f_curr);
        for (v, ((y0, y1), (f0, f1))) in y.as_mut().iter_mut().zip(ends.zip(rates)) {
            *v = 0.5 * (y0 + y1) + eighth * (f0 - f1);
        }
        y
    }

    /// The state at `t` (clamped to the step); `None` if the solver cannot
    /// interpolate there.
    pub(crate) fn at(&mut self, t: f64) -> Option<Y> {
        if t >= self.t_curr {
            return Some(self.y_curr.clone());
        }
        if t <= self.t_prev {
            return Some(self.y_prev.clone());
        }
        self.interpolator.interpolate(t).ok()
    }
}

#[cfg(test)]
mod tests {
    use differential_equations::error::Error;
    use differential_equations::interpolate::Interpolation;

    use super::Dense;
    use crate::simulate::solver_state::SolverState;

    /// An interpolator that must not be asked.
    struct Unused;

    impl Interpolation<f64, SolverState<2>> for Unused {
        fn interpolate(&mut self, t: f64) -> Result<SolverState<2>, Error<f64, SolverState<2>>> {
            panic!("the solver's dense output was asked at {t}")
        }
    }

    /// The cubic Hermite middle is exact for a cubic (two of them, one per
    /// coordinate, over a step that does not start at 0), and needs nothing
    /// of the solver.
    #[test]
    fn the_hermite_middle_is_exact_for_cubics() {
        let cubic = |c: [f64; 4], t: f64| c[0] + t * (c[1] + t * (c[2] + t * c[3]));
        let slope = |c: [f64; 4], t: f64| c[1] + t * (2.0 * c[2] + t * 3.0 * c[3]);
        let (p, q) = ([1.0, -2.0, 0.5, 3.0], [-0.25, 4.0, -1.5, -2.0]);
        let (t0, t1) = (0.75, 1.0);
        let at = |t: f64| SolverState([cubic(p, t), cubic(q, t)]);
        let (y0, y1) = (at(t0), at(t1));
        let (f0, f1) = ([slope(p, t0), slope(q, t0)], [slope(p, t1), slope(q, t1)]);
        let mut unused = Unused;
        let dense = Dense::new(&mut unused, (t0, &y0, &f0), (t1, &y1, &f1));
        let middle = dense.hermite_middle();
        let exact = at(0.5 * (t0 + t1));
        for i in 0..2 {
            assert!(
                (middle.0[i] - exact.0[i]).abs() <= 4.0 * f64::EPSILON * exact.0[i].abs(),
                "coordinate {i}: {} against {}",
                middle.0[i],
                exact.0[i]
            );
        }
    }
}
