//! The thesis's scenarios (ch. 5, 6.3, 8.2) and the parameter sets that
//! build them.
//!
//! | constructor | thesis | numbers |
//! |---|---|---|
//! | [`Profile::test2`] | ch. 5 test 2 | `v`: 0 → 0.1 m/s at 0.25 m/s², 6 s cruise, back at −0.25 m/s²; `ω = 0` |
//! | [`Profile::test3`] | ch. 5 test 3 | as test 2 with `v_max = 1.0 m/s` |
//! | [`Profile::test4`] | ch. 5 test 4, table 5.1 | nine phases; `v_max = 1.0 m/s`, `v' = ±0.25 m/s²`, `ω_max = 0.35 rad/s`, `ω' = ±0.35 rad/s²` |
//! | [`Profile::test6a`] | ch. 5 test 6a | test 4 with `ω_max = 0.05 rad/s` |
//! | [`Profile::test6b`] | ch. 5 test 6b | test 4 with `v_max = 0.5 m/s` |
//! | [`Profile::test6c`] | ch. 5 test 6c | test 4 with `v' = ±2 m/s²` |
//! | [`Profile::test6d`] | ch. 5 test 6d | test 4 with `ω' = ±1.4 rad/s²` |
//! | [`Profile::test7`] | ch. 5 test 7 | spin in place, `v = 0`, `ω_max = 0.35 rad/s`, `ω' = ±0.35 rad/s²` |
//! | [`Profile::jerk_limited`] | ch. 8.2, fig. 8.1 | test 3 with jerk `|v''| <= 0.25 m/s³` |
//! | [`Profile::lap`] | ch. 6.3, fig. 6.1 | a lap of straights and turns at 0.3 m/s |
//!
//! The seed leaves some numbers out; the choices are:
//! - Rest phases last 1 s (tests 2–4 start and end with "no motion").
//! - Test 4 turns by 90°: the thesis gives no phase durations, so the turn
//!   is set by its angle and the constant-`ω` phase lasts
//!   `angle/ω_max − ω_max/ω'` (3.488 s). The cruise phases last 4.5 s, so the
//!   whole test (24.5 s) fits the 0–25 s axis of fig. 5.4b. Tests 6a–6d keep
//!   the 90° turn ("the other three parameters are equal to test 4"), and so
//!   does the spin of test 7.
//! - Test 2 and 3 ramp in 0.4 s and 4 s, so they cover 0.64 m and 10 m. The
//!   thesis reports a final `q_1 = 1.8 m` for both, which no cruise duration
//!   reconciles with test 3 (its ramps alone cover 4 m); the stated
//!   parameters are kept.
//! - The third-degree profile has no numbers in the seed: it is test 3 with
//!   `j_max = 0.25 m/s³`, reaching `a_max` after `a_max/j_max = 1 s`, so the
//!   acceleration is a trapezoid and not a "bang-bang" triangle (ch. 5).
//! - Fig. 6.1 is missing: [`Lap`] is a rounded rectangle (or, with
//!   `width = 0`, the two-straight stadium that "the two straights" of ch. 6.3
//!   suggests), with straights and corners chosen, not measured.

use std::f64::consts::{FRAC_PI_2, TAU};

use serde::{Deserialize, Serialize};

use super::builder::{turn_hold, Builder};
use super::profile::Profile;

impl Profile {
    /// Test 2 (ch. 5): straight, 0 → 0.1 m/s at 0.25 m/s², 6 s cruise
    /// ([`StraightTest::TEST2`]).
    pub fn test2() -> Self {
        thesis(StraightTest::TEST2.profile())
    }

    /// Test 3 (ch. 5): straight, 0 → 1.0 m/s at 0.25 m/s², 6 s cruise
    /// ([`StraightTest::TEST3`]).
    pub fn test3() -> Self {
        thesis(StraightTest::TEST3.profile())
    }

    /// Test 4 (ch. 5, table 5.1): the nine-phase 90° turn with `v_max = 1.0
    /// m/s`, `v' = 0.25 m/s²`, `ω_max = 0.35 rad/s`, `ω' = 0.35 rad/s²`
    /// ([`TurnTest::TEST4`]).
    pub fn test4() -> Self {
        thesis(TurnTest::TEST4.profile())
    }

