//! Bodies described by their shape: the tippe top as a sphere with an offset
//! centre of mass, the spinning egg (a spheroid) and Euler's disk, checked
//! against descriptions written by hand and against physics worked out
//! independently of the engine.

#![allow(non_snake_case)]

use crate::support;

use rand::Rng;
use support::*;
use tt_model::simulate::{Options, StopReason, VectorEquations, simulate};
use tt_model::{ContactBody, EulerDisk, EulerState, RollingState, SpinningEgg, VectorForm};

/// The tippe top written with a shape instead of its contact vector.
#[derive(ContactBody, Debug, Clone, Copy)]
#[body(
    shape = sphere(R),
    centre_of_mass = -alpha * R * e3,
    inertia = axisymmetric(I1, I3),
    friction = viscous(mu),
)]
struct SphereTop {
    m: f64,
    g: f64,
    R: f64,
    alpha: f64,
    I1: f64,
    I3: f64,
    mu: f64,
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * a.abs().max(b.abs()).max(1.0)
}

#[test]
fn the_tippe_top_as_a_sphere_shape_has_the_same_rates_at_1000_states() {
    let mut r = rng(9001);
    let mut worst = 0.0f64;
    for _ in 0..1000 {
        let t = random_tippe_top(&mut r);
        let s = SphereTop {
            m: t.m,
            g: t.g,
            R: t.R,
            alpha: t.alpha,
            I1: t.I1,
            I3: t.I3,
            mu: t.mu,
        };
        let y = random_state(&mut r).to_array();
        let (mut a, mut b) = ([0.0; 6], [0.0; 6]);
        t.rhs(&y, &mut a);
        s.rhs(&y, &mut b);
        for i in 0..6 {
            let d = (a[i] - b[i]).abs() / a[i].abs().max(1.0);
            worst = worst.max(d);
        }
        assert!(close(t.normal_force(&y), s.normal_force(&y), 1e-13));
    }
    println!("sphere shape vs contact vector: worst relative difference {worst:.1e}");
    assert!(worst <= 1e-13, "{worst}");
}

/// A spinning egg with equal semi-axes is a sphere of radius a whose centre
/// of mass sits h along e3 from its centre: the tippe top with R = a and
/// alpha = -h / a (the tippe top's centre of mass is alpha R *below* the
/// centre, along -e3; the egg's h is measured along +e3).
#[test]
fn the_egg_with_equal_axes_is_the_tippe_top_with_alpha_minus_h_over_a() {
    let mut r = rng(9002);
    let mut worst = 0.0f64;
    for _ in 0..1000 {
        let t = random_tippe_top(&mut r);
        let egg = SpinningEgg {
            m: t.m,
            g: t.g,
            a: t.R,
            b: t.R,
            h: -t.alpha * t.R,
            I1: t.I1,
            I3: t.I3,
            mu: t.mu,
        };
        let y = random_state(&mut r).to_array();
        let (mut a, mut b) = ([0.0; 6], [0.0; 6]);
        t.rhs(&y, &mut a);
        egg.rhs(&y, &mut b);
        for i in 0..6 {
            worst = worst.max((a[i] - b[i]).abs() / a[i].abs().max(1.0));
        }
        let (ea, eb) = (t.total_energy(&y), egg.total_energy(&y));
        assert!(close(ea, eb, 1e-12), "{ea} {eb}");
    }
    println!("egg with a = b vs tippe top: worst relative difference {worst:.1e}");
    assert!(worst <= 1e-12, "{worst}");
}

/// The contact point of a spheroid (semi-axes a, a, b about e3) on a plane
/// with upward normal ez, from its centre: the support point
/// `M n / sqrt(n . M n)` of the ellipsoid `x . M^-1 x = 1` in the direction
/// `n = -ez`, with `M = a^2 (1 - e3 e3) + b^2 e3 e3`. Written without the
/// engine, in the inertial frame.
fn spheroid_contact(a: f64, b: f64, h: f64, e3: [f64; 3]) -> [f64; 3] {
    let n = [0.0, 0.0, -1.0];
    let n3 = n[2] * e3[2] + n[1] * e3[1] + n[0] * e3[0];
    let mn: Vec<f64> = (0..3)
        .map(|i| a * a * n[i] + (b * b - a * a) * n3 * e3[i])
        .collect();
    let norm = (a * a + (b * b - a * a) * n3 * n3).sqrt();
    [0, 1, 2].map(|i| mn[i] / norm - h * e3[i])
}

