//! Typed evaluation of description expressions: every expression is a scalar
//! (a polynomial) or a vector in the frame (e1, e2, e3).

use crate::error::{Error, did_you_mean};
use crate::expr::{BinOp, Expr, ExprKind};
use crate::poly::Poly;
use crate::var::Var;
use crate::vector::Vec3;
use num_traits::ToPrimitive;

/// The value of an expression.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// A scalar.
    Scalar(Poly),
    /// A vector.
    Vector(Vec3),
}

impl Value {
    fn kind(&self) -> &'static str {
        match self {
            Value::Scalar(_) => "a scalar",
            Value::Vector(_) => "a vector",
        }
    }
}

/// The largest exponent a description may write (the expansion is exact).
pub const MAX_EXPONENT: u32 = 32;

/// The frame vectors a description may use.
pub const FRAME_VECTORS: [&str; 6] = ["e1", "e2", "e3", "ez", "x", "y"];

/// Evaluates expressions over a body's parameters.
#[derive(Clone, Copy)]
pub struct Scope<'a> {
    /// The parameter names (the struct's fields).
    pub params: &'a [String],
    /// The body's name, for messages.
    pub body: &'a str,
    /// Further symbols (the kinematic quantities L, omega, a, v_A, ... of
    /// declared quantities), looked up before the parameters.
    pub extra: &'a [(&'a str, Value)],
    /// Where `sqrt(...)` registers its auxiliary variables; `None`: no `sqrt`.
    pub roots: Option<&'a std::cell::RefCell<Vec<crate::aux::Aux>>>,
}

