//! Code generation: the engine's programs become plain `f64` Rust. This module
//! never reads attributes; it sees only the derivation.

use crate::parse::BodyInput;
use proc_macro2::{Ident, Literal, Span, TokenStream};
use quote::{format_ident, quote};
use std::collections::HashMap;
use tt_symbolic::dag::{Node, NodeId, Op, Program};
use tt_symbolic::{Derivation, Description, Motion, Var};

/// Emits straight-line Rust for parts of a program.
struct Emitter<'a> {
    program: &'a Program,
    /// Nodes read from a prepared body's stored values (`self.values[slot]`)
    /// instead of being computed; parameter-only nodes not listed are skipped.
    hoisted: Option<&'a HashMap<NodeId, usize>>,
}

impl Emitter<'_> {
    fn temp(k: NodeId) -> Ident {
        Ident::new(&format!("t{k}"), Span::mixed_site())
    }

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

    fn operand(&self, k: NodeId) -> TokenStream {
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
    fn statements(&self, targets: &[NodeId]) -> TokenStream {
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
    fn emit(&self, names: &[&str]) -> (TokenStream, Vec<TokenStream>) {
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
}

/// The statements and the row-major entries of the Jacobian of the outputs
/// `names` of `program` with respect to `inputs`.
fn jacobian(program: &Program, names: &[&str], inputs: &[Var]) -> (TokenStream, Vec<TokenStream>) {
    let mut with_jacobian = program.clone();
    with_jacobian.add_jacobian(names, inputs);
    let entries: Vec<String> = names
        .iter()
        .flat_map(|n| inputs.iter().map(move |x| format!("d({n})/d({x})")))
        .collect();
    let refs: Vec<&str> = entries.iter().map(String::as_str).collect();
    Emitter {
        program: &with_jacobian,
        hoisted: None,
    }
    .emit(&refs)
}

/// All generated items for a body.
pub fn body(input: &BodyInput<'_>, description: &Description, d: &Derivation) -> TokenStream {
    // a declared quantity of the same name replaces the generated function
    let declared = |name: &str| description.quantities.iter().any(|q| q.name == name);
    let ident = input.ident;
    let planar = d.model.motion == Motion::Planar;
    let rates = Program::rates(d);
    let mut functions: Vec<(&str, &tt_symbolic::Poly)> = vec![("energy", &d.energy)];
    if let Some(j) = &d.jellett {
        functions.push(("jellett", j));
    }
    let funcs = Program::functions(d, &functions);
    let re = Emitter {
        program: &rates,
        hoisted: None,
    };
    let fe = Emitter {
        program: &funcs,
        hoisted: None,
    };

    let (state_ty, rates_ty) = match (planar, d.model.rolling) {
        (true, _) => (
            quote!(::tt_model::PlanarState),
            quote!(::tt_model::PlanarRates),
        ),
        (false, true) => (
            quote!(::tt_model::RollingState),
            quote!(::tt_model::RollingRates),
        ),
        (false, false) => (
            quote!(::tt_model::EulerState),
            quote!(::tt_model::EulerRates),
        ),
    };
    // the rates of the state's velocity coordinates (not g_n, nor a rolling body's contact force)
    let coordinate_rates: Vec<&str> = d.coords.iter().map(|c| c.rate_name()).collect();
    let unknown_names: Vec<String> = rates
        .outputs
        .iter()
        .map(|(n, _)| n.clone())
        .filter(|n| n != "g_n_denominator")
        .collect();
    let unknown_refs: Vec<&str> = unknown_names.iter().map(String::as_str).collect();
    let unknown_idents: Vec<Ident> = unknown_names
        .iter()
        .map(|n| format_ident!("{}", n))
        .collect();

    let (rates_body, rates_outs) = re.emit(&unknown_refs);
    // the Jacobian of the first-order right-hand side, by differentiating the program
    let derivative_names: Vec<&str> = coordinate_rates.clone();
    let inputs: Vec<Var> = std::iter::once(Var::Theta)
        .chain(d.coords.iter().map(|&c| Var::State(c)))
        .collect();
    let (jacobian_body, jacobian_outs) = jacobian(&rates, &derivative_names, &inputs);
    let n_state = inputs.len();
    let jacobian_len = n_state * n_state;
    // row 0 is d(theta)/dt = theta_dot
    let jacobian_slots = n_state..jacobian_len;
    // the prepared body: parameter-only subexpressions computed once
    let hoisted = rates.hoisted(&unknown_refs);
    let slots: HashMap<NodeId, usize> = hoisted.iter().enumerate().map(|(i, &k)| (k, i)).collect();
    let n_values = hoisted.len();
    let pe = Emitter {
        program: &rates,
        hoisted: Some(&slots),
    };
    let (prepared_body, prepared_outs) = pe.emit(&unknown_refs);
    let values_body = re.statements(&hoisted);
    let values: Vec<TokenStream> = hoisted.iter().map(|&k| re.operand(k)).collect();
    let prepared = format_ident!("{}Prepared", ident);
    let vis = input.vis;
    let prepared_doc = format!(
        "[`{ident}`] prepared for many evaluations: the {n_values} parameter-only subexpressions \
         of its equations of motion computed once (by [`{ident}::prepare`]), so that each \
         evaluation of the rates does only the work that depends on the state."
    );
    let (gn_body, gn_out) = re.emit(&["g_n"]);
    let (den_body, den_out) = re.emit(&["g_n_denominator"]);
    let (energy_body, energy_out) = fe.emit(&["energy"]);
    let gn_out = &gn_out[0];
    let den_out = &den_out[0];
    let energy_out = &energy_out[0];
    let ops = rates.operation_count(&unknown_refs);
    let blocks: Vec<String> = d
        .solution
        .blocks
        .iter()
        .map(|b| {
            let us: Vec<String> = b
                .unknowns
                .iter()
                .map(|&u| d.solution.unknowns[u].to_string())
                .collect();
            format!("({})", us.join(", "))
        })
        .collect();
    let rates_doc = format!(
        "The highest derivatives and the normal force at `state`, derived at compile time from the \
         Newton-Euler equations: solved block by block in the order {}, {ops} arithmetic operations \
         after common subexpressions are shared. In the Euler-angle form the result is singular where \
         sin(theta) = 0.",
        blocks.join(" -> ")
    );

    let energy_item = if declared("energy") {
        quote!()
    } else {
        let rate = match tt_symbolic::mechanics::time_derivative(&d.energy, &d.model) {
            Ok(rate) => rate,
            Err(e) => {
                let message = e.message;
                return quote!(::core::compile_error!(#message););
            }
        };
        let rate_program = Program::rates_of(d, &[("energy_rate", &rate)]);
        let rate_emitter = Emitter {
            program: &rate_program,
            hoisted: None,
        };
        let (rate_body, rate_out) = rate_emitter.emit(&["energy_rate"]);
        let rate_out = &rate_out[0];
        quote! {
            /// The time derivative of the total energy along the derived flow (for a
            /// friction law F_f it is F_f . v_A).
            #[allow(non_snake_case, unused_variables, clippy::all)]
            pub fn energy_rate(&self, state: &#state_ty) -> f64 {
                #rate_body
                #rate_out
            }

            /// The total energy `E = 1/2 m |s'|^2 + 1/2 omega . L + m g s . ez`, with the
            /// height of the centre of mass `s . ez = -a . ez` from the contact constraint.
            #[allow(non_snake_case, unused_variables, clippy::all)]
            #[inline]
            pub fn energy(&self, state: &#state_ty) -> f64 {
                #energy_body
                #energy_out
            }
        }
    };
    let jellett_item = if d.jellett.is_some() && !declared("jellett") {
        let (jb, jo) = fe.emit(&["jellett"]);
        let jo = &jo[0];
        quote! {
            /// The Jellett integral `lambda = -L . a`, conserved along the motion (the
            /// macro proved `d lambda/dt = 0` along the derived flow at compile time).
            #[allow(non_snake_case, unused_variables, clippy::all)]
            #[inline]
            pub fn jellett(&self, state: &#state_ty) -> f64 {
                #jb
                #jo
            }
        }
    } else {
        quote!()
    };

    let fields = &input.fields;
    let field_names: Vec<String> = fields.iter().map(|f| f.to_string()).collect();
    let n_params = fields.len();
    let indices = 0..n_params;
    let state_names = d.state_names();
    let dim = state_names.len();
    let rate_names: Vec<String> = std::iter::once("theta_dot".to_string())
        .chain(coordinate_rates.iter().map(|n| n.to_string()))
        .collect();
    let mut output_names: Vec<String> = unknown_names.clone();
    output_names.push("energy".into());
    if d.jellett.is_some() {
        output_names.push("jellett".into());
    }
    let output_count = output_names.len();
    let derivative_idents: Vec<Ident> = coordinate_rates
        .iter()
        .map(|n| format_ident!("{}", n))
        .collect();
    let derivative_slots = 1..(1 + derivative_idents.len());
    // the first-order right-hand side written out of `self.rates`, the same for
    // the body and its prepared form
    let write_rhs = quote! {
        let state = <#state_ty>::from_slice(y);
        let r = self.rates(&state);
        let dydt: &mut [f64; #dim] = match dydt.try_into() {
            ::core::result::Result::Ok(d) => d,
            ::core::result::Result::Err(_) => {
                panic!("dydt has {} entries; this body's state has {}", dydt.len(), #dim)
            }
        };
        dydt[0] = state.theta_dot;
        #( dydt[#derivative_slots] = r.#derivative_idents; )*
    };
    let output_slots = 0..unknown_idents.len();
    let energy_slot = unknown_idents.len();
    let jellett_out = if d.jellett.is_some() {
        let slot = energy_slot + 1;
        quote!(out[#slot] = self.jellett(&state);)
    } else {
        quote!()
    };
    let text = description.to_string();
    // the rules on the parameter values
    let rule_polys: Vec<(String, &tt_symbolic::Poly)> = d
        .model
        .rules
        .iter()
        .enumerate()
        .flat_map(|(i, r)| [(format!("l{i}"), &r.lhs), (format!("r{i}"), &r.rhs)])
        .collect();
    let rule_refs: Vec<(&str, &tt_symbolic::Poly)> =
        rule_polys.iter().map(|(n, p)| (n.as_str(), *p)).collect();
    let rule_program = Program::functions(d, &rule_refs);
    let rule_emitter = Emitter {
        program: &rule_program,
        hoisted: None,
    };
    let mut rule_checks = TokenStream::new();
    for (i, r) in d.model.rules.iter().enumerate() {
        let (body, outs) = rule_emitter.emit(&[format!("l{i}").as_str(), format!("r{i}").as_str()]);
        let (l, rr) = (&outs[0], &outs[1]);
        let holds = match r.op {
            tt_symbolic::expr::CmpOp::Lt => quote!(#l < #rr),
            tt_symbolic::expr::CmpOp::Le => quote!(#l <= #rr),
            tt_symbolic::expr::CmpOp::Gt => quote!(#l > #rr),
            tt_symbolic::expr::CmpOp::Ge => quote!(#l >= #rr),
        };
        let subject = &r.subject;
        let value = if d.model.params.contains(subject) {
            let id = format_ident!("{}", subject);
            quote!(self.#id)
        } else {
            quote!(::core::f64::NAN)
        };
        let rule = &r.text;
        rule_checks.extend(quote! {
            {
                #body
                if !(#holds) {
                    return ::core::result::Result::Err(::tt_model::ParameterError::Invalid {
                        parameter: #subject,
                        value: #value,
                        rule: #rule,
                    });
                }
            }
        });
    }

    quote! {
        impl #ident {
            #[doc = #rates_doc]
            #[allow(non_snake_case, unused_variables, clippy::all)]
            #[inline]
            pub fn rates(&self, state: &#state_ty) -> #rates_ty {
                #rates_body
                #rates_ty { #( #unknown_idents: #rates_outs ),* }
            }

            /// The Jacobian of the first-order right-hand side at `state`, row-major
            /// (`[i * n + j]` = d(dy_i/dt)/dy_j), derived by differentiating the generated
            /// program (forward mode on its shared subexpressions).
            #[allow(non_snake_case, unused_variables, clippy::all)]
            pub fn jacobian(&self, state: &#state_ty) -> [f64; #jacobian_len] {
                #jacobian_body
                let mut jac = [0.0f64; #jacobian_len];
                jac[1] = 1.0;
                #( jac[#jacobian_slots] = #jacobian_outs; )*
                jac
            }

            /// Checks the parameter values: every one finite, and the rules the physics
            /// implies or the description requires (positive mass, gravity and moments of
            /// inertia, I3 <= 2 I1, non-negative friction, ...). `from_parameters` calls it.
            #[allow(non_snake_case, unused_variables, clippy::all)]
            pub fn validate(&self) -> ::core::result::Result<(), ::tt_model::ParameterError> {
                #( if !self.#fields.is_finite() {
                    return ::core::result::Result::Err(::tt_model::ParameterError::NotFinite {
                        parameter: #field_names,
                        value: self.#fields,
                    });
                } )*
                #rule_checks
                ::core::result::Result::Ok(())
            }

            /// The normal force `g_n` at `state`, from the contact constraint
            /// `ez . (s + a) = 0` differentiated twice.
            #[allow(non_snake_case, unused_variables, clippy::all)]
            #[inline]
            pub fn g_n(&self, state: &#state_ty) -> f64 {
                #gn_body
                #gn_out
            }

            /// The denominator of `g_n` (the determinant of the block of the linear system
            /// that determines it): where it vanishes the model is not defined.
            #[allow(non_snake_case, unused_variables, clippy::all)]
            #[inline]
            pub fn g_n_denominator(&self, state: &#state_ty) -> f64 {
                #den_body
                #den_out
            }

            #energy_item

            #jellett_item
        }

        #[doc = #prepared_doc]
        #[derive(Debug, Clone, Copy, PartialEq)]
        #vis struct #prepared {
            values: [f64; #n_values],
        }

        impl #ident {
            /// Computes the parameter-only subexpressions of the equations of motion once,
            /// for integrators and other loops that evaluate the rates many times.
            #[allow(non_snake_case, unused_variables, clippy::all)]
            pub fn prepare(&self) -> #prepared {
                #values_body
                #prepared { values: [#(#values),*] }
            }
        }

        impl #prepared {
            /// The same as the body's `rates`, with the parameter-only work done beforehand.
            #[allow(non_snake_case, unused_variables, clippy::all)]
            #[inline]
            pub fn rates(&self, state: &#state_ty) -> #rates_ty {
                #prepared_body
                #rates_ty { #( #unknown_idents: #prepared_outs ),* }
            }
        }

        impl ::tt_model::PreparedBody for #prepared {
            #[inline]
            fn rhs(&self, y: &[f64], dydt: &mut [f64]) {
                #write_rhs
            }
        }

        impl ::tt_model::ContactBody for #ident {
            type Prepared = #prepared;

            fn prepare(&self) -> #prepared {
                #ident::prepare(self)
            }

            const PARAMETERS: &'static [&'static str] = &[#(#field_names),*];
            const STATE: &'static [&'static str] = &[#(#state_names),*];
            const RATES: &'static [&'static str] = &[#(#rate_names),*];
            const OUTPUTS: &'static [&'static str] = &[#(#output_names),*];

            fn from_parameters(values: &[f64]) -> ::core::result::Result<Self, ::tt_model::ParameterError> {
                if values.len() != #n_params {
                    return ::core::result::Result::Err(::tt_model::ParameterError::WrongCount {
                        expected: #n_params,
                        got: values.len(),
                    });
                }
                let body = Self { #( #fields: values[#indices] ),* };
                body.validate()?;
                ::core::result::Result::Ok(body)
            }

            fn parameters(&self) -> ::std::vec::Vec<f64> {
                ::std::vec![#( self.#fields ),*]
            }

            #[inline]
            fn rhs(&self, y: &[f64], dydt: &mut [f64]) {
                #write_rhs
            }

            fn jacobian(&self, y: &[f64], jac: &mut [f64]) -> bool {
                let j = #ident::jacobian(self, &<#state_ty>::from_slice(y));
                jac.copy_from_slice(&j);
                true
            }

            fn outputs(&self, y: &[f64], out: &mut [f64]) {
                debug_assert_eq!(out.len(), #output_count);
                let state = <#state_ty>::from_slice(y);
                let r = self.rates(&state);
                #( out[#output_slots] = r.#unknown_idents; )*
                out[#energy_slot] = self.energy(&state);
                #jellett_out
            }

            #[inline]
            fn normal_force(&self, y: &[f64]) -> f64 {
                self.g_n(&<#state_ty>::from_slice(y))
            }

            #[inline]
            fn normal_force_denominator(&self, y: &[f64]) -> f64 {
                self.g_n_denominator(&<#state_ty>::from_slice(y))
            }

            #[inline]
            fn total_energy(&self, y: &[f64]) -> f64 {
                self.energy(&<#state_ty>::from_slice(y))
            }

            fn description() -> &'static str {
                #text
            }
        }

        const _: () = {
            // the state has as many coordinates as the body's state type
            assert!(<#state_ty>::DIM == #dim);
        };
    }
}

/// The vector form's items: typed functions, the maps between the forms, a
/// prepared type and `impl VectorForm`.
pub fn vector_form(
    input: &BodyInput<'_>,
    d: &Derivation,
    v: &tt_symbolic::VectorForm,
) -> TokenStream {
    use tt_symbolic::{Poly, Vec3};
    let ident = input.ident;
    let vis = input.vis;
    let rates = Program::vector_rates(v);
    let names: Vec<&str> = v.rates.iter().map(|(c, _)| c.rate_name()).collect();
    let mut with_g_n = names.clone();
    with_g_n.push("g_n");
    let rate_idents: Vec<Ident> = with_g_n.iter().map(|n| format_ident!("{}", n)).collect();
    let plain = Emitter {
        program: &rates,
        hoisted: None,
    };
    let (rates_body, rates_outs) = plain.emit(&with_g_n);
    let (gn_body, gn_out) = plain.emit(&["g_n"]);
    let (den_body, den_out) = plain.emit(&["g_n_denominator"]);
    let (gn_out, den_out) = (&gn_out[0], &den_out[0]);

    let inputs: Vec<Var> = tt_symbolic::VecCoord::ALL
        .iter()
        .map(|&c| Var::Vector(c))
        .collect();
    let (jacobian_body, jacobian_outs) = jacobian(&rates, &names, &inputs);

    let hoisted = rates.hoisted(&with_g_n);
    let slots: HashMap<NodeId, usize> = hoisted.iter().enumerate().map(|(i, &k)| (k, i)).collect();
    let n_values = hoisted.len();
    let prepared_emitter = Emitter {
        program: &rates,
        hoisted: Some(&slots),
    };
    let (prepared_body, prepared_outs) = prepared_emitter.emit(&with_g_n);
    let values_body = plain.statements(&hoisted);
    let values: Vec<TokenStream> = hoisted.iter().map(|&k| plain.operand(k)).collect();
    let prepared = format_ident!("{}VectorPrepared", ident);

    // energy, Jellett integral, omega x a and the inertia, in the vector state
    let (i1, i3) = (&v.inertia.0, &v.inertia.1);
    let functions = Program::vector_functions(
        v,
        &[
            ("energy", &v.energy),
            ("jellett", &v.jellett),
            ("wxa_x", v.omega_cross_a.component(0)),
            ("wxa_y", v.omega_cross_a.component(1)),
            ("I1", i1),
            ("I3", i3),
        ],
    );
    let fe = Emitter {
        program: &functions,
        hoisted: None,
    };
    let (energy_body, energy_out) = fe.emit(&["energy"]);
    let (jellett_body, jellett_out) = fe.emit(&["jellett"]);
    let (back_body, back_out) = fe.emit(&["wxa_x", "wxa_y", "I1", "I3"]);
    let (energy_out, jellett_out) = (&energy_out[0], &jellett_out[0]);
    let (wxa_x, wxa_y, inertia1, inertia3) =
        (&back_out[0], &back_out[1], &back_out[2], &back_out[3]);

    // Euler -> vector with the frame K at phi = 0: X = x, Y = y, Z = ez
    let (x, y, ez) = (Vec3::x(), Vec3::y(), Vec3::ez());
    let to_vector: Vec<(String, Poly)> = vec![
        ("L_x".into(), d.angular_momentum.dot(&x)),
        ("L_y".into(), d.angular_momentum.dot(&y)),
        ("L_z".into(), d.angular_momentum.dot(&ez)),
        ("e3_x".into(), Vec3::e3().dot(&x)),
        ("e3_y".into(), Vec3::e3().dot(&y)),
        ("e3_z".into(), Vec3::e3().dot(&ez)),
        ("r_dot_x".into(), d.cm_velocity.dot(&x)),
        ("r_dot_y".into(), d.cm_velocity.dot(&y)),
    ];
    let to_vector_refs: Vec<(&str, &Poly)> =
        to_vector.iter().map(|(n, p)| (n.as_str(), p)).collect();
    let map = Program::functions(d, &to_vector_refs);
    let me = Emitter {
        program: &map,
        hoisted: None,
    };
    let map_names: Vec<&str> = to_vector.iter().map(|(n, _)| n.as_str()).collect();
    let (map_body, map_outs) = me.emit(&map_names);
    let map_idents: Vec<Ident> = map_names.iter().map(|n| format_ident!("{}", n)).collect();

    let prepared_doc = format!(
        "The vector form of [`{ident}`] prepared for many evaluations: {n_values} parameter-only \
         subexpressions computed once by [`{ident}::prepare_vector`]."
    );
    quote! {
        impl #ident {
            /// The vector form's right-hand side: dL/dt = a x F, de3/dt = omega x e3,
            /// m r'' = F (horizontal), and g_n, derived at compile time. No coordinate singularity.
            #[allow(non_snake_case, unused_variables, clippy::all)]
            #[inline]
            pub fn vector_rates(&self, state: &::tt_model::VectorState) -> ::tt_model::VectorRates {
                #rates_body
                ::tt_model::VectorRates { #( #rate_idents: #rates_outs ),* }
            }

            /// The Jacobian of the vector form's right-hand side, row-major 8 x 8.
            #[allow(non_snake_case, unused_variables, clippy::all)]
            pub fn vector_jacobian(&self, state: &::tt_model::VectorState) -> [f64; 64] {
                #jacobian_body
                [#(#jacobian_outs),*]
            }

            /// g_n at a vector state.
            #[allow(non_snake_case, unused_variables, clippy::all)]
            pub fn vector_g_n(&self, state: &::tt_model::VectorState) -> f64 {
                #gn_body
                #gn_out
            }

            /// The denominator of g_n at a vector state: where it vanishes the model is not defined.
            #[allow(non_snake_case, unused_variables, clippy::all)]
            pub fn vector_g_n_denominator(&self, state: &::tt_model::VectorState) -> f64 {
                #den_body
                #den_out
            }

            /// The total energy at a vector state.
            #[allow(non_snake_case, unused_variables, clippy::all)]
            pub fn vector_energy(&self, state: &::tt_model::VectorState) -> f64 {
                #energy_body
                #energy_out
            }

            /// The Jellett integral -L . a at a vector state.
            #[allow(non_snake_case, unused_variables, clippy::all)]
            pub fn vector_jellett(&self, state: &::tt_model::VectorState) -> f64 {
                #jellett_body
                #jellett_out
            }

            /// The vector state of an Euler state, the frame K taken at phi = 0 (X = x, Y = y).
            #[allow(non_snake_case, unused_variables, clippy::all)]
            pub fn to_vector_state(&self, state: &::tt_model::EulerState) -> ::tt_model::VectorState {
                #map_body
                ::tt_model::VectorState { #( #map_idents: #map_outs ),* }
            }

            /// The Euler state of a vector state. The Euler angles are singular where
            /// sin(theta) = 0: there phi_dot is not finite.
            #[allow(non_snake_case, unused_variables, clippy::all)]
            pub fn to_euler_state(&self, state: &::tt_model::VectorState) -> ::tt_model::EulerState {
                #back_body
                let sin_theta = (state.e3_x * state.e3_x + state.e3_y * state.e3_y).sqrt();
                let cos_theta = state.e3_z;
                // the horizontal unit vectors x (towards e3) and y of the frame K
                let (x0, x1) = if sin_theta > 0.0 {
                    (state.e3_x / sin_theta, state.e3_y / sin_theta)
                } else {
                    (1.0, 0.0)
                };
                let l_e1 = cos_theta * (state.L_x * x0 + state.L_y * x1) - sin_theta * state.L_z;
                let l_e2 = -state.L_x * x1 + state.L_y * x0;
                let l_e3 = state.L_x * state.e3_x + state.L_y * state.e3_y + state.L_z * state.e3_z;
                let v_x = state.r_dot_x + #wxa_x;
                let v_y = state.r_dot_y + #wxa_y;
                ::tt_model::EulerState {
                    theta: sin_theta.atan2(cos_theta),
                    theta_dot: l_e2 / #inertia1,
                    phi_dot: -l_e1 / (#inertia1 * sin_theta),
                    omega3: l_e3 / #inertia3,
                    nu_x: v_x * x0 + v_y * x1,
                    nu_y: -v_x * x1 + v_y * x0,
                }
            }

            /// Computes the vector form's parameter-only subexpressions once.
            #[allow(non_snake_case, unused_variables, clippy::all)]
            pub fn prepare_vector(&self) -> #prepared {
                #values_body
                #prepared { values: [#(#values),*] }
            }
        }

        #[doc = #prepared_doc]
        #[derive(Debug, Clone, Copy, PartialEq)]
        #vis struct #prepared {
            values: [f64; #n_values],
        }

        impl #prepared {
            /// The same as the body's `vector_rates`, with the parameter-only work done beforehand.
            #[allow(non_snake_case, unused_variables, clippy::all)]
            #[inline]
            pub fn vector_rates(&self, state: &::tt_model::VectorState) -> ::tt_model::VectorRates {
                #prepared_body
                ::tt_model::VectorRates { #( #rate_idents: #prepared_outs ),* }
            }
        }

        impl ::tt_model::PreparedBody for #prepared {
            #[inline]
            fn rhs(&self, y: &[f64], dydt: &mut [f64]) {
                let r = self.vector_rates(&::tt_model::VectorState::from_slice(y));
                dydt.copy_from_slice(&r.to_array());
            }
        }

        impl ::tt_model::VectorForm for #ident {
            type VectorPrepared = #prepared;

            fn prepare_vector(&self) -> #prepared {
                #ident::prepare_vector(self)
            }

            fn vector_rhs(&self, y: &[f64], dydt: &mut [f64]) {
                let r = self.vector_rates(&::tt_model::VectorState::from_slice(y));
                dydt.copy_from_slice(&r.to_array());
            }

            fn vector_jacobian(&self, y: &[f64], jac: &mut [f64]) {
                jac.copy_from_slice(&#ident::vector_jacobian(self, &::tt_model::VectorState::from_slice(y)));
            }

            fn vector_normal_force(&self, y: &[f64]) -> f64 {
                self.vector_g_n(&::tt_model::VectorState::from_slice(y))
            }

            fn vector_normal_force_denominator(&self, y: &[f64]) -> f64 {
                self.vector_g_n_denominator(&::tt_model::VectorState::from_slice(y))
            }

            fn vector_total_energy(&self, y: &[f64]) -> f64 {
                self.vector_energy(&::tt_model::VectorState::from_slice(y))
            }

            fn vector_jellett_integral(&self, y: &[f64]) -> f64 {
                self.vector_jellett(&::tt_model::VectorState::from_slice(y))
            }

            fn euler_to_vector(&self, euler: &[f64]) -> [f64; 8] {
                self.to_vector_state(&::tt_model::EulerState::from_slice(euler)).to_array()
            }

            fn vector_to_euler(&self, y: &[f64]) -> [f64; 6] {
                self.to_euler_state(&::tt_model::VectorState::from_slice(y)).to_array()
            }
        }
    }
}

/// The declared quantities: `name(&self, state)` and `name_rate(&self, state)`,
/// the value and its time derivative along the derived flow.
pub fn quantities(
    input: &BodyInput<'_>,
    d: &Derivation,
    quantities: &[tt_symbolic::mechanics::DerivedQuantity],
) -> TokenStream {
    if quantities.is_empty() {
        return quote!();
    }
    let ident = input.ident;
    let state_ty = match (d.model.motion == Motion::Planar, d.model.rolling) {
        (true, _) => quote!(::tt_model::PlanarState),
        (false, true) => quote!(::tt_model::RollingState),
        (false, false) => quote!(::tt_model::EulerState),
    };
    let values: Vec<(&str, &tt_symbolic::Poly)> = quantities
        .iter()
        .map(|q| (q.name.as_str(), &q.value))
        .collect();
    let rates: Vec<(&str, &tt_symbolic::Poly)> = quantities
        .iter()
        .map(|q| (q.name.as_str(), &q.rate))
        .collect();
    let value_program = Program::functions(d, &values);
    let rate_program = Program::rates_of(d, &rates);
    let ve = Emitter {
        program: &value_program,
        hoisted: None,
    };
    let re = Emitter {
        program: &rate_program,
        hoisted: None,
    };
    let mut items = TokenStream::new();
    for q in quantities {
        let (vb, vo) = ve.emit(&[q.name.as_str()]);
        let (rb, ro) = re.emit(&[q.name.as_str()]);
        let (vo, ro) = (&vo[0], &ro[0]);
        let name = format_ident!("{}", q.name);
        let rate_name = format_ident!("{}_rate", q.name);
        let doc = if q.conserved {
            format!(
                "The declared quantity `{}`, proven conserved at compile time.",
                q.name
            )
        } else {
            format!("The declared quantity `{}`.", q.name)
        };
        let rate_doc = if q.conserved {
            format!(
                "The time derivative of `{}` along the flow: identically zero (kept for checks).",
                q.name
            )
        } else {
            format!(
                "The time derivative of `{}` along the derived flow.",
                q.name
            )
        };
        items.extend(quote! {
            #[doc = #doc]
            #[allow(non_snake_case, unused_variables, clippy::all)]
            pub fn #name(&self, state: &#state_ty) -> f64 {
                #vb
                #vo
            }

            #[doc = #rate_doc]
            #[allow(non_snake_case, unused_variables, clippy::all)]
            pub fn #rate_name(&self, state: &#state_ty) -> f64 {
                #rb
                #ro
            }
        });
    }
    quote! {
        impl #ident {
            #items
        }
    }
}
