//! Reference motions: piecewise-polynomial profiles of the longitudinal speed
//! `v` and the yaw rate `ω`, and the nominal pose they drive (thesis ch. 5
//! tests 2–7, ch. 6.3, ch. 8.2).
//!
//! The robot has two degrees of mobility, so a trajectory is fixed by the
//! time evolution of two velocities; the thesis chooses `v` and `ω` of the
//! logic centre (ch. 5) and this module does the same. The wheel references
//! follow from [`crate::kinematics::DriveGeometry`] (eq. 5.1).
//!
//! # Phases
//!
//! A [`Profile`] is a list of [`Phase`]s. Within a phase of duration `T`, with
//! `τ ∈ [0, T]` the time since its start and `v0`, `ω0` the values it starts
//! from,
//!
//! ```text
//! v'(τ) = v_dot + v_jerk τ            ω'(τ) = omega_dot + omega_jerk τ
//! v(τ)  = v0 + v_dot τ + v_jerk τ²/2  ω(τ)  = ω0 + omega_dot τ + omega_jerk τ²/2
//! ```
//!
//! - Trapezoidal profiles (ch. 5) have zero jerks: `v` and `ω` are piecewise
//!   linear and their accelerations step between phases.
//! - The third-degree profile (ch. 8.2, the "2-1-2 profile" of tests 2–3)
//!   has constant-jerk phases: `v` is piecewise quadratic, its acceleration is
//!   continuous with a trapezoidal shape, and the distance is cubic in time.
//!
//! `v` and `ω` are continuous by construction: each phase starts where the
//! previous one ended. A profile starts at rest at its start pose; after the
//! last phase `v` and `ω` are held (accelerations zero). At a boundary the
//! accelerations are those of the phase that starts there.
//!
//! # Evaluation
//!
//! The start time, `v0`, `ω0` and pose of every phase are computed once, in
//! [`Profile::new`]. [`Profile::motion`] and [`Profile::pose`] find the phase
//! by a binary search over the start times and evaluate it in closed form or
//! by one quadrature panel: no allocation, and a cost independent of the
//! profile's length.
//!
//! # Pose (eq. 5.2)
//!
//! The heading is exact: `psi(τ) = psi0 + ω0 τ + omega_dot τ²/2 +
//! omega_jerk τ³/6`. The position is exact where the phase's path is a
//! circular arc, i.e. its curvature `ω/v` is constant: `ω ≡ 0` (a straight
//! line, whatever `v` does), `v ≡ 0` (a spin in place), or `v` and `ω` both
//! constant; [`Pose::along_arc`] then gives it from the distance and the turn.
//!
//! Elsewhere — an `ω` ramp at constant `v` (a clothoid) or `v` and `ω`
//! changing together — `x + i y = ∫ v(τ) e^{i psi(τ)} dτ` is a Fresnel-type
//! integral. It is computed by composite 8-point Gauss–Legendre quadrature on
//! panels of length `h` with
//!
//! ```text
//! |ω|max h <= 1/3,   |ω'|max h²/2 <= 1/3,   |omega_jerk| h³/6 <= 1/3
//! ```
//!
//! so that the heading departs from its value at the panel's start by at most
//! 1 rad. The rule is exact for polynomials of degree 15; for an oscillation
//! of 1 rad per panel its relative error is about 1e-23, far below rounding,
//! so the pose is as accurate as `f64` allows (the tests check it
//! against a fine Runge–Kutta reference at 1e-9 m). The pose at every panel
//! boundary is stored, so a sample costs one panel, eight `sin_cos`, however
//! long the phase (the storage is one pose per third of a radian turned).
//!
//! # Scenarios (thesis ch. 5, 6.3, 8.2)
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

use crate::kinematics::Pose;

