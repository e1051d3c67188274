//! A hash-consed expression DAG (children before parents, equal subexpressions
//! one node) and the straight-line programs the macro turns into Rust.
//!
//! Polynomials enter the DAG in a greedy multivariate Horner form; the blocks
//! of the solution enter through their matrix entries, cofactors and
//! right-hand sides, so the emitted code keeps the block structure instead of
//! expanding it. Hash-consing makes common subexpressions shared: a `let` each.

use crate::aux::AuxKind;
use crate::mechanics::Derivation;
use crate::poly::{Coeff, Monomial, Poly, coeff_to_f64};
use crate::var::{Var, VecCoord};
use std::collections::HashMap;

/// A node index.
pub type NodeId = usize;

/// An operation of the DAG.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Op {
    /// `a + b`
    Add,
    /// `a - b`
    Sub,
    /// `a * b`
    Mul,
    /// `a / b`
    Div,
}

/// A node.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub enum Node {
    /// A floating-point constant, by its bits.
    Const(u64),
    /// An input: a state coordinate, sin/cos(theta), theta, or a parameter.
    Input(Var),
    /// A binary operation.
    Binary(Op, NodeId, NodeId),
    /// `-a`
    Neg(NodeId),
    /// `1 / sqrt(a)`
    InvSqrt(NodeId),
}

impl Node {
    /// The constant's value, if this is a constant.
    pub fn as_const(&self) -> Option<f64> {
        match self {
            Node::Const(bits) => Some(f64::from_bits(*bits)),
            _ => None,
        }
    }
}

/// A hash-consed DAG.
#[derive(Debug, Clone, Default)]
pub struct Dag {
    nodes: Vec<Node>,
    index: HashMap<Node, NodeId>,
    /// Whether each node depends on parameters and constants alone.
    parameter_only: Vec<bool>,
    /// Whether a factor of the parameters common to every term of a
    /// polynomial always comes out (see [`Dag::poly`]); otherwise only where
    /// it leaves a term of the state without a parameter.
    factor_every_common: bool,
}

impl Dag {
    /// The nodes, children before parents.
    pub fn nodes(&self) -> &[Node] {
        &self.nodes
    }

    fn intern(&mut self, n: Node) -> NodeId {
        if let Some(&id) = self.index.get(&n) {
            return id;
        }
        let id = self.nodes.len();
        let only = match &n {
            Node::Const(_) | Node::Input(Var::Param(_) | Var::Reciprocal(_)) => true,
            Node::Input(_) => false,
            Node::Binary(_, a, b) => self.parameter_only[*a] && self.parameter_only[*b],
            Node::Neg(a) | Node::InvSqrt(a) => self.parameter_only[*a],
        };
        self.nodes.push(n.clone());
        self.parameter_only.push(only);
        self.index.insert(n, id);
        id
    }

    /// A constant node.
    pub fn constant(&mut self, x: f64) -> NodeId {
        // +0.0 and -0.0 are one constant
        let x = if x == 0.0 { 0.0 } else { x };
        self.intern(Node::Const(x.to_bits()))
    }

    /// An input node.
    pub fn input(&mut self, v: Var) -> NodeId {
        self.intern(Node::Input(v))
    }

    fn value(&self, id: NodeId) -> Option<f64> {
        self.nodes[id].as_const()
    }

