//! The robot's parts, one parameter struct each (thesis tables 3.5–3.11,
//! A.5, A.6; prototype table 6.3): the driving wheels, the merged castors,
//! the base, the upper volume, the hitch, the transmission lines, the bearing
//! and vertical friction and the ground contacts.

// Thesis symbols (R, M_m, I_bzz, …) keep their capitals.
#![allow(non_snake_case)]

use serde::{Deserialize, Serialize};

use super::mass::{prototype_components, vertical_inertia};
use crate::gearbox::{TransmissionFriction, TransmissionInertia};

/// A driving wheel (thesis table 3.5, A.5, A.6). Its mass centre is the wheel
/// centre.
///
/// The axial inertia `I_wyy = J_w = 0.004 kg·m²` (table 3.5's 40 kg·cm²) is
/// part of the transmission line of ch. 4.3 (eq. 4.18) and is stored once, as
/// `transmission.inertia.J_w` ([`super::Robot::I_wyy`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct DrivingWheel {
    /// Radius `R` \[m\] (table 3.5 `r_w = 10 cm`; table A.6 `h_a = R`).
    pub R: f64,
    /// Mass `m_w` \[kg\] (table 3.5, A.5).
    pub m_w: f64,
    /// Width `h_w` \[m\] (table 3.5): the height `h` of the cylinder whose
    /// formulas give the inertias.
    pub h_w: f64,
    /// Length `s_w` \[m\] of the contact cylinder (table 3.5): the footprint that
    /// sets the vertical friction torque in the Adams contact (ch. 3.3).
    pub s_w: f64,
    /// Radial inertia `I_wxx` [kg·m²] about the x and z axes through the wheel
    /// centre; A.3 also uses it for the vertical axis. Table A.5 (whose axial
    /// and radial labels are swapped, DESIGN §8): 0.0022; table 3.5 gives the
    /// unrounded cylinder value 21.67 kg·cm².
    pub I_wxx: f64,
    /// Half track `b1` \[m\]: distance of each wheel from the logic centre
    /// (table A.6, eq. 4.8).
    pub b1: f64,
}

impl Default for DrivingWheel {
    /// Tables 3.5, A.5, A.6.
    fn default() -> Self {
        Self { R: 0.1, m_w: 0.8, h_w: 0.05, s_w: 0.05, I_wxx: 0.0022, b1: 0.25 }
    }
}

impl DrivingWheel {
    /// Checks that every field is finite and `> 0`; the error names the first
    /// bad field.
    pub fn validate(&self) -> Result<(), String> {
        crate::positive("R", self.R)?;
        crate::positive("m_w", self.m_w)?;
        crate::positive("h_w", self.h_w)?;
        crate::positive("s_w", self.s_w)?;
        crate::positive("I_wxx", self.I_wxx)?;
        crate::positive("b1", self.b1)
    }
}

/// Which merged castor a sub-model of table A.3 has on the ground.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum CastorSide {
    /// Behind the axle: A.3's `L1 = +0.2275 m`.
    Rear,
    /// In front of the axle: A.3's `L1 = −0.2275 m`.
    Front,
}

