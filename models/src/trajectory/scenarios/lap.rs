//! The lap of ch. 6.3 (fig. 6.1): [`Lap`], a closed circuit of straights
//! and counter-clockwise corners.
//!
//! Fig. 6.1 is missing: [`Lap`] is a rounded rectangle (or, with
//! `width = 0`, the two-straight stadium that "the two straights" of ch. 6.3
//! suggests), with straights and corners chosen, not measured.

use std::f64::consts::TAU;

use serde::{Deserialize, Serialize};

use crate::trajectory::builder::Builder;
use crate::trajectory::profile::Profile;

/// A closed lap of straights and counter-clockwise corners (ch. 6.3, fig.
/// 6.1; the figure is missing, so the shape is a stand-in).
///
/// With `width > 0` it is a rounded rectangle: straights of `length`,
/// `width`, `length`, `width` joined by four 90° corners. With `width = 0` it
/// is a stadium: two straights of `length` joined by two 180° turns.
///
/// The robot starts at rest in the middle of the first `length` straight,
/// heading along it, and stops there after one lap. Each corner ramps `ω` to
/// `ω_c = v_c/radius` at `alpha_max`, holds it and ramps it back, at the
/// constant corner speed `v_c` ([`Self::corner_speed`]); the straights
/// accelerate to `v_max` and brake back to `v_c` at `a_max` when they are
/// long enough, and peak lower when not. All corners are driven alike, so the
/// lap closes exactly: it ends at the start pose with `psi` advanced by `2π`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Lap {
    /// Speed on the straights `v_max` [m/s].
    pub v_max: f64,
    /// Longitudinal acceleration and deceleration `|v'|` [m/s²].
    pub a_max: f64,
    /// Yaw-rate limit in the corners `ω_max` [rad/s].
    pub omega_max: f64,
    /// Yaw acceleration and deceleration `|ω'|` [rad/s²].
    pub alpha_max: f64,
    /// Length of the first and third straights \[m\].
    pub length: f64,
    /// Length of the second and fourth straights \[m\]; `0` makes a stadium.
    pub width: f64,
    /// Radius of the constant-`ω` part of each corner \[m\].
    pub radius: f64,
    /// Duration of the rest phase at each end \[s\].
    pub t_rest: f64,
}

impl Default for Lap {
    /// `v_max = 0.3 m/s` (ch. 6.3); `a_max = 0.25 m/s²`, `ω_max = 0.35 rad/s`,
    /// `alpha_max = 0.35 rad/s²` (table 5.1, assumed); a 4 m × 2 m rounded
    /// rectangle with 1 m corners (chosen): the corners run at 0.3 m/s,
    /// `ω = 0.3 rad/s`.
    fn default() -> Self {
        Self {
            v_max: 0.3,
            a_max: 0.25,
            omega_max: 0.35,
            alpha_max: 0.35,
            length: 4.0,
            width: 2.0,
            radius: 1.0,
            t_rest: 1.0,
        }
    }
}

impl Lap {
    /// Checks that `v_max`, `a_max`, `omega_max`, `alpha_max`, `length`,
    /// `radius` are finite and `> 0` and `width`, `t_rest` finite and `>= 0`;
    /// the error names the first bad parameter.
    pub fn validate(&self) -> Result<(), String> {
        crate::positive("v_max", self.v_max)?;
        crate::positive("a_max", self.a_max)?;
        crate::positive("omega_max", self.omega_max)?;
        crate::positive("alpha_max", self.alpha_max)?;
        crate::positive("length", self.length)?;
        crate::non_negative("width", self.width)?;
        crate::positive("radius", self.radius)?;
        crate::non_negative("t_rest", self.t_rest)
    }

    /// Number of corners: 4 for a rounded rectangle, 2 for a stadium.
    fn corners(&self) -> usize {
        if self.width > 0.0 {
            4
        } else {
            2
        }
    }

