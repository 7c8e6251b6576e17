//! The solve of table A.3 (eq. 4.24) for one motion and load case, by
//! elimination in closed form in the order of the module doc's 'How it is
//! solved', with the castors' masses, trail and pitch of
//! [`Castors`](super::Castors).
//!
//! With the bearing friction on, the elimination is repeated until the
//! friction torques it depends on settle (a fixed point; see the choices in
//! the `inverse` module doc).

use super::{Forces, InverseModel, Solution};
use crate::cart::Cart;
use crate::environment::{Slope, Tow};
use crate::kinematics::Motion;
use crate::robot::Hitch;

impl InverseModel {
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
        let hitch = Hitch { x_L: self.x_L, y_L: self.y_L, z_L: self.z_L, z_L_from_base: false };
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
        // The castors' masses, carried by the base, as one body: their
        // load on it and its moments [roll, pitch, yaw] about the base's
        // mass centre.
        let c = &self.castors;
        let x_c = d - c.b_c;
        let a_c = [v_dot - x_c * w * w, v * w + x_c * w_dot];
        let m_c = 2.0 * c.m_c;
        let f_tc = [m_c * (g1 - a_c[0]), m_c * (g2 - a_c[1]), m_c * g3];
        let (r_x, r_z) = (-c.b_c, c.z_c + self.h_b);
        let m_tc = [
            -r_z * f_tc[1],
            r_z * f_tc[0] - r_x * f_tc[2],
            r_x * f_tc[1] - c.yaw_inertia() * w_dot,
        ];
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
        // What the base supplies beyond the wheels' joints for each line's
        // momentum change k θ'' + ω × k θ' (the rotors'), [roll, pitch]:
        // the pitch part is the whole line's, the roll part the rotor's (the
        // wheel's gyroscopic moment is in tau_tx).
        let [k_l, k_r] = self.drive_momentum;
        let drive_roll = [(k_l, 0), (k_r, 1)]
            .map(|(k, i)| -k[0] * th_ddot[i] + w * (k[1] - self.I_wyy) * th_dot[i]);
        let drive_pitch =
            [(k_l, 0), (k_r, 1)].map(|(k, i)| -k[1] * th_ddot[i] - w * k[0] * th_dot[i]);
        // Base z: the normal forces on the base carry everything above the wheels.
        let sum_ftz_and_castor = -f_tm[2] - f_tc[2] - self.m_b * g3;
        // Base roll, but for the castor's share: the moments about the
        // base's mass centre that the wheels' normal forces balance.
        let z_Lb = self.z_L - (R - self.h_b);
        let roll = tau_tx[0] + tau_tx[1] + drive_roll[0] + drive_roll[1]
            - self.h_b * (f_ty[0] + f_ty[1])
            + self.y_m * f_tm[2]
            - z_Lb * tow.f_tLy
            - self.z_m * f_tm[1]
            + m_tc[0];
        // The weights' moment arm per radian of pitch: a nose-down pitch θ
        // moves each mass θ z ahead (z above the axle), and the robot rests
        // pitched onto its castor by the lift and the contacts' penetrations.
        let weight_height =
            -g3 * (self.M_m * (self.z_m - self.h_b) - self.m_b * self.h_b + 2.0 * c.m_c * c.z_c);
        let castor_wheels = c.swivels(d).map(|x_s| c.trailing(x_s, v, w));

        let mut tau_a = [0.0; 2];
        let mut solution = Solution::default();
        for _ in 0..self.bearing.map_or(1, |_| 50) {
            // Base pitch: the drives' reactions and the moments of the
            // forces about the base's mass centre give the castor force.
            let sum_tau_ty = drive_pitch[0] + drive_pitch[1] - tau_a[0] - tau_a[1] - R * sum_fcx;
            let pitch = sum_tau_ty + d * sum_ftz_and_castor + self.h_b * sum_ftx
                - self.x_m * f_tm[2]
                + z_Lb * tow.f_tLx
                + self.z_m * f_tm[0]
                + m_tc[1];
            // The castor touches under its wheel centre [x, y] from the logic
            // centre, at x + θ z_c once pitched by θ onto it: with the wheels'
            // share d (S - f_t3z) moved over, pitch + θ W z = x f_t3z. The
            // pitch is θ = h/x for a clearance h under the castor's wheel.
            let load =
                |[x, _]: [f64; 2], h: f64| (pitch * x + h * weight_height) / (x * x + h * c.z_c);
            let [front, rear] = castor_wheels.map(|wheel| load(wheel, c.lift));
            let castor_front = front >= 0.0 && (front > 0.0 || rear <= 0.0);
            let (wheel, rigid) =
                if castor_front { (castor_wheels[0], front) } else { (castor_wheels[1], rear) };
            // The contacts' static penetrations at these loads add to the
            // lift's clearance; one correction suffices, the loads hardly
            // move with it (a gain of about 0.04).
            let wheel_load = 0.5 * (sum_ftz_and_castor - rigid) - self.m_w * g3;
            let clearance = c.lift + c.sink(wheel_load, rigid);
            let f_t3z = load(wheel, clearance);
            let theta = clearance / wheel[0];
            // The wheels take the rest: the sum, and the difference from the
            // roll balance with the castor's share at its lateral offset.
            let sum_ftz = sum_ftz_and_castor - f_t3z;
            let diff_ftz = -(roll + wheel[1] * f_t3z) / b1;
            let f_tz = [(sum_ftz + diff_ftz) / 2.0, (sum_ftz - diff_ftz) / 2.0];
            let f_cz = [f_tz[0] - self.m_w * g3, f_tz[1] - self.m_w * g3];
            // Wheel yaw: vertical friction torque at the contact, opposing omega.
            let tau_tz = [
                self.vertical_friction.torque(w, f_cz[0]) - self.I_wxx * w_dot,
                self.vertical_friction.torque(w, f_cz[1]) - self.I_wxx * w_dot,
            ];
            // Base yaw gives the difference of the traction forces.
            let yaw = tau_tz[0] + tau_tz[1] + tow.tau_tLz + tau_tmz - d * (f_ty[0] + f_ty[1])
                + self.x_L * tow.f_tLy
                + self.x_m * f_tm[1]
                - self.y_L * tow.f_tLx
                - self.y_m * f_tm[0]
                + m_tc[2]
                // Pitched by θ, each part sits θ z further forward of the
                // base's mass centre (z above it): the lateral forces' arms
                // grow by that, which the yaw, held only by the vertical
                // friction, feels (0.15 deg over test 4's turn).
                + theta
                    * (self.z_m * f_tm[1]
                        + r_z * f_tc[1]
                        + self.h_b * (f_ty[0] + f_ty[1])
                        + z_Lb * tow.f_tLy);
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
}
