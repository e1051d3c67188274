//! Sparse multivariate polynomials with exact rational coefficients, kept in
//! the normal form modulo `sin^2(theta) + cos^2(theta) = 1`.
//!
//! Every polynomial is stored with the exponent of `sin(theta)` at most one:
//! `sin^2` is rewritten to `1 - cos^2` as terms are formed. Because the single
//! relation `s^2 + c^2 - 1` is a Groebner basis of its ideal (for any order with
//! `s > c`), this representation is canonical: two polynomials are equal on the
//! circle `s^2 + c^2 = 1` exactly when their normal forms are equal, so
//! [`Poly::is_zero`] is an exact zero test, not a heuristic.

// the coefficients are `coeff`'s, and here too by the paths users know
// (`tt_symbolic::poly::{Coeff, int, ratio}`)
pub use crate::coeff::{Coeff, coeff_to_f64, int, ratio};
use crate::var::Var;
use num_traits::{One, Signed, Zero};
use std::collections::{BTreeMap, BTreeSet};
use std::fmt;
use std::ops::{Add, AddAssign, Mul, Neg, Sub, SubAssign};

/// A product of variables with positive exponents, sorted by variable.
#[derive(Debug, Clone, Default, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Monomial(Vec<(Var, u32)>);

impl Monomial {
    /// The empty product, 1.
    pub fn one() -> Self {
        Monomial(Vec::new())
    }

    /// A single variable.
    pub fn var(v: Var) -> Self {
        Monomial(vec![(v, 1)])
    }

    /// The factors with their exponents.
    pub fn factors(&self) -> &[(Var, u32)] {
        &self.0
    }

    /// Whether this is the empty product.
    pub fn is_one(&self) -> bool {
        self.0.is_empty()
    }

    /// The exponent of `v`.
    pub fn degree_in(&self, v: &Var) -> u32 {
        self.0
            .iter()
            .find(|(w, _)| w == v)
            .map(|(_, e)| *e)
            .unwrap_or(0)
    }

    /// The product of two monomials.
    pub fn mul(&self, other: &Monomial) -> Monomial {
        let mut out = Vec::with_capacity(self.0.len() + other.0.len());
        let (mut i, mut j) = (0, 0);
        while i < self.0.len() && j < other.0.len() {
            match self.0[i].0.cmp(&other.0[j].0) {
                std::cmp::Ordering::Less => {
                    out.push(self.0[i].clone());
                    i += 1;
                }
                std::cmp::Ordering::Greater => {
                    out.push(other.0[j].clone());
                    j += 1;
                }
                std::cmp::Ordering::Equal => {
                    out.push((self.0[i].0.clone(), self.0[i].1 + other.0[j].1));
                    i += 1;
                    j += 1;
                }
            }
        }
        out.extend_from_slice(&self.0[i..]);
        out.extend_from_slice(&other.0[j..]);
        Monomial(out)
    }

    /// This monomial with the exponent of `v` set to `e` (removed when `e = 0`).
    pub fn with_degree(&self, v: &Var, e: u32) -> Monomial {
        let mut out: Vec<(Var, u32)> = self.0.iter().filter(|(w, _)| w != v).cloned().collect();
        if e > 0 {
            out.push((v.clone(), e));
            out.sort_by(|a, b| a.0.cmp(&b.0));
        }
        Monomial(out)
    }

    /// The total degree in the variables for which `pred` holds.
    pub fn degree_where(&self, pred: impl Fn(&Var) -> bool) -> u32 {
        self.0
            .iter()
            .filter(|(v, _)| pred(v))
            .map(|(_, e)| *e)
            .sum()
    }
}

/// A polynomial over the rationals in normal form (see the module docs).
#[derive(Debug, Clone, Default, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Poly {
    terms: BTreeMap<Monomial, Coeff>,
}

impl Poly {
    /// The zero polynomial.
    pub fn zero() -> Self {
        Poly::default()
    }