fn cross(u: [f64; 3], v: [f64; 3]) -> [f64; 3] {
    [
        u[1] * v[2] - u[2] * v[1],
        u[2] * v[0] - u[0] * v[2],
        u[0] * v[1] - u[1] * v[0],
    ]
}

/// Newton's and Euler's equations, m s'' = F - m g ez and dL/dt = a x F,
/// evaluated along a simulated egg trajectory with finite differences: the
/// contact point from the spheroid's geometry, s'' from the samples.
#[test]
fn newton_euler_residuals_vanish_along_an_egg_trajectory() {
    let egg = SpinningEgg {
        m: 0.05,
        g: 9.81,
        a: 0.02,
        b: 0.03,
        h: 0.003,
        I1: 1.3e-5,
        I3: 8e-6,
        mu: 0.3,
    };
    let start = EulerState {
        theta: 1.2,
        theta_dot: 0.5,
        phi_dot: 20.0,
        omega3: 5.0,
        nu_x: 0.01,
        nu_y: 0.0,
    };
    let y0 = egg.euler_to_vector(&start.to_array());
    let dt = 1e-4;
    let options = Options {
        t_end: 0.5,
        dt,
        rtol: 1e-12,
        atol: 1e-14,
        ..Options::default()
    };
    let outcome = simulate(&VectorEquations::new(egg), &y0, &options).expect("valid options");
    assert_eq!(outcome.stop, StopReason::Completed, "{}", outcome.stop);
    let samples = &outcome.samples;
    let (m, g) = (egg.m, egg.g);
    let height = |y: &[f64]| -spheroid_contact(egg.a, egg.b, egg.h, [y[3], y[4], y[5]])[2];
    let mut worst_newton = 0.0f64;
    let mut worst_euler = 0.0f64;
    for k in (2..samples.len() - 2).step_by(97) {
        let y = &samples[k].y;
        // fourth-order central differences
        let at = |i: usize, q: &dyn Fn(&[f64]) -> f64| q(&samples[i].y);
        let first = |q: &dyn Fn(&[f64]) -> f64| {
            (-at(k + 2, q) + 8.0 * at(k + 1, q) - 8.0 * at(k - 1, q) + at(k - 2, q)) / (12.0 * dt)
        };
        let second = |q: &dyn Fn(&[f64]) -> f64| {
            (-at(k + 2, q) + 16.0 * at(k + 1, q) - 30.0 * at(k, q) + 16.0 * at(k - 1, q)
                - at(k - 2, q))
                / (12.0 * dt * dt)
        };
        let d = |j: usize| first(&|y: &[f64]| y[j]);
        // F from Newton: horizontal m r'', vertical m s_z'' + m g
        let s_zz = second(&height);
        let force = [m * d(6), m * d(7), m * s_zz + m * g];
        // the normal force is the vertical part; it must be the engine's g_n
        let g_n = egg.vector_normal_force(y);
        worst_newton = worst_newton.max((force[2] - g_n).abs() / (m * g));
        let a = spheroid_contact(egg.a, egg.b, egg.h, [y[3], y[4], y[5]]);
        let torque = cross(a, force);
        let scale = m * g * egg.b;
        for (i, torque_i) in torque.iter().enumerate() {
            worst_euler = worst_euler.max((d(i) - torque_i).abs() / scale);
        }
    }
    println!(
        "egg Newton residual {worst_newton:.1e} (of m g), Euler residual {worst_euler:.1e} (of m g b)"
    );
    assert!(worst_newton < 1e-7, "{worst_newton}");
    assert!(worst_euler < 1e-7, "{worst_euler}");
}

