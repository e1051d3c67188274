//! The generated Jacobians against central finite differences of the
//! generated right-hand sides.

mod support;

use support::*;
use tt_model::{ContactBody, EccentricCylinder, VectorForm};

/// Compares `jac` with central differences of `f` at `y`, entry by entry, each
/// against the size of its row (so entries that vanish are compared absolutely).
fn check(name: &str, f: &dyn Fn(&[f64], &mut [f64]), y: &[f64], jac: &[f64]) {
    let n = y.len();
    let mut fd = vec![0.0; n * n];
    for j in 0..n {
        let h = 1e-6 * y[j].abs().max(1e-3);
        let (mut p, mut m) = (y.to_vec(), y.to_vec());
        p[j] += h;
        m[j] -= h;
        let (mut fp, mut fm) = (vec![0.0; n], vec![0.0; n]);
        f(&p, &mut fp);
        f(&m, &mut fm);
        for i in 0..n {
            fd[i * n + j] = (fp[i] - fm[i]) / (2.0 * h);
        }
    }
    for i in 0..n {
        // the size of row i: its largest entry times the coordinate scales
        let row = (0..n)
            .map(|j| (fd[i * n + j] * y[j].abs().max(1e-3)).abs())
            .fold(0.0, f64::max);
        for j in 0..n {
            let scale = row / y[j].abs().max(1e-3);
            let d = relative_difference(jac[i * n + j], fd[i * n + j], scale);
            assert!(
                d < 1e-6,
                "{name}: entry ({i}, {j}): generated {}, finite differences {} ({d:e})",
                jac[i * n + j],
                fd[i * n + j]
            );
        }
    }
}

#[test]
fn euler_form_jacobian_matches_finite_differences() {
    let mut r = rng(0x7AC);
    for case in 0..200 {
        let body = random_tippe_top(&mut r);
        let y = random_state(&mut r).to_array();
        let mut jac = [0.0; 36];
        assert!(ContactBody::jacobian(&body, &y, &mut jac));
        check(
            &format!("tippe top case {case}"),
            &|y, d| body.rhs(y, d),
            &y,
            &jac,
        );
        let hst = random_gliding_hst(&mut r);
        assert!(ContactBody::jacobian(&hst, &y, &mut jac));
        check(
            &format!("gliding top case {case}"),
            &|y, d| hst.rhs(y, d),
            &y,
            &jac,
        );
    }
}

#[test]
fn planar_jacobian_matches_finite_differences() {
    let mut r = rng(0x7AD);
    for case in 0..200 {
        let body: EccentricCylinder = random_cylinder(&mut r);
        let y = random_planar_state(&mut r).to_array();
        let mut jac = [0.0; 9];
        assert!(ContactBody::jacobian(&body, &y, &mut jac));
        check(
            &format!("cylinder case {case}"),
            &|y, d| body.rhs(y, d),
            &y,
            &jac,
        );
    }
}

#[test]
fn vector_form_jacobian_matches_finite_differences() {
    let mut r = rng(0x7AE);
    for case in 0..200 {
        let body = random_tippe_top(&mut r);
        let y = body.to_vector_state(&random_state(&mut r)).to_array();
        let mut jac = [0.0; 64];
        VectorForm::vector_jacobian(&body, &y, &mut jac);
        check(
            &format!("vector form case {case}"),
            &|y, d| body.vector_rhs(y, d),
            &y,
            &jac,
        );
    }
}

/// The Jacobians of bodies with square roots and quotients in their contact
/// vectors (the egg's support height, the disk's 1/sin(theta) in the vector form).
#[test]
fn jacobians_of_the_egg_and_the_disk_match_finite_differences() {
    use tt_model::{EulerDiskGliding, SpinningEgg};
    let mut r = rng(0x7AD);
    for case in 0..100 {
        let egg = SpinningEgg {
            m: 0.05,
            g: 9.81,
            a: 0.02,
            b: 0.03,
            h: 0.004,
            I1: 1.3e-5,
            I3: 8e-6,
            mu: 0.3,
        };
        let disk = EulerDiskGliding {
            m: 0.1,
            g: 9.81,
            R: 0.04,
            I1: 4e-5,
            I3: 8e-5,
            mu: 0.4,
        };
        let y = random_state(&mut r).to_array();
        let mut jac = [0.0; 36];
        assert!(ContactBody::jacobian(&egg, &y, &mut jac));
        check(&format!("egg case {case}"), &|y, d| egg.rhs(y, d), &y, &jac);
        assert!(ContactBody::jacobian(&disk, &y, &mut jac));
        check(
            &format!("disk case {case}"),
            &|y, d| disk.rhs(y, d),
            &y,
            &jac,
        );
        let mut vjac = [0.0; 64];
        let v = egg.euler_to_vector(&y);
        VectorForm::vector_jacobian(&egg, &v, &mut vjac);
        check(
            &format!("egg vector case {case}"),
            &|y, d| egg.vector_rhs(y, d),
            &v,
            &vjac,
        );
        let v = disk.euler_to_vector(&y);
        VectorForm::vector_jacobian(&disk, &v, &mut vjac);
        check(
            &format!("disk vector case {case}"),
            &|y, d| disk.vector_rhs(y, d),
            &v,
            &vjac,
        );
    }
}
