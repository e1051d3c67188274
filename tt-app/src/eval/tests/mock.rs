//! Toy bodies for the evaluator's tests: [`Mock`] chooses between [`Toy`]
//! and [`Other`].

use tt_model::{ContactBody, ParameterError};

use crate::eval::{BodySet, Request, answer};

/// A toy body: parameters `a, b`, state `x, v`; outputs `z_sum = a x + b v`
/// and `a_ratio = a / x` (not finite at x = 0). The output names are not
/// in alphabetical order, to check that the order is kept.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Toy {
    pub(super) a: f64,
    pub(super) b: f64,
}

impl tt_model::PreparedBody for Toy {
    const DIM: usize = <Self as ContactBody>::STATE.len();

    fn rhs(&self, y: &[f64], dydt: &mut [f64]) {
        ContactBody::rhs(self, y, dydt)
    }
}

impl ContactBody for Toy {
    type Prepared = Toy;
    const PARAMETERS: &'static [&'static str] = &["a", "b"];
    const STATE: &'static [&'static str] = &["x", "v"];
    const RATES: &'static [&'static str] = &["x_dot", "v_dot"];
    const OUTPUTS: &'static [&'static str] = &["z_sum", "a_ratio"];

    fn from_parameters(values: &[f64]) -> Result<Self, ParameterError> {
        match values {
            [a, b] => Ok(Toy { a: *a, b: *b }),
            _ => Err(ParameterError::WrongCount {
                expected: 2,
                got: values.len(),
            }),
        }
    }
    fn from_parameters_unchecked(values: &[f64]) -> Result<Self, ParameterError> {
        Self::from_parameters(values)
    }
    fn parameters(&self) -> Vec<f64> {
        vec![self.a, self.b]
    }
    fn prepare(&self) -> Toy {
        self.clone()
    }
    fn rhs(&self, y: &[f64], dydt: &mut [f64]) {
        dydt[0] = y[1];
        dydt[1] = -self.a * y[0];
    }
    fn outputs(&self, y: &[f64], out: &mut [f64]) {
        out[0] = self.a * y[0] + self.b * y[1];
        out[1] = self.a / y[0];
    }
    fn normal_force(&self, _y: &[f64]) -> f64 {
        self.b
    }
    fn normal_force_denominator(&self, _y: &[f64]) -> f64 {
        1.0
    }
    fn total_energy(&self, y: &[f64]) -> f64 {
        0.5 * (y[1] * y[1] + self.a * y[0] * y[0])
    }
    fn description() -> &'static str {
        "toy"
    }
}

/// A second toy: parameter `k`, state `q`, output `kq = k q`.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Other {
    pub(super) k: f64,
}

impl tt_model::PreparedBody for Other {
    const DIM: usize = <Self as ContactBody>::STATE.len();

    fn rhs(&self, y: &[f64], dydt: &mut [f64]) {
        ContactBody::rhs(self, y, dydt)
    }
}

impl ContactBody for Other {
    type Prepared = Other;
    const PARAMETERS: &'static [&'static str] = &["k"];
    const STATE: &'static [&'static str] = &["q"];
    const RATES: &'static [&'static str] = &["q_dot"];
    const OUTPUTS: &'static [&'static str] = &["kq"];

    fn from_parameters(values: &[f64]) -> Result<Self, ParameterError> {
        match values {
            [k] => Ok(Other { k: *k }),
            _ => Err(ParameterError::WrongCount {
                expected: 1,
                got: values.len(),
            }),
        }
    }
    fn from_parameters_unchecked(values: &[f64]) -> Result<Self, ParameterError> {
        Self::from_parameters(values)
    }
    fn parameters(&self) -> Vec<f64> {
        vec![self.k]
    }
    fn prepare(&self) -> Other {
        self.clone()
    }
    fn rhs(&self, _y: &[f64], dydt: &mut [f64]) {
        dydt[0] = self.k;
    }
    fn outputs(&self, y: &[f64], out: &mut [f64]) {
        out[0] = self.k * y[0];
    }
    fn normal_force(&self, _y: &[f64]) -> f64 {
        0.0
    }
    fn normal_force_denominator(&self, _y: &[f64]) -> f64 {
        1.0
    }
    fn total_energy(&self, _y: &[f64]) -> f64 {
        0.0
    }
    fn description() -> &'static str {
        "other"
    }
}

/// The bodies of the tests.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Mock {
    Toy,
    Other,
}

impl BodySet for Mock {
    fn names() -> &'static [&'static str] {
        &["toy", "other"]
    }
    fn from_name(name: &str) -> Option<Self> {
        match name {
            "toy" => Some(Mock::Toy),
            "other" => Some(Mock::Other),
            _ => None,
        }
    }
    fn answer(self, request: &Request) -> Result<String, String> {
        match self {
            Mock::Toy => answer::<Toy>(request),
            Mock::Other => answer::<Other>(request),
        }
    }
}
