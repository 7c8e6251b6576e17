//! The nominal pose along one phase (eq. 5.2).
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

use super::profile::Phase;
use crate::kinematics::Motion;
use crate::kinematics::Pose;

/// A phase with its start state, ready to evaluate.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Segment {
    /// Start time \[s\].
    pub(super) t0: f64,
    pub(super) phase: Phase,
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
    pub(super) fn new(t0: f64, v0: f64, omega0: f64, pose0: Pose, phase: Phase) -> Self {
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
    pub(super) fn motion(&self, tau: f64) -> Motion {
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
    pub(super) fn pose(&self, tau: f64) -> Pose {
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
pub(crate) const GAUSS_LEGENDRE_8: [(f64, f64); 4] = [
    (0.183_434_642_495_649_8, 0.362_683_783_378_362),
    (0.525_532_409_916_329, 0.313_706_645_877_887_3),
    (0.796_666_477_413_626_7, 0.222_381_034_453_374_5),
    (0.960_289_856_497_536_2, 0.101_228_536_290_376_3),
];

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::assert_close;
    use crate::trajectory::testing::{assert_pose, rk4, scenarios};
    use crate::trajectory::{Profile, TurnTest};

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
}
