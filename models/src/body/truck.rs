//! The docked truck (the thesis's loaded library, ch. 4.5 and 8.1) in the
//! forward model: a [`Cart`] held by the robot's rod, rigid in the plane.
//!
//! "The track is integral to the robot due to the docking structures"
//! (ch. 8.1): the truck's mass centre `C` moves horizontally with the rod's
//! chassis point at the hitch height, and the truck turns with the robot.
//! Its castors carry its weight (the thesis's self-aligning castors, `cart`
//! module), so the truck neither rolls nor pitches and what it adds to the
//! chassis's equations of motion is its horizontal inertia and yaw
//! inertia, its weight's component along the slope, and, with `c_rr > 0`,
//! its castors' rolling resistance.
//!
//! # Equations (Kane's method on the chassis's speeds)
//!
//! With the chassis's generalised speeds `u = (v_G, ω)` (world velocity of
//! its mass centre, body angular velocity), the truck's yaw rate and the
//! horizontal velocity of its mass centre, the rod tip's plus the swing of
//! the offset `d = P R (C − H)` about it, are linear in `u`:
//!
//! ```text
//! r   = e_zᵀ R ω                       = j_r u,   j_r = [0, e_zᵀ R]
//! v_C = P (v_G + R (ω × ρ)) + r e_z × d = J_v u,   J_v = [P, −P R [ρ]×] + (e_z × d) j_r
//! ```
//!
//! `ρ` the rod tip from the chassis mass centre (chassis frame), `R` the
//! chassis's attitude, `P = diag(1, 1, 0)` the ground plane's projection.
//! The truck is held at the rod's tip: a pitching chassis tilts the rod,
//! not the truck, whose pull stays at the rod's height. The rates add
//! `a_b = P (ω_w × (ω_w × R ρ)) − r² d` (`ω_w = R ω`) to `J_v u'` and
//! nothing to `j_r u'`. The truck's inertia forces, projected on the
//! chassis's speeds, add to the chassis's mass matrix and right-hand side:
//!
//! ```text
//! (M_chassis + m_L J_vᵀ J_v + I_Lzz j_rᵀ j_r) u' = Q_chassis + J_vᵀ m_L (P g − a_b)
//! ```
//!
//! a 6 × 6 symmetric positive definite system (Cholesky). The castors'
//! rolling force `F_rr` and its moment `M_rr` about the mass centre add
//! `J_vᵀ F_rr + j_rᵀ M_rr` to the right; they depend on the loads, which
//! depend on `u'`, so the system is solved again with them, [`PASSES`]
//! times. The hitch's force on the truck is then `f_L = m_L (a_C − P g) −
//! F_rr` (eq. 4.25), its torque about the rod `τ_Lz = I_Lzz r' + (d ×
//! f_L)_z − M_rr`; the robot gets `f_tL = −f_L`, `τ_tLz = −τ_Lz` (eq. 4.26)
//! at the rod's tip.
//!
//! # Where the rod is
//!
//! The hitch of the robot set (`x_L`, `y_L` from the base's mass centre,
//! `z_L` from [`Hitch::z_L_above_ground`]) in the chassis frame: `[d + x_L,
//! y_L, z_L − R]`. The inverse model's [`Cart::tow`] takes `x_L` from the
//! logic centre: the same point while `d = 0`, as for both robot sets.

// Thesis symbols (m_L, I_Lzz, …) keep their capitals.
#![allow(non_snake_case)]

use std::ops::AddAssign;

use nalgebra::{Matrix3, Matrix6, SMatrix, Vector3, Vector6};

use super::chassis::{Chassis, ChassisMotion};
use super::Body;
use crate::cart::castors::PASSES;
use crate::cart::Cart;
use crate::robot::Robot;

/// The truck as the chassis's equations see it (module doc).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub(super) struct DockedTruck {
    pub(super) cart: Cart,
    /// The rod's tip `H` \[m\], chassis frame.
    pub(super) hitch: Vector3<f64>,
    /// The truck's mass centre `C` at the rod's height \[m\], chassis frame
    /// (its offset from the rod `C − H` is horizontal).
    pub(super) centre: Vector3<f64>,
    /// The rod's height `z_L` \[m\] above the ground.
    pub(super) z_L: f64,
}

/// What the truck exchanges with the robot at one evaluation.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub(super) struct TruckLoad {
    /// Force of the truck on the robot, `[f_tLx, f_tLy]` \[N\], along and
    /// left of the robot's heading on the plane.
    pub(super) f_tL: [f64; 2],
    /// Vertical torque of the truck on the robot `τ_tLz` [N·m].
    pub(super) tau_tLz: f64,
    /// Normal forces \[N\] of the truck's castors (`cart::CASTORS` order).
    pub(super) castor_F_n: [f64; 4],
}

