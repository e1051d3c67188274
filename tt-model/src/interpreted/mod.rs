//! Bodies derived at run time: [`InterpretedBody`], the equations the macro
//! would have emitted as Rust, evaluated instead as machine code made when
//! the body is built (the `jit` feature: `tt-jit`, through Cranelift) or by
//! the engine's interpreter ([`tt_symbolic::tape`]); see [`Evaluation`].
//!
//! A body described in a file (`tt simulate --body-file egg.body`) has no
//! struct and no generated code: the engine derives it when the program
//! starts ([`tt_symbolic::DerivedBody`]), and this module compiles every
//! program the macro would have turned into a method — the rates, `g_n` and
//! its denominator, the energy, the Jellett integral, the declared quantities,
//! the domain's conditions, the Jacobian, the rules on the parameter values,
//! and the vector form's — into tapes, with the parameters bound (the work a
//! prepared body stores is done once). [`InterpretedBody::euler`] and
//! [`InterpretedBody::vector`] are the two forms as [`Dynamics`], which
//! [`crate::simulate::simulate`] integrates like
//! [`crate::simulate::EulerEquations`] and [`crate::simulate::VectorEquations`].
//!
//! The programs are built exactly as the macro builds them and the tapes and
//! their machine code do the same `f64` operations on the same operands, so
//! an interpreted body gives the same numbers as its compiled twin (the
//! workspace's tests check it for every built-in body, in both evaluations).
//! [`InterpretedBody::with_parameters`] makes the body of other parameter
//! values from one built, keeping its programs and machine code.
//!
//! [`Dynamics`] hands out names and domain conditions as `&'static`; an
//! interpreted body's are made once, when it is built, and live as long as
//! the program (a few hundred bytes per body `new` builds; none for one
//! `with_parameters` makes).
//!
//! ```
//! use tt_model::interpreted::InterpretedBody;
//! use tt_model::simulate::{simulate, Options, StopReason};
//! use tt_model::{ContactBody, EulerState, TippeTop};
//! let description = tt_symbolic::Description::parse(TippeTop::description()).unwrap();
//! let derived = tt_symbolic::DerivedBody::derive(description).unwrap();
//! let values = [0.02, 9.81, 0.02, 0.3, 3.008e-6, 3.2e-6, 0.3];
//! let body = InterpretedBody::new(&derived, &values).unwrap();
//! let compiled = TippeTop::from_parameters(&values).unwrap();
//! let y = [0.4, 0.3, 2.0, 150.0, 0.01, -0.02];
//! assert_eq!(body.outputs_of(&y), {
//!     let mut out = vec![0.0; TippeTop::OUTPUTS.len()];
//!     compiled.outputs(&y, &mut out);
//!     out
//! });
//! let options = Options { t_end: 0.05, ..Options::default() };
//! let start = EulerState { theta: 0.1, omega3: 155.0, ..EulerState::default() };
//! let run = simulate(&body.vector().unwrap(), start, &options).unwrap();
//! assert_eq!(run.stop, StopReason::Completed);
//! ```

use crate::simulate::initial_state::{EULER_NAMES, coordinates, euler_from_coordinates};
use crate::simulate::{AXIS_VERTICAL_SIN_THETA, Dynamics, InputError};
use crate::{DomainCondition, EulerState, ParameterError};
use tt_symbolic::dag::Program;
use tt_symbolic::expr::CmpOp;
use tt_symbolic::tape::Tape;
use tt_symbolic::{DerivedBody, Poly, Var, VecCoord};

mod code;
pub use code::Evaluation;
use code::{Code, rebind};

/// A string made to live as long as the program, once per distinct text.
fn leak(s: &str) -> &'static str {
    crate::interned::name(s)
}

/// A list made to live as long as the program, once per distinct list.
fn leak_list<T: std::hash::Hash + Eq + Send + Sync + 'static>(items: Vec<T>) -> &'static [T] {
    crate::interned::list(items)
}

