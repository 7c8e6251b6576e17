//! A towed or docked cart (the thesis's "library" or "truck", ch. 4.5, eq.
//! 4.25-4.26): a rectangular base on four castors, pulled through a hitch
//! rigid in yaw ("the track is integral to the robot", ch. 8.1), so it
//! moves with the robot as one planar body. Its castors carry its weight;
//! what it gives the robot is the force and vertical torque needed to
//! accelerate it along the robot's motion.
//!
//! # Both models, one cart
//!
//! The inverse model takes the cart's load at the hitch from [`Cart::tow`]
//! (eq. 4.25); the forward model (`body::truck`) adds the same mass, yaw
//! inertia and mass centre to the chassis's equations of motion, rigidly in
//! the plane, or, with its tow bar on (`body::tow_bar`), moves the cart as
//! a body of its own pulled through a spring-damper at the hitch, for a
//! cart towed behind rather than docked. In both the castors are the thesis's: instantaneously self
//! aligning ("the only forces acting on the mass are the ones exchanged
//! with the robot"), carrying the cart's weight as [`Cart::castor_loads`]
//! says; both models can add their rolling resistance `c_rr`
//! ([`Cart::ground`]).
//!
//! # The castors
//!
//! In `castors`: where they stand, how they share the cart's weight, and
//! their rolling resistance (off by default, as the thesis has it).
#![allow(non_snake_case)]

pub mod castors;

pub use castors::Ground;

use crate::environment::Tow;
use crate::kinematics::Motion;
use crate::robot::Hitch;
use serde::{Deserialize, Serialize};

/// The cart and its payload, where it is hitched and where its castors are.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Cart {
    /// Mass `m_L` \[kg\] and vertical inertia about its mass centre `I_Lzz`
    /// [kg m^2]; `m_L = 0`: no cart.
    pub m_L: f64,
    pub I_Lzz: f64,
    /// Mass centre from the hitch, `x_mL` forward and `y_mL` left \[m\].
    pub x_mL: f64,
    pub y_mL: f64,
    /// Mass-centre height `h_L` \[m\] above the ground (the castors' load
    /// transfer only).
    pub h_L: f64,
    /// Centre of the castors' rectangle from the mass centre, forward
    /// `x_cL` and left `y_cL` \[m\], and its half length `a_cL` and half
    /// width `b_cL` \[m\]: the castors' contacts at `(x_cL ± a_cL, y_cL ±
    /// b_cL)` from the mass centre, which must lie inside them.
    pub x_cL: f64,
    pub y_cL: f64,
    pub a_cL: f64,
    pub b_cL: f64,
    /// Rolling resistance coefficient `c_rr` \[1\] of its castors: each
    /// resists its rolling with `c_rr N_i` (`castors`); 0, the default:
    /// the thesis's frictionless castors.
    pub c_rr: f64,
}

impl Default for Cart {
    /// No cart (`m_L = I_Lzz = 0`). Its geometry, when one is given a mass:
    /// the mass centre on the hitch, 0.6 m high, centred on a 1.2 m × 0.8 m
    /// rectangle of castors (a pallet-sized truck the robot docks under;
    /// the thesis gives no dimensions).
    fn default() -> Self {
        Self::NONE
    }
}

impl Cart {
    /// [`Cart::default`], as a constant.
    pub const NONE: Cart = Cart {
        m_L: 0.0,
        I_Lzz: 0.0,
        x_mL: 0.0,
        y_mL: 0.0,
        h_L: 0.6,
        x_cL: 0.0,
        y_cL: 0.0,
        a_cL: 0.6,
        b_cL: 0.4,
        c_rr: 0.0,
    };
}

/// One row of the cart's description: a field by its FMU parameter name.
#[derive(Debug, Clone, Copy)]
pub struct Field {
    /// FMU parameter name, e.g. `m_L`.
    pub name: &'static str,
    /// FMI unit name.
    pub unit: &'static str,
    /// Symbol, meaning and source.
    pub description: &'static str,
    /// Smallest value (`None`: signed).
    pub min: Option<f64>,
    pub get: fn(&Cart) -> f64,
    pub set: fn(&mut Cart, f64),
}

