//! Wheel–ground contact laws of the thesis's Adams model (ch. 3.1–3.3, table
//! 3.11): the impact normal force of eq. 3.1 with Adams's STEP ramp, the
//! Coulomb friction with stiction of ch. 3.1.2 on the 2-D slip of the contact
//! point, and the vertical friction torque at the driving wheels (test 5b).
//!
//! These are the point laws only: where the contact is, its penetration and
//! slip velocity, belong to the multibody model that uses them. The
//! parameters are [`Contact`] (table 3.11 in SI, `Robot::wheel_contact`,
//! `Robot::castor_contact`) and [`VerticalFriction`]; this module adds their
//! methods and the [`step`] function.
//!
//! The laws are in three modules, each with its derivation, the thesis
//! numbers its tests reproduce and the seed's ambiguities it settles: the
//! normal force `F_n = max(0, k δ^e + c(δ) δ')` of eq. 3.1–3.3 ([`normal`]),
//! the Coulomb friction with stiction `F_f = −μ(|v|) F_n v/|v|` of ch. 3.1.2
//! ([`friction`]), and the vertical friction torque `T_z = −c ω f_cz` of
//! test 5b with the spinning-wheel tests of ch. 3.3 ([`vertical`]). Adams's
//! STEP ramp, which the first two share, is here.
//!
//! # Conventions
//!
//! ```text
//! n      unit normal of the ground plane, pointing out of the ground
//! δ      penetration \[m\]: depth of the wheel's deepest point below the plane,
//!        along n; δ > 0 in contact, δ <= 0 apart
//! δ'     dδ/dt [m/s]: > 0 while penetrating deeper (approaching), < 0 while
//!        separating; δ' = −(v_wheel − v_ground)·n at the contact point
//! v      slip [m/s]: velocity of the wheel's material point at the contact
//!        relative to the ground, in the tangent plane, as [v_1, v_2] in any
//!        orthonormal tangent basis (e.g. longitudinal slip, lateral slide)
//! F_n    normal force \[N\] on the wheel, along +n (the ground gets −F_n n)
//! F_f    friction force \[N\] on the wheel, in the same tangent basis as v
//! ```
//!
//! # Revolute-joint friction (eq. 3.4)
//!
//! Not here. Eq. 3.4 with only the joint reactions (which the thesis uses,
//! ch. 3.2) and the `μ` of eq. 4.5 is `BearingFriction::torque`. Table 3.1
//! names the Adams joint-friction parameters (`μ_s`, `μ_d`, `v_s`, the
//! transition velocity coefficient `m`, the maximum stiction deformation
//! `Δ_max`) but gives no values, and the seed does not give the law they
//! enter; there is nothing to take a `Default` from.

// Thesis symbols (F_n, T_d, R, L, …) keep their capitals.
#![allow(non_snake_case)]

pub mod friction;
pub mod normal;
pub mod vertical;

use serde::{Deserialize, Serialize};

#[doc(inline)]
pub use vertical::VerticalFriction;

/// Wheel–ground contact of the Adams model (thesis ch. 3.1, table 3.11): an
/// impact force `k δ^e` plus damping that ramps up to `c_max` over the
/// penetration `d`, and a Coulomb friction with stiction.
///
/// Table 3.11 gives `k` in N/cm^e; in SI `k [N/m^e] = k [N/cm^e] · 100^e`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Contact {
    /// Spring stiffness `k` [N/m^e].
    pub k: f64,
    /// Spring exponent `e` \[1\].
    pub e: f64,
    /// Maximum damping coefficient `c_max` [N·s/m].
    pub c_max: f64,
    /// Damping ramp-up distance `d` \[m\]: the penetration at which damping
    /// reaches `c_max`.
    pub d: f64,
    /// Static friction coefficient `μ_s` \[1\].
    pub mu_s: f64,
    /// Dynamic friction coefficient `μ_d` \[1\].
    pub mu_d: f64,
    /// Stiction transition velocity `v_s` [m/s]: slip speed of peak friction
    /// `μ_s`.
    pub v_s: f64,
    /// Friction transition velocity `v_d` [m/s]: slip speed from which the
    /// friction is `μ_d`.
    pub v_d: f64,
}

