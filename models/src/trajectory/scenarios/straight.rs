//! The straight runs of ch. 5 tests 2–3 and the jerk-limited third-degree
//! profile of ch. 8.2 (fig. 8.1): [`StraightTest`].
//!
//! Where the seed leaves numbers out:
//!
//! - Test 2 and 3 ramp in 0.4 s and 4 s, so they cover 0.64 m and 10 m. The
//!   thesis reports a final `q_1 = 1.8 m` for both, which no cruise duration
//!   reconciles with test 3 (its ramps alone cover 4 m); the stated
//!   parameters are kept.
//! - The third-degree profile has no numbers in the seed: it is test 3 with
//!   `j_max = 0.25 m/s³`, reaching `a_max` after `a_max/j_max = 1 s`, so the
//!   acceleration is a trapezoid and not a "bang-bang" triangle (ch. 5).

use serde::{Deserialize, Serialize};

use crate::trajectory::builder::Builder;
use crate::trajectory::profile::Profile;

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
}
