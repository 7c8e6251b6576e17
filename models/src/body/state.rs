//! The state of [`super::Body`]: the named [`State`], its layout as the
//! flat vector the integrator works on, and the names of its components.
//!
//! The vector's length depends on the castor layout and on the upper
//! volume's springs: 15 numbers for the chassis and the driving wheels,
//! then the swivel angles and the swivel rates of the castors, 19 for the
//! merged pair and 23 for four castors, then, with the springs, the upper
//! volume's deflection and its rate (6 more: 25 and 29; [`len`]). The
//! integrator works on an `SVector` of exactly that length, so the rigid
//! merged layout integrates the same 19 numbers whatever the others need;
//! the named state carries room for the most castors and the springs.
//! Castor layouts have 2 or 4 castors, so the four lengths differ and each
//! names its layout ([`State::layout`]).

use nalgebra::{Quaternion, SVector, Vector3};
use serde::{Deserialize, Serialize};

use super::castor::{CastorLayout, MAX_CASTORS};

/// State variables before the castors': `r_G`, `q`, `v_G`, `ω`, two spins.
const CHASSIS_AND_WHEELS: usize = 15;

/// State variables of the upper volume's springs: deflection and its rate.
const SPRINGS: usize = 6;

/// Length of the state vector with `castors` castors, with or without the
/// upper volume's `springs`.
pub const fn len(castors: usize, springs: bool) -> usize {
    CHASSIS_AND_WHEELS + 2 * castors + if springs { SPRINGS } else { 0 }
}

/// The longest state vector (four castors and the springs).
pub const MAX_LEN: usize = len(MAX_CASTORS, true);

/// Runs `$body` with the const `$S` set to the state vector's length of
/// `$layout` (a `CastorLayout`) with or without `$springs`: the one place
/// that turns the runtime layout into the compiled one.
macro_rules! with_len {
    ($layout:expr, $springs:expr, $S:ident => $body:expr) => {{
        use $crate::body::state::len;
        use $crate::body::CastorLayout::{Four, Merged};
        match ($layout, $springs) {
            (Merged, false) => {
                const $S: usize = len(Merged.count(), false);
                $body
            }
            (Four, false) => {
                const $S: usize = len(Four.count(), false);
                $body
            }
            (Merged, true) => {
                const $S: usize = len(Merged.count(), true);
                $body
            }
            (Four, true) => {
                const $S: usize = len(Four.count(), true);
                $body
            }
        }
    }};
}
pub(super) use with_len;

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

/// Name and unit of each spring component, for messages.
const SPRING_NAMES: [&str; SPRINGS] = [
    "upper volume deflection x [m]",
    "upper volume deflection y [m]",
    "upper volume deflection z [m]",
    "upper volume deflection rate x [m/s]",
    "upper volume deflection rate y [m/s]",
    "upper volume deflection rate z [m/s]",
];

/// Name and unit of component `i` of the state vector of `layout` (with
/// the springs, if `i` is beyond the castors').
pub fn name(layout: CastorLayout, i: usize) -> String {
    let n = layout.count();
    match i.checked_sub(CHASSIS_AND_WHEELS) {
        None => NAMES[i].to_string(),
        Some(j) if j < n => format!("{} swivel angle [rad]", layout.name(j)),
        Some(j) if j < 2 * n => format!("{} swivel rate [rad/s]", layout.name(j - n)),
        Some(j) => SPRING_NAMES[j - 2 * n].to_string(),
    }
}

/// The state with names (or, used as a derivative, the rates of each).
///
/// Positions and velocities are in the world frame (the ground plane's),
/// the angular velocity in the chassis frame; spin and swivel rates are
/// relative to the chassis. The castors' entries are indexed as in the
/// `castor` module (merged: front, rear; four: FL, FR, RL, RR); those beyond
/// the layout's count are zero, as are the springs' without them.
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
    /// Deflection `δ` \[m\] of the upper volume's mass centre from its
    /// rigid place, chassis frame (`upper_volume` module).
    pub delta: Vector3<f64>,
    /// Its rate `δ'` \[m/s\] relative to the chassis, chassis frame.
    pub delta_rate: Vector3<f64>,
}

impl State {
    /// Number of castors and whether the springs are there in a state
    /// vector of length `S` (checked at compile time): without the springs
    /// up to [`MAX_CASTORS`], beyond that the springs' six and 2 or 4
    /// castors (module doc).
    #[inline]
    pub const fn layout<const S: usize>() -> (usize, bool) {
        const {
            assert!(S >= CHASSIS_AND_WHEELS, "shorter than the chassis and wheels");
            let (castors, springs) = Self::decode(S);
            assert!(len(castors, springs) == S && castors <= MAX_CASTORS, "no castor layout");
        }
        Self::decode(S)
    }

