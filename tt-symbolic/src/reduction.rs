//! Reductions and limits between two derived bodies, proven exactly: the
//! statement ("alpha = -l / R, R -> 0", "phi_dot = omega3 = nu_y = 0",
//! "a = R, b = R"), and the comparison of every solved unknown, the energy,
//! the Jellett integral and the declared quantities of one body, after the
//! statement, with the other's ([`compare`]).

use std::collections::BTreeMap;
use std::fmt;

use num_traits::Signed;

use crate::aux::{Aux, AuxKind};
use crate::expr::Expr;
use crate::mechanics::{Derivation, DerivedQuantity};
use crate::poly::Poly;
use crate::rational::RationalFn;
use crate::value::Scope;
use crate::var::{Coord, Var};

/// Why a statement cannot be checked. (A reduction that does not hold is not
/// an error: it is a [`Report`] that says so.)
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ReductionError {
    /// The statement does not parse.
    Syntax(String),
    /// A name in the statement that is neither a parameter nor a state
    /// coordinate of the body it must belong to.
    UnknownName {
        /// The name.
        name: String,
        /// What it should have been, and what there is.
        expected: String,
    },
    /// A parameter of the first body is neither given a value nor shared
    /// with the second body.
    Unmapped {
        /// The parameter.
        parameter: String,
        /// The second body's parameters.
        candidates: Vec<String>,
    },
    /// After the statement the bodies have different state coordinates.
    DifferentCoordinates {
        /// The first body's coordinates left by the statement.
        from: Vec<String>,
        /// The second body's.
        to: Vec<String>,
    },
    /// A term of an output grows without bound in the limit.
    Diverges {
        /// The output.
        output: String,
        /// Its order in the small parameter (negative).
        order: i64,
    },
    /// The statement reaches a part of the engine this comparison does not
    /// cover (a square root whose argument depends on the small parameter).
    Unsupported(String),
    /// A body's description does not derive.
    Derivation(String),
}

impl fmt::Display for ReductionError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ReductionError::Syntax(message) => write!(f, "the statement does not parse: {message}"),
            ReductionError::UnknownName { name, expected } => {
                write!(f, "unknown name {name:?} in the statement: {expected}")
            }
            ReductionError::Unmapped {
                parameter,
                candidates,
            } => write!(
                f,
                "the parameter {parameter} of the first body is not given a value by the \
                 statement and is not a parameter of the second body ({}); write \
                 {parameter} = ... or {parameter} -> 0",
                candidates.join(", ")
            ),
            ReductionError::DifferentCoordinates { from, to } => write!(
                f,
                "after the statement the first body has the state coordinates ({}) and the \
                 second ({}); set the extra ones to 0 in the statement (phi_dot = 0, ...)",
                from.join(", "),
                to.join(", ")
            ),
            ReductionError::Diverges { output, order } => write!(
                f,
                "the limit does not exist: {output} grows like (small parameter)^{order}"
            ),
            ReductionError::Unsupported(message) => f.write_str(message),
            ReductionError::Derivation(message) => write!(f, "a body does not derive: {message}"),
        }
    }
}

impl std::error::Error for ReductionError {}

/// A parsed statement: parameter values, state coordinates set to 0, and the
/// small parameter.
#[derive(Debug, Clone, PartialEq)]
pub struct Statement {
    /// `parameter = expression` of the first body (the expression in the
    /// second body's parameters and the small parameter).
    pub values: Vec<(String, Expr)>,
    /// The first body's state coordinates set to 0.
    pub zero: Vec<String>,
    /// The parameter that tends to 0, if any.
    pub small: Option<String>,
}

/// Splits `text` at the commas outside parentheses.
fn items(text: &str) -> Vec<&str> {
    let mut out = Vec::new();
    let (mut depth, mut start) = (0i32, 0);
    for (i, ch) in text.char_indices() {
        match ch {
            '(' => depth += 1,
            ')' => depth -= 1,
            ',' if depth == 0 => {
                out.push(&text[start..i]);
                start = i + 1;
            }
            _ => {}
        }
    }
    out.push(&text[start..]);
    out
}

