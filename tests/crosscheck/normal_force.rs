//! `normal_force_and_denominator`, the generated evaluation of g_n and its
//! denominator at once (their common terms computed once), against
//! `normal_force` and `normal_force_denominator` one by one: the same values,
//! bit for bit, in both forms of the built-in bodies, at seeded random states.

use crate::support;

use rand::Rng;
use support::{random_cylinder, random_gliding_hst, random_tippe_top, rng};
use tt_model::{ContactBody, VectorForm};

/// Random Euler states (`theta` in `0.05..3.1`, the rest in `-20..20`).
fn euler_states(r: &mut impl Rng, dim: usize) -> Vec<Vec<f64>> {
    (0..64)
        .map(|_| {
            let mut s: Vec<f64> = (0..dim).map(|_| r.random_range(-20.0..20.0)).collect();
            s[0] = r.random_range(0.05..3.1);
            s
        })
        .collect()
}

fn same_euler<B: ContactBody>(body: &B, r: &mut impl Rng, what: &str) {
    for y in euler_states(r, B::STATE.len()) {
        let (g_n, denominator) = body.normal_force_and_denominator(&y);
        assert_eq!(
            g_n.to_bits(),
            body.normal_force(&y).to_bits(),
            "{what}: g_n at {y:?}"
        );
        assert_eq!(
            denominator.to_bits(),
            body.normal_force_denominator(&y).to_bits(),
            "{what}: the denominator at {y:?}"
        );
    }
}

fn same_vector<B: VectorForm>(body: &B, r: &mut impl Rng, what: &str) {
    for euler in euler_states(r, 6) {
        let y = body.euler_to_vector(&euler[..B::STATE.len().min(6)]);
        let (g_n, denominator) = body.vector_normal_force_and_denominator(&y);
        assert_eq!(
            g_n.to_bits(),
            body.vector_normal_force(&y).to_bits(),
            "{what}: g_n at {y:?}"
        );
        assert_eq!(
            denominator.to_bits(),
            body.vector_normal_force_denominator(&y).to_bits(),
            "{what}: the denominator at {y:?}"
        );
    }
}

#[test]
fn g_n_and_its_denominator_at_once_are_each_of_them() {
    let mut r = rng(53);
    for _ in 0..5 {
        let top = random_tippe_top(&mut r);
        same_euler(&top, &mut r, "tippe top");
        same_vector(&top, &mut r, "tippe top, vector form");
        let hst = random_gliding_hst(&mut r);
        same_euler(&hst, &mut r, "gliding HST");
        same_vector(&hst, &mut r, "gliding HST, vector form");
        same_euler(&random_cylinder(&mut r), &mut r, "eccentric cylinder");
    }
    let egg = tt_model::SpinningEgg {
        m: 0.05,
        g: 9.81,
        a: 0.03,
        b: 0.02,
        h: 0.004,
        I1: 8e-6,
        I3: 6e-6,
        mu: 0.3,
    };
    same_euler(&egg, &mut r, "spinning egg");
    same_vector(&egg, &mut r, "spinning egg, vector form");
}
