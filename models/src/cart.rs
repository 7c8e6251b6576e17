//! A towed cart (the thesis's "library", ch. 4.5, eq. 4.25-4.26): a body
//! on self-aligning castors, pulled through a hitch rigid in yaw, so it
//! moves with the robot. Its castors carry its weight; what it gives the
//! robot is the force and vertical torque needed to accelerate it along
//! the robot's motion.
#![allow(non_snake_case)]

use crate::environment::Tow;
use crate::kinematics::Motion;
use crate::robot::Hitch;
use serde::{Deserialize, Serialize};

/// The cart and its payload, and where it is hitched.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Cart {
    /// Mass `m_L` \[kg\] and vertical inertia about its mass centre `I_Lzz`
    /// [kg m^2].
    pub m_L: f64,
    pub I_Lzz: f64,
    /// Mass centre from the hitch, `x_mL` forward and `y_mL` left \[m\].
    pub x_mL: f64,
    pub y_mL: f64,
}

impl Cart {
    /// What the cart hitched at `hitch` applies to the robot for `motion`
    /// with gravity `g_r` in the robot frame: eq. 4.25 solved for the
    /// robot's force and torque on the cart `(f_Lx, f_Ly, tau_Lz)`, and
    /// eq. 4.26 `f_tL = -f_L`. The hitch's height does not enter: the
    /// robot's balances take its moment ([`Hitch::z_L_above_ground`]).
    pub fn tow(&self, m: &Motion, g_r: [f64; 3], hitch: &Hitch) -> Tow {
        let (x, y) = (hitch.x_L + self.x_mL, hitch.y_L + self.y_mL);
        let w2 = m.omega * m.omega;
        let f_Lx = self.m_L * (m.v_dot - y * m.omega_dot - x * w2 - g_r[0]);
        let f_Ly = self.m_L * (m.v * m.omega - y * w2 + x * m.omega_dot - g_r[1]);
        let tau_Lz = self.I_Lzz * m.omega_dot + self.x_mL * f_Ly - self.y_mL * f_Lx;
        Tow { f_tLx: -f_Lx, f_tLy: -f_Ly, tau_tLz: -tau_Lz }
    }

    /// Checks the cart: mass and inertia non-negative, all finite; the
    /// error names the field.
    pub fn validate(&self) -> Result<(), String> {
        crate::non_negative("cart.m_L", self.m_L)?;
        crate::non_negative("cart.I_Lzz", self.I_Lzz)?;
        crate::require(self.x_mL.is_finite(), "cart.x_mL", self.x_mL, "finite")?;
        crate::require(self.y_mL.is_finite(), "cart.y_mL", self.y_mL, "finite")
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
        let cart = Cart { m_L: 100.0, I_Lzz: 30.0, x_mL: -0.7, y_mL: 0.0 };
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
    }
}