/// Whether `name` is an identifier.
fn is_name(name: &str) -> bool {
    let mut chars = name.chars();
    chars
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

impl Statement {
    /// Parses a statement: comma-separated items, each `NAME -> 0` (the small
    /// parameter, at most one), `NAME = EXPRESSION`, or a chain
    /// `NAME = NAME = ... = EXPRESSION` giving several names one value.
    ///
    /// ```
    /// use tt_symbolic::reduction::Statement;
    /// let s = Statement::parse("alpha = -l / R, R -> 0").unwrap();
    /// assert_eq!(s.small.as_deref(), Some("R"));
    /// assert_eq!(s.values[0].0, "alpha");
    /// let planar = Statement::parse("phi_dot = omega3 = nu_y = 0").unwrap();
    /// assert_eq!(planar.values.len(), 3);
    /// assert!(Statement::parse("R -> 1").is_err());
    /// ```
    pub fn parse(text: &str) -> Result<Statement, ReductionError> {
        let mut statement = Statement {
            values: Vec::new(),
            zero: Vec::new(),
            small: None,
        };
        if text.trim().is_empty() {
            return Ok(statement);
        }
        for item in items(text) {
            let item = item.trim();
            if let Some((name, target)) = item.split_once("->") {
                let name = name.trim();
                if !is_name(name) {
                    return Err(ReductionError::Syntax(format!(
                        "{item:?}: a limit is NAME -> 0"
                    )));
                }
                if target.trim() != "0" {
                    return Err(ReductionError::Syntax(format!(
                        "{item:?}: only limits to 0 are supported (write the parameter so that it tends to 0)"
                    )));
                }
                if let Some(first) = &statement.small {
                    return Err(ReductionError::Syntax(format!(
                        "two small parameters, {first} and {name}: state one limit"
                    )));
                }
                statement.small = Some(name.to_string());
                continue;
            }
            let parts: Vec<&str> = item.split('=').map(str::trim).collect();
            if parts.len() < 2 {
                return Err(ReductionError::Syntax(format!(
                    "{item:?}: expected NAME = EXPRESSION or NAME -> 0"
                )));
            }
            let (value, names) = parts.split_last().expect("two parts at least");
            let expr =
                Expr::parse(value).map_err(|e| ReductionError::Syntax(format!("{item:?}: {e}")))?;
            for name in names {
                if !is_name(name) {
                    return Err(ReductionError::Syntax(format!(
                        "{item:?}: {name:?} is not a name"
                    )));
                }
                if statement.values.iter().any(|(n, _)| n == name) {
                    return Err(ReductionError::Syntax(format!("{name} is given twice")));
                }
                statement.values.push((name.to_string(), expr.clone()));
            }
        }
        Ok(statement)
    }
}

/// One output compared.
#[derive(Debug, Clone, PartialEq)]
pub struct Comparison {
    /// The output (`theta_ddot`, `g_n`, `energy`, `jellett`, a declared quantity).
    pub name: String,
    /// Whether the second body has it: `false` for an output of the first body
    /// that the reduction drops, which must then vanish (the reduced set is
    /// invariant).
    pub shared: bool,
    /// Whether the limit equals the second body's output (or vanishes).
    pub holds: bool,
    /// The order of the error in the small parameter (`Some(1)`: O(R));
    /// `None` where there is no small parameter or the error is identically 0.
    pub order: Option<i64>,
    /// Where it does not hold: the difference of the limit and the second
    /// body's output.
    pub difference: Option<String>,
}

/// What [`compare`] found.
#[derive(Debug, Clone, PartialEq)]
pub struct Report {
    /// The small parameter, if the statement has one.
    pub small: Option<String>,
    /// Every output compared, in order: the unknowns, the energy, the Jellett
    /// integral, the declared quantities.
    pub comparisons: Vec<Comparison>,
}

impl Report {
    /// Whether every comparison holds.
    pub fn holds(&self) -> bool {
        self.comparisons.iter().all(|c| c.holds)
    }

    /// The order of the error: the lowest order over the outputs whose error
    /// is not identically 0 (`None` if every output agrees exactly).
    pub fn order(&self) -> Option<i64> {
        self.comparisons.iter().filter_map(|c| c.order).min()
    }

    /// The comparison of `name`.
    pub fn get(&self, name: &str) -> Option<&Comparison> {
        self.comparisons.iter().find(|c| c.name == name)
    }

    /// The comparisons that do not hold.
    pub fn failures(&self) -> impl Iterator<Item = &Comparison> {
        self.comparisons.iter().filter(|c| !c.holds)
    }
}

impl fmt::Display for Report {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let small = self.small.as_deref().unwrap_or("the small parameter");
        let power = |k: i64| {
            if k == 1 {
                format!("O({small})")
            } else {
                format!("O({small}^{k})")
            }
        };
        if !self.holds() {
            let n = self.failures().count();
            let all = self.comparisons.len();
            writeln!(
                f,
                "the reduction does NOT hold: {n} of {all} outputs differ"
            )?;
        } else {
            match self.order() {
                Some(k) => writeln!(f, "the reduction holds; the error is {}", power(k))?,
                None => writeln!(f, "the reduction holds exactly")?,
            }
        }
        for c in &self.comparisons {
            let what = if c.shared {
                ""
            } else {
                " (dropped: must vanish)"
            };
            if c.holds {
                let order = c.order.map_or("exact".to_string(), power);
                writeln!(f, "  ok   {}{what}: {order}", c.name)?;
            } else {
                let d = c.difference.as_deref().unwrap_or("?");
                writeln!(f, "  FAIL {}{what}: limit - expected = {d}", c.name)?;
            }
        }
        Ok(())
    }
}