/// Compiles the outputs `names` of `program`.
fn tape(
    program: &Program,
    names: &[&str],
    state: &[Var],
    values: &dyn Fn(&str) -> Option<f64>,
) -> Tape {
    Tape::compile(program, names, state, values)
        .unwrap_or_else(|e| panic!("internal: a derived program does not compile: {e}"))
}

/// A body derived at run time, with its parameter values: every function a
/// compiled body has, interpreted. See the [module documentation](self).
#[derive(Debug)]
pub struct InterpretedBody {
    name: String,
    parameters: &'static [&'static str],
    values: Vec<f64>,
    state: &'static [&'static str],
    outputs: &'static [&'static str],
    /// The declared quantities among the outputs (after energy and jellett), and their names.
    quantities: (Vec<usize>, &'static [&'static str]),
    /// The index of `jellett` among the outputs.
    jellett: Option<usize>,
    domain_conditions: &'static [DomainCondition],
    /// The coordinates' rates (dy/dt but its first entry, theta_dot).
    rates: Code,
    /// Every output of `rates` but g_n_denominator, in order, then g_n_denominator.
    unknowns: Code,
    g_n: Code,
    g_n_denominator: Code,
    energy: Code,
    jellett_tape: Option<Code>,
    /// The declared quantities' values, after energy and jellett.
    declared: Code,
    domain: Code,
    jacobian: Code,
    vector: Option<VectorTapes>,
    /// The rules on the parameter values, compiled.
    rules: Vec<RuleCheck>,
}

/// A rule on the parameter values (`alpha < 1`): its two sides as a tape.
#[derive(Debug)]
struct RuleCheck {
    sides: Tape,
    op: CmpOp,
    /// The parameter the rule is about, if it is one of them.
    subject: &'static str,
    text: &'static str,
}

/// The vector form's tapes.
#[derive(Debug)]
struct VectorTapes {
    /// The rates, with the slot in dy/dt of each.
    rates: Code,
    slots: Vec<usize>,
    g_n: Code,
    g_n_denominator: Code,
    energy: Code,
    jellett: Code,
    /// omega x a (x, y), I1, I3: for the map back to Euler coordinates.
    back: Code,
    /// The vector state of an Euler state.
    to_vector: Code,
    domain: Code,
    jacobian: Code,
}

impl InterpretedBody {
    /// The body `derived` with the parameter values `values` (in the order of
    /// the description's parameters), checked like a compiled body's
    /// `from_parameters`: every value finite, every rule on the values holding.
    pub fn new(derived: &DerivedBody, values: &[f64]) -> Result<InterpretedBody, ParameterError> {
        InterpretedBody::with_evaluation(derived, values, Evaluation::default())
    }

