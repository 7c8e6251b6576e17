//! The nine-phase turn of ch. 5 test 4 (table 5.1), its variants 6a–6d and
//! the spin in place of test 7: [`TurnTest`].
//!
//! Where the seed leaves numbers out:
//!
//! - Test 4 turns by 90°: the thesis gives no phase durations, so the turn
//!   is set by its angle and the constant-`ω` phase lasts
//!   `angle/ω_max − ω_max/ω'` (3.488 s). The cruise phases last 4.5 s, so the
//!   whole test (24.5 s) fits the 0–25 s axis of fig. 5.4b. Tests 6a–6d keep
//!   the 90° turn ("the other three parameters are equal to test 4"), and so
//!   does the spin of test 7.
//! - The thesis's turns are trapezoidal (`j_max = j_omega_max = 0`). The
//!   jerk limits give the third-degree ramps of ch. 8.2 to this turn as well
//!   ([`StraightTest`](super::StraightTest)'s ramp for `v`, the same shape for
//!   `ω`), with the angle still exact: each `ω` ramp is symmetric in time and
//!   turns `ω_max T/2`, `T` its duration, so phase 5 lasts `|turn_angle|/ω_max
//!   − T`.

use std::f64::consts::FRAC_PI_2;

use serde::{Deserialize, Serialize};

