//! The derivation: from a checked [`Model`] to the Newton-Euler equations, the
//! normal force, the energy and the Jellett integral.
//!
//! With Euler angles (theta, phi, psi) the angular velocity is
//! `omega = -phi_dot sin(theta) e1 + theta_dot e2 + omega3 e3`, the frame
//! (e1, e2, e3) turns with `omega_ref = -phi_dot sin(theta) e1 + theta_dot e2 +
//! phi_dot cos(theta) e3`, and the contact point glides with
//! `v_A = nu_x x + nu_y y`. The centre of mass moves with `s' = v_A - omega x a`;
//! its vertical part is what the contact constraint `ez . (s + a) = 0`,
//! differentiated once, demands (the engine checks this for the given contact
//! vector), and Newton's equation along ez is that constraint differentiated
//! twice, which determines g_n. The six equations
//! `m s'' = F - m g ez` (along x, y, ez) and `dL/dt = a x F` (along e1, e2, e3),
//! `F = g_n ez + F_f`, are linear in `(theta'', phi'', omega3', nu_x', nu_y', g_n)`
//! and are solved by [`crate::solve`].

use crate::description::Description;
use crate::error::Error;
use crate::model::{FrictionTerm, Model, Motion};
use crate::poly::{Poly, ratio};
use crate::rational::RationalFn;
use crate::solve::{Equation, Solution, solve};
use crate::var::{Coord, Var};
use crate::vector::Vec3;

/// Everything the macro emits code for, derived from a description.
#[derive(Debug, Clone)]
pub struct Derivation {
    /// The model the equations come from.
    pub model: Model,
    /// The velocity coordinates of the state (theta is always the first coordinate).
    pub coords: Vec<Coord>,
    /// The equations of motion, each `poly = 0`.
    pub equations: Vec<Equation>,
    /// The solution for the unknowns.
    pub solution: Solution,
    /// The total energy `1/2 m |s'|^2 + 1/2 omega . L + m g s . ez`.
    pub energy: Poly,
    /// The Jellett integral `-L . a`, where the body has it (conserved and not identically zero).
    pub jellett: Option<Poly>,
    /// The angular velocity.
    pub omega: Vec3,
    /// The angular momentum about the centre of mass.
    pub angular_momentum: Vec3,
    /// The velocity of the centre of mass.
    pub cm_velocity: Vec3,
    /// The contact-point velocity v_A.
    pub contact_velocity: Vec3,
    /// The contact force F.
    pub force: Vec3,
}

/// A declared quantity, derived.
#[derive(Debug, Clone)]
pub struct DerivedQuantity {
    /// Its name.
    pub name: String,
    /// Its value, a polynomial in the state (square roots as auxiliaries).
    pub value: Poly,
    /// Its time derivative with the unknowns (highest derivatives, g_n) left in.
    pub rate: Poly,
    /// Whether it was declared, and proven, conserved.
    pub conserved: bool,
}

/// The normal form modulo the relations of the auxiliaries (see [`crate::aux::reduce`]):
/// zero exactly when `p` vanishes wherever the square roots are real.
pub fn reduce_roots(p: &Poly, aux: &[crate::aux::Aux]) -> Poly {
    crate::aux::reduce(p, aux)
}

/// The time derivative along the motion, by the chain rule over the state:
/// `theta' = theta_dot`, and each velocity coordinate's derivative is its unknown.
pub fn time_derivative(p: &Poly, model: &Model) -> Result<Poly, Error> {
    crate::aux::chain_rule(p, &model.aux, &|q| {
        let mut out = &q.d_dtheta() * &Poly::var(Var::State(Coord::ThetaDot));
        for v in q.vars() {
            match &v {
                Var::State(c) => out += &(&q.partial(&v) * &Poly::var(Var::Rate(*c))),
                Var::Aux(_)
                | Var::Param(_)
                | Var::Reciprocal(_)
                | Var::Sin
                | Var::Cos
                | Var::Theta => {}
                Var::Rate(_)
                | Var::NormalForce
                | Var::ContactForce(_)
                | Var::Inverse(_)
                | Var::Vector(_) => {
                    return Err(Error::whole(format!(
                        "internal: cannot differentiate the unknown {v} in time"
                    )));
                }
            }
        }
        Ok(out)
    })
}