/// The Laurent orders of `p` in the parameter `r` (its reciprocal counting
/// -1): exponent to coefficient.
fn orders(p: &Poly, r: &str) -> BTreeMap<i64, Poly> {
    let (param, reciprocal) = (Var::param(r), Var::Reciprocal(r.into()));
    let mut out: BTreeMap<i64, Poly> = BTreeMap::new();
    for (m, c) in p.terms() {
        let k = i64::from(m.degree_in(&param)) - i64::from(m.degree_in(&reciprocal));
        let rest = m.with_degree(&param, 0).with_degree(&reciprocal, 0);
        let slot = out.entry(k).or_default();
        *slot = &*slot + &Poly::from_term(rest, c.clone());
    }
    out.retain(|_, p| !p.is_zero());
    out
}

/// The lowest order of `f` in `r` and its coefficient; `None` if `f` is 0.
fn leading(f: &RationalFn, r: &str) -> Option<(i64, RationalFn)> {
    let num = orders(&f.num, r);
    let den = orders(&f.den, r);
    let (nk, np) = num.into_iter().next()?;
    let (dk, dp) = den.into_iter().next()?;
    Some((nk - dk, RationalFn::new(np, dp)))
}

/// A short text of `f` (cut after 300 characters).
fn shown(f: &RationalFn) -> String {
    let text = if f.den == Poly::one() {
        f.num.to_string()
    } else {
        format!("({}) / ({})", f.num, f.den)
    };
    if text.len() > 300 {
        let cut: String = text.chars().take(300).collect();
        format!("{cut}...")
    } else {
        text
    }
}

/// The positive square root of `p` where it is `m^2` or `m^2 sin(theta)^2`
/// for a monomial `m` of parameters (positive) with a positive coefficient:
/// sin(theta) >= 0 for theta in [0, pi]. (The normal form writes sin^2 as
/// 1 - cos^2, so the second is recognised by its value at cos = 0.)
fn positive_sqrt(p: &Poly) -> Option<Poly> {
    if let Some(root) = monomial_sqrt(p) {
        return Some(root);
    }
    let at_cos_zero = RationalFn::substitute(p, &|v| {
        (*v == Var::Cos).then(|| RationalFn::poly(Poly::zero()))
    });
    let root = &monomial_sqrt(&at_cos_zero.num)? * &Poly::var(Var::Sin);
    (&root * &root == *p).then_some(root)
}

/// The square root of `p` where it is a monomial with a positive perfect
/// square coefficient and even exponents of parameters (positive).
fn monomial_sqrt(p: &Poly) -> Option<Poly> {
    let mut terms = p.terms();
    let (m, c) = terms.next()?;
    if terms.next().is_some() || c.is_negative() {
        return None;
    }
    let (num, den) = (c.numer(), c.denom());
    let (rn, rd) = (num.sqrt(), den.sqrt());
    if &(&rn * &rn) != num || &(&rd * &rd) != den {
        return None;
    }
    let mut root = Poly::constant(crate::poly::Coeff::new(rn, rd));
    for (v, e) in m.factors() {
        let allowed = matches!(v, Var::Param(_) | Var::Reciprocal(_));
        if !allowed || e % 2 != 0 {
            return None;
        }
        for _ in 0..e / 2 {
            root = &root * &Poly::var(v.clone());
        }
    }
    Some(root)
}

