//! Coulomb friction with stiction of the wheel–ground contact (ch. 3.1.2):
//! Adams's friction coefficient over the slip speed, the creep speed of the
//! velocity-regularised stiction, and the isotropic friction force on the
//! 2-D slip.
//!
//! Coulomb friction `|F_f| = μ F_n` with a coefficient that depends on the
//! slip speed. The seed defines the two velocities in words (its figure 3.2b
//! is lost): at the stiction transition velocity `v_s` the coefficient is
//! maximum and equal to the static one, from the friction transition
//! velocity `v_d > v_s` on it is constant and equal to the dynamic one. Adams
//! joins the points with STEP, through zero at zero slip:
//!
//! ```text
//! μ(v) = STEP(v, −v_s, −μ_s, v_s, μ_s) = μ_s u (3 − u²)/2,  u = v/v_s   |v| <= v_s
//! μ(v) = sgn(v) STEP(|v|, v_s, μ_s, v_d, μ_d)                            v_s < |v| < v_d
//! μ(v) = sgn(v) μ_d                                                      |v| >= v_d
//! ```
//!
//! (the closed form of the first line: `s = (u + 1)/2` in the cubic gives
//! `−μ_s + 2 μ_s s²(3 − 2s) = μ_s (3u − u³)/2`.) [`Contact::mu`] is odd,
//! continuous with a continuous slope (zero at `±v_s` and `±v_d`, `1.5 μ_s/v_s`
//! through the origin), and never exceeds `μ_s`.
//!
//! The stiction is velocity-regularised: there is no sticking state, so a
//! contact that must carry a tangential force `μ F_n < μ_s F_n` creeps at the
//! slip speed where `μ(v) = μ`. With `u = 2 sin φ` the first line reads
//! `μ = μ_s sin 3φ`, so the creep speed is `v = 2 v_s sin(asin(μ/μ_s)/3)`
//! ([`Contact::creep_speed`]). On a 5° slope (`μ = tan 5° = 0.0875`) a
//! driving wheel creeps at 0.975 mm/s.
//!
//! On the plane the friction is isotropic and opposes the slip:
//!
//! ```text
//! F_f = −μ(|v|) F_n v/|v|                                       (Contact::friction_force)
//! ```
//!
//! `μ(|v|)/|v| = μ_s (3 − u²)/(2 v_s)` is bounded as `|v| → 0`, so the force
//! is evaluated through that ratio: exactly zero at zero slip, no division
//! by zero, and linear in `v` near it (a damper of `1.5 μ_s F_n / v_s`).
//! A drop of grip by a factor (the input `mu_scale`) is the force times that
//! factor: `μ` is linear in `(μ_s, μ_d)`, so this equals scaling both.
//!
//! # Ch. 3.3's longitudinal test
//!
//! From this law alone, in closed form (the tests hold the numbers): `μ_s
//! F_n = 29.43 N` at `v_s` and `μ_d F_n = 9.81 N` beyond `v_d`, with either
//! contact parameter set.
//!
//! # Seed ambiguities and decisions
//!
//! - Ch. 3.1.2's text sets `μ_d = 0.01`; table 3.11 has 0.1, which `Contact`
//!   holds (the tests of ch. 3.3 and 5 use 0.1 or more).

use super::{step, Contact};

impl Contact {
    /// Friction coefficient `μ(v)` \[1\] at the signed slip speed `v` [m/s]
    /// (ch. 3.1.2, Adams's curve, see [`contact::friction`](crate::contact::friction)):
    /// odd, 0 at 0, `μ_s` at `v_s`, `μ_d` from `v_d` on. The friction force is
    /// `−μ(v) F_n`.
    #[inline]
    pub fn mu(&self, v: f64) -> f64 {
        let a = v.abs();
        if a <= self.v_s {
            // STEP(v, −v_s, −μ_s, v_s, μ_s) in closed form: odd, no
            // cancellation near 0.
            let u = v / self.v_s;
            0.5 * self.mu_s * u * (3.0 - u * u)
        } else if a < self.v_d {
            v.signum() * step(a, self.v_s, self.mu_s, self.v_d, self.mu_d)
        } else {
            // Also NaN: NaN.signum() is NaN.
            v.signum() * self.mu_d
        }
    }

