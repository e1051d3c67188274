//! The vector form of the equations of motion: the state (L, e3, r') in the
//! inertial frame, eight first-order equations without coordinate singularity
//! (the paper's (EOM_TT_constraint)):
//!
//! `dL/dt = a x F`, `de3/dt = omega x e3`, `m r'' = F_horizontal`, with
//! `omega = L / I1 + (1/I3 - 1/I1) (L . e3) e3`, `F = g_n ez + F_f` and g_n from
//! the contact constraint differentiated twice, `m s_z'' = g_n - m g` with
//! `s_z = -a . ez`.
//!
//! The contact vector is the body frame's, converted ([`crate::inertial`]);
//! the moments of inertia and the mass must be products of parameters (so
//! that their reciprocals are); bodies outside that, and planar bodies, have
//! only the Euler-angle form. A rolling body's horizontal contact force is
//! solved for with g_n (v_A = 0 differentiated once), and its r' follows
//! m r'' = F_h, staying -(omega x a)_h.

use crate::aux::{Aux, AuxKind};
use crate::error::Error;
use crate::model::{FrictionTerm, Model, Motion};
use crate::poly::{Poly, ratio};
use crate::solve::{Equation, Solution, solve};
use crate::var::{Coord, Var, VecCoord};
use crate::vector::Vec3;

/// The derived vector form of a body.
#[derive(Debug, Clone)]
pub struct VectorForm {
    /// The time derivative of each state coordinate (may contain g_n).
    pub rates: Vec<(VecCoord, Poly)>,
    /// The solution for g_n.
    pub solution: Solution,
    /// The total energy in the vector state.
    pub energy: Poly,
    /// The Jellett integral -L . a in the vector state.
    pub jellett: Poly,
    /// omega x a, whose horizontal part with r' gives v_A.
    pub omega_cross_a: Vec3,
    /// Auxiliary quantities (a regularised 1/|v_A|) in the vector state.
    pub aux: Vec<Aux>,
    /// I1 and I3.
    pub inertia: (Poly, Poly),
    /// The values of the model's domain conditions in the vector state (same order).
    pub domain: Vec<Poly>,
    /// The factors the rates are products of, for code generation: the rates
    /// are `a x F`, `omega x e3` and `F_h / m`.
    pub parts: RateParts,
}

/// The vectors the vector form's rates are built from (with the unknowns
/// g_n and, when rolling, F_X, F_Y left in): emitted as nodes and crossed
/// there, so that the generated code keeps the products instead of their
/// expansion.
#[derive(Debug, Clone)]
pub struct RateParts {
    /// The contact vector a.
    pub a: Vec3,
    /// The angular velocity.
    pub omega: Vec3,
    /// The contact force F.
    pub force: Vec3,
    /// The symmetry axis e3.
    pub e3: Vec3,
    /// 1/m.
    pub inv_m: Poly,
}

fn var(c: VecCoord) -> Poly {
    Poly::var(Var::Vector(c))
}

