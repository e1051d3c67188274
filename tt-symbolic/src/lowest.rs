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
use crate::poly::{Monomial, Poly, int, ratio};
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

/// `a . e1` times sin(theta): non-negative where the contact point lies on
/// the side the axis leans to, whichever way the frame turns.
fn a1_side(a1: &Poly) -> Poly {
    a1 * &Poly::var(Var::Sin)
}

/// The divisors (auxiliaries `1/q`, `q` depending on theta) of `list`, each
/// with the sign `q` has where the description holds: the sign it has at most
/// of the sampled points where every one of `conditions` holds (a flag: strict).
fn divisors(
    list: &[aux::Aux],
    points: &[sample::Point],
    conditions: &[(&Poly, bool)],
) -> Vec<(usize, i64)> {
    let mut out = Vec::new();
    for (k, def) in list.iter().enumerate() {
        if def.kind != aux::AuxKind::Inverse || !depends_on_state(&def.base) {
            continue;
        }
        let (mut above, mut below) = (0usize, 0usize);
        for pt in points {
            let env = |v: &Var| pt.value(v);
            let holds = conditions.iter().all(|(c, strict)| {
                let x = aux::eval(c, list, &env);
                x.is_finite() && (x > 0.0 || (!strict && x >= -1e-12))
            });
            if !holds {
                continue;
            }
            let q = aux::eval(&def.base, list, &env);
            if q > 0.0 {
                above += 1;
            } else if q < 0.0 {
                below += 1;
            }
        }
        out.push((k, if below > above { -1 } else { 1 }));
    }
    out
}

