//! Vectors with polynomial components in the frame (e1, e2, e3) of the paper.
//!
//! The frame is rotated from the inertial one by phi about the vertical and by
//! theta about e2, so the vertical and the horizontal frame vectors are
//! `ez = -sin(theta) e1 + cos(theta) e3`, `x = cos(theta) e1 + sin(theta) e3`, `y = e2`.

use crate::poly::Poly;
use crate::var::Var;

/// A vector given by its components along e1, e2, e3.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct Vec3(pub [Poly; 3]);

impl Vec3 {
    /// The zero vector.
    pub fn zero() -> Vec3 {
        Vec3::default()
    }

    /// A vector from its three components.
    pub fn new(a: Poly, b: Poly, c: Poly) -> Vec3 {
        Vec3([a, b, c])
    }

    /// The body-frame axis e1.
    pub fn e1() -> Vec3 {
        Vec3::new(Poly::one(), Poly::zero(), Poly::zero())
    }

    /// The body-frame axis e2 (= y).
    pub fn e2() -> Vec3 {
        Vec3::new(Poly::zero(), Poly::one(), Poly::zero())
    }

    /// The symmetry axis e3.
    pub fn e3() -> Vec3 {
        Vec3::new(Poly::zero(), Poly::zero(), Poly::one())
    }

    /// The vertical ez = -sin(theta) e1 + cos(theta) e3.
    pub fn ez() -> Vec3 {
        Vec3::new(-&Poly::var(Var::Sin), Poly::zero(), Poly::var(Var::Cos))
    }

    /// The horizontal x = e2 x ez = cos(theta) e1 + sin(theta) e3.
    pub fn x() -> Vec3 {
        Vec3::new(Poly::var(Var::Cos), Poly::zero(), Poly::var(Var::Sin))
    }

    /// The horizontal y = e2.
    pub fn y() -> Vec3 {
        Vec3::e2()
    }

    /// The component along e(i+1).
    pub fn component(&self, i: usize) -> &Poly {
        &self.0[i]
    }

    /// The sum.
    pub fn add(&self, o: &Vec3) -> Vec3 {
        Vec3::new(
            &self.0[0] + &o.0[0],
            &self.0[1] + &o.0[1],
            &self.0[2] + &o.0[2],
        )
    }

    /// The difference.
    pub fn sub(&self, o: &Vec3) -> Vec3 {
        Vec3::new(
            &self.0[0] - &o.0[0],
            &self.0[1] - &o.0[1],
            &self.0[2] - &o.0[2],
        )
    }

    /// The product with a scalar.
    pub fn scale(&self, k: &Poly) -> Vec3 {
        Vec3::new(&self.0[0] * k, &self.0[1] * k, &self.0[2] * k)
    }

    /// The scalar product.
    pub fn dot(&self, o: &Vec3) -> Poly {
        &(&(&self.0[0] * &o.0[0]) + &(&self.0[1] * &o.0[1])) + &(&self.0[2] * &o.0[2])
    }

    /// The vector product.
    ///
    /// ```
    /// use tt_symbolic::Vec3;
    /// assert_eq!(Vec3::e1().cross(&Vec3::e2()), Vec3::e3());
    /// assert_eq!(Vec3::x().cross(&Vec3::y()), Vec3::ez());
    /// ```
    pub fn cross(&self, o: &Vec3) -> Vec3 {
        let [a1, a2, a3] = &self.0;
        let [b1, b2, b3] = &o.0;
        Vec3::new(
            &(a2 * b3) - &(a3 * b2),
            &(a3 * b1) - &(a1 * b3),
            &(a1 * b2) - &(a2 * b1),
        )
    }

    /// Applies `f` to each component.
    pub fn map(&self, f: impl Fn(&Poly) -> Poly) -> Vec3 {
        Vec3::new(f(&self.0[0]), f(&self.0[1]), f(&self.0[2]))
    }

    /// Whether every component is zero.
    pub fn is_zero(&self) -> bool {
        self.0.iter().all(Poly::is_zero)
    }
}
