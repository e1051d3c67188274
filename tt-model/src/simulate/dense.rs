//! The state inside the last accepted step, from the solver's dense output.

use differential_equations::interpolate::Interpolation;
use differential_equations::ode::ODE;

use crate::simulate::Dynamics;
use crate::simulate::system::{Buffer, System};

/// The dense output over one accepted step `[t_prev, t_curr]`.
///
/// For DOP853 it corrects a defect of `differential-equations` 0.7.0: its
/// DOP853 interpolant evaluates the seventh-order part of Hairer's
/// continuous extension (`conpar`) at `1 - s` instead of `s`, which leaves
/// the dense output correct only to about third order (errors near 1e-9 at
/// rtol 1e-10, where the steps are accurate to 1e-14). The cubic Hermite part
/// `A(s)` is right, so the correct value is
/// `P(s) = Q(1 - s) + A(s) - A(1 - s) = Q(1 - s) + (2 s - 1) (d + s (1 - s) c3)`
/// with `Q` the library's interpolant, `d = y1 - y0` and
/// `c3 = 2 d - h (f(y0) + f(y1))`: two evaluations of the right-hand side
/// per step that holds a sample or an event. The unit test
/// `dense_output_is_accurate` guards the correction (a fixed library would
/// make it fail, and the version is pinned).
pub(crate) struct Dense<'r, M: Dynamics + ?Sized, Y: Buffer, I: Interpolation<f64, Y> + ?Sized> {
    pub(crate) interpolator: &'r mut I,
    pub(crate) system: &'r System<'r, M>,
    pub(crate) t_prev: f64,
    pub(crate) t_curr: f64,
    pub(crate) y_prev: &'r Y,
    pub(crate) y_curr: &'r Y,
    /// Whether to apply the DOP853 correction.
    pub(crate) correct: bool,
    /// `f(y_prev)` if the caller has it (the previous step's `f(y_curr)`).
    rates_prev: Option<&'r [f64]>,
    /// `f(y_curr)`, once the correction has evaluated it.
    rates_curr: Option<Y>,
    /// `d + ... ` ingredients, computed on first use: `(d, c3)`.
    hermite: Option<(Y, Y)>,
}

impl<'r, M: Dynamics + ?Sized, Y: Buffer, I: Interpolation<f64, Y> + ?Sized> Dense<'r, M, Y, I> {
    pub(crate) fn new(
        interpolator: &'r mut I,
        system: &'r System<'r, M>,
        (t_prev, y_prev): (f64, &'r Y),
        (t_curr, y_curr): (f64, &'r Y),
        correct: bool,
        rates_prev: Option<&'r [f64]>,
    ) -> Self {
        Dense {
            interpolator,
            system,
            t_prev,
            t_curr,
            y_prev,
            y_curr,
            correct,
            rates_prev,
            rates_curr: None,
            hermite: None,
        }
    }

    /// `f(y_curr)` if the correction evaluated it: the next step's
    /// `rates_prev`, which saves it one evaluation.
    pub(crate) fn rates_curr(&self) -> Option<&Y> {
        self.rates_curr.as_ref()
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
        if !self.correct {
            return self.interpolator.interpolate(t).ok();
        }
        let h = self.t_curr - self.t_prev;
        let s = (t - self.t_prev) / h;
        let mirrored = (self.t_curr - (t - self.t_prev)).clamp(self.t_prev, self.t_curr);
        let mut y = self.interpolator.interpolate(mirrored).ok()?;
        let (d, c3) = self.hermite.get_or_insert_with(|| {
            let mut f0 = self.y_prev.clone();
            let mut f1 = self.y_curr.clone();
            match self.rates_prev {
                Some(rates) if rates.len() == f0.as_ref().len() => {
                    f0.as_mut().copy_from_slice(rates)
                }
                _ => self.system.diff(self.t_prev, self.y_prev, &mut f0),
            }
            self.system.diff(self.t_curr, self.y_curr, &mut f1);
            let mut d = self.y_curr.clone();
            for (d, y0) in d.as_mut().iter_mut().zip(self.y_prev.as_ref()) {
                *d -= y0;
            }
            let mut c3 = d.clone();
            for ((c, f0), f1) in c3.as_mut().iter_mut().zip(f0.as_ref()).zip(f1.as_ref()) {
                *c = 2.0 * *c - h * (f0 + f1);
            }
            self.rates_curr = Some(f1);
            (d, c3)
        });
        let w = s * (1.0 - s);
        for ((y, d), c3) in y.as_mut().iter_mut().zip(d.as_ref()).zip(c3.as_ref()) {
            *y += (2.0 * s - 1.0) * (d + w * c3);
        }
        Some(y)
    }
}
