//! Reference profiles of `v` and `ω` as lists of constant-jerk phases.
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

use serde::{Deserialize, Serialize};

use super::finite;
use super::pose::Segment;
use crate::kinematics::{Motion, Pose};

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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::assert_close;
    use crate::trajectory::testing::{assert_pose, boundaries, scenarios};
    use crate::trajectory::{Lap, StraightTest, TurnTest};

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
