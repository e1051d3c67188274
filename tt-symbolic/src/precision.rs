//! The range of values double precision carries through the equations: the
//! rules on the parameter values that keep every scale the equations form
//! (each parameter, the mass, the gravity, the moments of inertia, the
//! weight m g) between 1e-100 and 1e100 in magnitude.
//!
//! The generated equations multiply a few of these scales together (the
//! determinant of the system for the highest derivatives carries products of
//! the moments of inertia and m R^2); with every scale inside 1e-100..1e100 such
//! products stay far inside double precision's 1e-308..1e308, and a body
//! scaled by any factor in that range gives the same motion. Outside it a
//! product overflows to infinity or underflows to zero and the answer changes
//! without any other sign, so the body is refused when it is built.

use crate::expr::CmpOp;
use crate::model::{Model, Rule, subject_of};
use crate::poly::{Coeff, Poly};
use num_bigint::BigInt;

/// Why the range: the end of each rule's text.
const WHY: &str = "beyond it double precision cannot carry the products the equations form";

fn ten_to(n: i32) -> Poly {
    let p = BigInt::from(10).pow(n.unsigned_abs());
    Poly::constant(if n >= 0 {
        Coeff::from_integer(p)
    } else {
        Coeff::new(BigInt::from(1), p)
    })
}

/// Appends the range rules to `model.rules` (after the others, so that a
/// value breaking a rule of the physics is reported as that).
pub fn add_range_rules(model: &mut Model) {
    let mut rules = Vec::new();
    // each parameter at most 1e100 in magnitude (it may be 0 or negative)
    for p in &model.params {
        let v = Poly::param(p);
        rules.push(Rule {
            lhs: &v * &v,
            op: CmpOp::Le,
            rhs: ten_to(200),
            subject: p.clone(),
            text: format!("|{p}| <= 1e100 ({WHY})"),
        });
    }
    // a parameter the physics requires positive is a scale: at least 1e-100
    for r in &model.rules {
        let positive = r.op == CmpOp::Gt
            && r.rhs.is_zero()
            && model.params.iter().any(|p| r.lhs == Poly::param(p));
        if positive {
            let text = format!("{} >= 1e-100 ({WHY})", r.lhs);
            if !rules.iter().any(|q: &Rule| q.text == text) {
                rules.push(Rule {
                    lhs: r.lhs.clone(),
                    op: CmpOp::Ge,
                    rhs: ten_to(-100),
                    subject: r.subject.clone(),
                    text,
                });
            }
        }
    }
    // the mass, the gravity, the moments of inertia and the weight m g
    let weight = &model.mass * &model.gravity;
    let scales = [
        (model.mass.clone(), "the mass"),
        (model.gravity.clone(), "the gravity"),
        (model.inertia.i1.clone(), "the moment of inertia I1"),
        (model.inertia.i3.clone(), "the moment of inertia I3"),
        (weight, "the weight"),
    ];
    for (value, what) in scales {
        if value.as_constant().is_some() {
            continue;
        }
        let single = model.params.iter().any(|p| value == Poly::param(p));
        if single {
            // a parameter: its own rules above say it
            continue;
        }
        for (op, bound, text) in [
            (
                CmpOp::Le,
                ten_to(100),
                format!("{value} <= 1e100 ({what}; {WHY})"),
            ),
            (
                CmpOp::Ge,
                ten_to(-100),
                format!("{value} >= 1e-100 ({what}; {WHY})"),
            ),
        ] {
            if !rules.iter().any(|q: &Rule| q.text == text) {
                rules.push(Rule {
                    lhs: value.clone(),
                    op,
                    rhs: bound,
                    subject: subject_of(&value),
                    text,
                });
            }
        }
    }
    model.rules.extend(rules);
}
