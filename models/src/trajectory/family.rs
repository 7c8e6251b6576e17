//! The nine-phase family of the `Trajectory` unit (thesis ch. 5, test 4,
//! table 5.1) and its motor-speed reference step (ch. 7.4).
//!
//! The nine phases are: rest `t_rest`; `v` ramps to `v_max` at `a_max`;
//! cruise `t_cruise`; `ω` ramps to `±ω_max` at `alpha_max`; a constant turn;
//! `ω` ramps back; cruise `t_cruise`; `v` ramps to 0; rest `t_rest`: a
//! [`TurnTest`]. Tests 2 and 3 fit the family only with a zero turn, which
//! `TurnTest` refuses (it requires `|turn_angle|` at least what the two `ω`
//! ramps alone turn, `ω_max²/alpha_max` without a jerk limit): with
//! `turn_angle = 0`
//! [`nine_phase_profile`] builds the straight run of [`StraightTest`]
//! instead, whose single cruise lasts `2 t_cruise` (the two cruise phases
//! merge), so test 2's and 3's 6 s cruise is `t_cruise = 3`. With
//! `turn_angle = 0` and `v_max = 0` the robot rests for `2 (t_rest +
//! t_cruise)` (test 1). A nonzero turn smaller than the ramps' is refused.
//!
//! `j_max` and `j_omega_max` > 0 make the `v` and `ω` ramps jerk-limited,
//! the third-degree ramps of ch. 8.2 (the straight run's `v` ramps too); 0
//! keeps the thesis's trapezoids.

use serde::{Deserialize, Serialize};

use super::profile::{Phase, Profile};
use super::scenarios::{StraightTest, TurnTest};

/// The profile of the nine-phase family for `test`; `turn_angle = 0` is the
/// straight run (see the module doc). The error names the parameter.
pub fn nine_phase_profile(test: &TurnTest) -> Result<Profile, String> {
    if test.turn_angle != 0.0 {
        return test.profile();
    }
    // TurnTest's checks of every other parameter: it checks the turn last,
    // and the ramps' own angle always passes.
    TurnTest { turn_angle: test.ramps_turn(), ..*test }.validate()?;
    if test.v_max > 0.0 {
        StraightTest {
            v_max: test.v_max,
            a_max: test.a_max,
            j_max: test.j_max,
            t_rest: test.t_rest,
            t_cruise: 2.0 * test.t_cruise,
        }
        .profile()
    } else {
        let rest = Phase { duration: 2.0 * (test.t_rest + test.t_cruise), ..Default::default() };
        Profile::new(Default::default(), vec![rest])
    }
}

/// A step of the motor-speed references, the speed loop's test signal of
/// ch. 7.4 (fig. 7.6): `size` \[rad/s\] from `time` \[s\] on; `size = 0` is
/// none.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct ReferenceStep {
    /// Step instant `step_time` \[s\].
    pub time: f64,
    /// Step size `step_size` \[rad/s\].
    pub size: f64,
}

impl ReferenceStep {
    /// The step's value at `t`: `size` from `time` on, the instant itself
    /// included to a relative 1e-9 (so a step at a sample instant `k Ts`
    /// is taken there whatever rounding `t` carries).
    pub fn at(&self, t: f64) -> f64 {
        if t >= self.time - 1e-9 * self.time.abs().max(1.0) {
            self.size
        } else {
            0.0
        }
    }

    /// Checks that `time` and `size` are finite; the error names the first
    /// bad one by the unit's parameter name.
    pub fn validate(&self) -> Result<(), String> {
        super::finite("step_time", self.time)?;
        super::finite("step_size", self.size)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn thesis_tests_are_members_of_the_family() {
        let t4 = TurnTest::TEST4;
        let straight = |v_max| TurnTest { turn_angle: 0.0, v_max, t_cruise: 3.0, ..t4 };
        let cases = [
            (t4, Profile::test4()),
            (TurnTest::TEST6A, Profile::test6a()),
            (TurnTest::TEST6B, Profile::test6b()),
            (TurnTest::TEST6C, Profile::test6c()),
            (TurnTest::TEST6D, Profile::test6d()),
            (TurnTest::TEST7, Profile::test7()),
            (straight(0.1), Profile::test2()),
            (straight(1.0), Profile::test3()),
        ];
        for (test, expected) in cases {
            assert_eq!(nine_phase_profile(&test), Ok(expected), "{test:?}");
        }
        // Test 1: no turn, no speed, at rest throughout.
        let rest = nine_phase_profile(&TurnTest { turn_angle: 0.0, v_max: 0.0, ..t4 }).unwrap();
        assert_eq!(rest.duration(), 2.0 * (1.0 + 4.5));
        assert_eq!(rest.motion(5.0).v, 0.0);
        // A straight run still checks the turn's limits.
        let bad = TurnTest { turn_angle: 0.0, alpha_max: 0.0, ..t4 };
        assert!(nine_phase_profile(&bad).unwrap_err().starts_with("alpha_max"));
    }

    #[test]
    fn the_step_is_taken_at_its_instant_despite_rounding() {
        let step = ReferenceStep { time: 6.05, size: 10.0 };
        assert_eq!(step.at(6.05 - 1e-6), 0.0);
        assert_eq!(step.at(6.05 - 1e-12), 10.0);
        assert_eq!(ReferenceStep::default().at(1.0), 0.0);
        let nan = ReferenceStep { size: f64::NAN, ..step };
        assert_eq!(nan.validate().unwrap_err(), "step_size must be finite, got NaN");
    }
}
