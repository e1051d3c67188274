//! The bodies the command knows, by name: the only place that names the
//! concrete body types of `tt_model`.

use clap::ValueEnum;
use tt_model::{
    EccentricCylinder, EulerDisk, EulerDiskGliding, GlidingHst, RollingTippeTop, SpinningEgg,
    TippeTop,
};

use crate::eval::{self, BodySet, Request};

/// A body that `tt` can work with, as named on the command line (`--body`)
/// and in input lines (`"body"`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, ValueEnum)]
pub enum BodyName {
    /// The tippe top: a sphere with an eccentric centre of mass (tt_model::TippeTop;
    /// params m, g, R, alpha, I1, I3, mu).
    #[value(name = "tippe-top")]
    TippeTop,
    /// The gliding heavy symmetric top, described while its centre of mass is
    /// above its tip (tt_model::GlidingHst; params m, g, l, I1, I3, mu).
    #[value(name = "gliding-hst")]
    GlidingHst,
    /// The eccentric cylinder, a planar body (tt_model::EccentricCylinder;
    /// params m, g, R, alpha, I, mu).
    #[value(name = "eccentric-cylinder")]
    EccentricCylinder,
    /// The tippe top rolling without gliding (tt_model::RollingTippeTop;
    /// params m, g, R, alpha, I1, I3).
    #[value(name = "rolling-tippe-top")]
    RollingTippeTop,
    /// The spinning egg, a prolate spheroid gliding with viscous friction
    /// (tt_model::SpinningEgg; params m, g, a, b, h, I1, I3, mu).
    #[value(name = "spinning-egg")]
    SpinningEgg,
    /// Euler's disk, a thin disk rolling on its rim (tt_model::EulerDisk; params m, g, R, I1, I3).
    #[value(name = "euler-disk")]
    EulerDisk,
    /// A thin disk gliding on its rim with viscous friction (tt_model::EulerDiskGliding;
    /// params m, g, R, I1, I3, mu).
    #[value(name = "euler-disk-gliding")]
    EulerDiskGliding,
}

impl BodyName {
    /// Every body, in the order help and error messages list them.
    pub const ALL: [BodyName; 7] = [
        BodyName::TippeTop,
        BodyName::GlidingHst,
        BodyName::EccentricCylinder,
        BodyName::RollingTippeTop,
        BodyName::SpinningEgg,
        BodyName::EulerDisk,
        BodyName::EulerDiskGliding,
    ];

    /// The body's name on the command line and in input lines.
    pub fn name(self) -> &'static str {
        match self {
            BodyName::TippeTop => "tippe-top",
            BodyName::GlidingHst => "gliding-hst",
            BodyName::EccentricCylinder => "eccentric-cylinder",
            BodyName::RollingTippeTop => "rolling-tippe-top",
            BodyName::SpinningEgg => "spinning-egg",
            BodyName::EulerDisk => "euler-disk",
            BodyName::EulerDiskGliding => "euler-disk-gliding",
        }
    }
}

impl BodyName {
    /// The body's parameter names (its `ContactBody::PARAMETERS`).
    pub fn parameter_names(self) -> &'static [&'static str] {
        self.names().0
    }

    /// The names of the body's Euler-form state (its `ContactBody::STATE`).
    pub fn state_names(self) -> &'static [&'static str] {
        self.names().1
    }

    /// The parameter, state and output names.
    #[allow(clippy::type_complexity)]
    fn names(
        self,
    ) -> (
        &'static [&'static str],
        &'static [&'static str],
        &'static [&'static str],
    ) {
        use tt_model::ContactBody;
        fn of<B: ContactBody>() -> (
            &'static [&'static str],
            &'static [&'static str],
            &'static [&'static str],
        ) {
            (B::PARAMETERS, B::STATE, B::OUTPUTS)
        }
        match self {
            BodyName::TippeTop => of::<TippeTop>(),
            BodyName::GlidingHst => of::<GlidingHst>(),
            BodyName::EccentricCylinder => of::<EccentricCylinder>(),
            BodyName::RollingTippeTop => of::<RollingTippeTop>(),
            BodyName::SpinningEgg => of::<SpinningEgg>(),
            BodyName::EulerDisk => of::<EulerDisk>(),
            BodyName::EulerDiskGliding => of::<EulerDiskGliding>(),
        }
    }

    /// The default parameters of the body (those of `tt simulate`), in the
    /// order of its `ContactBody::PARAMETERS`.
    pub fn default_parameters(self) -> Vec<(&'static str, f64)> {
        use crate::simulate::defaults::{default_parameter, values};
        let names = self.parameter_names();
        values(names, &[], "param", self.name(), &|name, given| {
            default_parameter(self, name, given)
        })
        .unwrap_or_default()
    }
}