    /// [`InterpretedBody::new`], its programs evaluated as `evaluation` asks.
    pub fn with_evaluation(
        derived: &DerivedBody,
        values: &[f64],
        evaluation: Evaluation,
    ) -> Result<InterpretedBody, ParameterError> {
        let description = &derived.description;
        let d = &derived.derivation;
        let parameters = leak_list(description.params.iter().map(|p| leak(p)).collect());
        if values.len() != parameters.len() {
            return Err(ParameterError::WrongCount {
                expected: parameters.len(),
                got: values.len(),
            });
        }
        let value = |name: &str| {
            parameters
                .iter()
                .position(|p| *p == name)
                .map(|i| values[i])
        };
        let rules = rule_checks(derived, parameters, values);
        check(parameters, values, &rules)?;
        let code = |program: &Program, names: &[&str], state: &[Var]| {
            Code::new(tape(program, names, state, &value), evaluation)
        };
        let state_vars: Vec<Var> = std::iter::once(Var::Theta)
            .chain(d.coords.iter().map(|&c| Var::State(c)))
            .collect();
        let state = leak_list(d.state_names());
        // the programs as the macro builds them (tt-derive's codegen)
        let rates = Program::rates(d);
        let coordinate_rates: Vec<&str> = d.coords.iter().map(|c| c.rate_name()).collect();
        let unknown_names: Vec<&str> = rates
            .outputs
            .iter()
            .map(|(n, _)| n.as_str())
            .filter(|n| *n != "g_n_denominator")
            .collect();
        let mut functions: Vec<(&str, &Poly)> = vec![("energy", &d.energy)];
        if let Some(j) = &d.jellett {
            functions.push(("jellett", j));
        }
        let functions = Program::functions(d, &functions);
        let values_of: Vec<(&str, &Poly)> = derived
            .quantities
            .iter()
            .map(|q| (q.name.as_str(), &q.value))
            .collect();
        let quantity_program = Program::functions(d, &values_of);
        let declared = |name: &str| description.quantities.iter().any(|q| q.name == name);
        let function = |name: &str| {
            if declared(name) {
                code(&quantity_program, &[name], &state_vars)
            } else {
                code(&functions, &[name], &state_vars)
            }
        };
        // the outputs: the unknowns, energy, jellett, the declared quantities
        let mut outputs: Vec<&'static str> = unknown_names.iter().map(|n| leak(n)).collect();
        outputs.push("energy");
        if d.jellett.is_some() {
            outputs.push("jellett");
        }
        let first_quantity = outputs.len();
        for q in &description.quantities {
            if !outputs.contains(&q.name.as_str()) {
                outputs.push(leak(&q.name));
            }
        }
        let declared_names: Vec<&str> = outputs[first_quantity..].to_vec();
        let quantity_slots: Vec<usize> = (first_quantity..outputs.len()).collect();
        let jellett = outputs.iter().position(|n| *n == "jellett");
        let quantity_names: Vec<&'static str> = quantity_slots
            .iter()
            .map(|&i| outputs[i])
            .filter(|n| *n != "jellett")
            .collect();
        let quantity_indices: Vec<usize> = quantity_slots
            .iter()
            .copied()
            .filter(|&i| outputs[i] != "jellett")
            .collect();
        let mut unknowns_and_den = unknown_names.clone();
        unknowns_and_den.push("g_n_denominator");
        let conditions = &d.model.domain;
        let domain_names: Vec<String> = (0..conditions.len())
            .map(|i| format!("domain{i}"))
            .collect();
        let domain_functions: Vec<(&str, &Poly)> = domain_names
            .iter()
            .map(String::as_str)
            .zip(conditions.iter().map(|c| &c.value))
            .collect();
        let domain_program = Program::functions(d, &domain_functions);
        let domain_refs: Vec<&str> = domain_names.iter().map(String::as_str).collect();
        let domain_conditions = leak_list(
            conditions
                .iter()
                .map(|c| DomainCondition {
                    text: leak(&c.text),
                    failure: leak(&c.failure),
                    strict: c.strict,
                })
                .collect(),
        );
        let mut with_jacobian = rates.clone();
        with_jacobian.add_jacobian(&coordinate_rates, &state_vars);
        let entries: Vec<String> = coordinate_rates
            .iter()
            .flat_map(|n| state_vars.iter().map(move |x| format!("d({n})/d({x})")))
            .collect();
        let entry_refs: Vec<&str> = entries.iter().map(String::as_str).collect();
        let vector = derived.vector.as_ref().map(|v| {
            let vector_vars: Vec<Var> = VecCoord::ALL.iter().map(|&c| Var::Vector(c)).collect();
            let program = Program::vector_rates(v);
            let rate_names: Vec<&str> = v.rates.iter().map(|(c, _)| c.rate_name()).collect();
            let slots = v
                .rates
                .iter()
                .map(|(c, _)| VecCoord::ALL.iter().position(|a| a == c).unwrap_or(0))
                .collect();
            let functions = Program::vector_functions(
                v,
                &[
                    ("energy", &v.energy),
                    ("jellett", &v.jellett),
                    ("wxa_x", v.omega_cross_a.component(0)),
                    ("wxa_y", v.omega_cross_a.component(1)),
                    ("I1", &v.inertia.0),
                    ("I3", &v.inertia.1),
                ],
            );
            let (x, y, ez) = (
                tt_symbolic::Vec3::x(),
                tt_symbolic::Vec3::y(),
                tt_symbolic::Vec3::ez(),
            );
            let e3 = tt_symbolic::Vec3::e3();
            let to_vector: Vec<(&str, Poly)> = vec![
                ("L_x", d.angular_momentum.dot(&x)),
                ("L_y", d.angular_momentum.dot(&y)),
                ("L_z", d.angular_momentum.dot(&ez)),
                ("e3_x", e3.dot(&x)),
                ("e3_y", e3.dot(&y)),
                ("e3_z", e3.dot(&ez)),
                ("r_dot_x", d.cm_velocity.dot(&x)),
                ("r_dot_y", d.cm_velocity.dot(&y)),
            ];
            let to_vector_refs: Vec<(&str, &Poly)> =
                to_vector.iter().map(|(n, p)| (*n, p)).collect();
            let map = Program::functions(d, &to_vector_refs);
            let map_names: Vec<&str> = to_vector.iter().map(|(n, _)| *n).collect();
            let domain_functions: Vec<(&str, &Poly)> = domain_names
                .iter()
                .map(String::as_str)
                .zip(v.domain.iter())
                .collect();
            let domain = Program::vector_functions(v, &domain_functions);
            let mut with_jacobian = program.clone();
            with_jacobian.add_jacobian(&rate_names, &vector_vars);
            let entries: Vec<String> = rate_names
                .iter()
                .flat_map(|n| vector_vars.iter().map(move |x| format!("d({n})/d({x})")))
                .collect();
            let entry_refs: Vec<&str> = entries.iter().map(String::as_str).collect();
            VectorTapes {
                rates: code(&program, &rate_names, &vector_vars),
                slots,
                g_n: code(&program, &["g_n"], &vector_vars),
                g_n_denominator: code(&program, &["g_n_denominator"], &vector_vars),
                energy: code(&functions, &["energy"], &vector_vars),
                jellett: code(&functions, &["jellett"], &vector_vars),
                back: code(&functions, &["wxa_x", "wxa_y", "I1", "I3"], &vector_vars),
                to_vector: code(&map, &map_names, &state_vars),
                domain: code(&domain, &domain_refs, &vector_vars),
                jacobian: code(&with_jacobian, &entry_refs, &vector_vars),
            }
        });
        Ok(InterpretedBody {
            name: description.name.clone(),
            parameters,
            values: values.to_vec(),
            state,
            outputs: leak_list(outputs),
            quantities: (quantity_indices, leak_list(quantity_names)),
            jellett,
            domain_conditions,
            rates: code(&rates, &coordinate_rates, &state_vars),
            unknowns: code(&rates, &unknowns_and_den, &state_vars),
            g_n: code(&rates, &["g_n"], &state_vars),
            g_n_denominator: code(&rates, &["g_n_denominator"], &state_vars),
            energy: function("energy"),
            jellett_tape: d.jellett.is_some().then(|| function("jellett")),
            declared: code(&quantity_program, &declared_names, &state_vars),
            domain: code(&domain_program, &domain_refs, &state_vars),
            jacobian: code(&with_jacobian, &entry_refs, &state_vars),
            vector,
            rules,
        })
    }

