//! Sampled sign checks of functions of theta and the parameters, for the
//! compile-time refusals that a sign cannot be proven for: a square root of
//! something negative everywhere, a contact point that is the highest point.
//!
//! The samples are deterministic: theta on a grid strictly inside (0, pi), the
//! parameters drawn positive from [0.2, 2] (within the body's rules, where
//! given), the velocity coordinates from [-2, 2]. A refusal says that the
//! sign was the wrong one at every sample, so a body is refused only when
//! it is wrong for all of them; the run-time checks then guard the rest.

use crate::aux::{self, Aux};
use crate::model::Rule;
use crate::var::Var;

/// The number of theta values on the grid.
pub const THETAS: usize = 24;
/// The number of parameter draws.
pub const DRAWS: usize = 12;

/// A small deterministic generator (splitmix64).
struct Draw(u64);

impl Draw {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// A sampled point: theta, the parameters, the velocity coordinates.
pub struct Point {
    theta: f64,
    params: Vec<(String, f64)>,
    velocities: [f64; 5],
}

impl Point {
    /// The value of a variable at this point (`NaN` for unknowns).
    pub fn value(&self, v: &Var) -> f64 {
        match v {
            Var::Sin => self.theta.sin(),
            Var::Cos => self.theta.cos(),
            Var::Theta => self.theta,
            Var::Param(p) => self.param(p),
            Var::Reciprocal(p) => 1.0 / self.param(p),
            Var::State(c) => self.velocities[*c as usize],
            _ => f64::NAN,
        }
    }

    fn param(&self, name: &str) -> f64 {
        self.params
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, x)| *x)
            .unwrap_or(f64::NAN)
    }
}

/// The sample points: parameter draws that satisfy `rules`, each at every
/// theta of the grid.
pub fn points(params: &[String], rules: &[Rule]) -> Vec<Point> {
    let mut draw = Draw(0x7474_5f73_616d_706c);
    let mut out = Vec::new();
    let mut accepted = 0;
    for _ in 0..DRAWS * 20 {
        if accepted == DRAWS {
            break;
        }
        let values: Vec<(String, f64)> = params
            .iter()
            .map(|p| (p.clone(), 0.2 + 1.8 * draw.next()))
            .collect();
        let velocities = [(); 5].map(|_| 4.0 * draw.next() - 2.0);
        let probe = Point {
            theta: 1.0,
            params: values.clone(),
            velocities,
        };
        let ok = rules.iter().all(|r| {
            let (l, rr) = (
                r.lhs.eval(&|v| probe.value(v)),
                r.rhs.eval(&|v| probe.value(v)),
            );
            r.op.holds(l, rr)
        });
        if !ok {
            continue;
        }
        accepted += 1;
        for k in 0..THETAS {
            let theta = std::f64::consts::PI * (k as f64 + 0.5) / THETAS as f64;
            out.push(Point {
                theta,
                params: values.clone(),
                velocities,
            });
        }
    }
    out
}

/// Whether `p` is negative (below `-1e-12` relative to its scale) at every sample point.
pub fn negative_everywhere(p: &crate::poly::Poly, list: &[Aux], params: &[String]) -> bool {
    below_everywhere(p, list, &points(params, &[]))
}

/// Whether `p` is clearly negative at every one of `points` (NaN counts as not negative).
pub fn below_everywhere(p: &crate::poly::Poly, list: &[Aux], points: &[Point]) -> bool {
    !points.is_empty()
        && points.iter().all(|pt| {
            let x = aux::eval(p, list, &|v| pt.value(v));
            x < -1e-12
        })
}