impl VectorForm {
    /// Derives the vector form; `Ok(None)` when the body has none (see the module docs).
    pub fn new(model: &Model) -> Result<Option<VectorForm>, Error> {
        if model.motion == Motion::Planar {
            return Ok(None);
        }
        let Some((a, domain, mut aux)) = crate::inertial::contact(model) else {
            return Ok(None);
        };
        let (i1, i3) = (&model.inertia.i1, &model.inertia.i3);
        let (Some(inv_i1), Some(inv_i3), Some(inv_m)) = (
            i1.parameter_reciprocal(),
            i3.parameter_reciprocal(),
            model.mass.parameter_reciprocal(),
        ) else {
            return Ok(None);
        };
        let ez = Vec3::new(Poly::zero(), Poly::zero(), Poly::one());
        let e3 = Vec3::new(var(VecCoord::E3X), var(VecCoord::E3Y), var(VecCoord::E3Z));
        let l = Vec3::new(var(VecCoord::LX), var(VecCoord::LY), var(VecCoord::LZ));
        let r_dot = Vec3::new(var(VecCoord::VX), var(VecCoord::VY), Poly::zero());
        let omega = l
            .scale(&inv_i1)
            .add(&e3.scale(&(&l.dot(&e3) * &(&inv_i3 - &inv_i1))));
        let omega_cross_a = omega.cross(&a);
        let horizontal = |v: &Vec3| Vec3::new(v.0[0].clone(), v.0[1].clone(), Poly::zero());
        // rolling: v_A = 0 and the horizontal contact force (F_x, F_y along
        // X, Y) is an unknown; r' follows m r'' = F_h and stays -(omega x a)_h
        let v_a = if model.rolling {
            Vec3::zero()
        } else {
            horizontal(&r_dot.add(&omega_cross_a))
        };

        // friction; Coulomb's regularised 1/|v_A| anew in the vector state
        let g_n = Poly::var(Var::NormalForce);
        let mut force = ez.scale(&g_n);
        if model.rolling {
            force = force.add(&Vec3::new(
                Poly::var(Var::ContactForce(0)),
                Poly::var(Var::ContactForce(1)),
                Poly::zero(),
            ));
        }
        for term in &model.friction {
            let k = match term {
                FrictionTerm::Viscous { mu } => mu.clone(),
                FrictionTerm::Coulomb { mu_c, aux: index } => {
                    let euler_base = &model
                        .aux
                        .get(*index as usize)
                        .ok_or_else(|| Error::whole("internal: undefined auxiliary"))?
                        .base;
                    let eps2 = euler_base
                        .substitute(&Var::State(Coord::NuX), &Poly::zero())
                        .substitute(&Var::State(Coord::NuY), &Poly::zero());
                    let k = aux.len() as u16;
                    aux.push(Aux {
                        base: &v_a.dot(&v_a) + &eps2,
                        kind: AuxKind::InvSqrt,
                        meaning: "the regularised 1/|v_A| = (|v_A|^2 + eps^2)^(-1/2)".into(),
                    });
                    mu_c * &Poly::var(Var::Aux(k))
                }
            };
            force = force.sub(&v_a.scale(&(&k * &g_n)));
        }
        let e3_rate = omega.cross(&e3);
        let l_rate = a.cross(&force);
        let m = &model.mass;
        let r_ddot = force.scale(&inv_m);
        let rates = vec![
            (VecCoord::LX, l_rate.0[0].clone()),
            (VecCoord::LY, l_rate.0[1].clone()),
            (VecCoord::LZ, l_rate.0[2].clone()),
            (VecCoord::E3X, e3_rate.0[0].clone()),
            (VecCoord::E3Y, e3_rate.0[1].clone()),
            (VecCoord::E3Z, e3_rate.0[2].clone()),
            (VecCoord::VX, r_ddot.0[0].clone()),
            (VecCoord::VY, r_ddot.0[1].clone()),
        ];
        let form = VectorForm {
            rates,
            solution: Solution {
                unknowns: vec![],
                blocks: vec![],
            },
            energy: Poly::zero(),
            jellett: -&l.dot(&a),
            omega_cross_a: omega_cross_a.clone(),
            aux,
            inertia: (i1.clone(), i3.clone()),
            domain,
            parts: RateParts {
                a: a.clone(),
                omega: omega.clone(),
                force: force.clone(),
                e3: e3.clone(),
                inv_m: inv_m.clone(),
            },
        };
        // the constraint: the height of the centre of mass, twice differentiated
        let s_z = -&a.dot(&ez);
        let s_z_rate = form.time_derivative(&s_z)?;
        // v_A is horizontal exactly when d(a . ez)/dt = (omega x a) . ez
        let mismatch = crate::aux::reduce(&(&s_z_rate + &omega_cross_a.dot(&ez)), &form.aux);
        if !crate::inertial::on_unit_axis(&mismatch).is_zero() {
            // the body frame passed this check: a failure here is the engine's
            return Err(Error::at(
                model.contact_loc,
                "internal: the contact vector converted to the vector form does not glide horizontally; \
                 please report this description",
            ));
        }
        let s_z_acc = form.time_derivative(&s_z_rate)?;
        let g = &model.gravity;
        let constraint = &(&(m * &s_z_acc) - &g_n) + &(m * g);
        let mut equations = vec![Equation {
            name: "Newton's equation along ez (the contact constraint differentiated twice)".into(),
            poly: constraint,
        }];
        let mut unknowns = vec![Var::NormalForce];
        if model.rolling {
            // m d/dt (-(omega x a)_h) = F_h: the rolling constraint differentiated once
            for (i, axis) in ["X", "Y"].iter().enumerate() {
                let acc = form.time_derivative(&-&omega_cross_a.0[i])?;
                equations.push(Equation {
                    name: format!(
                        "Newton's equation along {axis} (rolling: v_A = 0 differentiated once)"
                    ),
                    poly: &(m * &acc) - &Poly::var(Var::ContactForce(i as u8)),
                });
                unknowns.push(Var::ContactForce(i as u8));
            }
        }
        let solution = solve(&equations, &unknowns)?;
        // the centre of mass moves with v_A - omega x a (v_A = 0 when rolling)
        let s_dot = if model.rolling {
            horizontal(&omega_cross_a.scale(&Poly::int(-1))).add(&ez.scale(&s_z_rate))
        } else {
            r_dot.add(&ez.scale(&s_z_rate))
        };
        let half = Poly::constant(ratio(1, 2));
        let energy = &(&(&(m * &s_dot.dot(&s_dot)) + &omega.dot(&l)) * &half) + &(&(m * g) * &s_z);
        Ok(Some(VectorForm {
            solution,
            energy,
            ..form
        }))
    }

    /// The time derivative along the vector form (with g_n left as the unknown).
    pub fn time_derivative(&self, p: &Poly) -> Result<Poly, Error> {
        crate::aux::chain_rule(p, &self.aux, &|q| {
            let mut out = Poly::zero();
            for v in q.vars() {
                let rate = match &v {
                    Var::Vector(c) => self
                        .rates
                        .iter()
                        .find(|(k, _)| k == c)
                        .map(|(_, r)| r.clone())
                        .unwrap_or_default(),
                    Var::Aux(_) | Var::Param(_) | Var::Reciprocal(_) => continue,
                    other => {
                        return Err(Error::whole(format!(
                            "internal: {other} is not a coordinate of the vector form"
                        )));
                    }
                };
                out += &(&q.partial(&v) * &rate);
            }
            Ok(out)
        })
    }
}