/// The time derivative of a vector given in the rotating frame (e1, e2, e3).
pub fn vector_time_derivative(v: &Vec3, omega_ref: &Vec3, model: &Model) -> Result<Vec3, Error> {
    let mut comps = Vec::with_capacity(3);
    for c in &v.0 {
        comps.push(time_derivative(c, model)?);
    }
    let [a, b, c]: [Poly; 3] = comps
        .try_into()
        .map_err(|_| Error::whole("internal: a vector has three components"))?;
    Ok(Vec3::new(a, b, c).add(&omega_ref.cross(v)))
}

fn state(c: Coord) -> Poly {
    Poly::var(Var::State(c))
}

impl Derivation {
    /// Derives the equations of motion of a model and solves them.
    pub fn new(model: Model) -> Result<Derivation, Error> {
        let s = Poly::var(Var::Sin);
        let c = Poly::var(Var::Cos);
        let planar = model.motion == Motion::Planar;
        let coords: Vec<Coord> = match (planar, model.rolling) {
            (true, false) => vec![Coord::ThetaDot, Coord::NuX],
            (true, true) => {
                return Err(Error::at(
                    model.friction_loc,
                    "rolling planar motion is not supported yet: a planar body glides (viscous, coulomb or none)",
                ));
            }
            // rolling: v_A = 0, no gliding coordinates
            (false, true) => vec![Coord::ThetaDot, Coord::PhiDot, Coord::Omega3],
            (false, false) => Coord::ALL.to_vec(),
        };
        let coord = |k: Coord| {
            if coords.contains(&k) {
                state(k)
            } else {
                Poly::zero()
            }
        };
        let (theta_dot, phi_dot, omega3) = (
            coord(Coord::ThetaDot),
            coord(Coord::PhiDot),
            coord(Coord::Omega3),
        );
        let omega_ref = Vec3::new(-&(&phi_dot * &s), theta_dot.clone(), &phi_dot * &c);
        let omega = Vec3::new(-&(&phi_dot * &s), theta_dot.clone(), omega3.clone());
        let i1 = &model.inertia.i1;
        let i3 = &model.inertia.i3;
        let angular_momentum = Vec3::new(
            omega.component(0) * i1,
            omega.component(1) * i1,
            omega.component(2) * i3,
        );
        let a = model.contact.clone();
        let ez = Vec3::ez();
        let contact_velocity = Vec3::x()
            .scale(&coord(Coord::NuX))
            .add(&Vec3::y().scale(&coord(Coord::NuY)));

        // The contact constraint, differentiated once: ez . (s' + a') = 0 must
        // hold with s' = v_A - omega x a and v_A horizontal.
        let a_rate = vector_time_derivative(&a, &omega_ref, &model)?;
        let mismatch = crate::aux::reduce(&ez.dot(&a_rate.sub(&omega.cross(&a))), &model.aux);
        if !mismatch.is_zero() {
            return Err(Error::at(
                model.contact_loc,
                format!(
                    "this contact vector does not describe a convex body touching the plane at its lowest point: \
                     ez . (da/dt - omega x a) = {mismatch} is not zero, so the contact point could not glide horizontally"
                ),
            ));
        }
        let cm_velocity = contact_velocity.sub(&omega.cross(&a));

        let g_n = Poly::var(Var::NormalForce);
        let mut force = ez.scale(&g_n);
        // rolling: the horizontal contact force is whatever keeps v_A = 0
        let contact_forces: Vec<Var> = match (model.rolling, planar) {
            (false, _) => vec![],
            (true, true) => vec![Var::ContactForce(0)],
            (true, false) => vec![Var::ContactForce(0), Var::ContactForce(1)],
        };
        for f in &contact_forces {
            let direction = if *f == Var::ContactForce(0) {
                Vec3::x()
            } else {
                Vec3::y()
            };
            force = force.add(&direction.scale(&Poly::var(f.clone())));
        }
        for term in &model.friction {
            let k = match term {
                FrictionTerm::Viscous { mu } => mu.clone(),
                FrictionTerm::Coulomb { mu_c, aux } => mu_c * &Poly::var(Var::Aux(*aux)),
            };
            force = force.sub(&contact_velocity.scale(&(&k * &g_n)));
        }
        let m = &model.mass;
        let g = &model.gravity;
        let newton = vector_time_derivative(&cm_velocity, &omega_ref, &model)?
            .scale(m)
            .sub(&force)
            .add(&ez.scale(&(m * g)));
        let euler =
            vector_time_derivative(&angular_momentum, &omega_ref, &model)?.sub(&a.cross(&force));

        let all = [
            ("Newton's equation along x", newton.dot(&Vec3::x())),
            ("Newton's equation along y", newton.dot(&Vec3::y())),
            (
                "Newton's equation along ez (the contact constraint differentiated twice)",
                newton.dot(&ez),
            ),
            ("Euler's equation along e1", euler.component(0).clone()),
            ("Euler's equation along e2", euler.component(1).clone()),
            ("Euler's equation along e3", euler.component(2).clone()),
        ];
        let mut equations = Vec::new();
        for (name, poly) in all {
            let poly = crate::aux::simplify(&poly, &model.aux);
            if crate::aux::is_zero(&poly, &model.aux) {
                continue;
            }
            equations.push(Equation {
                name: name.to_string(),
                poly,
            });
        }
        let mut unknowns: Vec<Var> = coords.iter().map(|&k| Var::Rate(k)).collect();
        unknowns.push(Var::NormalForce);
        unknowns.extend(contact_forces);
        if planar && equations.len() != unknowns.len() {
            return Err(Error::whole(format!(
                "the planar reduction phi_dot = omega3 = nu_y = 0 is not invariant for this body: \
                 {} equations of motion remain for the {} unknowns {}",
                equations.len(),
                unknowns.len(),
                unknowns
                    .iter()
                    .map(|u| u.to_string())
                    .collect::<Vec<_>>()
                    .join(", ")
            )));
        }
        let solution = solve(&equations, &unknowns)?;

        let potential = &(&(m * g) * &ez.dot(&a)) * &Poly::int(-1);
        let half = Poly::constant(ratio(1, 2));
        let kinetic =
            &(&(m * &cm_velocity.dot(&cm_velocity)) + &omega.dot(&angular_momentum)) * &half;
        let energy = &kinetic + &potential;

        let lambda = -&angular_momentum.dot(&a);
        let mut d = Derivation {
            model,
            coords,
            equations,
            solution,
            energy,
            jellett: None,
            omega,
            angular_momentum,
            cm_velocity,
            contact_velocity,
            force,
        };
        if !crate::aux::is_zero(&lambda, &d.model.aux)
            && crate::aux::is_zero(&d.rate_along_flow(&lambda)?.num, &d.model.aux)
        {
            d.jellett = Some(lambda);
        }
        Ok(d)
    }