/// Reference motion of the logic centre at one instant: the inputs of the
/// inverse dynamics.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Motion {
    /// Longitudinal speed `v` [m/s].
    pub v: f64,
    /// Longitudinal acceleration `v'` [m/s²].
    pub v_dot: f64,
    /// Yaw rate `ω = psi'` [rad/s], counter-clockwise.
    pub omega: f64,
    /// Yaw acceleration `ω'` [rad/s²].
    pub omega_dot: f64,
}

/// One phase of a profile: a duration with constant jerks (see the module
/// doc). The default is a phase of zero length with everything zero, so
/// `Phase { duration: 2.0, ..Default::default() }` holds `v` and `ω` for 2 s.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Phase {
    /// Duration `T` \[s\].
    pub duration: f64,
    /// Longitudinal acceleration at the phase's start [m/s²]; constant when
    /// `v_jerk = 0`.
    pub v_dot: f64,
    /// Yaw acceleration at the phase's start [rad/s²]; constant when
    /// `omega_jerk = 0`.
    pub omega_dot: f64,
    /// Longitudinal jerk `v''` [m/s³].
    pub v_jerk: f64,
    /// Yaw jerk `ω''` [rad/s³].
    pub omega_jerk: f64,
}

impl Phase {
    /// Checks that `duration` is finite and `>= 0` and the accelerations and
    /// jerks are finite; the error names the first bad field.
    pub fn validate(&self) -> Result<(), String> {
        crate::non_negative("duration", self.duration)?;
        finite("v_dot", self.v_dot)?;
        finite("omega_dot", self.omega_dot)?;
        finite("v_jerk", self.v_jerk)?;
        finite("omega_jerk", self.omega_jerk)
    }
}

fn finite(name: &str, value: f64) -> Result<(), String> {
    crate::require(value.is_finite(), name, value, "finite")
}

/// A reference trajectory: phases from a start pose, with the state at every
/// phase start precomputed. Serialises as its start pose and phases (as
/// `start` and `phases`); deserialising validates them like [`Profile::new`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "ProfileSpec", into = "ProfileSpec")]
pub struct Profile {
    start: Pose,
    phases: Vec<Phase>,
    /// One per phase, then the hold after the end (infinite duration).
    segments: Vec<Segment>,
}

/// The serialised form of a [`Profile`].
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
struct ProfileSpec {
    start: Pose,
    phases: Vec<Phase>,
}

impl TryFrom<ProfileSpec> for Profile {
    type Error = String;

    fn try_from(spec: ProfileSpec) -> Result<Self, String> {
        Self::new(spec.start, spec.phases)
    }
}

impl From<Profile> for ProfileSpec {
    fn from(profile: Profile) -> Self {
        Self { start: profile.start, phases: profile.phases }
    }
}

impl Profile {
    /// A profile that starts at rest at `start` and runs `phases` in order.
    /// Fails when a phase or the start pose has a bad value; the error names
    /// it (`phases[2].duration …`, `start.psi …`).
    pub fn new(start: Pose, phases: Vec<Phase>) -> Result<Self, String> {
        finite("start.x", start.x)?;
        finite("start.y", start.y)?;
        finite("start.psi", start.psi)?;
        for (i, phase) in phases.iter().enumerate() {
            phase.validate().map_err(|e| format!("phases[{i}].{e}"))?;
        }

        let hold = Phase { duration: f64::INFINITY, ..Default::default() };
        let mut segments = Vec::with_capacity(phases.len() + 1);
        let (mut t0, mut v0, mut omega0, mut pose0) = (0.0, 0.0, 0.0, start);
        for &phase in phases.iter().chain([&hold]) {
            let segment = Segment::new(t0, v0, omega0, pose0, phase);
            if phase.duration.is_finite() {
                let end = segment.motion(phase.duration);
                (v0, omega0) = (end.v, end.omega);
                pose0 = segment.pose(phase.duration);
                t0 += phase.duration;
            }
            segments.push(segment);
        }
        Ok(Self { start, phases, segments })
    }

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