/// The chassis's accelerations `u' = (v_G', ω')` with the truck.
pub(super) struct Accelerations {
    pub(super) v_dot: Vector3<f64>,
    pub(super) w_dot: Vector3<f64>,
    pub(super) load: TruckLoad,
}

impl Accelerations {
    /// What a singular mass matrix gives: NaN, which the integrator's
    /// finiteness check reports with the state's name.
    fn nan() -> Self {
        let nan = Vector3::repeat(f64::NAN);
        let load = TruckLoad { f_tL: [f64::NAN; 2], tau_tLz: f64::NAN, castor_F_n: [f64::NAN; 4] };
        Self { v_dot: nan, w_dot: nan, load }
    }
}

impl DockedTruck {
    /// The truck `cart` docked on `robot`, if it has a mass or an inertia.
    /// The rod stands on the robot: within its footprint between the
    /// castors' swivel axes (`±L1` from the base's mass centre) and the
    /// driving wheels (`±b1`); elsewhere it is refused by name.
    pub(super) fn new(robot: &Robot, cart: &Cart) -> Result<Option<Self>, String> {
        if !cart.is_present() {
            return Ok(None);
        }
        let h = &robot.hitch;
        let (L1, b1) = (robot.castor.L1, robot.driving_wheel.b1);
        for (name, value, half) in [("hitch.x_L", h.x_L, L1), ("hitch.y_L", h.y_L, b1)] {
            if value.abs() > half {
                return Err(format!(
                    "{name} = {value} m: a docked truck's rod stands on the robot, within {half} m \
                     of its centre (castor.L1 ahead and behind, driving_wheel.b1 aside)"
                ));
            }
        }
        let z_L = h.z_L_above_ground(robot.driving_wheel.R, robot.base.h_b);
        let hitch = Vector3::new(robot.base.d + h.x_L, h.y_L, z_L - robot.driving_wheel.R);
        let centre = hitch + Vector3::new(cart.x_mL, cart.y_mL, 0.0);
        Ok(Some(Self { cart: *cart, hitch, centre, z_L }))
    }

