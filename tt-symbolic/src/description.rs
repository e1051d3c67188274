//! The description of a body: what the user writes, kept as expressions, and
//! its checked interpretation ([`Model`]).
//!
//! The textual form, which the macro also embeds in every generated body, is a
//! list of `key = value` entries separated by `;`:
//!
//! ```text
//! name = TippeTop; params = m, g, R, alpha, I1, I3, mu;
//! contact = R*(alpha*e3 - ez); inertia = axisymmetric(I1, I3); friction = viscous(mu)
//! ```

use crate::error::{Error, Loc, did_you_mean};
use crate::expr::{Expr, ExprKind};
use crate::poly::Poly;
use crate::value::Scope;
use crate::var::Var;
use crate::vector::Vec3;
use std::fmt;

pub use crate::aux::Aux;
pub use crate::model::{FrictionTerm, Inertia, Model, Motion, Rule};

/// The keys a description may have.
pub const KEYS: [&str; 12] = [
    "contact",
    "shape",
    "centre_of_mass",
    "domain",
    "inertia",
    "friction",
    "motion",
    "mass",
    "gravity",
    "quantities",
    "conserved",
    "requires",
];

/// The generated functions a declared quantity may not be named like
/// (`energy` and `jellett` may: they replace the generated ones).
const TAKEN: [&str; 24] = [
    "domain",
    "vector_domain",
    "rates",
    "g_n",
    "g_n_denominator",
    "g_n_and_denominator",
    "prepare",
    "jacobian",
    "parameters",
    "from_parameters",
    "rhs",
    "outputs",
    "description",
    "vector_rates",
    "vector_g_n",
    "vector_g_n_denominator",
    "vector_g_n_and_denominator",
    "vector_energy",
    "vector_jellett",
    "vector_jacobian",
    "to_vector_state",
    "to_euler_state",
    "prepare_vector",
    "normal_force",
];

/// A quantity the description declares: a function of the state, and whether
/// it is claimed conserved (which the macro then proves, or refuses).
#[derive(Debug, Clone, PartialEq)]
pub struct Quantity {
    /// Its name: the generated function's.
    pub name: String,
    /// Where it is declared.
    pub loc: Loc,
    /// Its expression.
    pub expr: Expr,
    /// Whether the description claims it conserved.
    pub conserved: bool,
}

/// A body description: the struct's name and fields and the entries about them.
#[derive(Debug, Clone, PartialEq)]
pub struct Description {
    /// The struct's name.
    pub name: String,
    /// The parameters: the struct's `f64` fields, in order.
    pub params: Vec<String>,
    /// The contact vector a from the centre of mass to the contact point
    /// (`None` where the body gives a shape instead).
    pub contact: Option<Expr>,
    /// The shape (`sphere(R)`, `spheroid(a, b)`, `disk(R)`, `torus(R, r)`, `support(H)`).
    pub shape: Option<Expr>,
    /// The centre of mass from the shape's reference point, `c * e3`.
    pub centre_of_mass: Option<Expr>,
    /// Conditions on theta where the description holds (`domain = (theta < 1.5)`), checked at run time.
    pub domain: Vec<Expr>,
    /// The inertia about the centre of mass: `axisymmetric(I1, I3)` or, for planar motion, `planar(I)`.
    pub inertia: Expr,
    /// The friction law at the contact: `viscous(mu)`, `coulomb(mu_c, smooth = eps)`, a sum of them,
    /// `none`, or `rolling` (no gliding: v_A = 0).
    pub friction: Expr,
    /// `spatial` (the default) or `planar` (the reduction phi_dot = omega3 = nu_y = 0).
    pub motion: Expr,
    /// The mass (default: the field `m`).
    pub mass: Expr,
    /// The gravitational acceleration (default: the field `g`).
    pub gravity: Expr,
    /// The declared quantities (`quantities = (...)`, `conserved = (...)`).
    pub quantities: Vec<Quantity>,
    /// Further rules on the parameter values (`requires = (alpha >= 0, alpha < 1)`).
    pub requires: Vec<Expr>,
}