impl Scope<'_> {
    /// Evaluates `e`, which must be a scalar; `what` names it in messages.
    pub fn scalar(&self, e: &Expr, what: &str) -> Result<Poly, Error> {
        match self.eval(e)? {
            Value::Scalar(p) => Ok(p),
            Value::Vector(_) => Err(Error::at(
                e.loc,
                format!("{what} must be a scalar, but this expression is a vector"),
            )),
        }
    }

    /// Evaluates `e`, which must be a vector; `what` names it in messages.
    pub fn vector(&self, e: &Expr, what: &str) -> Result<Vec3, Error> {
        match self.eval(e)? {
            Value::Vector(v) => Ok(v),
            Value::Scalar(_) => Err(Error::at(
                e.loc,
                format!(
                    "{what} must be a vector, but this expression is a scalar; \
                     build it from the frame vectors e1, e2, e3, ez, x, y"
                ),
            )),
        }
    }

    /// Evaluates an expression to its typed value.
    pub fn eval(&self, e: &Expr) -> Result<Value, Error> {
        match &e.kind {
            ExprKind::Number(n) => Ok(Value::Scalar(Poly::constant(n.clone()))),
            ExprKind::Symbol(name) => self.symbol(name, e),
            ExprKind::Neg(a) => Ok(match self.eval(a)? {
                Value::Scalar(p) => Value::Scalar(-&p),
                Value::Vector(v) => Value::Vector(v.scale(&Poly::int(-1))),
            }),
            ExprKind::Binary(op, a, b) => {
                // the place a derivation that outgrows its budget is stopped at
                let outer = crate::budget::at(e.loc, "expanding");
                let value = self.binary(*op, a, b, e);
                crate::budget::restore(outer);
                value
            }
            ExprKind::Call(name, args) => {
                let outer = crate::budget::at(e.loc, "expanding");
                let value = self.call(name, args, e);
                crate::budget::restore(outer);
                value
            }
            ExprKind::Compare(..) => Err(Error::at(
                e.loc,
                "a comparison is a rule on the parameters: it belongs only in requires = (...)",
            )),
            ExprKind::List(_) => Err(Error::at(
                e.loc,
                "a list of named quantities belongs only in quantities = (...) or conserved = (...)",
            )),
            ExprKind::Named(k, _) => Err(Error::at(
                e.loc,
                format!(
                    "`{k} = ...` is an option, not a value; it belongs inside a friction law such as coulomb(mu_c, smooth = eps)"
                ),
            )),
        }
    }

    fn symbol(&self, name: &str, e: &Expr) -> Result<Value, Error> {
        if let Some((_, v)) = self.extra.iter().find(|(n, _)| *n == name) {
            if self.params.iter().any(|p| p == name) {
                return Err(Error::at(
                    e.loc,
                    format!(
                        "`{name}` is ambiguous here: a parameter of `{}` and, in a declared quantity, \
                         a vector of the motion ({name}); write the quantity without it or rename the parameter",
                        self.body
                    ),
                ));
            }
            return Ok(v.clone());
        }
        if self.params.iter().any(|p| p == name) {
            return Ok(Value::Scalar(Poly::param(name)));
        }
        let v = match name {
            "e1" => Vec3::e1(),
            "e2" => Vec3::e2(),
            "e3" => Vec3::e3(),
            "ez" => Vec3::ez(),
            "x" => Vec3::x(),
            "y" => Vec3::y(),
            "theta" => return Ok(Value::Scalar(Poly::var(Var::Theta))),
            _ => {
                let candidates = self
                    .params
                    .iter()
                    .map(String::as_str)
                    .chain(FRAME_VECTORS)
                    .chain(["theta"]);
                let hint = did_you_mean(name, candidates)
                    .map(|s| format!("; did you mean `{s}`?"))
                    .unwrap_or_default();
                return Err(Error::at(
                    e.loc,
                    format!(
                        "unknown symbol `{name}`: it is not a field of `{}`, nor a frame vector (e1, e2, e3, ez, x, y), nor theta{hint}",
                        self.body
                    ),
                ));
            }
        };
        Ok(Value::Vector(v))
    }

    fn binary(&self, op: BinOp, a: &Expr, b: &Expr, e: &Expr) -> Result<Value, Error> {
        if op == BinOp::Pow {
            let base = self.scalar(a, "the base of a power")?;
            let exp = self.constant(b, "the exponent")?;
            let n = exp
                .to_integer()
                .to_u32()
                .filter(|_| exp.is_integer())
                .ok_or_else(|| {
                    Error::at(
                        b.loc,
                        "the exponent must be a non-negative integer constant",
                    )
                })?;
            if n > MAX_EXPONENT {
                return Err(Error::at(
                    b.loc,
                    format!(
                        "the exponent {n} is too large: a description's powers go up to {MAX_EXPONENT}"
                    ),
                ));
            }
            return Ok(Value::Scalar(base.pow(n)));
        }
        if op == BinOp::Div {
            let num = self.eval(a)?;
            let k = self.reciprocal(b)?;
            return Ok(match num {
                Value::Scalar(p) => Value::Scalar(&p * &k),
                Value::Vector(v) => Value::Vector(v.scale(&k)),
            });
        }
        let (x, y) = (self.eval(a)?, self.eval(b)?);
        match (op, x, y) {
            (BinOp::Add, Value::Scalar(p), Value::Scalar(q)) => Ok(Value::Scalar(&p + &q)),
            (BinOp::Sub, Value::Scalar(p), Value::Scalar(q)) => Ok(Value::Scalar(&p - &q)),
            (BinOp::Add, Value::Vector(p), Value::Vector(q)) => Ok(Value::Vector(p.add(&q))),
            (BinOp::Sub, Value::Vector(p), Value::Vector(q)) => Ok(Value::Vector(p.sub(&q))),
            (BinOp::Mul, Value::Scalar(p), Value::Scalar(q)) => Ok(Value::Scalar(&p * &q)),
            (BinOp::Mul, Value::Scalar(p), Value::Vector(v))
            | (BinOp::Mul, Value::Vector(v), Value::Scalar(p)) => Ok(Value::Vector(v.scale(&p))),
            (BinOp::Mul, Value::Vector(_), Value::Vector(_)) => Err(Error::at(
                e.loc,
                "the product of two vectors is ambiguous: write dot(u, v) or cross(u, v)",
            )),
            (_, x, y) => Err(Error::at(
                e.loc,
                format!(
                    "cannot {} {} and {}",
                    if op == BinOp::Add { "add" } else { "subtract" },
                    x.kind(),
                    y.kind()
                ),
            )),
        }
    }

    /// `1 / e` for a scalar divisor `e`: exact for constants and products of
    /// parameters, an auxiliary `1/q` for an expression of theta (and the
    /// state, in declared quantities) where the scope allows auxiliaries.
    fn reciprocal(&self, e: &Expr) -> Result<Poly, Error> {
        let den = self.scalar(e, "a divisor")?;
        let vanishes = match self.roots {
            Some(roots) => crate::aux::is_zero(&den, &roots.borrow()),
            None => den.is_zero(),
        };
        if vanishes {
            return Err(Error::at(
                e.loc,
                format!("the divisor `{e}` vanishes identically: division by zero"),
            ));
        }
        if let Some(c) = den.as_constant() {
            return Ok(Poly::constant(c.recip()));
        }
        if let Some(r) = den.parameter_reciprocal() {
            return Ok(r);
        }
        let Some(roots) = self.roots else {
            return Err(Error::at(
                e.loc,
                "here a divisor must be a numeric constant or a product of parameters",
            ));
        };
        let mut list = roots.borrow_mut();
        crate::aux::reciprocal_of(&mut list, &den, &e.to_string())
            .map_err(|err| Error::at(e.loc, err.message))
    }

    fn constant(&self, e: &Expr, what: &str) -> Result<crate::poly::Coeff, Error> {
        self.scalar(e, what)?
            .as_constant()
            .ok_or_else(|| Error::at(e.loc, format!("{what} must be a numeric constant")))
    }

    fn call(&self, name: &str, args: &[Expr], e: &Expr) -> Result<Value, Error> {
        let arity = |n: usize| {
            if args.len() == n {
                Ok(())
            } else {
                Err(Error::at(
                    e.loc,
                    format!("`{name}` takes {n} argument(s), got {}", args.len()),
                ))
            }
        };
        match name {
            "sin" | "cos" => {
                arity(1)?;
                if args[0].as_symbol() != Some("theta") {
                    return Err(Error::at(
                        args[0].loc,
                        format!(
                            "`{name}` is only defined of the angle theta here: write {name}(theta)"
                        ),
                    ));
                }
                Ok(Value::Scalar(Poly::var(if name == "sin" {
                    Var::Sin
                } else {
                    Var::Cos
                })))
            }
            "sqrt" => {
                arity(1)?;
                let Some(roots) = self.roots else {
                    return Err(Error::at(
                        e.loc,
                        "sqrt is available in the contact vector, shapes and declared quantities, not here",
                    ));
                };
                let base = self.scalar(&args[0], "the argument of sqrt")?;
                if let Some(c) = base.as_constant()
                    && c < num_traits::Zero::zero()
                {
                    return Err(Error::at(
                        args[0].loc,
                        "the square root of a negative number",
                    ));
                }
                let mut list = roots.borrow_mut();
                if crate::sample::negative_everywhere(&base, &list, self.params) {
                    return Err(Error::at(
                        args[0].loc,
                        format!(
                            "the argument of sqrt, {}, is negative at every sampled theta in (0, pi) and positive parameter values: \
                             its square root is nowhere real",
                            args[0]
                        ),
                    ));
                }
                Ok(Value::Scalar(crate::aux::sqrt_of(
                    &mut list,
                    &base,
                    &args[0].to_string(),
                )))
            }
            "dot" => {
                arity(2)?;
                let u = self.vector(&args[0], "the first argument of dot")?;
                let v = self.vector(&args[1], "the second argument of dot")?;
                Ok(Value::Scalar(u.dot(&v)))
            }
            "cross" => {
                arity(2)?;
                let u = self.vector(&args[0], "the first argument of cross")?;
                let v = self.vector(&args[1], "the second argument of cross")?;
                Ok(Value::Vector(u.cross(&v)))
            }
            _ => {
                let hint = did_you_mean(name, ["sin", "cos", "sqrt", "dot", "cross"])
                    .map(|s| format!("; did you mean `{s}`?"))
                    .unwrap_or_default();
                Err(Error::at(
                    e.loc,
                    format!(
                        "unknown function `{name}`: expressions may use sin(theta), cos(theta), sqrt(x), dot(u, v) and cross(u, v){hint}"
                    ),
                ))
            }
        }
    }
}
