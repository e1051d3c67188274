//! An interpreter for the straight-line programs of [`crate::dag`]: a
//! program's live nodes compiled to a flat tape of register instructions, for
//! bodies derived at run time (a body file) where the macro would emit Rust.
//!
//! Compiling binds the parameters: every node of the parameters alone is
//! computed once, at compile time, into a constant register (the work a
//! prepared body stores), so each evaluation runs only the instructions that
//! depend on the state. The instructions do the same `f64` operations as the
//! Rust the macro emits for the program (`sin_cos` of theta, `1.0 / x.sqrt()`
//! for an inverse root, `1.0 / p` for a parameter's reciprocal) on the same
//! operands, so an interpreted body computes what its compiled twin computes,
//! bit for bit; they are only reordered (by level, then grouped by operation,
//! see `schedule`) so that evaluating dispatches once per run of one
//! operation.
//!
//! ```
//! use std::collections::HashMap;
//! use tt_symbolic::dag::{Dag, Program};
//! use tt_symbolic::tape::Tape;
//! use tt_symbolic::{Coord, Poly, Var};
//! // p = R * nu_x - 3
//! let p = &(&Poly::param("R") * &Poly::var(Var::State(Coord::NuX))) - &Poly::int(3);
//! let mut dag = Dag::default();
//! let id = dag.poly(&p, &HashMap::new());
//! let program = Program { dag, outputs: vec![("p".into(), id)] };
//! let state = [Var::Theta, Var::State(Coord::NuX)];
//! let tape = Tape::compile(&program, &["p"], &state, &|name| (name == "R").then_some(2.0)).unwrap();
//! let mut out = [0.0];
//! tape.eval(&[0.1, 5.0], &mut out);
//! assert_eq!(out[0], 7.0);
//! ```

use crate::dag::{Node, NodeId, Op, Program};
use crate::var::Var;
use std::cell::RefCell;

/// One instruction: `regs[dst] = regs[a] op regs[b]`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct Ins {
    op: Code,
    dst: u32,
    a: u32,
    b: u32,
}

/// The operation of an instruction.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Code {
    /// `a + b`.
    Add,
    /// `a - b`.
    Sub,
    /// `a * b`.
    Mul,
    /// `a / b`.
    Div,
    /// `-a`.
    Neg,
    /// `1.0 / a.sqrt()`.
    InvSqrt,
}

/// Where the value of an input register comes from at each evaluation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Source {
    /// The state's coordinate `i`.
    State(usize),
    /// `sin(theta)`, theta being state coordinate `i`.
    Sin(usize),
    /// `cos(theta)`, theta being state coordinate `i`.
    Cos(usize),
}

/// A tape as a code generator reads it (see [`Tape::listing`]): what it
/// computes, without the values of its constants. Two tapes of one program
/// and state compiled with different parameter values have equal listings;
/// only their [`Tape::constants`] differ.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub struct Listing {
    /// The registers below this hold the constants and the inputs;
    /// instruction `k` writes register `first + k`.
    pub first: usize,
    /// The input registers and what each holds.
    pub inputs: Vec<(u32, Source)>,
    /// The instructions in order: the operation and its operands (the
    /// second ignored by the unary operations), each a register below the
    /// one the instruction writes.
    pub instructions: Vec<(Code, u32, u32)>,
    /// The register of each output.
    pub outputs: Vec<u32>,
}

impl Listing {
    /// The number of state coordinates the tape reads (one more than the
    /// largest index it reads).
    pub fn state_len(&self) -> usize {
        self.inputs
            .iter()
            .map(|(_, s)| match s {
                Source::State(i) | Source::Sin(i) | Source::Cos(i) => i + 1,
            })
            .max()
            .unwrap_or(0)
    }
}