/// One `key = value` entry as written.
#[derive(Debug, Clone)]
pub struct Entry {
    /// The key.
    pub key: String,
    /// Where the key is.
    pub key_loc: Loc,
    /// The value.
    pub value: Expr,
}

impl Description {
    /// Assembles a description from its entries, reporting every unknown,
    /// repeated or missing key at once. `whole` is the location errors about
    /// the description as a whole point at.
    pub fn from_entries(
        name: &str,
        params: Vec<String>,
        entries: Vec<Entry>,
        whole: Loc,
    ) -> Result<Description, Vec<Error>> {
        let mut errors = Vec::new();
        let mut slots: [Option<Expr>; 12] = Default::default();
        // keys an unknown key looks like: not reported missing as well
        let mut suggested: Vec<&str> = Vec::new();
        for entry in entries {
            match KEYS.iter().position(|k| *k == entry.key) {
                Some(i) if slots[i].is_some() => errors.push(Error::at(
                    entry.key_loc,
                    format!("`{}` is given twice", entry.key),
                )),
                Some(i) => slots[i] = Some(entry.value),
                None => {
                    let near = did_you_mean(&entry.key, KEYS);
                    suggested.extend(near);
                    let hint = near
                        .map(|s| format!("; did you mean `{s}`?"))
                        .unwrap_or_default();
                    errors.push(Error::at(
                        entry.key_loc,
                        format!(
                            "unknown key `{}`: a description has contact (or shape and centre_of_mass), inertia, friction and optionally motion, mass, gravity, quantities, conserved, requires, domain{hint}",
                            entry.key
                        ),
                    ));
                }
            }
        }
        let [
            contact,
            shape,
            centre_of_mass,
            domain,
            inertia,
            friction,
            motion,
            mass,
            gravity,
            quantities,
            conserved,
            requires,
        ] = slots;
        let list = |e: Option<Expr>| match e {
            Some(Expr {
                kind: ExprKind::List(items),
                ..
            }) => items,
            Some(one) => vec![one],
            None => Vec::new(),
        };
        let requires = list(requires);
        let domain = list(domain);
        match (&contact, &shape) {
            (Some(_), Some(s)) => errors.push(Error::at(
                s.loc,
                "give either the contact vector or the shape, not both: the shape determines the contact vector",
            )),
            (Some(c), None) if centre_of_mass.is_some() => errors.push(Error::at(
                c.loc,
                "centre_of_mass goes with a shape; with contact = ... the contact vector already starts at the centre of mass",
            )),
            _ => {}
        }
        let mut declared = Vec::new();
        for (list, is_conserved) in [(quantities, false), (conserved, true)] {
            let Some(list) = list else { continue };
            let items = match list.kind {
                ExprKind::List(items) => items,
                _ => vec![list],
            };
            for item in items {
                match item.kind {
                    ExprKind::Named(name, expr) => {
                        if TAKEN.contains(&name.as_str()) || name.ends_with("_rate") {
                            errors.push(Error::at(
                                item.loc,
                                format!("`{name}` names a generated function (or a quantity's rate); call the quantity something else"),
                            ));
                        }
                        if declared.iter().any(|q: &Quantity| q.name == name) {
                            errors.push(Error::at(item.loc, format!("the quantity `{name}` is declared twice")));
                        }
                        declared.push(Quantity {
                            name,
                            loc: item.loc,
                            expr: *expr,
                            conserved: is_conserved,
                        })
                    }
                    _ => errors.push(Error::at(
                        item.loc,
                        "declare each quantity by name: quantities = (routh = I3 * omega3 * sqrt(...), ...)",
                    )),
                }
            }
        }
        let mut required = |slot: Option<Expr>, key: &str, what: &str| {
            slot.unwrap_or_else(|| {
                if !suggested.contains(&key) {
                    errors.push(Error::at(whole, format!("the description has no {what}")));
                }
                Expr::symbol("none", whole)
            })
        };
        let contact = match (contact, &shape) {
            (None, Some(_)) => None,
            (contact, _) => Some(required(
                contact,
                "contact",
                "`contact`, the vector a from the centre of mass to the contact point, or a `shape`: add e.g. \
                 contact = R * (alpha * e3 - ez), or shape = sphere(R), centre_of_mass = -alpha * R * e3",
            )),
        };
        let inertia = required(
            inertia,
            "inertia",
            "`inertia`: add e.g. inertia = axisymmetric(I1, I3)",
        );
        let friction = required(
            friction,
            "friction",
            "`friction`: add friction = viscous(mu), coulomb(mu_c, smooth = eps), their sum, or none",
        );
        let motion = motion.unwrap_or_else(|| Expr::symbol("spatial", whole));
        let mass = mass.unwrap_or_else(|| Expr::symbol("m", whole));
        let gravity = gravity.unwrap_or_else(|| Expr::symbol("g", whole));
        if errors.is_empty() {
            Ok(Description {
                name: name.to_string(),
                params,
                contact,
                shape,
                centre_of_mass,
                domain,
                inertia,
                friction,
                motion,
                mass,
                gravity,
                quantities: declared,
                requires,
            })
        } else {
            Err(errors)
        }
    }

