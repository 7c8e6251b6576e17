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
//!   every mass `θ z` forward. So both models carry the same masses (test
//!   1: 65.62 kg, the Adams model's 65.6) and stand alike: at rest the
//!   forward model's loads are these to 0.1 N. [`Robot::with_point_castors`]
//!   gives table A.3's castors back (and the forward model gets them too).
//! - The drives' reaction on the base is the full torque `tau_tiy` (motor
//!   stator and gearbox housing are fixed to the base), where table A.3
//!   writes the approximation `-R f_cix` of eq. 4.23, which leaves out the
//!   wheel's and rotor's inertia torque and the bearing friction. This is
//!   what the forward model `AgvBody` applies, so the two models agree.
//! - The vertical friction torque at each driving wheel's contact is
//!   `tau_ciz = -c omega f_ciz` (DESIGN section 8): linear in the unknown
//!   normal force, so it is solved with it, not lagged.
//! - The bearing friction of eq. 4.4-4.5 depends on the joint forces it
//!   changes; it is resolved by fixed-point iteration inside the solve
//!   (the thesis lagged it one sample). It is off by default: in the
//!   co-simulation the Gearbox unit carries the transmission losses.
//! - The hitch height `z_L` is measured from the ground (the thesis measures
//!   it from the base's mass centre, `R - h_b` = 47 mm higher): then `z_L`
//!   is the arm of the tow force about the wheels' contact line, and a tow
//!   at `z_L = 0` changes the traction forces but not the normal forces.
#![allow(non_snake_case)]

use crate::cart::Cart;
use crate::contact::Contact;
use crate::gearbox::TransmissionFriction;
use crate::kinematics::Motion;
use crate::robot::{BearingFriction, Hitch, Robot, Wheel};
use serde::{Deserialize, Serialize};

