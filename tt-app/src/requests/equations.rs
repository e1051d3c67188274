//! [`DescribeRequest`] and [`EquationsRequest`]: what is known of a body,
//! and its derived equations as text.

use super::{BodyRef, EquationFormat, FormName};

/// Describe a body: its parameters, state, outputs, what is proven
/// conserved and its description (`tt describe`).
#[derive(Debug, Clone, Default)]
pub struct DescribeRequest {
    /// The body.
    pub body: BodyRef,
}

/// A body's equations of motion as the engine derived them (`tt equations`).
#[derive(Debug, Clone)]
pub struct EquationsRequest {
    /// The body.
    pub body: BodyRef,
    /// How to write them.
    pub format: EquationFormat,
    /// Which form: the Euler angles or the vector form.
    pub form: FormName,
}

impl Default for EquationsRequest {
    /// The tippe top's Euler form as text.
    fn default() -> Self {
        EquationsRequest {
            body: BodyRef::default(),
            format: EquationFormat::Text,
            form: FormName::Euler,
        }
    }
}
