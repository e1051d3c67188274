//! Solving the equations of motion for the highest derivatives and g_n.
//!
//! The equations are linear in the unknowns with polynomial coefficients. The
//! solver matches unknowns to equations (a bipartite matching), orders the
//! strongly connected blocks of the resulting dependency graph (Tarjan), and
//! solves each block exactly by Cramer's rule with cofactors, treating the
//! unknowns of earlier blocks as known. For the tippe top this finds the 2 x 2
//! block (theta'', g_n) of Newton.z and Euler.2 and then four single
//! equations, the small closed forms of the paper, without any dense solve.

use crate::error::Error;
use crate::poly::Poly;
use crate::rational::RationalFn;
use crate::var::Var;

/// A named equation `poly = 0`.
#[derive(Debug, Clone, PartialEq)]
pub struct Equation {
    /// What the equation is, e.g. "Newton's equation along x".
    pub name: String,
    /// The polynomial that vanishes.
    pub poly: Poly,
}

/// One block of the block-triangular solve: `matrix * u = rhs` for the
/// block's unknowns `u`, where `rhs` may contain unknowns of earlier blocks.
#[derive(Debug, Clone, PartialEq)]
pub struct Block {
    /// The block's unknowns, as indices into [`Solution::unknowns`].
    pub unknowns: Vec<usize>,
    /// The block's equations, as indices into the equation list.
    pub equations: Vec<usize>,
    /// `matrix[i][j]`: the coefficient of unknown `unknowns[j]` in equation `equations[i]`.
    pub matrix: Vec<Vec<Poly>>,
    /// The right-hand sides.
    pub rhs: Vec<Poly>,
    /// `cofactors[i][j]`: the cofactor of entry (i, j), so that
    /// `u[j] = sum_i cofactors[i][j] rhs[i] / det`.
    pub cofactors: Vec<Vec<Poly>>,
    /// The determinant of `matrix`, never identically zero.
    pub det: Poly,
}

/// The solved system.
#[derive(Debug, Clone, PartialEq)]
pub struct Solution {
    /// The unknowns.
    pub unknowns: Vec<Var>,
    /// The blocks, in the order they must be solved.
    pub blocks: Vec<Block>,
}

impl Solution {
    /// The block that determines the unknown `u`.
    pub fn block_of(&self, u: &Var) -> Option<&Block> {
        let i = self.unknowns.iter().position(|w| w == u)?;
        self.blocks.iter().find(|b| b.unknowns.contains(&i))
    }

    /// Every unknown over one common denominator, `u[i] = nums[i] / den`, with
    /// `den` the product of the blocks' determinants. Expressions linear in the
    /// unknowns (such as time derivatives of functions of the state) then
    /// become a single quotient without products of denominators.
    pub fn over_common_denominator(&self) -> (Vec<Poly>, Poly) {
        let n = self.unknowns.len();
        let mut nums: Vec<Poly> = vec![Poly::zero(); n];
        let mut den = Poly::one();
        for block in &self.blocks {
            let rhs: Vec<Poly> = block
                .rhs
                .iter()
                .map(|r| self.numerator_over(r, &nums, &den))
                .collect();
            for num in nums.iter_mut().filter(|p| !p.is_zero()) {
                *num = &*num * &block.det;
            }
            for (j, &u) in block.unknowns.iter().enumerate() {
                let mut num = Poly::zero();
                for (i, r) in rhs.iter().enumerate() {
                    num += &(&block.cofactors[i][j] * r);
                }
                nums[u] = num;
            }
            den = &den * &block.det;
        }
        (nums, den)
    }

    /// The numerator of `p` (linear in the unknowns) over the common
    /// denominator `den`, the unknowns being `nums[i] / den`; `None` when `p`
    /// is not linear in the unknowns.
    pub fn linear_numerator(&self, p: &Poly, nums: &[Poly], den: &Poly) -> Option<Poly> {
        let (coeffs, rest) = p.linear_in(&self.unknowns).ok()?;
        let mut acc = &rest * den;
        for (c, num) in coeffs.iter().zip(nums) {
            if !c.is_zero() {
                acc += &(c * num);
            }
        }
        Some(acc)
    }

