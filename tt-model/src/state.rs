//! The state and rate types of the generated equations, named as in the paper.

/// The state of a body moving in space, in Euler angles (SI units, radians):
/// the nutation angle and the five velocity coordinates.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct EulerState {
    /// The angle between the vertical and the symmetry axis e3.
    pub theta: f64,
    /// Its rate.
    pub theta_dot: f64,
    /// The precession rate of the frame K about the vertical.
    pub phi_dot: f64,
    /// The angular velocity about e3, `psi_dot + phi_dot cos(theta)`.
    pub omega3: f64,
    /// The gliding velocity of the contact point along x.
    pub nu_x: f64,
    /// The gliding velocity of the contact point along y.
    pub nu_y: f64,
}

impl EulerState {
    /// The number of coordinates.
    pub const DIM: usize = 6;

    /// Reads `[theta, theta_dot, phi_dot, omega3, nu_x, nu_y]` (the slice must have 6 entries).
    ///
    /// ```
    /// let s = tt_model::EulerState::from_slice(&[0.1, 0.0, 0.0, 155.0, 0.0, 0.0]);
    /// assert_eq!(s.omega3, 155.0);
    /// assert_eq!(s.to_array()[3], 155.0);
    /// ```
    ///
    /// # Panics
    /// If `y` does not have 6 entries (a caller's mistake, not a user's input).
    #[inline]
    pub fn from_slice(y: &[f64]) -> EulerState {
        let Ok(y): Result<&[f64; 6], _> = y.try_into() else {
            panic!("an EulerState has 6 coordinates, the slice has {}", y.len())
        };
        EulerState {
            theta: y[0],
            theta_dot: y[1],
            phi_dot: y[2],
            omega3: y[3],
            nu_x: y[4],
            nu_y: y[5],
        }
    }

    /// The state of `[theta, theta_dot, phi_dot, omega3, nu_x, nu_y]`.
    #[inline]
    pub fn from_array(y: [f64; 6]) -> EulerState {
        let [theta, theta_dot, phi_dot, omega3, nu_x, nu_y] = y;
        EulerState {
            theta,
            theta_dot,
            phi_dot,
            omega3,
            nu_x,
            nu_y,
        }
    }

    /// The coordinates as an array, in the order of [`EulerState::from_slice`].
    pub fn to_array(&self) -> [f64; 6] {
        [
            self.theta,
            self.theta_dot,
            self.phi_dot,
            self.omega3,
            self.nu_x,
            self.nu_y,
        ]
    }
}

/// The highest derivatives of an [`EulerState`] and the normal force.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct EulerRates {
    /// d(theta_dot)/dt.
    pub theta_ddot: f64,
    /// d(phi_dot)/dt.
    pub phi_ddot: f64,
    /// d(omega3)/dt.
    pub omega3_dot: f64,
    /// d(nu_x)/dt.
    pub nu_x_dot: f64,
    /// d(nu_y)/dt.
    pub nu_y_dot: f64,
    /// The normal force at the contact point.
    pub g_n: f64,
}

/// The state of a body in the planar reduction phi_dot = omega3 = nu_y = 0.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct PlanarState {
    /// The angle between the vertical and the axis e3.
    pub theta: f64,
    /// Its rate.
    pub theta_dot: f64,
    /// The gliding velocity of the contact point along x.
    pub nu_x: f64,
}

impl PlanarState {
    /// The number of coordinates.
    pub const DIM: usize = 3;

    /// Reads `[theta, theta_dot, nu_x]` (the slice must have 3 entries).
    ///
    /// # Panics
    /// If `y` does not have 3 entries (a caller's mistake, not a user's input).
    #[inline]
    pub fn from_slice(y: &[f64]) -> PlanarState {
        let Ok(y): Result<&[f64; 3], _> = y.try_into() else {
            panic!("a PlanarState has 3 coordinates, the slice has {}", y.len())
        };
        PlanarState {
            theta: y[0],
            theta_dot: y[1],
            nu_x: y[2],
        }
    }

    /// The coordinates as an array.
    pub fn to_array(&self) -> [f64; 3] {
        [self.theta, self.theta_dot, self.nu_x]
    }
}

/// The highest derivatives of a [`PlanarState`] and the normal force.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct PlanarRates {
    /// d(theta_dot)/dt.
    pub theta_ddot: f64,
    /// d(nu_x)/dt.
    pub nu_x_dot: f64,
    /// The normal force at the contact point.
    pub g_n: f64,
}

/// The state of the vector form, in the inertial frame (X, Y horizontal, Z
/// vertical): the angular momentum about the centre of mass, the symmetry
/// axis and the horizontal velocity of the centre of mass. No coordinate
/// singularity: theta = 0 and theta = pi are ordinary states.
#[allow(non_snake_case)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct VectorState {
    /// L . X
    pub L_x: f64,
    /// L . Y
    pub L_y: f64,
    /// L . Z
    pub L_z: f64,
    /// e3 . X
    pub e3_x: f64,
    /// e3 . Y
    pub e3_y: f64,
    /// e3 . Z = cos(theta)
    pub e3_z: f64,
    /// r' . X, the horizontal velocity of the centre of mass
    pub r_dot_x: f64,
    /// r' . Y
    pub r_dot_y: f64,
}

