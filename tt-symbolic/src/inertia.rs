//! Reading the inertia entry: `axisymmetric(I1, I3)`, `planar(I)`, or the
//! refused `diagonal(I1, I2, I3)` with I1 != I2.

use crate::error::{Error, did_you_mean};
use crate::expr::{Expr, ExprKind};
use crate::model::{Inertia, Motion};
use crate::poly::Poly;
use crate::value::Scope;

/// Interprets the inertia expression.
pub fn interpret(scope: &Scope<'_>, e: &Expr, motion: Motion) -> Result<Inertia, Error> {
    let ExprKind::Call(name, args) = &e.kind else {
        return Err(Error::at(
            e.loc,
            "the inertia must be written axisymmetric(I1, I3) (or planar(I) for planar motion)",
        ));
    };
    let arity = |n: usize, form: &str| {
        if args.len() == n {
            Ok(())
        } else {
            Err(Error::at(
                e.loc,
                format!(
                    "`{name}` takes {n} argument(s), got {}: write {form}",
                    args.len()
                ),
            ))
        }
    };
    let moment = |a: &Expr, what: &str| -> Result<Poly, Error> {
        let p = scope.scalar(a, what)?;
        if p.contains(&crate::var::Var::Sin)
            || p.contains(&crate::var::Var::Cos)
            || p.contains(&crate::var::Var::Theta)
        {
            return Err(Error::at(
                a.loc,
                format!(
                    "{what} about the centre of mass is a constant of the body: it may not depend on theta"
                ),
            ));
        }
        if let Some(c) = p.as_constant()
            && c <= num_traits::Zero::zero()
        {
            return Err(Error::at(a.loc, format!("{what} must be positive")));
        }
        Ok(p)
    };
    match name.as_str() {
        "axisymmetric" => {
            arity(2, "axisymmetric(I1, I3)")?;
            Ok(Inertia {
                i1: moment(&args[0], "the moment of inertia I1")?,
                i3: moment(&args[1], "the moment of inertia I3")?,
            })
        }
        "planar" => {
            arity(1, "planar(I)")?;
            if motion != Motion::Planar {
                return Err(Error::at(
                    e.loc,
                    "planar(I) gives only the moment about e2, which is all that planar motion needs; \
                     a body moving in space needs axisymmetric(I1, I3) (or add motion = planar)",
                ));
            }
            let i = moment(&args[0], "the moment of inertia I")?;
            // In planar motion omega = theta_dot e2: only I1 (= I2) enters.
            Ok(Inertia {
                i1: i.clone(),
                i3: i,
            })
        }
        "diagonal" => {
            arity(3, "diagonal(I1, I2, I3)")?;
            let i1 = moment(&args[0], "the moment of inertia I1")?;
            let i2 = moment(&args[1], "the moment of inertia I2")?;
            let i3 = moment(&args[2], "the moment of inertia I3")?;
            if i1 != i2 {
                return Err(Error::at(
                    args[1].loc,
                    "the inertia is not axisymmetric: the derivation needs I1 = I2 (a body symmetric about e3); write axisymmetric(I1, I3)",
                ));
            }
            Ok(Inertia { i1, i3 })
        }
        _ => {
            let hint = did_you_mean(name, ["axisymmetric", "planar", "diagonal"])
                .map(|s| format!("; did you mean `{s}`?"))
                .unwrap_or_default();
            Err(Error::at(
                e.loc,
                format!("unknown inertia `{name}`: write axisymmetric(I1, I3){hint}"),
            ))
        }
    }
}