    /// Reads a profile from TOML: an optional `start = { x, y, psi }` (default
    /// the origin) and `[[phases]]` tables with the fields of [`Phase`], each
    /// defaulting to 0. Unknown keys, wrong types and bad values (see
    /// [`Self::new`]) are errors that name them.
    pub fn from_toml(text: &str) -> Result<Self, String> {
        toml::from_str(text).map_err(|e| format!("profile TOML: {e}"))
    }

    /// The profile as TOML, in the form [`Self::from_toml`] reads.
    pub fn to_toml(&self) -> String {
        toml::to_string(self).expect("a pose and tables of numbers always serialise to TOML")
    }

    /// The start pose.
    pub fn start(&self) -> Pose {
        self.start
    }

    /// The phases, in order.
    pub fn phases(&self) -> &[Phase] {
        &self.phases
    }

    /// Total duration of the phases \[s\].
    pub fn duration(&self) -> f64 {
        self.segments.last().map_or(0.0, |s| s.t0)
    }

    /// The reference motion at time `t` \[s\]: at rest before `t = 0`, held
    /// after the end.
    #[inline]
    pub fn motion(&self, t: f64) -> Motion {
        let (segment, tau) = self.locate(t);
        segment.motion(tau)
    }

    /// The nominal pose at time `t` \[s\] (eq. 5.2; see the module doc for its
    /// accuracy): the start pose before `t = 0`.
    #[inline]
    pub fn pose(&self, t: f64) -> Pose {
        let (segment, tau) = self.locate(t);
        segment.pose(tau)
    }

    /// The segment running at `t` and the time `τ` since its start. At a
    /// boundary, the phase that starts there (zero-length phases are never
    /// chosen).
    #[inline]
    fn locate(&self, t: f64) -> (&Segment, f64) {
        let k = self.segments.partition_point(|s| s.t0 <= t).saturating_sub(1);
        let segment = &self.segments[k];
        (segment, (t - segment.t0).clamp(0.0, segment.phase.duration))
    }
}

/// A scenario's profile from parameters that are valid by construction.
fn thesis(profile: Result<Profile, String>) -> Profile {
    profile.expect("the thesis scenarios have valid parameters")
}

/// A phase with its start state, ready to evaluate.
#[derive(Debug, Clone, PartialEq)]
struct Segment {
    /// Start time \[s\].
    t0: f64,
    phase: Phase,
    /// `v` [m/s] and `ω` [rad/s] at the start.
    v0: f64,
    omega0: f64,
    pose0: Pose,
    /// Quadrature panel length \[s\] (see the module doc); unused on an arc.
    panel: f64,
    /// Poses at `τ = k panel`, `k = 0, 1, …`; empty when the path is an arc.
    checkpoints: Vec<Pose>,
}

impl Segment {
    fn new(t0: f64, v0: f64, omega0: f64, pose0: Pose, phase: Phase) -> Self {
        let mut segment =
            Self { t0, phase, v0, omega0, pose0, panel: 0.0, checkpoints: Vec::new() };
        if !segment.is_arc() {
            let panels = segment.panels(phase.duration);
            let panel = phase.duration / panels as f64;
            let mut pose = pose0;
            segment.checkpoints.reserve_exact(panels);
            segment.checkpoints.push(pose);
            for k in 1..panels {
                pose = segment.integrate(pose, (k - 1) as f64 * panel, k as f64 * panel);
                segment.checkpoints.push(pose);
            }
            segment.panel = panel;
        }
        segment
    }

    /// Whether the path over the phase is a circular arc (straight line and
    /// spin in place included): `ω ≡ 0`, `v ≡ 0`, or both constant.
    fn is_arc(&self) -> bool {
        let p = &self.phase;
        let v_constant = p.v_dot == 0.0 && p.v_jerk == 0.0;
        let omega_constant = p.omega_dot == 0.0 && p.omega_jerk == 0.0;
        p.duration == 0.0
            || (omega_constant && (self.omega0 == 0.0 || v_constant))
            || (v_constant && self.v0 == 0.0)
    }