    /// The constant one.
    pub fn one() -> Self {
        Poly::constant(int(1))
    }

    /// A constant.
    pub fn constant(c: Coeff) -> Self {
        let mut p = Poly::zero();
        p.add_term(Monomial::one(), c);
        p
    }

    /// An integer constant.
    pub fn int(n: i64) -> Self {
        Poly::constant(int(n))
    }

    /// A single variable.
    pub fn var(v: Var) -> Self {
        let mut p = Poly::zero();
        p.add_term(Monomial::var(v), int(1));
        p
    }

    /// A parameter, by name.
    pub fn param(name: &str) -> Self {
        Poly::var(Var::param(name))
    }

    /// The terms, monomial to coefficient, none of them zero.
    pub fn terms(&self) -> impl Iterator<Item = (&Monomial, &Coeff)> {
        self.terms.iter()
    }

    /// The number of terms.
    pub fn len(&self) -> usize {
        self.terms.len()
    }

    /// Whether the polynomial is zero on the circle `sin^2 + cos^2 = 1`: exact.
    ///
    /// ```
    /// use tt_symbolic::{Poly, Var};
    /// let s = Poly::var(Var::Sin);
    /// let c = Poly::var(Var::Cos);
    /// assert!((&(&(&s * &s) + &(&c * &c)) - &Poly::one()).is_zero());
    /// ```
    pub fn is_zero(&self) -> bool {
        self.terms.is_empty()
    }

    /// Whether the polynomial is empty (the same as [`Poly::is_zero`]).
    pub fn is_empty(&self) -> bool {
        self.terms.is_empty()
    }

    /// The constant value, if the polynomial has no variables.
    pub fn as_constant(&self) -> Option<Coeff> {
        match self.terms.len() {
            0 => Some(int(0)),
            1 => self
                .terms
                .iter()
                .next()
                .filter(|(m, _)| m.is_one())
                .map(|(_, c)| c.clone()),
            _ => None,
        }
    }

    /// The variables that occur.
    pub fn vars(&self) -> BTreeSet<Var> {
        self.terms
            .keys()
            .flat_map(|m| m.factors().iter().map(|(v, _)| v.clone()))
            .collect()
    }

    /// Whether `v` occurs.
    pub fn contains(&self, v: &Var) -> bool {
        self.terms.keys().any(|m| m.degree_in(v) > 0)
    }

    /// The largest exponent of `v`.
    pub fn degree_in(&self, v: &Var) -> u32 {
        self.terms.keys().map(|m| m.degree_in(v)).max().unwrap_or(0)
    }

    /// Adds `c * m`, rewriting `sin^2 = 1 - cos^2` so that the normal form holds.
    pub fn add_term(&mut self, m: Monomial, c: Coeff) {
        // the budget's units: a lookup in the map, monomials compared factor by factor
        crate::budget::spend((1 + m.0.len()) * (1 + self.len().ilog2_or_zero()));
        if c.is_zero() {
            return;
        }
        // p * (1/p) = 1
        if let Some((p, e)) = m.factors().iter().find_map(|(v, e)| match v {
            Var::Reciprocal(p) => Some((p.clone(), *e)),
            _ => None,
        }) {
            let param = Var::Param(p.clone());
            let d = m.degree_in(&param);
            if d > 0 {
                let k = d.min(e);
                let reduced = m
                    .with_degree(&param, d - k)
                    .with_degree(&Var::Reciprocal(p), e - k);
                self.add_term(reduced, c);
                return;
            }
        }
        let k = m.degree_in(&Var::Sin);
        if k >= 2 {
            // s^k r = s^(k-2) r - s^(k-2) c^2 r
            let lower = m.with_degree(&Var::Sin, k - 2);
            let cos2 = Monomial(vec![(Var::Cos, 2)]);
            self.add_term(lower.mul(&cos2), -c.clone());
            self.add_term(lower, c);
            return;
        }
        match self.terms.entry(m) {
            std::collections::btree_map::Entry::Vacant(e) => {
                e.insert(c);
            }
            std::collections::btree_map::Entry::Occupied(mut e) => {
                let sum = crate::coeff::add(e.get(), &c);
                if sum.is_zero() {
                    e.remove();
                } else {
                    *e.get_mut() = sum;
                }
            }
        }
    }

