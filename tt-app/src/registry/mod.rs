//! The registry of the built-in bodies: for each, declared once (in
//! `registry/builtin.rs`, a [`BodyEntry`] each), its name, a one-line summary, its parameters with their SI
//! units and defaults, its default initial state and the forms of its
//! equations; and the one dispatch from a [`BodyName`] to the concrete body
//! type of `tt_model` ([`visit`] with a [`BodyVisitor`]).
//!
//! Nothing here parses a command line or prints. [`BodyName`] is defined in
//! [`name`], with its forwards to the entries; the command's clap value enum
//! of `--body` (in tt-cli) takes its names and help from [`names`] and the
//! entries' summaries.

mod builtin;
pub mod name;

use std::sync::OnceLock;

use tt_model::{ContactBody, VectorForm};

pub use builtin::{ALL, visit};
pub use name::BodyName;

/// A default value: a function of the values in force for the other keys
/// (`given(name)`: the value given for `name`, or its own default with
/// nothing given; NaN for a key that has neither).
pub type DefaultRule = fn(&dyn Fn(&str) -> f64) -> f64;

/// A parameter of a built-in body.
#[derive(Debug, Clone, Copy)]
pub struct Parameter {
    /// Its name (a field of the body's struct).
    pub name: &'static str,
    /// Its SI unit, as `tt describe` shows it.
    pub unit: &'static str,
    /// Its default (`tt simulate`'s), given the other parameters.
    pub default: DefaultRule,
}

/// The default initial value of one state coordinate of a built-in body.
#[derive(Debug, Clone, Copy)]
pub struct Initial {
    /// The coordinate (one of the body's `ContactBody::STATE`).
    pub name: &'static str,
    /// Its default, given the other coordinates.
    pub default: DefaultRule,
}

/// A form's equations as the macro printed them.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Equations {
    /// As text (`EQUATIONS_TEXT`, `VECTOR_EQUATIONS_TEXT`).
    pub text: &'static str,
    /// As LaTeX (`EQUATIONS_LATEX`, `VECTOR_EQUATIONS_LATEX`).
    pub latex: &'static str,
}

/// Everything the command knows of a built-in body besides its type.
#[derive(Debug)]
pub struct BodyEntry {
    /// The name on the command line and in input lines (`--body`, `"body"`).
    pub name: &'static str,
    /// The one-line description (`tt bodies`, `tt describe`).
    pub summary: &'static str,
    /// The parameters, in the order of the body's `ContactBody::PARAMETERS`.
    pub parameters: &'static [Parameter],
    /// The default initial state: the coordinates not listed start at 0.
    pub initial: &'static [Initial],
    /// The Euler form's equations (every body has it).
    pub euler: Equations,
    /// The vector form's equations, if the body has that form.
    pub vector: Option<Equations>,
}

impl BodyEntry {
    /// The parameter called `name`.
    pub fn parameter(&self, name: &str) -> Option<&'static Parameter> {
        self.parameters.iter().find(|p| p.name == name)
    }

    /// The SI unit of the parameter `name`.
    pub fn unit(&self, name: &str) -> Option<&'static str> {
        self.parameter(name).map(|p| p.unit)
    }

    /// The default of the parameter `name`, given the others (see
    /// [`DefaultRule`]); `None` if the body has no such parameter.
    pub fn default_parameter(&self, name: &str, given: &dyn Fn(&str) -> f64) -> Option<f64> {
        self.parameter(name).map(|p| (p.default)(given))
    }

    /// The default initial value of the coordinate `name`, given the others:
    /// 0 for a coordinate the entry does not list.
    pub fn default_initial(&self, name: &str, given: &dyn Fn(&str) -> f64) -> f64 {
        self.initial
            .iter()
            .find(|i| i.name == name)
            .map_or(0.0, |i| (i.default)(given))
    }

    /// The parameters' defaults with nothing given, in order.
    pub fn default_parameters(&self) -> Vec<(&'static str, f64)> {
        let names: Vec<&'static str> = self.parameters.iter().map(|p| p.name).collect();
        resolve(&names, &|_| None, &|name, given| {
            self.default_parameter(name, given)
        })
        .unwrap_or_default()
    }

    /// The default initial state for the coordinates `state` (the body's
    /// `ContactBody::STATE`), in order.
    pub fn default_state(&self, state: &[&'static str]) -> Vec<(&'static str, f64)> {
        resolve(state, &|_| None, &|name, given| {
            Some(self.default_initial(name, given))
        })
        .unwrap_or_default()
    }

    /// Whether the body has the vector form (all but the planar bodies).
    pub fn has_vector_form(&self) -> bool {
        self.vector.is_some()
    }
}

