//! The towed truck: a [`Cart`] on a compliant tow bar, for a truck the
//! robot pulls behind it rather than carries docked (`truck` module).
//!
//! The truck is a rigid body in the plane with its own state (`State::truck`
//! and `State::truck_rate`): its mass centre `C` on the plane, its heading
//! `ψ_L` and their rates. The cart description's hitch point is its eye
//! `E`, from which its mass centre lies at `[x_mL, y_mL]` in its own axes:
//! `C = E + R(ψ_L) [x_mL, y_mL]`. The bar joins `E` to the robot's hitch
//! `H` (the rod's tip, a chassis point at the height `z_L`) with a
//! spring-damper in the plane of zero length, and, optionally, a spring in
//! yaw:
//!
//! ```text
//! F = k_t (H − E) + c_t (v_H − v_E)          on the truck at E, horizontal (world)
//! τ = k_ψ wrap(ψ − ψ_L) + c_ψ (ω_z − r_L)     on the truck about z
//! c_t = 2 ζ_t √(k_t m_L),   c_ψ = 2 ζ_ψ √(k_ψ I_Lzz)
//! ```
//!
//! `ψ` is the robot's heading and `ω_z` the chassis's yaw rate (world). `k_ψ
//! = 0` (the default) is a pin: the truck swings freely about it and is
//! steered only by its castors' rolling resistance; a stiff bar with a stiff
//! yaw spring is the docked truck (the tests hold the two against each
//! other). The truck's motion, with its castors' rolling force `F_rr` and
//! its moment `M_rr` (`cart::castors`):
//!
//! ```text
//! m_L v_C' = F + F_rr + m_L g_h
//! I_Lzz r_L' = ((E − C) × F)_z + τ + M_rr
//! ```
//!
//! and the robot gets `−F` at `H` and `−τ` (eq. 4.26's `f_tL`, `τ_tLz`).
//! The bar's force depends on the state only, so the chassis's equations
//! stay the robot's own (no coupled solve, unlike the docked truck's). The
//! castors' loads balance the truck's pitch and roll as for the docked one
//! (`Cart::ground_with`, the inertial force `F + F_rr` in the truck's
//! axes): a horizontal pull's moment about the ground depends on its height
//! only, not on where in the plane it acts.
//!
//! # Where the truck stands
//!
//! A towed truck hangs off the robot: its hitch must be outside the
//! robot's footprint between the castors' swivel axes (`±L1` from the base's
//! mass centre) and the driving wheels (`±b1`), where a docked truck's rod
//! must be inside. At rest the bar carries the truck's weight along the
//! slope, stretched by `m_L g_h / k_t` (`TowedTruck::rest`).

// Thesis symbols (m_L, I_Lzz, …) keep their capitals.
#![allow(non_snake_case)]

use nalgebra::Vector3;

use super::chassis::ChassisMotion;
use super::parameters::TowBar;
use super::truck::TruckLoad;
use super::State;
use crate::cart::Cart;
use crate::robot::Robot;

/// The towed truck as the forward model sees it (module doc).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub(super) struct TowedTruck {
    pub(super) cart: Cart,
    /// The robot's hitch `H` \[m\], chassis frame.
    pub(super) hitch: Vector3<f64>,
    /// The hitch's height `z_L` \[m\] above the ground.
    pub(super) z_L: f64,
    /// The bar's stiffness `k_t` \[N/m\] and damping `c_t` \[N·s/m\] in the
    /// plane, and in yaw `k_ψ` [N·m/rad] and `c_ψ` [N·m·s/rad].
    pub(super) k: f64,
    pub(super) c: f64,
    pub(super) k_psi: f64,
    pub(super) c_psi: f64,
}

/// What the towed truck does at one state: its rates, and what it and the
/// robot exchange.
pub(super) struct Towing {
    /// The bar's force on the robot `−F` \[N\], world, acting at
    /// [`Self::hitch`].
    pub(super) force: Vector3<f64>,
    /// The robot's hitch `H` \[m\], world.
    pub(super) hitch: Vector3<f64>,
    /// The bar's vertical torque on the robot `−τ` [N·m].
    pub(super) torque: f64,
    /// The truck's accelerations `[v_Cx', v_Cy', r_L']` (world).
    pub(super) acceleration: [f64; 3],
    pub(super) load: TruckLoad,
}

