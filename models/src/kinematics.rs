//! Kinematic model of the differential drive (thesis ch. 2.7 eq. 2.2–2.4,
//! ch. 5 eq. 5.1–5.2, ch. 6 eq. 6.3).
//!
//! # Frames and sign convention
//!
//! The ground frame `R_0` is fixed in the plane. The robot frame has its
//! origin in the logic centre LC (the midpoint of the two wheel centres), `x`
//! forward along the robot's longitudinal axis, `y` along the wheel axis to
//! the left and `z` up. The pose `(x, y, psi)` is the thesis's posture
//! `(q_1, q_2, q_3)`; `psi` is counter-clockwise seen from above and is not
//! wrapped, so a full lap ends at `2π`.
//!
//! The wheels are L = left, thesis index 1, at `y = +b1`, and R = right,
//! index 2, at `y = −b1` (test 1: "1 refers to the left wheel, 2 to the
//! right"). `b1` is half the distance between the wheel centres: eq. 2.2
//! writes `ω = (v_R − v_L)/(2L)`, so its `L` is `b1` although the text calls
//! it the whole distance.
//!
//! # Wheel speeds (eq. 5.1, 6.3)
//!
//! Rolling without slip (eq. 2.3, 2.4) makes each wheel centre move at the
//! speed of its point of the chassis, `v ∓ b1 ω`:
//!
//! ```text
//! θ1' = (v − b1 ω) / R        left,  at +b1   (eq. 5.1)
//! θ2' = (v + b1 ω) / R        right, at −b1
//!
//! v = R (θ1' + θ2') / 2                        (eq. 6.3, eq. 2.2)
//! ω = R (θ2' − θ1') / (2 b1)
//! ```
//!
//! The OCR of eq. 5.1 prints `b_2` in its second row; the wheels are
//! symmetric and both rows use `b1` (see DESIGN §8). A positive `ω` turns
//! left: the left wheel is on the inside and slower, as eq. 2.2 (`v_R > v_L`
//! for `ω > 0`) and table A.3 (left wheel `m_w (v' − b1 ω')`) both say. The
//! map is linear, so the wheel accelerations `θ''` follow from `(v', ω')` by
//! the same formulas. The motor turns `n` times faster than its wheel,
//! `omega_m = n θ'` (eq. 4.17).
//!
//! # Pose (eq. 5.2)
//!
//! ```text
//! x'   = v cos psi
//! y'   = v sin psi
//! psi' = ω
//! ```
//!
//! With `v` and `ω` constant over a step `h` the path is a circular arc of
//! length `s = v h` turning by `Δψ = ω h`, and eq. 5.2 integrates in closed
//! form:
//!
//! ```text
//! x(h) = x + (v/ω) (sin(psi + ω h) − sin psi)
//! y(h) = y − (v/ω) (cos(psi + ω h) − cos psi)
//! ```
//!
//! Both differences cancel catastrophically when `ω h` is small. The same
//! update, rewritten with `sin a − sin b = 2 cos((a+b)/2) sin((a−b)/2)`, is
//! a chord of length `s sinc(Δψ/2)` along the mean heading `psi + Δψ/2`:
//!
//! ```text
//! x += s sinc(Δψ/2) cos(psi + Δψ/2)
//! y += s sinc(Δψ/2) sin(psi + Δψ/2)       sinc(u) = sin(u)/u, sinc(0) = 1
//! psi += Δψ
//! ```
//!
//! It is exact for every arc, reduces to the straight line `s (cos psi,
//! sin psi)` at `Δψ = 0` and to a spin in place at `s = 0`, and has no
//! cancellation ([`Pose::along_arc`], [`Pose::advance`]).

// Thesis symbol R (wheel radius) keeps its capital.
#![allow(non_snake_case)]

use serde::{Deserialize, Serialize};

/// Geometry of the drive: wheel radius and half track.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct DriveGeometry {
    /// Driving-wheel radius `R` \[m\] (table 3.5, table A.6 `h_a = R`).
    pub R: f64,
    /// Half the distance between the wheel centres `b1` \[m\] (table A.6).
    pub b1: f64,
}

impl Default for DriveGeometry {
    /// `R = 0.1 m` (table 3.5), `b1 = 0.25 m` (table A.6).
    fn default() -> Self {
        Self { R: 0.1, b1: 0.25 }
    }
}

impl DriveGeometry {
    /// Checks that `R` and `b1` are finite and `> 0`; the error names the
    /// first bad parameter.
    pub fn validate(&self) -> Result<(), String> {
        crate::positive("R", self.R)?;
        crate::positive("b1", self.b1)
    }