/// A compiled program: instructions over a register file whose constant part
/// (numbers, parameters and everything computed from them alone) is filled
/// once.
#[derive(Debug, Clone)]
pub struct Tape {
    /// The operands of the instructions, grouped into runs of one operation
    /// (see [`schedule`]); instruction `k` writes register `first + k`, and its
    /// operands are registers below that (checked when compiled).
    code: Vec<[u32; 2]>,
    /// The register the first instruction writes: those below hold the
    /// constants and the inputs.
    first: usize,
    /// The runs of `code`: its operation and the end of each (the next starts there).
    runs: Vec<(Code, u32)>,
    /// Registers read from the state at each evaluation.
    inputs: Vec<(u32, Source)>,
    /// The register of each output.
    outputs: Vec<u32>,
    /// The register file: constants filled, the rest scratch.
    regs: RefCell<Vec<f64>>,
    /// How the registers that depend on the parameters were filled, in the
    /// order they were: [`Tape::with_parameters`] fills them again.
    recipes: Vec<(u32, Recipe)>,
}

/// How a constant register that depends on the parameters is computed.
#[derive(Debug, Clone, PartialEq)]
enum Recipe {
    /// The parameter's value.
    Param(std::sync::Arc<str>),
    /// `1.0 / p` of the parameter `p`.
    Reciprocal(std::sync::Arc<str>),
    /// `regs[a] op regs[b]`, of registers filled before.
    Apply(Code, u32, u32),
}

/// Why a program cannot be compiled.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum TapeError {
    /// An output the program does not have.
    NoOutput(String),
    /// A parameter without a value.
    NoParameter(String),
    /// An input that is neither a parameter nor one of the state's coordinates.
    NotAnInput(String),
}

impl std::fmt::Display for TapeError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            TapeError::NoOutput(n) => write!(f, "the program has no output `{n}`"),
            TapeError::NoParameter(n) => write!(f, "the parameter `{n}` has no value"),
            TapeError::NotAnInput(v) => write!(f, "`{v}` is not an input of the state"),
        }
    }
}

impl std::error::Error for TapeError {}

fn apply(op: Code, x: f64, y: f64) -> f64 {
    match op {
        Code::Add => x + y,
        Code::Sub => x - y,
        Code::Mul => x * y,
        Code::Div => x / y,
        Code::Neg => -x,
        Code::InvSqrt => 1.0 / x.sqrt(),
    }
}

/// Orders the instructions (given in an order where each comes after those
/// whose results it reads) by level, a level holding the instructions whose
/// operands were all computed in earlier levels, and within a level by
/// operation, into runs of one operation each (a level's last run and the
/// next level's first merge when their operation is the same). Evaluating then dispatches
/// once per run instead of once per instruction, and no instruction reads a
/// register written in its own level (so the processor can overlap a level's
/// instructions without waiting on memory). Only independent instructions
/// change places, so every value is what the given order computes, bit for
/// bit. `registers` is the size of the register file.
fn schedule(code: Vec<Ins>, registers: usize) -> (Vec<Ins>, Vec<(Code, u32)>) {
    // the level at which each register is written (inputs and constants: 0)
    let mut written = vec![0u32; registers];
    let mut keyed: Vec<(u32, u8, usize, Ins)> = code
        .iter()
        .enumerate()
        .map(|(k, ins)| {
            let level = 1 + written[ins.a as usize].max(written[ins.b as usize]);
            written[ins.dst as usize] = level;
            (level, ins.op as u8, k, *ins)
        })
        .collect();
    keyed.sort_unstable_by_key(|(level, op, k, _)| (*level, *op, *k));
    let mut runs: Vec<(Code, u32)> = Vec::new();
    let order: Vec<Ins> = keyed.into_iter().map(|(.., ins)| ins).collect();
    for (k, ins) in order.iter().enumerate() {
        match runs.last_mut() {
            Some((op, end)) if *op == ins.op => *end += 1,
            _ => runs.push((ins.op, k as u32 + 1)),
        }
    }
    (order, runs)
}

