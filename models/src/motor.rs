//! BLDC motor as its DC-equivalent circuit (thesis eq. 7.17, table 7.1).
//!
//! ```text
//! J_t φ'' + β_t φ' + τ_d/n = τ_m        (mechanics, eq. 7.17)
//! τ_m = K_m I_a                         (torque)
//! E   = K_w φ'                          (back EMF)
//! V_a − R_a I_a − L_a dI_a/dt − E = 0   (armature circuit)
//! ```
//!
//! This module holds the electrical part: it takes the armature voltage `V_a`
//! and the motor speed `φ' = omega_m` and returns the torque `τ_m`. The
//! mechanics belong to whoever integrates the speed (gearbox, vehicle).
//!
//! The data sheet gives `K_m = 0.1156 N·m/A` but `K_w = 0.095 V·s/rad`. An
//! ideal machine has `K_m = K_w` in SI units; here the shaft power `K_m I_a φ'`
//! exceeds the electrical power `K_w φ' I_a` taken from the circuit, so the
//! model is not power-consistent. The data sheet values are kept as the thesis
//! uses them, and no energy balance is claimed.

// Thesis symbols (R_a, V_a, J_t, …) keep their capitals.
#![allow(non_snake_case)]

use serde::{Deserialize, Serialize};

/// Total inertia at the motor shaft `J_t` [kg·m²] (thesis eq. 7.16).
pub const J_T: f64 = 8.077e-4;

/// Electrical data of the motor (thesis table 7.1) and the drive's current limit.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MotorParameters {
    /// Armature resistance `R_a` \[Ω\].
    pub R_a: f64,
    /// Armature inductance `L_a` \[H\].
    pub L_a: f64,
    /// Torque constant `K_m` [N·m/A].
    pub K_m: f64,
    /// Speed (back-EMF) constant `K_w` [V·s/rad].
    pub K_w: f64,
    /// Current limit of the drive `i_max` \[A\]; `0.0` means no limit.
    pub i_max: f64,
}

impl Default for MotorParameters {
    /// Thesis table 7.1, no current limit.
    fn default() -> Self {
        Self { R_a: 0.055, L_a: 0.150e-3, K_m: 0.1156, K_w: 0.095, i_max: 0.0 }
    }
}

impl MotorParameters {
    /// Checks that `R_a`, `L_a`, `K_m`, `K_w` are finite and `> 0` and `i_max`
    /// is finite and `>= 0`; the error names the first bad parameter.
    pub fn validate(&self) -> Result<(), String> {
        crate::positive("R_a", self.R_a)?;
        crate::positive("L_a", self.L_a)?;
        crate::positive("K_m", self.K_m)?;
        crate::positive("K_w", self.K_w)?;
        crate::non_negative("i_max", self.i_max)
    }

    /// Electrical time constant `τ_arm = L_a / R_a` \[s\] (thesis eq. 7.19).
    pub fn tau_arm(&self) -> f64 {
        self.L_a / self.R_a
    }

    /// Mechanical time constant `τ_mec = J_t R_a / (K_w K_m)` \[s\] for the
    /// total inertia `J_t` [kg·m²] at the motor shaft (thesis eq. 7.19).
    pub fn tau_mec(&self, J_t: f64) -> f64 {
        J_t * self.R_a / (self.K_w * self.K_m)
    }
}

/// The armature circuit with its state, the current `i_a`.
///
/// A clone is a complete snapshot (FMU state): every field is state or a
/// cache derived from it.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Motor {
    pub params: MotorParameters,
    /// Armature current `i_a` \[A\].
    i_a: f64,
    /// `h R_a / L_a` of the last step: the key of the cached `decay`. It
    /// covers `h`, `R_a` and `L_a`, so changing the public `params` is safe.
    decay_exponent: f64,
    /// `exp(−decay_exponent)`, kept because `exp` dominates the step's cost.
    decay: f64,
}

impl Motor {
    /// A motor at rest (`i_a = 0`).
    pub fn new(params: MotorParameters) -> Self {
        Self {
            params,
            i_a: 0.0,
            // exp(−0) = 1: a consistent cache entry from the start.
            decay_exponent: 0.0,
            decay: 1.0,
        }
    }

    /// Armature current `i_a` \[A\].
    #[inline]
    pub fn i_a(&self) -> f64 {
        self.i_a
    }

    /// Motor torque `τ_m = K_m i_a` [N·m].
    #[inline]
    pub fn tau_m(&self) -> f64 {
        self.params.K_m * self.i_a
    }

    /// Back EMF `E = K_w omega_m` \[V\] at motor speed `omega_m` [rad/s].
    #[inline]
    pub fn emf(&self, omega_m: f64) -> f64 {
        self.params.K_w * omega_m
    }

    /// Whether the current sits at the drive's limit `±i_max`.
    pub fn is_limited(&self) -> bool {
        self.params.i_max > 0.0 && self.i_a.abs() >= self.params.i_max
    }

