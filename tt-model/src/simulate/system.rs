//! The adapter from a [`Dynamics`] model to the solver's `ODE` trait, over
//! the state types the solver works with.

use std::cell::Cell;

use differential_equations::linalg::Matrix;
use differential_equations::ode::ODE;
use differential_equations::traits::State;

use crate::simulate::Dynamics;
use crate::simulate::solver_state::SolverState;

/// A state vector the solver can work with and we can see as a slice (the
/// fixed-size arrays).
pub(crate) trait Buffer: State<f64> + AsRef<[f64]> + AsMut<[f64]> {
    /// The buffer holding `y` (whose length is the buffer's, for arrays).
    fn from_slice(y: &[f64]) -> Self;
}

impl<const N: usize> Buffer for SolverState<N> {
    fn from_slice(y: &[f64]) -> Self {
        let mut buffer = [0.0; N];
        buffer.copy_from_slice(y);
        SolverState(buffer)
    }
}

/// The model as the solver sees it, counting right-hand-side evaluations and
/// remembering the first non-finite rate since the last accepted step.
pub(crate) struct System<'a, M: Dynamics + ?Sized> {
    model: &'a M,
    /// Right-hand-side evaluations, finite-difference Jacobians included.
    evaluations: Cell<usize>,
    /// Jacobian evaluations.
    jacobians: Cell<usize>,
    /// The index of a rate that came out non-finite, since the last [`System::clear_non_finite`].
    non_finite: Cell<Option<usize>>,
}

impl<'a, M: Dynamics + ?Sized> System<'a, M> {
    pub(crate) fn new(model: &'a M) -> Self {
        System {
            model,
            evaluations: Cell::new(0),
            jacobians: Cell::new(0),
            non_finite: Cell::new(None),
        }
    }

    pub(crate) fn model(&self) -> &'a M {
        self.model
    }

    pub(crate) fn evaluations(&self) -> usize {
        self.evaluations.get()
    }

    pub(crate) fn jacobians(&self) -> usize {
        self.jacobians.get()
    }

    /// The index of a rate that was non-finite since the last clear.
    pub(crate) fn non_finite(&self) -> Option<usize> {
        self.non_finite.get()
    }

    pub(crate) fn clear_non_finite(&self) {
        self.non_finite.set(None);
    }

    /// `f(y)` into `dydt`, counted and checked as the solver's evaluations are.
    pub(crate) fn rates(&self, y: &[f64], dydt: &mut [f64]) {
        self.evaluate(y, dydt);
    }

    /// `f(y)`, counted and checked.
    fn evaluate(&self, y: &[f64], dydt: &mut [f64]) {
        self.evaluations.set(self.evaluations.get() + 1);
        self.model.rhs(y, dydt);
        // one test of the rates' sum, which any non-finite rate makes
        // non-finite; which rate it was only then (none if the sum overflowed)
        if !dydt.iter().sum::<f64>().is_finite() && self.non_finite.get().is_none() {
            self.non_finite
                .set(dydt.iter().position(|v| !v.is_finite()));
        }
    }

    /// The Jacobian by central differences, row-major into `jac`.
    fn finite_difference_jacobian(&self, y: &[f64], jac: &mut [f64]) {
        let n = y.len();
        let mut shifted = y.to_vec();
        let mut plus = vec![0.0; n];
        let mut minus = vec![0.0; n];
        for j in 0..n {
            // The step that balances truncation (h^2) and rounding (eps/h).
            let h = f64::EPSILON.cbrt() * y[j].abs().max(1e-3);
            shifted[j] = y[j] + h;
            self.evaluate(&shifted, &mut plus);
            shifted[j] = y[j] - h;
            self.evaluate(&shifted, &mut minus);
            shifted[j] = y[j];
            for i in 0..n {
                jac[i * n + j] = (plus[i] - minus[i]) / (2.0 * h);
            }
        }
    }
}

impl<M: Dynamics + ?Sized, Y: Buffer> ODE<f64, Y> for System<'_, M> {
    #[inline]
    fn diff(&self, _t: f64, y: &Y, dydt: &mut Y) {
        self.evaluate(y.as_ref(), dydt.as_mut());
    }

    fn jacobian(&self, _t: f64, y: &Y, j: &mut Matrix<f64>) {
        self.jacobians.set(self.jacobians.get() + 1);
        let y = y.as_ref();
        let n = y.len();
        let mut jac = vec![0.0; n * n];
        if !self.model.jacobian(y, &mut jac) {
            self.finite_difference_jacobian(y, &mut jac);
        }
        for row in 0..n {
            for col in 0..n {
                j[(row, col)] = jac[row * n + col];
            }
        }
    }
}
