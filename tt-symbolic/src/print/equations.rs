//! [`Equations`]: the solved unknowns, the definitions they use and the
//! body's functions, as printable lines.

use num_traits::Zero;

use super::factor::{Factorer, content, divide_out};
use super::names::{aux_symbol, latex_name, var_symbol, vector_rate_symbol};
use super::tree::{Line, Symbol, Tree};
use crate::aux::{Aux, AuxKind};
use crate::mechanics::{Derivation, DerivedQuantity};
use crate::poly::{Monomial, Poly};
use crate::solve::{Block, Solution};
use crate::var::Var;
use crate::vector_form::VectorForm;

/// A body's derived equations, ready to print.
#[derive(Debug, Clone, PartialEq)]
pub struct Equations {
    /// The square roots, quotients and shared determinants the other lines use.
    pub definitions: Vec<Line>,
    /// Every unknown (the highest derivatives, g_n, a rolling body's contact
    /// force), in an order where each uses only the definitions and the
    /// unknowns before it.
    pub unknowns: Vec<Line>,
    /// The energy, the Jellett integral where the body has it, and the
    /// declared quantities.
    pub functions: Vec<Line>,
}

fn named(text: &str, latex: &str) -> Symbol {
    Symbol {
        text: text.to_string(),
        latex: latex.to_string(),
        trig: false,
    }
}

/// Whether the monomial has only parameters.
fn parametric(m: &Monomial) -> bool {
    m.factors().iter().all(|(v, _)| v.is_parameter())
}

/// The product of parameters that clears every reciprocal parameter of `polys`
/// (`I1^2` for terms in `1/I1^2`).
fn clearing(polys: &[&Poly]) -> Poly {
    let mut out = Poly::one();
    let mut seen: Vec<std::sync::Arc<str>> = Vec::new();
    for p in polys {
        for v in p.vars() {
            if let Var::Reciprocal(name) = &v {
                if seen.contains(name) {
                    continue;
                }
                seen.push(name.clone());
                let e = polys.iter().map(|q| q.degree_in(&v)).max().unwrap_or(0);
                out = &out * &Poly::var(Var::Param(name.clone())).pow(e);
            }
        }
    }
    out
}

/// `num / den` as a tree: a denominator of parameters alone is distributed
/// over the terms (`mu g_n nu_x / (m I1) (...)`), any other shares no
/// common factor with the numerator, and neither has reciprocal parameters.
fn quotient(f: &Factorer, num: &Poly, den: &Poly) -> Tree {
    let clear = clearing(&[num, den]);
    let (num, den) = (&(num * &clear), &(den * &clear));
    if den.as_term().is_some_and(|(m, _)| parametric(m))
        && let Some(r) = den.parameter_reciprocal()
    {
        return f.tree(&(num * &r));
    }
    let (_, mn) = content(num);
    let (cd, md) = content(den);
    let mut common = Monomial::one();
    for (v, e) in md.factors() {
        let k = (*e).min(mn.degree_in(v));
        if k > 0 {
            common = common.mul(&Monomial::var(v.clone()).with_degree(v, k));
        }
    }
    let mut num = divide_out(num, &cd, &common);
    let mut den = divide_out(den, &cd, &common);
    let negative = den
        .terms()
        .filter(|(_, c)| num_traits::Signed::is_negative(*c))
        .count()
        * 2
        > den.len();
    if negative {
        num = -&num;
        den = -&den;
    }
    if let Some(c) = den.as_constant()
        && !c.is_zero()
    {
        return f.tree(&num.scale(&c.recip()));
    }
    Tree::quotient(f.tree(&num), f.tree(&den))
}

/// `u x v` of vectors given by their components (`None`: zero).
fn cross(u: &[Option<Tree>], v: &[Option<Tree>]) -> Vec<Tree> {
    let term = |i: usize, j: usize| match (&u[i], &v[j]) {
        (Some(a), Some(b)) => Some(Tree::product(vec![a.clone(), b.clone()])),
        _ => None,
    };
    (0..3)
        .map(|k| {
            let (i, j) = ((k + 1) % 3, (k + 2) % 3);
            let terms: Vec<Tree> = [term(i, j), term(j, i).map(|t| -t)]
                .into_iter()
                .flatten()
                .collect();
            Tree::sum(terms)
        })
        .collect()
}

