//! [`Dynamics`]: what an integrator needs from a model.

use crate::EulerState;
use crate::simulate::InputError;
use crate::simulate::fixed::FixedRun;

/// A first-order system `dy/dt = f(y)` (autonomous: the generated bodies do
/// not depend on time) together with the quantities monitored along a run.
///
/// Every form of a body's equations implements it (the Euler-angle form
/// through [`crate::simulate::EulerEquations`]); [`crate::simulate::simulate`]
/// integrates any implementation with no further code. All methods take a
/// state slice of length [`Dynamics::dim`] and must not panic on any finite or
/// non-finite input: a quantity that is not defined at `y` comes out as a
/// non-finite number, which the integrator reports.
pub trait Dynamics {
    /// The dimension of the state vector.
    fn dim(&self) -> usize;

    /// The model as one that runs with the solver of its own dimension,
    /// where its type fixes the dimension (the forms of the generated
    /// bodies); `None` (the default): the run picks the solver for
    /// [`Dynamics::dim`] among those compiled for every supported dimension.
    fn fixed_run(&self) -> Option<&dyn FixedRun> {
        None
    }

    /// Writes `dy/dt` at `y` (both of length [`Dynamics::dim`]).
    fn rhs(&self, y: &[f64], dydt: &mut [f64]);

    /// Writes the Jacobian `d(dy/dt)/dy` at `y`, row-major, `dim x dim`
    /// (`jac[i * dim + j] = d f_i / d y_j`), and returns `true`; returns
    /// `false` (leaving `jac` unspecified) if the model has no Jacobian, in
    /// which case the integrator uses finite differences of [`Dynamics::rhs`].
    fn jacobian(&self, y: &[f64], jac: &mut [f64]) -> bool;

    /// The normal force `g_n` at `y` (N); the body leaves the plane where it
    /// reaches 0.
    fn normal_force(&self, y: &[f64]) -> f64;

    /// The denominator of `g_n`: where it vanishes the equations are not
    /// defined (the contact constraint cannot be satisfied).
    fn normal_force_denominator(&self, y: &[f64]) -> f64;

    /// [`Dynamics::normal_force`] and [`Dynamics::normal_force_denominator`]
    /// at `y` in one evaluation, where the model can share their work; the
    /// same values, bit for bit.
    fn normal_force_and_denominator(&self, y: &[f64]) -> (f64, f64) {
        (self.normal_force(y), self.normal_force_denominator(y))
    }

    /// The sign the denominator of `g_n` has where the model is valid (for
    /// instance at `y` with the contact point at rest, where friction does
    /// not enter it), `1.0` or `-1.0`; `None` (the default) if the model does
    /// not know it, in which case the sign at the initial state is taken as
    /// the valid one. A run whose initial denominator has the other sign
    /// stops at once with [`crate::simulate::StopReason::InvalidModel`].
    fn valid_denominator_sign(&self, _y: &[f64]) -> Option<f64> {
        None
    }

    /// The total energy at `y` (J); friction can only decrease it.
    fn energy(&self, y: &[f64]) -> f64;

    /// The Jellett integral `lambda = -L . a` at `y` (kg m^3/s), for bodies
    /// that conserve it; `None` otherwise.
    fn jellett(&self, y: &[f64]) -> Option<f64>;

    /// The state in Euler coordinates (radians, SI units), for output; a
    /// planar body gives its `theta, theta_dot, nu_x` and zeros elsewhere. A
    /// coordinate not defined at `y` is NaN (`phi_dot` on the symmetry axis,
    /// in the vector form).
    fn euler_state(&self, y: &[f64]) -> EulerState;

    /// The tilt `theta` of [`Dynamics::euler_state`] alone, which the run
    /// checks at every step for its crossing of pi/2; a form can compute it
    /// without the rest of the Euler state (it must give the same value).
    fn theta(&self, y: &[f64]) -> f64 {
        self.euler_state(y).theta
    }