    /// This body with the parameter values `values` instead (checked as
    /// [`InterpretedBody::new`] checks them): the same programs, their
    /// constants computed again, their machine code shared. What `new`
    /// gives for `values`, bit for bit, in a small part of its time, and
    /// with nothing more made to live as long as the program (a sweep
    /// builds one body per run this way).
    pub fn with_parameters(&self, values: &[f64]) -> Result<InterpretedBody, ParameterError> {
        let parameters = self.parameters;
        if values.len() != parameters.len() {
            return Err(ParameterError::WrongCount {
                expected: parameters.len(),
                got: values.len(),
            });
        }
        let value = |name: &str| {
            parameters
                .iter()
                .position(|p| *p == name)
                .map(|i| values[i])
        };
        let rules: Vec<RuleCheck> = self
            .rules
            .iter()
            .map(|r| RuleCheck {
                sides: rebind(&r.sides, &value),
                ..*r
            })
            .collect();
        check(parameters, values, &rules)?;
        let code = |c: &Code| c.with_parameters(&value);
        Ok(InterpretedBody {
            name: self.name.clone(),
            parameters,
            values: values.to_vec(),
            state: self.state,
            outputs: self.outputs,
            quantities: self.quantities.clone(),
            jellett: self.jellett,
            domain_conditions: self.domain_conditions,
            rates: code(&self.rates),
            unknowns: code(&self.unknowns),
            g_n: code(&self.g_n),
            g_n_denominator: code(&self.g_n_denominator),
            energy: code(&self.energy),
            jellett_tape: self.jellett_tape.as_ref().map(code),
            declared: code(&self.declared),
            domain: code(&self.domain),
            jacobian: code(&self.jacobian),
            vector: self.vector.as_ref().map(|v| VectorTapes {
                rates: code(&v.rates),
                slots: v.slots.clone(),
                g_n: code(&v.g_n),
                g_n_denominator: code(&v.g_n_denominator),
                energy: code(&v.energy),
                jellett: code(&v.jellett),
                back: code(&v.back),
                to_vector: code(&v.to_vector),
                domain: code(&v.domain),
                jacobian: code(&v.jacobian),
            }),
            rules,
        })
    }