    /// Advances the current over `h` \[s\] with `V_a` \[V\] and `omega_m` [rad/s]
    /// held, by the exact solution of the RL circuit:
    ///
    /// ```text
    /// i_ss = (V_a − K_w omega_m) / R_a
    /// i(h) = i_ss + (i(0) − i_ss) exp(−h R_a / L_a)
    /// ```
    ///
    /// Being exact, the result does not depend on how `h` is split into steps.
    ///
    /// With `i_max > 0` the end current is clamped to `[−i_max, i_max]`. This
    /// is exact for a drive whose current loop saturates: over a held step the
    /// response moves monotonically toward `i_ss`, so once it reaches the
    /// limit it stays there; starting at the limit, it either stays or decays
    /// inward along the unclamped exponential.
    #[inline]
    pub fn step(&mut self, V_a: f64, omega_m: f64, h: f64) {
        let MotorParameters { R_a, L_a, i_max, .. } = self.params;
        let exponent = h * R_a / L_a;
        if exponent != self.decay_exponent {
            self.decay_exponent = exponent;
            self.decay = (-exponent).exp();
        }
        let i_ss = (V_a - self.emf(omega_m)) / R_a;
        let i_a = i_ss + (self.i_a - i_ss) * self.decay;
        self.i_a = if i_max > 0.0 { i_a.clamp(-i_max, i_max) } else { i_a };
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::assert_rel;

    #[test]
    fn step_response_is_exact_for_any_step_size() {
        let p = MotorParameters::default();
        let (V_a, omega_m, t) = (2.0, 10.0, 5e-3);
        let i_ss = (V_a - p.K_w * omega_m) / p.R_a;
        let analytic = i_ss * (1.0 - (-t * p.R_a / p.L_a).exp());

        let mut one = Motor::new(p);
        one.step(V_a, omega_m, t);
        let mut many = Motor::new(p);
        for _ in 0..1000 {
            many.step(V_a, omega_m, t / 1000.0);
        }

        assert_rel(one.i_a(), analytic, 1e-12);
        assert_rel(many.i_a(), analytic, 1e-12);
        assert_rel(one.tau_m(), p.K_m * analytic, 1e-12);
    }

    #[test]
    fn changing_params_invalidates_the_decay_cache() {
        let h = 1e-3;
        let mut motor = Motor::new(MotorParameters::default());
        motor.step(1.0, 0.0, h);
        motor.params.L_a *= 2.0;
        let before = motor.i_a();
        motor.step(1.0, 0.0, h);

        let p = motor.params;
        let i_ss = 1.0 / p.R_a;
        let expected = i_ss + (before - i_ss) * (-h * p.R_a / p.L_a).exp();
        assert_rel(motor.i_a(), expected, 1e-12);
    }

    #[test]
    fn time_constants_match_eq_7_19() {
        let p = MotorParameters::default();
        // The thesis prints 2.73 ms and 4.0 ms (for J_t = 8.077e-4 kg·m²).
        assert_eq!(format!("{:.2}", p.tau_arm() * 1e3), "2.73");
        assert_eq!(format!("{:.1}", p.tau_mec(J_T) * 1e3), "4.0");
        assert!((p.tau_arm() - 2.727e-3).abs() < 5e-7, "{}", p.tau_arm());
        assert!((p.tau_mec(J_T) - 4.045e-3).abs() < 5e-6, "{}", p.tau_mec(J_T));
    }

    #[test]
    fn current_limit_clamps_and_releases() {
        let i_max = 50.0;
        let mut motor = Motor::new(MotorParameters { i_max, ..Default::default() });
        // i_ss = 24 V / 0.055 Ω ≈ 436 A, far beyond the limit.
        motor.step(24.0, 0.0, 10e-3);
        assert_eq!(motor.i_a(), i_max);
        assert!(motor.is_limited());

        // Voltage removed: the current decays from the limit along the exponential.
        let h = 1e-3;
        motor.step(0.0, 0.0, h);
        let p = motor.params;
        assert_rel(motor.i_a(), i_max * (-h * p.R_a / p.L_a).exp(), 1e-12);
        assert!(!motor.is_limited());

        motor.step(-24.0, 0.0, 10e-3);
        assert_eq!(motor.i_a(), -i_max);
        assert!(motor.is_limited());
    }

    #[test]
    fn validate_names_the_bad_parameter() {
        assert_eq!(MotorParameters::default().validate(), Ok(()));

        let zero_r = MotorParameters { R_a: 0.0, ..Default::default() };
        let err = zero_r.validate().unwrap_err();
        assert!(err.contains("R_a") && err.contains('0'), "{err}");

        let negative_limit = MotorParameters { i_max: -1.0, ..Default::default() };
        let err = negative_limit.validate().unwrap_err();
        assert!(err.contains("i_max") && err.contains("-1"), "{err}");
    }
}
