//! Contact of a wheel (a cylinder of radius `ρ` and length `s`) with the
//! ground plane `z = 0` of the world frame, normal `n = e_z` (thesis ch. 3.1,
//! 3.3; the laws are [`crate::contact`]'s).
//!
//! # Where the wheel touches
//!
//! The cylinder's axle `a` (unit, world) and centre `c` fix, in the wheel's
//! plane, the downward radial direction
//!
//! ```text
//! u = normalize(−n + (n·a) a)           (the lowest point of a rim circle is c_j + ρ u)
//! ```
//!
//! A rolled wheel (`n·a ≠ 0`) touches first with one rim edge. The two rim
//! circles at `ξ = ±s/2` along the axle have the lowest points and
//! penetrations
//!
//! ```text
//! p_j = c + ξ_j a + ρ u,     δ_j = −p_j · n,     δ_j' = −v(p_j) · n
//! ```
//!
//! `v(p)` being the velocity of the body point at `p` (the wheel's spin
//! moves the rim along itself and adds nothing normal: `(a × u)·n = 0`).
//!
//! # Normal force: the width shared by the two edges
//!
//! A single lowest point would jump from one edge to the other as the roll
//! angle crosses zero, moving the force by `s` across the wheel: with `s_w =
//! 5 cm` and 300 N that is a 7.5 N·m step of each wheel's roll moment at
//! the level attitude the robot sits in: it moves about 30 N (10 %) between
//! the wheels at rest, with the sign of a roll of micro-radians, and makes
//! the right-hand side discontinuous. The width is
//! therefore shared by its two edges, each carrying half of table 3.11's law
//! (trapezoidal rule across the width):
//!
//! ```text
//! F_n = ½ F(δ_1, δ_1') + ½ F(δ_2, δ_2')       F = Contact::normal_force (eq. 3.1)
//! p   = (F_1 p_1 + F_2 p_2) / F_n              the point the contact force acts at
//! ```
//!
//! At equal penetration (a level wheel) this is eq. 3.1 exactly, so the static
//! penetrations are `Contact::static_penetration`'s; a small roll moves `p`
//! smoothly across the width, and a wheel rolled so far that one edge lifts
//! is carried by the other edge alone, as the rim edge of a rigid cylinder is.
//!
//! # Friction at a driving wheel
//!
//! The slip is the full 2-D velocity of the wheel's material point at `p`
//! relative to the ground, in the tangent basis `t_1 = normalize(a × n)`
//! (rolling direction, forward), `t_2 = n × t_1` (lateral, left):
//!
//! ```text
//! v_p   = v(p) + θ' a × (p − c)                   chassis motion and spin
//! slip  = [v_p · t_1, v_p · t_2]
//! F_t   = mu_scale Contact::friction_force(slip, F_n)     (ch. 3.1.2)
//! T_z   = mu_scale VerticalFriction::torque(ω·n, F_n)   about n (tests 5a-5b)
//! ```
//!
//! `p` lies on the undeformed rim, at radius `R` from the axle, so rolling
//! without slip is `θ' = v/R`, eq. 5.1's kinematics (a rolling radius of `R
//! − δ` would put 0.4 % between the forward and the inverse model).
//! Friction acts at `p` with the total normal force: spreading it over the
//! two edges would add a spin torque of the width (`2 · ½ F_n 1.5 μ_s/v_s ·
//! (s/2)² ω`, six times test 5b's `c F_n ω`), while the patch's spin
//! resistance is the thesis's lumped `T_z`, the inverse model's law (test
//! 5b's linear arm, test 5a's Coulomb one as an option). `mu_scale` scales every friction
//! of the patch (a drop of grip lowers `μ` of both; the thesis reads `c` as
//! `μ R_contact`).

// Thesis symbols (F_n, T_z, …) keep their capitals.
#![allow(non_snake_case)]

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use crate::contact::{Contact, VerticalFriction};

