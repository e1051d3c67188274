//! [`VectorEquations`]: the vector form (L, e3, r') of a generated body as
//! [`Dynamics`], the form without coordinate singularity.

use crate::simulate::body_forms::body_coordinates;
use crate::simulate::dynamics::with_buffer;
use crate::simulate::initial_state::EULER_NAMES;
use crate::simulate::{Dynamics, FixedRun, InputError, Observer, Options, Outcome};
use crate::{EulerState, PreparedBody, VectorForm};

/// Where `sin(theta)` is below this, the symmetry axis is taken as vertical
/// and `phi_dot` as not defined (NaN in [`Dynamics::euler_state`]): its
/// rounding error grows like `1 / sin(theta)`.
pub const AXIS_VERTICAL_SIN_THETA: f64 = 1e-6;

/// The names of the vector form's coordinates.
const VECTOR_NAMES: [&str; 8] = [
    "L_x", "L_y", "L_z", "e3_x", "e3_y", "e3_z", "r_dot_x", "r_dot_y",
];

/// The vector form of a generated body, ready for integration: the prepared
/// right-hand side, the generated Jacobian, and the body's own functions as
/// monitors. It passes through theta = 0 and theta = pi, where the Euler form
/// is singular; only the Euler coordinates written out at the samples are
/// singular there: `phi_dot` is NaN (not defined) where
/// `sin(theta) < `[`AXIS_VERTICAL_SIN_THETA`].
///
/// ```
/// use tt_model::simulate::{Dynamics, VectorEquations};
/// use tt_model::{EulerState, TippeTop, VectorForm};
/// let top = TippeTop { m: 0.02, g: 9.81, R: 0.02, alpha: 0.3, I1: 3.008e-6, I3: 3.2e-6, mu: 0.3 };
/// let form = VectorEquations::new(top);
/// let start = EulerState { theta: 0.1, omega3: 155.0, ..EulerState::default() };
/// let y = form.state_from_euler(&start)?;
/// assert_eq!(y, top.euler_to_vector(&start.to_array()));
/// assert_eq!(form.dim(), 8);
/// assert!((form.axis_norm(&y).unwrap() - 1.0).abs() < 1e-15);
/// assert!((form.euler_state(&y).omega3 - 155.0).abs() < 1e-9);
/// # Ok::<(), tt_model::simulate::InputError>(())
/// ```
#[derive(Debug, Clone)]
pub struct VectorEquations<B: VectorForm> {
    body: B,
    prepared: B::VectorPrepared,
    /// Whether the body conserves the Jellett integral.
    conserves_jellett: bool,
    /// The declared quantities: their indices in `B::OUTPUTS`, and names.
    quantities: (Vec<usize>, Vec<&'static str>),
    /// For each coordinate of the Euler form (`B::STATE`), its slot in
    /// [`EulerState::to_array`] (`None`: not an Euler coordinate, NaN).
    euler_slots: Vec<Option<usize>>,
}

impl<B: VectorForm> VectorEquations<B> {
    /// The vector form of `body`: prepares it once.
    pub fn new(body: B) -> Self {
        let prepared = body.prepare_vector();
        let conserves_jellett = B::OUTPUTS.contains(&"jellett");
        VectorEquations {
            body,
            prepared,
            conserves_jellett,
            quantities: crate::simulate::body_forms::declared_quantities::<B>(),
            euler_slots: B::STATE
                .iter()
                .map(|name| EULER_NAMES.iter().position(|e| e == name))
                .collect(),
        }
    }

    /// The declared quantities at the Euler state `euler`: the Euler form's
    /// outputs at its coordinates.
    fn quantities_of_euler(&self, euler: &EulerState, out: &mut [f64]) {
        let euler = euler.to_array();
        with_buffer(self.euler_slots.len(), |state| {
            for (s, slot) in state.iter_mut().zip(&self.euler_slots) {
                *s = slot.map_or(f64::NAN, |i| euler[i]);
            }
            with_buffer(B::OUTPUTS.len(), |outputs| {
                self.body.outputs(state, outputs);
                for (o, &i) in out.iter_mut().zip(&self.quantities.0) {
                    *o = outputs[i];
                }
            });
        });
    }

    /// The body.
    pub fn body(&self) -> &B {
        &self.body
    }
}

impl<B: VectorForm> FixedRun for VectorEquations<B> {
    fn run_fixed(
        &self,
        y0: &[f64],
        options: &Options,
        observer: &mut dyn Observer,
    ) -> Result<Outcome, InputError> {
        <B::VectorPrepared as PreparedBody>::run_model(self, y0, options, observer)
    }
}

impl<B: VectorForm> Dynamics for VectorEquations<B> {
    fn fixed_run(&self) -> Option<&dyn FixedRun> {
        Some(self)
    }