    /// How the right-hand sides are evaluated: [`Evaluation::Native`] if
    /// every program of the forms' right-hand sides (the rates and their
    /// Jacobian) runs as machine code, else [`Evaluation::Tape`].
    pub fn evaluation(&self) -> Evaluation {
        let mut codes = vec![&self.rates, &self.jacobian];
        if let Some(v) = &self.vector {
            codes.extend([&v.rates, &v.jacobian]);
        }
        if codes.iter().all(|c| c.evaluation() == Evaluation::Native) {
            Evaluation::Native
        } else {
            Evaluation::Tape
        }
    }

    /// The body's name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The parameter names ([`crate::ContactBody::PARAMETERS`] of a compiled body).
    pub fn parameter_names(&self) -> &'static [&'static str] {
        self.parameters
    }

    /// The parameter values.
    pub fn parameters(&self) -> &[f64] {
        &self.values
    }

    /// The coordinates of the Euler form's state ([`crate::ContactBody::STATE`]).
    pub fn state_names(&self) -> &'static [&'static str] {
        self.state
    }

    /// The names of [`InterpretedBody::outputs`] ([`crate::ContactBody::OUTPUTS`]).
    pub fn output_names(&self) -> &'static [&'static str] {
        self.outputs
    }

    /// The conditions of the description's domain ([`crate::ContactBody::DOMAIN`]).
    pub fn domain_conditions(&self) -> &'static [DomainCondition] {
        self.domain_conditions
    }

    /// Writes the outputs at the Euler-form state `y` ([`crate::ContactBody::outputs`]):
    /// the highest derivatives, g_n, the energy, the Jellett integral, the
    /// declared quantities.
    pub fn outputs(&self, y: &[f64], out: &mut [f64]) {
        let n = self.unknowns.len() - 1;
        let mut unknowns = vec![0.0; n + 1];
        self.unknowns.eval(y, &mut unknowns);
        out[..n].copy_from_slice(&unknowns[..n]);
        out[n] = self.energy.eval_one(y);
        let mut next = n + 1;
        if let Some(j) = &self.jellett_tape {
            out[next] = j.eval_one(y);
            next += 1;
        }
        self.declared.eval(y, &mut out[next..]);
    }

    /// [`InterpretedBody::outputs`] as a new vector.
    pub fn outputs_of(&self, y: &[f64]) -> Vec<f64> {
        let mut out = vec![0.0; self.outputs.len()];
        self.outputs(y, &mut out);
        out
    }

    /// The Euler-angle form, for [`crate::simulate::simulate`].
    pub fn euler(&self) -> InterpretedEuler<'_> {
        InterpretedEuler { body: self }
    }

    /// The vector form (L, e3, r'), where the body has one.
    pub fn vector(&self) -> Option<InterpretedVector<'_>> {
        self.vector
            .as_ref()
            .map(|tapes| InterpretedVector { body: self, tapes })
    }

    /// The vector state of the Euler-form state `euler` (its own coordinates;
    /// a longer state is cut to them), the frame K at phi = 0; `None` for a
    /// body without a vector form.
    pub fn euler_to_vector(&self, euler: &[f64]) -> Option<[f64; 8]> {
        let tapes = self.vector.as_ref()?;
        let n = self.state.len().min(euler.len());
        let mut out = [0.0; 8];
        tapes.to_vector.eval(&euler[..n], &mut out);
        Some(out)
    }
}

