//! The merged castors of table 3.6 and A.6 as the forward model has them
//! ([`Castors`]): their masses at their trailing wheel centres, the trail,
//! the lift and the contact laws whose static penetrations (eq. 3.1 at
//! rest) pitch the robot onto the castor in contact.

use crate::contact::Contact;
use crate::robot::Robot;
use serde::{Deserialize, Serialize};

/// The merged castors as both models see them (table 3.6, A.6; the forward
/// model's `body::castor` geometry), from the robot's `castor` quantities.
///
/// Each castor's mass rides with the base at its wheel centre, trailing for
/// forward travel (swivel angle 0): the front one at `d + L1 − b_c`, the
/// rear one at `d − L1 − b_c` from the logic centre, at the wheel-centre
/// height `z_c = −R + r_c + ℓ` above the axle. The one on the ground
/// touches it under its wheel centre, which trails its swivel's velocity
/// (at rest, as the forward model starts: behind for forward travel). The
/// robot is pitched onto it by `θ = (ℓ − δ_w + δ_c) / x_c`, `x_c` the
/// contact's distance ahead of the axle: the lift `ℓ`, less the driving
/// wheels' mean static penetration `δ_w`, plus the castor's `δ_c` (eq. 3.1
/// at rest, [`Contact::static_penetration`], at the loads of the solve).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Castors {
    /// Mass `m_c` \[kg\] of each merged castor (0: left out, as table A.3).
    pub m_c: f64,
    /// Swivel axis distance `L1` \[m\] from the base's mass centre.
    pub L1: f64,
    /// Trail `b_c` \[m\] of the wheel centre behind the swivel axis.
    pub b_c: f64,
    /// Wheel-centre height `z_c` \[m\] above the axle (negative: below).
    pub z_c: f64,
    /// Lift `ℓ` \[m\] above the driving wheels' contact plane.
    pub lift: f64,
    /// The driving wheels' and the castor's contact laws (table 3.11), for
    /// their static penetrations.
    pub wheel_contact: Contact,
    pub castor_contact: Contact,
}

impl Castors {
    /// The castors of `robot`.
    pub fn new(robot: &Robot) -> Self {
        let c = &robot.castor;
        Self {
            m_c: c.m_c,
            L1: c.L1,
            b_c: c.b_c,
            z_c: -robot.driving_wheel.R + c.r_c + c.lift,
            lift: c.lift,
            wheel_contact: robot.wheel_contact,
            castor_contact: robot.castor_contact,
        }
    }

    /// How much deeper \[m\] the castor sinks than the driving wheels,
    /// `δ_c − δ_w`, under the castor load `f_t3z` and the wheels' mean load
    /// `f_cz` \[N\]. The wheels' mean penetration is taken at their mean
    /// load: `δ` is nearly linear in the load (`e = 1.1`), so that is exact
    /// to 3e-5 of it for wheels 5 % apart, 3e-3 for wheels 50 % apart.
    pub(super) fn sink(&self, f_cz: f64, f_t3z: f64) -> f64 {
        self.castor_contact.static_penetration(f_t3z) - self.wheel_contact.static_penetration(f_cz)
    }

    /// Yaw inertia `2 m_c L1²` \[kg·m²\] of the two castors about their
    /// midpoint, `d − b_c` from the logic centre: as one body, the pair has
    /// the mass `2 m_c` there and this inertia, and no product of inertia
    /// (both at the same height, on the axis).
    pub(super) fn yaw_inertia(&self) -> f64 {
        2.0 * self.m_c * self.L1 * self.L1
    }

    /// The swivel axes' distances `d + L1`, `d − L1` \[m\] ahead of the
    /// logic centre: front, rear.
    pub(super) fn swivels(&self, d: f64) -> [f64; 2] {
        [d + self.L1, d - self.L1]
    }

    /// The wheel centre `[x, y]` \[m\] of the castor whose swivel is `x_s`
    /// ahead of the logic centre, trailing the swivel's velocity `[v, omega
    /// x_s]` in motion `(v, omega)`; at rest, behind it.
    pub(super) fn trailing(&self, x_s: f64, v: f64, omega: f64) -> [f64; 2] {
        let (u_x, u_y) = (v, omega * x_s);
        // Speeds of m/s: no overflow to guard against, so no hypot.
        let speed = (u_x * u_x + u_y * u_y).sqrt();
        if speed > 0.0 {
            let trail = self.b_c / speed;
            [x_s - trail * u_x, -trail * u_y]
        } else {
            [x_s - self.b_c, 0.0]
        }
    }
}