    /// A quantity with the sign of `theta - pi/2` and the same zeros, which
    /// the run evaluates several times a step to find where the symmetry
    /// axis first passes the horizontal; by default `theta - pi/2`, and a
    /// form may give a cheaper one (the vector form: `-e3 . ez`).
    fn past_horizontal(&self, y: &[f64]) -> f64 {
        self.theta(y) - std::f64::consts::FRAC_PI_2
    }

    /// The model's state vector at the Euler state `state`, for
    /// [`crate::simulate::simulate`] from an [`EulerState`]; by default
    /// [`InputError::NoEulerMap`]. Both forms of a generated body have it;
    /// an Euler coordinate that the body's state does not have must be 0
    /// ([`InputError::NotInState`]).
    fn state_from_euler(&self, state: &EulerState) -> Result<Vec<f64>, InputError> {
        let _ = state;
        Err(InputError::NoEulerMap)
    }

    /// `|e3|` for forms whose state carries the symmetry axis `e3` (it must
    /// stay 1); `None` for forms without it.
    fn axis_norm(&self, y: &[f64]) -> Option<f64>;

    /// The conditions of the model's domain ([`crate::ContactBody::DOMAIN`]);
    /// by default none.
    fn domain_conditions(&self) -> &'static [crate::domain_condition::DomainCondition] {
        &[]
    }

    /// Writes the value of each of [`Dynamics::domain_conditions`] at `y`
    /// (positive inside the domain).
    fn domain(&self, y: &[f64], out: &mut [f64]) {
        let _ = (y, out);
    }

    /// Why the model's parameters make no physical body (a broken rule of
    /// the body's description, such as `m > 0` or `I3 <= 2 I1`); `None` (the
    /// default) where they are valid. [`crate::simulate::simulate`] refuses
    /// to run a model that gives a reason.
    fn parameter_error(&self) -> Option<String> {
        None
    }

    /// The names of the model's declared quantities ([`Dynamics::quantities`]),
    /// such as the tippe top's `rolling_energy` and `routh`; by default none.
    fn quantity_names(&self) -> &[&'static str] {
        &[]
    }

    /// Writes the declared quantities at `y`, in the order of
    /// [`Dynamics::quantity_names`] (NaN where one is not defined, such as at
    /// the poles of the Euler angles for the vector form).
    fn quantities(&self, y: &[f64], out: &mut [f64]) {
        let _ = (y, out);
    }

    /// [`Dynamics::quantities`] where the Euler state of `y` is already
    /// known (`euler` is [`Dynamics::euler_state`] at `y`), as at every
    /// sample: a form that computes its quantities from the Euler state
    /// skips converting again. The values must be those of
    /// [`Dynamics::quantities`].
    fn quantities_at(&self, y: &[f64], euler: &EulerState, out: &mut [f64]) {
        let _ = euler;
        self.quantities(y, out);
    }

    /// The names of the state coordinates, for messages (`"theta"`, ...);
    /// by default none, and messages say `y[i]`.
    fn state_names(&self) -> &[&str] {
        &[]
    }
}

/// The most values [`with_buffer`] keeps on the stack.
const STACK_VALUES: usize = 32;

/// Calls `f` with `n` zeros to write into: on the stack where they fit (the
/// outputs of every built-in body do), so that a sample allocates nothing.
pub(crate) fn with_buffer<R>(n: usize, f: impl FnOnce(&mut [f64]) -> R) -> R {
    if n <= STACK_VALUES {
        let mut buffer = [0.0; STACK_VALUES];
        f(&mut buffer[..n])
    } else {
        f(&mut vec![0.0; n])
    }
}

/// The name of state coordinate `i` of `model` (`y[i]` if the model does
/// not name it).
pub(crate) fn state_name<M: Dynamics + ?Sized>(model: &M, i: usize) -> String {
    match model.state_names().get(i) {
        Some(name) => (*name).to_string(),
        None => format!("y[{i}]"),
    }
}