/// One merged castor (thesis table 3.6, A.6; ch. 4.1 item 2). The front and
/// the rear castor are alike and at the same distance from the logic centre.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Castor {
    /// Mass `m_c` \[kg\] (table 3.6).
    pub m_c: f64,
    /// Wheel radius `r_c` \[m\] (table 3.6).
    pub r_c: f64,
    /// Wheel width `h_c` \[m\] (table 3.6), the cylinder height of the inertia
    /// formulas.
    pub h_c: f64,
    /// Length `s_c` \[m\] of the contact cylinder (table 3.6).
    pub s_c: f64,
    /// Trail `b_c` \[m\]: horizontal distance of the wheel centre behind the
    /// vertical swivel axis (table 3.6 "arm").
    pub b_c: f64,
    /// Horizontal radial inertia `J_cx` [kg·m²] (table 3.6: 0.27 kg·cm²).
    pub I_cxx: f64,
    /// Axial inertia `J_cy` [kg·m²] (table 3.6: 0.31 kg·cm²).
    pub I_cyy: f64,
    /// Vertical inertia `J_cz` [kg·m²] (table 3.6: 0.3 kg·cm², the radial value
    /// raised 10 % for the swivel arm).
    pub I_czz: f64,
    /// Distance `L1` \[m\] of each castor's joint from the base mass centre along
    /// the longitudinal axis (table A.6); see the module doc for the sign.
    pub L1: f64,
    /// Lift `ℓ` \[m\]: clearance of a castor's lowest point above the plane
    /// of the driving wheels' contacts, with the chassis level. The thesis
    /// sets the castors "slightly above" the ground without a value; with a
    /// lift the front and the rear castor never touch together, and the
    /// robot rests pitched onto one of them by `ℓ/(L1 ∓ b_c)`.
    pub lift: f64,
}

impl Default for Castor {
    /// Tables 3.6 and A.6.
    fn default() -> Self {
        Self {
            m_c: 0.2,
            r_c: 0.0175,
            h_c: 0.027,
            s_c: 0.01,
            b_c: 0.015,
            I_cxx: 0.27e-4,
            I_cyy: 0.31e-4,
            I_czz: 0.30e-4,
            L1: 0.2275,
            lift: 0.5e-3,
        }
    }
}

impl Castor {
    /// Checks that the sizes `r_c`, `h_c`, `s_c` and `L1` are finite and
    /// `> 0`, and the mass, the inertias, the trail and the lift finite and
    /// `>= 0`; the error names the first bad field.
    ///
    /// A zero mass (and inertias) leaves the castors' mass out of every
    /// model, as table A.3 does; a zero trail and lift put the contact under
    /// the swivel, level with the driving wheels. Both models read the same
    /// values, so what one leaves out the other does too.
    pub fn validate(&self) -> Result<(), String> {
        crate::non_negative("m_c", self.m_c)?;
        crate::positive("r_c", self.r_c)?;
        crate::positive("h_c", self.h_c)?;
        crate::positive("s_c", self.s_c)?;
        crate::non_negative("b_c", self.b_c)?;
        crate::non_negative("I_cxx", self.I_cxx)?;
        crate::non_negative("I_cyy", self.I_cyy)?;
        crate::non_negative("I_czz", self.I_czz)?;
        crate::positive("L1", self.L1)?;
        crate::non_negative("lift", self.lift)
    }

    /// Table A.3's signed `L1` \[m\] for the sub-model with the castor on
    /// `side`: `+L1` rear, `−L1` front (ch. 4.4).
    pub fn L1_signed(&self, side: CastorSide) -> f64 {
        match side {
            CastorSide::Rear => self.L1,
            CastorSide::Front => -self.L1,
        }
    }

    /// Longitudinal position `x_3 = −L1_signed` \[m\] of the castor joint from
    /// the base mass centre (positive forward).
    pub fn x(&self, side: CastorSide) -> f64 {
        -self.L1_signed(side)
    }
}

/// The robot base: the aluminium platform every other part hangs on (table
/// 3.7, A.5, A.6).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Base {
    /// Mass `m_b` \[kg\] (table A.5: 5.72; table 3.7 rounds to 5.7; test 1
    /// reproduces with 5.72).
    pub m_b: f64,
    /// Longitudinal inertia `J_bx` [kg·m²] about the base mass centre (table
    /// 3.7: 1480 kg·cm²).
    pub I_bxx: f64,
    /// Transversal inertia `J_by` [kg·m²] (table 3.7: 1902 kg·cm²).
    pub I_byy: f64,
    /// Vertical inertia `I_bzz` [kg·m²] (table 3.7: 3382 kg·cm²; table A.5
    /// rounds to 0.338).
    pub I_bzz: f64,
    /// Forward offset `d` \[m\] of the base mass centre from the logic centre
    /// (eq. 4.8, table A.6).
    pub d: f64,
    /// Depth `h_b` \[m\] of the base mass centre below the axle (A.4 `t_b^a =
    /// [d, 0, −h_b]`, table A.6); its height above the ground is `R − h_b`.
    pub h_b: f64,
}