/// The tape of the scheduled instructions `code` (with their `runs`) over
/// the register file `regs`: the registers renumbered so that those no
/// instruction writes (constants, inputs) come first, in their order, and
/// the scheduled instruction k writes the k-th register after them; the
/// operands, the inputs and the outputs follow the renumbering.
///
/// # Panics
///
/// If an instruction reads a register written by a later one, or outside
/// the file: never, for the tapes [`Tape::compile`] schedules; this check is
/// what makes [`Tape::eval`]'s unchecked register accesses sound.
fn renumber(
    code: Vec<Ins>,
    runs: Vec<(Code, u32)>,
    inputs: Vec<(u32, Source)>,
    outputs: Vec<u32>,
    regs: Vec<f64>,
    recipes: Vec<(u32, Recipe)>,
) -> Tape {
    let mut written = vec![false; regs.len()];
    for ins in &code {
        written[ins.dst as usize] = true;
    }
    let mut new = vec![u32::MAX; regs.len()];
    let mut file = Vec::with_capacity(regs.len());
    for (r, value) in regs.iter().enumerate() {
        if !written[r] {
            new[r] = file.len() as u32;
            file.push(*value);
        }
    }
    let first = file.len();
    for (k, ins) in code.iter().enumerate() {
        new[ins.dst as usize] = (first + k) as u32;
    }
    file.resize(first + code.len(), 0.0);
    let operands: Vec<[u32; 2]> = code
        .iter()
        .enumerate()
        .map(|(k, ins)| {
            let [a, b] = [new[ins.a as usize], new[ins.b as usize]];
            assert!(
                (a as usize) < first + k && (b as usize) < first + k,
                "an instruction reads a register not yet written"
            );
            [a, b]
        })
        .collect();
    Tape {
        code: operands,
        first,
        runs,
        inputs: inputs
            .into_iter()
            .map(|(r, s)| (new[r as usize], s))
            .collect(),
        outputs: outputs.into_iter().map(|r| new[r as usize]).collect(),
        regs: RefCell::new(file),
        recipes: recipes
            .into_iter()
            .map(|(r, recipe)| {
                let recipe = match recipe {
                    Recipe::Apply(op, a, b) => Recipe::Apply(op, new[a as usize], new[b as usize]),
                    other => other,
                };
                (new[r as usize], recipe)
            })
            .collect(),
    }
}