    /// Wheel speeds `θ1' = (v − b1 ω)/R`, `θ2' = (v + b1 ω)/R` [rad/s] from
    /// the longitudinal speed `v` [m/s] and yaw rate `omega` [rad/s] (eq. 5.1).
    #[inline]
    pub fn wheel_speeds(&self, v: f64, omega: f64) -> Wheels {
        Wheels { left: (v - self.b1 * omega) / self.R, right: (v + self.b1 * omega) / self.R }
    }

    /// Wheel accelerations `θ1'' = (v' − b1 ω')/R`, `θ2'' = (v' + b1 ω')/R`
    /// [rad/s²] from `v_dot` [m/s²] and `omega_dot` [rad/s²]: the time
    /// derivative of eq. 5.1, which is linear.
    #[inline]
    pub fn wheel_accelerations(&self, v_dot: f64, omega_dot: f64) -> Wheels {
        self.wheel_speeds(v_dot, omega_dot)
    }

    /// Longitudinal speed `v = R (θ1' + θ2')/2` [m/s] and yaw rate
    /// `ω = R (θ2' − θ1')/(2 b1)` [rad/s] from the wheel speeds (eq. 6.3):
    /// the inverse of [`Self::wheel_speeds`]. Returns `(v, omega)`.
    #[inline]
    pub fn body_speeds(&self, wheels: Wheels) -> (f64, f64) {
        let Wheels { left, right } = wheels;
        (self.R * (left + right) / 2.0, self.R * (right - left) / (2.0 * self.b1))
    }
}

/// One quantity per driving wheel: L = left (thesis index 1, at `+b1`),
/// R = right (index 2, at `−b1`). Used for speeds [rad/s] and accelerations
/// [rad/s²], at the wheel or at the motor.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Wheels {
    /// Left wheel, thesis index 1.
    pub left: f64,
    /// Right wheel, thesis index 2.
    pub right: f64,
}

impl Wheels {
    /// Motor side `omega_m = n omega_w` for gear ratio `n` (eq. 4.17).
    #[inline]
    pub fn to_motor(self, n: f64) -> Self {
        Self { left: n * self.left, right: n * self.right }
    }

    /// Wheel side `omega_w = omega_m / n` for gear ratio `n` (eq. 6.3, first rows).
    #[inline]
    pub fn to_wheel(self, n: f64) -> Self {
        Self { left: self.left / n, right: self.right / n }
    }
}

/// Planar pose of the logic centre in the ground frame: the thesis's posture
/// `(q_1, q_2, q_3)`.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Pose {
    /// `x = q_1` \[m\].
    pub x: f64,
    /// `y = q_2` \[m\].
    pub y: f64,
    /// Heading `psi = q_3` \[rad\], counter-clockwise, not wrapped.
    pub psi: f64,
}

impl Pose {
    /// The pose after an arc of length `s` \[m\] that turns the heading by
    /// `dpsi` \[rad\]: the chord form of the module doc, exact for any arc,
    /// straight line (`dpsi = 0`) or spin in place (`s = 0`).
    #[inline]
    pub fn along_arc(self, s: f64, dpsi: f64) -> Self {
        let half = 0.5 * dpsi;
        let chord = s * sinc(half);
        let (sin, cos) = (self.psi + half).sin_cos();
        Self { x: self.x + chord * cos, y: self.y + chord * sin, psi: self.psi + dpsi }
    }

    /// The pose after `h` \[s\] at constant speed `v` [m/s] and yaw rate
    /// `omega` [rad/s]: eq. 5.2 integrated exactly (the arc `s = v h`,
    /// `Δψ = omega h`). Being exact, the result does not depend on how `h` is
    /// split into steps.
    #[inline]
    pub fn advance(self, v: f64, omega: f64, h: f64) -> Self {
        self.along_arc(v * h, omega * h)
    }
}

