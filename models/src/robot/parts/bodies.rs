//! The rigid bodies the wheels carry (thesis tables 3.7, 3.10, A.5, A.6;
//! prototype table 6.3): the robot base, the upper volume built from its
//! components, and the hitch on the base where a cart is towed.

use serde::{Deserialize, Serialize};

use crate::robot::mass::{prototype_components, vertical_inertia};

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
/// 6.3), built from its components by eq. 3.7–3.9
/// ([`crate::robot::design_components`], [`prototype_components`]).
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
    /// rounds to 0.123). See the [`robot`](crate::robot) module doc on heights.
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
    /// Height `z_L` \[m\] of the rod tip (table A.6: 0.4 m), above the
    /// ground unless [`Self::z_L_from_base`]. From the ground, `z_L` is the
    /// arm of the tow force about the wheels' contact line, so a tow at `z_L
    /// = 0` moves no load (ch. 4.5). Every model reads it through
    /// [`Self::z_L_above_ground`].
    pub z_L: f64,
    /// `z_L` is measured from the base's mass centre, as table A.4's `t_L^b
    /// = [x_L, y_L, z_L]` does (the thesis's convention), not from the
    /// ground (the default): then the rod tip is `R − h_b` = 47 mm higher
    /// above the ground than `z_L`.
    pub z_L_from_base: bool,
}

impl Default for Hitch {
    /// Table A.6 (`z_L`), measured from the ground, the rod on the logic
    /// centre.
    fn default() -> Self {
        Self { x_L: 0.0, y_L: 0.0, z_L: 0.4, z_L_from_base: false }
    }
}

impl Hitch {
    /// Checks that every field is finite; the error names the first bad field.
    pub fn validate(&self) -> Result<(), String> {
        finite("x_L", self.x_L)?;
        finite("y_L", self.y_L)?;
        finite("z_L", self.z_L)
    }

    /// The rod tip's height \[m\] above the ground, on a robot whose wheel
    /// radius is `R` and whose base mass centre is `h_b` below the axle (so
    /// `R − h_b` above the ground): `z_L`, or `z_L + R − h_b` when `z_L` is
    /// measured from the base ([`Self::z_L_from_base`]).
    pub fn z_L_above_ground(&self, R: f64, h_b: f64) -> f64 {
        if self.z_L_from_base {
            self.z_L + (R - h_b)
        } else {
            self.z_L
        }
    }

    /// The height for a report, e.g. `z_L = 0.4 m above the base's mass
    /// centre (table A.4), 0.447 m above the ground`, for the robot of
    /// [`Self::z_L_above_ground`].
    pub fn describe_z_L(&self, R: f64, h_b: f64) -> String {
        if self.z_L_from_base {
            format!(
                "z_L = {} m above the base's mass centre (table A.4), {} m above the ground",
                self.z_L,
                self.z_L_above_ground(R, h_b)
            )
        } else {
            format!("z_L = {} m above the ground", self.z_L)
        }
    }
}

/// `Ok` when `value` is finite; otherwise an error naming the parameter.
fn finite(name: &str, value: f64) -> Result<(), String> {
    crate::require(value.is_finite(), name, value, "finite")
}
