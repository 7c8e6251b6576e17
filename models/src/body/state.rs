//! The state of [`super::Body`]: the named [`State`], its layout as the
//! flat vector the integrator works on, and the names of its components.
//!
//! The vector's length depends on the castor layout: 15 numbers for the
//! chassis and the driving wheels, then the swivel angles and the swivel
//! rates of the castors, 19 for the merged pair and 23 for four castors
//! ([`len`]). The integrator works on an `SVector` of exactly that length,
//! so the merged layout integrates the same 19 numbers whatever the other
//! layout needs; the named state carries room for the most castors.

use nalgebra::{Quaternion, SVector, Vector3};
use serde::{Deserialize, Serialize};

use super::castor::{CastorLayout, MAX_CASTORS};

/// State variables before the castors': `r_G`, `q`, `v_G`, `ω`, two spins.
const CHASSIS_AND_WHEELS: usize = 15;

/// Length of the state vector with `castors` castors.
pub const fn len(castors: usize) -> usize {
    CHASSIS_AND_WHEELS + 2 * castors
}

/// The longest state vector (four castors).
pub const MAX_LEN: usize = len(MAX_CASTORS);

/// Name and unit of each component before the castors', for messages.
const NAMES: [&str; CHASSIS_AND_WHEELS] = [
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
];

/// Name and unit of component `i` of the state vector of `layout`.
pub fn name(layout: CastorLayout, i: usize) -> String {
    let n = layout.count();
    match i.checked_sub(CHASSIS_AND_WHEELS) {
        None => NAMES[i].to_string(),
        Some(j) if j < n => format!("{} swivel angle [rad]", layout.name(j)),
        Some(j) => format!("{} swivel rate [rad/s]", layout.name(j - n)),
    }
}

/// The state with names (or, used as a derivative, the rates of each).
///
/// Positions and velocities are in the world frame (the ground plane's),
/// the angular velocity in the chassis frame; spin and swivel rates are
/// relative to the chassis. The castors' entries are indexed as in the
/// `castor` module (merged: front, rear; four: FL, FR, RL, RR); those beyond
/// the layout's count are zero.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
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
    /// Castor swivel angles `β` \[rad\] from the chassis x axis (0: the wheel
    /// trails behind its swivel axis for forward travel).
    pub swivel: [f64; MAX_CASTORS],
    /// Swivel rates `β'` \[rad/s\].
    pub swivel_rate: [f64; MAX_CASTORS],
}

impl State {
    /// Number of castors in a state vector of length `S` (checked at
    /// compile time).
    #[inline]
    pub const fn castors<const S: usize>() -> usize {
        const {
            assert!(S >= CHASSIS_AND_WHEELS, "shorter than the chassis and wheels");
            let castors = (S - CHASSIS_AND_WHEELS) / 2;
            assert!(len(castors) == S && castors <= MAX_CASTORS, "no castor layout");
        }
        (S - CHASSIS_AND_WHEELS) / 2
    }

    /// Reads the named state from the flat vector `y` of `castors` castors
    /// (`y.len() == len(castors)`).
    #[inline]
    pub fn from_slice(y: &[f64], castors: usize) -> Self {
        let c = CHASSIS_AND_WHEELS;
        let mut swivel = [0.0; MAX_CASTORS];
        let mut swivel_rate = [0.0; MAX_CASTORS];
        swivel[..castors].copy_from_slice(&y[c..c + castors]);
        swivel_rate[..castors].copy_from_slice(&y[c + castors..c + 2 * castors]);
        Self {
            r: Vector3::new(y[0], y[1], y[2]),
            q: Quaternion::new(y[3], y[4], y[5], y[6]),
            v: Vector3::new(y[7], y[8], y[9]),
            w: Vector3::new(y[10], y[11], y[12]),
            spin: [y[13], y[14]],
            swivel,
            swivel_rate,
        }
    }

    /// Writes the flat vector of `castors` castors into `y`
    /// (`y.len() == len(castors)`).
    #[inline]
    pub fn write(&self, y: &mut [f64], castors: usize) {
        let (q, c) = (&self.q, CHASSIS_AND_WHEELS);
        y[..c].copy_from_slice(&[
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
        ]);
        y[c..c + castors].copy_from_slice(&self.swivel[..castors]);
        y[c + castors..c + 2 * castors].copy_from_slice(&self.swivel_rate[..castors]);
    }

    /// Reads the named state from the integrator's vector.
    #[inline]
    pub fn from_vector<const S: usize>(y: &SVector<f64, S>) -> Self {
        Self::from_slice(y.as_slice(), Self::castors::<S>())
    }

    /// Writes the integrator's vector.
    #[inline]
    pub fn to_vector<const S: usize>(&self) -> SVector<f64, S> {
        let mut y = SVector::<f64, S>::zeros();
        self.write(y.as_mut_slice(), Self::castors::<S>());
        y
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_keeps_every_component_in_its_place() {
        const S: usize = 19;
        let y = SVector::<f64, S>::from_fn(|i, _| i as f64 + 0.5);
        let s = State::from_vector(&y);
        assert_eq!(s.to_vector::<S>(), y);
        // The quaternion's scalar part is component 3, not nalgebra's last
        // coordinate.
        assert_eq!(s.q.w, 3.5);
        assert_eq!((s.q.i, s.q.j, s.q.k), (4.5, 5.5, 6.5));
        assert_eq!(s.spin, [13.5, 14.5]);
        assert_eq!(s.swivel, [15.5, 16.5, 0.0, 0.0]);
        assert_eq!(s.swivel_rate, [17.5, 18.5, 0.0, 0.0]);
        let merged = CastorLayout::Merged;
        assert!(name(merged, 13).contains("omega_L") && name(merged, 14).contains("omega_R"));
        assert_eq!(name(merged, 16), "rear castor swivel angle [rad]");
        assert_eq!(name(merged, 17), "front castor swivel rate [rad/s]");
    }

    #[test]
    fn four_castors_put_their_angles_then_their_rates_after_the_wheels() {
        assert_eq!((len(2), len(4), MAX_LEN), (19, 23, 23));
        const S: usize = 23;
        let y = SVector::<f64, S>::from_fn(|i, _| i as f64);
        let s = State::from_vector(&y);
        assert_eq!(s.swivel, [15.0, 16.0, 17.0, 18.0]);
        assert_eq!(s.swivel_rate, [19.0, 20.0, 21.0, 22.0]);
        assert_eq!(s.to_vector::<S>(), y);
        let four = CastorLayout::Four;
        assert_eq!(name(four, 18), "rear-right castor swivel angle [rad]");
        assert_eq!(name(four, 19), "front-left castor swivel rate [rad/s]");
        assert_eq!(name(four, 22), "rear-right castor swivel rate [rad/s]");
    }
}
