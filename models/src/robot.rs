//! The robot's parameter sets: one struct per physical part, grouped in [`Robot`]
//! (thesis ch. 3.4 tables 3.5–3.11, ch. 4 and Appendix A tables A.5–A.6; the
//! prototype of ch. 6.2, table 6.3 and eq. 6.7–6.9).
//!
//! # Parts
//!
//! The Newton–Euler model (table A.3) splits the robot into four rigid parts:
//! the robot base, the two driving wheels and the upper volume (everything the
//! base carries: bearing structure, battery, motors, reducers, PLC, scanners).
//! The four castors (two front, two rear) are merged into one front and one
//! rear castor on the longitudinal axis; only one of them touches the ground at
//! a time (ch. 4.1 item 2). The castors take no part in the mass balance of the
//! Newton–Euler model (their 2 × 0.2 kg are the difference between the Adams
//! and the mathematical model in test 1), but the forward multibody model has
//! them.
//!
//! # Frames (table A.1, A.4)
//!
//! ```text
//! R_a  logic centre: midpoint of the driving-wheel axle, at axle height
//!      h_a = R above the ground; x forward, y along the axle to the left
//!      wheel, z up.
//! R_b  base mass centre, at t_b^a = [d, 0, −h_b] in R_a.
//! R_m  upper-volume mass centre, at t_m^b = [x_m, y_m, z_m] in R_b.
//! R_1  left wheel centre at [0, +b1, 0] in R_a;  R_2  right wheel at [0, −b1, 0].
//! R_3  castor joint, at x = −L1 from the base mass centre (see below).
//! R_L  tow point (rod tip): x_L, y_L from R_b (A.4's t_L^b), but z_L above
//!      the ground, not above R_b (see [`Hitch::z_L`]).
//! ```
//!
//! "Forward" is +x: table 3.10's mass centre `x_m0 = +1.23 cm` is "in the
//! front", and test 1 finds the front castor loaded. "Left" is +y: the left
//! wheel is at `+b1` (eq. 4.8, A.4) and `y_m0 = −0.73 cm` is "to the right".
//!
//! ## Castor sign convention
//!
//! Table A.3's pitch balance of the base contains `+L1 f_t3z`. The moment of a
//! vertical force `f_t3z` applied at `x_3` from the base mass centre is
//! `−x_3 f_t3z`, so `x_3 = −L1`: a positive `L1` puts the castor behind the
//! axle. This agrees with ch. 4.4: "If L1 = 22.75 cm the robot has the castor
//! wheel in the back, while if L1 = −22.75 cm the castor is in the front."
//! (A.4's `t_3^b = [L, 0, h_3]` has the opposite sign and no value for `h_3`;
//! A.3 and the text agree, so A.3 wins.) [`Castor::L1`] is the distance
//! `0.2275 m` (table A.6); [`Castor::L1_signed`] gives A.3's signed `L1` of
//! the rear (`+L1`) or front (`−L1`) sub-model, [`Castor::x`] the position.
//!
//! ## Heights
//!
//! Table A.3 uses `z_m` as the height of the upper-volume mass centre above
//! the base mass centre (it is the arm of `f_tmy` in the base's roll balance),
//! and ch. 6.2 gives the prototype's `[x_m, y_m, z_m]` "with respect to the
//! robot base mass centre". The design value `z_m = 12.29 cm` comes from eq. 3.8
//! with table 3.9's positions, which are given in `R_a`, i.e. from the axle
//! height, `h_b = 5.3 cm` higher. The thesis uses the number for both; this
//! module keeps it and uses it as A.3 does.
//!
//! # Upper volume from its components (eq. 3.7–3.9, 6.7–6.8)
//!
//! ```text
//! M_m   = Σ m_i                                     (eq. 3.7)
//! r_m0  = Σ m_i r_i / M_m                           (eq. 3.8)
//! I_mzz = Σ (I_zz,i + m_i d_i²)                     (eq. 3.9)
//! ```
//!
//! with `d_i` the horizontal distance of part `i` from the vertical axis
//! through `r_m0` and `I_zz,i` its own vertical inertia (zero for the point
//! masses; the bearing structure and, in the prototype, the battery are
//! extended bodies). Eq. 3.7 as printed counts one motor; there are two (table
//! 3.9's `r_M` is the common mass centre of both), which gives table 3.10's
//! 57.9 kg and mass centre. [`design_components`] and [`prototype_components`]
//! hold the lists; the tests check them against tables 3.10 and 6.3.
//!
//! # Two sets
//!
//! [`Robot::design`] (= `Default`) is the robot of the CAD design (tables
//! 3.5–3.11, A.5, A.6, 3.10); [`Robot::prototype`] the built prototype (table
//! 6.3, eq. 6.7–6.9): another upper volume and the refined gearbox friction of
//! eq. 6.9, everything else as designed. Both load from and save to TOML
//! ([`Robot::from_toml`], [`Robot::to_toml`]); a partial file changes only the
//! keys it names.

// Thesis symbols (R, M_m, I_mzz, J_mot, …) keep their capitals.
#![allow(non_snake_case)]

use serde::{Deserialize, Serialize};