    /// `a op b`, folded and canonicalised (commutative operands sorted).
    pub fn binary(&mut self, op: Op, a: NodeId, b: NodeId) -> NodeId {
        let (va, vb) = (self.value(a), self.value(b));
        if let (Some(x), Some(y)) = (va, vb) {
            let r = match op {
                Op::Add => x + y,
                Op::Sub => x - y,
                Op::Mul => x * y,
                Op::Div => x / y,
            };
            return self.constant(r);
        }
        match op {
            Op::Add => {
                if va == Some(0.0) {
                    return b;
                }
                if vb == Some(0.0) {
                    return a;
                }
                if let Node::Neg(y) = self.nodes[b] {
                    return self.binary(Op::Sub, a, y);
                }
                if let Node::Neg(x) = self.nodes[a] {
                    return self.binary(Op::Sub, b, x);
                }
            }
            Op::Sub => {
                if vb == Some(0.0) {
                    return a;
                }
                if va == Some(0.0) {
                    return self.neg(b);
                }
                if let Node::Neg(y) = self.nodes[b] {
                    return self.binary(Op::Add, a, y);
                }
                if let Node::Neg(x) = self.nodes[a] {
                    let s = self.binary(Op::Add, x, b);
                    return self.neg(s);
                }
            }
            Op::Mul => {
                if va == Some(0.0) || vb == Some(0.0) {
                    return self.constant(0.0);
                }
                // signs move outwards, where additions absorb them
                if let Node::Neg(x) = self.nodes[a] {
                    let m = self.mul(x, b);
                    return self.neg(m);
                }
                if let Node::Neg(y) = self.nodes[b] {
                    let m = self.mul(a, y);
                    return self.neg(m);
                }
                if va == Some(1.0) {
                    return b;
                }
                if vb == Some(1.0) {
                    return a;
                }
                if va == Some(-1.0) {
                    return self.neg(b);
                }
                if vb == Some(-1.0) {
                    return self.neg(a);
                }
            }
            Op::Div => {
                if vb == Some(1.0) {
                    return a;
                }
                if let Node::Neg(y) = self.nodes[b] {
                    let q = self.div(a, y);
                    return self.neg(q);
                }
                if let Node::Neg(x) = self.nodes[a] {
                    let q = self.div(x, b);
                    return self.neg(q);
                }
            }
        }
        let (a, b) = if matches!(op, Op::Add | Op::Mul) && a > b {
            (b, a)
        } else {
            (a, b)
        };
        self.intern(Node::Binary(op, a, b))
    }

    /// `-a`
    pub fn neg(&mut self, a: NodeId) -> NodeId {
        if let Some(x) = self.value(a) {
            return self.constant(-x);
        }
        if let Node::Neg(x) = self.nodes[a] {
            return x;
        }
        self.intern(Node::Neg(a))
    }

    /// `1 / sqrt(a)`
    pub fn inv_sqrt(&mut self, a: NodeId) -> NodeId {
        self.intern(Node::InvSqrt(a))
    }

    /// `a + b`
    pub fn add(&mut self, a: NodeId, b: NodeId) -> NodeId {
        self.binary(Op::Add, a, b)
    }
    /// `a - b`
    pub fn sub(&mut self, a: NodeId, b: NodeId) -> NodeId {
        self.binary(Op::Sub, a, b)
    }
    /// `a * b`
    pub fn mul(&mut self, a: NodeId, b: NodeId) -> NodeId {
        self.binary(Op::Mul, a, b)
    }
    /// `a / b`
    pub fn div(&mut self, a: NodeId, b: NodeId) -> NodeId {
        self.binary(Op::Div, a, b)
    }

    /// A polynomial in greedy multivariate Horner form; variables found in
    /// `bound` stand for the nodes given there (solved unknowns, auxiliaries).
    pub fn poly(&mut self, p: &Poly, bound: &HashMap<Var, NodeId>) -> NodeId {
        let terms: Vec<(Monomial, Coeff)> =
            p.terms().map(|(m, c)| (m.clone(), c.clone())).collect();
        self.horner(terms, bound)
    }