/// The rules on the values of `derived`, compiled with `values`.
fn rule_checks(
    derived: &DerivedBody,
    parameters: &'static [&'static str],
    values: &[f64],
) -> Vec<RuleCheck> {
    let d = &derived.derivation;
    let value = |name: &str| {
        parameters
            .iter()
            .position(|p| *p == name)
            .map(|i| values[i])
    };
    d.model
        .rules
        .iter()
        .map(|rule| {
            let program = Program::functions(d, &[("l", &rule.lhs), ("r", &rule.rhs)]);
            RuleCheck {
                sides: tape(&program, &["l", "r"], &[], &value),
                op: rule.op,
                subject: parameters
                    .iter()
                    .find(|p| **p == rule.subject)
                    .copied()
                    .unwrap_or_else(|| leak(&rule.subject)),
                text: leak(&rule.text),
            }
        })
        .collect()
}

/// The checks of a compiled body's `validate`: every value finite, every
/// rule (compiled with `values`) holding.
fn check(
    parameters: &'static [&'static str],
    values: &[f64],
    rules: &[RuleCheck],
) -> Result<(), ParameterError> {
    for (name, v) in parameters.iter().zip(values) {
        if !v.is_finite() {
            return Err(ParameterError::NotFinite {
                parameter: name,
                value: *v,
            });
        }
    }
    for rule in rules {
        let mut sides = [0.0; 2];
        rule.sides.eval(&[], &mut sides);
        let [l, r] = sides;
        let holds = match rule.op {
            CmpOp::Lt => l < r,
            CmpOp::Le => l <= r,
            CmpOp::Gt => l > r,
            CmpOp::Ge => l >= r,
        };
        if !holds {
            let subject = parameters.iter().position(|p| *p == rule.subject);
            return Err(ParameterError::Invalid {
                parameter: rule.subject,
                value: subject.map_or(f64::NAN, |i| values[i]),
                rule: rule.text,
            });
        }
    }
    Ok(())
}

/// The Euler-angle form of an [`InterpretedBody`] as [`Dynamics`], as
/// [`crate::simulate::EulerEquations`] is of a compiled body.
#[derive(Debug, Clone, Copy)]
pub struct InterpretedEuler<'a> {
    body: &'a InterpretedBody,
}

