//! Newton-Euler inverse dynamics of the robot (thesis ch. 4, table A.3,
//! eq. 4.3-4.5, 4.24): from the motion `v, v_dot, omega, omega_dot` to the
//! 23 unknown forces and torques of eq. 4.24, the torques the wheels and
//! motors must deliver, and whether the motion is safe.
//!
//! # The equations (table A.3 with the corrections of DESIGN section 8)
//!
//! Four bodies, each with its balance in the robot frame `R_a` (x forward,
//! y to the left, z up; L = left wheel = index 1 at `+b1`, R = right wheel
//! = index 2 at `-b1`):
//!
//! ```text
//! base (6):   m_b a_b = f_t1 + f_t2 + f_tL + f_tm + m_b g           (x, y, z)
//!             roll, pitch: the moments of those forces about the base's
//!             mass centre, and of the drives' reaction torques, balance
//!             I_bzz omega_dot = sum of yaw moments
//! wheels (6 each):
//!             m_w a_i = f_ci - f_ti + m_w g                         (x, y, z)
//!             -I_wyy omega theta_dot_i = R f_ciy - tau_tix            (gyroscopic roll)
//!             J_spin theta_ddot_i = -tau_ai - tau_tiy - R f_cix       (spin, eq. 4.22)
//!             I_wxx omega_dot = tau_ciz - tau_tiz                     (yaw)
//! upper volume (4):
//!             M_m a_m = M_m g - f_tm (x, y, z),  I_mzz omega_dot = -tau_tmz
//! and         f_c1y = f_c2y      (the lateral force is shared equally)
//! ```
//!
//! with the accelerations of eq. 4.13-4.14 and `J_spin = (J_mot + J_rid) n^2
//! + I_wyy` (eq. 4.18: the rotor inertia in the spin equation only).
//!
//! The model's constants are here ([`InverseModel`]), the castors' in
//! [`Castors`] (`castors.rs`); the solve by elimination is in `solve.rs`,
//! the [`Solution`] with the torques, the friction use and the safety
//! verdict it derives in `solution.rs`.
//!
//! # How it is solved
//!
//! The system is block-triangular once read in the right order, so it is
//! solved by elimination in closed form, with no matrix and no allocation:
//! the upper volume gives `f_tm`; the base's x and y balances give the sums
//! of the traction and lateral forces; the pitch balance gives the castor
//! force `f_t3z`; the z and roll balances give the two normal forces; the
//! yaw balance gives the split of the traction forces; the wheel equations
//! give everything else.
//!
//! # Choices
//!
//! - The castor: the thesis merges the four castors into one front and one
//!   rear on the longitudinal axis at `+-L1` and solves both sub-models; the
//!   one whose castor force is positive is the one in contact (ch. 4.4).
//!   The pitch balance, with the wheels' share of the normal forces moved
//!   over, reads `P = x_castor f_t3z`, so one balance gives both.
//! - The castors are the forward model's ([`Castors`]), not table A.3's
//!   massless points under the swivels: their 0.2 kg each ride with the base
//!   at their wheel centres, the one in contact touches a trail `b_c`
//!   behind its swivel (trailing the motion), and the robot rests pitched
//!   onto it by the lift and the contacts' static penetrations, which moves
//!   every mass `θ z` forward. The pitch enters the pitch balance (the
//!   weights' arms) and the yaw balance (the lateral forces' arms: the yaw
//!   is held only by the vertical friction, so 3 mN·m of it turns test 4
//!   0.15° short), to first order in `θ` (2.7 mrad). So both models carry
//!   the same masses (test 1: 65.62 kg, the Adams model's 65.6) and stand
//!   alike: at rest the forward model's loads are these to 0.1 N.
//!   [`Robot::with_point_castors`] gives table A.3's castors back (and the
//!   forward model gets them too).
//! - The drives' reaction on the base follows the drive's layout (see
//!   [`Transmission`](crate::robot::Transmission)'s module doc): the base
//!   supplies each line's momentum change `k θ'' + ω × k θ'` and gets the
//!   wheel's contact moment `-R f_cix` and the bearing torque through the
//!   wheel's joint. With the angular drive (the default) that puts
//!   `R f_cix + I_wyy θ''` in the pitch balance and the rotor's `n J_r θ''`
//!   in the roll balance (with opposite signs left and right); with
//!   `coaxial_drive` the pitch balance gets the full torque `tau_tiy`, as
//!   the Adams model (table A.3 writes the approximation `-R f_cix` of eq.
//!   4.23, which leaves out the inertia torques and the bearing friction).
//!   `tau_tiy` itself is the drive torque either way (the spin equation
//!   keeps `J_spin`). The forward model `AgvBody` applies the same law, so
//!   the two models agree for both layouts.
//! - The vertical friction torque at each driving wheel's contact is
//!   `tau_ciz = -mu_v(omega) f_ciz` with the forward model's arm `mu_v = c
//!   omega + mu_C R_contact tanh(omega/omega_C)` ([`VerticalFriction`]: test
//!   5b's linear law, DESIGN section 8, and test 5a's Coulomb one as an
//!   option): linear in the unknown normal force, so it is solved with it,
//!   not lagged.
//! - The bearing friction of eq. 4.4-4.5 depends on the joint forces it
//!   changes; it is resolved by fixed-point iteration inside the solve
//!   (the thesis lagged it one sample). It is off by default: in the
//!   co-simulation the Gearbox unit carries the transmission losses.
//! - The model's hitch height `z_L` is measured from the ground: then it is
//!   the arm of the tow force about the wheels' contact line, and a tow at
//!   `z_L = 0` changes the traction forces but not the normal forces. The
//!   thesis measures it from the base's mass centre (table A.4's `t_L^b`,
//!   `R - h_b` = 47 mm above the ground); a robot file says which with
//!   `hitch.z_L_from_base`, and [`InverseModel::new`] takes the height above
//!   the ground from [`Hitch::z_L_above_ground`](crate::robot::Hitch::z_L_above_ground), so
//!   table A.6's 0.4 m from the base is 0.447 m here.
#![allow(non_snake_case)]