/// Ground normal `n`.
#[inline]
pub fn normal() -> Vector3<f64> {
    Vector3::z()
}

/// The lowest points of a cylinder's two rim circles.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rim {
    /// Cylinder centre `c` \[m\], world.
    pub centre: Vector3<f64>,
    /// Unit axle `a`, world.
    pub axle: Vector3<f64>,
    /// Lowest points `p_1, p_2` \[m\] of the rim circles at `∓ s/2`.
    pub points: [Vector3<f64>; 2],
    /// Their penetrations `δ_j = −p_j · n` \[m\].
    pub delta: [f64; 2],
}

impl Rim {
    /// The rim of a cylinder with centre `centre`, unit axle `axle`, radius
    /// `radius` and half length `half_length` \[m\].
    #[inline]
    pub fn new(centre: Vector3<f64>, axle: Vector3<f64>, radius: f64, half_length: f64) -> Self {
        let n = normal();
        let down = axle * axle.dot(&n) - n;
        let norm = down.norm();
        // An upright axle (the wheel lying flat): any radial direction.
        let u = if norm > 1e-9 { down / norm } else { axle.cross(&Vector3::x()).normalize() };
        let points = [-half_length, half_length].map(|xi| centre + axle * xi + u * radius);
        Self { centre, axle, points, delta: points.map(|p| -p.dot(&n)) }
    }

    /// Deepest penetration \[m\] of the two edges.
    #[inline]
    pub fn depth(&self) -> f64 {
        self.delta[0].max(self.delta[1])
    }

    /// The normal force of `contact` shared by the two edges, for the body
    /// point velocity `velocity` (module doc). NaN in the state gives a NaN
    /// force.
    #[inline]
    pub fn patch(
        &self,
        contact: &Contact,
        velocity: impl Fn(&Vector3<f64>) -> Vector3<f64>,
    ) -> Patch {
        let n = normal();
        let F = [0, 1].map(|j| {
            let delta_dot = -velocity(&self.points[j]).dot(&n);
            0.5 * contact.normal_force(self.delta[j], delta_dot)
        });
        let F_n = F[0] + F[1];
        let point = if F_n > 0.0 {
            (self.points[0] * F[0] + self.points[1] * F[1]) / F_n
        } else {
            (self.points[0] + self.points[1]) * 0.5
        };
        Patch { F_n, point }
    }
}

/// The normal force of a contact and where it acts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Patch {
    /// Normal force `F_n` \[N\] on the wheel, along `n`.
    pub F_n: f64,
    /// Its point of application `p` \[m\], world.
    pub point: Vector3<f64>,
}

/// The ground's action on a driving wheel.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct WheelLoad {
    /// Contact force (normal + friction) \[N\], world, acting at `point`.
    pub force: Vector3<f64>,
    /// Point of application `p` \[m\], world.
    pub point: Vector3<f64>,
    /// Vertical friction torque `T_z n` \[N·m\], world.
    pub torque: Vector3<f64>,
    /// Normal force `F_n` \[N\].
    pub F_n: f64,
    /// Slip speed `|slip|` \[m/s\] at `p`.
    pub slip: f64,
}

