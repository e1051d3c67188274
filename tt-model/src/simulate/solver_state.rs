//! [`SolverState`]: the fixed-size state vector the solver steps, with its
//! vector arithmetic written as plain loops the compiler inlines into the
//! step.
//!
//! `differential-equations` implements its `State` trait for `[f64; N]`, but
//! leaves `add_scaled` (`y += alpha * k`, a dozen calls per Runge–Kutta
//! stage) to the trait's default, which goes through a closure and
//! `get_component`; in a release build it stays an out-of-line call and
//! cost about as many instructions as the right-hand side. Here every
//! operation is a loop over the array, marked for inlining, and `add_scaled`
//! skips the zero coefficients of the tableau. The arithmetic is otherwise
//! the same operation for operation (no fused multiply-add, no other order):
//! a skipped term `0 * k` changes a sum only where it is `-0.0 + 0.0` (the
//! sign of a zero) or where a stage `k` is not finite, which the run reports
//! on its own.

use differential_equations::tolerance::Tolerance;
use differential_equations::traits::State;

/// A state of `N` components for the solver.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct SolverState<const N: usize>(pub(crate) [f64; N]);

impl<const N: usize> AsRef<[f64]> for SolverState<N> {
    #[inline(always)]
    fn as_ref(&self) -> &[f64] {
        &self.0
    }
}

impl<const N: usize> AsMut<[f64]> for SolverState<N> {
    #[inline(always)]
    fn as_mut(&mut self) -> &mut [f64] {
        &mut self.0
    }
}

impl<const N: usize> State<f64> for SolverState<N> {
    #[inline(always)]
    fn len(&self) -> usize {
        N
    }

    #[inline(always)]
    fn get_component(&self, index: usize) -> f64 {
        self.0[index]
    }

    #[inline(always)]
    fn set_component(&mut self, index: usize, value: f64) {
        self.0[index] = value;
    }

    #[inline(always)]
    fn map_components_mut<F>(&mut self, mut f: F)
    where
        F: FnMut(usize, &mut f64),
    {
        for (i, v) in self.0.iter_mut().enumerate() {
            f(i, v);
        }
    }

    #[inline(always)]
    fn abs(&self) -> Self {
        SolverState(self.0.map(f64::abs))
    }

    #[inline(always)]
    fn zeros_like(&self) -> Self {
        SolverState([0.0; N])
    }

    #[inline(always)]
    fn zeros() -> Self {
        SolverState([0.0; N])
    }

    #[inline(always)]
    fn mul_add_assign(&mut self, alpha: f64, other: &Self) {
        for (s, o) in self.0.iter_mut().zip(&other.0) {
            *s += alpha * o;
        }
    }

    #[inline(always)]
    fn scale_mut(&mut self, alpha: f64) {
        for s in &mut self.0 {
            *s *= alpha;
        }
    }

    #[inline(always)]
    fn fill(&mut self, value: f64) {
        self.0 = [value; N];
    }

    #[inline(always)]
    fn copy_from_state(&mut self, other: &Self) {
        self.0 = other.0;
    }

    /// `self += alpha * other`; nothing for `alpha = 0`, the zero entries of
    /// a tableau (a third of DOP853's), whose terms are exactly 0 for the
    /// finite stages a step keeps.
    #[inline(always)]
    fn add_scaled(&mut self, alpha: f64, other: &Self) -> &mut Self {
        if alpha != 0.0 {
            for (s, o) in self.0.iter_mut().zip(&other.0) {
                *s += alpha * o;
            }
        }
        self
    }

    #[inline(always)]
    fn scale_by(&mut self, alpha: f64) -> &mut Self {
        self.scale_mut(alpha);
        self
    }

    #[inline(always)]
    fn plus_scaled(&self, alpha: f64, other: &Self) -> Self {
        let mut out = *self;
        out.add_scaled(alpha, other);
        out
    }

    #[inline(always)]
    fn minus(&self, other: &Self) -> Self {
        self.plus_scaled(-1.0, other)
    }

    #[inline(always)]
    fn error_norm(
        &self,
        y_new: &Self,
        err: &Self,
        atol: &Tolerance<f64>,
        rtol: &Tolerance<f64>,
    ) -> f64 {
        let mut sum = 0.0;
        for i in 0..N {
            let sk = atol[i] + rtol[i] * self.0[i].abs().max(y_new.0[i].abs());
            let e = err.0[i] / sk;
            sum += e * e;
        }
        sum
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The operations the Runge–Kutta step uses give what `[f64; N]` gives,
    /// bit for bit (the library's own implementation is the reference).
    #[test]
    fn arithmetic_is_the_arrays_bit_for_bit() {
        let a = [0.3, -1.7, 2.5e-3, 4.0e5, -6.1];
        let b = [1.1, 0.2, -3.3e-7, 9.9, 0.0];
        let (sa, sb) = (SolverState(a), SolverState(b));
        let alpha = -0.123_456_789;

        let mut x = a;
        x.add_scaled(alpha, &b);
        let mut y = sa;
        y.add_scaled(alpha, &sb);
        assert_eq!(x, y.0);
        // a zero coefficient leaves the state as it is
        let mut x = a;
        x.add_scaled(0.0, &b);
        let mut y = sa;
        y.add_scaled(0.0, &sb);
        assert_eq!(x, y.0);
        assert_eq!(y.0, a);

        assert_eq!(a.plus_scaled(alpha, &b), sa.plus_scaled(alpha, &sb).0);
        assert_eq!(a.minus(&b), sa.minus(&sb).0);
        assert_eq!(State::abs(&a), State::abs(&sa).0);

        let mut x = a;
        x.scale_by(alpha);
        let mut y = sa;
        y.scale_by(alpha);
        assert_eq!(x, y.0);

        let terms = [(&b, 0.5), (&a, -2.0)];
        let sterms = [(&sb, 0.5), (&sa, -2.0)];
        assert_eq!(
            a.linear_combination(&terms),
            sa.linear_combination(&sterms).0
        );

        let (atol, rtol) = (Tolerance::Scalar(1e-12), Tolerance::Scalar(1e-10));
        let err = [1e-11, -2e-12, 3e-13, 0.0, 5e-10];
        assert_eq!(
            a.error_norm(&b, &err, &atol, &rtol),
            sa.error_norm(&sb, &SolverState(err), &atol, &rtol)
        );
        assert_eq!(State::<f64>::len(&sa), 5);
        assert_eq!(SolverState::<5>::zeros().0, [0.0; 5]);
    }
}