    /// Parses the textual form (see the module docs).
    ///
    /// ```
    /// use tt_symbolic::Description;
    /// let text = "name = Top; params = m, g, l, I1, I3, mu; contact = -l*e3; \
    ///             inertia = axisymmetric(I1, I3); friction = viscous(mu)";
    /// let d = Description::parse(text).unwrap();
    /// assert_eq!(d.params.len(), 6);
    /// let again = Description::parse(&d.to_string()).unwrap();
    /// assert_eq!(again.to_string(), d.to_string());
    /// ```
    pub fn parse(text: &str) -> Result<Description, Vec<Error>> {
        let mut name = None;
        let mut params = None;
        let mut entries = Vec::new();
        let mut offset = 0usize;
        for part in text.split(';') {
            let start = offset;
            offset += part.len() + 1;
            if part.trim().is_empty() {
                continue;
            }
            let eq = part
                .find('=')
                .ok_or_else(|| vec![Error::at(start as Loc, "expected `key = value`")])?;
            let key = part[..eq].trim();
            let value = &part[eq + 1..];
            let vstart = start + eq + 1;
            match key {
                "name" => name = Some(value.trim().to_string()),
                "params" => {
                    params = Some(
                        value
                            .split(',')
                            .map(|p| p.trim().to_string())
                            .filter(|p| !p.is_empty())
                            .collect::<Vec<_>>(),
                    )
                }
                _ => {
                    let mut e = Expr::parse(value).map_err(|e| vec![e])?;
                    shift_locs(&mut e, vstart as Loc);
                    entries.push(Entry {
                        key: key.to_string(),
                        key_loc: start as Loc,
                        value: e,
                    });
                }
            }
        }
        let name = name.ok_or_else(|| vec![Error::whole("the description has no `name`")])?;
        let params = params.ok_or_else(|| vec![Error::whole("the description has no `params`")])?;
        Description::from_entries(&name, params, entries, 0)
    }