    fn horner(
        &mut self,
        mut terms: Vec<(Monomial, Coeff)>,
        bound: &HashMap<Var, NodeId>,
    ) -> NodeId {
        // canonical order, so that equal polynomials meet as equal nodes
        terms.sort_by(|a, b| a.0.cmp(&b.0));
        if terms.is_empty() {
            return self.constant(0.0);
        }
        // A normal form for sharing: the content (a common constant factor)
        // and the sign of the first term come out, so that 2 (alpha - c),
        // (alpha - c) and (c - alpha) are one node up to a factor.
        if terms.len() > 1 {
            let content = content(&terms);
            let negative = terms[0].1 < num_traits::Zero::zero();
            if content != crate::poly::int(1) || negative {
                let k = if negative { -content } else { content };
                let scaled: Vec<(Monomial, Coeff)> =
                    terms.into_iter().map(|(m, c)| (m, c / &k)).collect();
                let inner = self.horner(scaled, bound);
                let factor = self.constant(coeff_to_f64(&k));
                return self.mul(factor, inner);
            }
        }
        // A factor of the parameters common to every term comes out first:
        // c (x y + u v) is one multiplication by c, where the Horner form
        // below would multiply each term by it (and c alone is computed once
        // in a prepared body); but c (alpha x - 1) is no better than
        // (c alpha) x - c, whose coefficients a prepared body has ready.
        if terms.len() > 1 {
            let parameter = |v: &Var| match bound.get(v) {
                Some(&id) => self.parameter_only[id],
                None => v.is_parameter(),
            };
            let mut common = Monomial::one();
            for (v, _) in terms[0].0.factors() {
                if !parameter(v) {
                    continue;
                }
                let e = terms.iter().map(|(m, _)| m.degree_in(v)).min().unwrap_or(0);
                if e > 0 {
                    common = common.with_degree(v, e);
                }
            }
            // Worth it where it leaves a term of the state with no parameter
            // to multiply by: that saves the multiplication the factor costs.
            // The vector form takes every common factor out: its polynomials
            // share more that way (measured: its rates 98 operations per call
            // against 100, and 163 instructions against 179, where the Euler
            // form's rates are 79 operations against 82 with the rule above).
            let freed = |m: &Monomial| {
                m.factors().iter().any(|(v, _)| !parameter(v))
                    && m.factors()
                        .iter()
                        .all(|(v, e)| !parameter(v) || common.degree_in(v) == *e)
            };
            if !common.is_one() && (self.factor_every_common || terms.iter().any(|(m, _)| freed(m)))
            {
                let inner: Vec<(Monomial, Coeff)> = terms
                    .into_iter()
                    .map(|(m, c)| {
                        let reduced = common.factors().iter().fold(m, |m, (v, e)| {
                            let d = m.degree_in(v);
                            m.with_degree(v, d - e)
                        });
                        (reduced, c)
                    })
                    .collect();
                let inner = self.horner(inner, bound);
                let factor = self.horner(vec![(common, crate::poly::int(1))], bound);
                return self.mul(factor, inner);
            }
        }
        // The variable occurring in the most terms, state-dependent ones first:
        // factoring those out leaves coefficients of the parameters alone,
        // which a prepared body computes once.
        let mut counts: HashMap<&Var, usize> = HashMap::new();
        for (m, _) in &terms {
            for (v, _) in m.factors() {
                *counts.entry(v).or_default() += 1;
            }
        }
        let varying = |v: &Var| match bound.get(v) {
            Some(&id) => !self.parameter_only[id],
            None => !v.is_parameter(),
        };
        let best = counts
            .iter()
            .max_by(|(va, na), (vb, nb)| {
                varying(va)
                    .cmp(&varying(vb))
                    .then_with(|| na.cmp(nb))
                    .then_with(|| vb.cmp(va))
            })
            .map(|(v, _)| (*v).clone());
        let Some(v) = best else {
            // only the constant term
            let c: f64 = terms.iter().map(|(_, c)| coeff_to_f64(c)).sum();
            return self.constant(c);
        };
        let mut with = Vec::new();
        let mut without = Vec::new();
        for (m, c) in terms {
            let e = m.degree_in(&v);
            if e > 0 {
                with.push((m.with_degree(&v, e - 1), c));
            } else {
                without.push((m, c));
            }
        }
        let x = match bound.get(&v) {
            Some(&id) => id,
            None => self.input(v),
        };
        let q = self.horner(with, bound);
        let head = self.mul(x, q);
        if without.is_empty() {
            return head;
        }
        let rest = self.horner(without, bound);
        self.add(head, rest)
    }

    /// The determinant of a matrix of nodes, by cofactor expansion.
    pub fn determinant(&mut self, m: &[Vec<NodeId>]) -> NodeId {
        match m.len() {
            0 => self.constant(1.0),
            1 => m[0][0],
            n => {
                let mut det = self.constant(0.0);
                for j in 0..n {
                    if self.value(m[0][j]) == Some(0.0) {
                        continue;
                    }
                    let minor: Vec<Vec<NodeId>> = m[1..]
                        .iter()
                        .map(|r| {
                            r.iter()
                                .enumerate()
                                .filter(|(k, _)| *k != j)
                                .map(|(_, &x)| x)
                                .collect()
                        })
                        .collect();
                    let d = self.determinant(&minor);
                    let t = self.mul(m[0][j], d);
                    det = if j % 2 == 0 {
                        self.add(det, t)
                    } else {
                        self.sub(det, t)
                    };
                }
                det
            }
        }
    }