    /// Solves the chassis's Newton–Euler equations with the truck (module
    /// doc) for the chassis `ch` in motion `m`, the contacts' total force
    /// `force` (world), the body-frame right-hand side of Euler's equation
    /// `moment` (`M − ω × I ω`) and gravity `g` (world). With rolling
    /// resistance the castors' loads and forces depend on the accelerations
    /// solved for: [`PASSES`] passes of the fixed point, the same mass
    /// matrix factored once.
    pub(super) fn accelerations(
        &self,
        ch: &Chassis,
        m: &ChassisMotion,
        force: &Vector3<f64>,
        moment: &Vector3<f64>,
        g: &Vector3<f64>,
    ) -> Accelerations {
        let (m_L, I_L) = (self.cart.m_L, self.cart.I_Lzz);
        let P = Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, 0.0));
        let rot = &m.rot;
        let rho = self.hitch - ch.centre;
        // The yaw row, then the rod tip's horizontal velocity and the
        // offset's swing about it.
        let mut j_r = SMatrix::<f64, 1, 6>::zeros();
        j_r.fixed_view_mut::<1, 3>(0, 3).copy_from(&rot.row(2));
        let d = P * (rot * (self.centre - self.hitch));
        let swing = Vector3::z().cross(&d);
        let mut J_v = swing * j_r;
        J_v.fixed_view_mut::<3, 3>(0, 0).add_assign(&P);
        J_v.fixed_view_mut::<3, 3>(0, 3).add_assign(&(-P * rot * rho.cross_matrix()));
        let a_b = P * m.w.cross(&m.w.cross(&(rot * rho))) - d * m.w.z * m.w.z;

        let mut M = Matrix6::zeros();
        M.fixed_view_mut::<3, 3>(0, 0).copy_from(&(Matrix3::identity() * ch.mass));
        M.fixed_view_mut::<3, 3>(3, 3).copy_from(&ch.inertia);
        M += J_v.transpose() * J_v * m_L + j_r.transpose() * j_r * I_L;
        let mut Q = Vector6::zeros();
        Q.fixed_rows_mut::<3>(0).copy_from(&(force + g * ch.mass));
        Q.fixed_rows_mut::<3>(3).copy_from(moment);
        Q += J_v.transpose() * ((P * g - a_b) * m_L);
        let Some(cholesky) = M.cholesky() else {
            return Accelerations::nan();
        };
        let mut u_dot = cholesky.solve(&Q);

        // The truck stands level on the plane: its frame is the robot's
        // heading, not the chassis's tilt.
        let ex = Vector3::new(rot[(0, 0)], rot[(1, 0)], 0.0).normalize();
        let ey = Vector3::z().cross(&ex);
        let planar = |v: &Vector3<f64>| [v.dot(&ex), v.dot(&ey)];
        let w_b = rot.transpose() * m.w;
        let u = Vector6::new(m.v.x, m.v.y, m.v.z, w_b.x, w_b.y, w_b.z);
        let (v_C, r) = (planar(&(J_v * u)), (j_r * u)[0]);
        let inertia = |u_dot: &Vector6<f64>| planar(&((J_v * u_dot + a_b - P * g) * m_L));
        let mut ground = self.cart.ground(inertia(&u_dot), v_C, r, g.z, self.z_L);
        if self.cart.c_rr > 0.0 {
            for _ in 0..PASSES {
                let drag = ex * ground.drag[0] + ey * ground.drag[1];
                let mut Q_rr = J_v.transpose() * drag;
                Q_rr += j_r.transpose() * ground.moment;
                u_dot = cholesky.solve(&(Q + Q_rr));
                ground = self.cart.ground(inertia(&u_dot), v_C, r, g.z, self.z_L);
            }
        }
        let r_dot = (j_r * u_dot)[0];
        let f = inertia(&u_dot);
        let f_L = [f[0] - ground.drag[0], f[1] - ground.drag[1]];
        // d × f_L about z, d in the truck's axes: [x_mL, y_mL] turned by ψ.
        let tau_Lz =
            I_L * r_dot + self.cart.x_mL * f_L[1] - self.cart.y_mL * f_L[0] - ground.moment;
        let load = TruckLoad { f_tL: [-f_L[0], -f_L[1]], tau_tLz: -tau_Lz, castor_F_n: ground.N };
        Accelerations {
            v_dot: u_dot.fixed_rows::<3>(0).into_owned(),
            w_dot: u_dot.fixed_rows::<3>(3).into_owned(),
            load,
        }
    }

    /// The truck's mass-centre position `[x, y]` \[m\] on the ground (world)
    /// for the chassis at `r_G` with attitude `rot`: the rod tip's, and the
    /// offset along the robot's heading.
    pub(super) fn position(
        &self,
        r_G: &Vector3<f64>,
        rot: &Matrix3<f64>,
        c_G: &Vector3<f64>,
    ) -> [f64; 2] {
        let tip = r_G + rot * (self.hitch - c_G);
        let (x, y) = (self.cart.x_mL, self.cart.y_mL);
        let heading = Vector3::new(rot[(0, 0)], rot[(1, 0)], 0.0).normalize();
        let (c, s) = (heading.x, heading.y);
        [tip.x + c * x - s * y, tip.y + s * x + c * y]
    }
}

impl Body {
    /// Force `[f_tLx, f_tLy]` \[N\] of the truck on the robot at the hitch,
    /// robot frame (eq. 4.26; zero without a truck), docked or towed.
    pub fn f_tL(&self) -> [f64; 2] {
        self.out.truck.f_tL
    }

    /// Vertical torque `τ_tLz` [N·m] of the truck on the robot.
    pub fn tau_tLz(&self) -> f64 {
        self.out.truck.tau_tLz
    }

    /// Normal forces \[N\] of the truck's castors (front-left, front-right,
    /// rear-left, rear-right; `cart` module); zero without a truck.
    pub fn truck_Fz(&self) -> [f64; 4] {
        self.out.truck.castor_F_n
    }

    /// The truck's pose `(x, y, psi)`: its mass centre on the plane \[m\]
    /// and its heading: the robot's when docked (rigid in yaw), its own on
    /// the tow bar. Without a truck, the robot's pose.
    pub fn truck_pose(&self) -> crate::kinematics::Pose {
        let [x, y] = self.out.truck_position;
        let psi = if self.is_towing() { self.state.truck[2] } else { self.psi() };
        crate::kinematics::Pose { x, y, psi }
    }

    /// Whether a truck is docked or towed.
    pub fn has_truck(&self) -> bool {
        self.model.truck.is_some() || self.is_towing()
    }

    /// Whether the truck is on the tow bar (`tow_bar` module).
    pub fn is_towing(&self) -> bool {
        self.model.towed.is_some()
    }
}