impl Default for Contact {
    /// The driving wheels' contact, [`Contact::driving_wheel`].
    fn default() -> Self {
        Self::driving_wheel()
    }
}

impl Contact {
    /// Driving wheel–ground contact (table 3.11, upper half).
    pub fn driving_wheel() -> Self {
        Self::from_table_3_11(1e4, 1.1, 1e2, 0.01, 0.6, 0.1, 1.0, 10.0)
    }

    /// Castor–ground contact (table 3.11, lower half).
    pub fn castor() -> Self {
        Self::from_table_3_11(900.0, 1.1, 10.0, 0.01, 0.2, 0.1, 1.0, 10.0)
    }

    /// From table 3.11's units: `k` [N/cm^e], `c_max` [N/(cm/s)], `d` [cm],
    /// `v_s`, `v_d` [cm/s].
    #[allow(clippy::too_many_arguments)]
    fn from_table_3_11(
        k: f64,
        e: f64,
        c_max: f64,
        d: f64,
        mu_s: f64,
        mu_d: f64,
        v_s: f64,
        v_d: f64,
    ) -> Self {
        const CM: f64 = 0.01;
        Self {
            k: k * (1.0 / CM).powf(e),
            e,
            c_max: c_max / CM,
            d: d * CM,
            mu_s,
            mu_d,
            v_s: v_s * CM,
            v_d: v_d * CM,
        }
    }

    /// Checks `k`, `e`, `d`, `v_s` finite and `> 0`, `c_max`, `μ_s`, `μ_d`
    /// finite and `>= 0`, and `v_d > v_s` (the friction curve needs the
    /// friction transition above the stiction one); the error names the first
    /// bad field.
    pub fn validate(&self) -> Result<(), String> {
        crate::positive("k", self.k)?;
        crate::positive("e", self.e)?;
        crate::non_negative("c_max", self.c_max)?;
        crate::positive("d", self.d)?;
        crate::non_negative("mu_s", self.mu_s)?;
        crate::non_negative("mu_d", self.mu_d)?;
        crate::positive("v_s", self.v_s)?;
        crate::require(
            self.v_d.is_finite() && self.v_d > self.v_s,
            "v_d",
            self.v_d,
            &format!("finite and > v_s = {}", self.v_s),
        )
    }
}

