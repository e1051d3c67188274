//! The printable form of an expression: a small tree of sums, products,
//! quotients and powers over named symbols, built by [`super::factor`] and
//! written by [`super::text`] and [`super::latex`]; and a printed equation,
//! a symbol named by such a tree ([`Line`]).

use crate::poly::Coeff;
use std::ops::Neg;

/// A named symbol with its two spellings.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Symbol {
    /// As the description language writes it (`theta_dot`, `sin(theta)`, `I1`).
    pub text: String,
    /// As LaTeX writes it (`\dot{\theta}`, `\sin\theta`, `I_{1}`).
    pub latex: String,
    /// Whether the symbol is `sin(theta)` or `cos(theta)`, whose powers LaTeX
    /// writes as `\sin^{2}\theta`.
    pub trig: bool,
}

/// An expression to print.
#[derive(Debug, Clone, PartialEq)]
pub enum Tree {
    /// A number (non-negative: signs are [`Tree::Neg`]).
    Number(Coeff),
    /// A symbol.
    Symbol(Symbol),
    /// `base^exponent`, the exponent at least two.
    Power(Box<Tree>, u32),
    /// A product of at least two factors.
    Product(Vec<Tree>),
    /// A sum of at least two terms, each of them possibly a [`Tree::Neg`].
    Sum(Vec<Tree>),
    /// `numerator / denominator`.
    Quotient(Box<Tree>, Box<Tree>),
    /// `-operand`.
    Neg(Box<Tree>),
    /// The square root.
    Sqrt(Box<Tree>),
}

/// One printed equation, `name = value`.
#[derive(Debug, Clone, PartialEq)]
pub struct Line {
    /// The left-hand side.
    pub name: Symbol,
    /// The right-hand side.
    pub value: Tree,
}

impl Tree {
    /// The number one.
    pub fn one() -> Tree {
        Tree::Number(crate::poly::int(1))
    }

    /// Whether this is the number one.
    pub fn is_one(&self) -> bool {
        matches!(self, Tree::Number(n) if *n == crate::poly::int(1))
    }

    /// The product of `factors`: ones dropped, nested products flattened and
    /// signs moved outwards.
    pub fn product(factors: Vec<Tree>) -> Tree {
        let mut negative = false;
        let mut out = Vec::new();
        for f in factors {
            let f = match f {
                Tree::Neg(inner) => {
                    negative = !negative;
                    *inner
                }
                other => other,
            };
            match f {
                Tree::Product(inner) => out.extend(inner),
                f if f.is_one() => {}
                f => out.push(f),
            }
        }
        // x^a x^b = x^(a+b)
        let mut merged: Vec<Tree> = Vec::new();
        for f in out {
            let (base, e) = match f {
                Tree::Power(base, e) => (*base, e),
                other => (other, 1),
            };
            let same = merged.iter().position(|m| match m {
                Tree::Power(b, _) => **b == base,
                other => *other == base && matches!(base, Tree::Symbol(_)),
            });
            match (same, &base) {
                (Some(i), Tree::Symbol(_)) => {
                    let k = match &merged[i] {
                        Tree::Power(_, k) => *k,
                        _ => 1,
                    };
                    merged[i] = base.pow(k + e);
                }
                _ => merged.push(base.pow(e)),
            }
        }
        let mut out = merged;
        let tree = match out.len() {
            0 => Tree::one(),
            1 => out.pop().unwrap_or_else(Tree::one),
            _ => Tree::Product(out),
        };
        if negative { tree.neg() } else { tree }
    }

    /// The sum of `terms` (one term is itself; none is zero).
    pub fn sum(items: Vec<Tree>) -> Tree {
        // nested sums flattened, a negated sum's terms negated
        let mut terms = Vec::new();
        for item in items {
            match item {
                Tree::Sum(inner) => terms.extend(inner),
                Tree::Neg(inner) => match *inner {
                    Tree::Sum(inner) => terms.extend(inner.into_iter().map(Tree::neg)),
                    other => terms.push(other.neg()),
                },
                other => terms.push(other),
            }
        }
        // a positive term first: `b - a`, not `-a + b`
        if matches!(terms.first(), Some(Tree::Neg(_)))
            && let Some(i) = terms.iter().position(|t| !matches!(t, Tree::Neg(_)))
        {
            let t = terms.remove(i);
            terms.insert(0, t);
        }
        match terms.len() {
            0 => Tree::Number(crate::poly::int(0)),
            1 => terms.pop().unwrap_or_else(Tree::one),
            _ => Tree::Sum(terms),
        }
    }

    /// `numerator / denominator`, or the numerator alone when the denominator is one;
    /// signs moved outwards.
    pub fn quotient(numerator: Tree, denominator: Tree) -> Tree {
        let (negative, numerator) = match numerator {
            Tree::Neg(inner) => (true, *inner),
            other => (false, other),
        };
        let (negative, denominator) = match denominator {
            Tree::Neg(inner) => (!negative, *inner),
            other => (negative, other),
        };
        let tree = if denominator.is_one() {
            numerator
        } else {
            Tree::Quotient(Box::new(numerator), Box::new(denominator))
        };
        if negative { tree.neg() } else { tree }
    }

    /// `self^e` (itself for `e = 1`, one for `e = 0`).
    pub fn pow(self, e: u32) -> Tree {
        match e {
            0 => Tree::one(),
            1 => self,
            _ => Tree::Power(Box::new(self), e),
        }
    }
}

impl Neg for Tree {
    type Output = Tree;

    /// `-self`, cancelling a double negation.
    fn neg(self) -> Tree {
        match self {
            Tree::Neg(inner) => *inner,
            other => Tree::Neg(Box::new(other)),
        }
    }
}