use crate::gearbox::{GearboxParameters, TransmissionFriction, TransmissionInertia};

/// Gravitational acceleration `g` [m/s²] (test 1 reproduces with 9.81).
pub const G: f64 = 9.81;

/// A driving wheel (thesis table 3.5, A.5, A.6). Its mass centre is the wheel
/// centre.
///
/// The axial inertia `I_wyy = J_w = 0.004 kg·m²` (table 3.5's 40 kg·cm²) is
/// part of the transmission line of ch. 4.3 (eq. 4.18) and is stored once, as
/// `transmission.inertia.J_w` ([`Robot::I_wyy`]).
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
        }
    }
}

impl Castor {
    /// Checks that every field is finite and `> 0`, except the trail `b_c`
    /// (finite and `>= 0`); the error names the first bad field.
    pub fn validate(&self) -> Result<(), String> {
        crate::positive("m_c", self.m_c)?;
        crate::positive("r_c", self.r_c)?;
        crate::positive("h_c", self.h_c)?;
        crate::positive("s_c", self.s_c)?;
        crate::non_negative("b_c", self.b_c)?;
        crate::positive("I_cxx", self.I_cxx)?;
        crate::positive("I_cyy", self.I_cyy)?;
        crate::positive("I_czz", self.I_czz)?;
        crate::positive("L1", self.L1)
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
/// 6.3). See the module doc for how it is built from its components.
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

/// A component of the upper volume for eq. 3.7–3.9: mass, horizontal position
/// of its mass centre in the logic-centre frame `R_a`, and its own vertical
/// inertia (zero for a point mass).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Component {
    /// What it is (table 3.9 wording).
    pub name: &'static str,
    /// Mass `m` \[kg\].
    pub m: f64,
    /// Forward position `x` \[m\] in `R_a`.
    pub x: f64,
    /// Leftward position `y` \[m\] in `R_a`.
    pub y: f64,
    /// Vertical inertia `I_zz` [kg·m²] about its own mass centre.
    pub I_zz: f64,
}

impl Component {
    const fn point(name: &'static str, m: f64, x: f64, y: f64) -> Self {
        Self { name, m, x, y, I_zz: 0.0 }
    }
}

/// Table 3.9 (cm converted to m), with both motors: the design upper volume.
///
/// The bearing structure carries its own vertical inertia `I_BSz = 2.5 kg·m²`
/// (table 3.8). Table 3.9's single `r_M` is the common mass centre of the two
/// motors; both sit there, as eq. 3.8–3.9 use it.
pub fn design_components() -> Vec<Component> {
    vec![
        Component::point("motor 1", 5.1, 0.185, 0.0),
        Component::point("motor 2", 5.1, 0.185, 0.0),
        Component::point("laser scanner 1", 1.45, 0.30, 0.0),
        Component::point("laser scanner 2", 1.45, -0.30, 0.0),
        Component::point("battery", 8.0, -0.16, 0.0),
        Component::point("reducer 1", 5.3, 0.01, 0.11),
        Component::point("reducer 2", 5.3, 0.01, -0.11),
        Component::point("PLC", 1.0, 0.0, 0.315),
        Component::point("charge plate", 2.2, 0.0, -0.335),
        Component { I_zz: 2.5, ..Component::point("bearing structure", 23.0, 0.0, 0.0) },
    ]
}

/// Prototype battery `M_B` \[kg\] and its footprint `L × P` \[m\] (ch. 6.2).
const PROTOTYPE_BATTERY: (f64, f64, f64) = (27.0, 0.540, 0.250);

/// Vertical inertia `I_zB = M_B (L² + P²)/12` [kg·m²] of the prototype's
/// battery, a 540 × 260 × 250 mm box of 27 kg (eq. 6.8: 0.7967, printed 0.8).
pub fn prototype_battery_I_zz() -> f64 {
    let (m, L, P) = PROTOTYPE_BATTERY;
    m * (L * L + P * P) / 12.0
}

/// The prototype's upper volume as components: a **reconstruction**, since
/// ch. 6.2 lists masses but no new positions.
///
/// - MDF bearing structure: `m_BS = 7.52 kg`, `I_zBS = 4894.5 kg·cm²` (eq.
///   6.7), on the vertical axis through the logic centre, like the design's.
/// - Battery: 27 kg, `I_zB` of eq. 6.8. The text puts it "on top of the
///   bearing structure" without a horizontal position; it is placed where the
///   whole list reproduces table 6.3's mass centre (about 9 mm behind and
///   0.5 mm right of the axle).
/// - Motors (2 × 5.1 kg) and reducers (2 × 5.3 kg): "symmetrical with respect
///   to the vertical axis through the logic centre", so the right pair is the
///   left pair turned by 180° about that axis; their distances from it are
///   the design's (table 3.9).
/// - Laser scanners and PLC at their design positions (the PLC at y = 31.5 cm
///   alone accounts for table 6.3's `y_m = 5.1 mm`); no charge plate.
/// - The rest: table 6.3's 62.22 kg exceed the listed 59.22 kg by 3.00 kg
///   (motor drives, which the text calls negligible, and what else is not
///   itemised); lumped as a point mass at the mass centre, so it adds mass
///   but no inertia.
pub fn prototype_components() -> Vec<Component> {
    let (M_m, x_m, y_m) = (62.22, -4.3e-3, 5.1e-3);
    let mut parts = vec![
        Component {
            I_zz: 4894.5e-4,
            ..Component::point("bearing structure (MDF)", 7.52, 0.0, 0.0)
        },
        Component::point("left motor", 5.1, 0.185, 0.0),
        Component::point("right motor", 5.1, -0.185, 0.0),
        Component::point("left reducer", 5.3, 0.01, 0.11),
        Component::point("right reducer", 5.3, -0.01, -0.11),
        Component::point("laser scanner 1", 1.45, 0.30, 0.0),
        Component::point("laser scanner 2", 1.45, -0.30, 0.0),
        Component::point("PLC", 1.0, 0.0, 0.315),
    ];
    let listed = mass(&parts) + PROTOTYPE_BATTERY.0;
    parts.push(Component::point("not itemised (motor drives, ...)", M_m - listed, x_m, y_m));
    // Battery where Σ m r = M_m r_m holds (eq. 3.8 solved for r_B).
    let (m_B, ..) = PROTOTYPE_BATTERY;
    let moment = |coordinate: fn(&Component) -> f64| -> f64 {
        parts.iter().map(|p| p.m * coordinate(p)).sum()
    };
    let x_B = (M_m * x_m - moment(|p| p.x)) / m_B;
    let y_B = (M_m * y_m - moment(|p| p.y)) / m_B;
    parts.push(Component {
        I_zz: prototype_battery_I_zz(),
        ..Component::point("battery", m_B, x_B, y_B)
    });
    parts
}

/// Total mass `Σ m_i` \[kg\] (eq. 3.7).
pub fn mass(parts: &[Component]) -> f64 {
    parts.iter().map(|p| p.m).sum()
}

/// Horizontal mass centre `[x, y] = Σ m_i [x_i, y_i] / Σ m_i` \[m\] (eq. 3.8).
pub fn mass_centre(parts: &[Component]) -> [f64; 2] {
    let m = mass(parts);
    [
        parts.iter().map(|p| p.m * p.x).sum::<f64>() / m,
        parts.iter().map(|p| p.m * p.y).sum::<f64>() / m,
    ]
}

/// Vertical inertia `Σ (I_zz,i + m_i d_i²)` [kg·m²] about the vertical axis
/// through `axis = [x, y]` \[m\] (eq. 3.9, parallel-axis theorem).
pub fn vertical_inertia(parts: &[Component], axis: [f64; 2]) -> f64 {
    parts
        .iter()
        .map(|p| {
            let (dx, dy) = (p.x - axis[0], p.y - axis[1]);
            p.I_zz + p.m * (dx * dx + dy * dy)
        })
        .sum()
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
/// Each line is a [`GearboxParameters`] (ratio `n`, lumped friction at the
/// motor side); the inertias are one [`TransmissionInertia`] shared by both.
/// The thesis's models (eq. 5.1, 6.3, ch. 7) take one ratio for both lines,
/// so [`Self::validate`] requires equal `n`.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Transmission {
    /// Left line (wheel 1).
    pub left: GearboxParameters,
    /// Right line (wheel 2).
    pub right: GearboxParameters,
    /// `J_w` (the wheel's axial inertia `I_wyy`), `J_mot`, `J_rid`.
    pub inertia: TransmissionInertia,
}

impl Transmission {
    /// The prototype's lines: eq. 6.9's friction, refined per wheel from the
    /// path tests; ratio and inertias as designed.
    pub fn prototype() -> Self {
        let line = |friction| GearboxParameters { friction, ..Default::default() };
        Self {
            left: line(TransmissionFriction::EQ6_9_LEFT),
            right: line(TransmissionFriction::EQ6_9_RIGHT),
            inertia: TransmissionInertia::default(),
        }
    }

