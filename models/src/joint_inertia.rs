//! Simplified control model: the robot as one planar body driven by two
//! joints, and the joint inertias the speed controller is designed on (thesis
//! ch. 7.1–7.2, eq. 7.1–7.16).
//!
//! # From one body to two joints
//!
//! Ch. 7.1 drops the vertical dynamics and the bearing friction and treats the
//! robot as one block of mass `M` and vertical inertia `J` about its mass centre
//! `(x_m, y_m)` (eq. 7.1), with `F_cx = τ/R` at each wheel (eq. 7.4). In the
//! wheel angles `φ_L`, `φ_R` (eq. 7.5–7.7) this is
//!
//! ```text
//! [J_bL  0  ] [φ_L'']   [0     J_cLR] [φ_L'']   [τ_nL]   [τ_L]
//! [0    J_bR] [φ_R''] + [J_cRL 0    ] [φ_R''] + [τ_nR] = [τ_R]     (eq. 7.8)
//! ```
//!
//! With the mass centre on the logic centre (`x_m = y_m = 0`, ch. 7.2, eq.
//! 7.11–7.12) the non-linear terms `τ_n` vanish and
//!
//! ```text
//! J_bL = J_bR   = M R²/4 + R² J/(4 b1²) = R²/4 (M + J/b1²)          (eq. 7.13)
//! J_cLR = J_cRL = M R²/4 − R² J/(4 b1²) = R²/4 (M − J/b1²)          (eq. 7.14)
//! ```
//!
//! (the thesis's factored forms print `J/(4 b1²)`; the first forms and its
//! numbers are right, DESIGN §8). The sum and difference are the translation
//! and rotation inertias: `J_b + J_c = M R²/2`, `J_b − J_c = R² J/(2 b1²)`.
//! At the motor shaft (eq. 7.15–7.16)
//!
//! ```text
//! J'_b = J_b / n²
//! J_t  = J'_b + J_GB + J_M        J_GB = J_rid, J_M = J_mot
//! ```
//!
//! # Which M and J the thesis uses
//!
//! Ch. 7.1 states `M = 57.9 kg` and `J = 3.78 kg·m²`: the upper volume's mass
//! `M_m` and its vertical inertia `I_mzz` about its own mass centre (table
//! 3.10). The base (5.72 kg, 0.338 kg·m²), the wheels (2 × 0.8 kg at `b1`) and
//! the parallel-axis term `M_m (x_m² + y_m²)` are left out, and so is the
//! wheels' axial inertia (eq. 7.4). Only this choice reproduces the printed
//! `J_bL = 0.30` and `J_cLR = −6.45·10⁻³ kg·m²`; [`ControlModel::upper_volume`]
//! builds it. The complete robot ([`ControlModel::whole_robot`], `M = 65.22
//! kg`, `J = 4.234 kg·m²` about the logic centre) gives `J_b = 0.332`, `J_c =
//! −6.33·10⁻³ kg·m²`, `J_t = 8.60·10⁻⁴ kg·m²`.
//!
//! # Why `J_t = 8.077·10⁻⁴` needs the rounded `J_b`
//!
//! With `M = 57.9 kg`, `J = 3.78 kg·m²` eq. 7.13 gives `J_b = 0.29595 kg·m²`,
//! printed 0.3. The thesis then prints `J'_b = 4.8·10⁻⁴`, which is `0.3/625`;
//! the unrounded `0.29595/625 = 4.735·10⁻⁴` would print 4.7. So eq. 7.15–7.16
//! were fed the printed `J_b = 0.30` ([`J_B_PRINTED`]), and `0.30/625 +
//! 1.387·10⁻⁴ + 1.890·10⁻⁴ = 8.077·10⁻⁴ kg·m²` ([`crate::motor::J_T`]) is
//! exact for it. Unrounded, `J_t = 8.012·10⁻⁴ kg·m²`, 0.8 % less.
//! [`ControlModel::J_t`] is the unrounded value; [`ControlModel::J_t_from`]
//! takes the `J_b` to use, and `J_t_from(J_B_PRINTED)` is the thesis's.

// Thesis symbols (M, J, R, J_b, J_GB, …) keep their capitals.
#![allow(non_snake_case)]

use serde::{Deserialize, Serialize};

use crate::robot::Robot;

/// The joint's main inertia `J_bL = J_bR` [kg·m²] as printed after eq. 7.14
/// and carried into eq. 7.15 (see the module doc).
pub const J_B_PRINTED: f64 = 0.30;