impl Default for Base {
    /// Tables 3.7, A.5, A.6.
    fn default() -> Self {
        Self { m_b: 5.72, I_bxx: 0.1480, I_byy: 0.1902, I_bzz: 0.3382, d: 0.0, h_b: 0.053 }
    }
}

impl Base {
    /// Checks that mass and inertias are finite and `> 0` and `d`, `h_b`
    /// finite; the error names the first bad field.
    pub fn validate(&self) -> Result<(), String> {
        crate::positive("m_b", self.m_b)?;
        crate::positive("I_bxx", self.I_bxx)?;
        crate::positive("I_byy", self.I_byy)?;
        crate::positive("I_bzz", self.I_bzz)?;
        finite("d", self.d)?;
        finite("h_b", self.h_b)
    }
}

/// The upper volume as one rigid body (table 3.10, A.5, A.6; prototype table
/// 6.3), built from its components by eq. 3.7–3.9 ([`super::design_components`],
/// [`prototype_components`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct UpperVolume {
    /// Mass `M_m` \[kg\] (eq. 3.7 with both motors, table 3.10).
    pub M_m: f64,
    /// Forward offset `x_m` \[m\] of its mass centre from the base mass centre
    /// (table 3.10: 1.23 cm; table A.6 rounds to 0.012).
    pub x_m: f64,
    /// Leftward offset `y_m` \[m\] (table 3.10: −0.73 cm; A.6 rounds to −0.007).
    pub y_m: f64,
    /// Height `z_m` \[m\] above the base mass centre (table 3.10: 12.29 cm; A.6
    /// rounds to 0.123). See the module doc on heights.
    pub z_m: f64,
    /// Vertical inertia `I_mzz` [kg·m²] about its own mass centre (eq. 3.9,
    /// table 3.10).
    pub I_mzz: f64,
}

impl Default for UpperVolume {
    /// Table 3.10 (eq. 3.7 corrected to two motors).
    fn default() -> Self {
        Self { M_m: 57.9, x_m: 0.0123, y_m: -0.0073, z_m: 0.1229, I_mzz: 3.78 }
    }
}

impl UpperVolume {
    /// The prototype's upper volume (ch. 6.2): `M_m = 62.22 kg` and mass centre
    /// `[−4.3, 5.1, 332.8] mm` from table 6.3.
    ///
    /// The thesis gives no `I_mzz` for the prototype. It is **built here, not
    /// given**: eq. 3.9 over [`prototype_components`] (MDF bearing structure
    /// and battery with their own inertias from eq. 6.7–6.8, the other parts
    /// as point masses), about the vertical axis through table 6.3's mass
    /// centre. Table 6.3's offsets are from the base mass centre, the component
    /// positions from the logic centre; they coincide because `d = 0`.
    pub fn prototype() -> Self {
        let (x_m, y_m) = (-4.3e-3, 5.1e-3);
        Self {
            M_m: 62.22,
            x_m,
            y_m,
            z_m: 332.8e-3,
            I_mzz: vertical_inertia(&prototype_components(), [x_m, y_m]),
        }
    }

    /// Checks `M_m`, `I_mzz` finite and `> 0` and the offsets finite; the
    /// error names the first bad field.
    pub fn validate(&self) -> Result<(), String> {
        crate::positive("M_m", self.M_m)?;
        finite("x_m", self.x_m)?;
        finite("y_m", self.y_m)?;
        finite("z_m", self.z_m)?;
        crate::positive("I_mzz", self.I_mzz)
    }
}