    /// Evaluates node `id` with `env` giving the inputs (an interpreter for
    /// tests and benchmarks).
    pub fn eval(&self, id: NodeId, env: &dyn Fn(&Var) -> f64) -> f64 {
        let mut values = vec![0.0; id + 1];
        for (k, n) in self.nodes[..=id].iter().enumerate() {
            values[k] = match n {
                Node::Const(b) => f64::from_bits(*b),
                Node::Input(v) => env(v),
                Node::Binary(op, a, b) => {
                    let (x, y) = (values[*a], values[*b]);
                    match op {
                        Op::Add => x + y,
                        Op::Sub => x - y,
                        Op::Mul => x * y,
                        Op::Div => x / y,
                    }
                }
                Node::Neg(a) => -values[*a],
                Node::InvSqrt(a) => 1.0 / values[*a].sqrt(),
            };
        }
        values[id]
    }
}

/// The largest positive rational dividing every coefficient (gcd of the
/// numerators over lcm of the denominators).
fn content(terms: &[(Monomial, Coeff)]) -> Coeff {
    use num_integer::Integer;
    let mut num = num_bigint::BigInt::from(0);
    let mut den = num_bigint::BigInt::from(1);
    for (_, c) in terms {
        num = num.gcd(c.numer());
        den = den.lcm(c.denom());
    }
    Coeff::new(num, den)
}

/// A straight-line program: a DAG and its named outputs.
#[derive(Debug, Clone, Default)]
pub struct Program {
    /// The nodes.
    pub dag: Dag,
    /// The outputs, by name.
    pub outputs: Vec<(String, NodeId)>,
}

impl Program {
    fn bind_aux(&mut self, auxiliaries: &[crate::aux::Aux], bound: &mut HashMap<Var, NodeId>) {
        for (k, aux) in auxiliaries.iter().enumerate() {
            let base = self.dag.poly(&aux.base, bound);
            let inverse = self.dag.intern(Node::InvSqrt(base));
            // a root is b * b^(-1/2); its reciprocal, the next auxiliary, shares the node
            let id = match aux.kind {
                AuxKind::Sqrt => self.dag.mul(base, inverse),
                AuxKind::InvSqrt => inverse,
                AuxKind::Inverse => {
                    let one = self.dag.constant(1.0);
                    self.dag.div(one, base)
                }
            };
            bound.insert(Var::Aux(k as u16), id);
        }
    }

    /// The solved unknowns (outputs named `theta_ddot`, ..., `g_n`) and the
    /// determinant of the block that determines g_n (output `g_n_denominator`).
    ///
    /// The blocks' determinants depend on the state alone (the equations are
    /// linear in the unknowns), so all are built first and inverted: those of
    /// the parameters alone as reciprocals that a prepared body computes once,
    /// the others each by one division, multiplied into every unknown of its block.
    pub fn rates(d: &Derivation) -> Program {
        let mut p = Program::default();
        let mut bound = HashMap::new();
        p.bind_aux(&d.model.aux, &mut bound);
        let (solved, g_n_den) = p.solve_blocks(&d.solution, &mut bound);
        for (i, u) in d.solution.unknowns.iter().enumerate() {
            let name = match u {
                Var::Rate(c) => c.rate_name().to_string(),
                Var::NormalForce => "g_n".to_string(),
                other => other.to_string(),
            };
            p.outputs.push((name, solved[&i]));
        }
        if let Some(den) = g_n_den {
            p.outputs.push(("g_n_denominator".to_string(), den));
        }
        p
    }

