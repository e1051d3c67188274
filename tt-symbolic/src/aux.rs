//! Algebraic auxiliaries: square roots and reciprocals of polynomials, held as
//! variables of the polynomials ([`Var::Aux`]) and bound by their defining
//! relations.
//!
//! * `w = sqrt(b)` is always followed by its reciprocal `u = 1/sqrt(b)`, so
//!   that `w u = 1` and `w^2 = b` are available to the algebra;
//! * a lone `u = b^(-1/2)` (Coulomb friction's regularised `1/|v_A|`);
//! * `r = 1/q` for a divisor `q` that does not vanish identically.
//!
//! A base may contain earlier auxiliaries (never later ones), so the
//! relations form a tower. [`simplify`] applies the value-preserving rewrites
//! `w u -> 1`, `w^2 -> b`; [`reduce`] is the zero test: it clears every
//! auxiliary from the top of the tower down, multiplying by powers of the
//! (non-vanishing) bases, and leaves each square root with degree at most one.
//! `reduce(p) = 0` proves `p = 0` wherever the bases are positive (the
//! divisors non-zero); the converse holds when the square roots are
//! independent (no base is a perfect square of the others), so a false claim
//! is never proven, while a true one that needs such an identity is reported
//! as not proven.

use crate::error::Error;
use crate::poly::{Coeff, Poly, ratio};
use crate::var::Var;
use num_traits::{Signed, Zero};

/// What an auxiliary is of its base.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum AuxKind {
    /// `base^(1/2)`; the next auxiliary is its reciprocal.
    Sqrt,
    /// `base^(-1/2)`.
    InvSqrt,
    /// `1 / base`.
    Inverse,
}

/// An auxiliary quantity: a function of a polynomial, computed in the
/// generated code and treated as a variable by the algebra.
#[derive(Debug, Clone, PartialEq)]
pub struct Aux {
    /// The polynomial it is a function of.
    pub base: Poly,
    /// Which function.
    pub kind: AuxKind,
    /// What it is, for documentation and messages.
    pub meaning: String,
}

impl Aux {
    /// Whether this is a square root (followed by its reciprocal).
    pub fn is_sqrt(&self) -> bool {
        self.kind == AuxKind::Sqrt
    }
}

fn aux_var(k: usize) -> Poly {
    Poly::var(Var::Aux(k as u16))
}

/// `sqrt(base)` as an auxiliary (registered with its reciprocal, or found
/// among those already registered); a constant square of a rational is
/// returned as that rational.
pub fn sqrt_of(list: &mut Vec<Aux>, base: &Poly, meaning: &str) -> Poly {
    if let Some(c) = base.as_constant()
        && let Some(r) = rational_sqrt(&c)
    {
        return Poly::constant(r);
    }
    let base = simplify(base, list);
    aux_var(sqrt_index(list, &base, meaning))
}

/// `1/sqrt(base)` as an auxiliary: the reciprocal of [`sqrt_of`].
pub fn inv_sqrt_of(list: &mut Vec<Aux>, base: &Poly, meaning: &str) -> Poly {
    if let Some(c) = base.as_constant()
        && let Some(r) = rational_sqrt(&c).filter(|r| !r.is_zero())
    {
        return Poly::constant(r.recip());
    }
    let base = simplify(base, list);
    aux_var(sqrt_index(list, &base, meaning) + 1)
}

fn sqrt_index(list: &mut Vec<Aux>, base: &Poly, meaning: &str) -> usize {
    if let Some(i) = list.iter().position(|a| a.is_sqrt() && &a.base == base) {
        return i;
    }
    list.push(Aux {
        base: base.clone(),
        kind: AuxKind::Sqrt,
        meaning: format!("sqrt({meaning})"),
    });
    list.push(Aux {
        base: base.clone(),
        kind: AuxKind::InvSqrt,
        meaning: format!("1/sqrt({meaning})"),
    });
    list.len() - 2
}

/// The square root of a non-negative rational that is a square of one.
fn rational_sqrt(c: &Coeff) -> Option<Coeff> {
    if c.is_negative() {
        return None;
    }
    let (n, d) = (c.numer(), c.denom());
    let (rn, rd) = (n.sqrt(), d.sqrt());
    (&rn * &rn == *n && &rd * &rd == *d).then(|| Coeff::new(rn, rd))
}

