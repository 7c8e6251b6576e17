//! Vertical friction torque at a driving wheel's contact (tests 5a and 5b,
//! DESIGN §8), and the spinning-wheel tests of ch. 3.3 that support its slope.
//!
//! At a driving wheel's patch the thesis's models use a friction arm `μ_v`
//! and the torque `T_z = −μ_v f_cz` about `n`, opposing the wheel's yaw rate
//! `ω` relative to the ground ([`VerticalFriction::torque`]). The thesis
//! tried two arms, and both are here, added:
//!
//! ```text
//! μ_v = c ω + μ_C R_contact s(ω),     s(ω) = tanh(ω / ω_C),  ω_C = 0.01 rad/s
//! ```
//!
//! - Test 5b's linear arm `c ω` (`c = 0.009 m·s/rad`, the default): the one
//!   that matched Adams.
//! - Test 5a's Coulomb arm `μ_C R_contact`: a constant friction coefficient
//!   (the contact's dynamic `μ_d = 0.1`, since Adams's stiction transition is
//!   at a very low `ω`) on the radius `R_contact = 0.02 m` of a circular
//!   patch, the same reading `c = μ R_contact` test 5b gives its slope. Off
//!   by default (`μ_C = 0`); test 5a is `c = 0`, `μ_C = 0.1`.
//!
//! The arm depends on `ω` alone, so the torque stays linear in the normal
//! force and the inverse model solves it with `f_cz` in closed form.
//!
//! The sign is smoothed so the forward model's right-hand side stays
//! continuous (a jump at `ω = 0` would stall its step-size control) and the
//! robot at rest feels no torque. [`OMEGA_COULOMB`] = 0.01 rad/s is a fifth
//! of the slowest turn of the thesis's profiles (test 6a's 0.05 rad/s, where
//! `tanh 5` is 0.9999), so at the turning rates of ch. 5 the torque is test
//! 5a's constant `μ_d R_contact f_cz` within 1e-4; its slope at rest, `μ_C
//! R_contact f_cz / ω_C ≈ 60 N·m·s/rad` per wheel, damps the yaw (about 4.3
//! kg·m²) at about 30 1/s, far below the contact modes the forward model's
//! step already resolves (about 2100 1/s, `body::integration`).
//!
//! # Ch. 3.3's spinning wheel
//!
//! From the contact laws alone, in closed form (the tests hold the numbers):
//!
//! - Tables 3.3 and 3.4, `DD`: a 10 kg wheel (table 3.2) at rest sinks
//!   `(98.1 N/k)^(1/e)`, so its centre is at 9.88, 9.77, 9.02 cm for `k =
//!   10^3, 500, 100 N/cm^1.1`, whatever the cylinder length: all five printed
//!   values.
//! - The spinning-wheel torques need a law for how the patch spreads the
//!   force, which the seed does not give. A uniformly loaded disc with the
//!   area of the patch (cylinder length `L` times the chord `2 √(2Rδ − δ²)`),
//!   radius `ρ`, has the torque `(2/3) μ F_n ρ`; with `μ_d` this gives all
//!   four `T_d` of tables 3.3–3.4 within their printed digits, and with `μ_s`
//!   all four `T_s` within 0.1 N·cm (`T_s/T_d = μ_s/μ_d` exactly). The
//!   speeds `w_v2` at which the torque peaks fit a slip speed `ω ρ/2 = v_s =
//!   0.01 m/s` within 2.5 %. This is a reconstruction, not a seed law; the
//!   tests keep it in their own helper. Linearised in the stiction branch it
//!   gives `c = μ_s ρ²/(2 v_s)`: 0.0086–0.0088 m·s/rad for the driving wheels
//!   of test 1 (`s_w` = 5 cm), against the 0.009 tuned by trial in test 5b,
//!   which supports both.
//!
//! # Seed ambiguities and decisions
//!
//! - The spinning-wheel test of ch. 3.3 prints `v_s = 0.1 m/s` and `v_d =
//!   0.01 m/s`, the reverse of the definitions and of table 3.11; taken as
//!   swapped (the peak speeds `w_v2` fit `v_s = 0.01 m/s`), and
//!   `Contact::validate` requires `v_d > v_s`.
//! - Table 3.4 prints `w_v2 = −98.8 deg/s` for the run table 3.3 prints as
//!   `+98.8`; a sign slip, the wheel does not reverse.

use serde::{Deserialize, Serialize};

/// Yaw rate `ω_C` [rad/s] of the Coulomb arm's smoothed sign `tanh(ω/ω_C)`
/// (module doc).
pub const OMEGA_COULOMB: f64 = 0.01;

/// Vertical friction torque at a driving wheel's contact (thesis ch. 5,
/// tests 5a and 5b; DESIGN §8): the arm `μ_v = c ω + μ_C R_contact
/// tanh(ω/ω_C)`, torque `μ_v f_cz`, opposing the yaw rate `ω`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct VerticalFriction {
    /// Slope `c` [m·s/rad] of the linear arm (test 5b), tuned against Adams.
    /// The thesis reads it as `c = μ R_contact` with `μ = 0.45`.
    pub c: f64,
    /// Coulomb coefficient `μ_C` \[1\] of the constant arm (test 5a: the
    /// contact's `μ_d = 0.1`); 0, the default, turns it off.
    pub mu_coulomb: f64,
    /// Radius `R_contact` \[m\] of the circular contact patch, the Coulomb
    /// arm's lever (test 5b: 0.02 m).
    pub R_contact: f64,
}

