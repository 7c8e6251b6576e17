//! The state of [`super::Body`]: the named [`State`], its layout as the
//! flat vector the integrator works on, and the names of its components.
//!
//! The vector is made of [`Blocks`]: 15 numbers for the chassis and the
//! driving wheels, then the swivel angles and the swivel rates of the
//! castors (19 for the merged pair, 23 for four castors), then, with the
//! springs, the upper volume's deflection and its rate (6 more), then, with
//! a towed truck, its pose and its rates (6 more; [`len`]). The integrator
//! works on an `SVector` of exactly that length, so the rigid merged
//! layout integrates the same 19 numbers whatever the others need; the
//! named state carries room for the most castors, the springs and the
//! truck. The springs and the truck have six numbers each, so the length
//! alone does not say which is there: the compiled right-hand side takes
//! the length `S` and whether the truck is towed, `T`, as its constants
//! ([`Blocks::of`]).

use nalgebra::{Quaternion, SVector, Vector3};
use serde::{Deserialize, Serialize};

use super::castor::{CastorLayout, MAX_CASTORS};

/// State variables before the castors': `r_G`, `q`, `v_G`, `ω`, two spins.
const CHASSIS_AND_WHEELS: usize = 15;

/// State variables of the upper volume's springs: deflection and its rate.
const SPRINGS: usize = 6;

/// State variables of the towed truck: its pose and its rates.
const TRUCK: usize = 6;

/// Length of the state vector with `castors` castors, with or without the
/// upper volume's `springs` and a `towed` truck.
pub const fn len(castors: usize, springs: bool, towed: bool) -> usize {
    CHASSIS_AND_WHEELS
        + 2 * castors
        + if springs { SPRINGS } else { 0 }
        + if towed { TRUCK } else { 0 }
}

/// The longest state vector (four castors, the springs and the truck).
pub const MAX_LEN: usize = len(MAX_CASTORS, true, true);

/// What a state vector holds beyond the chassis and the wheels.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Blocks {
    /// Number of castors (each with a swivel angle and rate).
    pub castors: usize,
    /// The upper volume's springs.
    pub springs: bool,
    /// The towed truck.
    pub towed: bool,
}

impl Blocks {
    /// The state vector's length.
    pub const fn len(self) -> usize {
        len(self.castors, self.springs, self.towed)
    }

    /// The blocks of a vector of length `S` whose truck is towed if `T`
    /// (checked at compile time): without the springs up to
    /// [`MAX_CASTORS`] castors, beyond that the springs' six and 2 or 4
    /// castors.
    #[inline]
    pub const fn of<const S: usize, const T: bool>() -> Self {
        const {
            let truck = if T { TRUCK } else { 0 };
            assert!(S >= CHASSIS_AND_WHEELS + truck, "shorter than the chassis and wheels");
            let b = Self::decode(S, T);
            assert!(b.len() == S && b.castors <= MAX_CASTORS, "no castor layout");
        }
        Self::decode(S, T)
    }

    const fn decode(s: usize, towed: bool) -> Self {
        let rest = s - CHASSIS_AND_WHEELS - if towed { TRUCK } else { 0 };
        if rest / 2 <= MAX_CASTORS {
            Self { castors: rest / 2, springs: false, towed }
        } else {
            Self { castors: (rest - SPRINGS) / 2, springs: true, towed }
        }
    }
}

