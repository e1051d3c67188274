//! The state inside the last accepted step, from the solver's dense output.
//!
//! The library's DOP853 interpolant is Hairer's continuous extension of
//! order 7 (the vendored `differential-equations` evaluates its order-7 part
//! at s, as Hairer's `contd8` does; the published 0.7.0 evaluates it at 1 - s,
//! which left it accurate to about third order: see docs/upstream.md). The
//! unit test `run::tests::dense_output_is_accurate` guards it.

use differential_equations::interpolate::Interpolation;

use crate::simulate::system::Buffer;

/// The dense output over one accepted step `[t_prev, t_curr]`.
pub(crate) struct Dense<'r, Y: Buffer, I: Interpolation<f64, Y> + ?Sized> {
    interpolator: &'r mut I,
    t_prev: f64,
    t_curr: f64,
    y_prev: &'r Y,
    y_curr: &'r Y,
}

impl<'r, Y: Buffer, I: Interpolation<f64, Y> + ?Sized> Dense<'r, Y, I> {
    pub(crate) fn new(
        interpolator: &'r mut I,
        (t_prev, y_prev): (f64, &'r Y),
        (t_curr, y_curr): (f64, &'r Y),
    ) -> Self {
        Dense {
            interpolator,
            t_prev,
            t_curr,
            y_prev,
            y_curr,
        }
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
