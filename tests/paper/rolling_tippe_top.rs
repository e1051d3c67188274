//! The rolling tippe top (v_A = 0): (EOM_rTT_Euler_1)-(EOM_rTT_Euler_3) and the
//! Routh function, transcribed from the paper.

use crate::EulerState;

/// The parameters of the rolling tippe top (no friction coefficient: it rolls).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Params {
    /// Mass (kg).
    pub m: f64,
    /// Gravitational acceleration (m/s^2).
    pub g: f64,
    /// Radius (m).
    pub R: f64,
    /// Eccentricity of the centre of mass.
    pub alpha: f64,
    /// Moment of inertia about e1, e2 (kg m^2).
    pub I1: f64,
    /// Moment of inertia about e3 (kg m^2).
    pub I3: f64,
}

/// (EOM_rTT_Euler_1)-(EOM_rTT_Euler_3): `(theta_ddot, phi_ddot, omega3_dot)`;
/// the state's nu_x, nu_y are ignored (they vanish when rolling).
pub fn rates(p: &Params, st: &EulerState) -> (f64, f64, f64) {
    let Params {
        m,
        g,
        R,
        alpha,
        I1,
        I3,
    } = *p;
    let (theta_dot, phi_dot, omega3) = (st.theta_dot, st.phi_dot, st.omega3);
    let (s, c) = st.theta.sin_cos();
    let mr2 = m * R * R;
    // (EOM_rTT_Euler_1)
    let theta_ddot = s / (I1 + mr2 * ((alpha - c).powi(2) + s * s))
        * (phi_dot.powi(2) * (I1 * c - mr2 * (alpha - c) * (1.0 - alpha * c))
            - phi_dot * omega3 * (mr2 * (1.0 - alpha * c) + I3)
            - theta_dot.powi(2) * mr2 * alpha
            - m * g * R * alpha);
    let den = I1 * I3 + mr2 * I1 * s * s + mr2 * I3 * (alpha - c).powi(2);
    // (EOM_rTT_Euler_2)
    let phi_ddot = omega3 * theta_dot * (I3 * I3 + mr2 * I3 * (1.0 - alpha * c)) / (s * den)
        - 2.0 * theta_dot * phi_dot * c / s;
    // (EOM_rTT_Euler_3)
    let omega3_dot = -omega3 * theta_dot * s * (mr2 * I1 * c + mr2 * I3 * (alpha - c)) / den;
    (theta_ddot, phi_ddot, omega3_dot)
}

/// The Routh function D = I3 omega3 sqrt(d(cos theta)), with
/// d(z) = gamma + sigma (alpha - z)^2 + sigma gamma (1 - z^2).
pub fn routh(p: &Params, st: &EulerState) -> f64 {
    let sigma = p.m * p.R * p.R / p.I3;
    let gamma = p.I1 / p.I3;
    let z = st.theta.cos();
    let d = gamma + sigma * (p.alpha - z).powi(2) + sigma * gamma * (1.0 - z * z);
    p.I3 * st.omega3 * d.sqrt()
}