    fn numerator_over(&self, p: &Poly, nums: &[Poly], den: &Poly) -> Poly {
        // right-hand sides are linear in the earlier unknowns by construction
        self.linear_numerator(p, nums, den)
            .unwrap_or_else(|| p * den)
    }

    /// Every unknown as an explicit rational function of the state and the
    /// parameters (earlier unknowns substituted), in the order of `unknowns`.
    pub fn rational(&self) -> Vec<RationalFn> {
        let mut solved: Vec<Option<RationalFn>> = vec![None; self.unknowns.len()];
        for block in &self.blocks {
            let rhs: Vec<RationalFn> = block
                .rhs
                .iter()
                .map(|r| {
                    RationalFn::substitute(r, &|v| {
                        self.unknowns
                            .iter()
                            .position(|w| w == v)
                            .and_then(|i| solved[i].clone())
                    })
                })
                .collect();
            for (j, &u) in block.unknowns.iter().enumerate() {
                let mut num = RationalFn::poly(Poly::zero());
                for (i, r) in rhs.iter().enumerate() {
                    num = num.add(&r.mul_poly(&block.cofactors[i][j]));
                }
                solved[u] = Some(num.div_poly(&block.det));
            }
        }
        solved
            .into_iter()
            .map(|s| s.unwrap_or_else(|| RationalFn::poly(Poly::zero())))
            .collect()
    }
}

/// The determinant by cofactor expansion along the first row.
pub fn determinant(m: &[Vec<Poly>]) -> Poly {
    match m.len() {
        0 => Poly::one(),
        1 => m[0][0].clone(),
        n => {
            let mut det = Poly::zero();
            for j in 0..n {
                if m[0][j].is_zero() {
                    continue;
                }
                let minor = minor(m, 0, j);
                let term = &m[0][j] * &determinant(&minor);
                det = if j % 2 == 0 {
                    &det + &term
                } else {
                    &det - &term
                };
            }
            det
        }
    }
}

fn minor(m: &[Vec<Poly>], row: usize, col: usize) -> Vec<Vec<Poly>> {
    m.iter()
        .enumerate()
        .filter(|(i, _)| *i != row)
        .map(|(_, r)| {
            r.iter()
                .enumerate()
                .filter(|(j, _)| *j != col)
                .map(|(_, p)| p.clone())
                .collect()
        })
        .collect()
}

/// The cofactor matrix: `C[i][j] = (-1)^(i+j) det(minor(i, j))`.
pub fn cofactors(m: &[Vec<Poly>]) -> Vec<Vec<Poly>> {
    let n = m.len();
    if n == 1 {
        return vec![vec![Poly::one()]];
    }
    (0..n)
        .map(|i| {
            (0..n)
                .map(|j| {
                    let d = determinant(&minor(m, i, j));
                    if (i + j) % 2 == 0 { d } else { -&d }
                })
                .collect()
        })
        .collect()
}