/// Moffatt's steady state of Euler's disk: rolling with its centre at rest,
/// the angular velocity along the diameter through the contact point, the
/// disk precesses at Omega with Omega^2 sin(theta) = m g R / I1 (= 4 g / R for
/// a uniform disk), theta the angle between the disk and the plane. Worked
/// out by hand: dL/dt = Omega ez x L with L = -I1 Omega sin(theta) e1 balances
/// the torque of m g ez about the centre of mass.
#[test]
fn the_rolling_disk_precesses_steadily_at_moffatts_rate() {
    let mut r = rng(9003);
    for _ in 0..50 {
        let (m, R) = (r.random_range(0.1..1.0), r.random_range(0.02..0.1));
        let disk = EulerDisk {
            m,
            g: 9.81,
            R,
            I1: m * R * R / 4.0,
            I3: m * R * R / 2.0,
        };
        let theta: f64 = r.random_range(0.05..1.5);
        let omega = (m * disk.g * R / (disk.I1 * theta.sin())).sqrt();
        let state = RollingState {
            theta,
            theta_dot: 0.0,
            phi_dot: omega,
            omega3: 0.0,
        };
        let rates = disk.rates(&state);
        let scale = omega * omega;
        assert!(rates.theta_ddot.abs() < 1e-12 * scale, "{:?}", rates);
        assert!(rates.phi_ddot.abs() < 1e-12 * scale, "{:?}", rates);
        assert!(rates.omega3_dot.abs() < 1e-12 * scale, "{:?}", rates);
        assert!(
            close(rates.g_n, m * disk.g, 1e-12),
            "{} vs {}",
            rates.g_n,
            m * disk.g
        );
    }
}

/// The wobble of a disk rolling upright at spin Omega: linearised by hand
/// about theta = pi/2, theta = pi/2 + eps obeys
/// (I1 + m R^2) eps'' + [(I3 + m R^2) I3 Omega^2 / I1 - m g R] eps = 0
/// (with phi_dot = I3 Omega eps / I1), so for the uniform disk
/// w^2 = 4/5 (3 Omega^2 - g/R): upright rolling is stable for Omega^2 > g/(3R).
#[test]
fn the_upright_rolling_disk_wobbles_at_the_linear_frequency() {
    let (m, R) = (0.3, 0.05);
    let disk = EulerDisk {
        m,
        g: 9.81,
        R,
        I1: m * R * R / 4.0,
        I3: m * R * R / 2.0,
    };
    for spin in [15.0, 30.0, 60.0] {
        let eps = 1e-5;
        let w2 = ((disk.I3 + m * R * R) * disk.I3 * spin * spin / disk.I1 - m * disk.g * R)
            / (disk.I1 + m * R * R);
        let period = 2.0 * std::f64::consts::PI / w2.sqrt();
        let state = RollingState {
            theta: std::f64::consts::FRAC_PI_2 + eps,
            theta_dot: 0.0,
            phi_dot: disk.I3 * spin * eps / disk.I1,
            omega3: spin,
        };
        let dt = period / 400.0;
        let options = Options {
            t_end: 3.2 * period,
            dt,
            rtol: 1e-12,
            atol: 1e-15,
            ..Options::default()
        };
        let outcome = simulate(
            &tt_model::simulate::EulerEquations::new(disk),
            &state.to_array(),
            &options,
        )
        .expect("valid options");
        assert_eq!(outcome.stop, StopReason::Completed, "{}", outcome.stop);
        // upward crossings of theta = pi/2 + eps/2 one period apart... use the maxima instead:
        // the times where theta - pi/2 changes sign from + to -, each period once
        let crossings: Vec<f64> = outcome
            .samples
            .windows(2)
            .filter(|w| {
                w[0].theta() > std::f64::consts::FRAC_PI_2
                    && w[1].theta() <= std::f64::consts::FRAC_PI_2
            })
            .map(|w| {
                let (a, b) = (
                    w[0].theta() - std::f64::consts::FRAC_PI_2,
                    w[1].theta() - std::f64::consts::FRAC_PI_2,
                );
                w[0].t + (w[1].t - w[0].t) * a / (a - b)
            })
            .collect();
        assert!(crossings.len() >= 3, "{crossings:?}");
        let measured = (crossings[2] - crossings[0]) / 2.0;
        println!("spin {spin}: wobble period {measured:.6e} s, linear theory {period:.6e} s");
        assert!(close(measured, period, 1e-3), "{measured} vs {period}");
    }
}

