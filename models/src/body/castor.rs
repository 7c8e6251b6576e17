//! The merged castors (thesis ch. 3.4, ch. 4.1 item 2, table 3.6): one front
//! and one rear on the longitudinal axis at `±L1` from the base mass centre,
//! each a wheel of radius `r_c` hanging at the trail `b_c` behind a vertical
//! swivel axis, set a little above the ground so that only one touches at a
//! time.
//!
//! # Geometry (chassis frame)
//!
//! ```text
//! swivel axis     x = d + x_3 (x_3 = +L1 front, −L1 rear), y = 0, vertical (chassis z)
//! heading         h(β) = [cos β, sin β, 0]          β: swivel angle from the chassis x axis
//! wheel centre    c(β) = [d + x_3, 0, z_c] − b_c h(β)
//! wheel axle      a(β) = [−sin β, cos β, 0]
//! z_c             = −R + r_c + ℓ
//! ```
//!
//! At `β = 0` the wheel trails behind its axis for forward travel (the front
//! castor "trailing inward", at `L1 − b_c` from the axle; the rear one at
//! `L1 + b_c`). The lift `ℓ` ([`super::BodyParameters::castor_lift`]) is
//! the clearance of a castor's lowest point above the plane that touches the
//! undeformed driving wheels, with the chassis level: the thesis shifts the
//! castors "slightly above" without a value. With the default 1 mm, larger
//! than the driving wheels' static penetration (0.41–0.43 mm), the two
//! castors can never touch together; at rest the design robot pitches by
//! about 5 mrad onto its front castor, and the rear one hangs about 1.7 mm
//! above the ground.
//!
//! # Swivel
//!
//! With castor friction on, each swivel is a degree of freedom with the
//! castor's vertical inertia `I_czz` (table 3.6; its mass is in the
//! chassis):
//!
//! ```text
//! I_czz (ω_z' + β'') = M_s = ((p − m) × F) · k
//! ```
//!
//! with `F` the ground's force at the contact point `p`, `m` a point of the
//! swivel axis and `k` its direction (chassis z); the chassis receives the
//! rest of the contact wrench. The lateral friction at the trail makes
//! `M_s` self-aligning; the castor wheel rolls freely about its axle (no
//! spin state, no rolling resistance), so only the slip along its axle is
//! resisted.
//!
//! With castor friction off (ch. 5), the contact force is normal and has no
//! arm about a vertical swivel axis, so nothing would align the castor.
//! There the swivel is kinematic: the castor trails its mount's velocity,
//!
//! ```text
//! h = normalize(v_m,xy + v_a h(β_held))
//! ```
//!
//! `v_m,xy` being the mount's velocity in the chassis frame's x-y plane and
//! `v_a` ([`super::BodyParameters::align_speed`], 1 mm/s) a speed below
//! which the castor keeps the heading `β_held` it had at the start of the
//! communication step: at rest it stays where it was, from a few mm/s on it
//! trails the motion, and the heading is a smooth function of the state.
//! `β_held` is updated after every communication step. Reversing through
//! zero speed turns the castor over by 180° within a step.

// Thesis symbols (L1, I_czz, …) keep their capitals.
#![allow(non_snake_case)]

use nalgebra::Vector3;

use crate::robot::{CastorSide, Robot};

/// Index of the front castor in every pair.
pub const FRONT: usize = 0;
/// Index of the rear castor.
pub const REAR: usize = 1;

/// The castors' geometry in the chassis frame (see the module doc).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct CastorGeometry {
    /// Swivel-axis x \[m\] of `[front, rear]`: `d ± L1`.
    pub axis_x: [f64; 2],
    /// Wheel-centre height `z_c = −R + r_c + ℓ` \[m\].
    pub z: f64,
    /// Trail `b_c` \[m\].
    pub b_c: f64,
    /// Wheel radius `r_c` \[m\].
    pub r_c: f64,
    /// Half the contact cylinder's length, `s_c/2` \[m\].
    pub half_length: f64,
    /// Vertical inertia `I_czz` \[kg·m²\] of the swivelling part.
    pub I_czz: f64,
}