/// Where a towed library or truck is hooked (ch. 4.1 item 7, table A.6).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Hitch {
    /// Forward position `x_L` \[m\] of the rod axis from the base mass centre
    /// (A.4 `t_L^b`; ch. 4.5 measures it from the logic centre, the same point
    /// while `d = 0`). Not given: 0, the rod on the logic centre (ch. 4.5).
    pub x_L: f64,
    /// Leftward position `y_L` \[m\]; not given: 0.
    pub y_L: f64,
    /// Height `z_L` \[m\] of the rod tip above the ground (table A.6's value).
    /// The thesis measures it from the base mass centre, `R - h_b` = 47 mm
    /// higher; from the ground, `z_L` is the arm of the tow force about the
    /// wheels' contact line, so a tow at `z_L = 0` moves no load (ch. 4.5).
    pub z_L: f64,
}

impl Default for Hitch {
    /// Table A.6 (`z_L`), the rod on the logic centre.
    fn default() -> Self {
        Self { x_L: 0.0, y_L: 0.0, z_L: 0.4 }
    }
}

impl Hitch {
    /// Checks that every field is finite; the error names the first bad field.
    pub fn validate(&self) -> Result<(), String> {
        finite("x_L", self.x_L)?;
        finite("y_L", self.y_L)?;
        finite("z_L", self.z_L)
    }
}

/// The two transmission lines, motor – gearbox – wheel (thesis ch. 4.3, 6.1).
///
/// The thesis's models (eq. 5.1, 6.3, ch. 7) take one ratio `n` and one
/// stiction zone `omega_t` for both lines and one set of inertias; what
/// differs between the lines is the friction measured on each (eq. 6.4,
/// 6.9), a [`FrictionLine`] per wheel. [`Self::friction`] assembles a
/// line's whole law of eq. 6.6.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Transmission {
    /// Gear ratio `n` \[1\] of both lines (eq. 4.17).
    pub n: f64,
    /// Half-width `omega_t` [rad/s] of the linear stiction zone of eq. 6.6 at
    /// the motor side, both lines (the thesis's 0.01 rad/s).
    pub omega_t: f64,
    /// `J_w` (the wheel's axial inertia `I_wyy`), `J_mot`, `J_rid`.
    pub inertia: TransmissionInertia,
    /// Left line's friction (wheel 1).
    pub left: FrictionLine,
    /// Right line's friction (wheel 2).
    pub right: FrictionLine,
}

/// A transmission line's friction at the motor side as ch. 6 fits it: the
/// line `f_visc omega_m + f_coul` of eq. 6.4–6.5 and 6.9.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct FrictionLine {
    /// Viscous coefficient `f_visc` [N·m·s/rad].
    pub f_visc: f64,
    /// Coulomb (and breakaway) torque `f_coul` [N·m].
    pub f_coul: f64,
}

impl Default for FrictionLine {
    /// Eq. 6.5: the average of both wheels.
    fn default() -> Self {
        Self::of(TransmissionFriction::EQ6_5_AVERAGE)
    }
}

impl FrictionLine {
    /// The line of a whole friction law.
    pub const fn of(law: TransmissionFriction) -> Self {
        Self { f_visc: law.f_visc, f_coul: law.f_coul }
    }
}

/// Which driving wheel (thesis index 1 = left at `+b1`, 2 = right at `-b1`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Wheel {
    Left,
    Right,
}

impl Default for Transmission {
    /// Ch. 4.3 (`n = 25`, the inertias) and eq. 6.5 on both lines with the
    /// thesis's zone `omega_t = 0.01 rad/s`.
    fn default() -> Self {
        let law = TransmissionFriction::EQ6_5_AVERAGE;
        Self {
            n: 25.0,
            omega_t: law.omega_t,
            inertia: TransmissionInertia::default(),
            left: FrictionLine::of(law),
            right: FrictionLine::of(law),
        }
    }
}

impl Transmission {
    /// The prototype's lines: eq. 6.9's friction, refined per wheel from the
    /// path tests; ratio, zone and inertias as designed.
    pub fn prototype() -> Self {
        Self {
            left: FrictionLine::of(TransmissionFriction::EQ6_9_LEFT),
            right: FrictionLine::of(TransmissionFriction::EQ6_9_RIGHT),
            ..Self::default()
        }
    }

