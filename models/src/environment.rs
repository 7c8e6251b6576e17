//! The robot's environment as the models see it: the ground's slope (ch. 4.1
//! item 6) and what a towed cart applies at the hitch (ch. 4.1 item 7, eq.
//! 4.26).

// Thesis symbols (f_tLx, tau_tLz, …) keep their capitals.
#![allow(non_snake_case)]

use serde::{Deserialize, Serialize};

/// The ground's slope: its angle and the world direction it falls toward.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Slope {
    /// Inclination of the plane \[rad\].
    pub angle: f64,
    /// World heading of the downhill direction \[rad\] (0 = world x).
    pub fall_direction: f64,
}

impl Slope {
    /// Checks that the angle is in [-pi/2, pi/2] and the direction finite.
    pub fn validate(&self) -> Result<(), String> {
        let ok = self.angle.is_finite() && self.angle.abs() <= std::f64::consts::FRAC_PI_2;
        crate::require(ok, "slope angle", self.angle, "in [-pi/2, pi/2]")?;
        crate::require(
            self.fall_direction.is_finite(),
            "slope fall direction",
            self.fall_direction,
            "finite",
        )
    }

    /// Gravity `g = [g1, g2, g3]` in the robot frame for heading `psi`
    /// \[rad\] (ch. 4.1 item 6): the along-slope part turns with the robot.
    pub fn gravity(&self, g: f64, psi: f64) -> [f64; 3] {
        let along = g * self.angle.sin();
        let (s, c) = (self.fall_direction - psi).sin_cos();
        [along * c, along * s, -g * self.angle.cos()]
    }
}

/// What a towed cart (or any load at the hitch) applies to the robot at
/// the hitch, in the robot frame (eq. 4.26).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Tow {
    /// Force on the robot \[N\], forward component.
    pub f_tLx: f64,
    /// Force on the robot \[N\], leftward component.
    pub f_tLy: f64,
    /// Vertical torque on the robot [N m].
    pub tau_tLz: f64,
}