/// The reciprocal `1/q`: exact for constants, products of parameters and of
/// square-root auxiliaries; otherwise an auxiliary `1/q`. `Err` when `q`
/// vanishes identically.
pub fn reciprocal_of(list: &mut Vec<Aux>, q: &Poly, meaning: &str) -> Result<Poly, Error> {
    let q = simplify(q, list);
    if reduce(&q, list).is_zero() {
        return Err(Error::whole("this divisor vanishes identically"));
    }
    if let Some(r) = q.parameter_reciprocal() {
        return Ok(r);
    }
    // one term: parameters and square roots invert factor by factor
    if let Some((m, c)) = q.as_term() {
        let mut out = Poly::constant(c.recip());
        let mut ok = true;
        for (v, e) in m.factors() {
            let inv = match v {
                Var::Param(p) => Var::Reciprocal(p.clone()),
                Var::Reciprocal(p) => Var::Param(p.clone()),
                Var::Aux(k) => match list[*k as usize].kind {
                    AuxKind::Sqrt => Var::Aux(k + 1),
                    AuxKind::InvSqrt if *k > 0 && list[*k as usize - 1].is_sqrt() => {
                        Var::Aux(k - 1)
                    }
                    _ => {
                        ok = false;
                        break;
                    }
                },
                _ => {
                    ok = false;
                    break;
                }
            };
            out = &out * &Poly::var(inv).pow(*e);
        }
        if ok {
            return Ok(simplify(&out, list));
        }
    }
    if let Some(i) = list
        .iter()
        .position(|a| a.kind == AuxKind::Inverse && a.base == q)
    {
        return Ok(aux_var(i));
    }
    list.push(Aux {
        base: q,
        kind: AuxKind::Inverse,
        meaning: format!("1/({meaning})"),
    });
    Ok(aux_var(list.len() - 1))
}

/// The value-preserving rewrites `sqrt(b) / sqrt(b) -> 1` and `sqrt(b)^2 -> b`.
pub fn simplify(p: &Poly, list: &[Aux]) -> Poly {
    let mut p = p.clone();
    for (k, def) in list.iter().enumerate() {
        if !def.is_sqrt() || k + 1 >= list.len() {
            continue;
        }
        let (w, u) = (Var::Aux(k as u16), Var::Aux(k as u16 + 1));
        if !p.contains(&w) {
            continue;
        }
        let mut out = Poly::zero();
        for (m, c) in p.terms() {
            let (i, j) = (m.degree_in(&w), m.degree_in(&u));
            let cancel = i.min(j);
            let (i, j) = (i - cancel, j - cancel);
            let rest = m.with_degree(&w, i % 2).with_degree(&u, j);
            let term = Poly::from_term(rest, c.clone());
            out += &(&term * &def.base.pow(i / 2));
        }
        p = out;
    }
    p
}

/// The zero-test normal form (see the module docs): `p` times a product of
/// powers of the bases, with every reciprocal cleared and every square root
/// of degree at most one.
pub fn reduce(p: &Poly, list: &[Aux]) -> Poly {
    let mut p = simplify(p, list);
    let mut k = list.len();
    while k > 0 {
        k -= 1;
        let def = &list[k];
        let v = Var::Aux(k as u16);
        match def.kind {
            AuxKind::Inverse => {
                // r = 1/q: multiply by q^K, r^j -> q^(K-j)
                let big = p.degree_in(&v);
                if big == 0 {
                    continue;
                }
                let mut out = Poly::zero();
                for (j, coeff) in p.collect_in(&v) {
                    out += &(&coeff * &def.base.pow(big - j));
                }
                p = out;
            }
            AuxKind::InvSqrt if k > 0 && list[k - 1].is_sqrt() && list[k - 1].base == def.base => {
                // u = 1/w: multiply by b^K, u^j -> w^j b^(K-j); then w^2 -> b
                let w = Var::Aux(k as u16 - 1);
                let big = p.degree_in(&v);
                let mut out = Poly::zero();
                for (j, coeff) in p.collect_in(&v) {
                    let w_j = Poly::var(w.clone()).pow(j);
                    out += &(&(&coeff * &w_j) * &def.base.pow(big - j));
                }
                let mut reduced = Poly::zero();
                for (n, coeff) in out.collect_in(&w) {
                    let w_n = Poly::var(w.clone()).pow(n % 2);
                    reduced += &(&(&coeff * &w_n) * &def.base.pow(n / 2));
                }
                p = reduced;
                k -= 1;
            }
            AuxKind::InvSqrt => {
                // a lone u with u^2 b = 1: multiply by b^ceil(K/2)
                let big = p.degree_in(&v);
                if big == 0 {
                    continue;
                }
                let m = big.div_ceil(2);
                let mut out = Poly::zero();
                for (j, coeff) in p.collect_in(&v) {
                    let u_j = Poly::var(v.clone()).pow(j % 2);
                    out += &(&(&coeff * &u_j) * &def.base.pow(m - j / 2));
                }
                p = out;
            }
            AuxKind::Sqrt => {
                // a root without its reciprocal in this list: w^2 -> b
                let mut reduced = Poly::zero();
                for (n, coeff) in p.collect_in(&v) {
                    let w_n = Poly::var(v.clone()).pow(n % 2);
                    reduced += &(&(&coeff * &w_n) * &def.base.pow(n / 2));
                }
                p = reduced;
            }
        }
    }
    p
}