/// `sin(u)/u`, `1` at `u = 0`. Below `|u| = 1e-4` the series `1 − u²/6` is
/// exact to the last bit (the next term `u⁴/120` is below 1e-18).
#[inline]
fn sinc(u: f64) -> f64 {
    if u.abs() < 1e-4 {
        1.0 - u * u / 6.0
    } else {
        u.sin() / u
    }
}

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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::assert_close;
    use std::f64::consts::PI;

    #[test]
    fn eq_5_1_numbers_and_sign_convention() {
        let g = DriveGeometry::default();
        // Test 4's turn: v = 1 m/s, ω = 0.35 rad/s, a left turn.
        let w = g.wheel_speeds(1.0, 0.35);
        assert_close(w.left, (1.0 - 0.25 * 0.35) / 0.1, 1e-12); // 9.125 rad/s
        assert_close(w.right, (1.0 + 0.25 * 0.35) / 0.1, 1e-12); // 10.875 rad/s
        assert!(w.left < w.right, "the left wheel is inside a left turn");
        // Eq. 2.2: ω = (v_R − v_L)/(2 b1) with v = R θ' (eq. 2.3).
        assert_close((g.R * w.right - g.R * w.left) / (2.0 * g.b1), 0.35, 1e-12);

        // Spin in place (test 7): the wheels turn opposite, the left backwards.
        let spin = g.wheel_speeds(0.0, 0.35);
        assert_close(spin.left, -0.875, 1e-12);
        assert_eq!(spin.left, -spin.right);
    }

    #[test]
    fn wheel_and_body_speeds_round_trip() {
        let g = DriveGeometry { R: 0.09, b1: 0.27 };
        for (v, omega) in [(1.0, 0.35), (-0.3, 1.2), (0.0, -0.5), (0.7, 0.0)] {
            let (v2, omega2) = g.body_speeds(g.wheel_speeds(v, omega));
            assert_close(v2, v, 1e-14);
            assert_close(omega2, omega, 1e-14);
        }
        let w = Wheels { left: 3.0, right: -1.5 };
        let (v, omega) = g.body_speeds(w);
        let back = g.wheel_speeds(v, omega);
        assert_close(back.left, w.left, 1e-13);
        assert_close(back.right, w.right, 1e-13);
    }

    #[test]
    fn accelerations_are_the_derivative_of_eq_5_1() {
        let g = DriveGeometry::default();
        let (v, omega, v_dot, omega_dot, dt) = (0.4, 0.2, 0.25, -0.35, 1e-6);
        let before = g.wheel_speeds(v, omega);
        let after = g.wheel_speeds(v + v_dot * dt, omega + omega_dot * dt);
        let acc = g.wheel_accelerations(v_dot, omega_dot);
        assert_close(acc.left, (after.left - before.left) / dt, 1e-7);
        assert_close(acc.right, (after.right - before.right) / dt, 1e-7);
        assert_close(acc.left, (0.25 + 0.25 * 0.35) / 0.1, 1e-12);
    }

    #[test]
    fn motor_side_is_n_times_the_wheel() {
        let w = DriveGeometry::default().wheel_speeds(1.0, 0.35);
        let m = w.to_motor(25.0);
        assert_close(m.left, 25.0 * 9.125, 1e-11);
        assert_close(m.right, 25.0 * 10.875, 1e-11);
        let back = m.to_wheel(25.0);
        assert_close(back.left, w.left, 1e-13);
        assert_close(back.right, w.right, 1e-13);
    }

    #[test]
    fn advance_is_the_closed_form_arc() {
        let start = Pose { x: 1.0, y: -2.0, psi: 0.7 };
        let (v, omega, h) = (0.8, 0.35, 2.5);
        let end = start.advance(v, omega, h);
        let r = v / omega;
        let psi1 = start.psi + omega * h;
        assert_close(end.x, start.x + r * (psi1.sin() - start.psi.sin()), 1e-14);
        assert_close(end.y, start.y - r * (psi1.cos() - start.psi.cos()), 1e-14);
        assert_close(end.psi, psi1, 1e-15);
    }

    #[test]
    fn half_circle_and_split_steps() {
        // r = v/ω = 2 m; after π/ω the robot faces back at (0, 2r).
        let (v, omega) = (1.0, 0.5);
        let h = PI / omega;
        let one = Pose::default().advance(v, omega, h);
        assert_close(one.x, 0.0, 1e-14);
        assert_close(one.y, 4.0, 1e-14);
        assert_close(one.psi, PI, 1e-15);

        let mut many = Pose::default();
        for _ in 0..1000 {
            many = many.advance(v, omega, h / 1000.0);
        }
        assert_close(many.x, one.x, 1e-12);
        assert_close(many.y, one.y, 1e-12);
        assert_close(many.psi, one.psi, 1e-12);
    }

    #[test]
    fn tiny_yaw_rate_has_no_cancellation() {
        // y = v ω h²/2 (1 + O(ω² h²)) = 5e-11 m; the naive (v/ω)(1 − cos ωh)
        // gives 0 because cos(1e-10) rounds to 1.
        let end = Pose::default().advance(1.0, 1e-10, 1.0);
        assert_close(end.y, 5e-11, 1e-25);
        assert_close(end.x, 1.0, 1e-15);
        assert_eq!(Pose::default().advance(1.0, 0.0, 2.0).x, 2.0);

        // Spin in place: the position stays.
        let spin = Pose::default().along_arc(0.0, 1.3);
        assert_eq!((spin.x, spin.y, spin.psi), (0.0, 0.0, 1.3));
    }

    #[test]
    fn validate_names_the_bad_parameter() {
        assert_eq!(DriveGeometry::default().validate(), Ok(()));
        let zero_r = DriveGeometry { R: 0.0, ..Default::default() };
        assert!(zero_r.validate().unwrap_err().starts_with("R "));
        let nan_b1 = DriveGeometry { b1: f64::NAN, ..Default::default() };
        assert!(nan_b1.validate().unwrap_err().starts_with("b1 "));
    }
}