/// Solves `equations` (each linear in `unknowns`) for the unknowns.
///
/// ```
/// use tt_symbolic::{Poly, Var, solve::{solve, Equation}};
/// // x + y = a, x - y = b  (x = g_n, y = theta'')
/// let (x, y) = (Var::NormalForce, Var::Rate(tt_symbolic::Coord::ThetaDot));
/// let (px, py) = (Poly::var(x.clone()), Poly::var(y.clone()));
/// let (a, b) = (Poly::param("a"), Poly::param("b"));
/// let eqs = vec![
///     Equation { name: "first".into(), poly: &(&px + &py) - &a },
///     Equation { name: "second".into(), poly: &(&px - &py) - &b },
/// ];
/// let sol = solve(&eqs, &[x, y]).unwrap();
/// let r = sol.rational();
/// let half = tt_symbolic::poly::ratio(1, 2);
/// assert!(r[0].equals(&tt_symbolic::RationalFn::poly((&a + &b).scale(&half))));
/// assert!(r[1].equals(&tt_symbolic::RationalFn::poly((&a - &b).scale(&half))));
/// ```
pub fn solve(equations: &[Equation], unknowns: &[Var]) -> Result<Solution, Error> {
    let n = unknowns.len();
    let mut coeffs = Vec::with_capacity(equations.len());
    let mut rests = Vec::with_capacity(equations.len());
    for eq in equations {
        let (c, r) = eq.poly.linear_in(unknowns).map_err(|m| {
            Error::whole(format!(
                "{} is not linear in the highest derivatives and g_n (it has the term {}); the engine solves linear systems only",
                eq.name,
                Poly::from_term(m, crate::poly::int(1))
            ))
        })?;
        coeffs.push(c);
        rests.push(r);
    }
    if equations.len() != n {
        return Err(Error::whole(format!(
            "the equations of motion are {} for {} unknowns ({}); the system cannot be solved",
            equations.len(),
            n,
            names(unknowns, &(0..n).collect::<Vec<_>>())
        )));
    }
    // Match each unknown to an equation that contains it.
    let mut eq_of: Vec<Option<usize>> = vec![None; n];
    let mut unknown_of: Vec<Option<usize>> = vec![None; n];
    for (u, unknown) in unknowns.iter().enumerate() {
        let mut seen = vec![false; n];
        if !augment(u, &coeffs, &mut seen, &mut eq_of, &mut unknown_of) {
            return Err(Error::whole(format!(
                "the system is singular: no equation of motion determines {unknown} (it appears in no equation, or only where another unknown must be determined)"
            )));
        }
    }
    // Unknown u depends on the other unknowns of its matched equation.
    let deps: Vec<Vec<usize>> = (0..n)
        .map(|u| {
            let e = eq_of[u].unwrap_or(0);
            (0..n)
                .filter(|&w| w != u && !coeffs[e][w].is_zero())
                .collect()
        })
        .collect();
    let components = tarjan(&deps);
    let mut blocks = Vec::new();
    let mut done = vec![false; n];
    for comp in components {
        let mut us = comp.clone();
        us.sort_unstable();
        let eqs: Vec<usize> = us.iter().map(|&u| eq_of[u].unwrap_or(0)).collect();
        let matrix: Vec<Vec<Poly>> = eqs
            .iter()
            .map(|&e| us.iter().map(|&u| coeffs[e][u].clone()).collect())
            .collect();
        let rhs: Vec<Poly> = eqs
            .iter()
            .map(|&e| {
                let mut r = -&rests[e];
                for w in 0..n {
                    if !us.contains(&w) && !coeffs[e][w].is_zero() {
                        debug_assert!(done[w]);
                        r -= &(&coeffs[e][w] * &Poly::var(unknowns[w].clone()));
                    }
                }
                r
            })
            .collect();
        let det = determinant(&matrix);
        if det.is_zero() {
            let eq_names: Vec<&str> = eqs.iter().map(|&e| equations[e].name.as_str()).collect();
            return Err(Error::whole(format!(
                "the system is singular: {} cannot be determined, the determinant of {} in them vanishes identically",
                names(unknowns, &us),
                eq_names.join(" and ")
            )));
        }
        let cof = cofactors(&matrix);
        for &u in &us {
            done[u] = true;
        }
        blocks.push(Block {
            unknowns: us,
            equations: eqs,
            matrix,
            rhs,
            cofactors: cof,
            det,
        });
    }
    Ok(Solution {
        unknowns: unknowns.to_vec(),
        blocks,
    })
}

fn names(unknowns: &[Var], which: &[usize]) -> String {
    which
        .iter()
        .map(|&i| unknowns[i].to_string())
        .collect::<Vec<_>>()
        .join(", ")
}

fn augment(
    u: usize,
    coeffs: &[Vec<Poly>],
    seen: &mut [bool],
    eq_of: &mut [Option<usize>],
    unknown_of: &mut [Option<usize>],
) -> bool {
    for e in 0..coeffs.len() {
        if coeffs[e][u].is_zero() || seen[e] {
            continue;
        }
        seen[e] = true;
        let free = match unknown_of[e] {
            None => true,
            Some(w) => augment(w, coeffs, seen, eq_of, unknown_of),
        };
        if free {
            eq_of[u] = Some(e);
            unknown_of[e] = Some(u);
            return true;
        }
    }
    false
}