/// Parameters of the one-body control model (thesis ch. 7.1–7.2, `x_m = y_m =
/// 0`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ControlModel {
    /// Mass `M` \[kg\] of the body.
    pub M: f64,
    /// Vertical inertia `J` [kg·m²] about the vertical axis through the body's
    /// mass centre, here also the logic centre.
    pub J: f64,
    /// Wheel radius `R` \[m\].
    pub R: f64,
    /// Half track `b1` \[m\].
    pub b1: f64,
    /// Gear ratio `n` \[1\].
    pub n: f64,
    /// Gearbox inertia at its input shaft `J_GB = J_rid` [kg·m²].
    pub J_GB: f64,
    /// Motor rotor inertia `J_M = J_mot` [kg·m²].
    pub J_M: f64,
}

impl Default for ControlModel {
    /// The thesis's model of the design robot: [`Self::upper_volume`].
    fn default() -> Self {
        Self::upper_volume(&Robot::design())
    }
}

impl ControlModel {
    /// The thesis's choice (ch. 7.1): `M = M_m`, `J = I_mzz` of the upper
    /// volume only; `R`, `b1`, `n`, `J_rid`, `J_mot` of the robot.
    pub fn upper_volume(robot: &Robot) -> Self {
        Self { M: robot.upper_volume.M_m, J: robot.upper_volume.I_mzz, ..Self::drive(robot) }
    }

    /// The complete robot of the Newton–Euler model: `M` = [`Robot::M`], `J` =
    /// [`Robot::J`] about the logic centre (where eq. 7.12 puts the mass
    /// centre).
    pub fn whole_robot(robot: &Robot) -> Self {
        Self { M: robot.M(), J: robot.J(), ..Self::drive(robot) }
    }

    /// Wheel and drive-train data of `robot`, with `M` and `J` still to set.
    fn drive(robot: &Robot) -> Self {
        let inertia = robot.transmission.inertia;
        Self {
            M: f64::NAN,
            J: f64::NAN,
            R: robot.driving_wheel.R,
            b1: robot.driving_wheel.b1,
            n: robot.n(),
            J_GB: inertia.J_rid,
            J_M: inertia.J_mot,
        }
    }

    /// Checks `M`, `J`, `R`, `b1`, `n` finite and `> 0` and `J_GB`, `J_M`
    /// finite and `>= 0`; the error names the first bad parameter.
    pub fn validate(&self) -> Result<(), String> {
        crate::positive("M", self.M)?;
        crate::positive("J", self.J)?;
        crate::positive("R", self.R)?;
        crate::positive("b1", self.b1)?;
        crate::positive("n", self.n)?;
        crate::non_negative("J_GB", self.J_GB)?;
        crate::non_negative("J_M", self.J_M)
    }

    /// Main joint inertia `J_bL = J_bR = R²/4 (M + J/b1²)` [kg·m²] at the
    /// wheel (eq. 7.13).
    pub fn J_b(&self) -> f64 {
        self.R * self.R / 4.0 * (self.M + self.J / (self.b1 * self.b1))
    }

    /// Coupling inertia `J_cLR = J_cRL = R²/4 (M − J/b1²)` [kg·m²] at the
    /// wheel (eq. 7.14).
    pub fn J_c(&self) -> f64 {
        self.R * self.R / 4.0 * (self.M - self.J / (self.b1 * self.b1))
    }

    /// Main joint inertia at the motor side `J'_b = J_b/n²` [kg·m²] (eq. 7.15).
    pub fn J_b_motor(&self) -> f64 {
        self.J_b() / (self.n * self.n)
    }

    /// Total inertia at the motor shaft `J_t = J'_b + J_GB + J_M` [kg·m²]
    /// (eq. 7.16), from the unrounded `J_b`. For the thesis's 8.077·10⁻⁴ use
    /// [`Self::J_t_from`]`(`[`J_B_PRINTED`]`)` (module doc).
    pub fn J_t(&self) -> f64 {
        self.J_t_from(self.J_b())
    }