    /// Multiplies every coefficient by `c`.
    pub fn scale(&self, c: &Coeff) -> Poly {
        if c.is_zero() {
            return Poly::zero();
        }
        crate::budget::spend(self.len());
        Poly {
            terms: self
                .terms
                .iter()
                .map(|(m, k)| (m.clone(), crate::coeff::mul(k, c)))
                .collect(),
        }
    }

    /// The `n`-th power.
    pub fn pow(&self, n: u32) -> Poly {
        let mut out = Poly::one();
        for _ in 0..n {
            out = &out * self;
        }
        out
    }

    /// The formal partial derivative with respect to `v`, treating
    /// `sin(theta)`, `cos(theta)` and `theta` as independent variables.
    pub fn partial(&self, v: &Var) -> Poly {
        let mut out = Poly::zero();
        for (m, c) in &self.terms {
            let e = m.degree_in(v);
            if e > 0 {
                out.add_term(m.with_degree(v, e - 1), c * int(i64::from(e)));
            }
        }
        out
    }

    /// The derivative with respect to the angle theta, by the chain rule
    /// through `sin(theta)` and `cos(theta)`.
    ///
    /// ```
    /// use tt_symbolic::{Poly, Var};
    /// let s = Poly::var(Var::Sin);
    /// let c = Poly::var(Var::Cos);
    /// // d/dtheta (sin cos) = cos^2 - sin^2 = 2 cos^2 - 1
    /// let d = (&s * &c).d_dtheta();
    /// assert_eq!(d, &(&c * &c).scale(&tt_symbolic::poly::int(2)) - &Poly::one());
    /// ```
    pub fn d_dtheta(&self) -> Poly {
        let s = Poly::var(Var::Sin);
        let c = Poly::var(Var::Cos);
        &(&self.partial(&Var::Theta) + &(&self.partial(&Var::Sin) * &c))
            - &(&self.partial(&Var::Cos) * &s)
    }

    /// Replaces the variable `v` by the polynomial `q`.
    pub fn substitute(&self, v: &Var, q: &Poly) -> Poly {
        if !self.contains(v) {
            return self.clone();
        }
        let mut powers: Vec<Poly> = vec![Poly::one()];
        let mut out = Poly::zero();
        for (m, c) in &self.terms {
            let e = m.degree_in(v) as usize;
            while powers.len() <= e {
                let next = &powers[powers.len() - 1] * q;
                powers.push(next);
            }
            let rest = Poly::from_term(m.with_degree(v, 0), c.clone());
            out += &(&rest * &powers[e]);
        }
        out
    }

    /// A polynomial of a single term.
    pub fn from_term(m: Monomial, c: Coeff) -> Poly {
        let mut p = Poly::zero();
        p.add_term(m, c);
        p
    }

    /// Splits a polynomial that is linear in `unknowns` into their coefficients
    /// and the remainder: `self = sum coeffs[i] * unknowns[i] + rest`.
    ///
    /// Returns `Err(monomial)` with a monomial of degree two or more in the
    /// unknowns when the polynomial is not linear in them.
    pub fn linear_in(&self, unknowns: &[Var]) -> Result<(Vec<Poly>, Poly), Monomial> {
        let mut coeffs = vec![Poly::zero(); unknowns.len()];
        let mut rest = Poly::zero();
        for (m, c) in &self.terms {
            let deg = m.degree_where(|v| unknowns.contains(v));
            match deg {
                0 => rest.add_term(m.clone(), c.clone()),
                1 => {
                    let (i, u) = unknowns
                        .iter()
                        .enumerate()
                        .find(|(_, u)| m.degree_in(u) == 1)
                        .ok_or_else(|| m.clone())?;
                    coeffs[i].add_term(m.with_degree(u, 0), c.clone());
                }
                _ => return Err(m.clone()),
            }
        }
        Ok((coeffs, rest))
    }