/// Strongly connected components, each after every component it depends on.
fn tarjan(deps: &[Vec<usize>]) -> Vec<Vec<usize>> {
    struct State<'a> {
        deps: &'a [Vec<usize>],
        index: Vec<Option<usize>>,
        low: Vec<usize>,
        on_stack: Vec<bool>,
        stack: Vec<usize>,
        next: usize,
        out: Vec<Vec<usize>>,
    }
    fn visit(s: &mut State<'_>, v: usize) {
        s.index[v] = Some(s.next);
        s.low[v] = s.next;
        s.next += 1;
        s.stack.push(v);
        s.on_stack[v] = true;
        for &w in &s.deps[v] {
            match s.index[w] {
                None => {
                    visit(s, w);
                    s.low[v] = s.low[v].min(s.low[w]);
                }
                Some(iw) if s.on_stack[w] => s.low[v] = s.low[v].min(iw),
                _ => {}
            }
        }
        if Some(s.low[v]) == s.index[v] {
            let mut comp = Vec::new();
            while let Some(w) = s.stack.pop() {
                s.on_stack[w] = false;
                comp.push(w);
                if w == v {
                    break;
                }
            }
            s.out.push(comp);
        }
    }
    let n = deps.len();
    let mut s = State {
        deps,
        index: vec![None; n],
        low: vec![0; n],
        on_stack: vec![false; n],
        stack: Vec::new(),
        next: 0,
        out: Vec::new(),
    };
    for v in 0..n {
        if s.index[v].is_none() {
            visit(&mut s, v);
        }
    }
    s.out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::var::Coord;

    #[test]
    fn triangular_system_is_split_into_single_blocks() {
        // u1 = a; u2 = u1 * b  -> two blocks, u1 first
        let u1 = Var::NormalForce;
        let u2 = Var::Rate(Coord::NuX);
        let (a, b) = (Poly::param("a"), Poly::param("b"));
        let eqs = vec![
            Equation {
                name: "second".into(),
                poly: &Poly::var(u2.clone()) - &(&Poly::var(u1.clone()) * &b),
            },
            Equation {
                name: "first".into(),
                poly: &Poly::var(u1.clone()) - &a,
            },
        ];
        let sol = solve(&eqs, &[u1, u2]).expect("solvable");
        assert_eq!(sol.blocks.len(), 2);
        assert_eq!(sol.blocks[0].unknowns, vec![0]);
        let r = sol.rational();
        assert!(r[1].equals(&RationalFn::poly(&a * &b)));
    }

    #[test]
    fn singular_system_is_refused() {
        let u1 = Var::NormalForce;
        let u2 = Var::Rate(Coord::NuX);
        let a = Poly::param("a");
        let p = &Poly::var(u1.clone()) + &Poly::var(u2.clone());
        let eqs = vec![
            Equation {
                name: "one".into(),
                poly: &p - &a,
            },
            Equation {
                name: "two".into(),
                poly: p.scale(&crate::poly::int(2)),
            },
        ];
        let err = solve(&eqs, &[u1, u2]).unwrap_err();
        assert!(err.message.contains("singular"), "{}", err.message);
    }

    #[test]
    #[allow(clippy::needless_range_loop)]
    fn determinant_and_cofactors_invert() {
        let m: Vec<Vec<Poly>> = vec![
            vec![Poly::param("a"), Poly::param("b"), Poly::int(0)],
            vec![Poly::int(1), Poly::param("c"), Poly::int(2)],
            vec![Poly::param("d"), Poly::int(0), Poly::int(3)],
        ];
        let det = determinant(&m);
        let cof = cofactors(&m);
        // sum_i m[i][k] C[i][j] = det * delta_kj
        for k in 0..3 {
            for j in 0..3 {
                let mut s = Poly::zero();
                for i in 0..3 {
                    s += &(&m[i][k] * &cof[i][j]);
                }
                let expected = if j == k { det.clone() } else { Poly::zero() };
                assert_eq!(s, expected);
            }
        }
    }
}