    /// The number of panels over `[0, duration]` that meets the bounds of the
    /// module doc, each term at most 1/3.
    fn panels(&self, duration: f64) -> usize {
        let p = &self.phase;
        let jerk = p.omega_jerk.abs();
        let max_accel = p.omega_dot.abs() + jerk * duration;
        let max_rate = self.omega0.abs() + duration * (p.omega_dot.abs() + 0.5 * jerk * duration);
        let n = (3.0 * max_rate * duration)
            .max(duration * (1.5 * max_accel).sqrt())
            .max(duration * (0.5 * jerk).cbrt());
        (n.ceil() as usize).max(1)
    }

    #[inline]
    fn motion(&self, tau: f64) -> Motion {
        let p = &self.phase;
        Motion {
            v: self.v0 + tau * (p.v_dot + 0.5 * tau * p.v_jerk),
            v_dot: p.v_dot + tau * p.v_jerk,
            omega: self.omega0 + tau * (p.omega_dot + 0.5 * tau * p.omega_jerk),
            omega_dot: p.omega_dot + tau * p.omega_jerk,
        }
    }

    /// Distance driven since the start \[m\].
    #[inline]
    fn distance(&self, tau: f64) -> f64 {
        let p = &self.phase;
        tau * (self.v0 + tau * (p.v_dot / 2.0 + tau * p.v_jerk / 6.0))
    }

    /// Heading turned since the start \[rad\].
    #[inline]
    fn turn(&self, tau: f64) -> f64 {
        let p = &self.phase;
        tau * (self.omega0 + tau * (p.omega_dot / 2.0 + tau * p.omega_jerk / 6.0))
    }

    #[inline]
    fn pose(&self, tau: f64) -> Pose {
        if self.checkpoints.is_empty() {
            self.pose0.along_arc(self.distance(tau), self.turn(tau))
        } else {
            let k = ((tau / self.panel) as usize).min(self.checkpoints.len() - 1);
            self.integrate(self.checkpoints[k], k as f64 * self.panel, tau)
        }
    }

    /// The pose at `τ = b` from the pose `from` at `τ = a`, by one panel of
    /// 8-point Gauss–Legendre quadrature of eq. 5.2; the heading is exact.
    #[inline]
    fn integrate(&self, from: Pose, a: f64, b: f64) -> Pose {
        let half = 0.5 * (b - a);
        let mid = a + half;
        let (mut sx, mut sy) = (0.0, 0.0);
        for (node, weight) in GAUSS_LEGENDRE_8 {
            for tau in [mid - half * node, mid + half * node] {
                let (sin, cos) = (self.pose0.psi + self.turn(tau)).sin_cos();
                let v = weight * self.motion(tau).v;
                sx += v * cos;
                sy += v * sin;
            }
        }
        Pose { x: from.x + half * sx, y: from.y + half * sy, psi: self.pose0.psi + self.turn(b) }
    }
}

/// Positive nodes and their weights of the 8-point Gauss–Legendre rule on
/// `[−1, 1]`; the rule uses each node with both signs.
const GAUSS_LEGENDRE_8: [(f64, f64); 4] = [
    (0.183_434_642_495_649_8, 0.362_683_783_378_362),
    (0.525_532_409_916_329, 0.313_706_645_877_887_3),
    (0.796_666_477_413_626_7, 0.222_381_034_453_374_5),
    (0.960_289_856_497_536_2, 0.101_228_536_290_376_3),
];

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

/// Duration of the constant-`ω` part of a turn by `angle` at peak yaw rate
/// `omega` with ramps at `alpha`: `|angle/omega| − |omega|/alpha` \[s\].
fn turn_hold(angle: f64, omega: f64, alpha: f64) -> f64 {
    (angle / omega).abs() - omega.abs() / alpha
}

/// Appends phases while tracking the nominal `v` and `ω` they reach.
#[derive(Default)]
struct Builder {
    phases: Vec<Phase>,
    v: f64,
    omega: f64,
}