    /// `μ(s)/s` [s/m] at slip speed `s >= 0`: bounded at 0, where it is the
    /// slope `1.5 μ_s/v_s`.
    #[inline]
    fn mu_over_speed(&self, s: f64) -> f64 {
        if s <= self.v_s {
            let u = s / self.v_s;
            0.5 * self.mu_s * (3.0 - u * u) / self.v_s
        } else {
            self.mu(s) / s
        }
    }

    /// Slip speed [m/s] at which the friction coefficient reaches `mu` on the
    /// stiction branch, `2 v_s sin(asin(μ/μ_s)/3)`: the speed at which a
    /// contact creeps while it carries the tangential force `mu F_n`. `None`
    /// when `mu` is negative, NaN or above `μ_s` (the contact slides).
    pub fn creep_speed(&self, mu: f64) -> Option<f64> {
        let m = mu / self.mu_s;
        (0.0..=1.0).contains(&m).then(|| 2.0 * self.v_s * (m.asin() / 3.0).sin())
    }

    /// Friction force `F_f = −μ(|v|) F_n v/|v|` \[N\] on the wheel for the slip
    /// `slip = v` [m/s] of its contact point and the normal force `F_n >= 0`
    /// \[N\] (ch. 3.1.2), in the tangent basis of `slip`. Opposite to the slip,
    /// of magnitude `μ(|v|) F_n`, exactly zero at zero slip.
    #[inline]
    pub fn friction_force(&self, slip: [f64; 2], F_n: f64) -> [f64; 2] {
        debug_assert!(F_n >= 0.0 || F_n.is_nan(), "normal force must be >= 0, got {F_n}");
        // Slip speeds of m/s: no overflow to guard against, so no (slow) hypot.
        let g = -self.mu_over_speed((slip[0].powi(2) + slip[1].powi(2)).sqrt()) * F_n;
        [g * slip[0], g * slip[1]]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::tests::{cm_contact, slope, DEG, M_3_2};
    use crate::robot::G;
    use crate::testing::{assert_close, assert_rel};

    #[test]
    fn friction_coefficient_curve() {
        for c in [Contact::driving_wheel(), Contact::castor()] {
            let (v_s, v_d) = (c.v_s, c.v_d);
            assert_eq!(c.mu(0.0), 0.0);
            assert_eq!(c.mu(v_s), c.mu_s);
            assert_eq!(c.mu(-v_s), -c.mu_s);
            assert_eq!(c.mu(v_d), c.mu_d);
            assert_eq!(c.mu(10.0), c.mu_d);
            assert_eq!(c.mu(-1e3), -c.mu_d);
            // Midway down from μ_s to μ_d.
            assert_close(c.mu(0.5 * (v_s + v_d)), 0.5 * (c.mu_s + c.mu_d), 1e-15);
            for v in [1e-9, 1e-4, 0.003, v_s, 0.02, 0.07, v_d, 0.5, 3.0] {
                assert_eq!(c.mu(-v), -c.mu(v), "odd at {v} m/s");
            }
        }
    }

    #[test]
    fn stiction_branch_is_adams_step() {
        let c = Contact::driving_wheel();
        for i in -100..=100 {
            let v = i as f64 * 0.01 * c.v_s;
            let adams = step(v, -c.v_s, -c.mu_s, c.v_s, c.mu_s);
            assert_close(c.mu(v), adams, 1e-15);
        }
    }

    #[test]
    fn friction_coefficient_is_c1_and_bounded_by_mu_s() {
        let c = Contact::driving_wheel();
        let mu = |v| c.mu(v);
        // Continuous across v_s and v_d.
        for v in [c.v_s, c.v_d] {
            assert_close(mu(v * (1.0 + 1e-12)), mu(v * (1.0 - 1e-12)), 1e-10);
        }
        // Flat at the peak and where the dynamic value begins, on both sides.
        let h = 1e-7;
        for v in [c.v_s, c.v_d] {
            assert_close((mu(v + h) - mu(v)) / h, 0.0, 1e-3);
            assert_close((mu(v) - mu(v - h)) / h, 0.0, 1e-3);
        }
        // Slope 1.5 μ_s/v_s = 90 s/m through the origin.
        assert_close(slope(mu, 0.0, 1e-8), 1.5 * c.mu_s / c.v_s, 1e-6);
        let max = (0..=20_000).map(|i| mu(i as f64 * 1e-5)).fold(f64::MIN, f64::max);
        assert!(max <= c.mu_s, "{max}");
        assert_close(max, c.mu_s, 1e-12);
    }

    #[test]
    fn zero_slip_gives_zero_force() {
        let c = Contact::driving_wheel();
        assert_eq!(c.friction_force([0.0, 0.0], 300.0), [0.0, 0.0]);
        let F = c.friction_force([-0.0, 0.0], 300.0);
        assert!(F.iter().all(|f| *f == 0.0), "{F:?}");
        assert_eq!(c.friction_force([0.1, 0.2], 0.0), [0.0, 0.0]);
        // A vanishing slip gives a vanishing, finite force: a damper of
        // 1.5 μ_s F_n/v_s.
        for v in [1e-300, 1e-200, 1e-12] {
            let F = c.friction_force([v, -v], 300.0);
            let damper = 1.5 * c.mu_s * 300.0 / c.v_s;
            assert_rel(F[0], -damper * v, 1e-12);
            assert_rel(F[1], damper * v, 1e-12);
        }
    }

    #[test]
    fn friction_opposes_the_slip_in_every_direction() {
        let c = Contact::driving_wheel();
        let F_n = 296.26;
        for speed in [1e-5, 0.003, 0.01, 0.04, 0.1, 2.0] {
            for i in 0..72 {
                let a = (i as f64 * 5.0 + 1.0) * DEG;
                let v = [speed * a.cos(), speed * a.sin()];
                let F = c.friction_force(v, F_n);
                let magnitude = F[0].hypot(F[1]);
                assert_rel(magnitude, c.mu(speed) * F_n, 1e-12);
                // Antiparallel: no cross product, negative dot product.
                let cross = F[0] * v[1] - F[1] * v[0];
                assert_close(cross / (magnitude * speed), 0.0, 1e-14);
                assert_rel(F[0] * v[0] + F[1] * v[1], -magnitude * speed, 1e-12);
            }
        }
        // A pure longitudinal slip gets a pure longitudinal force.
        assert_eq!(c.friction_force([-1.0, 0.0], 100.0), [10.0, 0.0]);
        let F = c.friction_force([0.0, c.v_s], 100.0);
        assert_eq!(F[0], 0.0);
        assert_close(F[1], -60.0, 1e-12);
    }

    #[test]
    fn friction_scale_equals_scaled_coefficients() {
        // Issue 5's mu_scale: force times s = both coefficients times s.
        let c = Contact::driving_wheel();
        let s = 0.1;
        let scaled = Contact { mu_s: s * c.mu_s, mu_d: s * c.mu_d, ..c };
        for v in [[0.002, 0.0], [0.01, 0.01], [0.03, -0.05], [-0.4, 0.2]] {
            let (a, b) = (c.friction_force(v, 300.0), scaled.friction_force(v, 300.0));
            assert_close(s * a[0], b[0], 1e-12);
            assert_close(s * a[1], b[1], 1e-12);
        }
    }

    #[test]
    fn creep_speed_inverts_the_stiction_branch() {
        let c = Contact::driving_wheel();
        for mu in [0.0, 1e-6, 0.01, 0.0875, 0.3, 0.59, 0.6] {
            let v = c.creep_speed(mu).unwrap();
            assert!((0.0..=c.v_s).contains(&v), "{v}");
            assert_close(c.mu(v), mu, 1e-15);
        }
        assert_close(c.creep_speed(c.mu_s).unwrap(), c.v_s, 1e-17);
        assert_eq!(c.creep_speed(0.61), None);
        assert_eq!(c.creep_speed(-0.1), None);
        assert_eq!(c.creep_speed(f64::NAN), None);
        // The module doc's figure: a driving wheel holding on 5°.
        let v = c.creep_speed((5.0 * DEG).tan()).unwrap();
        assert_eq!(format!("{:.3}", v * 1e3), "0.975");
    }

    // --- Ch. 3.3 ---------------------------------------------------------

    #[test]
    fn longitudinal_test_forces_do_not_depend_on_contact_parameters() {
        // Ch. 3.3 "first test": μ_s = 0.3, μ_d = 0.1; two contact sets.
        for (k, c_max) in [(5000.0, 50.0), (500.0, 15.0)] {
            let c = cm_contact(k, c_max, 0.3, 0.1, 0.01, 0.1);
            let F_n = c.normal_force(c.static_penetration(M_3_2 * G), 0.0);
            let peak = c.friction_force([-c.v_s, 0.0], F_n);
            let dynamic = c.friction_force([-0.5, 0.0], F_n);
            assert_eq!(format!("{:.2}", peak[0]), "29.43");
            assert_eq!(format!("{:.2}", dynamic[0]), "9.81");
        }
    }
}