    /// The vector form's right-hand side: outputs named `L_x_dot`, ...,
    /// `r_ddot_y`, `g_n` and `g_n_denominator`.
    pub fn vector_rates(v: &crate::vector_form::VectorForm) -> Program {
        let mut p = Program::default();
        p.dag.factor_every_common = true;
        let mut bound = HashMap::new();
        p.bind_aux(&v.aux, &mut bound);
        let (solved, g_n_den) = p.solve_blocks(&v.solution, &mut bound);
        // the rates as the products they are: a x F, omega x e3, F_h / m
        let parts = &v.parts;
        let nodes = |w: &crate::vector::Vec3, p: &mut Program| -> [NodeId; 3] {
            [0, 1, 2].map(|i| p.dag.poly(w.component(i), &bound))
        };
        let (a, f) = (nodes(&parts.a, &mut p), nodes(&parts.force, &mut p));
        let (w, e3) = (nodes(&parts.omega, &mut p), nodes(&parts.e3, &mut p));
        let inv_m = p.dag.poly(&parts.inv_m, &bound);
        let cross = |p: &mut Program, u: [NodeId; 3], v: [NodeId; 3]| {
            [(1, 2), (2, 0), (0, 1)].map(|(i, j)| {
                let l = p.dag.mul(u[i], v[j]);
                let r = p.dag.mul(u[j], v[i]);
                p.dag.sub(l, r)
            })
        };
        let l_rate = cross(&mut p, a, f);
        let e3_rate = cross(&mut p, w, e3);
        let r_ddot = [p.dag.mul(f[0], inv_m), p.dag.mul(f[1], inv_m)];
        for (c, _) in &v.rates {
            let id = match c {
                VecCoord::LX => l_rate[0],
                VecCoord::LY => l_rate[1],
                VecCoord::LZ => l_rate[2],
                VecCoord::E3X => e3_rate[0],
                VecCoord::E3Y => e3_rate[1],
                VecCoord::E3Z => e3_rate[2],
                VecCoord::VX => r_ddot[0],
                VecCoord::VY => r_ddot[1],
            };
            p.outputs.push((c.rate_name().to_string(), id));
        }
        if let Some(&g_n) = solved.get(&0) {
            p.outputs.push(("g_n".to_string(), g_n));
        }
        if let Some(den) = g_n_den {
            p.outputs.push(("g_n_denominator".to_string(), den));
        }
        p
    }

    /// Programs for the time derivatives of functions of the state along the
    /// flow: the unknowns they contain are solved and bound first.
    pub fn rates_of(d: &Derivation, functions: &[(&str, &Poly)]) -> Program {
        let mut p = Program::default();
        let mut bound = HashMap::new();
        p.bind_aux(&d.model.aux, &mut bound);
        p.solve_blocks(&d.solution, &mut bound);
        for (name, f) in functions {
            let id = p.dag.poly(f, &bound);
            p.outputs.push((name.to_string(), id));
        }
        p
    }

    /// Programs for scalar functions of the vector state.
    pub fn vector_functions(
        v: &crate::vector_form::VectorForm,
        functions: &[(&str, &Poly)],
    ) -> Program {
        let mut p = Program::default();
        p.dag.factor_every_common = true;
        let mut bound = HashMap::new();
        p.bind_aux(&v.aux, &mut bound);
        for (name, f) in functions {
            let id = p.dag.poly(f, &bound);
            p.outputs.push((name.to_string(), id));
        }
        p
    }