impl Builder {
    /// Appends `phase` unless it is empty.
    fn push(&mut self, phase: Phase) {
        if phase.duration > 0.0 {
            self.phases.push(phase);
        }
    }

    /// Holds `v` and `ω` for `duration` \[s\].
    fn hold(&mut self, duration: f64) {
        self.push(Phase { duration, ..Default::default() });
    }

    /// Ramps `v` to `to` at `a_max`, jerk-limited by `j_max` when `> 0`.
    fn ramp_v(&mut self, to: f64, a_max: f64, j_max: f64) {
        for (duration, v_dot, v_jerk) in ramp(to - self.v, a_max, j_max) {
            self.push(Phase { duration, v_dot, v_jerk, ..Default::default() });
        }
        self.v = to;
    }

    /// Ramps `ω` to `to` at `alpha_max`.
    fn ramp_omega(&mut self, to: f64, alpha_max: f64) {
        for (duration, omega_dot, _) in ramp(to - self.omega, alpha_max, 0.0) {
            self.push(Phase { duration, omega_dot, ..Default::default() });
        }
        self.omega = to;
    }

    /// A turn by `angle` \[rad\] from `ω = 0`: ramp to `omega` (same sign),
    /// hold, ramp back to 0, all at `alpha_max`, at the current `v`.
    fn corner(&mut self, angle: f64, omega: f64, alpha_max: f64) {
        self.ramp_omega(omega, alpha_max);
        // Rounding may leave −1 ulp where the ramps fill the whole angle.
        self.hold(turn_hold(angle, omega, alpha_max).max(0.0));
        self.ramp_omega(0.0, alpha_max);
    }

    /// A straight of `length` \[m\] from the current `v` to `to`, peaking at
    /// `v_max` or lower when too short; needs `|to² − v²| <= 2 a_max length`.
    fn straight(&mut self, length: f64, to: f64, v_max: f64, a_max: f64) {
        let from = self.v;
        let ends = from * from + to * to;
        let peak = v_max.min(((ends + 2.0 * a_max * length) / 2.0).sqrt());
        let ramps = (2.0 * peak * peak - ends) / (2.0 * a_max);
        self.ramp_v(peak, a_max, 0.0);
        self.hold(((length - ramps) / peak).max(0.0));
        self.ramp_v(to, a_max, 0.0);
    }

    fn finish(self) -> Result<Profile, String> {
        Profile::new(Pose::default(), self.phases)
    }
}