    /// Corner speed `v_c` [m/s]: the largest speed up to `v_max` with
    /// - `v_c/radius <= omega_max`;
    /// - `(v_c/radius)² <= angle alpha_max`, so the `ω` ramps fit in the
    ///   corner's angle (`2π` / corners);
    /// - `v_c² <= a_max length`, so the robot reaches `v_c` from rest in
    ///   the half straight before the first corner.
    pub fn corner_speed(&self) -> f64 {
        let angle = TAU / self.corners() as f64;
        self.v_max
            .min(self.omega_max * self.radius)
            .min(self.radius * (angle * self.alpha_max).sqrt())
            .min((self.a_max * self.length).sqrt())
    }

    /// The profile, after [`Self::validate`].
    pub fn profile(&self) -> Result<Profile, String> {
        self.validate()?;
        let corners = self.corners();
        let angle = TAU / corners as f64;
        let v_c = self.corner_speed();
        let omega_c = v_c / self.radius;
        let mut b = Builder::default();
        b.hold(self.t_rest);
        b.straight(self.length / 2.0, v_c, self.v_max, self.a_max);
        for k in 0..corners {
            b.corner(angle, omega_c, self.alpha_max, 0.0);
            if k + 1 == corners {
                b.straight(self.length / 2.0, 0.0, self.v_max, self.a_max);
            } else if corners == 4 && k % 2 == 0 {
                b.straight(self.width, v_c, self.v_max, self.a_max);
            } else {
                b.straight(self.length, v_c, self.v_max, self.a_max);
            }
        }
        b.hold(self.t_rest);
        b.finish()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::FRAC_PI_2;

    use crate::kinematics::Pose;
    use crate::testing::assert_close;
    use crate::trajectory::testing::{assert_pose, integral};

    #[test]
    fn lap_closes_on_itself_within_its_limits() {
        for (name, lap) in [
            ("lap", Lap::default()),
            ("stadium", Lap { width: 0.0, ..Default::default() }),
            ("slow_corners", Lap { radius: 0.5, ..Default::default() }),
        ] {
            let profile = lap.profile().unwrap();
            let end = profile.pose(profile.duration());
            assert_pose(end, Pose { x: 0.0, y: 0.0, psi: TAU }, 1e-9);
            assert_eq!(profile.motion(profile.duration()).omega, 0.0);
            assert_close(profile.motion(profile.duration()).v, 0.0, 1e-15);

            let n = 20_000;
            for k in 0..=n {
                let m = profile.motion(profile.duration() * k as f64 / n as f64);
                assert!(m.v >= -1e-15 && m.v <= lap.v_max + 1e-15, "{name} {m:?}");
                assert!(m.omega.abs() <= lap.omega_max + 1e-15, "{name} {m:?}");
                assert!(m.v_dot.abs() <= lap.a_max, "{name} {m:?}");
                assert!(m.omega_dot.abs() <= lap.alpha_max, "{name} {m:?}");
            }
        }
        assert_eq!(Lap::default().corner_speed(), 0.3);
        assert_close(Lap { radius: 0.5, ..Default::default() }.corner_speed(), 0.175, 1e-15);
    }

    #[test]
    fn lap_drives_its_straights_and_corners() {
        // Straights 2 (4 + 2) m, four corners of v_c (θ/ω_c + ω_c/alpha) each.
        let (v_c, omega_c) = (0.3, 0.3);
        let corner = v_c * (FRAC_PI_2 / omega_c + omega_c / 0.35);
        let profile = Profile::lap();
        let distance = integral(&profile, 1e-3, |m| m.v);
        assert_close(distance, 2.0 * (4.0 + 2.0) + 4.0 * corner, 1e-6);

        // The first corner starts at (2, 0) heading along x and is symmetric
        // about its bisector: it exits heading along y at (2 + d, d), where
        // the tangent length d exceeds the radius by less than a transition.
        let t_ramp = 0.3 / 0.35;
        let entry = 1.0 + 0.3 / 0.25 + (2.0 - 0.18) / 0.3;
        let exit = entry + FRAC_PI_2 / 0.3 + t_ramp;
        assert_pose(profile.pose(entry), Pose { x: 2.0, y: 0.0, psi: 0.0 }, 1e-12);
        let p = profile.pose(exit);
        assert_close(p.psi, FRAC_PI_2, 1e-14);
        assert_close(p.x - 2.0, p.y, 1e-12);
        assert!(p.y > 1.0 && p.y < 1.0 + 0.3 * t_ramp, "{p:?}");
    }
}