mod castors;
mod solution;
mod solve;
#[cfg(test)]
mod tests;
#[cfg(test)]
mod tests_hitch;

use crate::gearbox::TransmissionFriction;
use crate::robot::{BearingFriction, Robot, VerticalFriction, Wheel};
use serde::{Deserialize, Serialize};

pub use castors::Castors;
pub use solution::{Forces, Solution};

/// The robot as the inverse model sees it: every constant of table A.3,
/// A.5 and A.6 (thesis symbols), gathered once so a solve only does
/// arithmetic.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct InverseModel {
    /// Robot base: mass \[kg\], vertical inertia [kg m^2], mass centre `d`
    /// ahead of the logic centre and `h_b` below the wheel axis \[m\].
    pub m_b: f64,
    pub I_bzz: f64,
    pub d: f64,
    pub h_b: f64,
    /// Driving wheel: mass, radial (yaw) and axial (spin) inertia, radius,
    /// half track `b1`.
    pub m_w: f64,
    pub I_wxx: f64,
    pub I_wyy: f64,
    pub R: f64,
    pub b1: f64,
    /// Upper volume: mass, vertical inertia, mass centre from the base's.
    pub M_m: f64,
    pub I_mzz: f64,
    pub x_m: f64,
    pub y_m: f64,
    pub z_m: f64,
    /// The castors (table 3.6 with the forward model's geometry, see
    /// [`Castors`]).
    pub castors: Castors,
    /// Hitch: ahead of and left of the base's mass centre, and its height
    /// above the ground whichever way the robot file measures it (see the
    /// module doc) \[m\].
    pub x_L: f64,
    pub y_L: f64,
    pub z_L: f64,
    /// Gear ratio and spin inertia `J_spin = (J_mot + J_rid) n^2 + I_wyy`.
    pub n: f64,
    pub J_spin: f64,
    /// Each line's angular momentum relative to the base per unit wheel
    /// speed, `k` [kg m^2] in `R_a` (left, right), from the drive's layout
    /// ([`Transmission::drive_momentum`](crate::robot::Transmission::drive_momentum)).
    pub drive_momentum: [[f64; 3]; 2],
    /// Whether that layout is the coaxial one (for reports).
    pub coaxial_drive: bool,
    /// Gravity [m/s^2].
    pub g: f64,
    /// Vertical friction torque at the driving wheels' contacts (tests
    /// 5a-5b).
    pub vertical_friction: VerticalFriction,
    /// Motor + gearbox friction at the motor side (eq. 6.6) of the left and
    /// right drive, for `tau_m`.
    pub transmission: [TransmissionFriction; 2],
    /// Bearing friction of eq. 4.4-4.5, off (`None`) by default.
    pub bearing: Option<BearingFriction>,
    /// The safety check: static friction coefficient (eq. 4.3), the margin
    /// kept below the friction circle, and the motor torque limit [N m]
    /// (0: none).
    pub mu_s: f64,
    pub margin: f64,
    pub tau_m_max: f64,
}