    /// Gear ratio `n` \[1\] of both lines (eq. 4.17).
    pub fn n(&self) -> f64 {
        self.left.n
    }

    /// Checks both lines, equal ratios, `J_w > 0` and `J_mot`, `J_rid >= 0`
    /// (all finite); the error names the first bad field.
    pub fn validate(&self) -> Result<(), String> {
        within("left", self.left.validate())?;
        within("right", self.right.validate())?;
        if self.right.n != self.left.n {
            return Err(format!(
                "right.n = {} must equal left.n = {} (one ratio for both lines)",
                self.right.n, self.left.n
            ));
        }
        let TransmissionInertia { J_w, J_mot, J_rid } = self.inertia;
        crate::positive("inertia.J_w", J_w)?;
        crate::non_negative("inertia.J_mot", J_mot)?;
        crate::non_negative("inertia.J_rid", J_rid)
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

/// Vertical friction torque at a driving wheel's contact (thesis ch. 5, test
/// 5b; DESIGN §8): `μ_v = c ω`, torque `μ_v f_cz`, opposing the yaw rate `ω`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct VerticalFriction {
    /// Slope `c` [m·s/rad], tuned against Adams. The thesis reads it as `c =
    /// μ R_contact` with a circular footprint `R_contact = 0.02 m` and `μ =
    /// 0.45`.
    pub c: f64,
}

impl Default for VerticalFriction {
    /// Test 5b: `c = 0.009 m·s/rad`.
    fn default() -> Self {
        Self { c: 0.009 }
    }
}

impl VerticalFriction {
    /// Checks `c` finite and `>= 0`.
    pub fn validate(&self) -> Result<(), String> {
        crate::non_negative("c", self.c)
    }

