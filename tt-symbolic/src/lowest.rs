//! The lowest point, checked: the second-order conditions on a contact
//! vector, and the domain of validity they imply.
//!
//! The engine's first-order check (the contact point glides horizontally) is
//! satisfied by the highest point as well. For a body of revolution tilted by
//! theta in (0, pi), with `H = -a . ez` the height of the centre of mass:
//!
//! * the contact point lies on the side the axis leans to: `a . e1 >= 0`
//!   (`-ez = sin(theta) e1 - cos(theta) e3` leans towards +e1);
//! * it is a minimum of height along the profile, not a maximum: the radius of
//!   curvature `H + d^2H/dtheta^2` is non-negative;
//! * the centre of mass is above the plane: `H > 0`.
//!
//! Where a condition fails at every sampled theta and parameter value (see
//! [`crate::sample`]) the description is refused and the message says which
//! way is down; a condition of the parameters alone becomes a rule checked
//! when the body is built; one that depends on theta becomes a run-time
//! condition of the domain ([`Condition`]). A contact point off the axis at
//! theta = 0 or pi (a disk's rim) makes the body land flat there: the domain
//! is then sin(theta) > 0 (with a margin of 1e-6).

use crate::aux;
use crate::error::Error;
use crate::expr::{CmpOp, Expr, ExprKind};
use crate::model::{Condition, Model, Rule};
use crate::poly::{Poly, abbreviate, ratio};
use crate::sample;
use crate::value::Scope;
use crate::var::Var;
use crate::vector::Vec3;

/// How close to 0 or pi a body that lands flat may come (sin(theta) > this).
pub const FLAT_MARGIN: (i64, i64) = (1, 1_000_000);

/// The support height `H = -a . ez` and the radius of curvature `H + H''`.
pub fn support_and_curvature(model: &Model) -> (Poly, Poly) {
    let h = aux::simplify(&-&model.contact.dot(&Vec3::ez()), &model.aux);
    let d2 = aux::d_dtheta(&aux::d_dtheta(&h, &model.aux), &model.aux);
    let kappa = aux::simplify(&(&h + &d2), &model.aux);
    (h, kappa)
}

fn depends_on_state(p: &Poly) -> bool {
    p.vars().iter().any(|v| !v.is_parameter())
}

