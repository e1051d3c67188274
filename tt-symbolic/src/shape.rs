//! Reading the shape entry: the contact vector of a convex body of revolution
//! from its support function.
//!
//! `H(theta)` is the height above the plane of a reference point on the
//! symmetry axis when the axis is tilted by theta. The body touches the plane
//! at `a = -H ez + dH/dtheta x` from the reference point, and with the centre
//! of mass at `c e3` from it (`centre_of_mass = c * e3`, default 0) the
//! contact vector is `a - c e3`:
//!
//! | shape | H(theta) | rules |
//! | --- | --- | --- |
//! | `sphere(R)` | R | R > 0 |
//! | `spheroid(a, b)` (equatorial a, polar b) | sqrt(a^2 sin^2 + b^2 cos^2) | a > 0, b > 0 |
//! | `disk(R)` (a thin disk, touching at its rim) | R sin(theta) | R > 0 |
//! | `torus(R, r)` (a ring: tube radius r about a circle of radius R) | R sin(theta) + r | R > 0, 0 <= r < R |
//! | `support(H)` | H, any expression of theta and the parameters | |

use crate::aux::{self, Aux};
use crate::error::{Error, did_you_mean};
use crate::expr::{CmpOp, Expr, ExprKind};
use crate::poly::Poly;
use crate::value::Scope;
use crate::vector::Vec3;
use std::cell::RefCell;

/// The shapes, for messages.
pub const SHAPES: [&str; 5] = ["sphere", "spheroid", "disk", "torus", "support"];

/// A rule a shape puts on its sizes: `lhs op rhs`, and its text.
pub type SizeRule = (Poly, CmpOp, Poly, String);

/// An interpreted shape.
#[derive(Debug, Clone)]
pub struct Shape {
    /// The support height H(theta) of the reference point.
    pub support: Poly,
    /// The contact vector from the centre of mass.
    pub contact: Vec3,
    /// The rules on its sizes.
    pub rules: Vec<SizeRule>,
}

