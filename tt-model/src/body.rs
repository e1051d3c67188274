//! The trait every generated body implements: a uniform, slice-based view of
//! the derived equations, used by the CLI, the integrators and the benchmarks.

use crate::batch::BatchError;
use crate::domain_condition::DomainCondition;
use std::fmt;

/// A rigid body in contact with a horizontal plane whose equations of motion
/// were derived by `#[derive(ContactBody)]`.
///
/// The first-order state `y` has the coordinates [`ContactBody::STATE`] (for
/// a body in space: `theta, theta_dot, phi_dot, omega3, nu_x, nu_y`; for a
/// planar body: `theta, theta_dot, nu_x`), SI units and radians. The methods
/// take slices of exactly that length.
pub trait ContactBody: Sized {
    /// The body prepared for many evaluations (its parameter-only
    /// subexpressions computed once); see [`ContactBody::prepare`].
    type Prepared: PreparedBody;

    /// The parameter names, the struct's fields in declaration order.
    const PARAMETERS: &'static [&'static str];
    /// The coordinates of the first-order state vector.
    const STATE: &'static [&'static str];
    /// The names of the components of `dy/dt`, in the order of [`ContactBody::STATE`].
    const RATES: &'static [&'static str];
    /// The quantities [`ContactBody::outputs`] writes: the highest derivatives,
    /// `g_n`, `energy` and the body's further functions: `jellett` where the
    /// engine proves it conserved, then the declared quantities (the tippe
    /// top's `rolling_energy` and `routh`).
    const OUTPUTS: &'static [&'static str];

    /// Builds the body from parameter values given in the order of
    /// [`ContactBody::PARAMETERS`], checking the body's rules.
    fn from_parameters(values: &[f64]) -> Result<Self, ParameterError>;

    /// Builds the body from parameter values without checking the rules
    /// (only their number): for formal limits that leave the physical range,
    /// such as the tippe top's `alpha = -l / R` in [`crate::limit`]. Its
    /// equations hold as algebra, not necessarily for a physical body.
    fn from_parameters_unchecked(values: &[f64]) -> Result<Self, ParameterError>;

    /// The parameter values in the order of [`ContactBody::PARAMETERS`].
    fn parameters(&self) -> Vec<f64>;

    /// Computes the parameter-only subexpressions of the equations once: the
    /// form integrators evaluate.
    fn prepare(&self) -> Self::Prepared;

    /// The explicit first-order right-hand side: writes `dy/dt` at `y`.
    fn rhs(&self, y: &[f64], dydt: &mut [f64]);

    /// Writes the Jacobian of [`ContactBody::rhs`] at `y`, row-major (`jac[i * n + j]
    /// = d(dy_i/dt)/dy_j`), and returns true; bodies without a generated Jacobian
    /// return false and leave `jac` alone.
    fn jacobian(&self, y: &[f64], jac: &mut [f64]) -> bool {
        let _ = (y, jac);
        false
    }

    /// Writes the quantities named by [`ContactBody::OUTPUTS`] at `y`.
    fn outputs(&self, y: &[f64], out: &mut [f64]);

    /// The normal force `g_n` at `y`, from the twice-differentiated contact constraint.
    fn normal_force(&self, y: &[f64]) -> f64;

    /// The denominator of `g_n` (the determinant of the block of the linear
    /// system that determines `g_n`): where it vanishes the model is not defined.
    fn normal_force_denominator(&self, y: &[f64]) -> f64;

    /// [`ContactBody::normal_force`] and [`ContactBody::normal_force_denominator`]
    /// at `y` in one evaluation (the generated bodies share what the two
    /// have in common); the same values, bit for bit.
    fn normal_force_and_denominator(&self, y: &[f64]) -> (f64, f64) {
        (self.normal_force(y), self.normal_force_denominator(y))
    }

    /// The total energy `E = 1/2 m |s'|^2 + 1/2 omega . L + m g s . ez` at `y`.
    fn total_energy(&self, y: &[f64]) -> f64;

    /// The body description the equations were derived from, in the textual
    /// form that `tt_symbolic::Description::parse` reads.
    fn description() -> &'static str;

    /// The conditions under which the description holds (the centre of mass
    /// above the plane, the contact point the lowest one, a rim off the
    /// plane's ..., and the description's `domain = (...)`): each value
    /// [`ContactBody::domain`] writes must stay positive.
    const DOMAIN: &'static [DomainCondition] = &[];

    /// Writes the value of each condition of [`ContactBody::DOMAIN`] at `y`:
    /// positive inside the domain.
    fn domain(&self, y: &[f64], out: &mut [f64]) {
        let _ = (y, out);
    }
}