impl Dynamics for InterpretedEuler<'_> {
    fn dim(&self) -> usize {
        self.body.state.len()
    }

    fn rhs(&self, y: &[f64], dydt: &mut [f64]) {
        assert_eq!(dydt.len(), self.dim(), "dydt has the state's length");
        dydt[0] = y[1];
        self.body.rates.eval(y, &mut dydt[1..]);
    }

    fn jacobian(&self, y: &[f64], jac: &mut [f64]) -> bool {
        let n = self.dim();
        jac.fill(0.0);
        jac[1] = 1.0;
        self.body.jacobian.eval(y, &mut jac[n..]);
        true
    }

    fn normal_force(&self, y: &[f64]) -> f64 {
        self.body.g_n.eval_one(y)
    }

    fn normal_force_denominator(&self, y: &[f64]) -> f64 {
        self.body.g_n_denominator.eval_one(y)
    }

    /// The sign of the denominator at `y` with `nu_x = nu_y = 0`, as for a compiled body.
    fn valid_denominator_sign(&self, y: &[f64]) -> Option<f64> {
        let mut at_rest = y.to_vec();
        let mut any = false;
        for (value, name) in at_rest.iter_mut().zip(self.body.state) {
            if matches!(*name, "nu_x" | "nu_y") {
                *value = 0.0;
                any = true;
            }
        }
        let denominator = self.normal_force_denominator(&at_rest);
        (any && denominator != 0.0 && denominator.is_finite()).then(|| denominator.signum())
    }

    fn energy(&self, y: &[f64]) -> f64 {
        self.body.energy.eval_one(y)
    }

    fn jellett(&self, y: &[f64]) -> Option<f64> {
        let index = self.body.jellett?;
        Some(match &self.body.jellett_tape {
            Some(t) => t.eval_one(y),
            None => self.body.outputs_of(y)[index],
        })
    }

    fn euler_state(&self, y: &[f64]) -> EulerState {
        euler_from_coordinates(self.body.state, y)
    }

    fn state_from_euler(&self, state: &EulerState) -> Result<Vec<f64>, InputError> {
        coordinates(self.body.state, state)
    }

    fn axis_norm(&self, _y: &[f64]) -> Option<f64> {
        None
    }

    fn domain_conditions(&self) -> &'static [DomainCondition] {
        self.body.domain_conditions
    }

    fn domain(&self, y: &[f64], out: &mut [f64]) {
        self.body.domain.eval(y, out);
    }

    fn quantity_names(&self) -> &[&'static str] {
        self.body.quantities.1
    }

    fn quantities(&self, y: &[f64], out: &mut [f64]) {
        if self.body.quantities.0.is_empty() {
            return;
        }
        let outputs = self.body.outputs_of(y);
        for (o, &i) in out.iter_mut().zip(&self.body.quantities.0) {
            *o = outputs[i];
        }
    }

    fn state_names(&self) -> &[&str] {
        self.body.state
    }
}

/// The vector form of an [`InterpretedBody`] as [`Dynamics`], as
/// [`crate::simulate::VectorEquations`] is of a compiled body.
#[derive(Debug, Clone, Copy)]
pub struct InterpretedVector<'a> {
    body: &'a InterpretedBody,
    tapes: &'a VectorTapes,
}

/// The names of the vector form's coordinates.
const VECTOR_NAMES: [&str; 8] = [
    "L_x", "L_y", "L_z", "e3_x", "e3_y", "e3_z", "r_dot_x", "r_dot_y",
];

impl InterpretedVector<'_> {
    /// The Euler state of the vector state `y` (the compiled `to_euler_state`);
    /// singular where sin(theta) = 0.
    pub fn vector_to_euler(&self, y: &[f64]) -> [f64; 6] {
        let mut back = [0.0; 4];
        self.tapes.back.eval(y, &mut back);
        let [wxa_x, wxa_y, inertia1, inertia3] = back;
        let [l_x, l_y, l_z, e3_x, e3_y, e3_z, r_dot_x, r_dot_y] =
            [y[0], y[1], y[2], y[3], y[4], y[5], y[6], y[7]];
        let sin_theta = (e3_x * e3_x + e3_y * e3_y).sqrt();
        let cos_theta = e3_z;
        let (x0, x1) = if sin_theta > 0.0 {
            (e3_x / sin_theta, e3_y / sin_theta)
        } else {
            (1.0, 0.0)
        };
        let l_e1 = cos_theta * (l_x * x0 + l_y * x1) - sin_theta * l_z;
        let l_e2 = -l_x * x1 + l_y * x0;
        let l_e3 = l_x * e3_x + l_y * e3_y + l_z * e3_z;
        let v_x = r_dot_x + wxa_x;
        let v_y = r_dot_y + wxa_y;
        [
            sin_theta.atan2(cos_theta),
            l_e2 / inertia1,
            -l_e1 / (inertia1 * sin_theta),
            l_e3 / inertia3,
            v_x * x0 + v_y * x1,
            -v_x * x1 + v_y * x0,
        ]
    }
}