/// Runs `$body` with the const `$S` set to the state vector's length of
/// `$layout` (a `CastorLayout`) with or without `$springs`, and the const
/// `$T` to `$towed`: the one place that turns the runtime layout into the
/// compiled one.
macro_rules! with_len {
    ($layout:expr, $springs:expr, $towed:expr, $S:ident, $T:ident => $body:expr) => {{
        use $crate::body::state::len;
        use $crate::body::CastorLayout::{Four, Merged};
        match ($layout, $springs, $towed) {
            (Merged, false, false) => {
                const $S: usize = len(Merged.count(), false, false);
                const $T: bool = false;
                $body
            }
            (Four, false, false) => {
                const $S: usize = len(Four.count(), false, false);
                const $T: bool = false;
                $body
            }
            (Merged, true, false) => {
                const $S: usize = len(Merged.count(), true, false);
                const $T: bool = false;
                $body
            }
            (Four, true, false) => {
                const $S: usize = len(Four.count(), true, false);
                const $T: bool = false;
                $body
            }
            (Merged, false, true) => {
                const $S: usize = len(Merged.count(), false, true);
                const $T: bool = true;
                $body
            }
            (Four, false, true) => {
                const $S: usize = len(Four.count(), false, true);
                const $T: bool = true;
                $body
            }
            (Merged, true, true) => {
                const $S: usize = len(Merged.count(), true, true);
                const $T: bool = true;
                $body
            }
            (Four, true, true) => {
                const $S: usize = len(Four.count(), true, true);
                const $T: bool = true;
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

/// Name and unit of each of the towed truck's components, for messages.
const TRUCK_NAMES: [&str; TRUCK] = [
    "towed truck's mass-centre position x [m]",
    "towed truck's mass-centre position y [m]",
    "towed truck's heading psi_L [rad]",
    "towed truck's mass-centre velocity x [m/s]",
    "towed truck's mass-centre velocity y [m/s]",
    "towed truck's yaw rate r_L [rad/s]",
];

/// Name and unit of component `i` of the state vector of `blocks` with the
/// castors of `layout`.
pub fn name(layout: CastorLayout, blocks: Blocks, i: usize) -> String {
    let n = layout.count();
    let springs = if blocks.springs { SPRINGS } else { 0 };
    match i.checked_sub(CHASSIS_AND_WHEELS) {
        None => NAMES[i].to_string(),
        Some(j) if j < n => format!("{} swivel angle [rad]", layout.name(j)),
        Some(j) if j < 2 * n => format!("{} swivel rate [rad/s]", layout.name(j - n)),
        Some(j) if j < 2 * n + springs => SPRING_NAMES[j - 2 * n].to_string(),
        Some(j) => TRUCK_NAMES[j - 2 * n - springs].to_string(),
    }
}

/// The state with names (or, used as a derivative, the rates of each).
///
/// Positions and velocities are in the world frame (the ground plane's),
/// the angular velocity in the chassis frame; spin and swivel rates are
/// relative to the chassis. The castors' entries are indexed as in the
/// `castor` module (merged: front, rear; four: FL, FR, RL, RR); those beyond
/// the layout's count are zero, as are the springs' and the truck's without
/// them.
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
    /// The towed truck's pose `[x_C, y_C, ψ_L]`: its mass centre on the
    /// plane \[m\] (world) and its heading \[rad\] (`tow_bar` module).
    pub truck: [f64; 3],
    /// Its rates `[v_Cx, v_Cy, r_L]` \[m/s, rad/s\], world.
    pub truck_rate: [f64; 3],
}

impl State {
    /// Reads the named state from the flat vector `y` of `blocks`
    /// (`y.len() == blocks.len()`). Always inlined, so that the layout's
    /// constant `blocks` sizes the copies (as a call they are `memcpy`s).
    #[inline(always)]
    pub fn from_slice(y: &[f64], blocks: Blocks) -> Self {
        let (c, castors) = (CHASSIS_AND_WHEELS, blocks.castors);
        let mut swivel = [0.0; MAX_CASTORS];
        let mut swivel_rate = [0.0; MAX_CASTORS];
        swivel[..castors].copy_from_slice(&y[c..c + castors]);
        swivel_rate[..castors].copy_from_slice(&y[c + castors..c + 2 * castors]);
        let mut at = c + 2 * castors;
        let (mut delta, mut delta_rate) = (Vector3::zeros(), Vector3::zeros());
        if blocks.springs {
            delta = Vector3::new(y[at], y[at + 1], y[at + 2]);
            delta_rate = Vector3::new(y[at + 3], y[at + 4], y[at + 5]);
            at += SPRINGS;
        }
        let (mut truck, mut truck_rate) = ([0.0; 3], [0.0; 3]);
        if blocks.towed {
            truck = [y[at], y[at + 1], y[at + 2]];
            truck_rate = [y[at + 3], y[at + 4], y[at + 5]];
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
            truck,
            truck_rate,
        }
    }

    /// Writes the flat vector of `blocks` into `y` (`y.len() ==
    /// blocks.len()`). Always inlined, as [`Self::from_slice`].
    #[inline(always)]
    pub fn write(&self, y: &mut [f64], blocks: Blocks) {
        let (q, c, castors) = (&self.q, CHASSIS_AND_WHEELS, blocks.castors);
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
        let mut at = c + 2 * castors;
        if blocks.springs {
            let (d, e) = (&self.delta, &self.delta_rate);
            y[at..at + SPRINGS].copy_from_slice(&[d.x, d.y, d.z, e.x, e.y, e.z]);
            at += SPRINGS;
        }
        if blocks.towed {
            y[at..at + 3].copy_from_slice(&self.truck);
            y[at + 3..at + TRUCK].copy_from_slice(&self.truck_rate);
        }
    }

    /// Reads the named state from the integrator's vector (`T`: the truck
    /// is towed).
    #[inline]
    pub fn from_vector<const S: usize, const T: bool>(y: &SVector<f64, S>) -> Self {
        Self::from_slice(y.as_slice(), Blocks::of::<S, T>())
    }

    /// Writes the integrator's vector.
    #[inline]
    pub fn to_vector<const S: usize, const T: bool>(&self) -> SVector<f64, S> {
        let mut y = SVector::<f64, S>::zeros();
        self.write(y.as_mut_slice(), Blocks::of::<S, T>());
        y
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const MERGED: Blocks = Blocks { castors: 2, springs: false, towed: false };

    #[test]
    fn round_trip_keeps_every_component_in_its_place() {
        const S: usize = 19;
        let y = SVector::<f64, S>::from_fn(|i, _| i as f64 + 0.5);
        let s = State::from_vector::<S, false>(&y);
        assert_eq!(s.to_vector::<S, false>(), y);
        // The quaternion's scalar part is component 3, not nalgebra's last
        // coordinate.
        assert_eq!(s.q.w, 3.5);
        assert_eq!((s.q.i, s.q.j, s.q.k), (4.5, 5.5, 6.5));
        assert_eq!(s.spin, [13.5, 14.5]);
        assert_eq!(s.swivel, [15.5, 16.5, 0.0, 0.0]);
        assert_eq!(s.swivel_rate, [17.5, 18.5, 0.0, 0.0]);
        let merged = CastorLayout::Merged;
        assert!(name(merged, MERGED, 13).contains("omega_L"));
        assert!(name(merged, MERGED, 14).contains("omega_R"));
        assert_eq!(name(merged, MERGED, 16), "rear castor swivel angle [rad]");
        assert_eq!(name(merged, MERGED, 17), "front castor swivel rate [rad/s]");
    }

    #[test]
    fn four_castors_put_their_angles_then_their_rates_after_the_wheels() {
        assert_eq!((len(2, false, false), len(4, false, false)), (19, 23));
        const S: usize = 23;
        let y = SVector::<f64, S>::from_fn(|i, _| i as f64);
        let s = State::from_vector::<S, false>(&y);
        assert_eq!(s.swivel, [15.0, 16.0, 17.0, 18.0]);
        assert_eq!(s.swivel_rate, [19.0, 20.0, 21.0, 22.0]);
        assert_eq!(s.to_vector::<S, false>(), y);
        let (four, blocks) = (CastorLayout::Four, Blocks { castors: 4, ..MERGED });
        assert_eq!(name(four, blocks, 18), "rear-right castor swivel angle [rad]");
        assert_eq!(name(four, blocks, 19), "front-left castor swivel rate [rad/s]");
        assert_eq!(name(four, blocks, 22), "rear-right castor swivel rate [rad/s]");
    }

    #[test]
    fn the_springs_states_follow_the_castors_and_name_their_layout() {
        assert_eq!((len(2, true, false), len(4, true, false)), (25, 29));
        assert_eq!(Blocks::of::<19, false>(), MERGED);
        assert_eq!(Blocks::of::<23, false>(), Blocks { castors: 4, ..MERGED });
        assert_eq!(Blocks::of::<25, false>(), Blocks { springs: true, ..MERGED });
        assert_eq!(Blocks::of::<29, false>(), Blocks { castors: 4, springs: true, towed: false });
        const S: usize = 29;
        let y = SVector::<f64, S>::from_fn(|i, _| i as f64);
        let s = State::from_vector::<S, false>(&y);
        assert_eq!(s.swivel_rate, [19.0, 20.0, 21.0, 22.0]);
        assert_eq!(s.delta, Vector3::new(23.0, 24.0, 25.0));
        assert_eq!(s.delta_rate, Vector3::new(26.0, 27.0, 28.0));
        assert_eq!(s.to_vector::<S, false>(), y);
        // Without the springs their states are zero and not written.
        let rigid = State::from_vector::<19, false>(&SVector::from_fn(|i, _| i as f64));
        assert_eq!((rigid.delta, rigid.delta_rate), (Vector3::zeros(), Vector3::zeros()));
        let (merged, springs) = (CastorLayout::Merged, Blocks { springs: true, ..MERGED });
        assert_eq!(name(merged, springs, 18), "rear castor swivel rate [rad/s]");
        assert_eq!(name(merged, springs, 19), "upper volume deflection x [m]");
        assert_eq!(name(merged, springs, 24), "upper volume deflection rate z [m/s]");
        let four = Blocks { castors: 4, ..springs };
        assert_eq!(name(CastorLayout::Four, four, 25), "upper volume deflection z [m]");
    }

    /// The towed truck's six numbers come last, after the springs' when
    /// they are there; a vector of 25 is the springs' or the truck's, as `T`
    /// says.
    #[test]
    fn the_towed_trucks_states_come_last_and_t_tells_them_from_the_springs() {
        assert_eq!((len(2, false, true), len(4, true, true), MAX_LEN), (25, 35, 35));
        assert_eq!(Blocks::of::<25, true>(), Blocks { towed: true, ..MERGED });
        assert_eq!(Blocks::of::<35, true>(), Blocks { castors: 4, springs: true, towed: true });
        let y = SVector::<f64, 25>::from_fn(|i, _| i as f64);
        let towed = State::from_vector::<25, true>(&y);
        assert_eq!((towed.truck, towed.truck_rate), ([19.0, 20.0, 21.0], [22.0, 23.0, 24.0]));
        assert_eq!(towed.delta, Vector3::zeros());
        assert_eq!(towed.to_vector::<25, true>(), y);
        let sprung = State::from_vector::<25, false>(&y);
        assert_eq!((sprung.delta.x, sprung.truck), (19.0, [0.0; 3]));
        let y = SVector::<f64, 35>::from_fn(|i, _| i as f64);
        let both = State::from_vector::<35, true>(&y);
        assert_eq!((both.delta.x, both.truck[0], both.truck_rate[2]), (23.0, 29.0, 34.0));
        assert_eq!(both.to_vector::<35, true>(), y);
        let (merged, blocks) = (CastorLayout::Merged, Blocks { towed: true, ..MERGED });
        assert_eq!(name(merged, blocks, 19), "towed truck's mass-centre position x [m]");
        assert_eq!(name(merged, blocks, 24), "towed truck's yaw rate r_L [rad/s]");
        let all = Blocks { castors: 4, springs: true, towed: true };
        assert_eq!(name(CastorLayout::Four, all, 31), "towed truck's heading psi_L [rad]");
    }
}