macro_rules! field {
    ($name:ident, $unit:literal, $min:expr, $description:literal) => {
        Field {
            name: stringify!($name),
            unit: $unit,
            description: $description,
            min: $min,
            get: |c| c.$name,
            set: |c, v| c.$name = v,
        }
    };
}

/// Every field of the cart by name: the rows every unit that knows the
/// cart serves as parameters (InverseDynamics, AgvBody), so one set of
/// names binds both models to the same cart.
pub const FIELDS: &[Field] = &[
    field!(m_L, "kg", Some(0.0), "cart's mass with its payload m_L; 0 = no cart (eq. 4.25)"),
    field!(
        I_Lzz,
        "kg.m2",
        Some(0.0),
        "cart's vertical inertia about its mass centre I_Lzz (eq. 4.25)"
    ),
    field!(x_mL, "m", None, "cart's mass centre ahead of the hitch x_mL (eq. 4.25)"),
    field!(y_mL, "m", None, "cart's mass centre left of the hitch y_mL (eq. 4.25)"),
    field!(
        h_L,
        "m",
        Some(0.0),
        "cart's mass-centre height above the ground (its castors' load transfer)"
    ),
    field!(x_cL, "m", None, "centre of the cart's castor rectangle ahead of its mass centre"),
    field!(y_cL, "m", None, "centre of the cart's castor rectangle left of its mass centre"),
    field!(
        a_cL,
        "m",
        Some(0.0),
        "half length of the cart's castor rectangle (castors at x_cL +- a_cL)"
    ),
    field!(
        b_cL,
        "m",
        Some(0.0),
        "half width of the cart's castor rectangle (castors at y_cL +- b_cL)"
    ),
    field!(
        c_rr,
        "",
        Some(0.0),
        "rolling resistance coefficient of the cart's castors (0: frictionless, the thesis's)"
    ),
];

/// The cart's castors in [`Cart::castor_loads`]' order.
pub const CASTORS: [&str; 4] = ["front-left", "front-right", "rear-left", "rear-right"];

impl Cart {
    /// Whether there is a cart: a mass or an inertia.
    pub fn is_present(&self) -> bool {
        self.m_L > 0.0 || self.I_Lzz > 0.0
    }

    /// What the cart hitched at `hitch` applies to the robot for `motion`
    /// with gravity `g_r` in the robot frame: eq. 4.25 solved for the
    /// robot's force and torque on the cart `(f_Lx, f_Ly, tau_Lz)`, and
    /// eq. 4.26 `f_tL = -f_L`. The castors' rolling resistance
    /// ([`Self::ground`], zero unless `c_rr > 0`) adds to what the robot
    /// pulls. The hitch's height enters only the castors' loads: the
    /// robot's balances take its moment ([`Hitch::z_L_above_ground`]).
    pub fn tow(&self, m: &Motion, g_r: [f64; 3], hitch: &Hitch) -> Tow {
        let (x, y) = (hitch.x_L + self.x_mL, hitch.y_L + self.y_mL);
        let w2 = m.omega * m.omega;
        let a = [m.v_dot - y * m.omega_dot - x * w2, m.v * m.omega - y * w2 + x * m.omega_dot];
        let inertia = [self.m_L * (a[0] - g_r[0]), self.m_L * (a[1] - g_r[1])];
        // Without rolling resistance the castors' loads do not enter.
        let (drag, moment) = if self.c_rr > 0.0 {
            let v_C = [m.v - y * m.omega, x * m.omega];
            let ground = self.ground(inertia, v_C, m.omega, g_r[2], hitch.z_L);
            (ground.drag, ground.moment)
        } else {
            ([0.0; 2], 0.0)
        };
        let f_Lx = inertia[0] - drag[0];
        let f_Ly = inertia[1] - drag[1];
        let tau_Lz = self.I_Lzz * m.omega_dot + self.x_mL * f_Ly - self.y_mL * f_Lx - moment;
        Tow { f_tLx: -f_Lx, f_tLy: -f_Ly, tau_tLz: -tau_Lz }
    }

