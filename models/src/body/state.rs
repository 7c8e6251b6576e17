//! The state vector of [`super::Body`]: its layout, its names, and the
//! conversion between the named [`State`] and the flat [`StateVector`] the
//! integrator works on.

use nalgebra::{Quaternion, SVector, Vector3};

/// Number of state variables.
pub const N: usize = 19;

/// The flat state (and derivative) vector the integrator sees.
pub type StateVector = SVector<f64, N>;

/// Name and unit of each component of [`StateVector`], for error messages.
pub const NAMES: [&str; N] = [
    "mass-centre position x [m]",
    "mass-centre position y [m]",
    "mass-centre position z [m]",
    "attitude quaternion w",
    "attitude quaternion x",
    "attitude quaternion y",
    "attitude quaternion z",
    "mass-centre velocity x [m/s]",
    "mass-centre velocity y [m/s]",
    "mass-centre velocity z [m/s]",
    "body angular velocity x [rad/s]",
    "body angular velocity y [rad/s]",
    "body angular velocity z [rad/s]",
    "left wheel spin rate omega_L [rad/s]",
    "right wheel spin rate omega_R [rad/s]",
    "front castor swivel angle [rad]",
    "rear castor swivel angle [rad]",
    "front castor swivel rate [rad/s]",
    "rear castor swivel rate [rad/s]",
];

/// The state with names (or, used as a derivative, the rates of each).
///
/// Positions and velocities are in the world frame (the ground plane's),
/// the angular velocity in the chassis frame; spin and swivel rates are
/// relative to the chassis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct State {
    /// Chassis mass-centre position `r_G` \[m\], world.
    pub r: Vector3<f64>,
    /// Attitude: chassis-to-world rotation as a quaternion (unit up to the
    /// integrator's drift; renormalised after every communication step).
    pub q: Quaternion<f64>,
    /// Mass-centre velocity `v_G` \[m/s\], world.
    pub v: Vector3<f64>,
    /// Angular velocity `ω` \[rad/s\] in the chassis frame.
    pub w: Vector3<f64>,
    /// Wheel spin rates `[θ1', θ2']` = `[omega_L, omega_R]` \[rad/s\] relative
    /// to the chassis, positive rolling forward.
    pub spin: [f64; 2],
    /// Castor swivel angles `[β_front, β_rear]` \[rad\] from the chassis x axis
    /// (0: the wheel trails behind its swivel axis for forward travel).
    pub swivel: [f64; 2],
    /// Swivel rates `[β_front', β_rear']` \[rad/s\].
    pub swivel_rate: [f64; 2],
}

impl State {
    /// Reads the named state from the flat vector.
    #[inline]
    pub fn from_vector(y: &StateVector) -> Self {
        Self {
            r: Vector3::new(y[0], y[1], y[2]),
            q: Quaternion::new(y[3], y[4], y[5], y[6]),
            v: Vector3::new(y[7], y[8], y[9]),
            w: Vector3::new(y[10], y[11], y[12]),
            spin: [y[13], y[14]],
            swivel: [y[15], y[16]],
            swivel_rate: [y[17], y[18]],
        }
    }

    /// Writes the flat vector.
    #[inline]
    pub fn to_vector(&self) -> StateVector {
        let q = &self.q;
        StateVector::from([
            self.r.x,
            self.r.y,
            self.r.z,
            q.w,
            q.i,
            q.j,
            q.k,
            self.v.x,
            self.v.y,
            self.v.z,
            self.w.x,
            self.w.y,
            self.w.z,
            self.spin[0],
            self.spin[1],
            self.swivel[0],
            self.swivel[1],
            self.swivel_rate[0],
            self.swivel_rate[1],
        ])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_keeps_every_component_in_its_place() {
        let y = StateVector::from_fn(|i, _| i as f64 + 0.5);
        let s = State::from_vector(&y);
        assert_eq!(s.to_vector(), y);
        // The quaternion's scalar part is component 3, not nalgebra's last
        // coordinate.
        assert_eq!(s.q.w, 3.5);
        assert_eq!((s.q.i, s.q.j, s.q.k), (4.5, 5.5, 6.5));
        assert_eq!(s.spin, [13.5, 14.5]);
        assert_eq!(s.swivel_rate, [17.5, 18.5]);
        assert!(NAMES[13].contains("omega_L") && NAMES[14].contains("omega_R"));
    }
}
