//! The emitter: straight-line `f64` statements from the engine's DAG programs.

use proc_macro2::{Ident, Literal, Span, TokenStream};
use quote::{format_ident, quote};
use std::collections::HashMap;
use tt_symbolic::Var;
use tt_symbolic::dag::{Node, NodeId, Op, Program};

/// Emits straight-line Rust for parts of a program.
pub(crate) struct Emitter<'a> {
    program: &'a Program,
    /// Nodes read from a prepared body's stored values (`self.values[slot]`)
    /// instead of being computed; parameter-only nodes not listed are skipped.
    hoisted: Option<&'a HashMap<NodeId, usize>>,
}

impl<'a> Emitter<'a> {
    /// An emitter that computes every node of `program` it needs.
    pub(crate) fn new(program: &'a Program) -> Self {
        Emitter {
            program,
            hoisted: None,
        }
    }

    /// An emitter that reads the nodes of `slots` from a prepared body's stored
    /// values and skips the other parameter-only nodes.
    fn with_hoisted(program: &'a Program, slots: &'a HashMap<NodeId, usize>) -> Self {
        Emitter {
            program,
            hoisted: Some(slots),
        }
    }
}

impl Emitter<'_> {
    /// The name of the temporary holding node `k`.
    fn temp(k: NodeId) -> Ident {
        Ident::new(&format!("t{k}"), Span::mixed_site())
    }

    /// The expression reading the input `v`.
    fn input(v: &Var) -> TokenStream {
        match v {
            Var::Param(name) => {
                let id = format_ident!("{}", &**name);
                quote!(self.#id)
            }
            Var::Reciprocal(name) => {
                let id = format_ident!("{}", &**name);
                quote!((1.0f64 / self.#id))
            }
            Var::Vector(c) => {
                let id = format_ident!("{}", c.name());
                quote!(#id)
            }
            Var::State(c) => {
                let id = format_ident!("{}", c.name());
                quote!(#id)
            }
            Var::Sin => quote!(sin_theta),
            Var::Cos => quote!(cos_theta),
            Var::Theta => quote!(theta),
            // Unknowns and auxiliaries are always bound to nodes.
            Var::Rate(_)
            | Var::NormalForce
            | Var::ContactForce(_)
            | Var::Aux(_)
            | Var::Inverse(_) => {
                quote!(::core::f64::NAN)
            }
        }
    }

    /// The expression for node `k` as an operand: a literal, an input or a temporary.
    pub(crate) fn operand(&self, k: NodeId) -> TokenStream {
        if self.hoisted.is_some_and(|h| h.contains_key(&k)) {
            let t = Self::temp(k);
            return quote!(#t);
        }
        match &self.program.dag.nodes()[k] {
            Node::Const(bits) => {
                let x = f64::from_bits(*bits);
                let lit = Literal::f64_suffixed(x.abs());
                if x < 0.0 {
                    quote!((-#lit))
                } else {
                    quote!(#lit)
                }
            }
            Node::Input(v) => Self::input(v),
            _ => {
                let t = Self::temp(k);
                quote!(#t)
            }
        }
    }

    /// The statements computing the nodes `targets` from `state` (and `self`).
    pub(crate) fn statements(&self, targets: &[NodeId]) -> TokenStream {
        let live = self.program.live_from(targets);
        let only = self.program.parameter_only();
        let nodes = self.program.dag.nodes();
        let (mut uses_sin, mut uses_cos, mut uses_theta) = (false, false, false);
        let mut body = TokenStream::new();
        for (k, n) in nodes.iter().enumerate() {
            if !live[k] {
                continue;
            }
            match n {
                Node::Input(Var::Sin) => uses_sin = true,
                Node::Input(Var::Cos) => uses_cos = true,
                Node::Input(Var::Theta) => uses_theta = true,
                Node::Input(Var::State(c)) => {
                    let id = format_ident!("{}", c.name());
                    body.extend(quote!(let #id: f64 = state.#id;));
                }
                Node::Input(Var::Vector(c)) => {
                    let id = format_ident!("{}", c.name());
                    body.extend(quote!(let #id: f64 = state.#id;));
                }
                _ => {}
            }
        }
        if uses_theta {
            body.extend(quote!(let theta: f64 = state.theta;));
        }
        match (uses_sin, uses_cos) {
            (true, true) => {
                body.extend(quote!(let (sin_theta, cos_theta) = state.theta.sin_cos();))
            }
            (true, false) => body.extend(quote!(let sin_theta: f64 = state.theta.sin();)),
            (false, true) => body.extend(quote!(let cos_theta: f64 = state.theta.cos();)),
            (false, false) => {}
        }
        for (k, n) in nodes.iter().enumerate() {
            if !live[k] {
                continue;
            }
            let t = Self::temp(k);
            if let Some(h) = self.hoisted {
                if let Some(slot) = h.get(&k) {
                    body.extend(quote!(let #t: f64 = self.values[#slot];));
                    continue;
                }
                if only[k] {
                    continue;
                }
            }
            let value = match n {
                Node::Binary(op, a, b) => {
                    let (a, b) = (self.operand(*a), self.operand(*b));
                    match op {
                        Op::Add => quote!(#a + #b),
                        Op::Sub => quote!(#a - #b),
                        Op::Mul => quote!(#a * #b),
                        Op::Div => quote!(#a / #b),
                    }
                }
                Node::Neg(a) => {
                    let a = self.operand(*a);
                    quote!(-#a)
                }
                Node::InvSqrt(a) => {
                    let a = self.operand(*a);
                    quote!(1.0f64 / #a.sqrt())
                }
                Node::Const(_) | Node::Input(_) => continue,
            };
            body.extend(quote!(let #t: f64 = #value;));
        }
        body
    }

    /// The statements computing the outputs `names`, and each output's operand.
    pub(crate) fn emit(&self, names: &[&str]) -> (TokenStream, Vec<TokenStream>) {
        let ids: Vec<Option<NodeId>> = names.iter().map(|n| self.program.output(n)).collect();
        let targets: Vec<NodeId> = ids.iter().flatten().copied().collect();
        let body = self.statements(&targets);
        let outs = ids
            .iter()
            .map(|id| match id {
                Some(id) => self.operand(*id),
                None => quote!(::core::f64::NAN),
            })
            .collect();
        (body, outs)
    }

    /// The statements and the operand of the single output `name`.
    pub(crate) fn emit_one(&self, name: &str) -> (TokenStream, TokenStream) {
        let (body, mut outs) = self.emit(&[name]);
        (body, outs.swap_remove(0))
    }
}

/// The statements and the row-major entries of the Jacobian of the outputs
/// `names` of `program` with respect to `inputs`.
pub(crate) fn jacobian(
    program: &Program,
    names: &[&str],
    inputs: &[Var],
) -> (TokenStream, Vec<TokenStream>) {
    let mut with_jacobian = program.clone();
    with_jacobian.add_jacobian(names, inputs);
    let entries: Vec<String> = names
        .iter()
        .flat_map(|n| inputs.iter().map(move |x| format!("d({n})/d({x})")))
        .collect();
    let refs: Vec<&str> = entries.iter().map(String::as_str).collect();
    Emitter::new(&with_jacobian).emit(&refs)
}

/// The parts of a prepared form of the outputs `names`: the parameter-only
/// subexpressions computed once and stored, and the rest computed per call.
pub(crate) struct Hoisted {
    /// The number of stored values.
    pub(crate) n_values: usize,
    /// The statements computing the stored values from the parameters.
    pub(crate) values_body: TokenStream,
    /// The stored values' operands, in slot order.
    pub(crate) values: Vec<TokenStream>,
    /// The statements computing the outputs from the state and the stored values.
    pub(crate) prepared_body: TokenStream,
    /// Each output's operand in the prepared form.
    pub(crate) prepared_outs: Vec<TokenStream>,
}

/// Splits the outputs `names` of `program` into the parameter-only work a
/// prepared type stores and the work left for each evaluation.
pub(crate) fn hoist(program: &Program, names: &[&str]) -> Hoisted {
    let hoisted = program.hoisted(names);
    let slots: HashMap<NodeId, usize> = hoisted.iter().enumerate().map(|(i, &k)| (k, i)).collect();
    let n_values = hoisted.len();
    let (prepared_body, prepared_outs) = Emitter::with_hoisted(program, &slots).emit(names);
    let plain = Emitter::new(program);
    let values_body = plain.statements(&hoisted);
    let values: Vec<TokenStream> = hoisted.iter().map(|&k| plain.operand(k)).collect();
    Hoisted {
        n_values,
        values_body,
        values,
        prepared_body,
        prepared_outs,
    }
}
