//! Scaling limits of rational functions, such as the paper's passage from the
//! tippe top to the gliding heavy symmetric top: alpha = -l / R, R -> 0.

use crate::poly::{Monomial, Poly};
use crate::rational::RationalFn;
use crate::var::Var;
use std::collections::BTreeMap;

/// Why a limit does not exist.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum LimitError {
    /// The function grows like `r^order` (order < 0) as r -> 0.
    Diverges {
        /// The (negative) order of the function in r.
        order: i64,
    },
    /// The denominator vanishes identically after the substitution.
    ZeroDenominator,
}

/// A polynomial in which `a` is replaced by `q / r`, written as a Laurent
/// polynomial in `r`: exponent of r to coefficient polynomial.
pub fn laurent(p: &Poly, a: &Var, q: &Poly, r: &Var) -> BTreeMap<i64, Poly> {
    let mut out: BTreeMap<i64, Poly> = BTreeMap::new();
    let mut q_powers = vec![Poly::one()];
    for (m, c) in p.terms() {
        let j = m.degree_in(a) as usize;
        let k = m.degree_in(r) as i64;
        while q_powers.len() <= j {
            let next = &q_powers[q_powers.len() - 1] * q;
            q_powers.push(next);
        }
        let rest: Monomial = m.with_degree(a, 0).with_degree(r, 0);
        let term = &Poly::from_term(rest, c.clone()) * &q_powers[j];
        let slot = out.entry(k - j as i64).or_default();
        *slot = &*slot + &term;
    }
    out.retain(|_, p| !p.is_zero());
    out
}

/// The leading term of a Laurent polynomial: its lowest order and coefficient.
fn leading(l: &BTreeMap<i64, Poly>) -> Option<(i64, Poly)> {
    l.iter().next().map(|(k, p)| (*k, p.clone()))
}

/// The limit of `f` as `a = q / r` and `r -> 0`.
///
/// ```
/// use tt_symbolic::{Poly, Var, RationalFn, limit::scaling_limit};
/// // (R alpha + R^2) / (R) with alpha = -l/R: (-l + R^2)/R -> diverges; but
/// // (R alpha + R^2) / 1 -> -l
/// let (r, a, l) = (Poly::param("R"), Poly::param("alpha"), Poly::param("l"));
/// let f = RationalFn::poly(&(&r * &a) + &(&r * &r));
/// let lim = scaling_limit(&f, &Var::param("alpha"), &(-&l), &Var::param("R")).unwrap();
/// assert!(lim.equals(&RationalFn::poly(-&l)));
/// ```
pub fn scaling_limit(f: &RationalFn, a: &Var, q: &Poly, r: &Var) -> Result<RationalFn, LimitError> {
    let num = laurent(&f.num, a, q, r);
    let den = laurent(&f.den, a, q, r);
    let (dk, dp) = leading(&den).ok_or(LimitError::ZeroDenominator)?;
    match leading(&num) {
        None => Ok(RationalFn::poly(Poly::zero())),
        Some((nk, np)) if nk == dk => Ok(RationalFn::new(np, dp)),
        Some((nk, _)) if nk > dk => Ok(RationalFn::poly(Poly::zero())),
        Some((nk, _)) => Err(LimitError::Diverges { order: nk - dk }),
    }
}

/// The order in `r` of the difference `f - lim` as r -> 0 (after `a = q/r`):
/// the exponent of the leading power of r. An error of first order gives 1.
pub fn error_order(f: &RationalFn, lim: &RationalFn, a: &Var, q: &Poly, r: &Var) -> Option<i64> {
    let diff = f.sub(lim);
    let num = laurent(&diff.num, a, q, r);
    let den = laurent(&diff.den, a, q, r);
    Some(leading(&num)?.0 - leading(&den)?.0)
}