/// A frictionless disk falling towards the plane lands flat: the run stops
/// there with the reason, and the centre of mass never goes below the plane.
#[test]
fn a_frictionless_disk_falling_flat_stops_when_it_lands() {
    use tt_model::EulerDiskGliding;
    let (m, R) = (0.1, 0.05);
    let disk = EulerDiskGliding {
        m,
        g: 9.81,
        R,
        I1: m * R * R / 4.0,
        I3: m * R * R / 2.0,
        mu: 0.0,
    };
    let start = EulerState {
        theta: 0.6,
        ..Default::default()
    };
    for vector in [false, true] {
        let options = Options {
            t_end: 5.0,
            dt: 1e-3,
            ..Options::default()
        };
        let outcome = if vector {
            simulate(
                &VectorEquations::new(disk),
                &disk.euler_to_vector(&start.to_array()),
                &options,
            )
        } else {
            simulate(
                &tt_model::simulate::EulerEquations::new(disk),
                &start.to_array(),
                &options,
            )
        }
        .expect("valid options");
        let StopReason::LeftDomain { t, failure, .. } = &outcome.stop else {
            panic!("vector form {vector}: {}", outcome.stop);
        };
        println!("vector form {vector}: {} ", outcome.stop);
        assert!(failure.contains("disk lands flat"), "{failure}");
        assert!(*t > 0.05 && *t < 1.0, "{t}");
        for s in &outcome.samples {
            // the centre of mass's height R sin(theta) stays positive
            assert!(s.theta() > 0.0 && s.theta() < std::f64::consts::PI, "{s:?}");
        }
    }
}

/// The gliding heavy symmetric top is described while its centre of mass is
/// above its tip: a top falling over stops at theta = pi/2.
#[test]
fn the_gliding_top_stops_when_its_centre_of_mass_comes_down_to_the_plane() {
    let top = tt_model::GlidingHst {
        m: 0.02,
        g: 9.81,
        l: 0.02,
        I1: 8e-6,
        I3: 3e-6,
        mu: 0.3,
    };
    let start = EulerState {
        theta: 0.5,
        omega3: 5.0,
        ..Default::default()
    };
    let options = Options {
        t_end: 10.0,
        dt: 1e-3,
        ..Options::default()
    };
    let outcome = simulate(
        &tt_model::simulate::EulerEquations::new(top),
        &start.to_array(),
        &options,
    )
    .expect("valid");
    let StopReason::LeftDomain { state, failure, .. } = &outcome.stop else {
        panic!("{}", outcome.stop);
    };
    assert!(failure.contains("centre of mass comes down"), "{failure}");
    assert!(
        (state[0] - std::f64::consts::FRAC_PI_2).abs() < 1e-9,
        "{state:?}"
    );
}

/// The spinning egg paradox (Moffatt and Shimomura, Nature 416 (2002) 385): a
/// prolate spheroid spun fast enough about the vertical while lying on its
/// side rises towards spinning on its end, while a slow spin leaves it on its
/// side. With viscous friction the rise ends in a steady rolling precession
/// once the contact point stops gliding. -L . a, not an integral for the egg,
/// changes only slowly (the gyroscopic approximation of Moffatt and Shimomura).
#[test]
fn a_fast_spun_egg_rises_and_a_slow_one_stays_on_its_side() {
    let (m, a, b) = (0.05, 0.02, 0.03);
    let egg = SpinningEgg {
        m,
        g: 9.81,
        a,
        b,
        h: 0.0,
        I1: m * (a * a + b * b) / 5.0,
        I3: 2.0 * m * a * a / 5.0,
        mu: 0.3,
    };
    let run = |spin: f64| {
        let theta: f64 = 1.4;
        // spinning about the vertical: omega = spin ez
        let start = EulerState {
            theta,
            phi_dot: spin,
            omega3: spin * theta.cos(),
            ..Default::default()
        };
        let options = Options {
            t_end: 8.0,
            dt: 0.01,
            ..Options::default()
        };
        let y0 = egg.euler_to_vector(&start.to_array());
        let outcome = simulate(&VectorEquations::new(egg), &y0, &options).expect("valid options");
        assert_eq!(
            outcome.stop,
            StopReason::Completed,
            "spin {spin}: {}",
            outcome.stop
        );
        outcome
    };
    let fast = run(80.0);
    let slow = run(20.0);
    let last = |o: &tt_model::simulate::Outcome| o.samples.last().expect("samples").theta();
    println!(
        "egg from theta = 1.4: spin 80 rad/s ends at theta {:.3}, spin 20 rad/s at {:.3}",
        last(&fast),
        last(&slow)
    );
    assert!(
        last(&fast) < 0.5,
        "the fast egg did not rise: theta {}",
        last(&fast)
    );
    assert!(
        (last(&slow) - std::f64::consts::FRAC_PI_2).abs() < 0.05,
        "the slow egg rose: theta {}",
        last(&slow)
    );
    // -L . a along the rise
    let lambda: Vec<f64> = fast
        .samples
        .iter()
        .map(|s| egg.vector_jellett_integral(&s.y))
        .collect();
    let drift = lambda
        .iter()
        .map(|l| (l / lambda[0] - 1.0).abs())
        .fold(0.0, f64::max);
    let rise = 1.4 - last(&fast);
    println!(
        "-L . a drifts by at most {drift:.2e} of its initial value while theta rises by {rise:.2} rad"
    );
    assert!(drift < 0.05, "{drift}");
}

