//! What to run, as plain data: a request for each thing the application
//! does ([`SimulateRequest`], [`SweepRequest`], [`MergeRequest`],
//! [`EvalRequest`], [`DescribeRequest`], [`EquationsRequest`],
//! [`SurfaceRequest`], [`PotentialRequest`]), the body it is about
//! ([`BodyRef`]) and the named choices of their options ([`MethodName`],
//! [`FormName`], [`EquationFormat`]). The `tt` command fills them from its
//! command line (tt-cli), the Python package from its keyword arguments
//! (tt-py); the values are checked as [`crate::inputs`] checks them.

mod body;
mod choices;
mod equations;
mod eval;
mod figures;
mod simulate;
mod sweep;

pub use body::BodyRef;
pub use choices::{EquationFormat, FormName, MethodName};
pub use equations::{DescribeRequest, EquationsRequest};
pub use eval::EvalRequest;
pub use figures::{PotentialRequest, SurfaceRequest};
pub use simulate::{Integration, SimulateRequest};
pub use sweep::{MergeRequest, SweepRequest};
