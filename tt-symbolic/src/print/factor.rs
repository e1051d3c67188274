//! From a polynomial to a readable [`Tree`]: the common factor of all terms
//! pulled out (number, parameters, velocities, sin(theta), cos(theta)), the
//! terms grouped by the velocities and unknowns they carry, and inside each
//! group the parameters and sin(theta), cos(theta) collected, with
//! `A - A cos^2(theta)` written back as `A sin^2(theta)` (the normal form of
//! [`Poly`] keeps only sin(theta) to the first power). Reciprocal parameters
//! become denominators. The result has the polynomial's value exactly.

use std::cell::RefCell;
use std::collections::{BTreeMap, HashMap};
use std::ops::Neg;

use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, Signed, Zero};

use super::names::{display_rank, var_symbol};
use super::tree::Tree;
use crate::poly::{Coeff, Monomial, Poly};
use crate::var::Var;

/// Writes polynomials of one body as trees (the body's parameter order sets
/// the order of factors).
#[derive(Debug, Clone)]
pub struct Factorer {
    params: Vec<String>,
    /// The trees already made: the ways of writing a sum share sub-sums.
    memo: RefCell<HashMap<Poly, Tree>>,
}

/// The largest sum the partial factorings (`rest + v Q`, squares) are tried
/// on: they multiply the ways a sum is written, and long sums are long anyway.
const PARTIAL_TERMS: usize = 16;

/// Whether `v` is a variable of the motion (a velocity, an unknown, an
/// auxiliary) rather than a parameter or sin/cos(theta).
fn dynamic(v: &Var) -> bool {
    !matches!(v, Var::Param(_) | Var::Reciprocal(_) | Var::Sin | Var::Cos)
}

fn trig(v: &Var) -> bool {
    matches!(v, Var::Sin | Var::Cos)
}

/// The part of `m` whose variables satisfy `pred`.
fn part(m: &Monomial, pred: impl Fn(&Var) -> bool) -> Monomial {
    let mut out = Monomial::one();
    for (v, e) in m.factors() {
        if pred(v) {
            out = out.mul(&Monomial::var(v.clone()).with_degree(v, *e));
        }
    }
    out
}

/// `m / d`, where `d` divides `m`.
fn divide(m: &Monomial, d: &Monomial) -> Monomial {
    let mut out = m.clone();
    for (v, e) in d.factors() {
        out = out.with_degree(v, out.degree_in(v).saturating_sub(*e));
    }
    out
}

/// The positive rational content of `p` (gcd of the numerators over the lcm
/// of the denominators) and the monomial common to every term.
pub fn content(p: &Poly) -> (Coeff, Monomial) {
    let mut num = BigInt::zero();
    let mut den = BigInt::one();
    let mut common: Option<Monomial> = None;
    for (m, c) in p.terms() {
        num = num.gcd(c.numer());
        den = den.lcm(c.denom());
        common = Some(match common {
            None => m.clone(),
            Some(k) => {
                let mut out = Monomial::one();
                for (v, e) in k.factors() {
                    let d = (*e).min(m.degree_in(v));
                    if d > 0 {
                        out = out.mul(&Monomial::var(v.clone()).with_degree(v, d));
                    }
                }
                out
            }
        });
    }
    if num.is_zero() {
        num = BigInt::one();
    }
    (Coeff::new(num, den), common.unwrap_or_default())
}

/// `p / (c m)`, term by term (exact when `c m` is the content's).
pub fn divide_out(p: &Poly, c: &Coeff, m: &Monomial) -> Poly {
    let mut out = Poly::zero();
    for (t, k) in p.terms() {
        out.add_term(divide(t, m), k / c);
    }
    out
}

impl Factorer {
    /// A factorer for a body with these parameters, in field order.
    pub fn new(params: &[String]) -> Factorer {
        Factorer {
            params: params.to_vec(),
            memo: RefCell::new(HashMap::new()),
        }
    }