    /// Solves the blocks of `sol` into nodes, binding each unknown in `bound`;
    /// returns the unknowns' nodes and the determinant of g_n's block.
    fn solve_blocks(
        &mut self,
        sol: &crate::solve::Solution,
        bound: &mut HashMap<Var, NodeId>,
    ) -> (HashMap<usize, NodeId>, Option<NodeId>) {
        let p = self;
        let bound = &mut *bound;
        let matrices: Vec<Vec<Vec<NodeId>>> = sol
            .blocks
            .iter()
            .map(|block| {
                block
                    .matrix
                    .iter()
                    .map(|row| row.iter().map(|e| p.dag.poly(e, bound)).collect())
                    .collect()
            })
            .collect();
        let dets: Vec<NodeId> = matrices.iter().map(|m| p.dag.determinant(m)).collect();
        let inverses = p.reciprocals(&dets);
        let mut solved: HashMap<usize, NodeId> = HashMap::new();
        let mut g_n_den = None;
        for (b, block) in sol.blocks.iter().enumerate() {
            let matrix = &matrices[b];
            if block
                .unknowns
                .iter()
                .any(|&u| sol.unknowns[u] == Var::NormalForce)
            {
                g_n_den = Some(dets[b]);
            }
            // a single equation whose coefficient is one term (m, I3, I1 sin(theta)):
            // divide exactly where the right-hand side allows, multiply the rest by 1/A
            if let ([u], [rhs], Some((m, c))) = (
                block.unknowns.as_slice(),
                block.rhs.as_slice(),
                block.matrix[0][0].as_term(),
            ) {
                let (quotient, rest) = rhs.divide_by_term(m, c);
                // 1/A enters the remainder as a variable, so that with a constant A
                // it joins the parameter-only coefficients
                let inverse = Var::Inverse(b as u16);
                bound.insert(inverse.clone(), inverses[b]);
                let value = p
                    .dag
                    .poly(&(&quotient + &(&rest * &Poly::var(inverse))), bound);
                solved.insert(*u, value);
                bound.insert(sol.unknowns[*u].clone(), value);
                continue;
            }
            let rhs: Vec<NodeId> = block.rhs.iter().map(|r| p.dag.poly(r, bound)).collect();
            for (j, &uj) in block.unknowns.iter().enumerate() {
                let mut num = p.dag.constant(0.0);
                for (i, &r) in rhs.iter().enumerate() {
                    let minor: Vec<Vec<NodeId>> = matrix
                        .iter()
                        .enumerate()
                        .filter(|(k, _)| *k != i)
                        .map(|(_, row)| {
                            row.iter()
                                .enumerate()
                                .filter(|(l, _)| *l != j)
                                .map(|(_, &x)| x)
                                .collect()
                        })
                        .collect();
                    let c = p.dag.determinant(&minor);
                    let t = p.dag.mul(r, c);
                    num = if (i + j) % 2 == 0 {
                        p.dag.add(num, t)
                    } else {
                        p.dag.sub(num, t)
                    };
                }
                let u = p.dag.mul(num, inverses[b]);
                solved.insert(uj, u);
            }
            for &u in &block.unknowns {
                bound.insert(sol.unknowns[u].clone(), solved[&u]);
            }
        }
        (solved, g_n_den)
    }

    /// The reciprocals of `values`.
    fn reciprocals(&mut self, values: &[NodeId]) -> Vec<NodeId> {
        let only = self.parameter_only();
        let one = self.dag.constant(1.0);
        let mut out = vec![one; values.len()];
        let varying: Vec<usize> = (0..values.len()).filter(|&i| !only[values[i]]).collect();
        for (i, &v) in values.iter().enumerate() {
            if only[v] {
                out[i] = self.dag.div(one, v);
            }
        }
        // Each state-dependent determinant gets its own division: they run in
        // parallel, where one shared division (1/d_i = prod_{j != i} d_j / prod d)
        // would put extra multiplications on the critical path.
        for &i in &varying {
            out[i] = self.dag.div(one, values[i]);
        }
        out
    }

    /// Programs for scalar functions of the state, such as the energy.
    pub fn functions(d: &Derivation, functions: &[(&str, &Poly)]) -> Program {
        let mut p = Program::default();
        let mut bound = HashMap::new();
        p.bind_aux(&d.model.aux, &mut bound);
        for (name, f) in functions {
            let id = p.dag.poly(f, &bound);
            p.outputs.push((name.to_string(), id));
        }
        p
    }