/// Adams's STEP function: a cubic from `(x0, h0)` to `(x1, h1)`, constant
/// outside.
///
/// ```text
/// STEP(x, x0, h0, x1, h1) = h0                       x <= x0
///                         = h0 + (h1 − h0) s² (3 − 2s),  s = (x − x0)/(x1 − x0)
///                         = h1                       x >= x1
/// ```
///
/// Value and first derivative are continuous (the slope is zero at both
/// ends, `1.5 (h1 − h0)/(x1 − x0)` at the midpoint); the second derivative
/// jumps at the ends. Requires `x0 < x1` (Adams rejects anything else). A
/// NaN `x` gives NaN.
#[inline]
pub fn step(x: f64, x0: f64, h0: f64, x1: f64, h1: f64) -> f64 {
    debug_assert!(x0 < x1, "STEP needs x0 < x1, got {x0} and {x1}");
    if x <= x0 {
        h0
    } else if x >= x1 {
        h1
    } else {
        let s = (x - x0) / (x1 - x0);
        h0 + (h1 - h0) * s * s * (3.0 - 2.0 * s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::assert_close;

    pub(super) const DEG: f64 = std::f64::consts::PI / 180.0;

    /// A contact from the units of ch. 3.3 and table 3.11: `k` [N/cm^e],
    /// `c_max` [N/(cm/s)], `d` [cm], `v_s`, `v_d` [m/s].
    pub(super) fn cm_contact(
        k: f64,
        c_max: f64,
        mu_s: f64,
        mu_d: f64,
        v_s: f64,
        v_d: f64,
    ) -> Contact {
        let e = 1.1;
        let c = Contact {
            k: k * 100f64.powf(e),
            e,
            c_max: c_max * 100.0,
            d: 0.01e-2,
            mu_s,
            mu_d,
            v_s,
            v_d,
        };
        assert_eq!(c.validate(), Ok(()));
        c
    }

    /// Table 3.2's wheel, which ch. 3.3's tests load: 10 kg on radius 0.1 m;
    /// its weight 98.1 N.
    pub(super) const M_3_2: f64 = 10.0;
    pub(super) const R_3_2: f64 = 0.1;

    /// Central difference of `f` at `x` with step `h`.
    pub(super) fn slope(f: impl Fn(f64) -> f64, x: f64, h: f64) -> f64 {
        (f(x + h) - f(x - h)) / (2.0 * h)
    }

    #[test]
    fn step_endpoints_midpoint_and_clamping() {
        let (x0, h0, x1, h1) = (2.0, -3.0, 6.0, 5.0);
        assert_eq!(step(x0, x0, h0, x1, h1), h0);
        assert_eq!(step(x1, x0, h0, x1, h1), h1);
        assert_eq!(step(4.0, x0, h0, x1, h1), 1.0);
        assert_eq!(step(-1e9, x0, h0, x1, h1), h0);
        assert_eq!(step(1e9, x0, h0, x1, h1), h1);
        // s = 1/4: h0 + 8 · (1/16) · 2.5.
        assert_close(step(3.0, x0, h0, x1, h1), -3.0 + 8.0 * 2.5 / 16.0, 1e-15);
        // Descending steps work the same way.
        assert_eq!(step(0.5, 0.0, 1.0, 1.0, 0.0), 0.5);
        assert!(step(f64::NAN, x0, h0, x1, h1).is_nan());
    }

    #[test]
    fn step_is_c1_and_monotone() {
        let f = |x: f64| step(x, 0.0, 1.0, 2.0, 4.0);
        // Zero slope at both ends, from inside and from outside.
        let h = 1e-6;
        for x in [0.0, 2.0] {
            assert_close((f(x + h) - f(x)) / h, 0.0, 1e-5);
            assert_close((f(x) - f(x - h)) / h, 0.0, 1e-5);
        }
        // 1.5 (h1 − h0)/(x1 − x0) at the midpoint.
        assert_close(slope(f, 1.0, 1e-6), 2.25, 1e-8);
        let values: Vec<f64> = (0..=200).map(|i| f(i as f64 * 0.01)).collect();
        assert!(values.windows(2).all(|w| w[1] >= w[0]));
        // Point symmetry f(1 − s) = 1 − f(s), which turns eq. 3.1's ramp in
        // the distance q into one in the penetration δ.
        for s in [0.0, 0.1, 0.3, 0.5, 0.77, 1.0] {
            let unit = |s| step(s, 0.0, 0.0, 1.0, 1.0);
            assert_close(unit(1.0 - s), 1.0 - unit(s), 1e-15);
        }
    }

    #[test]
    fn nan_state_gives_nan_force() {
        let c = Contact::driving_wheel();
        assert!(c.normal_force(f64::NAN, 0.0).is_nan());
        assert!(c.normal_force(1e-4, f64::NAN).is_nan());
        assert!(c.mu(f64::NAN).is_nan());
        let F = c.friction_force([f64::NAN, 0.0], 100.0);
        assert!(F[0].is_nan() && F[1].is_nan(), "{F:?}");
        assert!(c.friction_force([0.1, 0.0], f64::NAN)[0].is_nan());
    }

    #[test]
    fn contact_units_are_converted_from_table_3_11() {
        let w = Contact::driving_wheel();
        // 10⁴ N/cm^1.1 = 10⁴ · 100^1.1 N/m^1.1; the force at 1 mm is unit-free.
        let force_at_1_mm = w.k * 1e-3f64.powf(w.e);
        assert_close(force_at_1_mm, 1e4 * 0.1f64.powf(1.1), 1e-9);
        assert_close(w.c_max, 1e4, 1e-9);
        assert_close(w.d, 1e-4, 1e-18);
        assert_eq!((w.mu_s, w.mu_d), (0.6, 0.1));
        assert_close(w.v_s, 0.01, 1e-15);
        assert_close(w.v_d, 0.1, 1e-15);
        let c = Contact::castor();
        assert_close(c.k / w.k, 0.09, 1e-12);
        assert_close(c.c_max, 1e3, 1e-9);
        assert_eq!((c.mu_s, c.mu_d), (0.2, 0.1));
        assert_eq!(Contact::default(), w);
    }
}