impl Tape {
    /// Compiles the outputs `names` of `program` for a state whose
    /// coordinates are `state` (`Var::Theta` for theta, whose sine and cosine
    /// the program reads; `Var::State` or `Var::Vector` for the others), with
    /// the parameters' values from `param`.
    pub fn compile(
        program: &Program,
        names: &[&str],
        state: &[Var],
        param: &dyn Fn(&str) -> Option<f64>,
    ) -> Result<Tape, TapeError> {
        let roots: Vec<NodeId> = names
            .iter()
            .map(|n| {
                program
                    .output(n)
                    .ok_or_else(|| TapeError::NoOutput(n.to_string()))
            })
            .collect::<Result<_, _>>()?;
        let live = program.live_from(&roots);
        let only = program.parameter_only();
        let nodes = program.dag.nodes();
        let mut reg: Vec<u32> = vec![u32::MAX; nodes.len()];
        let mut regs: Vec<f64> = Vec::new();
        let mut code = Vec::new();
        let mut inputs = Vec::new();
        let mut recipes = Vec::new();
        let theta = state.iter().position(|v| *v == Var::Theta);
        for (k, node) in nodes.iter().enumerate() {
            if !live[k] {
                continue;
            }
            let r = regs.len() as u32;
            reg[k] = r;
            let value = |id: NodeId, regs: &[f64]| regs[reg[id] as usize];
            let constant = match node {
                Node::Const(bits) => Some(f64::from_bits(*bits)),
                Node::Input(Var::Param(name)) => {
                    recipes.push((r, Recipe::Param(name.clone())));
                    Some(param(name).ok_or_else(|| TapeError::NoParameter(name.to_string()))?)
                }
                Node::Input(Var::Reciprocal(name)) => {
                    recipes.push((r, Recipe::Reciprocal(name.clone())));
                    Some(
                        1.0 / param(name)
                            .ok_or_else(|| TapeError::NoParameter(name.to_string()))?,
                    )
                }
                Node::Input(v) => {
                    let source = match v {
                        Var::Sin | Var::Cos | Var::Theta => {
                            let i = theta.ok_or_else(|| TapeError::NotAnInput(v.to_string()))?;
                            match v {
                                Var::Sin => Source::Sin(i),
                                Var::Cos => Source::Cos(i),
                                _ => Source::State(i),
                            }
                        }
                        other => Source::State(
                            state
                                .iter()
                                .position(|s| s == other)
                                .ok_or_else(|| TapeError::NotAnInput(other.to_string()))?,
                        ),
                    };
                    inputs.push((r, source));
                    None
                }
                Node::Binary(op, a, b) => {
                    let op = match op {
                        Op::Add => Code::Add,
                        Op::Sub => Code::Sub,
                        Op::Mul => Code::Mul,
                        Op::Div => Code::Div,
                    };
                    if only[k] {
                        recipes.push((r, Recipe::Apply(op, reg[*a], reg[*b])));
                        Some(apply(op, value(*a, &regs), value(*b, &regs)))
                    } else {
                        code.push(Ins {
                            op,
                            dst: r,
                            a: reg[*a],
                            b: reg[*b],
                        });
                        None
                    }
                }
                Node::Neg(a) | Node::InvSqrt(a) => {
                    let op = if matches!(node, Node::Neg(_)) {
                        Code::Neg
                    } else {
                        Code::InvSqrt
                    };
                    if only[k] {
                        recipes.push((r, Recipe::Apply(op, reg[*a], reg[*a])));
                        Some(apply(op, value(*a, &regs), 0.0))
                    } else {
                        code.push(Ins {
                            op,
                            dst: r,
                            a: reg[*a],
                            b: reg[*a],
                        });
                        None
                    }
                }
            };
            regs.push(constant.unwrap_or(0.0));
        }
        let (code, runs) = schedule(code, regs.len());
        let outputs: Vec<u32> = roots.iter().map(|&id| reg[id]).collect();
        Ok(renumber(code, runs, inputs, outputs, regs, recipes))
    }

    /// The tape compiled with the parameters' values from `param` instead:
    /// the registers that depend on them filled again, by the operations
    /// and in the order [`Tape::compile`] fills them, so the tape is the one
    /// `compile` would give, bit for bit, without walking the program.
    ///
    /// ```
    /// use std::collections::HashMap;
    /// use tt_symbolic::dag::{Dag, Program};
    /// use tt_symbolic::tape::Tape;
    /// use tt_symbolic::{Coord, Poly, Var};
    /// // p = (R + 1/R) * nu_x
    /// let r = Poly::param("R");
    /// let p = &(&r + &Poly::var(Var::Reciprocal("R".into()))) * &Poly::var(Var::State(Coord::NuX));
    /// let mut dag = Dag::default();
    /// let id = dag.poly(&p, &HashMap::new());
    /// let program = Program { dag, outputs: vec![("p".into(), id)] };
    /// let state = [Var::Theta, Var::State(Coord::NuX)];
    /// let two = Tape::compile(&program, &["p"], &state, &|_| Some(2.0)).unwrap();
    /// let four = two.with_parameters(&|_| Some(4.0)).unwrap();
    /// assert_eq!(four.eval_one(&[0.0, 3.0]), (4.0 + 0.25) * 3.0);
    /// assert_eq!(two.eval_one(&[0.0, 3.0]), (2.0 + 0.5) * 3.0);
    /// ```
    pub fn with_parameters(&self, param: &dyn Fn(&str) -> Option<f64>) -> Result<Tape, TapeError> {
        let mut file = self.regs.borrow().clone();
        let value =
            |name: &str| param(name).ok_or_else(|| TapeError::NoParameter(name.to_string()));
        for (r, recipe) in &self.recipes {
            file[*r as usize] = match recipe {
                Recipe::Param(name) => value(name)?,
                Recipe::Reciprocal(name) => 1.0 / value(name)?,
                Recipe::Apply(op, a, b) => apply(*op, file[*a as usize], file[*b as usize]),
            };
        }
        Ok(Tape {
            regs: RefCell::new(file),
            ..self.clone()
        })
    }