/// The body after the statement: how its variables are replaced.
struct Replacement {
    /// Parameter name to its value.
    params: BTreeMap<String, Poly>,
    /// The coordinates set to 0.
    zero: Vec<Coord>,
    /// Auxiliary index to its value, where its argument became a perfect square.
    aux: BTreeMap<u16, RationalFn>,
    /// Auxiliary index to why it cannot be eliminated.
    blocked: BTreeMap<u16, String>,
}

impl Replacement {
    fn value(&self, v: &Var) -> Option<RationalFn> {
        match v {
            Var::Param(p) => self.params.get(&**p).cloned().map(RationalFn::poly),
            Var::Reciprocal(p) => self.params.get(&**p).map(reciprocal),
            Var::State(c) if self.zero.contains(c) => Some(RationalFn::poly(Poly::zero())),
            Var::Aux(k) => self.aux.get(k).cloned(),
            _ => None,
        }
    }

    fn apply(&self, f: &RationalFn) -> RationalFn {
        let map = |v: &Var| self.value(v);
        let num = substitute(&f.num, &map);
        let den = substitute(&f.den, &map);
        RationalFn::new(&num.num * &den.den, &num.den * &den.num)
    }
}

/// `1 / value`, a polynomial where `value` is a one-term polynomial of
/// parameters (their reciprocals are variables of the normal form).
fn reciprocal(value: &Poly) -> RationalFn {
    match value.parameter_reciprocal() {
        Some(r) => RationalFn::poly(r),
        None => RationalFn::new(Poly::one(), value.clone()),
    }
}

/// `p` with the variables `map` gives replaced: as a polynomial where every
/// replacement is one (fast), else term by term over the product of the
/// distinct denominators.
fn substitute(p: &Poly, map: &dyn Fn(&Var) -> Option<RationalFn>) -> RationalFn {
    let polynomial = p
        .vars()
        .iter()
        .all(|v| map(v).is_none_or(|r| r.den == Poly::one()));
    if polynomial {
        return RationalFn::substitute(p, map);
    }
    // each variable's replacement num / den; a term's denominator is a
    // product of powers of the distinct dens: collect the largest power of
    // each, and write every term over that common denominator
    let vars: Vec<Var> = p.vars().into_iter().collect();
    let values: Vec<(Var, RationalFn)> = vars
        .iter()
        .map(|v| {
            (
                v.clone(),
                map(v).unwrap_or_else(|| RationalFn::poly(Poly::var(v.clone()))),
            )
        })
        .collect();
    let mut power: BTreeMap<usize, u32> = BTreeMap::new();
    for (m, _) in p.terms() {
        for (i, (v, _)) in values.iter().enumerate() {
            let e = m.degree_in(v);
            let slot = power.entry(i).or_default();
            *slot = (*slot).max(e);
        }
    }
    let mut den = Poly::one();
    for (&i, &e) in &power {
        if values[i].1.den != Poly::one() {
            den = &den * &values[i].1.den.pow(e);
        }
    }
    let mut num = Poly::zero();
    for (m, c) in p.terms() {
        let mut term = Poly::constant(c.clone());
        for (i, (v, value)) in values.iter().enumerate() {
            let e = m.degree_in(v);
            term = &term * &value.num.pow(e);
            if value.den != Poly::one() {
                term = &term * &value.den.pow(power[&i] - e);
            }
        }
        num += &term;
    }
    RationalFn::new(num, den)
}

/// A state coordinate by name.
fn coord(name: &str) -> Option<Coord> {
    [
        Coord::ThetaDot,
        Coord::PhiDot,
        Coord::Omega3,
        Coord::NuX,
        Coord::NuY,
    ]
    .into_iter()
    .find(|c| c.name() == name)
}