/// Whether `p` vanishes identically, modulo the relations of the auxiliaries.
pub fn is_zero(p: &Poly, list: &[Aux]) -> bool {
    reduce(p, list).is_zero()
}

/// The derivative of `p` along a vector field: `direct` differentiates the
/// ordinary variables (treating auxiliaries as constants), and each auxiliary
/// follows by the chain rule through its base:
/// `sqrt(b)' = b' / (2 sqrt(b))`, `(b^(-1/2))' = -b' b^(-3/2) / 2`, `(1/q)' = -q' / q^2`.
pub fn chain_rule(
    p: &Poly,
    list: &[Aux],
    direct: &dyn Fn(&Poly) -> Result<Poly, Error>,
) -> Result<Poly, Error> {
    let mut out = direct(p)?;
    for v in p.vars() {
        let Var::Aux(k) = v else { continue };
        let def = list
            .get(k as usize)
            .ok_or_else(|| Error::whole(format!("internal: undefined auxiliary aux{k}")))?;
        let base_rate = chain_rule(&def.base, list, direct)?;
        if base_rate.is_zero() {
            continue;
        }
        let a = Poly::var(v.clone());
        let rate = match def.kind {
            AuxKind::Sqrt => {
                &(&base_rate * &aux_var(k as usize + 1)) * &Poly::constant(ratio(1, 2))
            }
            AuxKind::InvSqrt => &(&a.pow(3) * &base_rate) * &Poly::constant(ratio(-1, 2)),
            AuxKind::Inverse => &(&a.pow(2) * &base_rate) * &Poly::int(-1),
        };
        out += &(&p.partial(&v) * &rate);
    }
    Ok(simplify(&out, list))
}

/// The derivative with respect to theta, auxiliaries included.
pub fn d_dtheta(p: &Poly, list: &[Aux]) -> Poly {
    chain_rule(p, list, &|q| Ok(q.d_dtheta())).unwrap_or_default()
}

/// `p` as text for a user, abbreviated like [`crate::poly::abbreviate`],
/// with every auxiliary written as what it is (`sqrt(...)`, `1/(...)`)
/// rather than by its internal name.
pub fn shown(p: &Poly, list: &[Aux]) -> String {
    let text = crate::poly::abbreviate(&simplify(p, list));
    named(&text, list)
}

/// `text` with each internal auxiliary name `auxN` replaced by the
/// auxiliary's meaning, in parentheses.
pub fn named(text: &str, list: &[Aux]) -> String {
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(at) = rest.find("aux") {
        let before_ok = rest[..at]
            .chars()
            .next_back()
            .is_none_or(|c| !(c.is_alphanumeric() || c == '_'));
        let digits: String = rest[at + 3..]
            .chars()
            .take_while(|c| c.is_ascii_digit())
            .collect();
        let after = &rest[at + 3 + digits.len()..];
        let after_ok = after
            .chars()
            .next()
            .is_none_or(|c| !(c.is_alphanumeric() || c == '_'));
        out.push_str(&rest[..at]);
        match digits.parse::<usize>().ok().and_then(|k| list.get(k)) {
            Some(def) if before_ok && after_ok => {
                out.push('(');
                out.push_str(&def.meaning);
                out.push(')');
            }
            _ => {
                out.push_str("aux");
                out.push_str(&digits);
            }
        }
        rest = after;
    }
    out.push_str(rest);
    out
}