/// The energy of a rolling egg and of a frictionless one, declared conserved:
/// the macro proves it through the square root of the support height (the
/// description would not compile otherwise); checked here along the flow.
/// (The semi-axis is `ae`: in a quantity `a` is the contact vector, and a
/// parameter of that name would make it ambiguous.)
#[derive(ContactBody, Debug, Clone, Copy)]
#[body(
    shape = spheroid(ae, b),
    centre_of_mass = h * e3,
    inertia = axisymmetric(I1, I3),
    friction = rolling,
    conserved = (energy = 0.5 * m * dot(cross(omega, a), cross(omega, a)) + 0.5 * dot(omega, L) + m * g * dot(s, ez)),
)]
struct RollingEgg {
    m: f64,
    g: f64,
    ae: f64,
    b: f64,
    h: f64,
    I1: f64,
    I3: f64,
}

#[derive(ContactBody, Debug, Clone, Copy)]
#[body(
    shape = spheroid(ae, b),
    centre_of_mass = h * e3,
    inertia = axisymmetric(I1, I3),
    friction = none,
    conserved = (energy = 0.5 * m * dot(v_A - cross(omega, a), v_A - cross(omega, a)) + 0.5 * dot(omega, L) + m * g * dot(s, ez)),
)]
struct SmoothEgg {
    m: f64,
    g: f64,
    ae: f64,
    b: f64,
    h: f64,
    I1: f64,
    I3: f64,
}

#[test]
fn the_energy_of_a_rolling_and_of_a_frictionless_egg_is_conserved() {
    let mut r = rng(9004);
    let rolling = RollingEgg {
        m: 0.05,
        g: 9.81,
        ae: 0.02,
        b: 0.03,
        h: 0.004,
        I1: 1.3e-5,
        I3: 8e-6,
    };
    let smooth = SmoothEgg {
        m: 0.05,
        g: 9.81,
        ae: 0.02,
        b: 0.03,
        h: 0.004,
        I1: 1.3e-5,
        I3: 8e-6,
    };
    for _ in 0..200 {
        let s = random_state(&mut r);
        let rs = RollingState {
            theta: s.theta,
            theta_dot: s.theta_dot,
            phi_dot: s.phi_dot,
            omega3: s.omega3,
        };
        let scale =
            rolling.energy(&rs).abs() * (s.theta_dot.abs() + s.phi_dot.abs() + s.omega3.abs());
        assert!(
            rolling.energy_rate(&rs).abs() <= 1e-12 * scale,
            "{}",
            rolling.energy_rate(&rs)
        );
        let scale =
            smooth.energy(&s).abs() * (s.theta_dot.abs() + s.phi_dot.abs() + s.omega3.abs());
        assert!(
            smooth.energy_rate(&s).abs() <= 1e-12 * scale,
            "{}",
            smooth.energy_rate(&s)
        );
    }
}

/// An oblate spheroid, to be flattened to a disk.
#[derive(ContactBody, Debug, Clone, Copy)]
#[body(shape = spheroid(a, b), inertia = axisymmetric(I1, I3), friction = viscous(mu))]
struct Oblate {
    m: f64,
    g: f64,
    a: f64,
    b: f64,
    I1: f64,
    I3: f64,
    mu: f64,
}