impl TowedTruck {
    /// The truck `cart` towed on `bar` by `robot`, if the bar is on. The
    /// truck needs a mass and a yaw inertia, and the hitch must be off the
    /// robot (module doc); the errors name the field.
    pub(super) fn new(robot: &Robot, cart: &Cart, bar: &TowBar) -> Result<Option<Self>, String> {
        if !bar.enabled {
            return Ok(None);
        }
        crate::positive("cart.m_L", cart.m_L)
            .and_then(|_| crate::positive("cart.I_Lzz", cart.I_Lzz))
            .map_err(|e| format!("{e} (a truck on the tow bar is a body of its own)"))?;
        let h = &robot.hitch;
        let (L1, b1) = (robot.castor.L1, robot.driving_wheel.b1);
        if h.x_L.abs() < L1 && h.y_L.abs() < b1 {
            return Err(format!(
                "hitch.x_L = {} m, hitch.y_L = {} m: the hitch is inside the robot; a towed \
                 truck's hitch stands off the robot's footprint (|x_L| >= castor.L1 = {L1} m \
                 or |y_L| >= driving_wheel.b1 = {b1} m); a truck the robot carries is docked \
                 (tow_bar off)",
                h.x_L, h.y_L
            ));
        }
        let z_L = h.z_L_above_ground(robot.driving_wheel.R, robot.base.h_b);
        let hitch = Vector3::new(robot.base.d + h.x_L, h.y_L, z_L - robot.driving_wheel.R);
        Ok(Some(Self {
            cart: *cart,
            hitch,
            z_L,
            k: bar.k,
            c: 2.0 * bar.zeta * (bar.k * cart.m_L).sqrt(),
            k_psi: bar.k_psi,
            c_psi: 2.0 * bar.zeta_psi * (bar.k_psi * cart.I_Lzz).sqrt(),
        }))
    }

    /// The eye `E − C` \[m\] from the truck's mass centre at heading `ψ_L`
    /// (`sin`, `cos`), world: `−R(ψ_L) [x_mL, y_mL]`.
    fn eye(&self, (sin, cos): (f64, f64)) -> [f64; 2] {
        let (x, y) = (self.cart.x_mL, self.cart.y_mL);
        [-(cos * x - sin * y), -(sin * x + cos * y)]
    }

    /// The truck's pose `[x_C, y_C, ψ_L]` at rest behind the robot's hitch
    /// at `hitch` (world) with the heading `psi`, the bar stretched by the
    /// weight along the slope `g` (world): `E = H + m_L g_h / k_t`.
    pub(super) fn rest(&self, hitch: &Vector3<f64>, psi: f64, g: &Vector3<f64>) -> [f64; 3] {
        let stretch = self.cart.m_L / self.k;
        let e = self.eye(psi.sin_cos());
        [hitch.x + g.x * stretch - e[0], hitch.y + g.y * stretch - e[1], psi]
    }

    /// The bar's forces, the castors' loads and the truck's accelerations
    /// at state `s` with the chassis in motion `m`, gravity `g` (world).
    pub(super) fn towing(&self, s: &State, m: &ChassisMotion, g: &Vector3<f64>) -> Towing {
        let cart = &self.cart;
        let [x, y, psi_L] = s.truck;
        let [vx, vy, r_L] = s.truck_rate;
        let (sin, cos) = psi_L.sin_cos();
        let e = self.eye((sin, cos));
        let H = m.point(&self.hitch);
        let v_H = m.velocity(&H);
        let (E, v_E) = ([x + e[0], y + e[1]], [vx - r_L * e[1], vy + r_L * e[0]]);
        let F = [0, 1].map(|i| self.k * (H[i] - E[i]) + self.c * (v_H[i] - v_E[i]));
        let (rot, w_z) = (&m.rot, m.w.z);
        let tau = if self.k_psi > 0.0 {
            let d = rot[(1, 0)].atan2(rot[(0, 0)]) - psi_L;
            self.k_psi * d.sin().atan2(d.cos()) + self.c_psi * (w_z - r_L)
        } else {
            0.0
        };
        // The castors in the truck's axes.
        let to_truck = |v: [f64; 2]| [cos * v[0] + sin * v[1], cos * v[1] - sin * v[0]];
        let F_t = to_truck(F);
        let pull = |drag: [f64; 2]| [F_t[0] + drag[0], F_t[1] + drag[1]];
        let ground = cart.ground_with(pull, to_truck([vx, vy]), r_L, g.z, self.z_L);
        let [dx, dy] = ground.drag;
        let drag = [cos * dx - sin * dy, sin * dx + cos * dy];
        let acceleration = [
            (F[0] + drag[0]) / cart.m_L + g.x,
            (F[1] + drag[1]) / cart.m_L + g.y,
            (e[0] * F[1] - e[1] * F[0] + tau + ground.moment) / cart.I_Lzz,
        ];
        // Eq. 4.26 in the robot's heading frame on the plane.
        let ex = Vector3::new(rot[(0, 0)], rot[(1, 0)], 0.0).normalize();
        let f_tL = [-(F[0] * ex.x + F[1] * ex.y), -(F[1] * ex.x - F[0] * ex.y)];
        Towing {
            force: Vector3::new(-F[0], -F[1], 0.0),
            hitch: H,
            torque: -tau,
            acceleration,
            load: TruckLoad { f_tL, tau_tLz: -tau, castor_F_n: ground.N },
        }
    }
}