/// The vector form of a body's equations: the state (L, e3, r') of
/// [`crate::VectorState`], without coordinate singularity. Generated for
/// bodies whose contact vector is written with e3, ez and cos(theta).
pub trait VectorForm: ContactBody {
    /// The vector form prepared for many evaluations.
    type VectorPrepared: PreparedBody;

    /// Computes the vector form's parameter-only subexpressions once.
    fn prepare_vector(&self) -> Self::VectorPrepared;

    /// The vector form's right-hand side at `y` (8 coordinates).
    fn vector_rhs(&self, y: &[f64], dydt: &mut [f64]);

    /// Writes the Jacobian of [`VectorForm::vector_rhs`] at `y`, row-major 8 x 8.
    fn vector_jacobian(&self, y: &[f64], jac: &mut [f64]);

    /// g_n at the vector state `y`.
    fn vector_normal_force(&self, y: &[f64]) -> f64;

    /// The denominator of g_n at the vector state `y`.
    fn vector_normal_force_denominator(&self, y: &[f64]) -> f64;

    /// [`VectorForm::vector_normal_force`] and
    /// [`VectorForm::vector_normal_force_denominator`] at `y` in one
    /// evaluation; the same values, bit for bit.
    fn vector_normal_force_and_denominator(&self, y: &[f64]) -> (f64, f64) {
        (
            self.vector_normal_force(y),
            self.vector_normal_force_denominator(y),
        )
    }

    /// The total energy at the vector state `y`.
    fn vector_total_energy(&self, y: &[f64]) -> f64;

    /// The Jellett integral -L . a at the vector state `y`.
    fn vector_jellett_integral(&self, y: &[f64]) -> f64;

    /// The vector state of an Euler state (6 coordinates), with the frame K at phi = 0.
    fn euler_to_vector(&self, euler: &[f64]) -> [f64; 8];

    /// The Euler state of a vector state; singular (phi_dot not finite) where sin(theta) = 0.
    fn vector_to_euler(&self, y: &[f64]) -> [f64; 6];

    /// Writes the values of the conditions of [`ContactBody::DOMAIN`] at the vector state `y`.
    fn vector_domain(&self, y: &[f64], out: &mut [f64]) {
        let _ = (y, out);
    }
}

/// A body prepared for many evaluations of its right-hand side.
pub trait PreparedBody {
    /// The number of coordinates of the state `y` of [`PreparedBody::rhs`].
    const DIM: usize;

    /// The run of `model` (a form of this body) with the solver for
    /// [`PreparedBody::DIM`] coordinates; the generated bodies give the
    /// dimension here as a number, so that a run compiles one solver for it.
    /// By default the solver is chosen by the model's dimension at run time.
    #[doc(hidden)]
    fn run_model<M: crate::simulate::Dynamics + ?Sized>(
        model: &M,
        y0: &[f64],
        options: &crate::simulate::Options,
        observer: &mut dyn crate::simulate::Observer,
    ) -> Result<crate::simulate::Outcome, crate::simulate::InputError>
    where
        Self: Sized,
    {
        crate::simulate::run_any_dimension(model, y0, options, observer)
    }

    /// The explicit first-order right-hand side: writes `dy/dt` at `y`, the
    /// same values as [`ContactBody::rhs`].
    fn rhs(&self, y: &[f64], dydt: &mut [f64]);