fn unknown(u: &Var) -> Poly {
    Poly::var(u.clone())
}

fn is_force(v: &Var) -> bool {
    matches!(v, Var::NormalForce | Var::ContactForce(_))
}

/// The order in which a block's unknowns are printed: those given by
/// Cramer's rule (the forces), then each highest derivative with the
/// equation that gives it from the ones before (`None`: Cramer's rule).
fn plan(block: &Block, unknowns: &[Var]) -> Vec<(usize, Option<usize>)> {
    let n = block.unknowns.len();
    let mut known: Vec<bool> = (0..n)
        .map(|j| is_force(&unknowns[block.unknowns[j]]))
        .collect();
    if !known.iter().any(|k| *k) {
        return (0..n).map(|j| (j, None)).collect();
    }
    let mut order: Vec<(usize, Option<usize>)> =
        (0..n).filter(|&j| known[j]).map(|j| (j, None)).collect();
    let mut used = vec![false; n];
    loop {
        let mut best: Option<(usize, usize, (bool, usize, usize))> = None;
        for j in (0..n).filter(|&j| !known[j]) {
            for i in (0..n).filter(|&i| !used[i]) {
                let alone = (0..n).all(|k| k == j || known[k] || block.matrix[i][k].is_zero());
                if !alone || block.matrix[i][j].is_zero() {
                    continue;
                }
                // a coefficient of parameters alone never vanishes
                let coefficient = &block.matrix[i][j];
                let cost = (
                    !coefficient.as_term().is_some_and(|(m, _)| parametric(m)),
                    coefficient.len(),
                    block.rhs[i].len(),
                );
                if best.is_none_or(|(_, _, c)| cost < c) {
                    best = Some((j, i, cost));
                }
            }
        }
        match best {
            Some((j, i, _)) => {
                known[j] = true;
                used[i] = true;
                order.push((j, Some(i)));
            }
            None => break,
        }
    }
    order.extend((0..n).filter(|&j| !known[j]).map(|j| (j, None)));
    order
}

/// Every unknown of `sol`, block by block; a determinant shared by several
/// goes to `definitions`, and every polynomial printed to `used`.
fn solved(
    f: &Factorer,
    sol: &Solution,
    definitions: &mut Vec<Line>,
    used: &mut Vec<Poly>,
) -> Vec<Line> {
    let mut unknowns = Vec::new();
    for (b, block) in sol.blocks.iter().enumerate() {
        let order = plan(block, &sol.unknowns);
        let cramer = order.iter().filter(|(_, eq)| eq.is_none()).count();
        // a shared determinant is named, written with its leading term positive
        let det_sign = if super::factor::leading_negative(&block.det) {
            -&Poly::one()
        } else {
            Poly::one()
        };
        // the determinant and the numerators over it without reciprocal parameters
        let det_sign = &det_sign * &clearing(&[&block.det]);
        let system = (cramer > 0 && super::system::is_long(block)).then(|| {
            let system = super::system::System::new(f, block, b + 1);
            used.extend(super::system::polynomials(block).cloned());
            unknowns.extend(system.lines.iter().cloned());
            system
        });
        let det_name = (cramer > 1 && system.is_none()).then(|| {
            let name = named(
                &format!("Delta{}", b + 1),
                &format!("\\Delta_{{{}}}", b + 1),
            );
            definitions.push(Line {
                name: name.clone(),
                value: f.tree(&(&block.det * &det_sign)),
            });
            used.push(block.det.clone());
            name
        });
        for (j, equation) in order {
            let u = &sol.unknowns[block.unknowns[j]];
            let value = match equation {
                Some(i) => {
                    let mut num = block.rhs[i].clone();
                    for (k, &w) in block.unknowns.iter().enumerate() {
                        if k != j {
                            num -= &(&block.matrix[i][k] * &unknown(&sol.unknowns[w]));
                        }
                    }
                    used.push(num.clone());
                    quotient(f, &num, &block.matrix[i][j])
                }
                None if system.is_some() => system
                    .as_ref()
                    .map(|s| s.values[j].clone())
                    .unwrap_or_else(Tree::one),
                None => {
                    let mut num = Poly::zero();
                    for (i, r) in block.rhs.iter().enumerate() {
                        num += &(&block.cofactors[i][j] * r);
                    }
                    used.push(num.clone());
                    match &det_name {
                        Some(name) => {
                            Tree::quotient(f.tree(&(&num * &det_sign)), Tree::Symbol(name.clone()))
                        }
                        None => {
                            used.push(block.det.clone());
                            quotient(f, &num, &block.det)
                        }
                    }
                }
            };
            unknowns.push(Line {
                name: var_symbol(u),
                value,
            });
        }
    }
    unknowns
}

