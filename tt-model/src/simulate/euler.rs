//! [`EulerEquations`]: the Euler-angle equations of any generated body as [`Dynamics`].

use crate::simulate::body_forms::body_coordinates;
use crate::simulate::dynamics::with_buffer;
use crate::simulate::initial_state::{EULER_NAMES, euler_from_coordinates};
use crate::simulate::{Dynamics, FixedRun, InputError, Observer, Options, Outcome};
use crate::{ContactBody, EulerState, PreparedBody};

/// The equations of a generated body in Euler angles (its own
/// [`ContactBody::STATE`]), ready for integration: the right-hand side is the
/// prepared form ([`ContactBody::prepare`]), the monitors are the body's own
/// functions.
///
/// The Euler form is singular at `theta = 0` and `theta = pi` (the precession
/// angle is undefined there): near them the step size collapses; the vector
/// form ([`crate::simulate::VectorEquations`]) has no such singularity. Stiff
/// methods use the body's generated Jacobian.
///
/// ```
/// use tt_model::simulate::{Dynamics, EulerEquations};
/// use tt_model::TippeTop;
/// let top = TippeTop { m: 0.02, g: 9.81, R: 0.02, alpha: 0.3, I1: 3.008e-6, I3: 3.2e-6, mu: 0.3 };
/// let form = EulerEquations::new(top);
/// assert_eq!(form.dim(), 6);
/// let y = [0.1, 0.0, 0.0, 155.0, 0.0, 0.0];
/// assert!(form.jellett(&y).is_some());
/// assert!(form.normal_force(&y) > 0.0);
/// ```
#[derive(Debug, Clone)]
pub struct EulerEquations<B: ContactBody> {
    body: B,
    prepared: B::Prepared,
    /// The index of `"jellett"` in [`ContactBody::OUTPUTS`], if the body has one.
    jellett: Option<usize>,
    /// For each coordinate of [`ContactBody::STATE`], its slot in
    /// [`Dynamics::euler_state`] (if it is one of the six Euler coordinates).
    slots: Vec<Option<usize>>,
    /// The declared quantities: their indices in [`ContactBody::OUTPUTS`], and names.
    quantities: (Vec<usize>, Vec<&'static str>),
}

impl<B: ContactBody> EulerEquations<B> {
    /// The Euler form of `body`: prepares it once.
    pub fn new(body: B) -> Self {
        let prepared = body.prepare();
        let jellett = B::OUTPUTS.iter().position(|name| *name == "jellett");
        let slots = B::STATE
            .iter()
            .map(|name| EULER_NAMES.iter().position(|euler| euler == name))
            .collect();
        EulerEquations {
            body,
            prepared,
            jellett,
            slots,
            quantities: crate::simulate::body_forms::declared_quantities::<B>(),
        }
    }

    /// The body.
    pub fn body(&self) -> &B {
        &self.body
    }

    /// Calls `f` with the body's outputs at `y` ([`ContactBody::OUTPUTS`]).
    fn with_outputs<R>(&self, y: &[f64], f: impl FnOnce(&[f64]) -> R) -> R {
        with_buffer(B::OUTPUTS.len(), |out| {
            self.body.outputs(y, out);
            f(out)
        })
    }
}

impl<B: ContactBody> FixedRun for EulerEquations<B> {
    fn run_fixed(
        &self,
        y0: &[f64],
        options: &Options,
        observer: &mut dyn Observer,
    ) -> Result<Outcome, InputError> {
        <B::Prepared as PreparedBody>::run_model(self, y0, options, observer)
    }
}

impl<B: ContactBody> Dynamics for EulerEquations<B> {
    fn fixed_run(&self) -> Option<&dyn FixedRun> {
        Some(self)
    }

    fn dim(&self) -> usize {
        B::STATE.len()
    }

    #[inline]
    fn rhs(&self, y: &[f64], dydt: &mut [f64]) {
        self.prepared.rhs(y, dydt);
    }

    fn jacobian(&self, y: &[f64], jac: &mut [f64]) -> bool {
        self.body.jacobian(y, jac)
    }

    fn normal_force(&self, y: &[f64]) -> f64 {
        self.body.normal_force(y)
    }

    fn normal_force_denominator(&self, y: &[f64]) -> f64 {
        self.body.normal_force_denominator(y)
    }

    fn normal_force_and_denominator(&self, y: &[f64]) -> (f64, f64) {
        self.body.normal_force_and_denominator(y)
    }