    /// `c m` as a tree: the numerator's factors over the denominator's (the
    /// reciprocal parameters and the number's denominator).
    pub fn monomial(&self, c: &Coeff, m: &Monomial) -> Tree {
        let mut factors: Vec<&(Var, u32)> = m.factors().iter().collect();
        factors.sort_by_key(|(v, _)| display_rank(v, &self.params));
        let mut num = vec![Tree::Number(c.numer().abs().into())];
        let mut den = vec![Tree::Number(c.denom().clone().into())];
        for (v, e) in factors {
            let t = Tree::Symbol(var_symbol(v)).pow(*e);
            if matches!(v, Var::Reciprocal(_)) {
                den.push(t);
            } else {
                num.push(t);
            }
        }
        let tree = Tree::quotient(Tree::product(num), Tree::product(den));
        if c.is_negative() { tree.neg() } else { tree }
    }

    /// The polynomial as a tree of the same value.
    ///
    /// ```
    /// use tt_symbolic::print::{factor::Factorer, text::text};
    /// use tt_symbolic::{Poly, Var};
    /// let f = Factorer::new(&["m".into(), "R".into()]);
    /// let (m, r, c) = (Poly::param("m"), Poly::param("R"), Poly::var(Var::Cos));
    /// // m R^2 - m R^2 cos^2 = m R^2 sin^2
    /// let p = &(&(&m * &r) * &r) - &(&(&(&m * &r) * &r) * &(&c * &c));
    /// assert_eq!(text(&f.tree(&p)), "m*R^2*sin(theta)^2");
    /// ```
    pub fn tree(&self, p: &Poly) -> Tree {
        if let Some(t) = self.memo.borrow().get(p) {
            return t.clone();
        }
        let t = self.fresh(p);
        self.memo.borrow_mut().insert(p.clone(), t.clone());
        t
    }

    fn fresh(&self, p: &Poly) -> Tree {
        if p.is_zero() {
            return Tree::Number(Coeff::zero());
        }
        let cancelled = cancel_reciprocals(p);
        let p = &cancelled;
        let (c, m) = content(p);
        let mut rest = divide_out(p, &c, &m);
        let negative = leading_negative(&rest);
        if negative {
            rest = -&rest;
        }
        let c = if negative { -c } else { c };
        let outer = self.monomial(&c, &m);
        if rest == Poly::one() {
            return outer;
        }
        let body = self.sum(&rest);
        if m.is_one() && (c == crate::poly::int(1) || c == crate::poly::int(-1)) {
            // `a - b`, not `-(b - a)`
            return if negative {
                Tree::sum(vec![body.neg()])
            } else {
                body
            };
        }
        // `(sum) / I1` rather than `1/I1 * (sum)`, but `1/2 (sum)`
        let over = |outer: Tree| match outer {
            Tree::Quotient(n, d) if n.is_one() && !matches!(*d, Tree::Number(_)) => {
                Tree::quotient(body.clone(), *d)
            }
            other => Tree::product(vec![other, body.clone()]),
        };
        match outer {
            Tree::Neg(inner) => over(*inner).neg(),
            other => over(other),
        }
    }

    /// A sum without common factor: grouped by the velocities and unknowns,
    /// or, where every term has the same ones, by the parameters or by
    /// sin(theta), cos(theta).
    fn sum(&self, p: &Poly) -> Tree {
        let groups = group(p, dynamic);
        if groups.len() > 1 {
            return Tree::sum(groups.values().map(|g| self.tree(g)).collect());
        }
        let by_trig = group(p, trig);
        let by_param = group(p, |v| !trig(v));
        let trig_major = (by_trig.len() > 1).then(|| self.trig_major(p));
        let param_major = (by_param.len() > 1)
            .then(|| Tree::sum(by_param.values().map(|g| self.tree(g)).collect()));
        let plain = (trig_major.is_none() && param_major.is_none())
            .then(|| Tree::sum(p.terms().map(|(m, c)| self.monomial(c, m)).collect()));
        // the shortest of the ways to write it
        [
            trig_major,
            param_major,
            plain,
            self.square(p),
            self.partial(p),
        ]
        .into_iter()
        .flatten()
        .min_by_key(|t| super::text::text(t).len())
        .unwrap_or_else(|| Tree::Number(Coeff::zero()))
    }