impl Equations {
    /// The printed form of a derivation and its declared quantities (as
    /// [`Derivation::quantities`] returns them; the auxiliaries they add are
    /// in `d.model.aux`).
    pub fn new(d: &Derivation, quantities: &[DerivedQuantity]) -> Equations {
        let f = Factorer::new(&d.model.params);
        let mut definitions = Vec::new();
        let mut used: Vec<Poly> = Vec::new();
        let unknowns = solved(&f, &d.solution, &mut definitions, &mut used);
        let mut functions = vec![Line {
            name: named("energy", "E"),
            value: f.tree(&d.energy),
        }];
        used.push(d.energy.clone());
        if let Some(lambda) = &d.jellett {
            functions.push(Line {
                name: named("jellett", "\\lambda"),
                value: f.tree(lambda),
            });
            used.push(lambda.clone());
        }
        for q in quantities {
            if functions.iter().any(|l| l.name.text == q.name) {
                continue;
            }
            functions.push(Line {
                name: named(&q.name, &latex_name(&q.name)),
                value: f.tree(&q.value),
            });
            used.push(q.value.clone());
        }
        let aux = Self::auxiliaries(&d.model.aux, &f, &used);
        definitions.splice(0..0, aux);
        Equations {
            definitions,
            unknowns,
            functions,
        }
    }

    /// The printed form of a body's vector form (the state L, e3, r' in the
    /// inertial frame): g_n (and a rolling body's F_x, F_y), the components of
    /// omega, a and F, the eight rates in their names (a x F, omega x e3,
    /// F_h / m), the energy and, where the Euler form has it, the Jellett integral.
    pub fn vector(d: &Derivation, v: &VectorForm) -> Equations {
        let f = Factorer::new(&d.model.params);
        let mut definitions = Vec::new();
        let mut used: Vec<Poly> = Vec::new();
        let mut unknowns = solved(&f, &v.solution, &mut definitions, &mut used);
        // the rates are a x F, omega x e3 and F_h / m: the three vectors named
        let parts = &v.parts;
        let mut component = |name: &str, latex: &str, p: &Poly, unknowns: &mut Vec<Line>| {
            used.push(p.clone());
            if p.is_zero() {
                return None;
            }
            // a component that is one variable (F_z = g_n) is that variable
            if let Some((m, c)) = p.as_term()
                && *c == crate::poly::int(1)
                && m.factors().len() == 1
                && m.factors()[0].1 == 1
            {
                return Some(f.tree(p));
            }
            let symbol = named(name, latex);
            unknowns.push(Line {
                name: symbol.clone(),
                value: f.tree(p),
            });
            Some(Tree::Symbol(symbol))
        };
        let axes = ["x", "y", "z"];
        let mut vector =
            |name: &str, latex: &str, vec: &crate::vector::Vec3, unknowns: &mut Vec<Line>| {
                let mut out: Vec<Option<Tree>> = Vec::new();
                for (k, axis) in axes.iter().enumerate() {
                    out.push(component(
                        &format!("{name}_{axis}"),
                        &format!("{latex}_{{{axis}}}"),
                        vec.component(k),
                        unknowns,
                    ));
                }
                out
            };
        let omega = vector("omega", "\\omega", &parts.omega, &mut unknowns);
        let a = vector("a", "\\mathbf{a}", &parts.a, &mut unknowns);
        let force = vector("F", "F", &parts.force, &mut unknowns);
        let e3: Vec<Option<Tree>> = (0..3)
            .map(|k| (!parts.e3.component(k).is_zero()).then(|| f.tree(parts.e3.component(k))))
            .collect();
        let l_rate = cross(&a, &force);
        let e3_rate = cross(&omega, &e3);
        let mass = f.tree(&d.model.mass);
        let rates: Vec<Tree> = l_rate
            .into_iter()
            .chain(e3_rate)
            .chain(force.iter().take(2).map(|c| match c {
                Some(c) => Tree::quotient(c.clone(), mass.clone()),
                None => Tree::Number(crate::poly::int(0)),
            }))
            .collect();
        for ((c, _), value) in v.rates.iter().zip(rates) {
            unknowns.push(Line {
                name: vector_rate_symbol(*c),
                value,
            });
        }
        let mut functions = vec![Line {
            name: named("energy", "E"),
            value: f.tree(&v.energy),
        }];
        used.push(v.energy.clone());
        if d.jellett.is_some() {
            functions.push(Line {
                name: named("jellett", "\\lambda"),
                value: f.tree(&v.jellett),
            });
            used.push(v.jellett.clone());
        }
        let aux = Self::auxiliaries(&v.aux, &f, &used);
        definitions.splice(0..0, aux);
        Equations {
            definitions,
            unknowns,
            functions,
        }
    }