    /// The sign of the denominator at `y` with `nu_x = nu_y = 0`: viscous
    /// friction enters the denominator only through the gliding velocity.
    fn valid_denominator_sign(&self, y: &[f64]) -> Option<f64> {
        let mut at_rest = y.to_vec();
        let mut any = false;
        for (value, slot) in at_rest.iter_mut().zip(&self.slots) {
            if matches!(slot, Some(4 | 5)) {
                *value = 0.0;
                any = true;
            }
        }
        let denominator = self.body.normal_force_denominator(&at_rest);
        (any && denominator != 0.0 && denominator.is_finite()).then(|| denominator.signum())
    }

    fn energy(&self, y: &[f64]) -> f64 {
        self.body.total_energy(y)
    }

    fn jellett(&self, y: &[f64]) -> Option<f64> {
        let index = self.jellett?;
        Some(self.with_outputs(y, |out| out[index]))
    }

    fn euler_state(&self, y: &[f64]) -> EulerState {
        euler_from_coordinates(B::STATE, y)
    }

    /// The body's own coordinates of `state` (a planar body's `theta,
    /// theta_dot, nu_x`): the others must be 0.
    fn state_from_euler(&self, state: &EulerState) -> Result<Vec<f64>, InputError> {
        body_coordinates::<B>(state)
    }

    fn axis_norm(&self, _y: &[f64]) -> Option<f64> {
        None
    }

    fn state_names(&self) -> &[&str] {
        B::STATE
    }

    /// The body's rules ([`ContactBody::from_parameters`]): a struct literal
    /// skips them, `simulate` does not.
    fn parameter_error(&self) -> Option<String> {
        crate::simulate::body_forms::broken_rule(&self.body)
    }

    fn quantity_names(&self) -> &[&'static str] {
        &self.quantities.1
    }

    fn quantities(&self, y: &[f64], out: &mut [f64]) {
        if self.quantities.0.is_empty() {
            return;
        }
        self.with_outputs(y, |outputs| {
            for (o, &i) in out.iter_mut().zip(&self.quantities.0) {
                *o = outputs[i];
            }
        });
    }

    fn domain_conditions(&self) -> &'static [crate::DomainCondition] {
        B::DOMAIN
    }

    fn domain(&self, y: &[f64], out: &mut [f64]) {
        self.body.domain(y, out);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{EccentricCylinder, TippeTop};

    #[test]
    fn tippe_top_form_matches_the_body() {
        let top = TippeTop {
            m: 0.02,
            g: 9.81,
            R: 0.02,
            alpha: 0.3,
            I1: 3.008e-6,
            I3: 3.2e-6,
            mu: 0.3,
        };
        let form = EulerEquations::new(top);
        let y = [0.4, 0.3, 2.0, 150.0, 0.01, -0.02];
        let mut a = [0.0; 6];
        let mut b = [0.0; 6];
        form.rhs(&y, &mut a);
        top.rhs(&y, &mut b);
        for (a, b) in a.iter().zip(&b) {
            assert!((a - b).abs() <= 1e-12 * b.abs().max(1.0), "{a} {b}");
        }
        assert_eq!(form.euler_state(&y).to_array(), y);
        let state = crate::EulerState::from_slice(&y);
        assert_eq!(form.jellett(&y), Some(top.jellett(&state)));
        assert_eq!(form.energy(&y), top.total_energy(&y));
        assert_eq!(form.axis_norm(&y), None);
        assert_eq!(form.state_names(), TippeTop::STATE);
    }

    #[test]
    fn planar_form_pads_the_euler_state() {
        let cylinder = EccentricCylinder {
            m: 0.1,
            g: 9.81,
            R: 0.05,
            alpha: 0.3,
            I: 1e-4,
            mu: 0.3,
        };
        let form = EulerEquations::new(cylinder);
        assert_eq!(form.dim(), 3);
        assert_eq!(
            form.euler_state(&[0.5, 1.0, 0.1]).to_array(),
            [0.5, 1.0, 0.0, 0.0, 0.1, 0.0]
        );
        let state = EulerState {
            theta: 0.5,
            theta_dot: 1.0,
            nu_x: 0.1,
            ..EulerState::default()
        };
        assert_eq!(form.state_from_euler(&state), Ok(vec![0.5, 1.0, 0.1]));
    }
}