    const fn decode(s: usize) -> (usize, bool) {
        let rest = s - CHASSIS_AND_WHEELS;
        if rest / 2 <= MAX_CASTORS {
            (rest / 2, false)
        } else {
            ((rest - SPRINGS) / 2, true)
        }
    }

    /// Reads the named state from the flat vector `y` of `castors` castors
    /// and the `springs`' states (`y.len() == len(castors, springs)`).
    #[inline]
    pub fn from_slice(y: &[f64], castors: usize, springs: bool) -> Self {
        let c = CHASSIS_AND_WHEELS;
        let mut swivel = [0.0; MAX_CASTORS];
        let mut swivel_rate = [0.0; MAX_CASTORS];
        swivel[..castors].copy_from_slice(&y[c..c + castors]);
        swivel_rate[..castors].copy_from_slice(&y[c + castors..c + 2 * castors]);
        let (mut delta, mut delta_rate) = (Vector3::zeros(), Vector3::zeros());
        if springs {
            let d = c + 2 * castors;
            delta = Vector3::new(y[d], y[d + 1], y[d + 2]);
            delta_rate = Vector3::new(y[d + 3], y[d + 4], y[d + 5]);
        }
        Self {
            r: Vector3::new(y[0], y[1], y[2]),
            q: Quaternion::new(y[3], y[4], y[5], y[6]),
            v: Vector3::new(y[7], y[8], y[9]),
            w: Vector3::new(y[10], y[11], y[12]),
            spin: [y[13], y[14]],
            swivel,
            swivel_rate,
            delta,
            delta_rate,
        }
    }

    /// Writes the flat vector of `castors` castors and the `springs`'
    /// states into `y` (`y.len() == len(castors, springs)`).
    #[inline]
    pub fn write(&self, y: &mut [f64], castors: usize, springs: bool) {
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
        if springs {
            let (d, e) = (&self.delta, &self.delta_rate);
            let at = c + 2 * castors;
            y[at..at + SPRINGS].copy_from_slice(&[d.x, d.y, d.z, e.x, e.y, e.z]);
        }
    }

    /// Reads the named state from the integrator's vector.
    #[inline]
    pub fn from_vector<const S: usize>(y: &SVector<f64, S>) -> Self {
        let (castors, springs) = Self::layout::<S>();
        Self::from_slice(y.as_slice(), castors, springs)
    }

    /// Writes the integrator's vector.
    #[inline]
    pub fn to_vector<const S: usize>(&self) -> SVector<f64, S> {
        let mut y = SVector::<f64, S>::zeros();
        let (castors, springs) = Self::layout::<S>();
        self.write(y.as_mut_slice(), castors, springs);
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
        assert_eq!((len(2, false), len(4, false)), (19, 23));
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

#[cfg(test)]
mod spring_tests {
    use super::*;

    #[test]
    fn the_springs_states_follow_the_castors_and_name_their_layout() {
        assert_eq!((len(2, true), len(4, true), MAX_LEN), (25, 29, 29));
        assert_eq!(State::layout::<19>(), (2, false));
        assert_eq!(State::layout::<23>(), (4, false));
        assert_eq!(State::layout::<25>(), (2, true));
        assert_eq!(State::layout::<29>(), (4, true));
        const S: usize = 29;
        let y = SVector::<f64, S>::from_fn(|i, _| i as f64);
        let s = State::from_vector(&y);
        assert_eq!(s.swivel_rate, [19.0, 20.0, 21.0, 22.0]);
        assert_eq!(s.delta, Vector3::new(23.0, 24.0, 25.0));
        assert_eq!(s.delta_rate, Vector3::new(26.0, 27.0, 28.0));
        assert_eq!(s.to_vector::<S>(), y);
        // Without the springs their states are zero and not written.
        let rigid = State::from_vector(&SVector::<f64, 19>::from_fn(|i, _| i as f64));
        assert_eq!((rigid.delta, rigid.delta_rate), (Vector3::zeros(), Vector3::zeros()));
        let merged = CastorLayout::Merged;
        assert_eq!(name(merged, 18), "rear castor swivel rate [rad/s]");
        assert_eq!(name(merged, 19), "upper volume deflection x [m]");
        assert_eq!(name(merged, 24), "upper volume deflection rate z [m/s]");
        assert_eq!(name(CastorLayout::Four, 25), "upper volume deflection z [m]");
    }
}
