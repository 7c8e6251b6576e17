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
//! The scenario types are one module each: [`StraightTest`] (`straight.rs`),
//! [`TurnTest`] (`turn.rs`) and [`Lap`] (`lap.rs`), each with the choices it
//! makes where the seed leaves numbers out. One choice is common to them:
//! rest phases last 1 s (tests 2–4 start and end with "no motion").

mod lap;
mod straight;
mod turn;

use super::profile::Profile;

pub use lap::Lap;
pub use straight::StraightTest;
pub use turn::TurnTest;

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