/// Checks the lowest point of `model` and fills in its domain: the derived
/// conditions, then the description's `domain = (...)` entries.
pub fn analyse(model: &mut Model, scope: &Scope<'_>, declared: &[Expr]) -> Result<(), Vec<Error>> {
    let at = model.contact_loc;
    let (h, kappa) = support_and_curvature(model);
    let a1 = aux::simplify(model.contact.component(0), &model.aux);
    let points = sample::points(&model.params, &model.rules);
    let list = model.aux.clone();
    let mut errors = Vec::new();
    if !kappa.is_zero() && sample::below_everywhere(&kappa, &list, &points) {
        errors.push(Error::at(
            at,
            format!(
                "this contact point is the highest point of the body, not the lowest: the radius of curvature \
                 H + H'' = {} (H = -a . ez, the height of the centre of mass) is negative at every sampled theta; \
                 down is along ez = -sin(theta) e1 + cos(theta) e3 reversed, so a sphere of radius R about the \
                 centre of mass touches at a = -R*ez",
                abbreviate(&kappa)
            ),
        ));
    } else if !aux::is_zero(&a1, &list) && sample::below_everywhere(&a1, &list, &points) {
        errors.push(Error::at(
            at,
            format!(
                "this contact point lies on the upper side of the tilted body: a . e1 = {} is negative, but the \
                 lowest point of a body tilted by theta lies towards +e1 (down, -ez = sin(theta) e1 - cos(theta) e3, \
                 leans that way); reverse the sign of the e1 term (a disk of radius R touches at a = R*e1)",
                abbreviate(&a1)
            ),
        ));
    } else if sample::below_everywhere(&h, &list, &points) {
        errors.push(Error::at(
            at,
            format!(
                "with this contact vector the centre of mass is below the plane: its height -a . ez = {} is negative \
                 at every sampled theta; a points from the centre of mass down to the contact point",
                abbreviate(&h)
            ),
        ));
    }
    if !errors.is_empty() {
        return Err(errors);
    }
    let subject = crate::model::subject_of;
    let rule = |value: &Poly, op: CmpOp, text: String, model: &mut Model| {
        if value.as_constant().is_none() && !model.rules.iter().any(|r| r.text == text) {
            model.rules.push(Rule {
                lhs: value.clone(),
                op,
                rhs: Poly::zero(),
                subject: subject(value),
                text,
            });
        }
    };
    let body = model.shape.clone().unwrap_or_else(|| "body".into());
    if depends_on_state(&h) {
        model.domain.push(Condition {
            value: h.clone(),
            strict: true,
            text: format!("-a . ez = {} > 0", abbreviate(&h)),
            failure: "the centre of mass comes down to the plane".into(),
        });
    } else {
        rule(
            &h,
            CmpOp::Gt,
            format!("{h} > 0 (the height of the centre of mass above the plane)"),
            model,
        );
    }
    if depends_on_state(&kappa) {
        model.domain.push(Condition {
            value: kappa.clone(),
            strict: false,
            text: format!("H + H'' = {} >= 0", abbreviate(&kappa)),
            failure: "the contact point stops being the lowest point (the profile's radius of curvature turns negative)"
                .into(),
        });
    } else if !kappa.is_zero() {
        rule(
            &kappa,
            CmpOp::Ge,
            format!("{kappa} >= 0 (the radius of curvature at the contact point)"),
            model,
        );
    }
    // off the axis at theta = 0 or pi: the body lands flat there
    let off_axis = |cos: f64| {
        !points.is_empty()
            && points.iter().any(|pt| {
                let x = aux::eval(&a1, &list, &|v| match v {
                    Var::Sin => 0.0,
                    Var::Cos => cos,
                    other => pt.value(other),
                });
                !x.is_finite() || x.abs() > 1e-9
            })
    };
    if off_axis(1.0) || off_axis(-1.0) {
        let margin = Poly::constant(ratio(FLAT_MARGIN.0, FLAT_MARGIN.1));
        model.domain.push(Condition {
            value: &Poly::var(Var::Sin) - &margin,
            strict: true,
            text: "sin(theta) > 1e-6 (at theta = 0 or pi its lowest point is no longer a single point)".into(),
            failure: format!("the {body} lands flat"),
        });
    }
    for e in declared {
        let ExprKind::Compare(op, lhs, rhs) = &e.kind else {
            errors.push(Error::at(
                e.loc,
                "a domain condition compares two expressions of theta, e.g. domain = (cos(theta) > 0)",
            ));
            continue;
        };
        let sides = (
            scope.scalar(lhs, "a side of the condition"),
            scope.scalar(rhs, "a side of the condition"),
        );
        let (l, r) = match sides {
            (Ok(l), Ok(r)) => (l, r),
            (l, r) => {
                errors.extend(l.err());
                errors.extend(r.err());
                continue;
            }
        };
        if l.vars()
            .iter()
            .chain(r.vars().iter())
            .any(|v| !(v.is_parameter() || matches!(v, Var::Sin | Var::Cos | Var::Theta)))
        {
            errors.push(Error::at(
                e.loc,
                "a domain condition may use theta, sin(theta), cos(theta) and the parameters",
            ));
            continue;
        }
        let (value, strict) = match op {
            CmpOp::Lt => (&r - &l, true),
            CmpOp::Le => (&r - &l, false),
            CmpOp::Gt => (&l - &r, true),
            CmpOp::Ge => (&l - &r, false),
        };
        model.domain.push(Condition {
            value,
            strict,
            text: e.to_string(),
            failure: format!("the {body} leaves the domain of its description ({e})"),
        });
    }
    if errors.is_empty() {
        Ok(())
    } else {
        Err(errors)
    }
}