impl Default for VerticalFriction {
    /// Test 5b: `c = 0.009 m·s/rad`, no Coulomb arm, `R_contact = 0.02 m`.
    fn default() -> Self {
        Self { c: 0.009, mu_coulomb: 0.0, R_contact: 0.02 }
    }
}

impl VerticalFriction {
    /// Test 5a's law: the Coulomb arm `μ_d R_contact` alone (`c = 0`),
    /// with the driving wheels' dynamic coefficient `mu_d` (0.1).
    pub fn test_5a(mu_d: f64) -> Self {
        Self { c: 0.0, mu_coulomb: mu_d, ..Self::default() }
    }

    /// Checks `c`, `mu_coulomb`, `R_contact` finite and `>= 0`; the error
    /// names the first bad field.
    pub fn validate(&self) -> Result<(), String> {
        crate::non_negative("c", self.c)?;
        crate::non_negative("mu_coulomb", self.mu_coulomb)?;
        crate::non_negative("R_contact", self.R_contact)
    }

    /// Friction arm `μ_v = c ω + μ_C R_contact tanh(ω/ω_C)` \[m\] at yaw
    /// rate `omega` [rad/s].
    #[inline]
    pub fn mu_v(&self, omega: f64) -> f64 {
        self.c * omega + self.mu_coulomb * self.R_contact * (omega / OMEGA_COULOMB).tanh()
    }

    /// Vertical friction torque `T_z = −μ_v(ω) f_cz` [N·m] on a driving
    /// wheel about the ground normal (tests 5a-5b, DESIGN §8), for its yaw
    /// rate `omega` [rad/s] relative to the ground and its normal force
    /// `f_cz` \[N\]: it opposes the rotation.
    #[inline]
    pub fn torque(&self, omega: f64, f_cz: f64) -> f64 {
        -self.mu_v(omega) * f_cz
    }
}

#[cfg(test)]
mod tests {
    use crate::contact::tests::{cm_contact, DEG, M_3_2, R_3_2};
    use crate::contact::{Contact, VerticalFriction};
    use crate::robot::{Robot, G};
    use crate::testing::{assert_close, assert_rel};

    #[test]
    fn vertical_friction_torque_opposes_the_yaw_rate() {
        let f = Robot::design().vertical_friction;
        // Test 5b: c = 0.009 m·s/rad; 0.35 rad/s on 296.26 N.
        assert_close(f.torque(0.35, 296.26), -0.009 * 0.35 * 296.26, 1e-15);
        for omega in [-0.5, -0.01, 0.0, 0.02, 0.35, 1.0] {
            let T = f.torque(omega, 300.0);
            assert!(T * omega <= 0.0, "at {omega} rad/s");
            assert_eq!(f.torque(-omega, 300.0), -T);
        }
        assert_eq!(f.torque(0.3, 0.0), 0.0);
    }

    #[test]
    fn coulomb_arm_by_hand() {
        let both = VerticalFriction { c: 0.009, mu_coulomb: 0.1, R_contact: 0.02 };
        // At 0.35 rad/s on 296.26 N: tanh(35) = 1 to double precision, so
        // (0.009 · 0.35 + 0.1 · 0.02) · 296.26 = 0.0051500 · 296.26.
        assert_close(both.torque(0.35, 296.26), -0.00515 * 296.26, 1e-12);
        // At the transition speed ω_C = 0.01 rad/s: tanh 1 = 0.76159 41559 6.
        let coulomb = VerticalFriction::test_5a(0.1);
        assert_close(coulomb.torque(0.01, 300.0), -0.1 * 0.02 * 0.7615941559557649 * 300.0, 1e-15);
        // At test 6a's 0.05 rad/s, within 1e-4 of the constant 0.6 N·m.
        let T = coulomb.torque(0.05, 300.0);
        assert!((T + 0.6).abs() < 1e-4 * 0.6 && T > -0.6, "{T}");
        // At rest nothing; odd in ω; continuous through 0 with slope μ R f/ω_C.
        assert_eq!(coulomb.torque(0.0, 300.0), 0.0);
        for omega in [-0.3, -1e-3, 1e-6, 0.02, 1.0] {
            assert_eq!(coulomb.torque(-omega, 300.0), -coulomb.torque(omega, 300.0));
            assert!(coulomb.torque(omega, 300.0) * omega < 0.0, "at {omega} rad/s");
        }
        assert_close(coulomb.torque(1e-7, 300.0) / 1e-7, -0.1 * 0.02 * 300.0 / 0.01, 1e-6);
        // Linear in the normal force at any ω (the inverse model's solve).
        for omega in [0.003, 0.2] {
            let f = |f_cz| both.torque(omega, f_cz);
            assert_close(f(250.0) + f(50.0), f(300.0), 1e-15);
        }
    }