impl VectorState {
    /// The number of coordinates.
    pub const DIM: usize = 8;

    /// Reads `[L_x, L_y, L_z, e3_x, e3_y, e3_z, r_dot_x, r_dot_y]`.
    ///
    /// # Panics
    /// If `y` does not have 8 entries (a caller's mistake, not a user's input).
    ///
    /// ```
    /// let s = tt_model::VectorState::from_slice(&[0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0, 0.0]);
    /// assert_eq!(s.e3_z, 1.0);
    /// assert_eq!(tt_model::VectorState::from_slice(&s.to_array()), s);
    /// ```
    #[inline]
    pub fn from_slice(y: &[f64]) -> VectorState {
        let Ok(y): Result<&[f64; 8], _> = y.try_into() else {
            panic!("a VectorState has 8 coordinates, the slice has {}", y.len())
        };
        VectorState {
            L_x: y[0],
            L_y: y[1],
            L_z: y[2],
            e3_x: y[3],
            e3_y: y[4],
            e3_z: y[5],
            r_dot_x: y[6],
            r_dot_y: y[7],
        }
    }

    /// The coordinates as an array.
    pub fn to_array(&self) -> [f64; 8] {
        [
            self.L_x,
            self.L_y,
            self.L_z,
            self.e3_x,
            self.e3_y,
            self.e3_z,
            self.r_dot_x,
            self.r_dot_y,
        ]
    }

    /// |e3|, which the exact flow keeps at 1.
    pub fn axis_norm(&self) -> f64 {
        (self.e3_x * self.e3_x + self.e3_y * self.e3_y + self.e3_z * self.e3_z).sqrt()
    }
}

/// The time derivatives of a [`VectorState`] and the normal force.
#[allow(non_snake_case)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct VectorRates {
    /// dL_x/dt
    pub L_x_dot: f64,
    /// dL_y/dt
    pub L_y_dot: f64,
    /// dL_z/dt
    pub L_z_dot: f64,
    /// de3_x/dt
    pub e3_x_dot: f64,
    /// de3_y/dt
    pub e3_y_dot: f64,
    /// de3_z/dt
    pub e3_z_dot: f64,
    /// d(r_dot_x)/dt
    pub r_ddot_x: f64,
    /// d(r_dot_y)/dt
    pub r_ddot_y: f64,
    /// The normal force.
    pub g_n: f64,
}

impl VectorRates {
    /// The derivatives as an array, in the order of [`VectorState::to_array`].
    pub fn to_array(&self) -> [f64; 8] {
        [
            self.L_x_dot,
            self.L_y_dot,
            self.L_z_dot,
            self.e3_x_dot,
            self.e3_y_dot,
            self.e3_z_dot,
            self.r_ddot_x,
            self.r_ddot_y,
        ]
    }
}

/// The state of a body rolling without gliding (v_A = 0), in Euler angles.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct RollingState {
    /// The angle between the vertical and the symmetry axis e3.
    pub theta: f64,
    /// Its rate.
    pub theta_dot: f64,
    /// The precession rate.
    pub phi_dot: f64,
    /// The angular velocity about e3.
    pub omega3: f64,
}

impl RollingState {
    /// The number of coordinates.
    pub const DIM: usize = 4;

    /// Reads `[theta, theta_dot, phi_dot, omega3]`.
    ///
    /// # Panics
    /// If `y` does not have 4 entries (a caller's mistake, not a user's input).
    #[inline]
    pub fn from_slice(y: &[f64]) -> RollingState {
        let Ok(y): Result<&[f64; 4], _> = y.try_into() else {
            panic!(
                "a RollingState has 4 coordinates, the slice has {}",
                y.len()
            )
        };
        RollingState {
            theta: y[0],
            theta_dot: y[1],
            phi_dot: y[2],
            omega3: y[3],
        }
    }

    /// The coordinates as an array.
    pub fn to_array(&self) -> [f64; 4] {
        [self.theta, self.theta_dot, self.phi_dot, self.omega3]
    }
}

/// The highest derivatives of a [`RollingState`], the normal force and the
/// horizontal contact force that keeps the contact point at rest.
#[allow(non_snake_case)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct RollingRates {
    /// d(theta_dot)/dt.
    pub theta_ddot: f64,
    /// d(phi_dot)/dt.
    pub phi_ddot: f64,
    /// d(omega3)/dt.
    pub omega3_dot: f64,
    /// The normal force.
    pub g_n: f64,
    /// The contact force along x.
    pub F_x: f64,
    /// The contact force along y.
    pub F_y: f64,
}