    /// Interprets and checks the description: the types of its expressions,
    /// its symbols, its friction law and inertia. Every error found is reported.
    pub fn check(&self) -> Result<Model, Vec<Error>> {
        let scope = Scope {
            params: &self.params,
            body: &self.name,
            extra: &[],
            roots: None,
        };
        let mut errors = Vec::new();
        // square roots and divisors of the contact vector become auxiliaries
        let contact_aux = std::cell::RefCell::new(Vec::new());
        let mut shape_rules = Vec::new();
        let mut support = None;
        let contact = match (&self.contact, &self.shape) {
            (Some(contact), _) => Scope {
                roots: Some(&contact_aux),
                ..scope
            }
            .vector(contact, "the contact vector a")
            .map(|a| a.map(|c| crate::aux::simplify(c, &contact_aux.borrow())))
            .map_err(|e| errors.push(e))
            .ok(),
            (None, Some(shape)) => {
                match crate::shape::interpret(
                    &scope,
                    shape,
                    self.centre_of_mass.as_ref(),
                    &contact_aux,
                ) {
                    Ok(s) => {
                        shape_rules = s.rules;
                        support = Some(s.support);
                        Some(s.contact)
                    }
                    Err(mut e) => {
                        errors.append(&mut e);
                        None
                    }
                }
            }
            (None, None) => None,
        };
        let contact_loc = self
            .contact
            .as_ref()
            .or(self.shape.as_ref())
            .map(|e| e.loc)
            .unwrap_or(0);
        let motion = match self.motion.as_symbol() {
            Some("spatial") => Motion::Spatial,
            Some("planar") => Motion::Planar,
            _ => {
                let hint = self
                    .motion
                    .as_symbol()
                    .and_then(|s| did_you_mean(s, ["spatial", "planar"]))
                    .map(|s| format!("; did you mean `{s}`?"))
                    .unwrap_or_default();
                errors.push(Error::at(
                    self.motion.loc,
                    format!("unknown motion: write `spatial` or `planar` (the reduction phi_dot = omega3 = nu_y = 0){hint}"),
                ));
                // judge the inertia as the motion it allows, so that one mistake is one error
                if matches!(&self.inertia.kind, ExprKind::Call(name, _) if name == "planar") {
                    Motion::Planar
                } else {
                    Motion::Spatial
                }
            }
        };
        let inertia = crate::inertia::interpret(&scope, &self.inertia, motion)
            .map_err(|e| errors.push(e))
            .ok();
        let mut aux = contact_aux.into_inner();
        let friction = crate::friction::interpret(&scope, &self.friction, &mut aux)
            .map_err(|mut e| errors.append(&mut e))
            .ok();
        // the mass and gravity default to the fields `m` and `g`: say so when
        // the field is missing rather than report a symbol the user never wrote
        let no_field = |e: &Expr, field: &str, key: &str, what: &str| {
            (e.as_symbol() == Some(field) && !self.params.iter().any(|p| p == field)).then(|| {
                Error::at(
                    e.loc,
                    format!(
                        "{what} is taken from the field `{field}` unless the description gives {key} = ..., but `{}` has no \
                         field `{field}`: add `pub {field}: f64` to the struct or write {key} = ... in #[body(...)]",
                        self.name
                    ),
                )
            })
        };
        let mass = scope
            .scalar(&self.mass, "the mass")
            .map_err(|e| errors.push(no_field(&self.mass, "m", "mass", "the mass").unwrap_or(e)))
            .ok();
        let gravity = scope
            .scalar(&self.gravity, "the gravitational acceleration")
            .map_err(|e| {
                errors.push(
                    no_field(
                        &self.gravity,
                        "g",
                        "gravity",
                        "the gravitational acceleration",
                    )
                    .unwrap_or(e),
                )
            })
            .ok();
        // the mass and gravity are constants of the body
        for (value, e, what) in [
            (&mass, &self.mass, "the mass"),
            (&gravity, &self.gravity, "the gravitational acceleration"),
        ] {
            if let Some(p) = value
                && [Var::Sin, Var::Cos, Var::Theta]
                    .iter()
                    .any(|v| p.contains(v))
            {
                errors.push(Error::at(
                    e.loc,
                    format!("{what} is a constant of the body: it may not depend on theta"),
                ));
            }
        }
        match (contact, inertia, friction, mass, gravity) {
            (Some(contact), Some(inertia), Some(friction), Some(mass), Some(gravity))
                if errors.is_empty() =>
            {
                let rules = self.rules(
                    &scope,
                    &contact,
                    &inertia,
                    &friction,
                    &aux,
                    &mass,
                    &gravity,
                    motion,
                    &shape_rules,
                );
                let rules = match rules {
                    Ok(r) => r,
                    Err(mut e) => {
                        errors.append(&mut e);
                        return Err(errors);
                    }
                };
                let mut model = Model {
                    rules,
                    name: self.name.clone(),
                    params: self.params.clone(),
                    contact,
                    contact_loc,
                    support,
                    shape: self.shape.as_ref().and_then(|s| match &s.kind {
                        ExprKind::Call(name, _) => Some(name.clone()),
                        _ => None,
                    }),
                    domain: Vec::new(),
                    inertia,
                    friction,
                    rolling: self.friction.as_symbol() == Some("rolling"),
                    friction_loc: self.friction.loc,
                    mass,
                    gravity,
                    motion,
                    aux,
                };
                crate::lowest::analyse(&mut model, &scope, &self.domain)?;
                crate::precision::add_range_rules(&mut model);
                Ok(model)
            }
            _ => Err(errors),
        }
    }
}