impl BodyName {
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
        match self {
            BodyName::TippeTop => table_of::<TippeTop>(self, params, states),
            BodyName::GlidingHst => table_of::<GlidingHst>(self, params, states),
            BodyName::EccentricCylinder => table_of::<EccentricCylinder>(self, params, states),
            BodyName::RollingTippeTop => table_of::<RollingTippeTop>(self, params, states),
            BodyName::SpinningEgg => table_of::<SpinningEgg>(self, params, states),
            BodyName::EulerDisk => table_of::<EulerDisk>(self, params, states),
            BodyName::EulerDiskGliding => table_of::<EulerDiskGliding>(self, params, states),
        }
    }

    /// The body's outputs' names ([`ContactBody::OUTPUTS`]).
    ///
    /// [`ContactBody::OUTPUTS`]: tt_model::ContactBody::OUTPUTS
    pub fn output_names(self) -> &'static [&'static str] {
        self.names().2
    }
}

/// [`BodyName::outputs_table`] for the body type `B`.
fn table_of<B: tt_model::ContactBody + Sync>(
    name: BodyName,
    params: &[(String, f64)],
    states: &[f64],
) -> Result<Vec<f64>, String> {
    use crate::simulate::defaults::{default_parameter, values};
    let parameters = values(B::PARAMETERS, params, "param", name.name(), &|n, given| {
        default_parameter(name, n, given)
    })
    .map_err(|e| e.to_string())?;
    let numbers: Vec<f64> = parameters.iter().map(|(_, v)| *v).collect();
    let body = B::from_parameters(&numbers).map_err(|e| format!("bad parameters: {e}"))?;
    eval::table(&body, states)
}

impl BodySet for BodyName {
    fn names() -> &'static [&'static str] {
        &[
            "tippe-top",
            "gliding-hst",
            "eccentric-cylinder",
            "rolling-tippe-top",
            "spinning-egg",
            "euler-disk",
            "euler-disk-gliding",
        ]
    }

    fn from_name(name: &str) -> Option<Self> {
        BodyName::ALL.into_iter().find(|body| body.name() == name)
    }

    fn answer(self, request: &Request) -> Result<String, String> {
        match self {
            BodyName::TippeTop => eval::answer::<TippeTop>(request),
            BodyName::GlidingHst => eval::answer::<GlidingHst>(request),
            BodyName::EccentricCylinder => eval::answer::<EccentricCylinder>(request),
            BodyName::RollingTippeTop => eval::answer::<RollingTippeTop>(request),
            BodyName::SpinningEgg => eval::answer::<SpinningEgg>(request),
            BodyName::EulerDisk => eval::answer::<EulerDisk>(request),
            BodyName::EulerDiskGliding => eval::answer::<EulerDiskGliding>(request),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_agree_with_clap() {
        let names: Vec<&str> = BodyName::ALL.iter().map(|b| b.name()).collect();
        assert_eq!(names, <BodyName as BodySet>::names());
        let variants: Vec<BodyName> = BodyName::value_variants().to_vec();
        assert_eq!(variants, BodyName::ALL);
        for body in BodyName::ALL {
            let value = body.to_possible_value().expect("not hidden");
            assert_eq!(value.get_name(), body.name());
            assert_eq!(BodyName::from_name(body.name()), Some(body));
        }
        assert_eq!(BodyName::from_name("tippe_top"), None);
    }
}
