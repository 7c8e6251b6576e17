//! Builds a profile from ramps, holds, corners and straights, tracking the
//! nominal `v` and `ω` the phases reach.

use super::profile::{Phase, Profile};
use crate::kinematics::Pose;

/// Duration of the constant-`ω` part of a turn by `angle` at peak yaw rate
/// `omega` with ramps at `alpha`, jerk-limited by `jerk` when `> 0`:
/// `|angle/omega| − T` \[s\], `T` the [`ramp_duration`] of `|omega|`
/// (`|omega|/alpha` without a jerk limit). A ramp's acceleration is symmetric
/// in time, so each ramp turns `|omega| T/2`.
pub(super) fn turn_hold(angle: f64, omega: f64, alpha: f64, jerk: f64) -> f64 {
    (angle / omega).abs() - ramp_duration(omega.abs(), alpha, jerk)
}

/// Appends phases while tracking the nominal `v` and `ω` they reach.
#[derive(Default)]
pub(super) struct Builder {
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
    pub(super) fn hold(&mut self, duration: f64) {
        self.push(Phase { duration, ..Default::default() });
    }

    /// Ramps `v` to `to` at `a_max`, jerk-limited by `j_max` when `> 0`.
    pub(super) fn ramp_v(&mut self, to: f64, a_max: f64, j_max: f64) {
        for (duration, v_dot, v_jerk) in ramp(to - self.v, a_max, j_max) {
            self.push(Phase { duration, v_dot, v_jerk, ..Default::default() });
        }
        self.v = to;
    }

    /// Ramps `ω` to `to` at `alpha_max`, jerk-limited by `j_max` when `> 0`.
    fn ramp_omega(&mut self, to: f64, alpha_max: f64, j_max: f64) {
        for (duration, omega_dot, omega_jerk) in ramp(to - self.omega, alpha_max, j_max) {
            self.push(Phase { duration, omega_dot, omega_jerk, ..Default::default() });
        }
        self.omega = to;
    }

    /// A turn by `angle` \[rad\] from `ω = 0`: ramp to `omega` (same sign),
    /// hold, ramp back to 0, all at `alpha_max` and jerk-limited by `j_max`
    /// when `> 0`, at the current `v`.
    pub(super) fn corner(&mut self, angle: f64, omega: f64, alpha_max: f64, j_max: f64) {
        self.ramp_omega(omega, alpha_max, j_max);
        // Rounding may leave −1 ulp where the ramps fill the whole angle.
        self.hold(turn_hold(angle, omega, alpha_max, j_max).max(0.0));
        self.ramp_omega(0.0, alpha_max, j_max);
    }

    /// A straight of `length` \[m\] from the current `v` to `to`, peaking at
    /// `v_max` or lower when too short; needs `|to² − v²| <= 2 a_max length`.
    pub(super) fn straight(&mut self, length: f64, to: f64, v_max: f64, a_max: f64) {
        let from = self.v;
        let ends = from * from + to * to;
        let peak = v_max.min(((ends + 2.0 * a_max * length) / 2.0).sqrt());
        let ramps = (2.0 * peak * peak - ends) / (2.0 * a_max);
        self.ramp_v(peak, a_max, 0.0);
        self.hold(((length - ramps) / peak).max(0.0));
        self.ramp_v(to, a_max, 0.0);
    }

    pub(super) fn finish(self) -> Result<Profile, String> {
        Profile::new(Pose::default(), self.phases)
    }
}

/// Duration of a [`ramp`] by `delta` \[s\]: `|delta|/a_max`, plus
/// `a_max/j_max` with a jerk limit, or `2 sqrt(|delta|/j_max)` when the
/// acceleration peaks below `a_max` (the pieces' sum, as the profile runs them).
pub(super) fn ramp_duration(delta: f64, a_max: f64, j_max: f64) -> f64 {
    ramp(delta, a_max, j_max).iter().map(|piece| piece.0).sum()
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