/// The ground's force and torque on a driving wheel with rim `rim`, spin
/// rate `spin` \[rad/s\] about its axle relative to the chassis, chassis
/// angular velocity `w` \[rad/s\] (world) and chassis point velocity
/// `velocity` (module doc).
#[inline]
pub fn driving_wheel(
    rim: &Rim,
    contact: &Contact,
    vertical: &VerticalFriction,
    mu_scale: f64,
    spin: f64,
    w: &Vector3<f64>,
    velocity: impl Fn(&Vector3<f64>) -> Vector3<f64>,
) -> WheelLoad {
    let n = normal();
    let patch = rim.patch(contact, &velocity);
    let p = patch.point;
    let a = rim.axle;
    let rolling = a.cross(&n);
    let norm = rolling.norm();
    let t1 = if norm > 1e-9 { rolling / norm } else { a.cross(&Vector3::x()).normalize() };
    let t2 = n.cross(&t1);
    let v_p = velocity(&p) + a.cross(&(p - rim.centre)) * spin;
    let slip = [v_p.dot(&t1), v_p.dot(&t2)];
    let [f1, f2] = contact.friction_force(slip, patch.F_n);
    let force = n * patch.F_n + (t1 * f1 + t2 * f2) * mu_scale;
    let yaw_rate = w.dot(&n);
    let torque = n * (mu_scale * vertical.torque(yaw_rate, patch.F_n));
    WheelLoad {
        force,
        point: p,
        torque,
        F_n: patch.F_n,
        slip: (slip[0].powi(2) + slip[1].powi(2)).sqrt(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::environment::Tow;
    use crate::inverse::InverseModel;
    use crate::kinematics::Motion;
    use crate::robot::Robot;
    use crate::testing::{assert_close, assert_rel};

    const R: f64 = 0.1;
    const HALF: f64 = 0.025;

    fn level(z: f64) -> Rim {
        Rim::new(Vector3::new(0.0, 0.25, z), Vector3::y(), R, HALF)
    }

    #[test]
    fn level_wheel_touches_below_its_centre_with_eq_3_1() {
        let c = Robot::design().wheel_contact;
        let delta = c.static_penetration(296.26);
        let rim = level(R - delta);
        assert_close(rim.delta[0], delta, 1e-17);
        assert_close(rim.delta[1], delta, 1e-17);
        let patch = rim.patch(&c, |_| Vector3::zeros());
        assert_rel(patch.F_n, 296.26, 1e-12);
        assert!((patch.point - Vector3::new(0.0, 0.25, -delta)).norm() < 1e-16);
        // Apart: no force, never NaN.
        assert_eq!(level(R + 1e-3).patch(&c, |_| Vector3::zeros()).F_n, 0.0);
    }

    #[test]
    fn rolled_wheel_touches_with_its_lower_edge() {
        // Rolled by 0.1 rad, left side (+y end of the axle) up.
        let roll: f64 = 0.1;
        let axle = Vector3::new(0.0, roll.cos(), roll.sin());
        let rim = Rim::new(Vector3::new(0.0, 0.0, R * roll.cos()), axle, R, HALF);
        // The −s/2 edge is lower by s sin(roll).
        assert_close(rim.delta[0] - rim.delta[1], 2.0 * HALF * roll.sin(), 1e-16);
        assert_close(rim.delta[0], HALF * roll.sin(), 1e-16);
        let c = Robot::design().wheel_contact;
        let patch = rim.patch(&c, |_| Vector3::zeros());
        // Only the lower edge is in: half of eq. 3.1 there, at that edge.
        assert_rel(patch.F_n, 0.5 * c.normal_force(HALF * roll.sin(), 0.0), 1e-12);
        assert!((patch.point - rim.points[0]).norm() < 1e-15);
        // A small roll moves the point smoothly, not to the edge.
        let tiny: f64 = 1e-5;
        let axle = Vector3::new(0.0, tiny.cos(), tiny.sin());
        let rim = Rim::new(Vector3::new(0.0, 0.0, R - 4e-4), axle, R, HALF);
        let p = rim.patch(&c, |_| Vector3::zeros()).point;
        let along = (p - rim.centre).dot(&axle);
        assert!(along < 0.0 && along > -1e-4, "{along}");
    }

    #[test]
    fn penetration_rate_is_minus_the_normal_velocity() {
        let c = Robot::design().wheel_contact;
        let rim = level(R - 4e-4);
        let sinking = rim.patch(&c, |_| Vector3::new(0.0, 0.0, -0.01)).F_n;
        let rest = rim.patch(&c, |_| Vector3::zeros()).F_n;
        assert_rel(sinking - rest, c.c_max * 0.01, 1e-9);
    }

    #[test]
    fn rolling_without_slip_has_no_friction_and_a_slipping_wheel_is_braked() {
        let robot = Robot::design();
        let (c, vf) = (robot.wheel_contact, robot.vertical_friction);
        let delta = c.static_penetration(300.0);
        let rim = level(R - delta);
        // Rolling forward at 1 m/s: the rim's lowest point (radius R, not
        // R − δ) is at rest at θ' = v/R, eq. 5.1's rolling.
        let spin = 1.0 / R;
        let rolling = |_: &Vector3<f64>| Vector3::new(1.0, 0.0, 0.0);
        let load = driving_wheel(&rim, &c, &vf, 1.0, spin, &Vector3::zeros(), rolling);
        assert!(load.slip < 1e-12, "{}", load.slip);
        assert!(load.force.x.abs() < 1e-6 && load.force.y.abs() < 1e-6);
        // Spinning faster than it rolls: the ground pushes it forward
        // (traction), with μ_d F_n beyond v_d; mu_scale scales it.
        let load = driving_wheel(&rim, &c, &vf, 0.5, 2.0 * spin, &Vector3::zeros(), rolling);
        assert_close(load.slip, 1.0, 1e-12);
        assert_rel(load.force.x, 0.5 * c.mu_d * load.F_n, 1e-9);
        // Sliding sideways to the left: pushed right.
        let sideways = |_: &Vector3<f64>| Vector3::new(0.0, 0.2, 0.0);
        let load = driving_wheel(&rim, &c, &vf, 1.0, 0.0, &Vector3::zeros(), sideways);
        assert!(load.force.y < 0.0 && load.force.x.abs() < 1e-12);
        assert_close(load.slip, 0.2, 1e-15);
    }

    #[test]
    fn vertical_friction_opposes_the_yaw_rate() {
        let robot = Robot::design();
        let (c, vf) = (robot.wheel_contact, robot.vertical_friction);
        let rim = level(R - c.static_penetration(300.0));
        let w = Vector3::new(0.0, 0.0, 0.35);
        let load = driving_wheel(&rim, &c, &vf, 1.0, 0.0, &w, |_| Vector3::zeros());
        assert_rel(load.torque.z, -vf.c * 0.35 * load.F_n, 1e-12);
        assert_eq!((load.torque.x, load.torque.y), (0.0, 0.0));
    }

    #[test]
    fn the_forward_and_the_inverse_model_feel_the_same_vertical_friction() {
        // Both arms on (test 5b's slope, test 5a's Coulomb coefficient), in
        // a turn that speeds up: the inverse model's normal force on the
        // left wheel, pressed into the forward model's rim at its yaw rate.
        let mut robot = Robot::design();
        robot.vertical_friction.mu_coulomb = robot.wheel_contact.mu_d;
        let (c, vf) = (robot.wheel_contact, robot.vertical_friction);
        let inverse = InverseModel::new(&robot);
        let turn = Motion { v: 0.8, v_dot: 0.2, omega: 0.3, omega_dot: -0.5 };
        let f = inverse.solve(&turn, [0.0, 0.0, -robot.g], &Tow::default()).forces;
        // The wheel's yaw balance, I_wxx omega_dot = tau_c1z - tau_t1z.
        let tau_c1z = f.tau_t1[2] + inverse.I_wxx * turn.omega_dot;
        let rim = level(R - c.static_penetration(f.f_c1[2]));
        let w = Vector3::new(0.0, 0.0, turn.omega);
        let load = driving_wheel(&rim, &c, &vf, 1.0, 0.0, &w, |_| Vector3::zeros());
        assert_rel(load.F_n, f.f_c1[2], 1e-9);
        assert_rel(load.torque.z, tau_c1z, 1e-9);
        // By hand: (0.009 · 0.3 + 0.1 · 0.02 · tanh 30) f_c1z.
        assert_rel(load.torque.z, -(0.0027 + 0.002) * f.f_c1[2], 1e-9);
    }
}