impl Description {
    /// The rules on the parameter values (see [`Model::rules`]).
    #[allow(clippy::too_many_arguments)]
    fn rules(
        &self,
        scope: &Scope<'_>,
        contact: &Vec3,
        inertia: &Inertia,
        friction: &[FrictionTerm],
        aux: &[Aux],
        mass: &Poly,
        gravity: &Poly,
        motion: Motion,
        shape_rules: &[crate::shape::SizeRule],
    ) -> Result<Vec<Rule>, Vec<Error>> {
        use crate::expr::CmpOp;
        let subject = crate::model::subject_of;
        let mut rules: Vec<Rule> = Vec::new();
        let mut push = |lhs: Poly, op: CmpOp, rhs: Poly, text: String| {
            if (lhs.as_constant().is_some() && rhs.as_constant().is_some())
                || rules.iter().any(|r| r.text == text)
            {
                return;
            }
            let who = if lhs.as_constant().is_some() {
                subject(&rhs)
            } else {
                subject(&lhs)
            };
            rules.push(Rule {
                lhs,
                op,
                rhs,
                text,
                subject: who,
            });
        };
        push(
            mass.clone(),
            CmpOp::Gt,
            Poly::zero(),
            format!("{} > 0", self.mass),
        );
        push(
            gravity.clone(),
            CmpOp::Gt,
            Poly::zero(),
            format!("{} > 0", self.gravity),
        );
        if let ExprKind::Call(_, args) = &self.inertia.kind {
            for (poly, arg) in [&inertia.i1, &inertia.i3].into_iter().zip(args.iter()) {
                push(poly.clone(), CmpOp::Gt, Poly::zero(), format!("{arg} > 0"));
            }
            if motion == Motion::Spatial && args.len() >= 2 {
                push(
                    inertia.i3.clone(),
                    CmpOp::Le,
                    inertia.i1.scale(&crate::poly::int(2)),
                    format!(
                        "{} <= 2*{} (the moments of inertia of a rigid body obey the triangle inequality)",
                        args[args.len() - 1],
                        args[0]
                    ),
                );
            }
        }
        for term in friction {
            match term {
                FrictionTerm::Viscous { mu } => {
                    push(mu.clone(), CmpOp::Ge, Poly::zero(), format!("{mu} >= 0"))
                }
                FrictionTerm::Coulomb { mu_c, aux: k } => {
                    push(
                        mu_c.clone(),
                        CmpOp::Ge,
                        Poly::zero(),
                        format!("{mu_c} >= 0"),
                    );
                    if let Some(def) = aux.get(*k as usize) {
                        let eps2 = def
                            .base
                            .substitute(&Var::State(crate::var::Coord::NuX), &Poly::zero())
                            .substitute(&Var::State(crate::var::Coord::NuY), &Poly::zero());
                        push(
                            eps2.clone(),
                            CmpOp::Gt,
                            Poly::zero(),
                            format!("{eps2} > 0 (the regularisation speed of Coulomb friction)"),
                        );
                    }
                }
            }
        }
        for (lhs, op, rhs, text) in shape_rules {
            push(lhs.clone(), *op, rhs.clone(), text.clone());
        }
        // a parameter that every term of the contact vector carries is its length scale
        let terms: Vec<&crate::poly::Monomial> = contact
            .0
            .iter()
            .flat_map(|c| c.terms().map(|(m, _)| m))
            .collect();
        for p in &self.params {
            let v = Var::param(p);
            if !terms.is_empty() && terms.iter().all(|m| m.degree_in(&v) > 0) {
                push(Poly::var(v), CmpOp::Gt, Poly::zero(), format!("{p} > 0"));
            }
        }
        let mut errors = Vec::new();
        for r in &self.requires {
            let ExprKind::Compare(op, a, b) = &r.kind else {
                errors.push(Error::at(
                    r.loc,
                    "a rule compares two expressions of the parameters, e.g. alpha < 1",
                ));
                continue;
            };
            match (
                scope.scalar(a, "a side of the rule"),
                scope.scalar(b, "a side of the rule"),
            ) {
                (Ok(lhs), Ok(rhs)) => {
                    if lhs
                        .vars()
                        .iter()
                        .chain(rhs.vars().iter())
                        .any(|v| !v.is_parameter())
                    {
                        errors.push(Error::at(r.loc, "a rule may use the parameters only: it is checked when the body is built"));
                        continue;
                    }
                    push(lhs, *op, rhs, r.to_string());
                }
                (x, y) => {
                    errors.extend(x.err());
                    errors.extend(y.err());
                }
            }
        }
        if errors.is_empty() {
            Ok(rules)
        } else {
            Err(errors)
        }
    }
}