    /// Divides by the single term `c * m` where that is exact: returns the
    /// quotient of the divisible terms and the remaining terms, so that
    /// `self = c m quotient + rest`.
    pub fn divide_by_term(&self, m: &Monomial, c: &Coeff) -> (Poly, Poly) {
        let mut quotient = Poly::zero();
        let mut rest = Poly::zero();
        for (t, k) in &self.terms {
            let divisible = m.factors().iter().all(|(v, e)| t.degree_in(v) >= *e);
            if divisible && !c.is_zero() {
                let mut q = t.clone();
                for (v, e) in m.factors() {
                    q = q.with_degree(v, q.degree_in(v) - e);
                }
                quotient.add_term(q, k / c);
            } else {
                rest.add_term(t.clone(), k.clone());
            }
        }
        (quotient, rest)
    }

    /// The reciprocal of a one-term polynomial of parameters (`2/5 m R^2` ->
    /// `5/2 (1/m) (1/R)^2`); `None` for sums or terms with other variables.
    pub fn parameter_reciprocal(&self) -> Option<Poly> {
        let (m, c) = self.as_term()?;
        if c.is_zero() {
            return None;
        }
        let mut out = Poly::constant(c.recip());
        for (v, e) in m.factors() {
            let inv = match v {
                Var::Param(p) => Var::Reciprocal(p.clone()),
                Var::Reciprocal(p) => Var::Param(p.clone()),
                _ => return None,
            };
            out = &out * &Poly::var(inv).pow(*e);
        }
        Some(out)
    }

    /// The single term, if the polynomial has exactly one.
    pub fn as_term(&self) -> Option<(&Monomial, &Coeff)> {
        if self.terms.len() == 1 {
            self.terms.iter().next()
        } else {
            None
        }
    }

    /// Evaluates in floating point, with `env` giving each variable's value.
    pub fn eval(&self, env: &dyn Fn(&Var) -> f64) -> f64 {
        self.terms
            .iter()
            .map(|(m, c)| {
                let mut t = coeff_to_f64(c);
                for (v, e) in m.factors() {
                    t *= env(v).powi(*e as i32);
                }
                t
            })
            .sum()
    }

    /// Groups the terms by the exponent of `v`: `self = sum_k v^k * groups[k]`.
    pub fn collect_in(&self, v: &Var) -> BTreeMap<u32, Poly> {
        let mut out: BTreeMap<u32, Poly> = BTreeMap::new();
        for (m, c) in &self.terms {
            out.entry(m.degree_in(v))
                .or_default()
                .add_term(m.with_degree(v, 0), c.clone());
        }
        out
    }
}

impl Add for &Poly {
    type Output = Poly;
    fn add(self, rhs: &Poly) -> Poly {
        merge(self, rhs, crate::coeff::add)
    }
}

impl Sub for &Poly {
    type Output = Poly;
    fn sub(self, rhs: &Poly) -> Poly {
        merge(self, rhs, crate::coeff::sub)
    }
}

impl AddAssign<&Poly> for Poly {
    /// Adds `rhs` in place, touching only the monomials `rhs` has: a sum
    /// built term by term costs the terms added, not the whole sum each time.
    fn add_assign(&mut self, rhs: &Poly) {
        self.combine(rhs, crate::coeff::add);
    }
}

impl SubAssign<&Poly> for Poly {
    /// Subtracts `rhs` in place (see `+=`).
    fn sub_assign(&mut self, rhs: &Poly) {
        self.combine(rhs, crate::coeff::sub);
    }
}