    /// Friction arm `μ_v = c ω` \[m\] at yaw rate `omega` [rad/s].
    pub fn mu_v(&self, omega: f64) -> f64 {
        self.c * omega
    }
}

/// Wheel–ground contact of the Adams model (thesis ch. 3.1, table 3.11): an
/// impact force `k δ^e` plus damping that ramps up to `c_max` over the
/// penetration `d`, and a Coulomb friction with stiction.
///
/// Table 3.11 gives `k` in N/cm^e; in SI `k [N/m^e] = k [N/cm^e] · 100^e`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Contact {
    /// Spring stiffness `k` [N/m^e].
    pub k: f64,
    /// Spring exponent `e` \[1\].
    pub e: f64,
    /// Maximum damping coefficient `c_max` [N·s/m].
    pub c_max: f64,
    /// Damping ramp-up distance `d` \[m\]: the penetration at which damping
    /// reaches `c_max`.
    pub d: f64,
    /// Static friction coefficient `μ_s` \[1\].
    pub mu_s: f64,
    /// Dynamic friction coefficient `μ_d` \[1\].
    pub mu_d: f64,
    /// Stiction transition velocity `v_s` [m/s]: slip speed of peak friction
    /// `μ_s`.
    pub v_s: f64,
    /// Friction transition velocity `v_d` [m/s]: slip speed from which the
    /// friction is `μ_d`.
    pub v_d: f64,
}

impl Default for Contact {
    /// The driving wheels' contact, [`Contact::driving_wheel`].
    fn default() -> Self {
        Self::driving_wheel()
    }
}

impl Contact {
    /// Driving wheel–ground contact (table 3.11, upper half).
    pub fn driving_wheel() -> Self {
        Self::from_table_3_11(1e4, 1.1, 1e2, 0.01, 0.6, 0.1, 1.0, 10.0)
    }

    /// Castor–ground contact (table 3.11, lower half).
    pub fn castor() -> Self {
        Self::from_table_3_11(900.0, 1.1, 10.0, 0.01, 0.2, 0.1, 1.0, 10.0)
    }

    /// From table 3.11's units: `k` [N/cm^e], `c_max` [N/(cm/s)], `d` [cm],
    /// `v_s`, `v_d` [cm/s].
    #[allow(clippy::too_many_arguments)]
    fn from_table_3_11(
        k: f64,
        e: f64,
        c_max: f64,
        d: f64,
        mu_s: f64,
        mu_d: f64,
        v_s: f64,
        v_d: f64,
    ) -> Self {
        const CM: f64 = 0.01;
        Self {
            k: k * (1.0 / CM).powf(e),
            e,
            c_max: c_max / CM,
            d: d * CM,
            mu_s,
            mu_d,
            v_s: v_s * CM,
            v_d: v_d * CM,
        }
    }

    /// Checks `k`, `e`, `d`, `v_s` finite and `> 0`, `c_max`, `μ_s`, `μ_d`
    /// finite and `>= 0`, and `v_d > v_s` (the friction curve needs the
    /// friction transition above the stiction one); the error names the first
    /// bad field.
    pub fn validate(&self) -> Result<(), String> {
        crate::positive("k", self.k)?;
        crate::positive("e", self.e)?;
        crate::non_negative("c_max", self.c_max)?;
        crate::positive("d", self.d)?;
        crate::non_negative("mu_s", self.mu_s)?;
        crate::non_negative("mu_d", self.mu_d)?;
        crate::positive("v_s", self.v_s)?;
        crate::require(
            self.v_d.is_finite() && self.v_d > self.v_s,
            "v_d",
            self.v_d,
            &format!("finite and > v_s = {}", self.v_s),
        )
    }
}

/// The robot's full parameter set: every part, the drive train, the friction
/// and contact data, and gravity.
///
/// `Default` is [`Robot::design`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Robot {
    /// Magnitude of the gravitational acceleration `g` [m/s²]. Its direction in
    /// the robot frame (A.3's `g1, g2, g3`, inclined ground, ch. 4.1 item 6)
    /// belongs to the load case, not to the robot.
    pub g: f64,
    /// Each of the two driving wheels.
    pub driving_wheel: DrivingWheel,
    /// Each of the two merged castors.
    pub castor: Castor,
    /// The robot base.
    pub base: Base,
    /// The upper volume.
    pub upper_volume: UpperVolume,
    /// The tow point.
    pub hitch: Hitch,
    /// Both transmission lines.
    pub transmission: Transmission,
    /// Wheel-bearing friction of the design model (eq. 4.4–4.5).
    pub bearing: BearingFriction,
    /// Vertical friction torque at the driving wheels' contacts (test 5b).
    pub vertical_friction: VerticalFriction,
    /// Driving wheel–ground contact (table 3.11).
    pub wheel_contact: Contact,
    /// Castor–ground contact (table 3.11).
    pub castor_contact: Contact,
}