    /// Total inertia at the motor shaft `J_b/n² + J_GB + J_M` [kg·m²] (eq.
    /// 7.15–7.16) for a given wheel-side main inertia `J_b` [kg·m²].
    pub fn J_t_from(&self, J_b: f64) -> f64 {
        J_b / (self.n * self.n) + self.J_GB + self.J_M
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::motor::J_T;
    use crate::testing::assert_rel;

    #[test]
    fn thesis_uses_the_upper_volume() {
        let c = ControlModel::default();
        assert_eq!((c.M, c.J), (57.9, 3.78));
        assert_eq!((c.R, c.b1, c.n), (0.1, 0.25, 25.0));
        assert_eq!((c.J_GB, c.J_M), (1.387e-4, 1.890e-4));
        assert_eq!(c.validate(), Ok(()));
    }

    #[test]
    fn eq_7_13_and_7_14_give_the_printed_values() {
        let c = ControlModel::default();
        assert_eq!(format!("{:.2}", c.J_b()), "0.30");
        assert_eq!(format!("{:.3e}", c.J_c()), "-6.450e-3");
        assert_rel(c.J_b(), 0.29595, 1e-12);
        // The garbled factored form R²/4 (M + J/(4 b1²)) would give 0.183.
        let garbled = c.R * c.R / 4.0 * (c.M + c.J / (4.0 * c.b1 * c.b1));
        assert_eq!(format!("{garbled:.3}"), "0.183");
    }

    #[test]
    fn joint_inertias_follow_from_eq_7_5() {
        // Eq. 7.5 with x_m = y_m = 0: M v' = (τ_L + τ_R)/R and
        // J ω' = b1 (τ_R − τ_L)/R, with v = R (φ_L' + φ_R')/2 and
        // ω = R (φ_R' − φ_L')/(2 b1). Any wheel accelerations, both ways.
        let c = ControlModel::whole_robot(&Robot::design());
        for (a_L, a_R) in [(1.0, 1.0), (-2.0, 2.0), (0.3, -1.7)] {
            let v_dot = c.R * (a_L + a_R) / 2.0;
            let w_dot = c.R * (a_R - a_L) / (2.0 * c.b1);
            let sum = c.M * v_dot * c.R;
            let difference = c.J * w_dot * c.R / c.b1;
            let (tau_L, tau_R) = ((sum - difference) / 2.0, (sum + difference) / 2.0);
            // Eq. 7.11.
            assert_rel(c.J_b() * a_L + c.J_c() * a_R, tau_L, 1e-12);
            assert_rel(c.J_c() * a_L + c.J_b() * a_R, tau_R, 1e-12);
        }
    }

    #[test]
    fn j_t_agrees_with_motor_constant_when_fed_the_printed_j_b() {
        let c = ControlModel::default();
        // Eq. 7.15 as printed: 0.3/625 = 4.8e-4, not the unrounded 4.735e-4.
        assert_eq!(format!("{:.1e}", J_B_PRINTED / (c.n * c.n)), "4.8e-4");
        assert_eq!(format!("{:.1e}", c.J_b_motor()), "4.7e-4");
        // Eq. 7.16 with the printed J_b is motor::J_T, 8.077e-4.
        let J_t = c.J_t_from(J_B_PRINTED);
        assert_eq!(format!("{J_t:.3e}"), "8.077e-4");
        assert_rel(J_t, J_T, 1e-12);
    }

    #[test]
    fn unrounded_j_t_is_0_8_percent_below_the_thesis() {
        let c = ControlModel::default();
        assert_eq!(format!("{:.3e}", c.J_t()), "8.012e-4");
        let shortfall = (J_T - c.J_t()) / J_T;
        assert!((0.007..0.009).contains(&shortfall), "{shortfall}");
    }

    #[test]
    fn whole_robot_does_not_give_the_printed_values() {
        let c = ControlModel::whole_robot(&Robot::design());
        assert_rel(c.M, 65.22, 1e-12);
        assert_eq!(format!("{:.3}", c.J), "4.234");
        assert_eq!(format!("{:.3}", c.J_b()), "0.332");
        assert_eq!(format!("{:.2e}", c.J_c()), "-6.33e-3");
        assert_eq!(format!("{:.2e}", c.J_t()), "8.60e-4");
    }

    #[test]
    fn validate_names_the_bad_parameter() {
        let c = ControlModel { b1: 0.0, ..Default::default() };
        let err = c.validate().unwrap_err();
        assert!(err.starts_with("b1 ") && err.contains('0'), "{err}");
        let c = ControlModel { J_M: -1e-4, ..Default::default() };
        let err = c.validate().unwrap_err();
        assert!(err.starts_with("J_M ") && err.contains("-0.0001"), "{err}");
    }
}