/// `ilog2`, 0 for 0.
trait Log2 {
    fn ilog2_or_zero(self) -> usize;
}

impl Log2 for usize {
    fn ilog2_or_zero(self) -> usize {
        self.checked_ilog2().unwrap_or(0) as usize
    }
}

impl Poly {
    /// The work of a pass over the terms, in units of the budget: a unit per
    /// term and per factor of its monomial.
    fn weight(&self) -> usize {
        self.terms.keys().map(|m| 1 + m.0.len()).sum()
    }

    /// `self = op(self, rhs)` monomial by monomial, for `op` a sum or a
    /// difference. Both are in normal form, so no term needs rewriting.
    fn combine(&mut self, rhs: &Poly, op: fn(&Coeff, &Coeff) -> Coeff) {
        crate::budget::spend(rhs.weight() * (1 + self.len().ilog2_or_zero()));
        let zero = int(0);
        for (m, c) in &rhs.terms {
            match self.terms.get_mut(m) {
                Some(k) => {
                    let sum = op(k, c);
                    if sum.is_zero() {
                        self.terms.remove(m);
                    } else {
                        *k = sum;
                    }
                }
                None => {
                    self.terms.insert(m.clone(), op(&zero, c));
                }
            }
        }
    }
}

/// `a + b` or `a - b` (`op` combining the coefficients of a monomial both
/// have), by one pass over their sorted terms. Both are in normal form, so
/// each term of the result is too: there is nothing to rewrite, only equal
/// monomials to combine and cancelled terms to drop.
fn merge(a: &Poly, b: &Poly, op: fn(&Coeff, &Coeff) -> Coeff) -> Poly {
    use std::cmp::Ordering;
    crate::budget::spend(a.weight() + b.weight());
    let zero = int(0);
    let mut out: Vec<(Monomial, Coeff)> = Vec::with_capacity(a.len() + b.len());
    let (mut ia, mut ib) = (a.terms.iter().peekable(), b.terms.iter().peekable());
    loop {
        let order = match (ia.peek(), ib.peek()) {
            (Some((ma, _)), Some((mb, _))) => ma.cmp(mb),
            (Some(_), None) => Ordering::Less,
            (None, Some(_)) => Ordering::Greater,
            (None, None) => break,
        };
        match order {
            Ordering::Less => {
                let (m, c) = ia.next().expect("peeked");
                out.push((m.clone(), c.clone()));
            }
            Ordering::Greater => {
                let (m, c) = ib.next().expect("peeked");
                out.push((m.clone(), op(&zero, c)));
            }
            Ordering::Equal => {
                let ((m, ca), (_, cb)) = (ia.next().expect("peeked"), ib.next().expect("peeked"));
                let c = op(ca, cb);
                if !c.is_zero() {
                    out.push((m.clone(), c));
                }
            }
        }
    }
    // sorted and without repeated monomials: the map is built in one pass
    Poly {
        terms: out.into_iter().collect(),
    }
}

impl Sub<Poly> for &Poly {
    type Output = Poly;
    fn sub(self, rhs: Poly) -> Poly {
        self - &rhs
    }
}

impl Add<Poly> for &Poly {
    type Output = Poly;
    fn add(self, rhs: Poly) -> Poly {
        self + &rhs
    }
}

impl Mul for &Poly {
    type Output = Poly;
    fn mul(self, rhs: &Poly) -> Poly {
        let mut out = Poly::zero();
        for (m1, c1) in &self.terms {
            for (m2, c2) in &rhs.terms {
                out.add_term(m1.mul(m2), crate::coeff::mul(c1, c2));
            }
        }
        out
    }
}

impl Neg for &Poly {
    type Output = Poly;
    fn neg(self) -> Poly {
        self.scale(&int(-1))
    }
}