    /// Test 6a (ch. 5): test 4 with `ω_max = 0.05 rad/s` ([`TurnTest::TEST6A`]).
    pub fn test6a() -> Self {
        thesis(TurnTest::TEST6A.profile())
    }

    /// Test 6b (ch. 5): test 4 with `v_max = 0.5 m/s` ([`TurnTest::TEST6B`]).
    pub fn test6b() -> Self {
        thesis(TurnTest::TEST6B.profile())
    }

    /// Test 6c (ch. 5): test 4 with `v' = 2 m/s²` ([`TurnTest::TEST6C`]).
    pub fn test6c() -> Self {
        thesis(TurnTest::TEST6C.profile())
    }

    /// Test 6d (ch. 5): test 4 with `ω' = 1.4 rad/s²` ([`TurnTest::TEST6D`]).
    pub fn test6d() -> Self {
        thesis(TurnTest::TEST6D.profile())
    }

    /// Test 7 (ch. 5): 90° spin in place, `v = 0`, `ω_max = 0.35 rad/s`,
    /// `ω' = 0.35 rad/s²` ([`TurnTest::TEST7`]).
    pub fn test7() -> Self {
        thesis(TurnTest::TEST7.profile())
    }

    /// The third-degree profile (ch. 8.2, fig. 8.1): test 3 with jerk
    /// `<= 0.25 m/s³` ([`StraightTest::JERK_LIMITED`]).
    pub fn jerk_limited() -> Self {
        thesis(StraightTest::JERK_LIMITED.profile())
    }

    /// The lap of ch. 6.3 (fig. 6.1) at 0.3 m/s ([`Lap::default`]).
    pub fn lap() -> Self {
        thesis(Lap::default().profile())
    }
}

/// A scenario's profile from parameters that are valid by construction.
fn thesis(profile: Result<Profile, String>) -> Profile {
    profile.expect("the thesis scenarios have valid parameters")
}

/// Straight run: rest, ramp up to `v_max`, cruise, ramp down, rest (ch. 5
/// tests 2–3). With `j_max > 0` the ramps are jerk-limited, the third-degree
/// profile of ch. 8.2.
///
/// A jerk-limited ramp by `Δv` raises the acceleration at `j_max`, holds
/// `a_max`, and lowers it at `j_max` (the "2-1-2" shape: `v` quadratic,
/// linear, quadratic) and lasts `Δv/a_max + a_max/j_max`; when `Δv <
/// a_max²/j_max` the acceleration peaks at `sqrt(Δv j_max)` instead.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct StraightTest {
    /// Cruise speed `v_max` [m/s].
    pub v_max: f64,
    /// Acceleration and deceleration `|v'|` [m/s²].
    pub a_max: f64,
    /// Jerk limit `|v''|` [m/s³]; `0.0` means trapezoidal (acceleration steps).
    pub j_max: f64,
    /// Duration of the rest phase at each end \[s\].
    pub t_rest: f64,
    /// Duration of the cruise phase `Δt` \[s\].
    pub t_cruise: f64,
}

impl Default for StraightTest {
    /// Test 2.
    fn default() -> Self {
        Self::TEST2
    }
}

impl StraightTest {
    /// Test 2 (ch. 5): `v_max = 0.1 m/s`, `a_max = 0.25 m/s²`, `Δt = 6 s`.
    pub const TEST2: Self =
        Self { v_max: 0.1, a_max: 0.25, j_max: 0.0, t_rest: 1.0, t_cruise: 6.0 };
    /// Test 3 (ch. 5): test 2 with `v_max = 1.0 m/s`.
    pub const TEST3: Self = Self { v_max: 1.0, ..Self::TEST2 };
    /// Third-degree profile (ch. 8.2; no numbers in the seed): test 3 with
    /// `j_max = 0.25 m/s³`.
    pub const JERK_LIMITED: Self = Self { j_max: 0.25, ..Self::TEST3 };

    /// Checks that `v_max`, `a_max` are finite and `> 0` and `j_max`,
    /// `t_rest`, `t_cruise` are finite and `>= 0`; the error names the first
    /// bad parameter.
    pub fn validate(&self) -> Result<(), String> {
        crate::positive("v_max", self.v_max)?;
        crate::positive("a_max", self.a_max)?;
        crate::non_negative("j_max", self.j_max)?;
        crate::non_negative("t_rest", self.t_rest)?;
        crate::non_negative("t_cruise", self.t_cruise)
    }

