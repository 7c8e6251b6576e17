//! Normal force of the wheel–ground contact (eq. 3.1–3.3): Adams's impact
//! function, a spring `k δ^e` with a damper that ramps up over the first
//! penetration, and the static penetration that carries a load at rest.
//!
//! The thesis writes Adams's impact function in the distance `q` between the
//! bodies, with contact below `q_0`:
//!
//! ```text
//! F_n = k (q_0 − q)^e − c_max q' STEP(q, q_0 − d, 1, q_0, 0)   q <= q_0   (eq. 3.1)
//! F_n = 0                                                      q >  q_0
//! ```
//!
//! With `δ = q_0 − q` and `δ' = −q'` the ramp is `STEP(q, q_0 − d, 1, q_0, 0)
//! = STEP(δ, 0, 0, d, 1)` (the cubic is point-symmetric, `f(1 − s) = 1 −
//! f(s)`), so
//!
//! ```text
//! F_n = max(0, k δ^e + c(δ) δ'),   c(δ) = STEP(δ, 0, 0, d, c_max)     δ > 0
//! F_n = 0                                                            δ <= 0
//! ```
//!
//! The damper opposes the penetration velocity: it pushes harder while the
//! wheel sinks in (`δ' > 0`) and less while it comes out. `c(δ)` rises from 0
//! at first touch to `c_max` at `δ = d` and stays there, so the force is
//! continuous at impact (eq. 3.3's purpose). The `max(0, ·)` is not in the
//! seed's eq. 3.1; it is in Adams's definition of IMPACT (`max(0, k (x1 −
//! x)^e − STEP(x, x1 − d, cmax, x1, 0) x')`), and it is physics: a contact
//! can push, never pull, so a fast separation gives zero force, not a
//! negative one. A NaN input gives a NaN force (never a silent 0) so that a
//! diverging state shows.
//!
//! # At rest (test 1)
//!
//! With `δ' = 0` the force is the spring's, and the static penetration is
//! `δ = (F_n/k)^(1/e)` ([`Contact::static_penetration`]). Table 3.11 in SI:
//! `k = 10^4 · 100^1.1 = 1.585e6 N/m^1.1` (driving wheel), `1.426e5
//! N/m^1.1` (castor). For test 1's forces (DESIGN §8):
//!
//! ```text
//! contact              F_n \[N\]   δ [mm]   k_eq = e F_n/δ [N/m]
//! left driving wheel   296.26    0.4080   7.99e5
//! right driving wheel  312.84    0.4287   8.03e5
//! front castor          30.71    0.4639   7.28e4
//! front castor          32.9     0.4938   (the trailing-castor load)
//! ```
//!
//! Every static penetration is about four times the ramp `d = 0.1 mm`, so
//! at rest the damping is the full `c_max` (10^4 N·s/m wheel, 10^3 castor).
//! A driving wheel carrying `m = F_n/g ≈ 30 kg` is then damped at `ζ = c_max /
//! (2 √(k_eq m)) ≈ 1.02`, a castor with 3.1 kg at `ζ ≈ 1.05`: both about
//! critical, the "smooth normal force without oscillations" ch. 3.3 tuned
//! for. The wheel's vertical modes are then at about −130 and −200 1/s: a
//! stiff part for the integrator of the multibody model.
//!
//! # Seed ambiguities and decisions
//!
//! - Sign of the damper: eq. 3.1's `−c_max q'` is in the distance `q`;
//!   in the penetration it is `+c(δ) δ'` (see above).
//! - The clamp at zero: Adams's IMPACT has it, eq. 3.1 does not; kept.

use super::{step, Contact};

impl Contact {
    /// Damping coefficient `c(δ) = STEP(δ, 0, 0, d, c_max)` [N·s/m] at
    /// penetration `delta` \[m\] (eq. 3.3): 0 at first touch, `c_max` from `δ =
    /// d` on.
    #[inline]
    pub fn damping(&self, delta: f64) -> f64 {
        step(delta, 0.0, 0.0, self.d, self.c_max)
    }

    /// Normal force `F_n` \[N\] on the wheel (eq. 3.1): `max(0, k δ^e + c(δ)
    /// δ')` for penetration `delta > 0` \[m\] and its rate `delta_dot` [m/s]
    /// (positive while penetrating deeper), 0 for `delta <= 0`. Never
    /// negative; NaN in, NaN out.
    #[inline]
    pub fn normal_force(&self, delta: f64, delta_dot: f64) -> f64 {
        if delta <= 0.0 {
            return 0.0;
        }
        // `δ^e` as `exp(e ln δ)`: libm's `pow` (extra-precise, with its
        // special cases) costs about twice `ln` and `exp`, and this force is
        // the body's hottest call (5 per evaluation). `exp` turns `ln`'s
        // rounding into a relative error of `|e ln δ|` ulps, about 10 at
        // these penetrations (2e-15).
        let F = self.k * (self.e * delta.ln()).exp() + self.damping(delta) * delta_dot;
        // `F < 0.0` is false for NaN, which passes through.
        if F < 0.0 {
            0.0
        } else {
            F
        }
    }