/// Interprets `shape = ...` and `centre_of_mass = ...`; square roots and
/// divisors become auxiliaries in `roots`.
pub fn interpret(
    scope: &Scope<'_>,
    shape: &Expr,
    centre_of_mass: Option<&Expr>,
    roots: &RefCell<Vec<Aux>>,
) -> Result<Shape, Vec<Error>> {
    let scope = Scope {
        roots: Some(roots),
        ..*scope
    };
    let mut errors = Vec::new();
    let ExprKind::Call(name, args) = &shape.kind else {
        return Err(vec![Error::at(
            shape.loc,
            "a shape is sphere(R), spheroid(a, b), disk(R), torus(R, r) or support(H)",
        )]);
    };
    let arity = |n: usize, form: &str| {
        if args.len() == n {
            Ok(())
        } else {
            Err(vec![Error::at(
                shape.loc,
                format!(
                    "`{name}` takes {n} argument(s), got {}: write {form}",
                    args.len()
                ),
            )])
        }
    };
    let size = |i: usize, what: &str| -> Result<Poly, Error> {
        let p = scope.scalar(&args[i], what)?;
        if p.vars().iter().any(|v| !v.is_parameter()) {
            return Err(Error::at(
                args[i].loc,
                format!("{what} is a size of the body: it may use the parameters only"),
            ));
        }
        Ok(p)
    };
    let positive = |p: &Poly, i: usize| {
        (
            p.clone(),
            CmpOp::Gt,
            Poly::zero(),
            format!("{} > 0", args[i]),
        )
    };
    let (support, rules) = match name.as_str() {
        "sphere" => {
            arity(1, "sphere(R)")?;
            let r = size(0, "the radius").map_err(|e| vec![e])?;
            (r.clone(), vec![positive(&r, 0)])
        }
        "spheroid" => {
            arity(
                2,
                "spheroid(a, b), a the equatorial and b the polar semi-axis",
            )?;
            let a = size(0, "the equatorial semi-axis");
            let b = size(1, "the polar semi-axis");
            let (a, b) = match (a, b) {
                (Ok(a), Ok(b)) => (a, b),
                (a, b) => {
                    errors.extend(a.err());
                    errors.extend(b.err());
                    return Err(errors);
                }
            };
            let (s, c) = (Poly::var(crate::Var::Sin), Poly::var(crate::Var::Cos));
            let base = &(&(&a * &a) * &(&s * &s)) + &(&(&b * &b) * &(&c * &c));
            let meaning = format!(
                "({})^2*sin(theta)^2 + ({})^2*cos(theta)^2",
                args[0], args[1]
            );
            let h = aux::sqrt_of(&mut roots.borrow_mut(), &base, &meaning);
            (h, vec![positive(&a, 0), positive(&b, 1)])
        }
        "disk" => {
            arity(1, "disk(R)")?;
            let r = size(0, "the radius").map_err(|e| vec![e])?;
            (&r * &Poly::var(crate::Var::Sin), vec![positive(&r, 0)])
        }
        "torus" => {
            arity(
                2,
                "torus(R, r), R the radius of the ring's centre circle and r that of its tube",
            )?;
            let big = size(0, "the radius of the centre circle");
            let small = size(1, "the radius of the tube");
            let (big, small) = match (big, small) {
                (Ok(a), Ok(b)) => (a, b),
                (a, b) => {
                    errors.extend(a.err());
                    errors.extend(b.err());
                    return Err(errors);
                }
            };
            let rules = vec![
                positive(&big, 0),
                (
                    small.clone(),
                    CmpOp::Ge,
                    Poly::zero(),
                    format!("{} >= 0", args[1]),
                ),
                (
                    small.clone(),
                    CmpOp::Lt,
                    big.clone(),
                    format!(
                        "{} < {} (a ring's tube is thinner than its centre circle)",
                        args[1], args[0]
                    ),
                ),
            ];
            (&(&big * &Poly::var(crate::Var::Sin)) + &small, rules)
        }
        "support" => {
            arity(
                1,
                "support(H), H(theta) the height of a point on the axis above the plane",
            )?;
            let h = scope
                .scalar(&args[0], "the support function H")
                .map_err(|e| vec![e])?;
            if h.vars().iter().any(|v| {
                !(v.is_parameter()
                    || matches!(v, crate::Var::Sin | crate::Var::Cos | crate::Var::Aux(_)))
            }) {
                return Err(vec![Error::at(
                    args[0].loc,
                    "the support function is a function of sin(theta), cos(theta) and the parameters",
                )]);
            }
            (h, vec![])
        }
        other => {
            let hint = did_you_mean(other, SHAPES)
                .map(|s| format!("; did you mean `{s}`?"))
                .unwrap_or_default();
            return Err(vec![Error::at(
                shape.loc,
                format!(
                    "unknown shape `{other}`: write sphere(R), spheroid(a, b), disk(R), torus(R, r) or support(H){hint}"
                ),
            )]);
        }
    };
    let offset = match centre_of_mass {
        None => Vec3::zero(),
        Some(e) => match scope.vector(e, "the centre of mass") {
            Ok(v) => {
                let on_axis = v.component(0).is_zero() && v.component(1).is_zero();
                let constant = v.component(2).vars().iter().all(|x| x.is_parameter());
                if !on_axis || !constant {
                    return Err(vec![Error::at(
                        e.loc,
                        "the centre of mass of a body of revolution lies on its axis: write centre_of_mass = c * e3, c a constant",
                    )]);
                }
                v
            }
            Err(err) => return Err(vec![err]),
        },
    };
    let list = roots.borrow();
    let dh = aux::d_dtheta(&support, &list);
    let contact = Vec3::ez()
        .scale(&-&support)
        .add(&Vec3::x().scale(&dh))
        .sub(&offset)
        .map(|c| aux::simplify(c, &list));
    Ok(Shape {
        support,
        contact,
        rules,
    })
}