impl fmt::Display for Poly {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.terms.is_empty() {
            return f.write_str("0");
        }
        for (i, (m, c)) in self.terms.iter().enumerate() {
            let neg = c.is_negative();
            let mag = c.abs();
            if i == 0 {
                if neg {
                    f.write_str("-")?;
                }
            } else {
                f.write_str(if neg { " - " } else { " + " })?;
            }
            let unit = mag.is_one();
            if !unit || m.is_one() {
                write!(f, "{mag}")?;
            }
            for (j, (v, e)) in m.factors().iter().enumerate() {
                if j > 0 || !unit {
                    f.write_str("*")?;
                }
                if *e == 1 {
                    write!(f, "{v}")?;
                } else {
                    write!(f, "{v}^{e}")?;
                }
            }
        }
        Ok(())
    }
}

/// A polynomial for a message: its first terms and how many there are.
pub(crate) fn abbreviate(p: &Poly) -> String {
    let text = p.to_string();
    if text.len() <= 160 {
        return text;
    }
    let cut = text
        .char_indices()
        .nth(160)
        .map(|(i, _)| i)
        .unwrap_or(text.len());
    format!("{} ... ({} terms)", &text[..cut], p.len())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn s() -> Poly {
        Poly::var(Var::Sin)
    }
    fn c() -> Poly {
        Poly::var(Var::Cos)
    }

    #[test]
    fn sin_squared_is_rewritten() {
        let p = &s() * &s();
        assert_eq!(p, &Poly::one() - &(&c() * &c()));
        assert!(p.degree_in(&Var::Sin) == 0);
        let p4 = (&s() * &s()).pow(2);
        assert_eq!(p4.degree_in(&Var::Sin), 0);
        // sin^4 = (1 - c^2)^2
        assert_eq!(p4, (&Poly::one() - &(&c() * &c())).pow(2));
    }

    #[test]
    fn pythagoras_vanishes_in_normal_form() {
        let x = Poly::param("x");
        let p = &(&(&s() * &s()) + &(&c() * &c())) * &x;
        assert_eq!(p, x);
        assert!((&p - &Poly::param("x")).is_zero());
    }

    #[test]
    fn partial_and_chain_rule() {
        // d/dtheta cos^3 = -3 cos^2 sin
        let p = c().pow(3);
        let d = p.d_dtheta();
        assert_eq!(d, (&(&c() * &c()) * &s()).scale(&int(-3)));
        // d/dx (x^2 y) = 2 x y
        let x = Poly::param("x");
        let y = Poly::param("y");
        let q = &(&x * &x) * &y;
        assert_eq!(q.partial(&Var::param("x")), (&x * &y).scale(&int(2)));
    }

    #[test]
    fn substitution_expands() {
        let x = Poly::param("x");
        let p = &(&x * &x) + &Poly::int(1);
        let q = p.substitute(&Var::param("x"), &(&Poly::param("y") + &Poly::int(1)));
        let y = Poly::param("y");
        assert_eq!(q, &(&(&y * &y) + &y.scale(&int(2))) + &Poly::int(2));
    }

    #[test]
    fn linear_split_and_its_refusal() {
        let u = Var::NormalForce;
        let x = Poly::param("x");
        let p = &(&x * &Poly::var(u.clone())) + &Poly::int(3);
        let (co, rest) = p.linear_in(std::slice::from_ref(&u)).expect("linear");
        assert_eq!(co[0], x);
        assert_eq!(rest, Poly::int(3));
        let q = &Poly::var(u.clone()) * &Poly::var(u.clone());
        assert!(q.linear_in(&[u]).is_err());
    }

    #[test]
    fn evaluation_matches_the_circle() {
        let p = &(&s() * &s()) + &c();
        let theta: f64 = 0.7;
        let v = p.eval(&|v| match v {
            Var::Sin => theta.sin(),
            Var::Cos => theta.cos(),
            _ => 0.0,
        });
        assert!((v - (theta.sin().powi(2) + theta.cos())).abs() < 1e-15);
    }
}
