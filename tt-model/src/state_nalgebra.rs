//! The vector state's vectors as `nalgebra` types (feature `nalgebra`):
//! conversions only, for users who compute with them; the integration
//! itself never uses them.

use nalgebra::{Unit, UnitVector3, Vector2, Vector3};

use crate::VectorState;

impl VectorState {
    /// The state of the angular momentum `L` about the centre of mass
    /// (kg m^2/s), the symmetry axis `e3` and the horizontal velocity
    /// `(r' . X, r' . Y)` of the centre of mass (m/s), in the inertial frame.
    ///
    /// ```
    /// use nalgebra::{Vector2, Vector3, UnitVector3};
    /// use tt_model::VectorState;
    /// let e3 = UnitVector3::new_normalize(Vector3::new(0.1, 0.0, 1.0));
    /// let s = VectorState::from_vectors(Vector3::new(0.0, 0.0, 5e-4), e3, Vector2::new(0.01, 0.0));
    /// assert_eq!(s.L_z, 5e-4);
    /// assert_eq!(s.unit_axis(), Some(e3));
    /// assert_eq!(s.horizontal_velocity(), Vector2::new(0.01, 0.0));
    /// ```
    pub fn from_vectors(
        angular_momentum: Vector3<f64>,
        axis: UnitVector3<f64>,
        horizontal_velocity: Vector2<f64>,
    ) -> VectorState {
        VectorState {
            L_x: angular_momentum.x,
            L_y: angular_momentum.y,
            L_z: angular_momentum.z,
            e3_x: axis.x,
            e3_y: axis.y,
            e3_z: axis.z,
            r_dot_x: horizontal_velocity.x,
            r_dot_y: horizontal_velocity.y,
        }
    }

    /// The angular momentum `L` about the centre of mass.
    pub fn angular_momentum(&self) -> Vector3<f64> {
        Vector3::new(self.L_x, self.L_y, self.L_z)
    }

    /// The symmetry axis `e3` as integrated: its norm stays 1 only up to the
    /// integration error ([`VectorState::axis_norm`]).
    pub fn axis(&self) -> Vector3<f64> {
        Vector3::new(self.e3_x, self.e3_y, self.e3_z)
    }

    /// The symmetry axis normalized; `None` where `e3` is zero or not finite.
    pub fn unit_axis(&self) -> Option<UnitVector3<f64>> {
        Unit::try_new(self.axis(), 0.0).filter(|axis| axis.iter().all(|v| v.is_finite()))
    }

    /// The horizontal velocity of the centre of mass, `(r' . X, r' . Y)`
    /// (its vertical velocity follows from the contact and is not part of
    /// the state).
    pub fn horizontal_velocity(&self) -> Vector2<f64> {
        Vector2::new(self.r_dot_x, self.r_dot_y)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn vectors_round_trip_coordinate_by_coordinate() {
        let s = VectorState::from_slice(&[1.0, 2.0, 3.0, 0.0, 0.6, 0.8, 7.0, 8.0]);
        assert_eq!(s.angular_momentum(), Vector3::new(1.0, 2.0, 3.0));
        assert_eq!(s.axis(), Vector3::new(0.0, 0.6, 0.8));
        assert_eq!(s.horizontal_velocity(), Vector2::new(7.0, 8.0));
        let axis = s.unit_axis().expect("a unit axis");
        let back = VectorState::from_vectors(s.angular_momentum(), axis, s.horizontal_velocity());
        assert_eq!(back.to_array(), s.to_array());
    }

    #[test]
    fn no_unit_axis_for_a_zero_or_non_finite_e3() {
        assert_eq!(VectorState::default().unit_axis(), None);
        let s = VectorState {
            e3_z: f64::NAN,
            ..VectorState::default()
        };
        assert_eq!(s.unit_axis(), None);
        let s = VectorState {
            e3_z: f64::INFINITY,
            ..VectorState::default()
        };
        assert_eq!(s.unit_axis(), None);
    }
}