impl Default for Robot {
    fn default() -> Self {
        Self::design()
    }
}

impl Robot {
    /// The designed robot: tables 3.5–3.11, A.5, A.6, 3.10 (with DESIGN §8's
    /// corrections); drive train friction eq. 6.5 (both lines), the measured
    /// average of the motors and gearboxes the design uses.
    pub fn design() -> Self {
        Self {
            g: G,
            driving_wheel: DrivingWheel::default(),
            castor: Castor::default(),
            base: Base::default(),
            upper_volume: UpperVolume::default(),
            hitch: Hitch::default(),
            transmission: Transmission::default(),
            bearing: BearingFriction::default(),
            vertical_friction: VerticalFriction::default(),
            wheel_contact: Contact::driving_wheel(),
            castor_contact: Contact::castor(),
        }
    }

    /// The prototype (ch. 6.2–6.3): the upper volume of table 6.3 with the
    /// built `I_mzz` ([`UpperVolume::prototype`]) and the per-wheel friction of
    /// eq. 6.9 ([`Transmission::prototype`]); the text reports no other change.
    pub fn prototype() -> Self {
        Self {
            upper_volume: UpperVolume::prototype(),
            transmission: Transmission::prototype(),
            ..Self::design()
        }
    }

    /// Reads a robot from TOML; keys not in `text` keep the design robot's
    /// values, at any depth (see [`Self::from_toml_over`]).
    pub fn from_toml(text: &str) -> Result<Self, String> {
        Self::from_toml_over(&Self::design(), text)
    }

    /// Reads a robot from TOML over `base`: every key in `text` replaces the
    /// one in `base`, every other key keeps `base`'s value. Unknown keys,
    /// wrong types and impossible values (see [`Self::validate`]) are errors
    /// that name the key.
    ///
    /// The merge is done on the TOML tables, not through serde's defaults:
    /// `[castor_contact]` with only `k` keeps the castor's friction data, not
    /// those of `Contact::default()` (the driving wheel's).
    pub fn from_toml_over(base: &Self, text: &str) -> Result<Self, String> {
        let error = |e: &dyn std::fmt::Display| format!("robot TOML: {e}");
        // Parsed once alone for the diagnostics: syntax, unknown keys and
        // types are reported with the key and line of `text`.
        toml::from_str::<Self>(text).map_err(|e| error(&e))?;
        let over: toml::Table = toml::from_str(text).map_err(|e| error(&e))?;
        let mut merged = toml::Table::try_from(base).map_err(|e| error(&e))?;
        merge(&mut merged, over);
        let robot: Self = merged.try_into().map_err(|e| error(&e))?;
        robot.validate()?;
        Ok(robot)
    }

    /// Writes the whole set as TOML; [`Self::from_toml`] reads it back equal.
    pub fn to_toml(&self) -> String {
        toml::to_string(self).expect("a struct of numbers always serialises to TOML")
    }

    /// Checks every part; the error names the first bad field by its path,
    /// e.g. `driving_wheel.R must be finite and > 0, got 0`.
    pub fn validate(&self) -> Result<(), String> {
        crate::positive("g", self.g)?;
        within("driving_wheel", self.driving_wheel.validate())?;
        within("castor", self.castor.validate())?;
        within("base", self.base.validate())?;
        within("upper_volume", self.upper_volume.validate())?;
        within("hitch", self.hitch.validate())?;
        within("transmission", self.transmission.validate())?;
        within("bearing", self.bearing.validate())?;
        within("vertical_friction", self.vertical_friction.validate())?;
        within("wheel_contact", self.wheel_contact.validate())?;
        within("castor_contact", self.castor_contact.validate())
    }

    /// Total mass `M = M_m + m_b + 2 m_w` \[kg\] of the robot without cart: the
    /// four parts of the Newton–Euler model (ch. 4.2, table A.3); the castors
    /// are not in it (test 1: 65.2 kg, against Adams's 65.6 kg with them).
    pub fn M(&self) -> f64 {
        self.upper_volume.M_m + self.base.m_b + 2.0 * self.driving_wheel.m_w
    }

    /// Mass \[kg\] with the two merged castors: the Adams model's total (test 1).
    pub fn M_with_castors(&self) -> f64 {
        self.M() + 2.0 * self.castor.m_c
    }

    /// Mass centre \[m\] of the four parts of [`Self::M`] in `R_a` (eq. 4.8 and
    /// A.4: base at `[d, 0, −h_b]`, upper volume at `[d + x_m, y_m, z_m −
    /// h_b]`, wheels at `[0, ±b1, 0]`).
    pub fn mass_centre(&self) -> [f64; 3] {
        let (b, m) = (&self.base, &self.upper_volume);
        let M = self.M();
        [
            (b.m_b * b.d + m.M_m * (b.d + m.x_m)) / M,
            m.M_m * m.y_m / M,
            (-b.m_b * b.h_b + m.M_m * (m.z_m - b.h_b)) / M,
        ]
    }

