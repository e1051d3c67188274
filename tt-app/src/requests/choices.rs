//! The named choices of the requests' options: the integration method, the
//! form of the equations and the format of the equations' text, each with
//! the names the command line and the Python package take.

/// The integration method of a run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum MethodName {
    /// DOP853: explicit Runge-Kutta of order 8 with dense output (non-stiff).
    #[default]
    Dop853,
    /// Radau5: implicit Runge-Kutta of order 5 (stiff cases, large mu).
    Radau5,
}

/// Which form of the equations to integrate or print.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FormName {
    /// The vector form (L, e3, r'): no coordinate singularity; the default for
    /// bodies that have it.
    Vector,
    /// The Euler-angle form: singular at theta = 0 and pi; the only form of
    /// planar bodies (the eccentric cylinder).
    Euler,
}

/// The format of the equations' text.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum EquationFormat {
    /// One `name = expression` a line, in the description language.
    #[default]
    Text,
    /// LaTeX with the paper's symbols.
    Latex,
}

/// Names for the variants of a choice, and the variant of a name.
macro_rules! named {
    ($type:ident, $what:literal, $($variant:ident = $name:literal),+) => {
        impl $type {
            /// Every choice, in the order messages list them.
            pub const ALL: &'static [$type] = &[$($type::$variant),+];

            /// The name the command line and the Python package take.
            pub fn name(self) -> &'static str {
                match self {
                    $($type::$variant => $name),+
                }
            }

            /// Every name, in order.
            pub fn names() -> Vec<&'static str> {
                Self::ALL.iter().map(|c| c.name()).collect()
            }

            /// The choice called `name`, or the message naming the choices.
            pub fn from_name(name: &str) -> Result<Self, String> {
                Self::ALL
                    .iter()
                    .copied()
                    .find(|c| c.name() == name)
                    .ok_or_else(|| {
                        format!(
                            concat!("unknown ", $what, " {:?}; expected one of {}"),
                            name,
                            Self::names().join(", ")
                        )
                    })
            }
        }
    };
}

named!(MethodName, "method", Dop853 = "dop853", Radau5 = "radau5");
named!(FormName, "form", Vector = "vector", Euler = "euler");
named!(EquationFormat, "format", Text = "text", Latex = "latex");

impl From<MethodName> for tt_model::simulate::Method {
    fn from(method: MethodName) -> Self {
        match method {
            MethodName::Dop853 => tt_model::simulate::Method::Dop853,
            MethodName::Radau5 => tt_model::simulate::Method::Radau5,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip() {
        for method in MethodName::ALL {
            assert_eq!(MethodName::from_name(method.name()), Ok(*method));
        }
        assert_eq!(FormName::names(), ["vector", "euler"]);
        assert_eq!(
            MethodName::from_name("rk4").unwrap_err(),
            "unknown method \"rk4\"; expected one of dop853, radau5"
        );
        assert_eq!(
            EquationFormat::from_name("latex"),
            Ok(EquationFormat::Latex)
        );
    }
}
