//! A block whose Cramer numerators would be long, printed as its linear
//! system: the entries `A1_ij` of the matrix and `B1_i` of the right-hand
//! side named, the determinant and the unknowns written in those names
//! (Cramer's rule with cofactors), instead of thousands of expanded terms.

use super::factor::Factorer;
use super::tree::{Line, Symbol, Tree};
use crate::poly::Poly;
use crate::solve::Block;
use std::ops::Neg;

/// The number of terms above which a block is printed as its system: the
/// size of the expanded products `cofactor * right-hand side` summed.
pub const EXPANDED_TERMS: usize = 400;

/// Whether the block's Cramer numerators would have more than
/// [`EXPANDED_TERMS`] terms (estimated by the products' sizes).
pub fn is_long(block: &Block) -> bool {
    let n = block.unknowns.len();
    n > 1
        && (0..n).any(|j| {
            (0..n)
                .map(|i| block.cofactors[i][j].len() * block.rhs[i].len())
                .sum::<usize>()
                > EXPANDED_TERMS
        })
}

fn symbol(text: String, latex: String) -> Tree {
    Tree::Symbol(Symbol {
        text,
        latex,
        trig: false,
    })
}

/// The system of block `b` (1-based in the names): the lines defining its
/// entries and determinant, and for each of the block's unknowns its value by
/// Cramer's rule in those names.
pub struct System {
    /// `A1_ij = ...`, `B1_i = ...`, `Delta1 = ...`.
    pub lines: Vec<Line>,
    /// The value of unknown `j` of the block.
    pub values: Vec<Tree>,
}

impl System {
    /// The system of `block`, the `b`-th of its solution.
    pub fn new(f: &Factorer, block: &Block, b: usize) -> System {
        let n = block.unknowns.len();
        let mut lines = Vec::new();
        let entry_name = |i: usize, j: usize| {
            (
                format!("A{b}_{}{}", i + 1, j + 1),
                format!("A^{{({b})}}_{{{}{}}}", i + 1, j + 1),
            )
        };
        let mut entries: Vec<Vec<Option<Tree>>> = vec![vec![None; n]; n];
        for (i, row) in block.matrix.iter().enumerate() {
            for (j, p) in row.iter().enumerate() {
                if p.is_zero() {
                    continue;
                }
                let (text, latex) = entry_name(i, j);
                let s = symbol(text, latex);
                if let Tree::Symbol(name) = &s {
                    lines.push(Line {
                        name: name.clone(),
                        value: f.tree(p),
                    });
                }
                entries[i][j] = Some(s);
            }
        }
        let mut rhs: Vec<Option<Tree>> = vec![None; n];
        for (i, p) in block.rhs.iter().enumerate() {
            if p.is_zero() {
                continue;
            }
            let s = symbol(
                format!("B{b}_{}", i + 1),
                format!("B^{{({b})}}_{{{}}}", i + 1),
            );
            if let Tree::Symbol(name) = &s {
                lines.push(Line {
                    name: name.clone(),
                    value: f.tree(p),
                });
            }
            rhs[i] = Some(s);
        }
        let all: Vec<usize> = (0..n).collect();
        let det = determinant(&entries, &all, &all).unwrap_or(Tree::Number(crate::poly::int(0)));
        let delta = symbol(format!("Delta{b}"), format!("\\Delta_{{{b}}}"));
        if let Tree::Symbol(name) = &delta {
            lines.push(Line {
                name: name.clone(),
                value: det,
            });
        }
        let mut values = Vec::new();
        for j in 0..n {
            let mut terms = Vec::new();
            for (i, r) in rhs.iter().enumerate() {
                let Some(r) = r else { continue };
                let rows: Vec<usize> = all.iter().copied().filter(|&k| k != i).collect();
                let cols: Vec<usize> = all.iter().copied().filter(|&k| k != j).collect();
                let Some(minor) = determinant(&entries, &rows, &cols) else {
                    continue;
                };
                let term = Tree::product(vec![minor, r.clone()]);
                terms.push(if (i + j) % 2 == 0 { term } else { term.neg() });
            }
            values.push(Tree::quotient(Tree::sum(terms), delta.clone()));
        }
        System { lines, values }
    }
}

/// The determinant of the entries at `rows` x `cols` by expansion along the
/// first row; `None` where it is zero for want of entries.
fn determinant(entries: &[Vec<Option<Tree>>], rows: &[usize], cols: &[usize]) -> Option<Tree> {
    let Some((&r, rest)) = rows.split_first() else {
        return Some(Tree::one());
    };
    let mut terms = Vec::new();
    for (k, &c) in cols.iter().enumerate() {
        let Some(e) = &entries[r][c] else { continue };
        let others: Vec<usize> = cols.iter().copied().filter(|&x| x != c).collect();
        let Some(minor) = determinant(entries, rest, &others) else {
            continue;
        };
        let term = Tree::product(vec![e.clone(), minor]);
        terms.push(if k % 2 == 0 { term } else { term.neg() });
    }
    (!terms.is_empty()).then(|| Tree::sum(terms))
}

/// The polynomials the system's lines print, for the auxiliaries they need.
pub fn polynomials(block: &Block) -> impl Iterator<Item = &Poly> {
    block.matrix.iter().flatten().chain(&block.rhs)
}
