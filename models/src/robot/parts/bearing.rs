//! Friction at the driving wheels' bearings as the design model has it
//! (thesis ch. 4.1 item 5, eq. 4.4–4.5; the Adams joint friction of eq. 3.4).

use serde::{Deserialize, Serialize};

/// Friction at the driving wheels' bearings as the design model has it (thesis
/// ch. 4.1 item 5, eq. 4.4–4.5; the Adams joint friction of eq. 3.4).
///
/// ```text
/// T = μ(θ') [R_arm F_axial + R_pin F_radial]                 (eq. 4.4)
/// μ = μ_d tanh(θ'/v_t) + (μ_s − μ_d tanh(v_sp/v_t)) g(θ')    (eq. 4.5)
/// g = (θ'/v_sp) exp(−(θ'/(v_sp √2))² + 1/2)
/// ```
///
/// `g` peaks at `θ' = v_sp` with `g = 1`, where `μ = μ_s` exactly; at large
/// speeds `μ → μ_d`. The thesis writes `μ̂_1 = μ_d`, `μ̂_2 = μ_s`. Ch. 6 replaces
/// this model by the lumped friction measured on the prototype
/// (`Transmission::*.friction`); both sets carry both.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct BearingFriction {
    /// Friction arm `R_arm` \[m\]: radius of the reducer bearings' ball centres.
    pub R_arm: f64,
    /// Pin radius `R_pin` \[m\]: radius of the reducer shaft.
    pub R_pin: f64,
    /// Dynamic coefficient `μ_d = μ̂_1` \[1\].
    pub mu_d: f64,
    /// Static coefficient `μ_s = μ̂_2` \[1\].
    pub mu_s: f64,
    /// Tanh velocity scale `v_t` [rad/s].
    pub v_t: f64,
    /// Speed of the stiction peak `v_sp` [rad/s].
    pub v_sp: f64,
}

impl Default for BearingFriction {
    /// Ch. 4.1 item 5. The text tunes the curve to a stiction transition at
    /// 0.001 rad/s and a friction transition at 0.0035 rad/s and then sets
    /// `v_t = v_sp = 0.001 rad/s`; with these `μ(0.0035 rad/s) = 0.101`,
    /// within 1.5 % of `μ_d`, so both values are taken as printed.
    fn default() -> Self {
        Self { R_arm: 0.048, R_pin: 0.0125, mu_d: 0.1, mu_s: 0.2, v_t: 0.001, v_sp: 0.001 }
    }
}

impl BearingFriction {
    /// Checks arms and coefficients finite and `>= 0`, velocities finite and
    /// `> 0`; the error names the first bad field.
    pub fn validate(&self) -> Result<(), String> {
        crate::non_negative("R_arm", self.R_arm)?;
        crate::non_negative("R_pin", self.R_pin)?;
        crate::non_negative("mu_d", self.mu_d)?;
        crate::non_negative("mu_s", self.mu_s)?;
        crate::positive("v_t", self.v_t)?;
        crate::positive("v_sp", self.v_sp)
    }

    /// Friction coefficient `μ` \[1\] at wheel speed `theta_dot` [rad/s] (eq.
    /// 4.5); odd in `theta_dot`.
    pub fn mu(&self, theta_dot: f64) -> f64 {
        let mu_1 = self.mu_d * (theta_dot / self.v_t).tanh();
        let mu_3 = self.mu_s - self.mu_d * (self.v_sp / self.v_t).tanh();
        let s = theta_dot / (self.v_sp * std::f64::consts::SQRT_2);
        let g = theta_dot / self.v_sp * (0.5 - s * s).exp();
        mu_1 + mu_3 * g
    }

    /// Friction torque `T` [N·m] (eq. 4.4) at wheel speed `theta_dot` [rad/s]
    /// with the joint's axial and radial reactions \[N\] (their magnitudes are
    /// used); it has the sign of `theta_dot`, i.e. it is the torque that
    /// opposes the rotation.
    pub fn torque(&self, theta_dot: f64, F_axial: f64, F_radial: f64) -> f64 {
        self.mu(theta_dot) * (self.R_arm * F_axial.abs() + self.R_pin * F_radial.abs())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::assert_close;

    #[test]
    fn bearing_friction_eq_4_5() {
        let f = BearingFriction::default();
        // Peak μ_s at v_sp, μ_d far beyond, odd.
        assert_close(f.mu(f.v_sp), f.mu_s, 1e-15);
        assert_close(f.mu(1.0), f.mu_d, 1e-12);
        assert_eq!(f.mu(0.0), 0.0);
        for w in [1e-4, 1e-3, 3.5e-3, 0.1] {
            assert_eq!(f.mu(-w), -f.mu(w), "at {w} rad/s");
        }
        // The friction transition the text aims at: within 1.5 % of μ_d.
        assert_close(f.mu(0.0035), f.mu_d, 1.5e-3);
        // Eq. 4.4 at speed: 0.1 (0.048 · 100 N + 0.0125 · 300 N).
        assert_close(f.torque(-1.0, 100.0, -300.0), -0.1 * (4.8 + 3.75), 1e-12);
    }
}