    /// Adds the partial derivatives of the outputs `names` with respect to
    /// each of `inputs` (forward-mode differentiation on the DAG: every node's
    /// derivative is a node, and equal derivatives are shared). `Var::Theta`
    /// stands for the angle, through `sin(theta)` and `cos(theta)`. The new
    /// outputs are named `d(name)/d(input)`.
    pub fn add_jacobian(&mut self, names: &[&str], inputs: &[Var]) {
        let roots: Vec<(String, NodeId)> = self
            .outputs
            .iter()
            .filter(|(n, _)| names.contains(&n.as_str()))
            .cloned()
            .collect();
        let ids: Vec<NodeId> = roots.iter().map(|(_, id)| *id).collect();
        let live = self.live_from(&ids);
        let count = self.dag.nodes.len();
        for x in inputs {
            let zero = self.dag.constant(0.0);
            let one = self.dag.constant(1.0);
            let mut d = vec![zero; count];
            for k in 0..count {
                if !live[k] {
                    continue;
                }
                d[k] = match self.dag.nodes[k].clone() {
                    Node::Const(_) => zero,
                    Node::Input(v) if &v == x => one,
                    Node::Input(Var::Sin) if *x == Var::Theta => self.dag.input(Var::Cos),
                    Node::Input(Var::Cos) if *x == Var::Theta => {
                        let s = self.dag.input(Var::Sin);
                        self.dag.neg(s)
                    }
                    Node::Input(_) => zero,
                    Node::Binary(Op::Add, a, b) => self.dag.add(d[a], d[b]),
                    Node::Binary(Op::Sub, a, b) => self.dag.sub(d[a], d[b]),
                    Node::Binary(Op::Mul, a, b) => {
                        let l = self.dag.mul(d[a], b);
                        let r = self.dag.mul(a, d[b]);
                        self.dag.add(l, r)
                    }
                    Node::Binary(Op::Div, a, b) => {
                        // (a/b)' = (a' - (a/b) b') / b
                        let t = self.dag.mul(k, d[b]);
                        let n = self.dag.sub(d[a], t);
                        self.dag.div(n, b)
                    }
                    Node::Neg(a) => self.dag.neg(d[a]),
                    Node::InvSqrt(a) => {
                        // (a^(-1/2))' = -1/2 a^(-3/2) a'
                        let k2 = self.dag.mul(k, k);
                        let k3 = self.dag.mul(k2, k);
                        let half = self.dag.constant(-0.5);
                        let c = self.dag.mul(half, k3);
                        self.dag.mul(c, d[a])
                    }
                };
            }
            for (name, id) in &roots {
                self.outputs.push((format!("d({name})/d({x})"), d[*id]));
            }
        }
    }