/// The rates of spheroid(a, b) tend to the disk's as b -> 0 with an error of
/// second order (the exact limit is proven in tt-symbolic's tests).
#[test]
fn the_oblate_spheroid_tends_to_the_disk_with_second_order_error() {
    use tt_model::EulerDiskGliding;
    let mut r = rng(9005);
    let mut ratios = Vec::new();
    for _ in 0..200 {
        let (m, a) = (r.random_range(0.05..0.5), r.random_range(0.02..0.08));
        let (i1, i3) = (m * a * a / 4.0, m * a * a / 2.0);
        let disk = EulerDiskGliding {
            m,
            g: 9.81,
            R: a,
            I1: i1,
            I3: i3,
            mu: 0.3,
        };
        let y = random_state(&mut r).to_array();
        let (mut exact, mut near, mut nearer) = ([0.0; 6], [0.0; 6], [0.0; 6]);
        disk.rhs(&y, &mut exact);
        let b = 1e-3 * a;
        Oblate {
            m,
            g: 9.81,
            a,
            b,
            I1: i1,
            I3: i3,
            mu: 0.3,
        }
        .rhs(&y, &mut near);
        Oblate {
            m,
            g: 9.81,
            a,
            b: b / 2.0,
            I1: i1,
            I3: i3,
            mu: 0.3,
        }
        .rhs(&y, &mut nearer);
        let error = |f: &[f64; 6]| (0..6).map(|i| (f[i] - exact[i]).abs()).fold(0.0, f64::max);
        ratios.push(error(&near) / error(&nearer));
    }
    let (lo, hi) = ratios.iter().fold((f64::INFINITY, 0.0f64), |(lo, hi), x| {
        (lo.min(*x), hi.max(*x))
    });
    println!("spheroid(a, b) -> disk(a): error ratio at b and b/2 within [{lo:.3}, {hi:.3}]");
    assert!(lo > 3.9 && hi < 4.1, "[{lo}, {hi}]");
}

/// A sphere whose support height is written as a quotient by an expression
/// of theta, R (2 + cos) / (2 + cos): an auxiliary 1/(2 + cos(theta)) and its
/// derivative -(1/q)^2 q' in every stage, and still the centred sphere.
#[derive(ContactBody, Debug, Clone, Copy)]
#[body(
    shape = support(R * (2.0 + cos(theta)) / (2.0 + cos(theta))),
    inertia = axisymmetric(I1, I3),
    friction = viscous(mu),
)]
struct QuotientSphere {
    m: f64,
    g: f64,
    R: f64,
    I1: f64,
    I3: f64,
    mu: f64,
}

#[derive(ContactBody, Debug, Clone, Copy)]
#[body(shape = sphere(R), inertia = axisymmetric(I1, I3), friction = viscous(mu))]
struct Sphere {
    m: f64,
    g: f64,
    R: f64,
    I1: f64,
    I3: f64,
    mu: f64,
}

#[test]
fn a_quotient_by_an_expression_of_theta_is_exact() {
    let mut r = rng(9006);
    for _ in 0..200 {
        let t = random_tippe_top(&mut r);
        let q = QuotientSphere {
            m: t.m,
            g: t.g,
            R: t.R,
            I1: t.I1,
            I3: t.I3,
            mu: t.mu,
        };
        let s = Sphere {
            m: t.m,
            g: t.g,
            R: t.R,
            I1: t.I1,
            I3: t.I3,
            mu: t.mu,
        };
        let y = random_state(&mut r).to_array();
        let (mut a, mut b) = ([0.0; 6], [0.0; 6]);
        q.rhs(&y, &mut a);
        s.rhs(&y, &mut b);
        for i in 0..6 {
            assert!(close(a[i], b[i], 1e-12), "rate {i}: {} vs {}", a[i], b[i]);
        }
        let (va, vb) = (q.euler_to_vector(&y), s.euler_to_vector(&y));
        let (mut a, mut b) = ([0.0; 8], [0.0; 8]);
        q.vector_rhs(&va, &mut a);
        s.vector_rhs(&vb, &mut b);
        for i in 0..8 {
            assert!(
                close(a[i], b[i], 1e-12),
                "vector rate {i}: {} vs {}",
                a[i],
                b[i]
            );
        }
    }
}