impl Dynamics for InterpretedVector<'_> {
    fn dim(&self) -> usize {
        8
    }

    fn rhs(&self, y: &[f64], dydt: &mut [f64]) {
        let mut rates = [0.0; 8];
        self.tapes.rates.eval(y, &mut rates);
        let dydt: &mut [f64; 8] = dydt.try_into().expect("dydt has 8 entries");
        *dydt = [0.0; 8];
        for (&slot, &r) in self.tapes.slots.iter().zip(&rates) {
            dydt[slot] = r;
        }
    }

    fn jacobian(&self, y: &[f64], jac: &mut [f64]) -> bool {
        let mut entries = [0.0; 64];
        let n = self.tapes.slots.len() * 8;
        self.tapes.jacobian.eval(y, &mut entries[..n]);
        jac.fill(0.0);
        for (row, &slot) in self.tapes.slots.iter().enumerate() {
            jac[slot * 8..slot * 8 + 8].copy_from_slice(&entries[row * 8..row * 8 + 8]);
        }
        true
    }

    fn normal_force(&self, y: &[f64]) -> f64 {
        self.tapes.g_n.eval_one(y)
    }

    fn normal_force_denominator(&self, y: &[f64]) -> f64 {
        self.tapes.g_n_denominator.eval_one(y)
    }

    /// The sign of the denominator at the same (L, e3) with the contact point
    /// at rest, as for a compiled body.
    fn valid_denominator_sign(&self, y: &[f64]) -> Option<f64> {
        let mut euler = self.vector_to_euler(y);
        if !euler.iter().all(|v| v.is_finite()) {
            return None;
        }
        euler[4] = 0.0;
        euler[5] = 0.0;
        let mut at_rest = self.body.euler_to_vector(&euler)?;
        at_rest[..6].copy_from_slice(&y[..6]);
        let d = self.normal_force_denominator(&at_rest);
        (d != 0.0 && d.is_finite()).then(|| d.signum())
    }

    fn energy(&self, y: &[f64]) -> f64 {
        self.tapes.energy.eval_one(y)
    }

    fn jellett(&self, y: &[f64]) -> Option<f64> {
        self.body.jellett.map(|_| self.tapes.jellett.eval_one(y))
    }

    fn euler_state(&self, y: &[f64]) -> EulerState {
        let mut euler = self.vector_to_euler(y);
        let norm = (y[3] * y[3] + y[4] * y[4] + y[5] * y[5]).sqrt();
        let sin_theta = (y[3] * y[3] + y[4] * y[4]).sqrt() / norm;
        if sin_theta.is_nan() || sin_theta < AXIS_VERTICAL_SIN_THETA {
            euler[2] = f64::NAN;
        }
        EulerState::from_array(euler)
    }

    fn state_from_euler(&self, state: &EulerState) -> Result<Vec<f64>, InputError> {
        let own = coordinates(self.body.state, state)?;
        Ok(self
            .body
            .euler_to_vector(&own)
            .map(|v| v.to_vec())
            .unwrap_or_default())
    }

    fn axis_norm(&self, y: &[f64]) -> Option<f64> {
        Some((y[3] * y[3] + y[4] * y[4] + y[5] * y[5]).sqrt())
    }

    fn domain_conditions(&self) -> &'static [DomainCondition] {
        self.body.domain_conditions
    }

    fn domain(&self, y: &[f64], out: &mut [f64]) {
        self.tapes.domain.eval(y, out);
    }

    fn quantity_names(&self) -> &[&'static str] {
        self.body.quantities.1
    }

    /// The declared quantities of the Euler form at the Euler state of `y`.
    fn quantities(&self, y: &[f64], out: &mut [f64]) {
        if !self.body.quantities.0.is_empty() {
            self.quantities_at(y, &self.euler_state(y), out);
        }
    }

    /// As for a compiled body: the sample's Euler state, not converted again.
    fn quantities_at(&self, _y: &[f64], euler: &EulerState, out: &mut [f64]) {
        if self.body.quantities.0.is_empty() {
            return;
        }
        let euler = euler.to_array();
        let state: Vec<f64> = self
            .body
            .state
            .iter()
            .map(|name| {
                EULER_NAMES
                    .iter()
                    .position(|e| e == name)
                    .map_or(f64::NAN, |i| euler[i])
            })
            .collect();
        let outputs = self.body.outputs_of(&state);
        for (o, &i) in out.iter_mut().zip(&self.body.quantities.0) {
            *o = outputs[i];
        }
    }

    fn state_names(&self) -> &[&str] {
        &VECTOR_NAMES
    }
}