    /// The number of outputs.
    pub fn len(&self) -> usize {
        self.outputs.len()
    }

    /// Whether the tape has no outputs.
    pub fn is_empty(&self) -> bool {
        self.outputs.is_empty()
    }

    /// What the tape computes, for a code generator (`tt-jit` compiles it
    /// to machine code).
    pub fn listing(&self) -> Listing {
        let mut instructions = Vec::with_capacity(self.code.len());
        let mut k = 0;
        for &(op, end) in &self.runs {
            for [a, b] in &self.code[k..end as usize] {
                instructions.push((op, *a, *b));
            }
            k = end as usize;
        }
        Listing {
            first: self.first,
            inputs: self.inputs.clone(),
            instructions,
            outputs: self.outputs.clone(),
        }
    }

    /// The values of the registers below [`Listing::first`]: the constants
    /// (numbers, parameters and what is computed from them alone); the
    /// input registers among them hold 0.
    pub fn constants(&self) -> Vec<f64> {
        let mut values = self.regs.borrow()[..self.first].to_vec();
        for (r, _) in &self.inputs {
            values[*r as usize] = 0.0;
        }
        values
    }

    /// The number of instructions run at each evaluation.
    pub fn instructions(&self) -> usize {
        self.code.len()
    }

    /// Evaluates the outputs at the state `y` into `out` (one value per
    /// output, in the order compiled). No allocation.
    ///
    /// # Panics
    ///
    /// If `y` is shorter than the state compiled for or `out` shorter than
    /// the outputs.
    pub fn eval(&self, y: &[f64], out: &mut [f64]) {
        let mut regs = self.regs.borrow_mut();
        let regs = regs.as_mut_slice();
        let mut sin_cos = None;
        for &(r, source) in &self.inputs {
            regs[r as usize] = match source {
                Source::State(i) => y[i],
                Source::Sin(i) => sin_cos.get_or_insert_with(|| y[i].sin_cos()).0,
                Source::Cos(i) => sin_cos.get_or_insert_with(|| y[i].sin_cos()).1,
            };
        }
        let base = regs.as_mut_ptr();
        let mut k = 0;
        for &(op, end) in &self.runs {
            let run = &self.code[k..end as usize];
            let first = self.first + k;
            k = end as usize;
            // SAFETY: `renumber` made instruction k write register
            // `self.first + k` and read registers below it, and sized the
            // register file for every instruction's result: each offset is
            // inside `regs`, borrowed mutably for the whole evaluation.
            let (get, set) = (
                |r: u32| unsafe { *base.add(r as usize) },
                |d: usize, v: f64| unsafe { *base.add(d) = v },
            );
            // one dispatch per run: each loop below is a single operation
            match op {
                Code::Add => {
                    for (d, [a, b]) in (first..).zip(run) {
                        set(d, get(*a) + get(*b))
                    }
                }
                Code::Sub => {
                    for (d, [a, b]) in (first..).zip(run) {
                        set(d, get(*a) - get(*b))
                    }
                }
                Code::Mul => {
                    for (d, [a, b]) in (first..).zip(run) {
                        set(d, get(*a) * get(*b))
                    }
                }
                Code::Div => {
                    for (d, [a, b]) in (first..).zip(run) {
                        set(d, get(*a) / get(*b))
                    }
                }
                Code::Neg => {
                    for (d, [a, _]) in (first..).zip(run) {
                        set(d, -get(*a))
                    }
                }
                Code::InvSqrt => {
                    for (d, [a, _]) in (first..).zip(run) {
                        set(d, 1.0 / get(*a).sqrt())
                    }
                }
            }
        }
        for (o, &r) in out.iter_mut().zip(&self.outputs) {
            *o = regs[r as usize];
        }
    }