fn shift_locs(e: &mut Expr, by: Loc) {
    e.loc += by;
    match &mut e.kind {
        ExprKind::Neg(a) | ExprKind::Named(_, a) => shift_locs(a, by),
        ExprKind::Binary(_, a, b) | ExprKind::Compare(_, a, b) => {
            shift_locs(a, by);
            shift_locs(b, by);
        }
        ExprKind::Call(_, args) | ExprKind::List(args) => {
            args.iter_mut().for_each(|a| shift_locs(a, by))
        }
        ExprKind::Number(_) | ExprKind::Symbol(_) => {}
    }
}

impl fmt::Display for Description {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let list = |conserved: bool| {
            let items: Vec<String> = self
                .quantities
                .iter()
                .filter(|q| q.conserved == conserved)
                .map(|q| format!("{} = {}", q.name, q.expr))
                .collect();
            items.join(", ")
        };
        let (quantities, conserved) = (list(false), list(true));
        if !self.requires.is_empty() {
            let rules: Vec<String> = self.requires.iter().map(|r| r.to_string()).collect();
            write!(f, "requires = ({}); ", rules.join(", "))?;
        }
        if !quantities.is_empty() {
            write!(f, "quantities = ({quantities}); ")?;
        }
        if !conserved.is_empty() {
            write!(f, "conserved = ({conserved}); ")?;
        }
        if !self.domain.is_empty() {
            let conditions: Vec<String> = self.domain.iter().map(|r| r.to_string()).collect();
            write!(f, "domain = ({}); ", conditions.join(", "))?;
        }
        if let Some(c) = &self.centre_of_mass {
            write!(f, "centre_of_mass = {c}; ")?;
        }
        match (&self.contact, &self.shape) {
            (Some(c), _) => write!(f, "contact = {c}; ")?,
            (None, Some(s)) => write!(f, "shape = {s}; ")?,
            (None, None) => {}
        }
        write!(
            f,
            "name = {}; params = {}; inertia = {}; friction = {}; motion = {}; mass = {}; gravity = {}",
            self.name,
            self.params.join(", "),
            self.inertia,
            self.friction,
            self.motion,
            self.mass,
            self.gravity
        )
    }
}