    /// The profile, after [`Self::validate`].
    pub fn profile(&self) -> Result<Profile, String> {
        self.validate()?;
        let mut b = Builder::default();
        b.hold(self.t_rest);
        b.ramp_v(self.v_max, self.a_max, self.j_max);
        b.hold(self.t_cruise);
        b.ramp_v(0.0, self.a_max, self.j_max);
        b.hold(self.t_rest);
        b.finish()
    }
}

/// The nine-phase turn of ch. 5 test 4 (table 5.1) and its variants 6a–6d
/// and 7:
///
/// 1. rest;
/// 2. `v` ramps to `v_max` at `a_max`;
/// 3. cruise at `v_max`;
/// 4. `ω` ramps to `ω_max` at `alpha_max`;
/// 5. constant turn, radius `v_max/ω_max`;
/// 6. `ω` ramps back to 0;
/// 7. cruise at `v_max`;
/// 8. `v` ramps back to 0;
/// 9. rest.
///
/// The turn is given by its angle; phase 5 lasts [`Self::t_turn`]. With
/// `v_max = 0` phases 2, 3, 7 and 8 are rest or vanish: a spin in place.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TurnTest {
    /// Longitudinal speed during the turn `v_max` [m/s].
    pub v_max: f64,
    /// Longitudinal acceleration and deceleration `|v'|` [m/s²].
    pub a_max: f64,
    /// Yaw rate of the constant turn `ω_max` [rad/s].
    pub omega_max: f64,
    /// Yaw acceleration and deceleration `|ω'|` [rad/s²].
    pub alpha_max: f64,
    /// Total turn \[rad\], the integral of `ω`; negative turns right.
    pub turn_angle: f64,
    /// Duration of phases 1 and 9 \[s\].
    pub t_rest: f64,
    /// Duration of phases 3 and 7 \[s\].
    pub t_cruise: f64,
}

impl Default for TurnTest {
    /// Test 4.
    fn default() -> Self {
        Self::TEST4
    }
}

impl TurnTest {
    /// Test 4 (ch. 5, table 5.1): `v_max = 1.0 m/s`, `a_max = 0.25 m/s²`,
    /// `ω_max = 0.35 rad/s`, `alpha_max = 0.35 rad/s²`; a 90° turn (chosen).
    pub const TEST4: Self = Self {
        v_max: 1.0,
        a_max: 0.25,
        omega_max: 0.35,
        alpha_max: 0.35,
        turn_angle: FRAC_PI_2,
        t_rest: 1.0,
        t_cruise: 4.5,
    };
    /// Test 6a (ch. 5): test 4 with `ω_max = 0.05 rad/s`.
    pub const TEST6A: Self = Self { omega_max: 0.05, ..Self::TEST4 };
    /// Test 6b (ch. 5): test 4 with `v_max = 0.5 m/s`.
    pub const TEST6B: Self = Self { v_max: 0.5, ..Self::TEST4 };
    /// Test 6c (ch. 5): test 4 with `a_max = 2 m/s²`.
    pub const TEST6C: Self = Self { a_max: 2.0, ..Self::TEST4 };
    /// Test 6d (ch. 5): test 4 with `alpha_max = 1.4 rad/s²`.
    pub const TEST6D: Self = Self { alpha_max: 1.4, ..Self::TEST4 };
    /// Test 7 (ch. 5): spin in place, `v = 0`, `ω_max = 0.35 rad/s`,
    /// `alpha_max = 0.35 rad/s²`, 90° (chosen), no cruise.
    pub const TEST7: Self = Self { v_max: 0.0, t_cruise: 0.0, ..Self::TEST4 };

    /// Duration of the constant turn (phase 5), `|turn_angle|/ω_max −
    /// ω_max/alpha_max` \[s\]: the two `ω` ramps turn by `ω_max²/alpha_max`.
    pub fn t_turn(&self) -> f64 {
        turn_hold(self.turn_angle, self.omega_max, self.alpha_max)
    }