impl CastorGeometry {
    /// The castors of `robot` with lift `lift` \[m\].
    pub fn new(robot: &Robot, lift: f64) -> Self {
        let c = &robot.castor;
        let d = robot.base.d;
        Self {
            axis_x: [d + c.x(CastorSide::Front), d + c.x(CastorSide::Rear)],
            z: -robot.driving_wheel.R + c.r_c + lift,
            b_c: c.b_c,
            r_c: c.r_c,
            half_length: 0.5 * c.s_c,
            I_czz: c.I_czz,
        }
    }

    /// The point of castor `side`'s swivel axis at wheel-centre height \[m\].
    #[inline]
    pub fn mount(&self, side: usize) -> Vector3<f64> {
        Vector3::new(self.axis_x[side], 0.0, self.z)
    }

    /// Wheel centre \[m\] and axle direction of castor `side` with heading
    /// `[cos β, sin β]`.
    #[inline]
    pub fn wheel_at(&self, side: usize, heading: [f64; 2]) -> (Vector3<f64>, Vector3<f64>) {
        let [c, s] = heading;
        let centre = self.mount(side) - Vector3::new(c, s, 0.0) * self.b_c;
        (centre, Vector3::new(-s, c, 0.0))
    }

    /// Wheel centre and axle at swivel angle `beta` \[rad\].
    pub fn wheel(&self, side: usize, beta: f64) -> (Vector3<f64>, Vector3<f64>) {
        let (s, c) = beta.sin_cos();
        self.wheel_at(side, [c, s])
    }
}

/// The kinematic heading `[cos β, sin β]` of a castor with friction off:
/// along the mount's velocity `v_mount` (chassis frame) blended with the
/// held heading `held` \[rad\] below `align_speed` \[m/s\] (module doc).
#[inline]
pub fn trailing_heading(v_mount: &Vector3<f64>, held: f64, align_speed: f64) -> [f64; 2] {
    let (s, c) = held.sin_cos();
    let (x, y) = (v_mount.x + align_speed * c, v_mount.y + align_speed * s);
    let norm = x.hypot(y);
    if norm > 1e-300 {
        [x / norm, y / norm]
    } else {
        [c, s]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::assert_close;

    #[test]
    fn trailing_front_castor_touches_at_l1_minus_the_trail() {
        let r = Robot::design();
        let g = CastorGeometry::new(&r, 1e-3);
        let (front, axle) = g.wheel(FRONT, 0.0);
        assert_close(front.x, 0.2275 - 0.015, 1e-15);
        assert_eq!(axle, Vector3::new(0.0, 1.0, 0.0));
        let (rear, _) = g.wheel(REAR, 0.0);
        assert_close(rear.x, -0.2275 - 0.015, 1e-15);
        // Lowest point 1 mm above the plane of the undeformed driving wheels.
        assert_close(front.z - g.r_c, -r.driving_wheel.R + 1e-3, 1e-15);
        // Turned round, the front wheel leads its axis.
        let (led, _) = g.wheel(FRONT, std::f64::consts::PI);
        assert_close(led.x, 0.2275 + 0.015, 1e-15);
    }

    #[test]
    fn kinematic_castor_trails_the_motion_and_holds_at_rest() {
        // At rest: the held heading.
        let h = trailing_heading(&Vector3::zeros(), 0.3, 1e-3);
        assert_close(h[0], 0.3f64.cos(), 1e-15);
        assert_close(h[1], 0.3f64.sin(), 1e-15);
        // Moving sideways (a spin in place seen at the front castor): it
        // trails the motion, the wheel on the far side of the velocity.
        let h = trailing_heading(&Vector3::new(0.0, 0.1, 0.0), 0.0, 1e-3);
        assert_close(h[1], 1.0, 1e-4);
        assert!(h[0] > 0.0 && h[0] < 0.011);
        // Forward travel keeps the trailing position exactly.
        assert_eq!(trailing_heading(&Vector3::new(0.5, 0.0, 0.0), 0.0, 1e-3), [1.0, 0.0]);
        // Exactly opposite velocity and held heading at the blend speed.
        assert_eq!(trailing_heading(&Vector3::new(-1e-3, 0.0, 0.0), 0.0, 1e-3), [1.0, 0.0]);
    }
}