    /// Checks the cart: mass and inertia non-negative, all finite; a cart
    /// with a mass stands on a rectangle of castors (`a_cL`, `b_cL` > 0,
    /// `h_L` >= 0) whose centre `(x_cL, y_cL)` is less than the half sizes
    /// from its mass centre. The error names the field.
    pub fn validate(&self) -> Result<(), String> {
        crate::non_negative("cart.m_L", self.m_L)?;
        crate::non_negative("cart.I_Lzz", self.I_Lzz)?;
        for (name, v) in [("cart.x_mL", self.x_mL), ("cart.y_mL", self.y_mL)] {
            crate::require(v.is_finite(), name, v, "finite")?;
        }
        for (name, v) in [("cart.x_cL", self.x_cL), ("cart.y_cL", self.y_cL)] {
            crate::require(v.is_finite(), name, v, "finite")?;
        }
        crate::non_negative("cart.h_L", self.h_L)?;
        crate::non_negative("cart.c_rr", self.c_rr)?;
        if self.m_L == 0.0 {
            return Ok(());
        }
        crate::positive("cart.a_cL", self.a_cL)?;
        crate::positive("cart.b_cL", self.b_cL)?;
        let inside = |name: &str, offset: f64, half: &str, size: f64| {
            if offset.abs() < size {
                return Ok(());
            }
            Err(format!(
                "{name} = {offset}: the cart's mass centre is {} m from the centre of its \
                 castors, outside their support ({half} = {size} m): its weight would tip it",
                offset.abs()
            ))
        };
        inside("cart.x_cL", self.x_cL, "cart.a_cL", self.a_cL)?;
        inside("cart.y_cL", self.y_cL, "cart.b_cL", self.b_cL)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const FLAT: [f64; 3] = [0.0, 0.0, -9.81];

    #[test]
    fn a_cart_resists_acceleration_with_its_inertia() {
        let cart = Cart { m_L: 200.0, ..Cart::default() };
        let hitch = Hitch { x_L: -0.3, ..Hitch::default() };
        let go = Motion { v: 0.5, v_dot: 0.4, omega: 0.0, omega_dot: 0.0 };
        let tow = cart.tow(&go, FLAT, &hitch);
        assert_eq!((tow.f_tLx, tow.f_tLy, tow.tau_tLz), (-80.0, 0.0, 0.0));
        // Downhill (gravity along +x in the robot frame) the cart pushes.
        let tow = cart.tow(&Motion { v_dot: 0.0, ..go }, [1.0, 0.0, -9.76], &hitch);
        assert_eq!(tow.f_tLx, 200.0);
    }

    #[test]
    fn in_a_steady_turn_the_cart_needs_its_centripetal_force() {
        // Mass centre 1 m behind the logic centre; turning left at 0.5 rad/s
        // at 0.5 m/s: acceleration v omega (left) - x omega^2 (forward).
        let cart = Cart { m_L: 100.0, I_Lzz: 30.0, x_mL: -0.7, y_mL: 0.0, ..Cart::NONE };
        let hitch = Hitch { x_L: -0.3, z_L: 0.0, ..Hitch::default() };
        let turn = Motion { v: 0.5, v_dot: 0.0, omega: 0.5, omega_dot: 0.0 };
        let tow = cart.tow(&turn, FLAT, &hitch);
        assert!((tow.f_tLx + 100.0 * 0.25).abs() < 1e-12, "{}", tow.f_tLx);
        assert!((tow.f_tLy + 100.0 * 0.25).abs() < 1e-12, "{}", tow.f_tLy);
        // The lateral force at the hitch, 0.7 m ahead of the cart's mass
        // centre, would turn it: the rigid hitch holds it with a torque.
        assert!((tow.tau_tLz - 0.7 * 100.0 * 0.25).abs() < 1e-12, "{}", tow.tau_tLz);
    }

    #[test]
    fn impossible_carts_are_refused_by_name() {
        let err = Cart { m_L: -1.0, ..Cart::default() }.validate().unwrap_err();
        assert!(err.contains("cart.m_L") && err.contains("-1"), "{err}");
        let err = Cart { m_L: 100.0, y_cL: 0.5, ..Cart::default() }.validate().unwrap_err();
        assert!(err.contains("cart.y_cL") && err.contains("cart.b_cL = 0.4"), "{err}");
    }
}