    /// The friction law of eq. 6.6 of one line.
    pub fn friction(&self, wheel: Wheel) -> TransmissionFriction {
        let line = match wheel {
            Wheel::Left => self.left,
            Wheel::Right => self.right,
        };
        TransmissionFriction { f_visc: line.f_visc, f_coul: line.f_coul, omega_t: self.omega_t }
    }

    /// Checks `n > 0`, both lines' laws, `J_w > 0` and `J_mot`, `J_rid >= 0`
    /// (all finite); the error names the first bad field.
    pub fn validate(&self) -> Result<(), String> {
        crate::positive("n", self.n)?;
        for (name, wheel) in [("left", Wheel::Left), ("right", Wheel::Right)] {
            // omega_t is the transmission's, not the line's.
            self.friction(wheel).validate().map_err(|e| {
                if e.starts_with("omega_t") {
                    e
                } else {
                    format!("{name}.{e}")
                }
            })?;
        }
        let TransmissionInertia { J_w, J_mot, J_rid } = self.inertia;
        crate::positive("inertia.J_w", J_w)?;
        crate::non_negative("inertia.J_mot", J_mot)?;
        crate::non_negative("inertia.J_rid", J_rid)
    }
}

/// The drive's electrical supply.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Supply {
    /// Largest armature voltage the drive applies `V_max` \[V\]: the
    /// speed controller's saturation (1 m/s needs 24.35 V); `0` means no
    /// limit, as `motor.i_max = 0` does for the current.
    pub V_max: f64,
}

impl Supply {
    /// The 48 V drive.
    pub const DESIGN: Self = Self { V_max: 48.0 };

    /// Checks `V_max` finite and `>= 0`.
    pub fn validate(&self) -> Result<(), String> {
        crate::non_negative("V_max", self.V_max)
    }
}

impl Default for Supply {
    /// [`Self::DESIGN`].
    fn default() -> Self {
        Self::DESIGN
    }
}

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

/// `Ok` when `value` is finite; otherwise an error naming the parameter.
fn finite(name: &str, value: f64) -> Result<(), String> {
    crate::require(value.is_finite(), name, value, "finite")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::assert_close;

    #[test]
    fn cylinder_formulas_give_tables_3_5_and_3_6() {
        // I_a = m r²/2, I_r = m r²/4 + m h²/12 with h the width (kg·cm²).
        let w = DrivingWheel::default();
        let (m, r, h) = (w.m_w, w.R * 100.0, w.h_w * 100.0);
        assert_close(m * r * r / 2.0, 40.0, 1e-9);
        let I_r = m * r * r / 4.0 + m * h * h / 12.0;
        assert_eq!(format!("{I_r:.2}"), "21.67");
        assert_eq!(format!("{:.4}", I_r * 1e-4), format!("{:.4}", w.I_wxx));

        let c = Castor::default();
        let (m, r, h) = (c.m_c, c.r_c * 100.0, c.h_c * 100.0);
        let I_r = m * r * r / 4.0 + m * h * h / 12.0;
        assert_eq!(format!("{:.2}", m * r * r / 2.0), "0.31");
        assert_eq!(format!("{I_r:.2}"), "0.27");
        assert_eq!(format!("{:.1}", 1.1 * I_r), "0.3");
        assert_eq!(
            [c.I_cxx, c.I_cyy, c.I_czz].map(|i| format!("{:.2}", i * 1e4)),
            ["0.27", "0.31", "0.30"]
        );
    }

    #[test]
    fn castor_sign_follows_table_a_3() {
        let c = Castor::default();
        assert_eq!(c.L1_signed(CastorSide::Rear), 0.2275);
        assert_eq!(c.L1_signed(CastorSide::Front), -0.2275);
        assert_eq!(c.x(CastorSide::Rear), -0.2275);
        assert_eq!(c.x(CastorSide::Front), 0.2275);
    }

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