    fn dim(&self) -> usize {
        8
    }

    #[inline]
    fn rhs(&self, y: &[f64], dydt: &mut [f64]) {
        self.prepared.rhs(y, dydt);
    }

    fn jacobian(&self, y: &[f64], jac: &mut [f64]) -> bool {
        self.body.vector_jacobian(y, jac);
        true
    }

    fn normal_force(&self, y: &[f64]) -> f64 {
        self.body.vector_normal_force(y)
    }

    fn normal_force_denominator(&self, y: &[f64]) -> f64 {
        self.body.vector_normal_force_denominator(y)
    }

    fn normal_force_and_denominator(&self, y: &[f64]) -> (f64, f64) {
        self.body.vector_normal_force_and_denominator(y)
    }

    /// The sign of the denominator at the same (L, e3) with the contact point
    /// at rest (v_A = 0), where friction drops out of it.
    fn valid_denominator_sign(&self, y: &[f64]) -> Option<f64> {
        let mut euler = self.body.vector_to_euler(y);
        if !euler.iter().all(|v| v.is_finite()) {
            return None;
        }
        euler[4] = 0.0;
        euler[5] = 0.0;
        let mut at_rest = self.body.euler_to_vector(&euler);
        // keep (L, e3) exactly; only r' changes
        at_rest[..6].copy_from_slice(&y[..6]);
        let d = self.body.vector_normal_force_denominator(&at_rest);
        (d != 0.0 && d.is_finite()).then(|| d.signum())
    }

    fn energy(&self, y: &[f64]) -> f64 {
        self.body.vector_total_energy(y)
    }

    /// -L . a where the body conserves it (the engine proved it, and the
    /// Euler form's outputs list `jellett`); `None` otherwise.
    fn jellett(&self, y: &[f64]) -> Option<f64> {
        self.conserves_jellett
            .then(|| self.body.vector_jellett_integral(y))
    }

    /// The Euler state of `y`; `phi_dot` is NaN (not defined) where
    /// `sin(theta) < `[`AXIS_VERTICAL_SIN_THETA`].
    fn euler_state(&self, y: &[f64]) -> EulerState {
        let mut euler = self.body.vector_to_euler(y);
        let norm = (y[3] * y[3] + y[4] * y[4] + y[5] * y[5]).sqrt();
        let sin_theta = (y[3] * y[3] + y[4] * y[4]).sqrt() / norm;
        if sin_theta.is_nan() || sin_theta < AXIS_VERTICAL_SIN_THETA {
            euler[2] = f64::NAN;
        }
        EulerState::from_array(euler)
    }

    /// `atan2(sqrt(e3_x^2 + e3_y^2), e3_z)`, as `to_euler_state` computes it.
    fn theta(&self, y: &[f64]) -> f64 {
        (y[3] * y[3] + y[4] * y[4]).sqrt().atan2(y[5])
    }

    fn past_horizontal(&self, y: &[f64]) -> f64 {
        -y[5]
    }

    /// The vector state of the body at `state` (the generated
    /// `euler_to_vector` of its own coordinates: a rolling body's `nu_x`,
    /// `nu_y` must be 0).
    fn state_from_euler(&self, state: &EulerState) -> Result<Vec<f64>, InputError> {
        let coordinates = body_coordinates::<B>(state)?;
        Ok(self.body.euler_to_vector(&coordinates).to_vec())
    }

    fn axis_norm(&self, y: &[f64]) -> Option<f64> {
        Some((y[3] * y[3] + y[4] * y[4] + y[5] * y[5]).sqrt())
    }

    fn state_names(&self) -> &[&str] {
        &VECTOR_NAMES
    }

    /// The body's rules ([`crate::ContactBody::from_parameters`]).
    fn parameter_error(&self) -> Option<String> {
        crate::simulate::body_forms::broken_rule(&self.body)
    }

    fn quantity_names(&self) -> &[&'static str] {
        &self.quantities.1
    }

    /// The declared quantities of the Euler form at the Euler state of `y`
    /// (NaN where that is not defined: on the symmetry axis).
    fn quantities(&self, y: &[f64], out: &mut [f64]) {
        if !self.quantities.0.is_empty() {
            self.quantities_of_euler(&self.euler_state(y), out);
        }
    }

    fn quantities_at(&self, _y: &[f64], euler: &EulerState, out: &mut [f64]) {
        if !self.quantities.0.is_empty() {
            self.quantities_of_euler(euler, out);
        }
    }

    fn domain_conditions(&self) -> &'static [crate::DomainCondition] {
        B::DOMAIN
    }

    fn domain(&self, y: &[f64], out: &mut [f64]) {
        self.body.vector_domain(y, out);
    }
}