/// Builds the replacement of `statement` from the first body `from` to the
/// second `to`.
fn replacement(
    statement: &Statement,
    from: &Derivation,
    to: &Derivation,
) -> Result<Replacement, ReductionError> {
    let from_params = &from.model.params;
    let to_params = &to.model.params;
    if let Some(small) = &statement.small
        && !from_params.contains(small)
    {
        return Err(ReductionError::UnknownName {
            name: small.clone(),
            expected: format!(
                "the small parameter must be a parameter of the first body ({})",
                from_params.join(", ")
            ),
        });
    }
    // the symbols a value may use: the second body's parameters and the small one
    let mut scope_params: Vec<String> = to_params.clone();
    if let Some(small) = &statement.small
        && !scope_params.contains(small)
    {
        scope_params.push(small.clone());
    }
    let scope = Scope {
        params: &scope_params,
        body: &to.model.name,
        extra: &[],
        roots: None,
    };
    let mut params = BTreeMap::new();
    let mut zero = Vec::new();
    for (name, expr) in &statement.values {
        if from_params.contains(name) {
            let value = scope
                .scalar(expr, name)
                .map_err(|e| ReductionError::UnknownName {
                    name: expr.to_string(),
                    expected: format!(
                        "the value of {name} may use the second body's parameters ({}) and the \
                     small parameter: {}",
                        to_params.join(", "),
                        e.message
                    ),
                })?;
            params.insert(name.clone(), value);
        } else if let Some(c) = coord(name).filter(|c| from.coords.contains(c)) {
            if expr.to_string() != "0" {
                return Err(ReductionError::Syntax(format!(
                    "the state coordinate {name} can only be set to 0"
                )));
            }
            zero.push(c);
        } else {
            let coords: Vec<&str> = from.coords.iter().map(|c| c.name()).collect();
            return Err(ReductionError::UnknownName {
                name: name.clone(),
                expected: format!(
                    "not a parameter ({}) or a state coordinate ({}) of the first body",
                    from_params.join(", "),
                    coords.join(", ")
                ),
            });
        }
    }
    for p in from_params {
        let given = params.contains_key(p) || statement.small.as_ref() == Some(p);
        if !given && !to_params.contains(p) {
            return Err(ReductionError::Unmapped {
                parameter: p.clone(),
                candidates: to_params.clone(),
            });
        }
    }
    let left: Vec<String> = from
        .coords
        .iter()
        .filter(|c| !zero.contains(c))
        .map(|c| c.name().to_string())
        .collect();
    let theirs: Vec<String> = to.coords.iter().map(|c| c.name().to_string()).collect();
    if left != theirs {
        return Err(ReductionError::DifferentCoordinates {
            from: left,
            to: theirs,
        });
    }
    let mut replacement = Replacement {
        params,
        zero,
        aux: BTreeMap::new(),
        blocked: BTreeMap::new(),
    };
    auxiliaries(&mut replacement, &from.model.aux, statement);
    Ok(replacement)
}

/// Eliminates the first body's auxiliaries (square roots, quotients) whose
/// argument becomes a perfect square (or a monomial) after the statement;
/// the others are recorded as blocked, an error only for an output that uses
/// them.
fn auxiliaries(replacement: &mut Replacement, aux: &[Aux], statement: &Statement) {
    let mut k = 0;
    while k < aux.len() {
        let base = replacement.apply(&RationalFn::poly(aux[k].base.clone()));
        let polynomial = (base.den == Poly::one()).then_some(&base.num);
        let untouched = base.num == aux[k].base && base.den == Poly::one();
        let block = |replacement: &mut Replacement, k: usize| {
            replacement
                .blocked
                .insert(k as u16, unsupported(&aux[k], statement));
        };
        if untouched
            && statement
                .small
                .as_ref()
                .is_none_or(|s| !aux[k].base.contains(&Var::param(s)))
        {
            // the statement does not reach it: it stays as it is, and the
            // zero tests reduce it with its relation
            replacement.blocked.insert(
                k as u16,
                format!(
                    "the first body's {} is left by the statement, and the exact comparison \
                     compares only bodies without square roots or quotients left; compare \
                     numerically",
                    aux[k].meaning
                ),
            );
            k += 1;
            continue;
        }
        match aux[k].kind {
            AuxKind::Sqrt => {
                let Some(root) = polynomial.and_then(positive_sqrt) else {
                    block(replacement, k);
                    if aux.get(k + 1).is_some_and(|a| a.kind == AuxKind::InvSqrt) {
                        block(replacement, k + 1);
                        k += 1;
                    }
                    k += 1;
                    continue;
                };
                replacement
                    .aux
                    .insert(k as u16, RationalFn::poly(root.clone()));
                if aux.get(k + 1).is_some_and(|a| a.kind == AuxKind::InvSqrt) {
                    replacement.aux.insert(k as u16 + 1, reciprocal(&root));
                    k += 1;
                }
            }
            AuxKind::InvSqrt => match polynomial.and_then(positive_sqrt) {
                Some(root) => {
                    replacement.aux.insert(k as u16, reciprocal(&root));
                }
                None => block(replacement, k),
            },
            AuxKind::Inverse => {
                if base.num.is_zero() {
                    block(replacement, k);
                } else if base.den == Poly::one() {
                    replacement.aux.insert(k as u16, reciprocal(&base.num));
                } else {
                    replacement
                        .aux
                        .insert(k as u16, RationalFn::new(base.den, base.num));
                }
            }
        }
        k += 1;
    }
}

