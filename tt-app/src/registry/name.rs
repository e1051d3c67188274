//! The bodies the application knows, by name: [`BodyName`], the value of
//! the command's `--body` and of Python's `body=` (the command's clap value
//! enum, in tt-cli, takes its names and help from the [`registry`]), with thin
//! forwards to the registry, which holds what is known of each body and
//! the one dispatch to its concrete type of `tt_model`.

use std::str::FromStr;

use tt_model::ContactBody;

use crate::defaults::values;
use crate::eval::{self, BodySet, Request};
use crate::registry::{self, BodyEntry, BodyVisitor};

/// A body that `tt` can work with, as named on the command line (`--body`)
/// and in input lines (`"body"`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum BodyName {
    /// The tippe top: a sphere with an eccentric centre of mass (tt_model::TippeTop;
    /// params m, g, R, alpha, I1, I3, mu).
    TippeTop,
    /// The gliding heavy symmetric top, described while its centre of mass is
    /// above its tip (tt_model::GlidingHst; params m, g, l, I1, I3, mu).
    GlidingHst,
    /// The eccentric cylinder, a planar body (tt_model::EccentricCylinder;
    /// params m, g, R, alpha, I, mu).
    EccentricCylinder,
    /// The tippe top rolling without gliding (tt_model::RollingTippeTop;
    /// params m, g, R, alpha, I1, I3).
    RollingTippeTop,
    /// The spinning egg, a prolate spheroid gliding with viscous friction
    /// (tt_model::SpinningEgg; params m, g, a, b, h, I1, I3, mu).
    SpinningEgg,
    /// Euler's disk, a thin disk rolling on its rim (tt_model::EulerDisk; params m, g, R, I1, I3).
    EulerDisk,
    /// A thin disk gliding on its rim with viscous friction (tt_model::EulerDiskGliding;
    /// params m, g, R, I1, I3, mu).
    EulerDiskGliding,
}

impl BodyName {
    /// Every body, in the order help and error messages list them.
    pub const ALL: [BodyName; 7] = registry::ALL;

    /// The body's name on the command line and in input lines.
    pub fn name(self) -> &'static str {
        registry::entry(self).name
    }

    /// The body's entry in the registry: its summary, parameters with units
    /// and defaults, initial state and forms.
    pub fn entry(self) -> &'static BodyEntry {
        registry::entry(self)
    }

    /// The body's parameter names (its `ContactBody::PARAMETERS`).
    pub fn parameter_names(self) -> &'static [&'static str] {
        registry::names_of(self).parameters
    }

    /// The names of the body's Euler-form state (its `ContactBody::STATE`).
    pub fn state_names(self) -> &'static [&'static str] {
        registry::names_of(self).state
    }

    /// The default parameters of the body (those of `tt simulate`), in the
    /// order of its `ContactBody::PARAMETERS`.
    pub fn default_parameters(self) -> Vec<(&'static str, f64)> {
        registry::entry(self).default_parameters()
    }

    /// The body's outputs ([`ContactBody::OUTPUTS`]) at every row of `states`
    /// (row-major, [`ContactBody::STATE`] in order), the body made from
    /// `params` and the defaults of `tt simulate` for the others (see
    /// [`crate::eval::table`]). An error is the message of the CLI.
    ///
    /// [`ContactBody::OUTPUTS`]: tt_model::ContactBody::OUTPUTS
    /// [`ContactBody::STATE`]: tt_model::ContactBody::STATE
    pub fn outputs_table(
        self,
        params: &[(String, f64)],
        states: &[f64],
    ) -> Result<Vec<f64>, String> {
        registry::visit(self, Table { params, states })
    }

    /// The body's outputs' names ([`ContactBody::OUTPUTS`]).
    ///
    /// [`ContactBody::OUTPUTS`]: tt_model::ContactBody::OUTPUTS
    pub fn output_names(self) -> &'static [&'static str] {
        registry::names_of(self).outputs
    }
}

impl FromStr for BodyName {
    type Err = String;

    /// The body called `name` (as `--body` takes it).
    fn from_str(name: &str) -> Result<Self, String> {
        registry::find(name).ok_or_else(|| {
            format!(
                "unknown body {name:?}; expected one of {}",
                registry::names().join(", ")
            )
        })
    }
}

/// [`BodyName::outputs_table`] for the body's type.
struct Table<'a> {
    params: &'a [(String, f64)],
    states: &'a [f64],
}

impl BodyVisitor for Table<'_> {
    type Output = Result<Vec<f64>, String>;
    fn visit<B: ContactBody + Sync>(self, entry: &'static BodyEntry) -> Self::Output {
        let parameters = values(
            B::PARAMETERS,
            self.params,
            "param",
            entry.name,
            &|n, given| entry.default_parameter(n, given),
        )
        .map_err(|e| e.to_string())?;
        let numbers: Vec<f64> = parameters.iter().map(|(_, v)| *v).collect();
        let body = B::from_parameters(&numbers).map_err(|e| format!("bad parameters: {e}"))?;
        eval::table(&body, self.states)
    }
}

/// `tt eval`'s answer for the body's type.
struct Answer<'a>(&'a Request);

impl BodyVisitor for Answer<'_> {
    type Output = Result<String, String>;
    fn visit<B: ContactBody>(self, _: &'static BodyEntry) -> Self::Output {
        eval::answer::<B>(self.0)
    }
}

impl BodySet for BodyName {
    fn names() -> &'static [&'static str] {
        registry::names()
    }

    fn from_name(name: &str) -> Option<Self> {
        registry::find(name)
    }

    fn answer(self, request: &Request) -> Result<String, String> {
        registry::visit(self, Answer(request))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_agree_with_the_registry() {
        let names: Vec<&str> = BodyName::ALL.iter().map(|b| b.name()).collect();
        assert_eq!(names, <BodyName as BodySet>::names());
        for body in BodyName::ALL {
            assert_eq!(BodyName::from_name(body.name()), Some(body));
            assert_eq!(<BodyName as FromStr>::from_str(body.name()), Ok(body));
        }
        assert_eq!(BodyName::from_name("tippe_top"), None);
        assert!(
            <BodyName as FromStr>::from_str("nope")
                .unwrap_err()
                .starts_with("unknown body \"nope\"; expected one of tippe-top, ")
        );
    }
}