    /// The time derivative of `q` along the derived flow, as an exact rational
    /// function of the state (the unknowns replaced by the solution).
    pub fn rate_along_flow(&self, q: &Poly) -> Result<RationalFn, Error> {
        let rate = time_derivative(q, &self.model)?;
        Ok(self.along_flow(&rate, &self.solution.over_common_denominator()))
    }

    /// `rate`, a polynomial in the state and the unknowns, with the unknowns
    /// replaced by the solution; `common` is the solution over its common
    /// denominator (`Solution::over_common_denominator`), which callers with
    /// several rates compute once.
    fn along_flow(&self, rate: &Poly, common: &(Vec<Poly>, Poly)) -> RationalFn {
        let (nums, den) = common;
        if let Some(num) = self.solution.linear_numerator(rate, nums, den) {
            return RationalFn::new(num, den.clone());
        }
        let solved = self.solution.rational();
        RationalFn::substitute(rate, &|v| {
            self.solution
                .unknowns
                .iter()
                .position(|w| w == v)
                .map(|i| solved[i].clone())
        })
    }

    /// Interprets the description's declared quantities over the kinematics of
    /// this derivation (L, omega, a, v_A, s, the Euler coordinates), proves those
    /// declared conserved, and returns them with their time derivatives.
    pub fn quantities(
        &mut self,
        description: &Description,
    ) -> Result<Vec<DerivedQuantity>, Vec<Error>> {
        use crate::value::{Scope, Value};
        let ez = Vec3::ez();
        let height = -&self.model.contact.dot(&ez);
        let coord = |c: Coord| {
            if self.coords.contains(&c) {
                Poly::var(Var::State(c))
            } else {
                Poly::zero()
            }
        };
        let extra: Vec<(&str, Value)> = vec![
            ("L", Value::Vector(self.angular_momentum.clone())),
            ("omega", Value::Vector(self.omega.clone())),
            ("a", Value::Vector(self.model.contact.clone())),
            ("v_A", Value::Vector(self.contact_velocity.clone())),
            ("s", Value::Vector(ez.scale(&height))),
            ("theta_dot", Value::Scalar(coord(Coord::ThetaDot))),
            ("phi_dot", Value::Scalar(coord(Coord::PhiDot))),
            ("omega3", Value::Scalar(coord(Coord::Omega3))),
            ("nu_x", Value::Scalar(coord(Coord::NuX))),
            ("nu_y", Value::Scalar(coord(Coord::NuY))),
        ];
        let roots = std::cell::RefCell::new(self.model.aux.clone());
        let mut errors = Vec::new();
        let mut values = Vec::new();
        {
            let scope = Scope {
                params: &description.params,
                body: &description.name,
                extra: &extra,
                roots: Some(&roots),
            };
            for q in &description.quantities {
                match scope.scalar(&q.expr, &format!("the quantity `{}`", q.name)) {
                    Ok(p) => values.push((q, p)),
                    Err(e) => errors.push(e),
                }
            }
        }
        self.model.aux = roots.into_inner();
        let mut out = Vec::new();
        let mut common = None;
        for (q, value) in values {
            crate::budget::at(q.loc, "deriving the rate of");
            let rate_poly = match time_derivative(&value, &self.model) {
                Ok(r) => r,
                Err(e) => {
                    errors.push(e);
                    continue;
                }
            };
            let common = common.get_or_insert_with(|| self.solution.over_common_denominator());
            let rate = self.along_flow(&rate_poly, common);
            if q.conserved {
                let residue = reduce_roots(&rate.num, &self.model.aux);
                if !residue.is_zero() {
                    errors.push(Error::at(
                        q.loc,
                        format!(
                            "`{}` is declared conserved, but its rate along the flow does not vanish: d{}/dt = ({}) / ({})",
                            q.name,
                            q.name,
                            crate::aux::shown(&residue, &self.model.aux),
                            crate::aux::shown(&rate.den, &self.model.aux)
                        ),
                    ));
                    continue;
                }
            }
            out.push(DerivedQuantity {
                name: q.name.clone(),
                value,
                rate: rate_poly,
                conserved: q.conserved,
            });
        }
        if errors.is_empty() {
            Ok(out)
        } else {
            Err(errors)
        }
    }

    /// The names of the first-order state: `theta` and the velocity coordinates.
    pub fn state_names(&self) -> Vec<&'static str> {
        std::iter::once("theta")
            .chain(self.coords.iter().map(|c| c.name()))
            .collect()
    }
}