    /// [`PreparedBody::rhs`] at many states at once, in structure-of-arrays
    /// layout ([`crate::batch`]): `states[i * n + k]` is coordinate `i` of
    /// state `k`, and `rates` gets `d/dt` of it in the same place. Returns
    /// `n`, or an error if `states` is not [`PreparedBody::DIM`] columns or
    /// `rates` is not as long. The values are those of `rhs`, bit for bit;
    /// the generated bodies evaluate several states per instruction where
    /// the processor can.
    ///
    /// ```
    /// use tt_model::{PreparedBody, TippeTop, VectorForm};
    /// let top = TippeTop { m: 0.02, g: 9.81, R: 0.02, alpha: 0.3, I1: 3.008e-6, I3: 3.2e-6, mu: 0.3 };
    /// let prepared = top.prepare_vector();
    /// let a = top.euler_to_vector(&[0.1, 0.0, 0.0, 155.0, 0.0, 0.0]);
    /// let b = top.euler_to_vector(&[1.2, 0.5, 3.0, 40.0, 0.05, -0.03]);
    /// // two states, a column per coordinate
    /// let states: Vec<f64> = (0..8).flat_map(|i| [a[i], b[i]]).collect();
    /// let mut rates = vec![0.0; 16];
    /// assert_eq!(prepared.rhs_batch(&states, &mut rates)?, 2);
    /// let mut one = [0.0; 8];
    /// prepared.rhs(&b, &mut one);
    /// assert!((0..8).all(|i| rates[i * 2 + 1] == one[i]));
    /// # Ok::<(), tt_model::batch::BatchError>(())
    /// ```
    fn rhs_batch(&self, states: &[f64], rates: &mut [f64]) -> Result<usize, BatchError> {
        one_by_one(self, Self::DIM, states, rates)
    }
}

/// A parameter set that cannot make a body.
#[derive(Debug, Clone, PartialEq)]
pub enum ParameterError {
    /// The number of values does not match the number of parameters.
    WrongCount {
        /// How many parameters the body has.
        expected: usize,
        /// How many values were given.
        got: usize,
    },
    /// A parameter is NaN or infinite.
    NotFinite {
        /// The parameter.
        parameter: &'static str,
        /// Its value.
        value: f64,
    },
    /// A rule on the parameters does not hold.
    Invalid {
        /// The parameter the rule is about.
        parameter: &'static str,
        /// Its value.
        value: f64,
        /// The rule, as the description or the physics states it.
        rule: &'static str,
    },
}

impl fmt::Display for ParameterError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ParameterError::WrongCount { expected, got } => {
                write!(f, "expected {expected} parameter values, got {got}")
            }
            ParameterError::NotFinite { parameter, value } => {
                write!(
                    f,
                    "the parameter {parameter} = {value} is not a finite number"
                )
            }
            ParameterError::Invalid {
                parameter,
                value,
                rule,
            } => {
                write!(
                    f,
                    "the parameter {parameter} = {} breaks the rule {rule}",
                    Shown(*value)
                )
            }
        }
    }
}

impl std::error::Error for ParameterError {}

/// A parameter's value as a message shows it: as written for everyday
/// magnitudes, in exponent notation for very large or small ones.
struct Shown(f64);

impl fmt::Display for Shown {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let a = self.0.abs();
        if a != 0.0 && a.is_finite() && !(1e-4..1e9).contains(&a) {
            write!(f, "{:e}", self.0)
        } else {
            write!(f, "{}", self.0)
        }
    }
}

/// [`PreparedBody::rhs_batch`] for any prepared body: a state at a time
/// through [`PreparedBody::rhs`].
fn one_by_one<P: PreparedBody + ?Sized>(
    prepared: &P,
    dim: usize,
    states: &[f64],
    rates: &mut [f64],
) -> Result<usize, BatchError> {
    let n = crate::batch::batch_len(dim, states.len(), rates.len())?;
    let (mut y, mut dydt) = (vec![0.0; dim], vec![0.0; dim]);
    for k in 0..n {
        for (i, y) in y.iter_mut().enumerate() {
            *y = states[i * n + k];
        }
        prepared.rhs(&y, &mut dydt);
        for (i, d) in dydt.iter().enumerate() {
            rates[i * n + k] = *d;
        }
    }
    Ok(n)
}
