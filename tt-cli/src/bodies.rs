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

    /// The parameter and state names.
    fn names(self) -> (&'static [&'static str], &'static [&'static str]) {
        use tt_model::ContactBody;
        match self {
            BodyName::TippeTop => (TippeTop::PARAMETERS, TippeTop::STATE),
            BodyName::GlidingHst => (GlidingHst::PARAMETERS, GlidingHst::STATE),
            BodyName::EccentricCylinder => {
                (EccentricCylinder::PARAMETERS, EccentricCylinder::STATE)
            }
            BodyName::RollingTippeTop => (RollingTippeTop::PARAMETERS, RollingTippeTop::STATE),
            BodyName::SpinningEgg => (SpinningEgg::PARAMETERS, SpinningEgg::STATE),
            BodyName::EulerDisk => (EulerDisk::PARAMETERS, EulerDisk::STATE),
            BodyName::EulerDiskGliding => (EulerDiskGliding::PARAMETERS, EulerDiskGliding::STATE),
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
