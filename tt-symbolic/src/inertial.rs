//! The contact vector in the inertial frame of the vector form, converted
//! from the body frame (e1, e2, e3) of the derivation.
//!
//! With e3 a state vector and ez vertical, `cos(theta) = e3 . ez`,
//! `sin(theta) = |ez x e3| = sqrt(e3_x^2 + e3_y^2)` and, for 0 < theta < pi,
//! `e1 = (cos(theta) e3 - ez) / sin(theta)`. A contact vector
//! `a = A1 e1 + A3 e3` becomes `A1 / sin(theta) (cos(theta) e3 - ez) + A3 e3`,
//! its square roots and divisors auxiliaries of the vector state. Where A1
//! carries a factor sin(theta) (the sphere, the tippe top, the spheroid) the
//! quotient cancels exactly; where it does not (a disk's rim) the vector form
//! is valid for sin(theta) > 0 only, as the body itself is.

use crate::aux::{self, Aux, AuxKind};
use crate::model::Model;
use crate::poly::Poly;
use crate::var::{Var, VecCoord};
use crate::vector::Vec3;
use std::collections::HashMap;

fn var(c: VecCoord) -> Poly {
    Poly::var(Var::Vector(c))
}

/// The base of `sin(theta) = sqrt(e3_x^2 + e3_y^2)`.
pub fn sin_base() -> Poly {
    &(&var(VecCoord::E3X) * &var(VecCoord::E3X)) + &(&var(VecCoord::E3Y) * &var(VecCoord::E3Y))
}

/// Converts polynomials of the body frame to the vector state.
struct Converter<'a> {
    body: &'a [Aux],
    out: Vec<Aux>,
    done: HashMap<u16, Poly>,
}

impl Converter<'_> {
    fn sin(&mut self) -> Poly {
        aux::sqrt_of(&mut self.out, &sin_base(), "e3_x^2 + e3_y^2")
    }

    fn aux(&mut self, k: u16) -> Option<Poly> {
        if let Some(p) = self.done.get(&k) {
            return Some(p.clone());
        }
        let def = self.body.get(k as usize)?.clone();
        let base = self.poly(&def.base)?;
        let meaning = def.meaning.clone();
        let p = match def.kind {
            AuxKind::Sqrt => aux::sqrt_of(&mut self.out, &base, &meaning),
            AuxKind::InvSqrt => aux::inv_sqrt_of(&mut self.out, &base, &meaning),
            AuxKind::Inverse => aux::reciprocal_of(&mut self.out, &base, &meaning).ok()?,
        };
        self.done.insert(k, p.clone());
        Some(p)
    }

    fn poly(&mut self, p: &Poly) -> Option<Poly> {
        let mut out = Poly::zero();
        for (m, c) in p.terms() {
            let mut term = Poly::constant(c.clone());
            for (v, e) in m.factors() {
                let image = match v {
                    Var::Sin => self.sin(),
                    Var::Cos => var(VecCoord::E3Z),
                    Var::Param(_) | Var::Reciprocal(_) => Poly::var(v.clone()),
                    Var::Aux(k) => self.aux(*k)?,
                    _ => return None,
                };
                term = &term * &image.pow(*e);
            }
            out += &term;
        }
        Some(aux::simplify(&out, &self.out))
    }
}

/// The contact vector of `model` in the vector state and the values of its
/// domain conditions, with the auxiliaries they need; `None` when the contact
/// vector or a condition depends on more than theta (or on theta itself
/// outside sin and cos), or the contact vector has a component along e2.
pub fn contact(model: &Model) -> Option<(Vec3, Vec<Poly>, Vec<Aux>)> {
    let a = &model.contact;
    if !aux::is_zero(a.component(1), &model.aux) {
        return None;
    }
    let mut conv = Converter {
        body: &model.aux,
        out: Vec::new(),
        done: HashMap::new(),
    };
    let a1 = conv.poly(a.component(0))?;
    let a3 = conv.poly(a.component(2))?;
    let e3 = Vec3::new(var(VecCoord::E3X), var(VecCoord::E3Y), var(VecCoord::E3Z));
    let ez = Vec3::new(Poly::zero(), Poly::zero(), Poly::one());
    let mut out = e3.scale(&a3);
    if !a1.is_zero() {
        let inv_sin = aux::inv_sqrt_of(&mut conv.out, &sin_base(), "e3_x^2 + e3_y^2");
        let k = aux::simplify(&(&a1 * &inv_sin), &conv.out);
        let e1_sin = e3.scale(&var(VecCoord::E3Z)).sub(&ez);
        out = out.add(&e1_sin.scale(&k));
    }
    let mut domain = Vec::new();
    for c in &model.domain {
        domain.push(conv.poly(&c.value)?);
    }
    let list = conv.out;
    // 1 - cos^2 as sin^2 = e3_x^2 + e3_y^2, not as 1 - e3_z^2, which loses
    // every digit near theta = 0 (a disk landing flat)
    let well_conditioned = |p: &Poly| aux::simplify(&vertical_on_unit_axis(p), &list);
    Some((out.map(well_conditioned), domain, list))
}

/// `p` on the unit sphere |e3| = 1 with `e3_z^2` rewritten as
/// `1 - e3_x^2 - e3_y^2`, so that `1 - cos^2(theta)` becomes the horizontal
/// part of e3 squared, accurate near theta = 0 and pi.
pub fn vertical_on_unit_axis(p: &Poly) -> Poly {
    let z = Var::Vector(VecCoord::E3Z);
    let rest = &Poly::one() - &sin_base();
    let mut out = Poly::zero();
    for (k, coeff) in p.collect_in(&z) {
        out += &(&(&coeff * &Poly::var(z.clone()).pow(k % 2)) * &rest.pow(k / 2));
    }
    out
}

/// `p` on the unit sphere |e3| = 1: `e3_x^2` rewritten as `1 - e3_y^2 - e3_z^2`
/// (a normal form, like sin^2 = 1 - cos^2 in the body frame).
pub fn on_unit_axis(p: &Poly) -> Poly {
    let x = Var::Vector(VecCoord::E3X);
    let rest = &(&Poly::one() - &(&var(VecCoord::E3Y) * &var(VecCoord::E3Y)))
        - &(&var(VecCoord::E3Z) * &var(VecCoord::E3Z));
    let mut out = Poly::zero();
    for (k, coeff) in p.collect_in(&x) {
        out += &(&(&coeff * &Poly::var(x.clone()).pow(k % 2)) * &rest.pow(k / 2));
    }
    out
}