/// Evaluates `p` in floating point, computing the auxiliaries from `env`.
pub fn eval(p: &Poly, list: &[Aux], env: &dyn Fn(&Var) -> f64) -> f64 {
    let mut values: Vec<f64> = Vec::with_capacity(list.len());
    for def in list {
        let b = {
            let known = &values;
            def.base.eval(&|v| match v {
                Var::Aux(k) => known[*k as usize],
                other => env(other),
            })
        };
        values.push(match def.kind {
            AuxKind::Sqrt => b.sqrt(),
            AuxKind::InvSqrt => 1.0 / b.sqrt(),
            AuxKind::Inverse => 1.0 / b,
        });
    }
    p.eval(&|v| match v {
        Var::Aux(k) => values[*k as usize],
        other => env(other),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::poly::int;

    fn s() -> Poly {
        Poly::var(Var::Sin)
    }
    fn c() -> Poly {
        Poly::var(Var::Cos)
    }

    #[test]
    fn a_square_root_squared_is_its_base_and_times_its_reciprocal_one() {
        let mut list = Vec::new();
        let b = &(&s() * &s()).scale(&int(4)) + &Poly::param("a");
        let w = sqrt_of(&mut list, &b, "b");
        let u = inv_sqrt_of(&mut list, &b, "b");
        assert_eq!(list.len(), 2);
        assert_eq!(simplify(&(&w * &w), &list), b);
        assert_eq!(simplify(&(&w * &u), &list), Poly::one());
        // w^3 u = b
        assert_eq!(simplify(&(&w.pow(3) * &u), &list), b);
    }

    #[test]
    fn constant_squares_are_rational() {
        let mut list = Vec::new();
        assert_eq!(
            sqrt_of(&mut list, &Poly::constant(ratio(9, 4)), "9/4"),
            Poly::constant(ratio(3, 2))
        );
        assert!(list.is_empty());
    }

    #[test]
    fn a_reciprocal_times_its_divisor_reduces_to_one() {
        let mut list = Vec::new();
        let q = &Poly::param("a") + &c();
        let r = reciprocal_of(&mut list, &q, "a + cos").unwrap();
        assert!(is_zero(&(&(&r * &q) - &Poly::one()), &list));
        assert!(!is_zero(&(&r - &Poly::one()), &list));
        assert!(
            reciprocal_of(
                &mut list,
                &(&(&(&s() * &s()) + &(&c() * &c())) - &Poly::one()),
                "0"
            )
            .is_err()
        );
    }

    #[test]
    fn the_reciprocal_of_a_root_is_its_partner() {
        let mut list = Vec::new();
        let b = &Poly::param("a") + &c();
        let w = sqrt_of(&mut list, &b, "b");
        let r = reciprocal_of(&mut list, &w, "w").unwrap();
        assert_eq!(r, Poly::var(Var::Aux(1)));
        assert_eq!(list.len(), 2);
    }

    #[test]
    fn derivatives_agree_with_finite_differences() {
        let mut list = Vec::new();
        let b = &(&s() * &s()).scale(&int(2)) + &(&c() * &c()).scale(&int(3));
        let w = sqrt_of(&mut list, &b, "b");
        let r = reciprocal_of(&mut list, &(&Poly::int(2) + &c()), "2 + cos").unwrap();
        let f = &(&w * &r) + &(&s() * &w);
        let df = d_dtheta(&f, &list);
        let at = |t: f64, p: &Poly| {
            eval(p, &list, &|v| match v {
                Var::Sin => t.sin(),
                Var::Cos => t.cos(),
                _ => 0.0,
            })
        };
        for t in [0.3, 1.1, 2.5] {
            let h = 1e-6;
            let fd = (at(t + h, &f) - at(t - h, &f)) / (2.0 * h);
            assert!((fd - at(t, &df)).abs() < 1e-8, "{fd} vs {}", at(t, &df));
        }
    }

    #[test]
    fn auxiliaries_are_shown_by_their_meaning() {
        let mut list = Vec::new();
        let q = &Poly::int(2) + &c();
        let r = reciprocal_of(&mut list, &q, "2 + cos(theta)").unwrap();
        let w = sqrt_of(&mut list, &q, "2 + cos(theta)");
        let text = shown(&(&(&r * &w) + &Poly::param("aux1x")), &list);
        assert!(!text.contains("aux0") && !text.contains("aux1*"), "{text}");
        assert!(text.contains("(1/(2 + cos(theta)))"), "{text}");
        assert!(text.contains("(sqrt(2 + cos(theta)))"), "{text}");
        assert!(
            text.contains("aux1x"),
            "a parameter named like one is kept: {text}"
        );
    }

    #[test]
    fn nested_auxiliaries_reduce_from_the_top() {
        // w = sqrt(1/q): w^2 q = 1
        let mut list = Vec::new();
        let q = &Poly::int(2) + &c();
        let r = reciprocal_of(&mut list, &q, "q").unwrap();
        let w = sqrt_of(&mut list, &r, "1/q");
        assert!(is_zero(&(&(&(&w * &w) * &q) - &Poly::one()), &list));
    }
}