    /// Vertical inertia `J` [kg·m²] of the four parts of [`Self::M`] about the
    /// vertical axis through the logic centre (parallel-axis theorem):
    ///
    /// ```text
    /// J = I_mzz + M_m ((d + x_m)² + y_m²) + I_bzz + m_b d² + 2 (I_wxx + m_w b1²)
    /// ```
    ///
    /// This is the complete robot's; ch. 7 uses the upper volume's `I_mzz`
    /// alone (see [`crate::control_model`]).
    pub fn J(&self) -> f64 {
        let (b, m, w) = (&self.base, &self.upper_volume, &self.driving_wheel);
        let x = b.d + m.x_m;
        m.I_mzz
            + m.M_m * (x * x + m.y_m * m.y_m)
            + b.I_bzz
            + b.m_b * b.d * b.d
            + 2.0 * (w.I_wxx + w.m_w * w.b1 * w.b1)
    }

    /// Vertical inertia [kg·m²] of the same four parts about the vertical axis
    /// through their mass centre: `J − M (x² + y²)`, the `J` of eq. 7.1.
    pub fn J_mass_centre(&self) -> f64 {
        let [x, y, _] = self.mass_centre();
        self.J() - self.M() * (x * x + y * y)
    }

    /// Gear ratio `n` \[1\] (eq. 4.17).
    pub fn n(&self) -> f64 {
        self.transmission.n()
    }

    /// The wheel's axial inertia `I_wyy = J_w` [kg·m²] (table 3.5, ch. 4.3).
    pub fn I_wyy(&self) -> f64 {
        self.transmission.inertia.J_w
    }

    /// Total inertia of a transmission line at the wheel `J_tot = I_wyy + n²
    /// (J_mot + J_rid)` [kg·m²] (eq. 4.18; the bracket of A.3's wheel-spin
    /// equations).
    pub fn J_tot(&self) -> f64 {
        self.transmission.inertia.J_tot(self.n())
    }
}

/// Recursively writes `over` into `base`: tables merge key by key, any other
/// value replaces.
fn merge(base: &mut toml::Table, over: toml::Table) {
    for (key, value) in over {
        match (base.get_mut(&key), value) {
            (Some(toml::Value::Table(inner)), toml::Value::Table(value)) => merge(inner, value),
            (_, value) => {
                base.insert(key, value);
            }
        }
    }
}

/// Prefixes an error with the path of the part it comes from.
fn within(part: &str, result: Result<(), String>) -> Result<(), String> {
    result.map_err(|e| format!("{part}.{e}"))
}

