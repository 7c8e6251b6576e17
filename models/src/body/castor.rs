//! The castors (thesis ch. 3.4, ch. 4.1 item 2, table 3.6): each a wheel of
//! radius `r_c` hanging at the trail `b_c` behind a vertical swivel axis, set
//! a little above the ground. Two layouts ([`CastorLayout`]):
//!
//! - **merged** (the thesis's, the default): "each couple is substituted in
//!   the model with just one castor placed on the longitudinal axis", one
//!   front and one rear at `±L1` from the base mass centre, so that "only
//!   one at a time is in contact with the ground";
//! - **four** (the real robot's): "two in the front and two in the back ...
//!   placed in a symmetrical way with respect to both the longitudinal and
//!   transversal axes" (ch. 3.4, 4.1 item 2), off the axis because the laser
//!   scanners are mounted there (ch. 2.6): at `(d ± L1, ±y_c)`.
//!
//! # Geometry (chassis frame)
//!
//! ```text
//! swivel axis     x = d + x_3 (x_3 = +L1 front, −L1 rear), y = y_3, vertical (chassis z)
//!                 y_3 = 0 (merged), ±y_c (four: castor_y, + left)
//! heading         h(β) = [cos β, sin β, 0]          β: swivel angle from the chassis x axis
//! wheel centre    c(β) = [d + x_3, y_3, z_c] − b_c h(β)
//! wheel axle      a(β) = [−sin β, cos β, 0]
//! z_c             = −R + r_c + ℓ
//! ```
//!
//! Castor indices: merged `0` front, `1` rear; four `0` front-left, `1`
//! front-right, `2` rear-left, `3` rear-right.
//!
//! At `β = 0` the wheel trails behind its axis for forward travel (a front
//! castor "trailing inward", at `L1 − b_c` from the axle; a rear one at
//! `L1 + b_c`). The lift `ℓ` (`castor.lift` of the robot, [`Castor::lift`])
//! is the clearance of a castor's lowest point above the plane that touches
//! the undeformed driving wheels, with the chassis level: the thesis shifts
//! the castors "slightly above" without a value. The default 0.5 mm is the
//! smallest round value above the driving wheels' static penetration
//! (0.41–0.43 mm), so the front and the rear castors can never touch
//! together, and the smallest lift pitches the chassis least away from the
//! inverse model's level base: at rest the design robot pitches by 2.7 mrad
//! onto its front castor (1.6 mrad onto the front pair of four, each half as
//! deep), and the rear one(s) hang clear. A 1 mm lift doubles the pitch and
//! puts 1.8 % more load on the front castor than the inverse model's
//! moment (body module doc).
//!
//! # Four castors: the pair's spacing, mass and contact
//!
//! The thesis gives no lateral spacing. The default `y_c = 0.19 m`
//! ([`super::BodyParameters::castor_y`]) is read from the base: table 3.7's
//! inertias are those of a thin plate (`J_bz = J_bx + J_by` exactly), which
//! as a uniform rectangle is `√(12 J_by/m_b) = 0.632 m` long and `√(12
//! J_bx/m_b) = 0.557 m` wide (the driving wheels' outer faces at `b1 + h_w/2
//! = 0.275 m` fit its half width 0.279 m). Castors at `L1` sit 8.8 cm inside
//! its front and rear edges; the same inset from the sides puts them at
//! `0.279 − 0.088 = 0.190 m`. It also keeps each castor's swivel circle
//! (radius `b_c + r_c`) inside the bearing structure's (`R_BS = 33 cm`,
//! table 3.8): `y_c <= 0.192 m`.
//!
//! Table 3.6's castor stands for a pair, and the Adams model's 65.6 kg
//! (test 1, `Robot::M_with_castors`) counts two of them. Each real castor
//! therefore has half of it: `m_c/2`, and half of each inertia
//! (`I_cxx`, `I_cyy`, `I_czz`), so the chassis's mass and mass centre are
//! the merged model's (its roll and yaw inertia gain `2 m_c y_c²` = 0.014
//! kg·m² from the castors' lateral offset), the weight the contacts carry
//! is the same, and a swivel's dynamics (`F_n b_c²/I_czz`, both halved) are
//! the merged castor's. Radius, trail, width and table 3.11's contact are one
//! real castor's and stay as they are.
//!
//! With the front pair down, the robot stands on four contacts: for rigid
//! bodies that is hyperstatic, but the contacts are compliant (eq. 3.1), so
//! the share of the pair follows from the chassis staying rigid: the
//! castors' penetrations differ by `2 y_c φ` for a roll `φ`, as the driving
//! wheels' do by `2 b1 φ`. Both castors of the lower pair touch while `y_c
//! |φ|` stays below their static penetration (0.26 mm under half of the
//! pair's 33 N: a roll of about 1.4 mrad; the design robot at rest on four
//! castors rolls 41 µrad); the lift separates the front pair from the rear
//! pair, not the castors of a pair, which are lifted equally.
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
use serde::{Deserialize, Serialize};

#[cfg(doc)]
use crate::robot::Castor;
use crate::robot::{CastorSide, Robot};