/// Rolling bodies have a vector form too: Euler's disk and the rolling tippe
/// top follow the same trajectory in both forms, conserving the energy.
#[test]
fn rolling_bodies_follow_the_same_flow_in_both_forms() {
    use tt_model::simulate::{EulerEquations, Outcome};
    let (m, R) = (0.1, 0.04);
    let disk = EulerDisk {
        m,
        g: 9.81,
        R,
        I1: m * R * R / 4.0,
        I3: m * R * R / 2.0,
    };
    let top = tt_model::RollingTippeTop {
        m: 0.02,
        g: 9.81,
        R: 0.02,
        alpha: 0.3,
        I1: 1.5e-6,
        I3: 1.6e-6,
    };
    let options = Options {
        t_end: 2.0,
        dt: 0.01,
        rtol: 1e-12,
        atol: 1e-14,
        ..Options::default()
    };
    let compare = |name: &str, euler: Outcome, vector: Outcome| {
        assert_eq!(euler.stop, StopReason::Completed, "{name}: {}", euler.stop);
        assert_eq!(
            vector.stop,
            StopReason::Completed,
            "{name}: {}",
            vector.stop
        );
        let (a, b) = (
            euler.samples.last().unwrap(),
            vector.samples.last().unwrap(),
        );
        let (ea, eb) = (a.euler_state.to_array(), b.euler_state.to_array());
        for i in 0..4 {
            assert!(
                close(ea[i], eb[i], 1e-7),
                "{name}: coordinate {i}: {} vs {}",
                ea[i],
                eb[i]
            );
        }
        // rolling: the gliding velocity the vector form's r' implies stays 0
        assert!(
            b.euler_state.nu_x.abs() < 1e-9 && b.euler_state.nu_y.abs() < 1e-9,
            "{name}: {:?}",
            b.euler_state
        );
        let e0 = vector.samples[0].energy;
        let drift = vector
            .samples
            .iter()
            .map(|s| (s.energy - e0).abs())
            .fold(0.0, f64::max);
        assert!(drift <= 1e-9 * e0.abs(), "{name}: energy drift {drift}");
    };
    fn both<B: tt_model::VectorForm + Copy>(
        body: B,
        y: [f64; 4],
        options: &Options,
    ) -> (Outcome, Outcome) {
        let euler = simulate(&EulerEquations::new(body), &y, options).expect("valid");
        let vector = simulate(
            &VectorEquations::new(body),
            &body.euler_to_vector(&y),
            options,
        )
        .expect("valid");
        (euler, vector)
    }
    let state = |theta, theta_dot, phi_dot, omega3| {
        RollingState {
            theta,
            theta_dot,
            phi_dot,
            omega3,
        }
        .to_array()
    };
    let (euler, vector) = both(disk, state(1.0, 0.3, 2.0, 20.0), &options);
    compare("disk", euler, vector);
    let (euler, vector) = both(top, state(0.5, 0.0, 5.0, 100.0), &options);
    compare("rolling tippe top", euler, vector);
}

/// Moffatt's steady state in the vector form: the disk precesses with theta
/// fixed, its rolling kept.
#[test]
fn the_rolling_disk_precesses_steadily_in_the_vector_form() {
    let (m, R) = (0.2, 0.05);
    let disk = EulerDisk {
        m,
        g: 9.81,
        R,
        I1: m * R * R / 4.0,
        I3: m * R * R / 2.0,
    };
    let theta: f64 = 0.3;
    let omega = (m * disk.g * R / (disk.I1 * theta.sin())).sqrt();
    let y = RollingState {
        theta,
        theta_dot: 0.0,
        phi_dot: omega,
        omega3: 0.0,
    }
    .to_array();
    let options = Options {
        t_end: 1.0,
        dt: 0.01,
        rtol: 1e-12,
        atol: 1e-14,
        ..Options::default()
    };
    let outcome = simulate(
        &VectorEquations::new(disk),
        &disk.euler_to_vector(&y),
        &options,
    )
    .expect("valid");
    assert_eq!(outcome.stop, StopReason::Completed, "{}", outcome.stop);
    for s in &outcome.samples {
        assert!((s.theta() - theta).abs() < 1e-8, "{}", s.theta());
        assert!(
            close(s.euler_state.phi_dot, omega, 1e-8),
            "{:?}",
            s.euler_state
        );
    }
}