    /// `rest + v Q`, with `v` the variable that divides the most terms (but
    /// not all): `I1 + m R^2 (1 + alpha^2 - 2 alpha cos(theta))`.
    fn partial(&self, p: &Poly) -> Option<Tree> {
        if p.len() > PARTIAL_TERMS {
            return None;
        }
        let mut best: Option<(usize, Var)> = None;
        for v in p.vars() {
            let n = p.terms().filter(|(m, _)| m.degree_in(&v) > 0).count();
            if n >= 2 && n < p.len() && best.as_ref().is_none_or(|(k, _)| n > *k) {
                best = Some((n, v));
            }
        }
        let (_, v) = best?;
        let (mut with, mut without) = (Poly::zero(), Poly::zero());
        for (m, c) in p.terms() {
            let e = m.degree_in(&v);
            if e > 0 {
                with.add_term(m.with_degree(&v, e - 1), c.clone());
            } else {
                without.add_term(m.clone(), c.clone());
            }
        }
        let factor = self.tree(&(&with * &Poly::var(v)));
        Some(Tree::sum(vec![self.tree(&without), factor]))
    }

    /// `k M (x - y)^2 + rest` where three terms of `p` are `k M x^2`,
    /// `-2 k M x y` and `k M y^2` (or `+2 k M x y`: `(x + y)^2`), as the
    /// paper writes `m R^2 (alpha - cos(theta))^2`.
    fn square(&self, p: &Poly) -> Option<Tree> {
        if p.len() > PARTIAL_TERMS {
            return None;
        }
        let terms: Vec<(&Monomial, &Coeff)> = p.terms().collect();
        for (i, (mi, ci)) in terms.iter().enumerate() {
            for (mk, ck) in terms.iter().skip(i + 1) {
                if ci != ck {
                    continue;
                }
                // the common part M and the squares x^2, y^2
                let mut common = Monomial::one();
                for (v, e) in mi.factors() {
                    let d = (*e).min(mk.degree_in(v));
                    if d > 0 {
                        common = common.mul(&Monomial::var(v.clone()).with_degree(v, d));
                    }
                }
                let (xi, xk) = (divide(mi, &common), divide(mk, &common));
                let root = |m: &Monomial| -> Option<Monomial> {
                    let mut out = Monomial::one();
                    for (v, e) in m.factors() {
                        if e % 2 != 0 {
                            return None;
                        }
                        out = out.mul(&Monomial::var(v.clone()).with_degree(v, e / 2));
                    }
                    Some(out)
                };
                let (Some(x), Some(y)) = (root(&xi), root(&xk)) else {
                    continue;
                };
                let middle = common.mul(&x).mul(&y);
                let Some((_, cm)) = terms.iter().find(|(m, _)| **m == middle) else {
                    continue;
                };
                let two_k = *ci * crate::poly::int(2);
                let sign = if **cm == -two_k.clone() {
                    -1
                } else if **cm == two_k {
                    1
                } else {
                    continue;
                };
                let binomial = &Poly::from_term(x.clone(), crate::poly::int(1))
                    + &Poly::from_term(y.clone(), crate::poly::int(sign));
                let square = &binomial * &binomial;
                let outer = Poly::from_term(common.clone(), (*ci).clone());
                let rest = p - &(&outer * &square);
                // (alpha - cos)^2 rather than (cos - alpha)^2
                let base = if leading_negative(&binomial) {
                    -&binomial
                } else {
                    binomial.clone()
                };
                let base = match self.tree(&base) {
                    Tree::Neg(inner) => *inner,
                    other => other,
                };
                let squared = Tree::product(vec![self.monomial(ci, &common), base.pow(2)]);
                return Some(if rest.is_zero() {
                    squared
                } else {
                    Tree::sum(vec![self.tree(&rest), squared])
                });
            }
        }
        None
    }

