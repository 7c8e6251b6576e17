//! The robot's wheels (thesis tables 3.5, 3.6, A.5, A.6): the driving wheel,
//! which of the two is which, and the merged castor with the side a
//! sub-model of table A.3 has on the ground.

use serde::{Deserialize, Serialize};

/// A driving wheel (thesis table 3.5, A.5, A.6). Its mass centre is the wheel
/// centre.
///
/// The axial inertia `I_wyy = J_w = 0.004 kg·m²` (table 3.5's 40 kg·cm²) is
/// part of the transmission line of ch. 4.3 (eq. 4.18) and is stored once, as
/// `transmission.inertia.J_w` ([`crate::robot::Robot::I_wyy`]).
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

/// Which driving wheel (thesis index 1 = left at `+b1`, 2 = right at `-b1`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Wheel {
    Left,
    Right,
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
    /// the longitudinal axis (table A.6); see the [`robot`](crate::robot)
    /// module doc for the sign.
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
}