/// Most castors a layout has: the real robot's four.
pub const MAX_CASTORS: usize = 4;

/// How the castors are modelled (module doc).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum CastorLayout {
    /// The thesis's: each pair merged into one castor on the longitudinal
    /// axis (`0` front, `1` rear).
    #[default]
    Merged,
    /// The real robot's four castors at `(d ± L1, ±castor_y)` (`0`
    /// front-left, `1` front-right, `2` rear-left, `3` rear-right).
    Four,
}

impl CastorLayout {
    /// Number of castors.
    pub const fn count(self) -> usize {
        match self {
            Self::Merged => 2,
            Self::Four => 4,
        }
    }

    /// The castors of the front or of the rear pair.
    pub const fn pair(self, side: CastorSide) -> &'static [usize] {
        match (self, side) {
            (Self::Merged, CastorSide::Front) => &[0],
            (Self::Merged, CastorSide::Rear) => &[1],
            (Self::Four, CastorSide::Front) => &[0, 1],
            (Self::Four, CastorSide::Rear) => &[2, 3],
        }
    }

    /// Name of castor `j`, for messages.
    pub const fn name(self, j: usize) -> &'static str {
        const MERGED: [&str; 2] = ["front castor", "rear castor"];
        const FOUR: [&str; 4] =
            ["front-left castor", "front-right castor", "rear-left castor", "rear-right castor"];
        match self {
            Self::Merged => MERGED[j],
            Self::Four => FOUR[j],
        }
    }

    /// The normal forces `[FL, FR, RL, RR]` \[N\] of the real robot's four
    /// castors from the layout's castor forces `F` \[N\]: the four castors'
    /// own, or, merged, half of the pair's castor on each of its two.
    pub fn real_castor_loads(self, F: &[f64; MAX_CASTORS]) -> [f64; 4] {
        match self {
            Self::Merged => [0.5 * F[0], 0.5 * F[0], 0.5 * F[1], 0.5 * F[1]],
            Self::Four => *F,
        }
    }
}

/// The castors' geometry in the chassis frame and the mass and inertias of
/// each castor (see the module doc).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CastorGeometry {
    /// The layout.
    pub layout: CastorLayout,
    /// Swivel-axis position `[x, y]` \[m\] of each castor (the first
    /// `layout.count()`; the rest zero): `[d ± L1, 0]` or `[d ± L1, ±y_c]`.
    pub axis: [[f64; 2]; MAX_CASTORS],
    /// Wheel-centre height `z_c = −R + r_c + ℓ` \[m\].
    pub z: f64,
    /// Trail `b_c` \[m\].
    pub b_c: f64,
    /// Wheel radius `r_c` \[m\].
    pub r_c: f64,
    /// Half the contact cylinder's length, `s_c/2` \[m\].
    pub half_length: f64,
    /// Mass \[kg\] of one castor: `m_c` merged, `m_c/2` four.
    pub m: f64,
    /// Its horizontal inertias `[I_cxx, I_cyy]` \[kg·m²\], scaled as `m`.
    pub I_horizontal: [f64; 2],
    /// Vertical inertia `I_czz` \[kg·m²\] of its swivelling part, scaled as `m`.
    pub I_czz: f64,
}

impl CastorGeometry {
    /// The castors of `robot` in `layout`, the four-castor pairs at `±y_c`
    /// \[m\] from the longitudinal axis.
    pub fn new(robot: &Robot, layout: CastorLayout, y_c: f64) -> Self {
        let c = &robot.castor;
        let d = robot.base.d;
        let (front, rear) = (d + c.x(CastorSide::Front), d + c.x(CastorSide::Rear));
        let axis = match layout {
            CastorLayout::Merged => [[front, 0.0], [rear, 0.0], [0.0; 2], [0.0; 2]],
            CastorLayout::Four => [[front, y_c], [front, -y_c], [rear, y_c], [rear, -y_c]],
        };
        // A merged castor is a pair: each real castor has its share.
        let share = 1.0 / layout.pair(CastorSide::Front).len() as f64;
        Self {
            layout,
            axis,
            z: -robot.driving_wheel.R + c.r_c + c.lift,
            b_c: c.b_c,
            r_c: c.r_c,
            half_length: 0.5 * c.s_c,
            m: share * c.m_c,
            I_horizontal: [share * c.I_cxx, share * c.I_cyy],
            I_czz: share * c.I_czz,
        }
    }

    /// Number of castors.
    #[inline]
    pub fn count(&self) -> usize {
        self.layout.count()
    }

    /// The point of castor `j`'s swivel axis at wheel-centre height \[m\].
    #[inline]
    pub fn mount(&self, j: usize) -> Vector3<f64> {
        let [x, y] = self.axis[j];
        Vector3::new(x, y, self.z)
    }

    /// Wheel centre \[m\] and axle direction of castor `j` with heading
    /// `[cos β, sin β]`.
    #[inline]
    pub fn wheel_at(&self, j: usize, heading: [f64; 2]) -> (Vector3<f64>, Vector3<f64>) {
        let [c, s] = heading;
        let centre = self.mount(j) - Vector3::new(c, s, 0.0) * self.b_c;
        (centre, Vector3::new(-s, c, 0.0))
    }

