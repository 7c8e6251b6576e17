//! The plant of the speed loop: motor shaft speed `φ'` over armature voltage
//! `V_a` (thesis eq. 7.17–7.19).
//!
//! Eliminating the current from eq. 7.17 (no friction, `β_t = 0`, no
//! disturbance) gives
//!
//! ```text
//!            φ'          1/K_w
//! G_w(s) = ---- = ---------------------------------       (eq. 7.18)
//!           V_a    1 + τ_mec s + τ_mec τ_arm s²
//!
//! τ_mec = J_t R_a / (K_w K_m),   τ_arm = L_a / R_a        (eq. 7.19)
//! ```
//!
//! with table 7.1's motor and the thesis's `J_t = 8.077·10⁻⁴ kg·m²`:
//! `τ_mec = 4.05 ms`, `τ_arm = 2.73 ms` (printed 4 ms and 2.73 ms).
//!
//! # Two forms
//!
//! [`PlantForm::Circuit`] is eq. 7.18 as printed: exactly the DC-motor circuit
//! of eq. 7.17 (the Simscape model of ch. 7.4). Its poles are complex
//! (damping 0.61 at 301 rad/s) because `τ_mec` is not much larger than
//! `τ_arm`.
//!
//! [`PlantForm::Factored`] is the textbook approximation
//! `(1/K_w) / ((1 + τ_mec s)(1 + τ_arm s))`, valid only for `τ_mec ≫ τ_arm`;
//! its `s` coefficient is `τ_mec + τ_arm` instead of `τ_mec`. It is kept
//! because it, and not eq. 7.18, reproduces the frequency-domain figures of
//! tables 7.2–7.3 (crossover 181 rad/s, GM 7.8 dB and PM 27.5° for eq. 7.29;
//! GM 31.9 dB, PM 83.9°, `S_p` 0.71 dB for eq. 7.30), while the thesis's step
//! figures come from the circuit (see the control module's table).

// Thesis symbols (K_w, J_t, R_a, …) keep their capitals.
#![allow(non_snake_case)]

use nalgebra::{Complex, DMatrix, DVector, RowDVector};
use serde::{Deserialize, Serialize};

use super::state_space::StateSpace;
use crate::joint_inertia::ControlModel;
use crate::motor::{MotorParameters, J_T};
use crate::robot::Robot;

/// Which denominator the plant uses (module doc).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum PlantForm {
    /// `1 + τ_mec s + τ_mec τ_arm s²`: eq. 7.18, the motor circuit.
    #[default]
    Circuit,
    /// `(1 + τ_mec s)(1 + τ_arm s)`: the approximation behind tables 7.2–7.3's
    /// margins.
    Factored,
}

/// The motor as seen by the speed controller, `G_w(s)` of eq. 7.18.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Plant {
    /// Speed constant `K_w` [V·s/rad]; the static gain is `1/K_w`.
    pub K_w: f64,
    /// Mechanical time constant `τ_mec` \[s\] (eq. 7.19).
    pub tau_mec: f64,
    /// Armature time constant `τ_arm` \[s\] (eq. 7.19).
    pub tau_arm: f64,
    /// Denominator form.
    pub form: PlantForm,
}

impl Default for Plant {
    /// The thesis's plant: table 7.1 and `J_t = 8.077·10⁻⁴ kg·m²` (eq. 7.16
    /// with the printed `J_b = 0.30`), in the circuit form of eq. 7.18.
    fn default() -> Self {
        Self::from_motor(&MotorParameters::default(), J_T, PlantForm::Circuit)
    }
}

impl Plant {
    /// The plant for `motor` driving the total shaft inertia `J_t` [kg·m²]
    /// (eq. 7.19).
    pub fn from_motor(motor: &MotorParameters, J_t: f64, form: PlantForm) -> Self {
        Self { K_w: motor.K_w, tau_mec: motor.tau_mec(J_t), tau_arm: motor.tau_arm(), form }
    }

    /// The plant of `robot`'s joint (ch. 7.1–7.2's upper-volume model, the
    /// unrounded `J_t` of eq. 7.13–7.16; 8.012·10⁻⁴ kg·m² for the design
    /// robot, where [`Default`] uses the thesis's 8.077·10⁻⁴).
    pub fn from_robot(robot: &Robot, motor: &MotorParameters, form: PlantForm) -> Self {
        Self::from_motor(motor, ControlModel::upper_volume(robot).J_t(), form)
    }

    /// Checks `K_w`, `tau_mec`, `tau_arm` finite and `> 0`; the error names
    /// the first bad parameter.
    pub fn validate(&self) -> Result<(), String> {
        crate::positive("K_w", self.K_w)?;
        crate::positive("tau_mec", self.tau_mec)?;
        crate::positive("tau_arm", self.tau_arm)
    }

    /// Static gain `K_pw = G_w(0) = 1/K_w` [rad/(V·s)] (eq. 7.22).
    pub fn K_pw(&self) -> f64 {
        1.0 / self.K_w
    }