/// Work generic over the concrete body type, handed to [`visit`].
pub trait BodyVisitor: Sized {
    /// What the work gives.
    type Output;

    /// The work for the body type `B` (of the registry entry `entry`); for
    /// a body with a vector form, [`BodyVisitor::visit_vector`] is called instead.
    fn visit<B: ContactBody + Send + Sync + 'static>(
        self,
        entry: &'static BodyEntry,
    ) -> Self::Output;

    /// The work for the body type `B`, which has a vector form; by default
    /// [`BodyVisitor::visit`].
    fn visit_vector<B: VectorForm + Send + Sync + 'static>(
        self,
        entry: &'static BodyEntry,
    ) -> Self::Output {
        self.visit::<B>(entry)
    }
}

/// The registry entry of `body`.
pub fn entry(body: BodyName) -> &'static BodyEntry {
    struct Entry;
    impl BodyVisitor for Entry {
        type Output = &'static BodyEntry;
        fn visit<B: ContactBody>(self, entry: &'static BodyEntry) -> &'static BodyEntry {
            entry
        }
    }
    visit(body, Entry)
}

/// The names of the body type's parameters, state and outputs
/// (`ContactBody::PARAMETERS`, `STATE`, `OUTPUTS`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Names {
    /// `ContactBody::PARAMETERS`.
    pub parameters: &'static [&'static str],
    /// `ContactBody::STATE`.
    pub state: &'static [&'static str],
    /// `ContactBody::OUTPUTS`.
    pub outputs: &'static [&'static str],
}

/// The names of `body`'s type.
pub fn names_of(body: BodyName) -> Names {
    struct Of;
    impl BodyVisitor for Of {
        type Output = Names;
        fn visit<B: ContactBody>(self, _: &'static BodyEntry) -> Names {
            Names {
                parameters: B::PARAMETERS,
                state: B::STATE,
                outputs: B::OUTPUTS,
            }
        }
    }
    visit(body, Of)
}

/// The names of every built-in body, in the order of [`ALL`].
pub fn names() -> &'static [&'static str] {
    static NAMES: OnceLock<Vec<&'static str>> = OnceLock::new();
    NAMES.get_or_init(|| ALL.iter().map(|body| entry(*body).name).collect())
}

/// The built-in body called `name`.
pub fn find(name: &str) -> Option<BodyName> {
    ALL.into_iter().find(|body| entry(*body).name == name)
}

/// A default for a key: `default(name, given)`, with `given` giving the
/// values in force for the other keys; `None` if the key has none.
pub type Defaults<'a> = &'a dyn Fn(&str, &dyn Fn(&str) -> f64) -> Option<f64>;

/// The values of `names`: `explicit(name)` where given, else the default,
/// which sees the values of the other keys one level deep (their explicit
/// value, or their default with nothing given, NaN for neither). The name
/// that has neither value nor default is the error.
pub fn resolve(
    names: &[&'static str],
    explicit: &dyn Fn(&str) -> Option<f64>,
    default: Defaults<'_>,
) -> Result<Vec<(&'static str, f64)>, &'static str> {
    let lookup = |name: &str| {
        explicit(name)
            .or_else(|| default(name, &|_| f64::NAN))
            .unwrap_or(f64::NAN)
    };
    names
        .iter()
        .map(|name| {
            let value = explicit(name)
                .or_else(|| default(name, &lookup))
                .ok_or(*name)?;
            Ok((*name, value))
        })
        .collect()
}

#[cfg(test)]
mod tests;
