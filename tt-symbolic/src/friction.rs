//! Reading the friction law: `viscous(mu)`, `coulomb(mu_c, smooth = eps)`,
//! their sum, or `none`.

use crate::aux::{Aux, AuxKind};
use crate::error::{Error, did_you_mean};
use crate::expr::{BinOp, Expr, ExprKind};
use crate::model::FrictionTerm;
use crate::poly::Poly;
use crate::value::Scope;
use crate::var::{Coord, Var};

/// The friction laws, for messages.
pub const LAWS: [&str; 4] = ["viscous", "coulomb", "none", "rolling"];

/// Interprets the friction expression; auxiliary variables the law needs are
/// appended to `aux`.
pub fn interpret(
    scope: &Scope<'_>,
    e: &Expr,
    aux: &mut Vec<Aux>,
) -> Result<Vec<FrictionTerm>, Vec<Error>> {
    let mut terms = Vec::new();
    let mut errors = Vec::new();
    collect(scope, e, e, aux, &mut terms, &mut errors);
    if errors.is_empty() {
        Ok(terms)
    } else {
        Err(errors)
    }
}

fn collect(
    scope: &Scope<'_>,
    top: &Expr,
    e: &Expr,
    aux: &mut Vec<Aux>,
    terms: &mut Vec<FrictionTerm>,
    errors: &mut Vec<Error>,
) {
    match &e.kind {
        ExprKind::Binary(BinOp::Add, a, b) => {
            collect(scope, top, a, aux, terms, errors);
            collect(scope, top, b, aux, terms, errors);
        }
        ExprKind::Symbol(s) if s == "none" => {}
        // rolling: no friction law, the constraint v_A = 0 (see mechanics)
        ExprKind::Symbol(s) if s == "rolling" && std::ptr::eq(e, top) => {}
        ExprKind::Call(name, args) if name == "viscous" => {
            if args.len() != 1 {
                errors.push(Error::at(
                    e.loc,
                    format!(
                        "viscous friction takes one coefficient, viscous(mu); got {} argument(s)",
                        args.len()
                    ),
                ));
                return;
            }
            match scope.scalar(&args[0], "the viscous friction coefficient") {
                Ok(mu) => terms.push(FrictionTerm::Viscous { mu }),
                Err(err) => errors.push(err),
            }
        }
        ExprKind::Call(name, args) if name == "coulomb" => {
            let (coef, reg) = match args.as_slice() {
                [c, r] => (c, r),
                _ => {
                    errors.push(Error::at(
                        e.loc,
                        format!(
                            "Coulomb friction takes a coefficient and a regularisation of 1/|v_A| near v_A = 0, \
                             coulomb(mu_c, smooth = eps); got {} argument(s)",
                            args.len()
                        ),
                    ));
                    return;
                }
            };
            let mu_c = scope.scalar(coef, "the Coulomb friction coefficient");
            let eps = match &reg.kind {
                ExprKind::Named(k, v) if k == "smooth" => {
                    scope.scalar(v, "the regularisation speed eps")
                }
                ExprKind::Named(k, _) => Err(Error::at(
                    reg.loc,
                    format!(
                        "unknown regularisation `{k}`: write smooth = eps, for v_A / sqrt(|v_A|^2 + eps^2){}",
                        did_you_mean(k, ["smooth"])
                            .map(|s| format!("; did you mean `{s}`?"))
                            .unwrap_or_default()
                    ),
                )),
                _ => Err(Error::at(
                    reg.loc,
                    "name the regularisation of 1/|v_A|: write smooth = eps, for v_A / sqrt(|v_A|^2 + eps^2)",
                )),
            };
            match (mu_c, eps) {
                (Ok(mu_c), Ok(eps)) => {
                    let nx = Poly::var(Var::State(Coord::NuX));
                    let ny = Poly::var(Var::State(Coord::NuY));
                    let base = &(&(&nx * &nx) + &(&ny * &ny)) + &(&eps * &eps);
                    let index = aux.len() as u16;
                    aux.push(Aux {
                        base,
                        kind: AuxKind::InvSqrt,
                        meaning: "the regularised 1/|v_A| = (nu_x^2 + nu_y^2 + eps^2)^(-1/2)"
                            .into(),
                    });
                    terms.push(FrictionTerm::Coulomb { mu_c, aux: index });
                }
                (a, b) => {
                    errors.extend(a.err());
                    errors.extend(b.err());
                }
            }
        }
        ExprKind::Call(name, _) | ExprKind::Symbol(name) => {
            let hint = did_you_mean(name, LAWS)
                .map(|s| format!("; did you mean `{s}`?"))
                .unwrap_or_default();
            errors.push(Error::at(
                e.loc,
                format!(
                    "unknown friction law `{name}`: write viscous(mu), coulomb(mu_c, smooth = eps), their sum, none, or rolling{hint}"
                ),
            ));
        }
        _ => errors.push(Error::at(
            e.loc,
            "a friction law is viscous(mu), coulomb(mu_c, smooth = eps), a sum of them, or none",
        )),
    }
}