/// `Ok` when `value` is finite; otherwise an error naming the parameter.
fn finite(name: &str, value: f64) -> Result<(), String> {
    crate::require(value.is_finite(), name, value, "finite")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::assert_close;

    /// Table 3.9's heights \[m\], in the order of `design_components`.
    const DESIGN_Z: [f64; 10] = [0.175, 0.175, 0.07, 0.07, 0.13, 0.0, 0.0, 0.225, 0.0, 0.168];

    #[test]
    fn eq_3_7_with_two_motors_gives_57_9_kg() {
        let parts = design_components();
        assert_close(mass(&parts), 57.9, 1e-12);
        assert_close(mass(&parts), UpperVolume::default().M_m, 1e-12);
        // Eq. 3.7 as printed (one motor) would give 52.8 kg.
        assert_close(mass(&parts[1..]), 52.8, 1e-12);
    }

    #[test]
    fn components_reproduce_table_3_10() {
        let parts = design_components();
        let [x, y] = mass_centre(&parts);
        let z = parts.iter().zip(DESIGN_Z).map(|(p, z)| p.m * z).sum::<f64>() / mass(&parts);
        let I_mzz = vertical_inertia(&parts, [x, y]);
        // Table 3.10 prints [1.23; −0.73; 12.29] cm and 3.78 kg·m².
        assert_eq!(format!("{:.2}", x * 100.0), "1.23");
        assert_eq!(format!("{:.2}", y * 100.0), "-0.73");
        assert_eq!(format!("{:.2}", z * 100.0), "12.29");
        assert_eq!(format!("{I_mzz:.2}"), "3.78");
        // The stored set is table 3.10, to its printed digits.
        let uv = UpperVolume::default();
        assert_close(uv.x_m, x, 5e-5);
        assert_close(uv.y_m, y, 5e-5);
        assert_close(uv.z_m, z, 5e-5);
        assert_close(uv.I_mzz, I_mzz, 5e-3);
        // A.6's rounded offsets are not what the set holds (DESIGN §8).
        assert_ne!((uv.x_m, uv.y_m), (0.012, -0.007));
    }

    #[test]
    fn design_set_has_the_appendix_values() {
        let r = Robot::design();
        assert_eq!(r, Robot::default());
        let w = r.driving_wheel;
        assert_eq!((w.R, w.m_w, w.b1, w.I_wxx), (0.1, 0.8, 0.25, 0.0022));
        assert_eq!(r.I_wyy(), 0.004);
        assert_eq!((r.base.m_b, r.base.d, r.base.h_b), (5.72, 0.0, 0.053));
        assert_eq!((r.castor.L1, r.hitch.z_L, r.g), (0.2275, 0.4, 9.81));
        assert_eq!(r.n(), 25.0);
        let i = r.transmission.inertia;
        assert_eq!((i.J_mot, i.J_rid), (1.890e-4, 1.387e-4));
        assert_eq!(r.vertical_friction.c, 0.009);
        // Table A.5 rounds the base's vertical inertia of table 3.7.
        assert_eq!(format!("{:.3}", r.base.I_bzz), "0.338");
        assert_eq!(r.validate(), Ok(()));
    }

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
    fn static_balance_reproduces_test_1() {
        // Robot at rest on the front castor (A.3 with L1 = −0.2275 m).
        let r = Robot::design();
        let (b, m, w) = (r.base, r.upper_volume, r.driving_wheel);
        let x_3 = r.castor.x(CastorSide::Front);
        assert!(x_3 > 0.0, "the front castor is ahead of the axle");
        let weight = r.M() * r.g;
        // Moments about the axle and about the longitudinal axis.
        let f_3 = r.g * (b.m_b * b.d + m.M_m * (b.d + m.x_m)) / x_3;
        let f_1_minus_f_2 = r.g * m.M_m * m.y_m / w.b1;
        let f_1 = (weight - f_3 + f_1_minus_f_2) / 2.0;
        let f_2 = (weight - f_3 - f_1_minus_f_2) / 2.0;
        // DESIGN §8: 296.26 / 312.84 / 30.71 N, total 639.81 N.
        assert_eq!(format!("{f_1:.2}"), "296.26");
        assert_eq!(format!("{f_2:.2}"), "312.84");
        assert_eq!(format!("{f_3:.2}"), "30.71");
        assert_eq!(format!("{weight:.2}"), "639.81");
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
    fn derived_masses_and_inertias() {
        let r = Robot::design();
        assert_close(r.M(), 65.22, 1e-12);
        // Test 1 text: 65.2 kg in the model, 65.6 kg in Adams (castors).
        assert_eq!(format!("{:.1}", r.M()), "65.2");
        assert_eq!(format!("{:.1}", r.M_with_castors()), "65.6");
        let expected_J = 3.78
            + 57.9 * (0.0123f64.powi(2) + 0.0073f64.powi(2))
            + 0.3382
            + 2.0 * (0.0022 + 0.8 * 0.0625);
        assert_close(r.J(), expected_J, 1e-12);
        let [x, y, _] = r.mass_centre();
        assert_close(x, 57.9 * 0.0123 / 65.22, 1e-15);
        assert_close(y, -57.9 * 0.0073 / 65.22, 1e-15);
        assert!(r.J_mass_centre() < r.J());
        assert_close(r.J() - r.J_mass_centre(), r.M() * (x * x + y * y), 1e-12);
        // Eq. 4.18 at n = 25.
        assert_close(r.J_tot(), 0.2088125, 1e-12);
    }

    #[test]
    fn prototype_upper_volume_is_table_6_3_with_built_inertia() {
        let uv = UpperVolume::prototype();
        assert_eq!((uv.M_m, uv.x_m, uv.y_m, uv.z_m), (62.22, -4.3e-3, 5.1e-3, 332.8e-3));
        // Eq. 6.8 prints 0.8 kg·m².
        assert_eq!(format!("{:.1}", prototype_battery_I_zz()), "0.8");
        assert_close(prototype_battery_I_zz(), 0.796725, 1e-12);

        let parts = prototype_components();
        assert_close(mass(&parts), 62.22, 1e-12);
        let [x, y] = mass_centre(&parts);
        assert_close(x, -4.3e-3, 1e-12);
        assert_close(y, 5.1e-3, 1e-12);
        let rest = parts.iter().find(|p| p.name.starts_with("not itemised")).unwrap();
        assert_close(rest.m, 3.0, 1e-12);
        let battery = parts.iter().find(|p| p.name == "battery").unwrap();
        assert!(battery.x.abs() < 0.01 && battery.y.abs() < 0.001, "{battery:?}");

        // Built: 0.489 + 0.797 (own) + motors 0.349 + reducers 0.129 +
        // scanners 0.261 + PLC 0.099 + battery offset ≈ 2.12 kg·m².
        assert_eq!(format!("{:.2}", uv.I_mzz), "2.12");
        assert_close(uv.I_mzz, vertical_inertia(&parts, [x, y]), 1e-12);
        // Lighter aluminium-free structure: well below the design's 3.78.
        assert!(uv.I_mzz < UpperVolume::default().I_mzz);
    }

    #[test]
    fn prototype_set_changes_only_upper_volume_and_friction() {
        let p = Robot::prototype();
        assert_eq!(p.validate(), Ok(()));
        assert_eq!(p.transmission.left.friction, TransmissionFriction::EQ6_9_LEFT);
        assert_eq!(p.transmission.right.friction, TransmissionFriction::EQ6_9_RIGHT);
        assert_eq!(p.n(), 25.0);
        let back_to_design = Robot {
            upper_volume: UpperVolume::default(),
            transmission: Transmission::default(),
            ..p
        };
        assert_eq!(back_to_design, Robot::design());
        assert_close(p.M(), 62.22 + 5.72 + 1.6, 1e-12);
    }

    #[test]
    fn contact_units_are_converted_from_table_3_11() {
        let w = Contact::driving_wheel();
        // 10⁴ N/cm^1.1 = 10⁴ · 100^1.1 N/m^1.1; the force at 1 mm is unit-free.
        let force_at_1_mm = w.k * 1e-3f64.powf(w.e);
        assert_close(force_at_1_mm, 1e4 * 0.1f64.powf(1.1), 1e-9);
        assert_close(w.c_max, 1e4, 1e-9);
        assert_close(w.d, 1e-4, 1e-18);
        assert_eq!((w.mu_s, w.mu_d), (0.6, 0.1));
        assert_close(w.v_s, 0.01, 1e-15);
        assert_close(w.v_d, 0.1, 1e-15);
        let c = Contact::castor();
        assert_close(c.k / w.k, 0.09, 1e-12);
        assert_close(c.c_max, 1e3, 1e-9);
        assert_eq!((c.mu_s, c.mu_d), (0.2, 0.1));
        assert_eq!(Contact::default(), w);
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

    #[test]
    fn toml_round_trip_is_exact() {
        for robot in [Robot::design(), Robot::prototype()] {
            let text = robot.to_toml();
            assert_eq!(Robot::from_toml(&text), Ok(robot), "{text}");
        }
        assert!(Robot::design().to_toml().contains("[transmission.left.friction]"));
    }

    #[test]
    fn partial_toml_keeps_the_other_values() {
        let text = "
            g = 9.80665
            [upper_volume]
            M_m = 60          # an integer is a number too
            [castor_contact]
            k = 1.0e5
            [transmission.right.friction]
            f_visc = 0.005
        ";
        let r = Robot::from_toml(text).unwrap();
        let mut expected = Robot::design();
        expected.g = 9.80665;
        expected.upper_volume.M_m = 60.0;
        expected.castor_contact.k = 1.0e5;
        expected.transmission.right.friction.f_visc = 0.005;
        assert_eq!(r, expected);
        // The castor's friction stays the castor's, not Contact::default()'s.
        assert_eq!(r.castor_contact.mu_s, 0.2);

        assert_eq!(Robot::from_toml(""), Ok(Robot::design()));
        let over = Robot::from_toml_over(&Robot::prototype(), "[base]\nm_b = 6.0").unwrap();
        assert_eq!(over.upper_volume, UpperVolume::prototype());
        assert_eq!(over.base.m_b, 6.0);
    }

    #[test]
    fn toml_errors_name_the_key() {
        let err = Robot::from_toml("[driving_wheel]\nr = 0.1").unwrap_err();
        assert!(err.contains("unknown field `r`"), "{err}");
        let err = Robot::from_toml("[base]\nm_b = \"heavy\"").unwrap_err();
        assert!(err.contains("m_b"), "{err}");
        let err = Robot::from_toml("[driving_wheel]\nR = 0.0").unwrap_err();
        assert_eq!(err, "driving_wheel.R must be finite and > 0, got 0");
        let err = Robot::from_toml("[driving_wheel\nR = 1").unwrap_err();
        assert!(err.starts_with("robot TOML:"), "{err}");
    }

    #[test]
    fn validate_names_the_field_path_and_value() {
        let check = |edit: fn(&mut Robot), prefix: &str, value: &str| {
            let mut r = Robot::design();
            edit(&mut r);
            let err = r.validate().unwrap_err();
            assert!(err.starts_with(prefix) && err.contains(value), "{err}");
        };
        check(|r| r.driving_wheel.R = 0.0, "driving_wheel.R ", "got 0");
        check(|r| r.base.m_b = -1.0, "base.m_b ", "-1");
        check(|r| r.upper_volume.x_m = f64::NAN, "upper_volume.x_m ", "NaN");
        check(|r| r.upper_volume.I_mzz = f64::INFINITY, "upper_volume.I_mzz ", "inf");
        check(|r| r.castor.L1 = -0.2275, "castor.L1 ", "-0.2275");
        check(|r| r.hitch.z_L = f64::NAN, "hitch.z_L ", "NaN");
        check(|r| r.g = 0.0, "g ", "0");
        check(|r| r.transmission.left.n = 0.0, "transmission.left.n ", "0");
        check(
            |r| r.transmission.right.friction.omega_t = 0.0,
            "transmission.right.friction.omega_t ",
            "0",
        );
        check(|r| r.transmission.right.n = 30.0, "transmission.right.n = 30 ", "25");
        check(|r| r.transmission.inertia.J_w = 0.0, "transmission.inertia.J_w ", "0");
        check(|r| r.bearing.v_sp = 0.0, "bearing.v_sp ", "0");
        check(|r| r.vertical_friction.c = -0.009, "vertical_friction.c ", "-0.009");
        check(|r| r.wheel_contact.v_d = 0.01, "wheel_contact.v_d ", "v_s = 0.01");
        check(|r| r.castor_contact.k = 0.0, "castor_contact.k ", "0");
    }
}
