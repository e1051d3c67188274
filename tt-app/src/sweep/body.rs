//! [`SweepBody`]: the body a sweep runs, a built-in one (`--body NAME`) or
//! one described in a file (`--body-file PATH`, [`crate::sweep::file`]), and
//! what the sweep asks of either: its parameters and state (the keys), its
//! defaults (as `tt simulate` has them) and its forms.

use std::sync::Arc;

use crate::Error;
use crate::defaults::file_initial;
use crate::registry::BodyName;
use crate::requests::{BodyRef, SweepRequest};
use crate::sweep::file::SweepFile;

/// The body of a sweep.
#[derive(Debug, Clone)]
pub enum SweepBody {
    /// A compiled body.
    Builtin(BodyName),
    /// A body described in a file, derived when the sweep started (shared by
    /// the threads; each builds its interpreted bodies from it).
    File(Arc<SweepFile>),
}

impl SweepBody {
    /// The body of `args`: `--body-file` read and derived (checked against
    /// `--body-file-hash` if given), or `--body`.
    pub fn load(args: &SweepRequest) -> Result<SweepBody, Error> {
        match &args.body {
            BodyRef::File(path) => Ok(SweepBody::File(Arc::new(SweepFile::load(
                path,
                args.body_file_hash,
            )?))),
            BodyRef::Loaded(loaded) => Err(Error::Usage(format!(
                "a sweep takes a built-in body or a body file, not the description {} held in memory",
                loaded.file.name
            ))),
            BodyRef::Builtin(body) => Ok(SweepBody::Builtin(*body)),
        }
    }

    /// The body's name in messages: the built-in name, or the file's stem.
    pub fn name(&self) -> &str {
        match self {
            SweepBody::Builtin(body) => body.name(),
            SweepBody::File(file) => file.name,
        }
    }

    /// The built-in body, if it is one.
    pub fn builtin(&self) -> Option<BodyName> {
        match self {
            SweepBody::Builtin(body) => Some(*body),
            SweepBody::File(_) => None,
        }
    }

    /// The parameters' names, in the body's order.
    pub fn parameter_names(&self) -> &'static [&'static str] {
        match self {
            SweepBody::Builtin(body) => body.parameter_names(),
            SweepBody::File(file) => file.parameters,
        }
    }

    /// The state's names (the Euler form's coordinates), in the body's order.
    pub fn state_names(&self) -> &'static [&'static str] {
        match self {
            SweepBody::Builtin(body) => body.state_names(),
            SweepBody::File(file) => file.state,
        }
    }

    /// Whether the body has the derived key `gamma` (it has `I1` and `I3`).
    pub fn has_gamma(&self) -> bool {
        let params = self.parameter_names();
        params.contains(&"I1") && params.contains(&"I3")
    }

    /// Whether the body has a vector form (all but the planar bodies).
    pub fn has_vector_form(&self) -> bool {
        match self {
            SweepBody::Builtin(body) => body.entry().has_vector_form(),
            SweepBody::File(file) => file.has_vector_form(),
        }
    }

    /// The default of parameter `name` given the others (`given`): a
    /// built-in body's as `tt simulate` has it, the file's otherwise.
    pub(crate) fn default_parameter(&self, name: &str, given: &dyn Fn(&str) -> f64) -> Option<f64> {
        match self {
            SweepBody::Builtin(body) => body.entry().default_parameter(name, given),
            SweepBody::File(file) => file.default_of(name),
        }
    }

    /// The default initial value of the coordinate `name`, as `tt simulate`
    /// has it (for a file's body: its `init`, or theta = 0.1, omega3 = 155
    /// and the rest 0 if it has none).
    pub(crate) fn default_initial(&self, name: &str, given: &dyn Fn(&str) -> f64) -> f64 {
        match self {
            SweepBody::Builtin(body) => body.entry().default_initial(name, given),
            SweepBody::File(file) => file_initial(&file.initial, name),
        }
    }
}