    #[test]
    fn negative_coefficients_are_refused_by_name() {
        let bad = |edit: fn(&mut VerticalFriction)| {
            let mut f = VerticalFriction::default();
            edit(&mut f);
            f.validate().unwrap_err()
        };
        assert!(bad(|f| f.mu_coulomb = -0.1).starts_with("mu_coulomb "));
        assert!(bad(|f| f.R_contact = f64::NAN).starts_with("R_contact "));
        assert_eq!(VerticalFriction::test_5a(0.1).validate(), Ok(()));
    }

    // --- Ch. 3.3 ---------------------------------------------------------

    /// The spinning-wheel tests' friction (ch. 3.3, velocities taken as
    /// swapped, see the module doc).
    fn spin_contact(k: f64) -> Contact {
        cm_contact(k, 10.0, 0.7, 0.3, 0.01, 0.1)
    }

    /// RECONSTRUCTION, not a seed law: radius \[m\] of the disc with the area of
    /// the flat patch of a cylinder (radius `R`, length `L`) pressed `delta`
    /// into a plane.
    fn patch_radius(R: f64, L: f64, delta: f64) -> f64 {
        let chord = 2.0 * (2.0 * R * delta - delta * delta).sqrt();
        (L * chord / std::f64::consts::PI).sqrt()
    }

    /// RECONSTRUCTION: vertical friction torque [N·m] of that disc, uniformly
    /// loaded with `F_n`, spinning at `omega`: arm `(2/3) ρ`, slip `ω ρ/2`.
    fn spin_torque(c: &Contact, omega: f64, F_n: f64, rho: f64) -> f64 {
        -c.mu(omega * rho / 2.0) * F_n * 2.0 / 3.0 * rho
    }

    #[test]
    fn tables_3_3_and_3_4_centre_height() {
        let F_n = M_3_2 * G;
        assert_close(F_n, 98.1, 1e-12);
        // (k [N/cm^e], DD [cm]): table 3.3's three, table 3.4's two (L = 1
        // and 8 cm: the same, the law has no length in it).
        for (k, DD) in [(1e3, "9.88"), (5e2, "9.77"), (1e2, "9.02"), (5e2, "9.77"), (5e2, "9.77")] {
            let delta = spin_contact(k).static_penetration(F_n);
            assert_eq!(format!("{:.2}", (R_3_2 - delta) * 100.0), DD, "k = {k}");
        }
    }

    #[test]
    fn tables_3_3_and_3_4_spin_torques_from_an_equal_area_disc() {
        // (k [N/cm^e], L [m], T_d, T_s [N·cm], w_v2 [deg/s]).
        let table = [
            (1e3, 0.01, -19.5, -45.5, 116.1),
            (5e2, 0.01, -22.8, -53.2, 98.8),
            (1e2, 0.01, -32.5, -75.9, 69.1),
            (5e2, 0.08, -64.5, -150.4, 35.6),
        ];
        let F_n = M_3_2 * G;
        for (k, L, T_d, T_s, w_v2) in table {
            let c = spin_contact(k);
            let rho = patch_radius(R_3_2, L, c.static_penetration(F_n));
            // Dynamic: the initial 2000 deg/s slips far beyond v_d.
            let dynamic = spin_torque(&c, 2000.0 * DEG, F_n, rho) * 100.0;
            assert_close(dynamic, T_d, 0.05);
            // Peak: at slip v_s.
            let omega_peak = 2.0 * c.v_s / rho;
            let peak = spin_torque(&c, omega_peak, F_n, rho) * 100.0;
            assert_close(peak, T_s, 0.1);
            assert_rel(peak / dynamic, c.mu_s / c.mu_d, 1e-12);
            assert_rel(omega_peak / DEG, w_v2, 0.025);
        }
    }

    #[test]
    fn test_5b_slope_follows_from_the_adams_patch() {
        // The robot's driving wheel (s_w = 5 cm) under test 1's loads, in
        // the stiction branch (ω ρ/2 << v_s at the robot's yaw rates):
        // T = −μ_s ρ² ω F_n/(2 v_s), i.e. c = μ_s ρ²/(2 v_s).
        let r = Robot::design();
        let (w, c) = (r.driving_wheel, r.wheel_contact);
        for (F_n, c_expected) in [(296.26, 0.00862), (312.84, 0.00883)] {
            let rho = patch_radius(w.R, w.s_w, c.static_penetration(F_n));
            let slope = c.mu_s * rho * rho / (2.0 * c.v_s);
            assert_close(slope, c_expected, 5e-6);
            assert_rel(slope, r.vertical_friction.c, 0.05);
            // The cubic barely bends at ω = 0.35 rad/s (test 4's ω_max).
            let omega = 0.35;
            let T = spin_torque(&c, omega, F_n, rho);
            assert_rel(T, -slope * omega * F_n, 0.04);
            // The thesis reads c = μ R_contact with R_contact = 2 cm.
            assert_close(rho, 0.017, 1e-3);
        }
    }
}