    /// The single output's value at `y` (the first output's, if there are several).
    pub fn eval_one(&self, y: &[f64]) -> f64 {
        let mut out = [0.0];
        self.eval(y, &mut out);
        out[0]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dag::Dag;
    use crate::{Coord, Poly};
    use std::collections::HashMap;

    #[test]
    fn tape_agrees_with_the_dag() {
        let (r, nu) = (Poly::param("R"), Poly::var(Var::State(Coord::NuX)));
        let (s, c) = (Poly::var(Var::Sin), Poly::var(Var::Cos));
        let p = &(&(&r * &nu) * &s) - &(&(&c * &c) * &r);
        let mut dag = Dag::default();
        let id = dag.poly(&p, &HashMap::new());
        let inv = dag.inv_sqrt(id);
        let program = Program {
            dag,
            outputs: vec![("p".into(), id), ("q".into(), inv)],
        };
        let state = [Var::Theta, Var::State(Coord::NuX)];
        let tape = Tape::compile(&program, &["p", "q"], &state, &|_| Some(0.7)).unwrap();
        let y: [f64; 2] = [0.3, 5.0]; // p > 0: its inverse root is real
        let env = |v: &Var| match v {
            Var::Param(_) => 0.7,
            Var::Sin => y[0].sin(),
            Var::Cos => y[0].cos(),
            Var::State(_) => y[1],
            _ => f64::NAN,
        };
        let mut out = [0.0; 2];
        tape.eval(&y, &mut out);
        assert_eq!(out[0], program.dag.eval(id, &env));
        assert_eq!(out[1], program.dag.eval(inv, &env));
        assert!(Tape::compile(&program, &["z"], &state, &|_| Some(1.0)).is_err());
        assert!(Tape::compile(&program, &["p"], &state, &|_| None).is_err());
    }

    #[test]
    fn with_parameters_gives_the_tape_compile_gives() {
        // parameters, a reciprocal and products of them in and out of the state part
        let (r, q) = (Poly::param("R"), Poly::param("Q"));
        let inv = Poly::var(Var::Reciprocal("Q".into()));
        let (nu, s) = (Poly::var(Var::State(Coord::NuX)), Poly::var(Var::Sin));
        let p = &(&(&(&r * &q) - &inv) * &nu) + &(&(&r * &r) * &s);
        let mut dag = Dag::default();
        let id = dag.poly(&p, &HashMap::new());
        let square = dag.mul(id, id);
        let root = dag.inv_sqrt(square);
        let program = Program {
            dag,
            outputs: vec![("p".into(), id), ("q".into(), root)],
        };
        let state = [Var::Theta, Var::State(Coord::NuX)];
        let first = |n: &str| Some(if n == "R" { 0.3 } else { 1.7 });
        let second = |n: &str| Some(if n == "R" { -2.5 } else { 0.09 });
        let a = Tape::compile(&program, &["p", "q"], &state, &first).unwrap();
        let b = Tape::compile(&program, &["p", "q"], &state, &second).unwrap();
        let rebound = a.with_parameters(&second).unwrap();
        assert_eq!(rebound.listing(), b.listing());
        let bits = |t: &Tape| {
            t.constants()
                .iter()
                .map(|v| v.to_bits())
                .collect::<Vec<_>>()
        };
        assert_eq!(bits(&rebound), bits(&b));
        assert_ne!(bits(&a), bits(&b), "the parameters change the constants");
        let (mut x, mut y) = ([0.0; 2], [0.0; 2]);
        rebound.eval(&[0.4, 1.5], &mut x);
        b.eval(&[0.4, 1.5], &mut y);
        assert_eq!(x.map(f64::to_bits), y.map(f64::to_bits));
        assert_eq!(
            a.with_parameters(&|n| (n == "R").then_some(1.0))
                .unwrap_err(),
            TapeError::NoParameter("Q".into())
        );
    }
}
