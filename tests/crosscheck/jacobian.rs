//! The generated Jacobians against central finite differences of the
//! generated right-hand sides.

use crate::support;

use support::*;
use tt_model::{ContactBody, EccentricCylinder, VectorForm};

/// Compares `jac` with central differences of `f` at `y`, entry by entry, each
/// against the size of its row (so entries that vanish are compared absolutely).
fn check(name: &str, f: &dyn Fn(&[f64], &mut [f64]), y: &[f64], jac: &[f64]) {
    let sizes = own_sizes(y);
    compare(name, &central_differences(f, y, &sizes, 1e-6), &sizes, jac);
}

/// The size of each coordinate as its own magnitude, at least 1e-3.
fn own_sizes(y: &[f64]) -> Vec<f64> {
    y.iter().map(|v| v.abs().max(1e-3)).collect()
}

/// Central differences of `f` at `y` with the steps `h_j = step * sizes_j`,
/// row-major.
fn central_differences(
    f: &dyn Fn(&[f64], &mut [f64]),
    y: &[f64],
    sizes: &[f64],
    step: f64,
) -> Vec<f64> {
    let n = y.len();
    let mut fd = vec![0.0; n * n];
    for j in 0..n {
        let h = step * sizes[j];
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
    fd
}

/// [`check`] with the coordinates' sizes given and central differences of
/// steps 1e-5 and 5e-6 of them combined by one Richardson step (truncation
/// error O(h^4) instead of O(h^2)), for right-hand sides that vary on a scale
/// much finer than the coordinates' own (the regularised Coulomb term, which
/// turns over within eps of v_A = 0), and whose rounding is too large for
/// smaller steps.
fn check_extrapolated(
    name: &str,
    f: &dyn Fn(&[f64], &mut [f64]),
    y: &[f64],
    sizes: &[f64],
    jac: &[f64],
) {
    let coarse = central_differences(f, y, sizes, 1e-5);
    let fine = central_differences(f, y, sizes, 5e-6);
    let fd: Vec<f64> = fine
        .iter()
        .zip(&coarse)
        .map(|(f, c)| (4.0 * f - c) / 3.0)
        .collect();
    compare(name, &fd, sizes, jac);
}

/// Compares `jac` with the finite differences `fd` (both row-major), entry by
/// entry, each against the size of its row: its largest entry times the
/// coordinates' sizes.
fn compare(name: &str, fd: &[f64], sizes: &[f64], jac: &[f64]) {
    let n = sizes.len();
    for i in 0..n {
        // the size of row i: its largest entry times the coordinate scales
        let row = (0..n)
            .map(|j| (fd[i * n + j] * sizes[j]).abs())
            .fold(0.0, f64::max);
        for j in 0..n {
            let scale = row / sizes[j];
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

/// The README's tippe top with viscous and regularised Coulomb friction,
/// -mu_c g_n v_A / sqrt(|v_A|^2 + eps^2): its Jacobian differentiates the
/// auxiliary (|v_A|^2 + eps^2)^(-1/2), which no built-in body has.
#[derive(tt_model::ContactBody, Debug, Clone, Copy)]
#[body(
    contact = R * (alpha * e3 - ez),
    inertia = axisymmetric(I1, I3),
    friction = viscous(mu) + coulomb(mu_c, smooth = eps),
)]
#[allow(non_snake_case)]
struct CoulombTop {
    m: f64,
    g: f64,
    R: f64,
    alpha: f64,
    I1: f64,
    I3: f64,
    mu: f64,
    mu_c: f64,
    eps: f64,
}

/// A random Coulomb top and a random state whose gliding speed |v_A| is
/// between eps / 5 and 5 eps: where the regularised Coulomb term turns over,
/// so that its derivative is as large as it gets (about mu_c g_n / eps).
fn coulomb_case(r: &mut rand::rngs::StdRng) -> (CoulombTop, tt_model::EulerState) {
    use rand::Rng;
    let t = random_tippe_top(r);
    let eps = r.random_range(1e-3..1e-2);
    let body = CoulombTop {
        m: t.m,
        g: t.g,
        R: t.R,
        alpha: t.alpha,
        I1: t.I1,
        I3: t.I3,
        mu: t.mu,
        mu_c: r.random_range(0.05..0.5),
        eps,
    };
    let mut s = random_state(r);
    let speed = eps * r.random_range(0.2f64..5.0);
    let direction = r.random_range(0.0..std::f64::consts::TAU);
    s.nu_x = speed * direction.cos();
    s.nu_y = speed * direction.sin();
    (body, s)
}

/// The Jacobians of a body with Coulomb friction (Euler and vector form)
/// against finite differences, at gliding speeds comparable to eps.
///
/// The tolerance is the file's, 1e-6 of the row's size. The Coulomb term
/// turns over on the scale eps >= 1e-3 of v_A, finer than the coordinates'
/// own, and the vector form's right-hand side is rounded to about 1e-11 of
/// its terms (v_A = r' + (omega x a)_h cancels to about eps from |r'| ~ 1
/// m/s): plain central differences at the steps of the file's other checks
/// (1e-6 of each coordinate) miss by up to 2e-6 here, truncation and
/// rounding alike. So the steps are 1e-5 of each coordinate's size (of L, e3
/// and r' as vectors in the vector form), Richardson-extrapolated. Their
/// truncation error, about (dv / eps)^4 / 50 with dv the change of v_A over
/// a step (1e-5 |omega| |a| <= 5e-5 m/s), stays below 2e-7; their rounding,
/// 1e-11 of the terms over a step of 1e-5, is about 1e-8 of the row.
/// Measured over the 200 cases: at most 7e-10 (Euler form) and 2e-8 (vector
/// form). A sign error in the derivative of (|v_A|^2 + eps^2)^(-1/2)
/// changes the entries d/d(nu_x, nu_y) (d/d(r'), d/d(L) in the vector form)
/// by about mu_c g_n / (m eps), of the order of the row (the first case
/// already misses by 0.65 of it).
#[test]
fn jacobians_with_coulomb_friction_match_finite_differences() {
    let mut r = rng(0xC0C0);
    for case in 0..200 {
        let (body, s) = coulomb_case(&mut r);
        let y = s.to_array();
        let mut jac = [0.0; 36];
        assert!(ContactBody::jacobian(&body, &y, &mut jac));
        let speed = s.nu_x.hypot(s.nu_y) / body.eps;
        check_extrapolated(
            &format!("Coulomb top case {case} (|v_A| = {speed:.2} eps)"),
            &|y, d| body.rhs(y, d),
            &y,
            &own_sizes(&y),
            &jac,
        );
        let v = body.to_vector_state(&s).to_array();
        let mut vjac = [0.0; 64];
        VectorForm::vector_jacobian(&body, &v, &mut vjac);
        // the sizes of L, e3 and r' as vectors: a component of one near 0
        // varies on the scale of the others
        let l = v[0].hypot(v[1]).hypot(v[2]);
        let r_dot = v[6].hypot(v[7]).max(1e-3);
        let sizes = [l, l, l, 1.0, 1.0, 1.0, r_dot, r_dot];
        check_extrapolated(
            &format!("Coulomb top vector case {case} (|v_A| = {speed:.2} eps)"),
            &|y, d| body.vector_rhs(y, d),
            &v,
            &sizes,
            &vjac,
        );
    }
}