    /// The output named `name`.
    pub fn output(&self, name: &str) -> Option<NodeId> {
        self.outputs
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, id)| *id)
    }

    /// Which nodes the outputs `names` need (all outputs when `names` is empty).
    pub fn live(&self, names: &[&str]) -> Vec<bool> {
        let roots: Vec<NodeId> = self
            .outputs
            .iter()
            .filter(|(n, _)| names.is_empty() || names.contains(&n.as_str()))
            .map(|(_, id)| *id)
            .collect();
        self.live_from(&roots)
    }

    /// Which nodes the nodes `roots` need.
    pub fn live_from(&self, roots: &[NodeId]) -> Vec<bool> {
        let mut live = vec![false; self.dag.nodes.len()];
        for &id in roots {
            live[id] = true;
        }
        for k in (0..self.dag.nodes.len()).rev() {
            if !live[k] {
                continue;
            }
            match self.dag.nodes[k] {
                Node::Binary(_, a, b) => {
                    live[a] = true;
                    live[b] = true;
                }
                Node::Neg(a) | Node::InvSqrt(a) => live[a] = true,
                Node::Const(_) | Node::Input(_) => {}
            }
        }
        live
    }

    /// Which nodes depend on the parameters and constants alone: loop
    /// invariants of an integration, computed once per body.
    pub fn parameter_only(&self) -> Vec<bool> {
        self.dag.parameter_only.clone()
    }

    /// The parameter-only operations the outputs `names` use directly: the
    /// values a prepared body stores so that each evaluation skips them.
    pub fn hoisted(&self, names: &[&str]) -> Vec<NodeId> {
        let live = self.live(names);
        let only = self.parameter_only();
        // operations and the parameters themselves; constants stay inline
        let is_op = |k: usize| !matches!(self.dag.nodes[k], Node::Const(_));
        let mut needed = vec![false; self.dag.nodes.len()];
        for (k, n) in self.dag.nodes.iter().enumerate() {
            if !live[k] || only[k] {
                continue;
            }
            let children: &[NodeId] = match n {
                Node::Binary(_, a, b) => &[*a, *b],
                Node::Neg(a) | Node::InvSqrt(a) => std::slice::from_ref(a),
                _ => &[],
            };
            for &c in children {
                if only[c] && is_op(c) {
                    needed[c] = true;
                }
            }
        }
        for (n, id) in &self.outputs {
            if (names.is_empty() || names.contains(&n.as_str())) && only[*id] && is_op(*id) {
                needed[*id] = true;
            }
        }
        (0..needed.len()).filter(|&k| needed[k]).collect()
    }

    /// The number of arithmetic operations the outputs `names` need.
    pub fn operation_count(&self, names: &[&str]) -> usize {
        self.live(names)
            .iter()
            .zip(&self.dag.nodes)
            .filter(|(l, n)| **l && matches!(n, Node::Binary(..) | Node::Neg(_) | Node::InvSqrt(_)))
            .count()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn equal_subexpressions_are_one_node() {
        let mut dag = Dag::default();
        let x = dag.input(Var::param("x"));
        let y = dag.input(Var::param("y"));
        let a = dag.mul(x, y);
        let b = dag.mul(y, x);
        assert_eq!(a, b);
        let s1 = dag.add(a, x);
        let s2 = dag.add(x, b);
        assert_eq!(s1, s2);
    }

    #[test]
    fn folding_and_identities() {
        let mut dag = Dag::default();
        let x = dag.input(Var::param("x"));
        let one = dag.constant(1.0);
        let zero = dag.constant(0.0);
        assert_eq!(dag.mul(x, one), x);
        assert_eq!(dag.add(zero, x), x);
        let two = dag.constant(2.0);
        let three = dag.constant(3.0);
        let six = dag.mul(two, three);
        assert_eq!(dag.nodes()[six].as_const(), Some(6.0));
        let nx = dag.neg(x);
        assert_eq!(dag.neg(nx), x);
    }

    /// A factor of the parameters common to every term comes out once:
    /// `c R (L_x e3_x + L_y e3_y + L_z e3_z) + c R^2 v_x` is evaluated as the
    /// polynomial is, with one multiplication per product of the state plus
    /// one for the factor, not one more per term.
    #[test]
    fn a_common_parameter_factor_comes_out_once() {
        let (c, r) = (Poly::param("c"), Poly::param("R"));
        let v = |k: VecCoord| Poly::var(Var::Vector(k));
        let dot = &(&(&v(VecCoord::LX) * &v(VecCoord::E3X))
            + &(&v(VecCoord::LY) * &v(VecCoord::E3Y)))
            + &(&v(VecCoord::LZ) * &v(VecCoord::E3Z));
        let p = &(&(&c * &r) * &dot) + &(&(&(&c * &r) * &r) * &v(VecCoord::VX));
        let mut dag = Dag::default();
        let id = dag.poly(&p, &HashMap::new());
        let env = |var: &Var| match var {
            Var::Param(n) if &**n == "c" => 0.37,
            Var::Param(_) => 1.9,
            Var::Vector(k) => 0.5 + *k as usize as f64 * 0.61,
            _ => 0.0,
        };
        let (got, want) = (dag.eval(id, &env), p.eval(&env));
        assert!(
            (got - want).abs() <= 1e-14 * want.abs(),
            "{got} against {want}"
        );
        let prog = Program {
            dag,
            outputs: vec![("p".into(), id)],
        };
        // the parameters' products (c R, then R once more) and the state's:
        // L.e3 (3 multiplications, 2 additions), R v_x, the sum and the
        // factor (3 operations): 10 at most, where a multiplication by c R
        // per term would need 12
        let count = prog.operation_count(&[]);
        assert!(count <= 10, "{count} operations");
    }

    #[test]
    fn horner_form_evaluates_like_the_polynomial() {
        let (x, y) = (Poly::param("x"), Poly::param("y"));
        let p = &(&(&(&x * &x) * &y) + &(&x * &y).scale(&crate::poly::int(3))) - &Poly::int(7);
        let mut dag = Dag::default();
        let id = dag.poly(&p, &HashMap::new());
        let env = |v: &Var| match v {
            Var::Param(n) if &**n == "x" => 1.7,
            Var::Param(_) => -0.3,
            _ => 0.0,
        };
        assert!((dag.eval(id, &env) - p.eval(&env)).abs() < 1e-12);
        // x*(x*y + 3y) - 7 shares y: at most 4 multiplications and additions
        let prog = Program {
            dag,
            outputs: vec![("p".into(), id)],
        };
        assert!(
            prog.operation_count(&[]) <= 5,
            "{}",
            prog.operation_count(&[])
        );
    }
}