    /// Grouped by the powers of sin(theta) and cos(theta), each with its
    /// coefficient of parameters; where it has fewer terms, the part in
    /// cos(theta) written as `R(cos) + sin^2 Q(cos)` (division by 1 - cos^2).
    fn trig_major(&self, p: &Poly) -> Tree {
        let sin = || Tree::Symbol(var_symbol(&Var::Sin));
        let cos = || Tree::Symbol(var_symbol(&Var::Cos));
        let mut items: Vec<(u32, Tree)> = Vec::new();
        for s in 0..=1u32 {
            // cos exponent -> coefficient, for the terms with sin^s
            let mut a: BTreeMap<u32, Poly> = BTreeMap::new();
            for (m, c) in p.terms().filter(|(m, _)| m.degree_in(&Var::Sin) == s) {
                a.entry(m.degree_in(&Var::Cos))
                    .or_default()
                    .add_term(part(m, |v| !trig(v)), c.clone());
            }
            if a.is_empty() {
                continue;
            }
            let terms = |map: &BTreeMap<u32, Poly>| map.values().map(Poly::len).sum::<usize>();
            // c^k a = c^(k-2) a - (1 - c^2) c^(k-2) a
            let mut r = a.clone();
            let mut q: BTreeMap<u32, Poly> = BTreeMap::new();
            let top = a.keys().max().copied().unwrap_or(0);
            for k in (2..=top).rev() {
                if let Some(ak) = r.remove(&k) {
                    let lower = r.entry(k - 2).or_default();
                    *lower = &*lower + &ak;
                    let slot = q.entry(k - 2).or_default();
                    *slot = &*slot - &ak;
                }
            }
            r.retain(|_, c| !c.is_zero());
            q.retain(|_, c| !c.is_zero());
            let divided = !q.is_empty() && terms(&r) + terms(&q) < terms(&a);
            let direct = if divided { &r } else { &a };
            for (k, coeff) in direct {
                items.push((
                    s + k,
                    Tree::product(vec![self.tree(coeff), sin().pow(s), cos().pow(*k)]),
                ));
            }
            if divided {
                let mut inner = Poly::zero();
                for (k, coeff) in &q {
                    let m = Monomial::one().with_degree(&Var::Cos, *k);
                    inner += &(coeff * &Poly::from_term(m, crate::poly::int(1)));
                }
                items.push((
                    s + 2,
                    Tree::product(vec![self.tree(&inner), sin().pow(s + 2)]),
                ));
            }
        }
        items.sort_by_key(|(degree, _)| *degree);
        Tree::sum(items.into_iter().map(|(_, t)| t).collect())
    }
}

/// `p` with every parameter cancelled against its reciprocal in each term
/// (`I3 (1/I1) (1/I3)` is `1/I1`; [`Poly`] cancels only the first reciprocal
/// of a term).
fn cancel_reciprocals(p: &Poly) -> Poly {
    let mut out = Poly::zero();
    for (m, c) in p.terms() {
        let mut t = m.clone();
        for (v, e) in m.factors() {
            if let Var::Reciprocal(name) = v {
                let param = Var::Param(name.clone());
                let k = (*e).min(t.degree_in(&param));
                if k > 0 {
                    t = t
                        .with_degree(&param, t.degree_in(&param) - k)
                        .with_degree(v, e - k);
                }
            }
        }
        out.add_term(t, c.clone());
    }
    out
}

/// Whether `p` reads better negated: most of its terms are negative and so
/// is the first in reading order (fewest sin/cos, then fewest velocities),
/// so that `alpha - cos(theta)` and `1 - alpha cos(theta)` are kept, and
/// `-(a - b)` is written for `b - a` only when every term agrees.
pub fn leading_negative(p: &Poly) -> bool {
    let n = p.len();
    let neg = p.terms().filter(|(_, k)| k.is_negative()).count();
    let first = p
        .terms()
        .min_by_key(|(m, _)| (m.degree_where(trig), m.degree_where(dynamic)));
    neg == n || (2 * neg >= n && first.is_some_and(|(_, k)| k.is_negative()))
}

/// The terms of `p` grouped by their part in the variables `pred` selects.
fn group(p: &Poly, pred: impl Fn(&Var) -> bool + Copy) -> BTreeMap<Monomial, Poly> {
    let mut out: BTreeMap<Monomial, Poly> = BTreeMap::new();
    for (m, c) in p.terms() {
        out.entry(part(m, pred))
            .or_default()
            .add_term(m.clone(), c.clone());
    }
    out
}
