//! Rational functions: quotients of normal-form polynomials, for exact checks
//! on solved equations (zero tests, comparisons, limits).

use crate::poly::Poly;
use crate::var::Var;

/// `num / den`, the denominator never identically zero.
#[derive(Debug, Clone, PartialEq)]
pub struct RationalFn {
    /// The numerator.
    pub num: Poly,
    /// The denominator.
    pub den: Poly,
}

impl RationalFn {
    /// A polynomial as a rational function.
    pub fn poly(p: Poly) -> RationalFn {
        RationalFn {
            num: p,
            den: Poly::one(),
        }
    }

    /// `num / den`.
    pub fn new(num: Poly, den: Poly) -> RationalFn {
        RationalFn { num, den }
    }

    fn den_is_one(&self) -> bool {
        self.den == Poly::one()
    }

    /// The sum.
    pub fn add(&self, o: &RationalFn) -> RationalFn {
        if self.den == o.den {
            RationalFn::new(&self.num + &o.num, self.den.clone())
        } else if o.den_is_one() {
            RationalFn::new(&self.num + &(&o.num * &self.den), self.den.clone())
        } else if self.den_is_one() {
            RationalFn::new(&(&self.num * &o.den) + &o.num, o.den.clone())
        } else {
            RationalFn::new(
                &(&self.num * &o.den) + &(&o.num * &self.den),
                &self.den * &o.den,
            )
        }
    }

    /// The difference.
    pub fn sub(&self, o: &RationalFn) -> RationalFn {
        self.add(&o.neg())
    }

    /// The negation.
    pub fn neg(&self) -> RationalFn {
        RationalFn::new(-&self.num, self.den.clone())
    }

    /// The product.
    pub fn mul(&self, o: &RationalFn) -> RationalFn {
        RationalFn::new(&self.num * &o.num, &self.den * &o.den)
    }

    /// The product with a polynomial.
    pub fn mul_poly(&self, p: &Poly) -> RationalFn {
        RationalFn::new(&self.num * p, self.den.clone())
    }

    /// The quotient by a polynomial (which must not vanish identically).
    pub fn div_poly(&self, p: &Poly) -> RationalFn {
        RationalFn::new(self.num.clone(), &self.den * p)
    }

    /// Whether the function is identically zero (exact).
    pub fn is_zero(&self) -> bool {
        self.num.is_zero()
    }

    /// Whether two rational functions are identically equal (exact).
    pub fn equals(&self, o: &RationalFn) -> bool {
        (&(&self.num * &o.den) - &(&o.num * &self.den)).is_zero()
    }

    /// Replaces the variables `map` gives a value for, keeping the others.
    pub fn substitute(p: &Poly, map: &dyn Fn(&Var) -> Option<RationalFn>) -> RationalFn {
        let mut out = RationalFn::poly(Poly::zero());
        for (m, c) in p.terms() {
            let mut term = RationalFn::poly(Poly::constant(c.clone()));
            for (v, e) in m.factors() {
                let factor = map(v).unwrap_or_else(|| RationalFn::poly(Poly::var(v.clone())));
                for _ in 0..*e {
                    term = term.mul(&factor);
                }
            }
            out = out.add(&term);
        }
        out
    }

    /// Evaluates in floating point.
    pub fn eval(&self, env: &dyn Fn(&Var) -> f64) -> f64 {
        self.num.eval(env) / self.den.eval(env)
    }
}