/// Why auxiliary `aux` cannot be eliminated.
fn unsupported(aux: &Aux, statement: &Statement) -> String {
    let small = match &statement.small {
        Some(s) if aux.base.contains(&Var::param(s)) => {
            format!(", and its argument depends on the small parameter {s}")
        }
        _ => String::new(),
    };
    format!(
        "the first body's {} ({}) is not a perfect square after the statement{small}: \
         the exact comparison cannot take its root; compare numerically \
         (tt_model::limit::verify_numerically)",
        aux.meaning, aux.base
    )
}

/// The auxiliaries `f` uses.
fn aux_used(f: &RationalFn) -> Vec<u16> {
    f.num
        .vars()
        .into_iter()
        .chain(f.den.vars())
        .filter_map(|v| match v {
            Var::Aux(k) => Some(k),
            _ => None,
        })
        .collect()
}

/// Compares one output: `mine` of the first body (after the replacement)
/// with `theirs` of the second (`None`: it must vanish).
fn compare_one(
    name: &str,
    mine: &RationalFn,
    theirs: Option<&RationalFn>,
    replacement: &Replacement,
    small: Option<&str>,
) -> Result<Comparison, ReductionError> {
    let zero = RationalFn::poly(Poly::zero());
    let expected = theirs.unwrap_or(&zero);
    if let Some(k) = aux_used(mine)
        .into_iter()
        .find(|k| replacement.blocked.contains_key(k))
    {
        return Err(ReductionError::Unsupported(format!(
            "{name}: {}",
            replacement.blocked[&k]
        )));
    }
    if !aux_used(expected).is_empty() {
        return Err(ReductionError::Unsupported(format!(
            "{name}: the second body's {name} has square roots or quotients (or Coulomb \
             friction); the exact comparison covers second bodies without them; compare \
             numerically (tt_model::limit::verify_numerically)"
        )));
    }
    let replaced = replacement.apply(mine);
    let (limit, order) = match small {
        None => (replaced.clone(), None),
        Some(r) => {
            let limit = match leading(&replaced, r) {
                None => zero.clone(),
                Some((k, _)) if k > 0 => zero.clone(),
                Some((0, coefficient)) => coefficient,
                Some((k, _)) => {
                    return Err(ReductionError::Diverges {
                        output: name.to_string(),
                        order: k,
                    });
                }
            };
            let order = leading(&replaced.sub(expected), r).map(|(k, _)| k);
            (limit, order)
        }
    };
    let difference = limit.sub(expected);
    let holds = difference.is_zero();
    let order = if small.is_none() || !holds {
        None
    } else {
        order
    };
    Ok(Comparison {
        name: name.to_string(),
        shared: theirs.is_some(),
        holds,
        order,
        difference: (!holds).then(|| shown(&difference)),
    })
}