impl InverseModel {
    /// The constants of `robot`, with the safety check of ch. 4.1 (a): the
    /// driving wheel's `wheel_contact.mu_s` (0.6, polyurethane on an
    /// industrial floor), a margin of 10 % below the friction circle, no
    /// motor torque limit, and the bearing friction off.
    pub fn new(robot: &Robot) -> Self {
        let (w, b, u, t) =
            (&robot.driving_wheel, &robot.base, &robot.upper_volume, &robot.transmission);
        let n = t.n;
        Self {
            m_b: b.m_b,
            I_bzz: b.I_bzz,
            d: b.d,
            h_b: b.h_b,
            m_w: w.m_w,
            I_wxx: w.I_wxx,
            I_wyy: robot.I_wyy(),
            R: w.R,
            b1: w.b1,
            M_m: u.M_m,
            I_mzz: u.I_mzz,
            x_m: u.x_m,
            y_m: u.y_m,
            z_m: u.z_m,
            castors: Castors::new(robot),
            x_L: robot.hitch.x_L,
            y_L: robot.hitch.y_L,
            z_L: robot.hitch.z_L_above_ground(w.R, b.h_b),
            n,
            J_spin: robot.J_tot(),
            drive_momentum: [Wheel::Left, Wheel::Right].map(|w| t.drive_momentum(w)),
            coaxial_drive: t.coaxial_drive,
            g: robot.g,
            vertical_friction: robot.vertical_friction,
            transmission: [t.friction(Wheel::Left), t.friction(Wheel::Right)],
            bearing: None,
            mu_s: robot.wheel_contact.mu_s,
            margin: 0.1,
            tau_m_max: 0.0,
        }
    }

    /// Checks the constants: masses, inertias, the torque limit and
    /// the castors' trail and lift `>= 0`; `R`, `b1`, `L1`, `n`, `g`, `mu_s`
    /// `> 0`; the margin in [0, 1); the friction lines and the vertical
    /// friction valid. The error names the constant.
    pub fn validate(&self) -> Result<(), String> {
        for (name, value) in [
            ("M_m", self.M_m),
            ("I_mzz", self.I_mzz),
            ("m_b", self.m_b),
            ("I_bzz", self.I_bzz),
            ("m_w", self.m_w),
            ("I_wxx", self.I_wxx),
            ("I_wyy", self.I_wyy),
            ("J_spin", self.J_spin),
            ("tau_m_max", self.tau_m_max),
            ("m_c", self.castors.m_c),
            ("b_c", self.castors.b_c),
            ("lift", self.castors.lift),
        ] {
            crate::non_negative(name, value)?;
        }
        for (name, value) in [
            ("R", self.R),
            ("b1", self.b1),
            ("L1", self.castors.L1),
            ("n", self.n),
            ("g", self.g),
            ("mu_s", self.mu_s),
        ] {
            crate::positive(name, value)?;
        }
        for (name, value) in [
            ("d", self.d),
            ("h_b", self.h_b),
            ("x_m", self.x_m),
            ("y_m", self.y_m),
            ("z_m", self.z_m),
            ("x_L", self.x_L),
            ("y_L", self.y_L),
            ("z_L", self.z_L),
            ("z_c", self.castors.z_c),
        ] {
            crate::require(value.is_finite(), name, value, "finite")?;
        }
        crate::require((0.0..1.0).contains(&self.margin), "margin", self.margin, "in [0, 1)")?;
        self.vertical_friction.validate().map_err(|e| format!("vertical_friction.{e}"))?;
        for friction in &self.transmission {
            friction.validate()?;
        }
        self.castors.wheel_contact.validate()?;
        self.castors.castor_contact.validate()?;
        Ok(())
    }
}