/// `value` with the divisors cleared: multiplied by `(sign q)^K`, K the order
/// of its pole at `q = 0` (its degree in `1/q`, less the factors of a
/// one-term `q` that divide out), a factor positive where the divisor
/// condition holds, so that its sign there is unchanged and it has no pole
/// where `q` vanishes.
fn clear_divisors(value: &Poly, divisors: &[(usize, i64)], list: &[aux::Aux]) -> Poly {
    let mut p = value.clone();
    for (k, sign) in divisors.iter().rev() {
        let v = Var::Aux(*k as u16);
        let big = p.degree_in(&v);
        if big == 0 {
            continue;
        }
        let base = &list[*k].base;
        let mut out = Poly::zero();
        for (j, coeff) in p.collect_in(&v) {
            out += &(&coeff * &base.pow(big - j));
        }
        // the degree in 1/q may exceed the order of the pole (1/q^2 * q is
        // 1/q): a one-term divisor without sin(theta) is divided out again
        // where it divides exactly, so that the value is finite and not zero
        // at the pole, and does not reach 0 at the same time as q
        let mut order = big;
        if let Some((m, c)) = base.as_term()
            && !m.factors().iter().any(|(v, _)| *v == Var::Sin)
        {
            while order > 0 {
                let (quotient, rest) = out.divide_by_term(m, c);
                if !rest.is_zero() || quotient.is_zero() {
                    break;
                }
                out = quotient;
                order -= 1;
            }
        }
        p = if *sign < 0 && order % 2 == 1 {
            -&out
        } else {
            out
        };
    }
    aux::simplify(&p, list)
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
                aux::shown(&kappa, &list)
            ),
        ));
    } else if !aux::is_zero(&a1, &list) && sample::below_everywhere(&a1, &list, &points) {
        errors.push(Error::at(
            at,
            format!(
                "this contact point lies on the upper side of the tilted body: a . e1 = {} is negative, but the \
                 lowest point of a body tilted by theta lies towards +e1 (down, -ez = sin(theta) e1 - cos(theta) e3, \
                 leans that way); reverse the sign of the e1 term (a disk of radius R touches at a = R*e1)",
                aux::shown(&a1, &list)
            ),
        ));
    } else if sample::below_everywhere(&h, &list, &points) {
        errors.push(Error::at(
            at,
            format!(
                "with this contact vector the centre of mass is below the plane: its height -a . ez = {} is negative \
                 at every sampled theta; a points from the centre of mass down to the contact point",
                aux::shown(&h, &list)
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
    // a divisor of the description that depends on theta: where it vanishes
    // the contact point runs off to infinity (the profile ends). It comes
    // first, and is cleared from the conditions below, so that their values
    // do not change sign through its pole and blame the wrong cause.
    let divisors = divisors(
        &list,
        &points,
        &[(&h, true), (&kappa, false), (&a1_side(&a1), false)],
    );
    for (k, sign) in &divisors {
        let def = &list[*k];
        let written = def
            .meaning
            .strip_prefix("1/(")
            .and_then(|m| m.strip_suffix(')'))
            .unwrap_or(&def.meaning)
            .to_string();
        let value = if *sign < 0 {
            -&def.base
        } else {
            def.base.clone()
        };
        model.domain.push(Condition {
            value: clear_divisors(&value, &divisors, &list),
            strict: true,
            text: format!("{written} {} 0", if *sign < 0 { "<" } else { ">" }),
            failure: format!(
                "the body's profile ends: its contact point runs off to infinity where the divisor {written} \
                 of the description vanishes"
            ),
        });
    }
    let shown = |p: &Poly| aux::shown(p, &list);
    if depends_on_state(&h) {
        model.domain.push(Condition {
            value: clear_divisors(&h, &divisors, &list),
            strict: true,
            text: format!("-a . ez = {} > 0", shown(&h)),
            failure: "the centre of mass comes down to the plane".into(),
        });
    } else {
        rule(
            &h,
            CmpOp::Gt,
            format!(
                "{} > 0 (the height of the centre of mass above the plane)",
                shown(&h)
            ),
            model,
        );
    }
    if depends_on_state(&kappa) {
        model.domain.push(Condition {
            value: clear_divisors(&kappa, &divisors, &list),
            strict: false,
            text: format!("H + H'' = {} >= 0", shown(&kappa)),
            failure: "the contact point stops being the lowest point (the profile's radius of curvature turns negative)"
                .into(),
        });
    } else if !kappa.is_zero() {
        rule(
            &kappa,
            CmpOp::Ge,
            format!(
                "{} >= 0 (the radius of curvature at the contact point)",
                shown(&kappa)
            ),
            model,
        );
    }
    // the contact point on the side the axis leans to: a . e1 >= 0 for
    // sin(theta) > 0 (the value carries the factor sin(theta), so that the
    // condition keeps its meaning where the frame turns over)
    // a . e1 = sin(theta) q with q free of the state (a sphere's, the tippe
    // top's R sin(theta)): sin(theta) a . e1 = sin^2(theta) q >= 0 at every
    // theta exactly where q >= 0, a rule of the parameters, not a condition
    // to watch along every run
    let (over_sin, rest) = a1.divide_by_term(&Monomial::var(Var::Sin), &int(1));
    if rest.is_zero() && !over_sin.is_zero() && !depends_on_state(&over_sin) {
        rule(
            &over_sin,
            CmpOp::Ge,
            format!(
                "{} >= 0 (the contact point on the side the axis leans to)",
                shown(&over_sin)
            ),
            model,
        );
    } else if depends_on_state(&a1) && !aux::is_zero(&a1, &list) {
        model.domain.push(Condition {
            value: clear_divisors(&a1_side(&a1), &divisors, &list),
            strict: false,
            text: format!("a . e1 = {} >= 0", shown(&a1)),
            failure: "the contact point crosses the axis to the upper side of the body, where it is no longer \
                      the lowest point"
                .into(),
        });
    } else if !a1.is_zero() && !aux::is_zero(&a1, &list) {
        rule(
            &a1,
            CmpOp::Ge,
            format!(
                "{} >= 0 (the contact point on the side the axis leans to)",
                shown(&a1)
            ),
            model,
        );
    }
    let body = model.shape.clone().unwrap_or_else(|| "body".into());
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Description;

    fn model(params: &str, body: &str) -> Model {
        let text = format!(
            "name = B; params = m, g, {params}, I1, I3, mu; {body}; \
             inertia = axisymmetric(I1, I3); friction = viscous(mu)"
        );
        Description::parse(&text).unwrap().check().unwrap()
    }

    /// The value of `c` at `theta` with the parameters `values`.
    fn value(model: &Model, c: &Condition, theta: f64, values: &[(&str, f64)]) -> f64 {
        aux::eval(&c.value, &model.aux, &|v| match v {
            Var::Sin => theta.sin(),
            Var::Cos => theta.cos(),
            Var::Theta => theta,
            Var::Param(p) => values
                .iter()
                .find(|(n, _)| **n == **p)
                .map_or(1.0, |(_, x)| *x),
            Var::Reciprocal(p) => {
                1.0 / values
                    .iter()
                    .find(|(n, _)| **n == **p)
                    .map_or(1.0, |(_, x)| *x)
            }
            _ => f64::NAN,
        })
    }

    fn side(model: &Model) -> &Condition {
        model
            .domain
            .iter()
            .find(|c| c.text.starts_with("a . e1 = "))
            .expect("a . e1 >= 0 is a condition of the domain")
    }

    #[test]
    fn a_contact_point_across_the_axis_is_outside_the_domain() {
        let ring = model("R, r", "contact = -R*e1 - r*ez");
        let at = [("R", 0.04), ("r", 0.05)];
        // a . e1 = r sin(theta) - R: negative at 0.1, positive near pi/2
        assert!(value(&ring, side(&ring), 0.1, &at) < 0.0);
        assert!(value(&ring, side(&ring), 1.4, &at) > 0.0);
        // the ring the right way round: a . e1 = R + r sin(theta) > 0, a
        // condition of the state that holds at every theta in (0, pi)
        let ring = model("R, r", "contact = R*e1 - r*ez");
        let at = [("R", 0.04), ("r", 0.01)];
        for theta in [1e-9, 0.1, 1.6, 3.0, 3.1] {
            assert!(
                value(&ring, side(&ring), theta, &at) > 0.0,
                "theta = {theta}"
            );
        }
        // the tippe top's a . e1 = R sin(theta): sin(theta) a . e1 >= 0 at
        // every theta where R >= 0, a rule of the parameters and nothing to
        // watch along a run
        let top = model("R, alpha", "contact = R*(alpha*e3 - ez)");
        assert!(
            !top.domain.iter().any(|c| c.text.starts_with("a . e1")),
            "{:?}",
            top.domain.iter().map(|c| &c.text).collect::<Vec<_>>()
        );
        assert!(
            top.rules
                .iter()
                .any(|r| r.text.starts_with("R >= 0 (the contact point")),
            "{:?}",
            top.rules.iter().map(|r| &r.text).collect::<Vec<_>>()
        );
    }

    #[test]
    fn a_divisor_of_theta_comes_first_and_leaves_no_pole_in_the_others() {
        let para = model(
            "f, h",
            "shape = support(f*sin(theta)^2/cos(theta)); centre_of_mass = h*e3",
        );
        assert_eq!(para.domain[0].text, "cos(theta) > 0");
        assert!(para.domain[0].failure.contains("profile ends"));
        let at = [("f", 0.02), ("h", 0.01)];
        let half = std::f64::consts::FRAC_PI_2;
        for c in &para.domain {
            assert!(!c.text.contains("aux"), "{}", c.text);
        }
        for c in &para.domain[1..] {
            // no sign change through the pole at pi/2 (each value cleared of 1/cos)
            let (below, above) = (
                value(&para, c, half - 1e-3, &at),
                value(&para, c, half + 1e-3, &at),
            );
            assert!(
                below.is_finite() && above.is_finite(),
                "{}: {below}, {above}",
                c.text
            );
            assert!(
                below * above > 0.0 || below == 0.0,
                "{}: {below}, {above}",
                c.text
            );
        }
        // and the divisor's own condition fails past pi/2
        assert!(value(&para, &para.domain[0], half + 1e-3, &at) < 0.0);
    }
}