    /// Denominator coefficients in `s`, highest power first: `[τ_mec τ_arm,
    /// τ_mec, 1]` (eq. 7.18) or `[τ_mec τ_arm, τ_mec + τ_arm, 1]` (factored).
    pub fn denominator(&self) -> [f64; 3] {
        let s1 = match self.form {
            PlantForm::Circuit => self.tau_mec,
            PlantForm::Factored => self.tau_mec + self.tau_arm,
        };
        [self.tau_mec * self.tau_arm, s1, 1.0]
    }

    /// `G_w(jω)` at `omega` [rad/s].
    pub fn response(&self, omega: f64) -> Complex<f64> {
        let [a2, a1, a0] = self.denominator();
        let s = Complex::new(0.0, omega);
        Complex::from(self.K_pw()) / ((s * a2 + a1) * s + a0)
    }

    /// A state-space realisation with the states `x_1 = φ'` and `x_2 = φ''/ω_0`
    /// (both [rad/s]), `ω_0 = 1/sqrt(a_2)` the undamped natural frequency of
    /// the denominator `a_2 s² + a_1 s + 1`:
    ///
    /// ```text
    /// x_1' = ω_0 x_2
    /// x_2' = ω_0 (K_pw V_a − x_1) − (a_1/a_2) x_2,     y = x_1
    /// ```
    ///
    /// Scaled so, every entry of `A` is of the order of the plant's poles,
    /// which keeps the matrix exponentials of the analysis cheap and
    /// accurate (a companion form would put `1/a_2 = 9·10⁴ s⁻²` in `A`).
    pub fn state_space(&self) -> Result<StateSpace, String> {
        self.validate()?;
        let [a2, a1, _] = self.denominator();
        let w0 = 1.0 / a2.sqrt();
        Ok(StateSpace {
            A: DMatrix::from_row_slice(2, 2, &[0.0, w0, -w0, -a1 / a2]),
            B: DVector::from_column_slice(&[0.0, w0 * self.K_pw()]),
            C: RowDVector::from_row_slice(&[1.0, 0.0]),
            D: 0.0,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::loop_design::state_space::response;
    use crate::testing::{assert_close, assert_rel};

    #[test]
    fn time_constants_of_eq_7_19() {
        let p = Plant::default();
        assert_eq!(format!("{:.1}", p.tau_mec * 1e3), "4.0");
        assert_eq!(format!("{:.2}", p.tau_arm * 1e3), "2.73");
        // From the robot set (unrounded J_t = 8.012e-4) it still prints 4.0 ms.
        let r =
            Plant::from_robot(&Robot::design(), &MotorParameters::default(), PlantForm::Circuit);
        assert_eq!(format!("{:.1}", r.tau_mec * 1e3), "4.0");
        assert_rel(r.tau_mec / p.tau_mec, 8.012e-4 / 8.077e-4, 2e-4);
    }

    #[test]
    fn circuit_form_is_the_motor_circuit() {
        // Eq. 7.17 directly: J φ'' = K_m i, L i' = V − R i − K_w φ', so
        // φ'/V = K_m / (J L s² + J R s + K_m K_w).
        let m = MotorParameters::default();
        let p = Plant::default();
        for w in [0.0, 10.0, 300.0, 5e3] {
            let s = Complex::new(0.0, w);
            let circuit =
                Complex::from(m.K_m) / (s * s * (J_T * m.L_a) + s * (J_T * m.R_a) + m.K_m * m.K_w);
            assert_close((p.response(w) - circuit).norm(), 0.0, 1e-12 * circuit.norm());
        }
        assert_rel(p.response(0.0).re, 1.0 / 0.095, 1e-12);
    }

    #[test]
    fn factored_form_has_the_two_real_poles() {
        let p = Plant { form: PlantForm::Factored, ..Plant::default() };
        for w in [1.0, 100.0, 1e3] {
            let s = Complex::new(0.0, w);
            let expected = Complex::from(1.0 / p.K_w)
                / ((Complex::from(1.0) + s * p.tau_mec) * (Complex::from(1.0) + s * p.tau_arm));
            assert_close((p.response(w) - expected).norm(), 0.0, 1e-12 * expected.norm());
        }
    }

    #[test]
    fn state_space_matches_the_transfer_function() {
        for form in [PlantForm::Circuit, PlantForm::Factored] {
            let p = Plant { form, ..Plant::default() };
            let ss = p.state_space().unwrap();
            assert_eq!(ss.B.len(), 2);
            for w in [0.5, 50.0, 301.0, 2e3] {
                let d = response(&ss, Complex::new(0.0, w)) - p.response(w);
                assert_close(d.norm(), 0.0, 1e-10 * p.response(w).norm());
            }
        }
    }

    #[test]
    fn validate_names_the_bad_parameter() {
        let p = Plant { tau_arm: -1e-3, ..Plant::default() };
        let err = p.validate().unwrap_err();
        assert!(err.starts_with("tau_arm ") && err.contains("-0.001"), "{err}");
        assert_eq!(p.state_space().unwrap_err(), err);
    }
}