/// Compares the first body `from`, after `statement`, with the second `to`:
/// every solved unknown of `to` (and those of `from` that the statement
/// drops, which must vanish), the energy, the Jellett integral where both
/// have one, and every declared quantity both have (by name).
pub fn compare(
    statement: &Statement,
    (from, from_quantities): (&Derivation, &[DerivedQuantity]),
    (to, to_quantities): (&Derivation, &[DerivedQuantity]),
) -> Result<Report, ReductionError> {
    let replacement = replacement(statement, from, to)?;
    let small = statement.small.as_deref();
    let mut comparisons = Vec::new();
    // over one common denominator (the product of the blocks'
    // determinants): cheap, where the explicit rational functions of bodies
    // with many blocks are not
    let over = |d: &Derivation| {
        let (nums, den) = d.solution.over_common_denominator();
        nums.into_iter()
            .map(|n| RationalFn::new(n, den.clone()))
            .collect::<Vec<_>>()
    };
    let mine = over(from);
    let theirs = over(to);
    for (u, f) in from.solution.unknowns.iter().zip(&mine) {
        let expected = to
            .solution
            .unknowns
            .iter()
            .position(|w| w == u)
            .map(|i| &theirs[i]);
        comparisons.push(compare_one(
            &u.to_string(),
            f,
            expected,
            &replacement,
            small,
        )?);
    }
    for u in &to.solution.unknowns {
        if !from.solution.unknowns.contains(u) {
            return Err(ReductionError::DifferentCoordinates {
                from: from
                    .solution
                    .unknowns
                    .iter()
                    .map(|v| v.to_string())
                    .collect(),
                to: to.solution.unknowns.iter().map(|v| v.to_string()).collect(),
            });
        }
    }
    let poly = |p: &Poly| RationalFn::poly(p.clone());
    comparisons.push(compare_one(
        "energy",
        &poly(&from.energy),
        Some(&poly(&to.energy)),
        &replacement,
        small,
    )?);
    if let (Some(a), Some(b)) = (&from.jellett, &to.jellett) {
        comparisons.push(compare_one(
            "jellett",
            &poly(a),
            Some(&poly(b)),
            &replacement,
            small,
        )?);
    }
    for q in from_quantities {
        if let Some(other) = to_quantities.iter().find(|o| o.name == q.name) {
            comparisons.push(compare_one(
                &q.name,
                &poly(&q.value),
                Some(&poly(&other.value)),
                &replacement,
                small,
            )?);
        }
    }
    Ok(Report {
        small: statement.small.clone(),
        comparisons,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn statements() {
        let s = Statement::parse(" a = b = R ,h = -alpha*R").unwrap();
        assert_eq!(s.values.len(), 3);
        assert_eq!(s.small, None);
        assert_eq!(s.values[2].1.to_string(), "-alpha*R");
        for bad in [
            "R -> 0, l -> 0",
            "= 1",
            "alpha",
            "x y = 1",
            "a = 1, a = 2",
            "a = (1",
        ] {
            assert!(Statement::parse(bad).is_err(), "{bad}");
        }
        assert_eq!(Statement::parse("").unwrap().values.len(), 0);
    }

    #[test]
    fn perfect_squares() {
        let r = Poly::param("R");
        let s = Poly::var(Var::Sin);
        let square = &(&(&r * &r) * &(&s * &s)) * &Poly::constant(crate::poly::int(4));
        assert_eq!(
            positive_sqrt(&square),
            Some(&(&r * &s) * &Poly::constant(crate::poly::int(2)))
        );
        assert_eq!(positive_sqrt(&(&r * &r)), Some(r.clone()));
        assert_eq!(positive_sqrt(&r), None);
        assert_eq!(positive_sqrt(&(-&(&r * &r))), None);
        let c = Poly::var(Var::Cos);
        assert_eq!(positive_sqrt(&(&c * &c)), None); // cos(theta) has no sign
    }

    #[test]
    fn an_output_the_second_body_lacks_must_vanish() {
        // the bodies of this crate keep their planar motions invariant (their
        // dropped rates vanish), so the check is exercised here directly
        let replacement = Replacement {
            params: BTreeMap::new(),
            zero: vec![Coord::PhiDot],
            aux: BTreeMap::new(),
            blocked: BTreeMap::new(),
        };
        let rate = RationalFn::poly(&Poly::var(Var::State(Coord::NuX)) * &Poly::param("mu"));
        let c = compare_one("nu_y_dot", &rate, None, &replacement, None).unwrap();
        assert!(!c.shared && !c.holds, "{c:?}");
        assert_eq!(c.difference.as_deref(), Some("nu_x*mu"));
        // one that vanishes on the reduced set holds
        let vanishing = RationalFn::poly(Poly::var(Var::State(Coord::PhiDot)));
        let c = compare_one("phi_ddot", &vanishing, None, &replacement, None).unwrap();
        assert!(c.holds, "{c:?}");
    }

    #[test]
    fn laurent_orders() {
        // alpha R + R^2 with alpha = -l / R: -l + R^2
        let p = &(&Poly::param("l") * &Poly::var(Var::Reciprocal("R".into()))) + &Poly::param("R");
        let o = orders(&p, "R");
        assert_eq!(o.keys().copied().collect::<Vec<_>>(), vec![-1, 1]);
    }
}
