//! A solve's answer: the 23 unknowns of eq. 4.24 ([`Forces`]) and what they
//! mean for the user ([`Solution`]): the wheel and motor torques, the
//! friction-circle use of eq. 4.3 at each driving wheel, which castor and
//! which wheels touch the ground, and the safety verdict of ch. 4.1 (a).

use super::InverseModel;
use serde::{Deserialize, Serialize};

/// The 23 unknowns of eq. 4.24 (forces \[N\], torques [N m], robot frame).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Forces {
    /// Ground on the left / right wheel at the contact point.
    pub f_c1: [f64; 3],
    pub f_c2: [f64; 3],
    /// Left / right wheel on the base: force and torque.
    pub f_t1: [f64; 3],
    pub tau_t1: [f64; 3],
    pub f_t2: [f64; 3],
    pub tau_t2: [f64; 3],
    /// Castor on the base (its normal force).
    pub f_t3z: f64,
    /// Upper volume on the base: force and vertical torque.
    pub f_tm: [f64; 3],
    pub tau_tmz: f64,
}

/// A solve's answer: the forces and what they mean for the user.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Solution {
    pub forces: Forces,
    /// Torque to deliver at each wheel [N m] (`tau_i = -tau_tiy`, ch. 4.4):
    /// what the forward model takes.
    pub tau_L: f64,
    pub tau_R: f64,
    /// Motor torques [N m]: `tau_i / n` plus the transmission friction of
    /// eq. 6.6 at the motor speed.
    pub tau_mL: f64,
    pub tau_mR: f64,
    /// Friction-circle use `sqrt(f_cx^2 + f_cy^2) / (mu_s f_cz)` (eq. 4.3);
    /// infinite for a wheel that does not touch the ground.
    pub use_L: f64,
    pub use_R: f64,
    /// The castor in contact is the front one.
    pub castor_front: bool,
    /// Both driving wheels press on the ground, both stay inside the
    /// friction circle by the margin, and both motors within their limit.
    pub safe: bool,
}

impl Solution {
    /// The wheels that lift off (`f_cz <= 0`): left, right.
    pub fn lift(&self) -> (bool, bool) {
        (self.forces.f_c1[2] <= 0.0, self.forces.f_c2[2] <= 0.0)
    }
}

impl InverseModel {
    /// Wheel and motor torques, friction use and the safety verdict.
    pub(super) fn finish(&self, mut s: Solution, th_dot: [f64; 2]) -> Solution {
        let f = &s.forces;
        s.tau_L = -f.tau_t1[1];
        s.tau_R = -f.tau_t2[1];
        s.tau_mL = s.tau_L / self.n + self.transmission[0].torque(self.n * th_dot[0]);
        s.tau_mR = s.tau_R / self.n + self.transmission[1].torque(self.n * th_dot[1]);
        let circle = |c: &[f64; 3]| {
            if c[2] > 0.0 {
                c[0].hypot(c[1]) / (self.mu_s * c[2])
            } else {
                f64::INFINITY
            }
        };
        s.use_L = circle(&f.f_c1);
        s.use_R = circle(&f.f_c2);
        let within = |tau_m: f64| self.tau_m_max <= 0.0 || tau_m.abs() <= self.tau_m_max;
        s.safe = s.use_L <= 1.0 - self.margin
            && s.use_R <= 1.0 - self.margin
            && within(s.tau_mL)
            && within(s.tau_mR);
        s
    }
}