    /// Checks that `a_max`, `omega_max`, `alpha_max` are finite and `> 0`,
    /// `v_max`, `t_rest`, `t_cruise` finite and `>= 0`, and `|turn_angle| >=
    /// omega_max²/alpha_max` (what the ramps alone turn); the error names the
    /// first bad parameter.
    pub fn validate(&self) -> Result<(), String> {
        crate::non_negative("v_max", self.v_max)?;
        crate::positive("a_max", self.a_max)?;
        crate::positive("omega_max", self.omega_max)?;
        crate::positive("alpha_max", self.alpha_max)?;
        crate::non_negative("t_rest", self.t_rest)?;
        crate::non_negative("t_cruise", self.t_cruise)?;
        let ramps = self.omega_max * self.omega_max / self.alpha_max;
        crate::require(
            self.turn_angle.abs() >= ramps,
            "turn_angle",
            self.turn_angle,
            &format!("at least omega_max^2/alpha_max = {ramps} rad in magnitude"),
        )
    }

    /// The profile, after [`Self::validate`].
    pub fn profile(&self) -> Result<Profile, String> {
        self.validate()?;
        let mut b = Builder::default();
        b.hold(self.t_rest);
        b.ramp_v(self.v_max, self.a_max, 0.0);
        b.hold(self.t_cruise);
        let omega = self.omega_max.copysign(self.turn_angle);
        b.corner(self.turn_angle, omega, self.alpha_max);
        b.hold(self.t_cruise);
        b.ramp_v(0.0, self.a_max, 0.0);
        b.hold(self.t_rest);
        b.finish()
    }
}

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
            b.corner(angle, omega_c, self.alpha_max);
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
    use crate::kinematics::{Motion, Pose};
    use crate::testing::assert_close;
    use crate::trajectory::testing::{assert_pose, integral};

    #[test]
    fn straight_tests_cover_the_trapezoid_area() {
        // Test 2: ramps of 0.1/0.25 = 0.4 s, area 0.1 (6 + 0.4) = 0.64 m.
        // Test 3: ramps of 4 s, area 1.0 (6 + 4) = 10 m.
        for (profile, distance, duration) in [
            (Profile::test2(), 0.64, 1.0 + 0.4 + 6.0 + 0.4 + 1.0),
            (Profile::test3(), 10.0, 1.0 + 4.0 + 6.0 + 4.0 + 1.0),
        ] {
            assert_close(profile.duration(), duration, 1e-12);
            assert_close(integral(&profile, 1e-3, |m| m.v), distance, 1e-6);
            let end = profile.pose(profile.duration());
            assert_pose(end, Pose { x: distance, y: 0.0, psi: 0.0 }, 1e-12);
            assert_eq!(profile.motion(profile.duration()), Motion::default());
        }
        let cruise = Profile::test2().motion(4.0);
        assert_eq!((cruise.v, cruise.v_dot), (0.1, 0.0));
        assert_eq!(Profile::test2().motion(1.2).v_dot, 0.25);
    }

    #[test]
    fn test4_has_nine_phases_and_turns_90_degrees() {
        let profile = Profile::test4();
        let accels: Vec<_> = profile.phases().iter().map(|p| (p.v_dot, p.omega_dot)).collect();
        let expected = [
            (0.0, 0.0),
            (0.25, 0.0),
            (0.0, 0.0),
            (0.0, 0.35),
            (0.0, 0.0),
            (0.0, -0.35),
            (0.0, 0.0),
            (-0.25, 0.0),
            (0.0, 0.0),
        ];
        assert_eq!(accels, expected);
        let t_turn = FRAC_PI_2 / 0.35 - 1.0;
        assert_close(TurnTest::TEST4.t_turn(), t_turn, 1e-15);
        assert_close(TurnTest::TEST4.t_turn(), 3.48799, 1e-5);
        let duration = 1.0 + 4.0 + 4.5 + 1.0 + t_turn + 1.0 + 4.5 + 4.0 + 1.0;
        assert_close(profile.duration(), duration, 1e-12);

        let turned = integral(&profile, 1e-3, |m| m.omega);
        assert_close(turned, FRAC_PI_2, 1e-6);
        assert_close(profile.pose(profile.duration()).psi, FRAC_PI_2, 1e-14);
        // The turn phase: v_max and ω_max.
        let turning = profile.motion(10.5 + t_turn / 2.0);
        assert_eq!((turning.v, turning.omega), (1.0, 0.35));
    }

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

    #[test]
    fn jerk_limited_acceleration_is_continuous_and_bounded() {
        let triangular = StraightTest { v_max: 0.1, ..StraightTest::JERK_LIMITED };
        for (name, p, distance, duration) in [
            // Ramps of 1.0/0.25 + 0.25/0.25 = 5 s: 1.0 (6 + 5) m in 18 s.
            ("trapezoid", StraightTest::JERK_LIMITED, 11.0, 18.0),
            // Δv < a²/j: ramps of 2 sqrt(0.1/0.25) s, peak sqrt(0.1·0.25).
            ("triangle", triangular, 0.1 * (6.0 + 2.0 * 0.4f64.sqrt()), 8.0 + 4.0 * 0.4f64.sqrt()),
        ] {
            let profile = p.profile().unwrap();
            assert_close(profile.duration(), duration, 1e-12);
            assert!(profile.phases().iter().all(|ph| ph.v_jerk.abs() <= p.j_max));

            let dt = 1e-3;
            let n = (profile.duration() / dt) as usize + 1;
            let samples: Vec<_> = (0..=n).map(|k| profile.motion(k as f64 * dt)).collect();
            for w in samples.windows(2) {
                let jump = (w[1].v_dot - w[0].v_dot).abs();
                assert!(jump <= p.j_max * dt * (1.0 + 1e-9), "{name}: {jump}");
            }
            let a_top = samples.iter().map(|m| m.v_dot.abs()).fold(0.0, f64::max);
            let v_top = samples.iter().map(|m| m.v).fold(0.0, f64::max);
            assert!(a_top <= p.a_max, "{name}: {a_top}");
            assert_close(v_top, p.v_max, 1e-12);

            let end = profile.pose(profile.duration());
            assert_close(end.x, distance, 1e-12);
            assert_close(profile.motion(profile.duration()).v, 0.0, 1e-15);
        }
        // The triangle peaks below a_max, at sqrt(0.1 · 0.25) m/s².
        let peak = triangular.profile().unwrap().motion(1.0 + 0.4f64.sqrt()).v_dot;
        assert_close(peak, (0.1f64 * 0.25).sqrt(), 1e-15);
    }

    #[test]
    fn tests_6_and_7_change_one_limit_of_test_4() {
        let t4 = TurnTest::TEST4;
        assert_eq!(TurnTest::TEST6A, TurnTest { omega_max: 0.05, ..t4 });
        assert_eq!(TurnTest::TEST6B, TurnTest { v_max: 0.5, ..t4 });
        assert_eq!(TurnTest::TEST6C, TurnTest { a_max: 2.0, ..t4 });
        assert_eq!(TurnTest::TEST6D, TurnTest { alpha_max: 1.4, ..t4 });
        for profile in [Profile::test6a(), Profile::test6b(), Profile::test6c(), Profile::test6d()]
        {
            assert_close(profile.pose(profile.duration()).psi, FRAC_PI_2, 1e-14);
        }
        // Test 6b turns on a radius of 0.5/0.35 m.
        assert_eq!(Profile::test6b().motion(12.0).v, 0.5);

        let spin = Profile::test7();
        assert_close(spin.duration(), 1.0 + 1.0 + t4.t_turn() + 1.0 + 1.0, 1e-12);
        for k in 0..=100 {
            let t = spin.duration() * k as f64 / 100.0;
            assert_eq!(spin.motion(t).v, 0.0);
            let p = spin.pose(t);
            assert_eq!((p.x, p.y), (0.0, 0.0));
        }
        assert_close(spin.pose(spin.duration()).psi, FRAC_PI_2, 1e-14);

        // A negative angle turns right by the same amount.
        let right = TurnTest { turn_angle: -FRAC_PI_2, ..t4 }.profile().unwrap();
        let (l, r) = (Profile::test4().pose(30.0), right.pose(30.0));
        assert_pose(r, Pose { x: l.x, y: -l.y, psi: -l.psi }, 1e-12);
    }
}
