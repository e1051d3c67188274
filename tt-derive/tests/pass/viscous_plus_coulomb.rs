// a sum of friction laws, viscous(mu) + coulomb(mu_c, smooth = eps): it compiles and its rates and energy are finite
#![allow(non_snake_case)]
use tt_model::{ContactBody, EulerState};

#[derive(ContactBody)]
#[body(
    contact = R * (alpha * e3 - ez),
    inertia = axisymmetric(I1, I3),
    friction = viscous(mu) + coulomb(mu_c, smooth = eps),
)]
pub struct MixedTop {
    pub m: f64,
    pub g: f64,
    pub R: f64,
    pub alpha: f64,
    pub I1: f64,
    pub I3: f64,
    pub mu: f64,
    pub mu_c: f64,
    pub eps: f64,
}

#[test]
fn rates_and_energy_are_finite_at_rest_too() {
    let top = MixedTop {
        m: 0.02,
        g: 9.81,
        R: 0.02,
        alpha: 0.3,
        I1: 3e-6,
        I3: 3.2e-6,
        mu: 0.3,
        mu_c: 0.2,
        eps: 1e-3,
    };
    // at v_A = 0 the regularised Coulomb term must stay finite
    for (nu_x, nu_y) in [(0.0, 0.0), (0.01, -0.02)] {
        let state = EulerState {
            theta: 0.1,
            theta_dot: 0.5,
            phi_dot: 1.0,
            omega3: 155.0,
            nu_x,
            nu_y,
        };
        let r = top.rates(&state);
        for x in [
            r.theta_ddot,
            r.phi_ddot,
            r.omega3_dot,
            r.nu_x_dot,
            r.nu_y_dot,
            r.g_n,
        ] {
            assert!(x.is_finite());
        }
        assert!(top.energy(&state).is_finite());
    }
    assert_eq!(MixedTop::PARAMETERS.len(), 9);
}