    /// Wheel centre and axle of castor `j` at swivel angle `beta` \[rad\].
    pub fn wheel(&self, j: usize, beta: f64) -> (Vector3<f64>, Vector3<f64>) {
        let (s, c) = beta.sin_cos();
        self.wheel_at(j, [c, s])
    }
}

/// The kinematic heading `[cos β, sin β]` of a castor with friction off:
/// along the mount's velocity `v_mount` (chassis frame) blended with the
/// held heading `held` \[rad\] below `align_speed` \[m/s\] (module doc).
#[inline]
pub fn trailing_heading(v_mount: &Vector3<f64>, held: f64, align_speed: f64) -> [f64; 2] {
    let (s, c) = held.sin_cos();
    let (x, y) = (v_mount.x + align_speed * c, v_mount.y + align_speed * s);
    // Speeds of m/s: no overflow to guard against, so no (slow) hypot.
    let norm = (x * x + y * y).sqrt();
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
        let mut r = Robot::design();
        r.castor.lift = 1e-3;
        let g = CastorGeometry::new(&r, CastorLayout::Merged, 0.19);
        let (front, axle) = g.wheel(0, 0.0);
        assert_close(front.x, 0.2275 - 0.015, 1e-15);
        assert_eq!(front.y, 0.0);
        assert_eq!(axle, Vector3::new(0.0, 1.0, 0.0));
        let (rear, _) = g.wheel(1, 0.0);
        assert_close(rear.x, -0.2275 - 0.015, 1e-15);
        // Lowest point 1 mm (the lift given) above the plane of the
        // undeformed driving wheels.
        assert_close(front.z - g.r_c, -r.driving_wheel.R + 1e-3, 1e-15);
        // Turned round, the front wheel leads its axis.
        let (led, _) = g.wheel(0, std::f64::consts::PI);
        assert_close(led.x, 0.2275 + 0.015, 1e-15);
        // The merged castor is table 3.6's whole.
        assert_eq!((g.m, g.I_czz), (0.2, 0.30e-4));
    }

    #[test]
    fn four_castors_sit_symmetric_about_both_axes_with_half_a_merged_castor_each() {
        let r = Robot::design();
        let g = CastorGeometry::new(&r, CastorLayout::Four, 0.19);
        let merged = CastorGeometry::new(&r, CastorLayout::Merged, 0.19);
        let expected = [(0.2125, 0.19), (0.2125, -0.19), (-0.2425, 0.19), (-0.2425, -0.19)];
        for (j, (x, y)) in expected.into_iter().enumerate() {
            let (centre, axle) = g.wheel(j, 0.0);
            assert_close(centre.x, x, 1e-15);
            assert_close(centre.y, y, 1e-15);
            assert_eq!((centre.z, axle), (merged.z, Vector3::new(0.0, 1.0, 0.0)));
        }
        // A pair weighs, and swivels like, one merged castor.
        assert_close(2.0 * g.m, merged.m, 1e-15);
        assert_close(2.0 * g.I_horizontal[0], 0.27e-4, 1e-18);
        assert_close(2.0 * g.I_czz, merged.I_czz, 1e-18);
        assert_eq!(CastorLayout::Four.pair(CastorSide::Rear), &[2, 3]);
        assert_eq!(CastorLayout::Four.name(1), "front-right castor");
    }

    #[test]
    fn default_spacing_is_the_base_plates_corner_inset() {
        let r = Robot::design();
        let b = r.base;
        // Table 3.7 is a thin plate: J_bz = J_bx + J_by.
        assert_close(b.I_bzz, b.I_bxx + b.I_byy, 1e-12);
        // As a uniform rectangle, I_x = m w²/12 (width w), I_y = m l²/12.
        let half_width = 0.5 * (12.0 * b.I_bxx / b.m_b).sqrt();
        let half_length = 0.5 * (12.0 * b.I_byy / b.m_b).sqrt();
        assert_close(half_width, 0.2786, 1e-4);
        assert_close(half_length, 0.3158, 1e-4);
        // The driving wheels' outer faces are inside it.
        let w = r.driving_wheel;
        assert!(w.b1 + 0.5 * w.h_w < half_width);
        let inset = half_length - r.castor.L1;
        let y_c = super::super::BodyParameters::default().castor_y;
        assert_close(y_c, half_width - inset, 1e-3);
        // The swivel circle stays inside the bearing structure (R_BS = 33 cm,
        // table 3.8).
        let c = r.castor;
        assert!(r.castor.L1.hypot(y_c) + c.b_c + c.r_c < 0.33);
    }

    #[test]
    fn merged_castors_load_each_real_castor_of_their_pair_by_half() {
        let F = [30.0, 2.0, 0.0, 0.0];
        assert_eq!(CastorLayout::Merged.real_castor_loads(&F), [15.0, 15.0, 1.0, 1.0]);
        let F = [16.0, 17.0, 0.0, 0.5];
        assert_eq!(CastorLayout::Four.real_castor_loads(&F), F);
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