    /// The definitions of the auxiliaries the polynomials `used` need (and
    /// those their bases need), in the order of the tower.
    fn auxiliaries(aux: &[Aux], f: &Factorer, used: &[Poly]) -> Vec<Line> {
        let mut needed = vec![false; aux.len()];
        let mark = |p: &Poly, needed: &mut Vec<bool>| {
            for v in p.vars() {
                if let Var::Aux(k) = v
                    && let Some(slot) = needed.get_mut(usize::from(k))
                {
                    *slot = true;
                }
            }
        };
        for p in used {
            mark(p, &mut needed);
        }
        for k in (0..aux.len()).rev() {
            if needed[k] {
                mark(&aux[k].base.clone(), &mut needed);
                if aux[k].kind == AuxKind::InvSqrt
                    && k > 0
                    && aux[k - 1].is_sqrt()
                    && aux[k - 1].base == aux[k].base
                {
                    needed[k - 1] = true;
                }
            }
        }
        let mut out = Vec::new();
        for (k, a) in aux.iter().enumerate() {
            if !needed[k] {
                continue;
            }
            let base = f.tree(&a.base);
            let value = match a.kind {
                AuxKind::Sqrt => Tree::Sqrt(Box::new(base)),
                AuxKind::InvSqrt if k > 0 && aux[k - 1].is_sqrt() && aux[k - 1].base == a.base => {
                    Tree::quotient(Tree::one(), Tree::Symbol(aux_symbol(k as u16 - 1)))
                }
                AuxKind::InvSqrt => Tree::quotient(Tree::one(), Tree::Sqrt(Box::new(base))),
                AuxKind::Inverse => Tree::quotient(Tree::one(), base),
            };
            out.push(Line {
                name: aux_symbol(k as u16),
                value,
            });
        }
        out
    }

    /// Every line: the definitions, the unknowns, the functions.
    pub fn lines(&self) -> impl Iterator<Item = &Line> {
        self.definitions
            .iter()
            .chain(&self.unknowns)
            .chain(&self.functions)
    }

    /// One `name = value` line each, in the description language; a blank
    /// line between the definitions, the unknowns and the functions.
    pub fn text(&self) -> String {
        let mut out = String::new();
        for group in [&self.definitions, &self.unknowns, &self.functions] {
            if group.is_empty() {
                continue;
            }
            if !out.is_empty() {
                out.push('\n');
            }
            for line in group {
                out.push_str(&format!(
                    "{} = {}\n",
                    line.name.text,
                    super::text::text(&line.value)
                ));
            }
        }
        out
    }

    /// An `align*` environment, one equation a line.
    pub fn latex(&self) -> String {
        let lines: Vec<String> = self
            .lines()
            .map(|l| format!("{} &= {}", l.name.latex, super::latex::latex(&l.value)))
            .collect();
        format!(
            "\\begin{{align*}}\n{}\n\\end{{align*}}\n",
            lines.join(" \\\\\n")
        )
    }
}