/// Pieces `(duration, acceleration at start, jerk)` of a change of speed by
/// `delta` with `|acceleration| <= a_max` and, when `j_max > 0`,
/// `|jerk| <= j_max` (the ramp of [`StraightTest`]).
fn ramp(delta: f64, a_max: f64, j_max: f64) -> Vec<(f64, f64, f64)> {
    let (s, d) = (delta.signum(), delta.abs());
    if j_max <= 0.0 {
        vec![(d / a_max, s * a_max, 0.0)]
    } else if d >= a_max * a_max / j_max {
        let t_j = a_max / j_max;
        vec![(t_j, 0.0, s * j_max), (d / a_max - t_j, s * a_max, 0.0), (t_j, s * a_max, -s * j_max)]
    } else {
        let a_peak = (d * j_max).sqrt();
        let t_j = a_peak / j_max;
        vec![(t_j, 0.0, s * j_max), (t_j, s * a_peak, -s * j_max)]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::assert_close;

    fn assert_pose(actual: Pose, expected: Pose, tol: f64) {
        assert_close(actual.x, expected.x, tol);
        assert_close(actual.y, expected.y, tol);
        assert_close(actual.psi, expected.psi, tol);
    }

    /// Every named scenario, with the lap's two other shapes.
    fn scenarios() -> Vec<(&'static str, Profile)> {
        vec![
            ("test2", Profile::test2()),
            ("test3", Profile::test3()),
            ("test4", Profile::test4()),
            ("test6a", Profile::test6a()),
            ("test6b", Profile::test6b()),
            ("test6c", Profile::test6c()),
            ("test6d", Profile::test6d()),
            ("test7", Profile::test7()),
            ("jerk_limited", Profile::jerk_limited()),
            ("lap", Profile::lap()),
            ("stadium", stadium()),
            ("slow_corners", slow_corners()),
        ]
    }

    fn stadium() -> Profile {
        Lap { width: 0.0, ..Default::default() }.profile().unwrap()
    }

    /// Corners of 0.5 m: `ω_max` holds the corner speed to 0.175 m/s.
    fn slow_corners() -> Profile {
        Lap { radius: 0.5, ..Default::default() }.profile().unwrap()
    }

    /// Phase start times after the first, and the end.
    fn boundaries(profile: &Profile) -> Vec<f64> {
        profile
            .phases()
            .iter()
            .scan(0.0, |t, p| {
                *t += p.duration;
                Some(*t)
            })
            .collect()
    }

    /// `∫ f(motion) dt` over the profile by the trapezoidal rule with `dt`.
    fn integral(profile: &Profile, dt: f64, f: impl Fn(Motion) -> f64) -> f64 {
        let n = (profile.duration() / dt).ceil() as usize;
        let h = profile.duration() / n as f64;
        (0..n)
            .map(|k| {
                let t = k as f64 * h;
                0.5 * h * (f(profile.motion(t)) + f(profile.motion(t + h)))
            })
            .sum()
    }

    /// Eq. 5.2 by classical Runge–Kutta, `substeps` per phase, reading `v`
    /// and `ω` from `motion`: a reference independent of the quadrature.
    fn rk4(profile: &Profile, substeps: usize) -> Pose {
        let rates = |t: f64, psi: f64| {
            let m = profile.motion(t);
            [m.v * psi.cos(), m.v * psi.sin(), m.omega]
        };
        let mut q = profile.start();
        let mut t0 = 0.0;
        for phase in profile.phases() {
            let h = phase.duration / substeps as f64;
            for k in 0..substeps {
                let t = t0 + k as f64 * h;
                let k1 = rates(t, q.psi);
                let k2 = rates(t + h / 2.0, q.psi + h / 2.0 * k1[2]);
                let k3 = rates(t + h / 2.0, q.psi + h / 2.0 * k2[2]);
                let k4 = rates(t + h, q.psi + h * k3[2]);
                let step = |i: usize| h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
                q = Pose { x: q.x + step(0), y: q.y + step(1), psi: q.psi + step(2) };
            }
            t0 += phase.duration;
        }
        q
    }

    #[test]
    fn gauss_legendre_8_is_exact_to_degree_15_only() {
        let moment = |k: i32| -> f64 {
            GAUSS_LEGENDRE_8.iter().map(|&(x, w)| w * (x.powi(k) + (-x).powi(k))).sum()
        };
        for k in 0..=15 {
            let exact = if k % 2 == 0 { 2.0 / (k + 1) as f64 } else { 0.0 };
            assert_close(moment(k), exact, 1e-15);
        }
        assert!((moment(16) - 2.0 / 17.0).abs() > 1e-6);
    }

    #[test]
    fn v_omega_and_pose_are_continuous_at_every_boundary() {
        let eps = 1e-9;
        for (name, profile) in scenarios() {
            for t in boundaries(&profile) {
                let (before, after) = (profile.motion(t - eps), profile.motion(t));
                assert!((before.v - after.v).abs() < 1e-8, "{name} v at {t}");
                assert!((before.omega - after.omega).abs() < 1e-8, "{name} ω at {t}");
                let (p, q) = (profile.pose(t - eps), profile.pose(t));
                let jump = (p.x - q.x).hypot(p.y - q.y) + (p.psi - q.psi).abs();
                assert!(jump < 1e-8, "{name} pose at {t}: {jump:e}");
            }
        }
    }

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
    fn pure_arc_phase_lies_on_its_circle() {
        let profile = Profile::test4();
        let t_a = 1.0 + 4.0 + 4.5 + 1.0;
        let t_turn = TurnTest::TEST4.t_turn();
        let r = 1.0 / 0.35;
        let a = profile.pose(t_a);
        let (cx, cy) = (a.x - r * a.psi.sin(), a.y + r * a.psi.cos());
        for k in 0..=10 {
            let t = t_a + t_turn * k as f64 / 10.0;
            let p = profile.pose(t);
            let psi = a.psi + 0.35 * (t - t_a);
            assert_pose(p, Pose { x: cx + r * psi.sin(), y: cy - r * psi.cos(), psi }, 1e-12);
        }
    }

    #[test]
    fn pose_matches_a_fine_runge_kutta_reference() {
        // Simultaneous v and ω ramps with jerks: the general quadrature, on a
        // long clothoid-like phase too (20 s, 0 → 2 rad/s, 20 rad turned).
        let mixed = Profile::new(
            Pose { x: 1.0, y: 2.0, psi: -0.5 },
            vec![
                Phase { duration: 2.0, v_dot: 0.5, omega_dot: 0.3, v_jerk: -0.1, omega_jerk: 0.2 },
                Phase { duration: 20.0, omega_dot: 0.05, ..Default::default() },
                Phase {
                    duration: 1.5,
                    v_dot: -0.4,
                    omega_dot: -1.0,
                    v_jerk: 0.3,
                    omega_jerk: -0.5,
                },
            ],
        )
        .unwrap();
        let mut cases = scenarios();
        cases.push(("mixed", mixed));
        for (name, profile) in cases {
            let end = profile.pose(profile.duration());
            let reference = rk4(&profile, 4000);
            let err = (end.x - reference.x).hypot(end.y - reference.y);
            assert!(err < 1e-9, "{name}: {err:e}");
            assert_close(end.psi, reference.psi, 1e-10);
        }
    }

    #[test]
    fn pose_inside_a_general_phase_matches_runge_kutta() {
        // Half way through test 4's ω ramp, against RK4 on [0, t].
        let profile = Profile::test4();
        let t = 1.0 + 4.0 + 4.5 + 0.5;
        let head = Profile::new(
            Pose::default(),
            profile
                .phases()
                .iter()
                .scan(0.0, |t0, p| {
                    let d = p.duration.min(t - *t0).max(0.0);
                    *t0 += p.duration;
                    Some(Phase { duration: d, ..*p })
                })
                .collect(),
        )
        .unwrap();
        assert_close(head.duration(), t, 1e-12);
        let reference = rk4(&head, 4000);
        assert_pose(profile.pose(t), reference, 1e-10);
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

    #[test]
    fn outside_the_phases_the_profile_rests_or_holds() {
        let profile = Profile::test4();
        assert_eq!(profile.motion(-1.0), Motion::default());
        assert_eq!(profile.pose(-1.0), Pose::default());
        let end = profile.pose(profile.duration());
        assert_eq!(profile.pose(profile.duration() + 100.0), end);

        // Ending in motion, v and ω are held: the path continues on its arc.
        let moving = Profile::new(
            Pose::default(),
            vec![Phase { duration: 2.0, v_dot: 0.5, omega_dot: 0.1, ..Default::default() }],
        )
        .unwrap();
        let held = moving.motion(5.0);
        assert_eq!(held, Motion { v: 1.0, v_dot: 0.0, omega: 0.2, omega_dot: 0.0 });
        let expected = moving.pose(2.0).advance(1.0, 0.2, 3.0);
        assert_pose(moving.pose(5.0), expected, 1e-14);
    }

    #[test]
    fn zero_length_phases_are_skipped() {
        let profile = Profile::new(
            Pose::default(),
            vec![
                Phase { duration: 1.0, v_dot: 1.0, ..Default::default() },
                Phase { duration: 0.0, v_dot: 100.0, ..Default::default() },
                Phase { duration: 1.0, v_dot: -1.0, ..Default::default() },
            ],
        )
        .unwrap();
        assert_eq!(profile.motion(1.0).v_dot, -1.0);
        assert_eq!(profile.motion(1.0).v, 1.0);
        assert_close(profile.pose(2.0).x, 1.0, 1e-15);
    }

    #[test]
    fn validation_names_the_bad_field() {
        for p in [StraightTest::TEST2, StraightTest::TEST3, StraightTest::JERK_LIMITED] {
            assert_eq!(p.validate(), Ok(()));
        }
        for p in [
            TurnTest::TEST4,
            TurnTest::TEST6A,
            TurnTest::TEST6B,
            TurnTest::TEST6C,
            TurnTest::TEST6D,
            TurnTest::TEST7,
        ] {
            assert_eq!(p.validate(), Ok(()));
        }
        assert_eq!(Lap::default().validate(), Ok(()));

        let phases = vec![Phase::default(), Phase { duration: -1.0, ..Default::default() }];
        let err = Profile::new(Pose::default(), phases).unwrap_err();
        assert!(err.starts_with("phases[1].duration") && err.contains("-1"), "{err}");
        let nan_jerk = vec![Phase { duration: 1.0, v_jerk: f64::NAN, ..Default::default() }];
        let err = Profile::new(Pose::default(), nan_jerk).unwrap_err();
        assert!(err.starts_with("phases[0].v_jerk"), "{err}");
        let bad_start = Pose { psi: f64::INFINITY, ..Default::default() };
        assert!(Profile::new(bad_start, vec![]).unwrap_err().starts_with("start.psi"));

        // 10° is less than the 0.35²/0.35 = 0.35 rad the ramps alone turn.
        let small = TurnTest { turn_angle: 10f64.to_radians(), ..Default::default() };
        assert!(small.profile().unwrap_err().starts_with("turn_angle"));
        let bad_jerk = StraightTest { j_max: -1.0, ..Default::default() };
        assert!(bad_jerk.profile().unwrap_err().starts_with("j_max"));
        let bad_width = Lap { width: -2.0, ..Default::default() };
        assert!(bad_width.profile().unwrap_err().starts_with("width"));
    }

    #[test]
    fn toml_round_trip_defaults_and_errors() {
        let profile = Profile::test4();
        let text = profile.to_toml();
        assert_eq!(Profile::from_toml(&text), Ok(profile));

        let user = Profile::from_toml(
            "start = { psi = 0.5 }\n\
             [[phases]]\nduration = 2.0\nv_dot = 0.25\n\
             [[phases]]\nduration = 3.0\n",
        )
        .unwrap();
        assert_eq!(user.start(), Pose { x: 0.0, y: 0.0, psi: 0.5 });
        assert_eq!(user.phases()[0], Phase { duration: 2.0, v_dot: 0.25, ..Default::default() });
        assert_eq!(user.motion(4.0).v, 0.5);

        let typo = Profile::from_toml("[[phases]]\nduration = 1.0\nomega_dott = 1.0\n");
        assert!(typo.unwrap_err().contains("omega_dott"));
        let negative =
            Profile::from_toml("[[phases]]\nduration = 1.0\n[[phases]]\nduration = -2.0\n");
        let err = negative.unwrap_err();
        assert!(err.contains("phases[1].duration") && err.contains("-2"), "{err}");

        // The scenario parameters: missing keys keep the thesis values.
        let t6a: TurnTest = toml::from_str("omega_max = 0.05").unwrap();
        assert_eq!(t6a, TurnTest::TEST6A);
        let t3: StraightTest = toml::from_str("v_max = 1.0").unwrap();
        assert_eq!(t3, StraightTest::TEST3);
        assert_eq!(toml::from_str::<Lap>(""), Ok(Lap::default()));
        assert!(toml::from_str::<Lap>("radius = 1\nwidht = 2").is_err());
    }
}