use crate::trajectory::builder::{ramp_duration, turn_hold, Builder};
use crate::trajectory::profile::Profile;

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
/// With `j_max > 0` (`j_omega_max > 0`) the `v` (`ω`) ramps are
/// jerk-limited, three constant-jerk phases each (two when the acceleration
/// peaks below its limit), and the accelerations are continuous.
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
    /// Longitudinal jerk limit `|v''|` [m/s³]; `0.0` means trapezoidal.
    pub j_max: f64,
    /// Yaw jerk limit `|ω''|` [rad/s³]; `0.0` means trapezoidal.
    pub j_omega_max: f64,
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
        j_max: 0.0,
        j_omega_max: 0.0,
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

    /// Duration of the constant turn (phase 5), `|turn_angle|/ω_max − T`
    /// \[s\], `T` the duration of an `ω` ramp (`ω_max/alpha_max` without a
    /// jerk limit): the two ramps turn by [`Self::ramps_turn`].
    pub fn t_turn(&self) -> f64 {
        turn_hold(self.turn_angle, self.omega_max, self.alpha_max, self.j_omega_max)
    }

    /// What the two `ω` ramps alone turn, `ω_max T` \[rad\]: `ω_max²/alpha_max`
    /// without a jerk limit, `ω_max (ω_max/alpha_max + alpha_max/j_omega_max)`
    /// with one (`2 ω_max sqrt(ω_max/j_omega_max)` when `ω'` peaks below
    /// `alpha_max`).
    pub fn ramps_turn(&self) -> f64 {
        self.omega_max * ramp_duration(self.omega_max, self.alpha_max, self.j_omega_max)
    }

    /// Checks that `a_max`, `omega_max`, `alpha_max` are finite and `> 0`,
    /// `v_max`, `j_max`, `j_omega_max`, `t_rest`, `t_cruise` finite and `>=
    /// 0`, and `|turn_angle| >=` [`Self::ramps_turn`]; the error names the
    /// first bad parameter.
    pub fn validate(&self) -> Result<(), String> {
        crate::non_negative("v_max", self.v_max)?;
        crate::positive("a_max", self.a_max)?;
        crate::positive("omega_max", self.omega_max)?;
        crate::positive("alpha_max", self.alpha_max)?;
        crate::non_negative("j_max", self.j_max)?;
        crate::non_negative("j_omega_max", self.j_omega_max)?;
        crate::non_negative("t_rest", self.t_rest)?;
        crate::non_negative("t_cruise", self.t_cruise)?;
        let ramps = self.ramps_turn();
        crate::require(
            self.turn_angle.abs() >= ramps,
            "turn_angle",
            self.turn_angle,
            &format!("at least what the two omega ramps turn, {ramps} rad, in magnitude"),
        )
    }

    /// The profile, after [`Self::validate`].
    pub fn profile(&self) -> Result<Profile, String> {
        self.validate()?;
        let mut b = Builder::default();
        b.hold(self.t_rest);
        b.ramp_v(self.v_max, self.a_max, self.j_max);
        b.hold(self.t_cruise);
        let omega = self.omega_max.copysign(self.turn_angle);
        b.corner(self.turn_angle, omega, self.alpha_max, self.j_omega_max);
        b.hold(self.t_cruise);
        b.ramp_v(0.0, self.a_max, self.j_max);
        b.hold(self.t_rest);
        b.finish()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::Pose;
    use crate::testing::assert_close;
    use crate::trajectory::profile::Phase;
    use crate::trajectory::testing::{assert_pose, integral};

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

    #[test]
    fn without_jerk_limits_test_4_is_the_trapezoid_phase_by_phase() {
        // Test 4 built by hand from table 5.1's limits, the pre-jerk formulas.
        let ph =
            |duration, v_dot, omega_dot| Phase { duration, v_dot, omega_dot, ..Phase::default() };
        let hand = Profile::new(
            Pose::default(),
            vec![
                ph(1.0, 0.0, 0.0),
                ph(1.0 / 0.25, 0.25, 0.0),
                ph(4.5, 0.0, 0.0),
                ph(0.35 / 0.35, 0.0, 0.35),
                ph((FRAC_PI_2 / 0.35).abs() - 0.35 / 0.35, 0.0, 0.0),
                ph(0.35 / 0.35, 0.0, -0.35),
                ph(4.5, 0.0, 0.0),
                ph(1.0 / 0.25, -0.25, 0.0),
                ph(1.0, 0.0, 0.0),
            ],
        )
        .unwrap();
        let zero = TurnTest { j_max: 0.0, j_omega_max: 0.0, ..TurnTest::TEST4 };
        assert_eq!(zero.profile().unwrap(), hand);
    }

    #[test]
    fn jerk_limited_turn_is_continuous_bounded_and_turns_the_same_angle() {
        // v: Δv = 1 >= a²/j = 0.25, a ramp of 1/0.25 + 0.25/0.25 = 5 s.
        // ω: j = 0.7 reaches alpha_max (ramp 1 + 0.5 s); j = 0.2 does not
        // (0.35 < 0.35²/0.2): ramp 2 sqrt(0.35/0.2) s, peak sqrt(0.35 0.2).
        let t4 = TurnTest::TEST4;
        for (j_omega, t_w, alpha_top) in
            [(0.7, 1.5, 0.35), (0.2, 2.0 * (0.35f64 / 0.2).sqrt(), (0.35f64 * 0.2).sqrt())]
        {
            let p = TurnTest { j_max: 0.25, j_omega_max: j_omega, ..t4 };
            let profile = p.profile().unwrap();
            // The ramps turn 0.35 t_w together; the constant turn the rest.
            assert_close(p.ramps_turn(), 0.35 * t_w, 1e-15);
            assert_close(p.t_turn(), FRAC_PI_2 / 0.35 - t_w, 1e-14);
            let duration = 2.0 * (1.0 + 5.0 + 4.5) + FRAC_PI_2 / 0.35 + t_w;
            assert_close(profile.duration(), duration, 1e-12);

            let dt = 1e-3;
            let n = (profile.duration() / dt) as usize + 1;
            let samples: Vec<_> = (0..=n).map(|k| profile.motion(k as f64 * dt)).collect();
            for w in samples.windows(2) {
                let (dv, dw) = (w[1].v_dot - w[0].v_dot, w[1].omega_dot - w[0].omega_dot);
                assert!(dv.abs() <= 0.25 * dt * (1.0 + 1e-9), "{j_omega}: v_dot jumps {dv}");
                assert!(dw.abs() <= j_omega * dt * (1.0 + 1e-9), "{j_omega}: omega_dot jumps {dw}");
            }
            let top = |f: fn(&crate::kinematics::Motion) -> f64| {
                samples.iter().map(f).fold(0.0, |m: f64, x| m.max(x.abs()))
            };
            assert_close(top(|m| m.v_dot), 0.25, 1e-12);
            assert!((top(|m| m.omega_dot) - alpha_top).abs() < j_omega * dt, "{j_omega}");
            assert_close(top(|m| m.v), 1.0, 1e-12);
            assert_close(top(|m| m.omega), 0.35, 1e-12);

            let turned = integral(&profile, 1e-3, |m| m.omega);
            assert_close(turned, FRAC_PI_2, 1e-6);
            assert_close(profile.pose(profile.duration()).psi, FRAC_PI_2, 1e-14);
        }
        // The ramps alone may not exceed the turn: 0.35 rad/s ramps at
        // j = 0.01 turn 2 0.35 sqrt(35) > π/2.
        let slow = TurnTest { j_omega_max: 0.01, ..t4 };
        assert!(slow.profile().unwrap_err().starts_with("turn_angle"));
        for name in ["j_max", "j_omega_max"] {
            for bad in [-1.0, f64::NAN] {
                let mut p = t4;
                *(if name == "j_max" { &mut p.j_max } else { &mut p.j_omega_max }) = bad;
                assert!(p.profile().unwrap_err().starts_with(name), "{name} = {bad}");
            }
        }
    }
}