use crate::environment::{Slope, Tow};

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
    /// above the ground (see the module doc) \[m\].
    pub x_L: f64,
    pub y_L: f64,
    pub z_L: f64,
    /// Gear ratio and spin inertia `J_spin = (J_mot + J_rid) n^2 + I_wyy`.
    pub n: f64,
    pub J_spin: f64,
    /// Gravity [m/s^2].
    pub g: f64,
    /// Vertical friction torque coefficient `c` [m s/rad] (test 5b).
    pub c_v: f64,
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
    /// `δ_c − δ_w`, under the castor load `f_t3z` and the wheel loads `f_cz`
    /// \[N\].
    fn sink(&self, f_cz: [f64; 2], f_t3z: f64) -> f64 {
        let w = &self.wheel_contact;
        let delta_w = 0.5 * (w.static_penetration(f_cz[0]) + w.static_penetration(f_cz[1]));
        self.castor_contact.static_penetration(f_t3z) - delta_w
    }

    /// The swivel axes' distances `d + L1`, `d − L1` \[m\] ahead of the
    /// logic centre: front, rear.
    fn swivels(&self, d: f64) -> [f64; 2] {
        [d + self.L1, d - self.L1]
    }

    /// The wheel centre `[x, y]` \[m\] of the castor whose swivel is `x_s`
    /// ahead of the logic centre, trailing the swivel's velocity `[v, omega
    /// x_s]` in motion `(v, omega)`; at rest, behind it.
    fn trailing(&self, x_s: f64, v: f64, omega: f64) -> [f64; 2] {
        let (u_x, u_y) = (v, omega * x_s);
        let speed = u_x.hypot(u_y);
        let h = if speed > 0.0 { [u_x / speed, u_y / speed] } else { [1.0, 0.0] };
        [x_s - self.b_c * h[0], -self.b_c * h[1]]
    }
}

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
            z_L: robot.hitch.z_L,
            n,
            J_spin: robot.J_tot(),
            g: robot.g,
            c_v: robot.vertical_friction.c,
            transmission: [t.friction(Wheel::Left), t.friction(Wheel::Right)],
            bearing: None,
            mu_s: robot.wheel_contact.mu_s,
            margin: 0.1,
            tau_m_max: 0.0,
        }
    }

    /// Checks the constants: masses, inertias, `c_v`, the torque limit and
    /// the castors' trail and lift `>= 0`; `R`, `b1`, `L1`, `n`, `g`, `mu_s`
    /// `> 0`; the margin in
    /// [0, 1); the friction lines valid. The error names the constant.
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
            ("c_v", self.c_v),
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
        for friction in &self.transmission {
            friction.validate()?;
        }
        self.castors.wheel_contact.validate()?;
        self.castors.castor_contact.validate()?;
        Ok(())
    }

    /// The load case composed and solved: gravity in the robot frame at
    /// heading `psi` \[rad\] on `slope` ([`Slope::gravity`], ch. 4.1 item 6),
    /// the tow of `cart` hitched at the model's `x_L`, `y_L`, `z_L` (eq.
    /// 4.25–4.26; `None`: no cart, no tow), and table A.3 solved for
    /// `motion` ([`Self::solve`]). Returns the solution and the tow it used.
    pub fn solve_towing(
        &self,
        motion: &Motion,
        slope: &Slope,
        psi: f64,
        cart: Option<&Cart>,
    ) -> (Solution, Tow) {
        let g = slope.gravity(self.g, psi);
        let hitch = Hitch { x_L: self.x_L, y_L: self.y_L, z_L: self.z_L };
        let tow = cart.map_or(Tow::default(), |c| c.tow(motion, g, &hitch));
        (self.solve(motion, g, &tow), tow)
    }

    /// Solves table A.3 for `motion`, with gravity `g_r` in the robot frame
    /// ([`Slope::gravity`]) and a tow load.
    pub fn solve(&self, m: &Motion, g_r: [f64; 3], tow: &Tow) -> Solution {
        let Self { d, b1, R, .. } = *self;
        let (v, v_dot, w, w_dot) = (m.v, m.v_dot, m.omega, m.omega_dot);
        let [g1, g2, g3] = g_r;
        // Wheel speeds and accelerations (eq. 5.1).
        let th_dot = [(v - b1 * w) / R, (v + b1 * w) / R];
        let th_ddot = [(v_dot - b1 * w_dot) / R, (v_dot + b1 * w_dot) / R];
        // Accelerations of the parts (eq. 4.13-4.14): base, wheels, upper volume.
        let a_b = [v_dot - d * w * w, v * w + d * w_dot];
        let a_w =
            [[v_dot - b1 * w_dot, v * w - b1 * w * w], [v_dot + b1 * w_dot, v * w + b1 * w * w]];
        let xm = d + self.x_m;
        let a_m = [v_dot - self.y_m * w_dot - xm * w * w, v * w - self.y_m * w * w + xm * w_dot];

        // Upper volume.
        let f_tm = [self.M_m * (g1 - a_m[0]), self.M_m * (g2 - a_m[1]), self.M_m * g3];
        let tau_tmz = -self.I_mzz * w_dot;
        // The castors' masses, carried by the base: their load on it and its
        // moments [roll, pitch, yaw] about the base's mass centre.
        let c = &self.castors;
        let (mut f_tc, mut m_tc) = ([0.0; 3], [0.0; 3]);
        for x_s in c.swivels(d) {
            let x = x_s - c.b_c;
            let a = [v_dot - x * w * w, v * w + x * w_dot];
            let f = [c.m_c * (g1 - a[0]), c.m_c * (g2 - a[1]), c.m_c * g3];
            let r = [x - d, 0.0, c.z_c + self.h_b];
            for i in 0..3 {
                f_tc[i] += f[i];
            }
            m_tc[0] += r[1] * f[2] - r[2] * f[1];
            m_tc[1] += r[2] * f[0] - r[0] * f[2];
            m_tc[2] += r[0] * f[1] - r[1] * f[0];
        }
        // Base x, y: the sums over both wheels of the forces on the base,
        // then of the contact forces (f_ti = f_ci + m_w (g - a_i)).
        let sum_ftx = self.m_b * (a_b[0] - g1) - tow.f_tLx - f_tm[0] - f_tc[0];
        let sum_fty = self.m_b * (a_b[1] - g2) - tow.f_tLy - f_tm[1] - f_tc[1];
        let wheel_x = [self.m_w * (g1 - a_w[0][0]), self.m_w * (g1 - a_w[1][0])];
        let wheel_y = [self.m_w * (g2 - a_w[0][1]), self.m_w * (g2 - a_w[1][1])];
        let sum_fcx = sum_ftx - wheel_x[0] - wheel_x[1];
        let f_cy = (sum_fty - wheel_y[0] - wheel_y[1]) / 2.0;
        let f_ty = [f_cy + wheel_y[0], f_cy + wheel_y[1]];
        // Wheel roll: the gyroscopic moment of the spinning wheel.
        let tau_tx = [R * f_cy + self.I_wyy * w * th_dot[0], R * f_cy + self.I_wyy * w * th_dot[1]];
        // Base z: the normal forces on the base carry everything above the wheels.
        let sum_ftz_and_castor = -f_tm[2] - f_tc[2] - self.m_b * g3;
        // Base roll, but for the castor's share: the moments about the
        // base's mass centre that the wheels' normal forces balance.
        let z_Lb = self.z_L - (R - self.h_b);
        let roll = tau_tx[0] + tau_tx[1] - self.h_b * (f_ty[0] + f_ty[1]) + self.y_m * f_tm[2]
            - z_Lb * tow.f_tLy
            - self.z_m * f_tm[1]
            + m_tc[0];
        // The weights' moment arm per radian of pitch: a nose-down pitch θ
        // moves each mass θ z ahead (z above the axle), and the robot rests
        // pitched onto its castor by the lift.
        let weight_height =
            -g3 * (self.M_m * (self.z_m - self.h_b) - self.m_b * self.h_b + 2.0 * c.m_c * c.z_c);
        let castor_wheels = c.swivels(d).map(|x_s| c.trailing(x_s, v, w));

        let mut tau_a = [0.0; 2];
        let mut solution = Solution::default();
        for _ in 0..self.bearing.map_or(1, |_| 50) {
            // Base pitch: the drives' reaction torques and the moments of
            // the forces about the base's mass centre give the castor force.
            let sum_tau_ty =
                -self.J_spin * (th_ddot[0] + th_ddot[1]) - tau_a[0] - tau_a[1] - R * sum_fcx;
            let pitch = sum_tau_ty + d * sum_ftz_and_castor + self.h_b * sum_ftx
                - self.x_m * f_tm[2]
                + z_Lb * tow.f_tLx
                + self.z_m * f_tm[0]
                + m_tc[1];
            // The castor touches under its wheel centre [x, y] from the logic
            // centre, at x + θ z_c once pitched by θ onto it: with the wheels'
            // share d (S - f_t3z) moved over, pitch + θ W z = x f_t3z.
            let load = |[x, _]: [f64; 2], theta: f64| {
                (pitch + theta * weight_height) / (x + theta * c.z_c)
            };
            let [front, rear] = castor_wheels.map(|wheel| load(wheel, c.lift / wheel[0]));
            let castor_front = front >= 0.0 && (front > 0.0 || rear <= 0.0);
            let wheel = castor_wheels[if castor_front { 0 } else { 1 }];
            // The wheels take the rest: the sum, and the difference from the
            // roll balance with the castor's share at its lateral offset.
            let f_cz_with = |f_t3z: f64| {
                let sum_ftz = sum_ftz_and_castor - f_t3z;
                let diff_ftz = -(roll + wheel[1] * f_t3z) / b1;
                [
                    (sum_ftz + diff_ftz) / 2.0 - self.m_w * g3,
                    (sum_ftz - diff_ftz) / 2.0 - self.m_w * g3,
                ]
            };
            // The contacts' static penetrations at these loads add to the
            // lift's pitch; one correction suffices, the loads hardly move
            // with it (a gain of about 0.04).
            let rigid = if castor_front { front } else { rear };
            let f_t3z = load(wheel, (c.lift + c.sink(f_cz_with(rigid), rigid)) / wheel[0]);
            let f_cz = f_cz_with(f_t3z);
            let f_tz = [f_cz[0] + self.m_w * g3, f_cz[1] + self.m_w * g3];
            // Wheel yaw: vertical friction torque at the contact, opposing omega.
            let tau_tz = [
                -self.c_v * w * f_cz[0] - self.I_wxx * w_dot,
                -self.c_v * w * f_cz[1] - self.I_wxx * w_dot,
            ];
            // Base yaw gives the difference of the traction forces.
            let yaw = tau_tz[0] + tau_tz[1] + tow.tau_tLz + tau_tmz - d * (f_ty[0] + f_ty[1])
                + self.x_L * tow.f_tLy
                + self.x_m * f_tm[1]
                - self.y_L * tow.f_tLx
                - self.y_m * f_tm[0];
            let diff_ftx = -(self.I_bzz * w_dot - yaw) / b1;
            let f_tx = [(sum_ftx + diff_ftx) / 2.0, (sum_ftx - diff_ftx) / 2.0];
            let f_cx = [f_tx[0] - wheel_x[0], f_tx[1] - wheel_x[1]];
            // Wheel spin (eq. 4.22).
            let tau_ty = [
                -self.J_spin * th_ddot[0] - tau_a[0] - R * f_cx[0],
                -self.J_spin * th_ddot[1] - tau_a[1] - R * f_cx[1],
            ];
            solution.forces = Forces {
                f_c1: [f_cx[0], f_cy, f_cz[0]],
                f_c2: [f_cx[1], f_cy, f_cz[1]],
                f_t1: [f_tx[0], f_ty[0], f_tz[0]],
                tau_t1: [tau_tx[0], tau_ty[0], tau_tz[0]],
                f_t2: [f_tx[1], f_ty[1], f_tz[1]],
                tau_t2: [tau_tx[1], tau_ty[1], tau_tz[1]],
                f_t3z,
                f_tm,
                tau_tmz,
            };
            solution.castor_front = castor_front;
            let Some(bearing) = &self.bearing else { break };
            let next = [0, 1].map(|i| bearing.torque(th_dot[i], f_ty[i], f_tx[i].hypot(f_tz[i])));
            let change = (next[0] - tau_a[0]).abs().max((next[1] - tau_a[1]).abs());
            tau_a = next;
            if change <= 1e-12 * (1.0 + next[0].abs().max(next[1].abs())) {
                break;
            }
        }
        self.finish(solution, th_dot)
    }

    /// Wheel and motor torques, friction use and the safety verdict.
    fn finish(&self, mut s: Solution, th_dot: [f64; 2]) -> Solution {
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::Robot;

    const FLAT: [f64; 3] = [0.0, 0.0, -9.81];

    fn model() -> InverseModel {
        InverseModel::new(&Robot::design())
    }

    fn motion(v: f64, v_dot: f64, omega: f64, omega_dot: f64) -> Motion {
        Motion { v, v_dot, omega, omega_dot }
    }

    fn at_rest(m: &InverseModel) -> Solution {
        m.solve(&motion(0.0, 0.0, 0.0, 0.0), FLAT, &Tow::default())
    }

    #[test]
    fn test_1_normal_forces_at_rest_without_the_castors_are_the_thesiss() {
        // Ch. 5 test 1 of the mathematical model, which leaves the castors
        // out, as DESIGN section 8 reproduces it: 296.26 / 312.84 / 30.71 N
        // on the front castor, 639.81 N in all (the thesis prints 296.3 /
        // 312.8 / 30.75 N). The thesis's model is level; the contacts'
        // penetrations pitch ours by 0.2 mrad, which moves 0.02 N.
        let s = at_rest(&InverseModel::new(&Robot::design().with_point_castors()));
        let f = &s.forces;
        assert!(s.castor_front, "the mass centre is ahead of the logic centre");
        assert!((f.f_c1[2] - 296.26).abs() < 0.04, "{}", f.f_c1[2]);
        assert!((f.f_c2[2] - 312.84).abs() < 0.04, "{}", f.f_c2[2]);
        assert!((f.f_t3z - 30.71).abs() < 0.04, "{}", f.f_t3z);
        assert!((f.f_c1[2] + f.f_c2[2] + f.f_t3z - 639.81).abs() < 0.02);
        for (thesis, ours) in [(296.3, f.f_c1[2]), (312.8, f.f_c2[2]), (30.75, f.f_t3z)] {
            assert!((thesis - ours).abs() < 0.5);
        }
        assert!(s.safe && s.tau_L.abs() < 1e-12 && s.tau_R.abs() < 1e-12);
    }

    #[test]
    fn test_1_normal_forces_at_rest_with_the_castors_are_adamss() {
        // The Adams model of test 1 carries the castors: 296.72 / 313.29 /
        // 33.5 N, 643.51 N in all (65.6 kg). With their 0.4 kg, their trail
        // and the rest pitch onto the front castor, the inverse model moves
        // from its 296.26 / 312.84 / 30.71 N to within half a newton of each.
        let robot = Robot::design();
        let s = at_rest(&model());
        let f = &s.forces;
        assert!(s.castor_front);
        for (adams, ours) in [(296.72, f.f_c1[2]), (313.29, f.f_c2[2]), (33.5, f.f_t3z)] {
            assert!((adams - ours).abs() < 0.5, "{adams} vs {ours}");
        }
        let weight = robot.M_with_castors() * robot.g;
        assert!((f.f_c1[2] + f.f_c2[2] + f.f_t3z - weight).abs() < 1e-9);
        // The castors' masses sit a trail behind their swivels, so they
        // take load off the front castor; the trail shortens its arm from
        // L1 to L1 - b_c and the rest pitch moves the mass centre ahead:
        // both put load on it.
        let c = robot.castor;
        // The level robot of table A.3 (massless castors, rigid contacts).
        let mut level = InverseModel::new(&robot.with_point_castors());
        level.castors.wheel_contact.k *= 1e9;
        level.castors.castor_contact.k *= 1e9;
        let massless = at_rest(&level);
        let arm = c.L1 - c.b_c;
        let castor_moment = c.m_c * robot.g * ((c.L1 - c.b_c) + (-c.L1 - c.b_c));
        let untilted = (massless.forces.f_t3z * c.L1 + castor_moment) / arm;
        // Pitched by θ onto the castor, the weight M g at the mass centre's
        // height z_G above the axle (Robot::mass_centre, with the castors'
        // wheel centres) moves θ z_G ahead, and the castor's contact, under
        // its wheel centre at z_c, θ z_c. θ is the lift less the wheels'
        // static penetration plus the castor's, over the arm.
        let (wc, cc) = (robot.wheel_contact, robot.castor_contact);
        let delta_w = 0.5 * (wc.static_penetration(f.f_c1[2]) + wc.static_penetration(f.f_c2[2]));
        let theta = (c.lift - delta_w + cc.static_penetration(f.f_t3z)) / arm;
        let z_c = -robot.driving_wheel.R + c.r_c + c.lift;
        let weight_height = robot.g * (robot.M() * robot.mass_centre()[2] + 2.0 * c.m_c * z_c);
        let tilted = (untilted * arm + theta * weight_height) / (arm + theta * z_c);
        // 2.72 mrad (the lift's 2.35, the contacts' 0.37) of 643.7 N at
        // 56.6 mm over the 212.5 mm arm: 0.47 N; the arm 0.2 mm shorter:
        // 0.03 N more.
        assert!((tilted - untilted - 0.50).abs() < 0.01, "{}", tilted - untilted);
        assert!((f.f_t3z - tilted).abs() < 0.005, "{} vs {tilted}", f.f_t3z);
    }

    /// Sum of the external forces on the robot: ground on both wheels, the
    /// castor, the tow and gravity on every mass.
    fn external(m: &InverseModel, s: &Solution, g: [f64; 3], tow: &Tow) -> [f64; 3] {
        let mass = m.m_b + m.M_m + 2.0 * m.m_w + 2.0 * m.castors.m_c;
        let f = &s.forces;
        let castor = [0.0, 0.0, f.f_t3z];
        let tow = [tow.f_tLx, tow.f_tLy, 0.0];
        std::array::from_fn(|i| f.f_c1[i] + f.f_c2[i] + castor[i] + tow[i] + mass * g[i])
    }

    #[test]
    fn at_rest_on_a_slope_the_contact_forces_balance_the_weight() {
        let m = model();
        let slope = Slope { angle: 8f64.to_radians(), fall_direction: 0.4 };
        let g = slope.gravity(9.81, 1.1);
        assert!((g[0].hypot(g[1]) - 9.81 * 8f64.to_radians().sin()).abs() < 1e-12);
        let s = m.solve(&motion(0.0, 0.0, 0.0, 0.0), g, &Tow::default());
        for residual in external(&m, &s, g, &Tow::default()) {
            assert!(residual.abs() < 1e-9, "{residual}");
        }
        // Holding still on a slope takes torque.
        assert!(s.tau_L.abs() > 1.0 && s.tau_R.abs() > 1.0);
    }

    #[test]
    fn newtons_second_law_holds_for_the_whole_robot_in_any_motion() {
        let m = model();
        let tow = Tow { f_tLx: -40.0, f_tLy: 7.0, tau_tLz: 3.0 };
        let g = Slope { angle: 0.05, fall_direction: 2.0 }.gravity(9.81, 0.7);
        let (v, v_dot, w, w_dot) = (0.8, 0.6, 0.4, -0.9);
        let s = m.solve(&motion(v, v_dot, w, w_dot), g, &tow);
        // Sum of m a over the four bodies (eq. 4.13-4.14) and the two
        // castors' masses at their trailing wheel centres; the wheels' b1
        // terms cancel between left and right.
        let xm = m.d + m.x_m;
        let c = &m.castors;
        let x_c = [m.d + c.L1 - c.b_c, m.d - c.L1 - c.b_c];
        let ma = [
            m.m_b * (v_dot - m.d * w * w)
                + m.m_w * 2.0 * v_dot
                + m.M_m * (v_dot - m.y_m * w_dot - xm * w * w)
                + x_c.iter().map(|x| c.m_c * (v_dot - x * w * w)).sum::<f64>(),
            m.m_b * (v * w + m.d * w_dot)
                + m.m_w * 2.0 * v * w
                + m.M_m * (v * w - m.y_m * w * w + xm * w_dot)
                + x_c.iter().map(|x| c.m_c * (v * w + x * w_dot)).sum::<f64>(),
            0.0,
        ];
        let f = external(&m, &s, g, &tow);
        for i in 0..3 {
            assert!((f[i] - ma[i]).abs() < 1e-9, "axis {i}: {} vs {}", f[i], ma[i]);
        }
    }

    #[test]
    fn a_centred_mass_accelerates_straight_with_equal_torques() {
        let robot = Robot::design();
        let mut m = InverseModel::new(&robot);
        m.x_m = 0.0;
        m.y_m = 0.0;
        let s = m.solve(&motion(0.5, 0.8, 0.0, 0.0), FLAT, &Tow::default());
        assert!((s.tau_L - s.tau_R).abs() < 1e-12 * s.tau_L.abs(), "{} {}", s.tau_L, s.tau_R);
        assert!(s.tau_L > 0.0);
        // With the thesis's y_m = -7.3 mm the right wheel needs more (ch. 5 test 3).
        let s = model().solve(&motion(0.5, 0.8, 0.0, 0.0), FLAT, &Tow::default());
        assert!(s.tau_R > s.tau_L);
    }

    #[test]
    fn a_steady_left_turn_moves_load_from_the_left_wheel_to_the_right() {
        let m = model();
        let rest = at_rest(&m);
        let turn = m.solve(&motion(1.0, 0.0, 0.35, 0.0), FLAT, &Tow::default());
        assert!(turn.forces.f_c1[2] < rest.forces.f_c1[2]);
        assert!(turn.forces.f_c2[2] > rest.forces.f_c2[2]);
        // The lateral force points to the centre of the turn (left, +y).
        assert!(turn.forces.f_c1[1] > 0.0 && turn.forces.f_c1[1] == turn.forces.f_c2[1]);
    }

    #[test]
    fn braking_loads_the_front_castor_and_a_hard_start_moves_it_to_the_rear() {
        let m = model();
        let rest = at_rest(&m).forces.f_t3z;
        let braking = m.solve(&motion(0.5, -0.25, 0.0, 0.0), FLAT, &Tow::default());
        let accelerating = m.solve(&motion(0.5, 0.25, 0.0, 0.0), FLAT, &Tow::default());
        assert!(braking.castor_front && braking.forces.f_t3z > rest);
        assert!(accelerating.castor_front && accelerating.forces.f_t3z < rest);
        // Test 6c's 2 m/s^2 tips the load onto the rear castor.
        let hard = m.solve(&motion(0.5, 2.0, 0.0, 0.0), FLAT, &Tow::default());
        assert!(!hard.castor_front && hard.forces.f_t3z > 0.0);
    }

    #[test]
    fn a_tow_at_ground_height_changes_traction_but_not_load() {
        // Braking with a cart that pushes on the hitch (f_tLx > 0), on
        // contacts so stiff that the load does not change the pitch.
        let mut m = model();
        m.castors.wheel_contact.k *= 1e9;
        m.castors.castor_contact.k *= 1e9;
        let stop = motion(0.5, -0.3, 0.0, 0.0);
        let alone = m.solve(&stop, FLAT, &Tow::default());
        let pushed = |z_L| {
            InverseModel { z_L, ..m }.solve(&stop, FLAT, &Tow { f_tLx: 60.0, ..Tow::default() })
        };
        let traction = |s: &Solution| s.forces.f_c1[0] + s.forces.f_c2[0];
        let low = pushed(0.0);
        assert!((traction(&low) - traction(&alone) + 60.0).abs() < 1e-9);
        let loads = |s: &Solution| [s.forces.f_c1[2], s.forces.f_c2[2], s.forces.f_t3z];
        for (a, b) in loads(&alone).iter().zip(loads(&low)) {
            assert!((a - b).abs() < 1e-9, "{a} {b}");
        }
        // At z_L = 0.4 m the moment z_L f_tLx moves load onto the (front)
        // castor: x df_t3z = z_L f_tLx, taken from the driving wheels, with
        // x the castor's arm: its trailing wheel centre L1 - b_c ahead of
        // the axle, and θ z_c less for the pitch θ = ℓ/(L1 - b_c) of the
        // lift on stiff contacts.
        let high = pushed(0.4);
        assert!(high.castor_front && alone.castor_front);
        let shift = high.forces.f_t3z - alone.forces.f_t3z;
        let c = m.castors;
        let x = m.d + c.L1 - c.b_c;
        let arm = x + c.lift / x * c.z_c;
        assert!((shift - 0.4 * 60.0 / arm).abs() < 1e-6, "{shift}");
        let wheels = |s: &Solution| s.forces.f_c1[2] + s.forces.f_c2[2];
        assert!((wheels(&high) - wheels(&alone) + shift).abs() < 1e-9);
    }

    #[test]
    fn bearing_friction_is_resolved_inside_the_solve_and_opposes_the_motion() {
        let mut m = model();
        let cruise = motion(0.5, 0.0, 0.0, 0.0);
        let without = m.solve(&cruise, FLAT, &Tow::default());
        m.bearing = Some(BearingFriction::default());
        let with = m.solve(&cruise, FLAT, &Tow::default());
        assert!(with.tau_L > without.tau_L + 0.1 && with.tau_R > without.tau_R + 0.1);
        // At cruise the traction forces stay zero (ch. 5 test 3): the torque
        // only overcomes the bearing friction.
        assert!(with.forces.f_c1[0].abs() < 1e-9, "{}", with.forces.f_c1[0]);
    }
}