    /// Static penetration `δ = (F_n/k)^(1/e)` \[m\] that carries the normal
    /// force `F_n` \[N\] at rest (eq. 3.1 with `δ' = 0`); 0 for `F_n <= 0`.
    #[inline]
    pub fn static_penetration(&self, F_n: f64) -> f64 {
        if F_n <= 0.0 {
            0.0
        } else {
            (F_n / self.k).powf(1.0 / self.e)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::{Robot, G};
    use crate::testing::{assert_close, assert_rel};

    #[test]
    fn eq_3_1_ramp_in_distance_equals_ramp_in_penetration() {
        let c = Contact::driving_wheel();
        let q_0 = 0.1;
        for delta in [-1e-4, 0.0, 1e-6, 2.5e-5, 5e-5, 9e-5, 1e-4, 3e-4] {
            let q = q_0 - delta;
            let thesis = c.c_max * step(q, q_0 - c.d, 1.0, q_0, 0.0);
            // q = q_0 − δ rounds at 1e-17 m, against d = 1e-4 m.
            assert_close(c.damping(delta), thesis, 1e-8 * c.c_max);
        }
    }

    #[test]
    fn no_force_without_penetration() {
        let c = Contact::driving_wheel();
        for delta_dot in [-10.0, 0.0, 10.0, f64::NAN] {
            assert_eq!(c.normal_force(0.0, delta_dot), 0.0);
            assert_eq!(c.normal_force(-1e-3, delta_dot), 0.0);
        }
    }

    #[test]
    fn spring_force_at_rest_and_damping_ramp() {
        let c = Contact::driving_wheel();
        for delta in [1e-6, 5e-5, 1e-4, 4e-4, 2e-3] {
            // `exp(e ln δ)` against `pow`: |e ln δ| <= 15.2 ulps apart (at 1e-6 m).
            assert_rel(c.normal_force(delta, 0.0), c.k * delta.powf(c.e), 16.0 * f64::EPSILON);
        }
        // The damping part k δ^e aside: 0 → c_max over d, then flat.
        let part = |delta: f64| (c.normal_force(delta, 0.01) - c.normal_force(delta, 0.0)) / 0.01;
        assert_close(part(1e-9), 0.0, 1e-2);
        assert_rel(part(0.5 * c.d), 0.5 * c.c_max, 1e-9);
        assert_rel(part(0.25 * c.d), c.c_max * 0.0625 * 2.5, 1e-9);
        assert_rel(part(c.d), c.c_max, 1e-9);
        assert_rel(part(3.0 * c.d), c.c_max, 1e-9);
        assert_rel(part(0.01), c.c_max, 1e-9);
        // Continuous at first touch, even when hitting fast: below 1 mN at
        // 1 nm penetration and 1 m/s.
        assert!(c.normal_force(1e-9, 1.0) < 1e-3);
    }

    #[test]
    fn damper_opposes_the_penetration_velocity() {
        let c = Contact::driving_wheel();
        let delta = 4e-4;
        let rest = c.normal_force(delta, 0.0);
        assert!(c.normal_force(delta, 0.01) > rest, "sinking in pushes harder");
        assert!(c.normal_force(delta, -0.01) < rest, "coming out pushes less");
        // It only takes energy out: the damper's power F_d δ' >= 0.
        for delta_dot in [-0.02, -1e-3, 0.0, 1e-3, 0.1] {
            let damper = c.normal_force(delta, delta_dot) - rest;
            assert!(damper * delta_dot >= 0.0, "at {delta_dot} m/s");
        }
    }

    #[test]
    fn never_pulls_on_fast_separation() {
        for c in [Contact::driving_wheel(), Contact::castor()] {
            for delta in [1e-6, 5e-5, 1e-4, 4e-4, 1e-3] {
                for delta_dot in [-1e-3, -0.1, -1.0, -100.0, f64::MIN] {
                    let F = c.normal_force(delta, delta_dot);
                    assert!(F >= 0.0, "{F} at {delta} m, {delta_dot} m/s");
                }
            }
            // Just where the damper cancels the spring it is zero.
            let delta: f64 = 4e-4;
            let cancel = -c.k * delta.powf(c.e) / c.c_max;
            assert_eq!(c.normal_force(delta, 1.5 * cancel), 0.0);
            assert!(c.normal_force(delta, 0.5 * cancel) > 0.0);
        }
    }

    /// The static penetrations of the module doc's table.
    #[test]
    fn static_penetration_under_test_1_loads() {
        let r = Robot::design();
        let (w, c) = (r.wheel_contact, r.castor_contact);
        assert_eq!(format!("{:.4e}", w.k), "1.5849e6");
        assert_eq!(format!("{:.4e}", c.k), "1.4264e5");
        let cases = [
            (w, 296.26, "0.4080", "7.99e5"),
            (w, 312.84, "0.4287", "8.03e5"),
            (c, 30.71, "0.4639", "7.28e4"),
            (c, 32.9, "0.4938", "7.33e4"),
        ];
        for (contact, F, mm, k_eq) in cases {
            let delta = contact.static_penetration(F);
            assert_eq!(format!("{:.4}", delta * 1e3), mm, "{F} N");
            assert_rel(contact.normal_force(delta, 0.0), F, 1e-12);
            assert_eq!(format!("{:.2e}", contact.e * F / delta), k_eq, "{F} N");
            // Deeper than the ramp: at rest the damping is full.
            assert!(delta > 4.0 * contact.d);
            assert_eq!(contact.damping(delta), contact.c_max);
        }
        // About critical damping of a wheel's share of the mass (≈ 30 kg).
        let F = 296.26;
        let k_eq = w.e * F / w.static_penetration(F);
        let zeta = w.c_max / (2.0 * (k_eq * F / G).sqrt());
        assert_close(zeta, 1.02, 5e-3);
        let F = 30.71;
        let k_eq = c.e * F / c.static_penetration(F);
        assert_close(c.c_max / (2.0 * (k_eq * F / G).sqrt()), 1.05, 5e-3);
        assert_eq!(w.static_penetration(0.0), 0.0);
        assert_eq!(w.static_penetration(-5.0), 0.0);
    }
}
