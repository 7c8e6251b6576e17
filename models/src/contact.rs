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
//! # Normal force (eq. 3.1–3.3)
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
//! ## At rest (test 1)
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
//! # Friction (ch. 3.1.2)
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
//! # Vertical friction torque (test 5b, DESIGN §8)
//!
//! At a driving wheel's patch the thesis's models use `μ_v = c ω` and the
//! torque `T_z = −μ_v f_cz = −c ω f_cz` about `n`, opposing the wheel's yaw
//! rate `ω` relative to the ground ([`VerticalFriction::torque`]).
//!
//! # Revolute-joint friction (eq. 3.4)
//!
//! Not here. Eq. 3.4 with only the joint reactions (which the thesis uses,
//! ch. 3.2) and the `μ` of eq. 4.5 is `BearingFriction::torque`. Table 3.1
//! names the Adams joint-friction parameters (`μ_s`, `μ_d`, `v_s`, the
//! transition velocity coefficient `m`, the maximum stiction deformation
//! `Δ_max`) but gives no values, and the seed does not give the law they
//! enter; there is nothing to take a `Default` from.
//!
//! # Ch. 3.3 reproduced
//!
//! From these laws alone, in closed form (the tests hold the numbers):
//!
//! - Tables 3.3 and 3.4, `DD`: a 10 kg wheel (table 3.2) at rest sinks
//!   `(98.1 N/k)^(1/e)`, so its centre is at 9.88, 9.77, 9.02 cm for `k =
//!   10^3, 500, 100 N/cm^1.1`, whatever the cylinder length: all five printed
//!   values.
//! - The longitudinal test: `μ_s F_n = 29.43 N` at `v_s` and `μ_d F_n = 9.81
//!   N` beyond `v_d`, with either contact parameter set.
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
//! - Sign of the damper: eq. 3.1's `−c_max q'` is in the distance `q`;
//!   in the penetration it is `+c(δ) δ'` (see above).
//! - The clamp at zero: Adams's IMPACT has it, eq. 3.1 does not; kept.
//! - Ch. 3.1.2's text sets `μ_d = 0.01`; table 3.11 has 0.1, which `Contact`
//!   holds (the tests of ch. 3.3 and 5 use 0.1 or more).
//! - The spinning-wheel test of ch. 3.3 prints `v_s = 0.1 m/s` and `v_d =
//!   0.01 m/s`, the reverse of the definitions and of table 3.11; taken as
//!   swapped (the peak speeds `w_v2` fit `v_s = 0.01 m/s`), and
//!   `Contact::validate` requires `v_d > v_s`.
//! - Table 3.4 prints `w_v2 = −98.8 deg/s` for the run table 3.3 prints as
//!   `+98.8`; a sign slip, the wheel does not reverse.

// Thesis symbols (F_n, T_d, R, L, …) keep their capitals.
#![allow(non_snake_case)]

use serde::{Deserialize, Serialize};

/// Vertical friction torque at a driving wheel's contact (thesis ch. 5, test
/// 5b; DESIGN §8): `μ_v = c ω`, torque `μ_v f_cz`, opposing the yaw rate `ω`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct VerticalFriction {
    /// Slope `c` [m·s/rad], tuned against Adams. The thesis reads it as `c =
    /// μ R_contact` with a circular footprint `R_contact = 0.02 m` and `μ =
    /// 0.45`.
    pub c: f64,
}

impl Default for VerticalFriction {
    /// Test 5b: `c = 0.009 m·s/rad`.
    fn default() -> Self {
        Self { c: 0.009 }
    }
}

impl VerticalFriction {
    /// Checks `c` finite and `>= 0`.
    pub fn validate(&self) -> Result<(), String> {
        crate::non_negative("c", self.c)
    }

    /// Friction arm `μ_v = c ω` \[m\] at yaw rate `omega` [rad/s].
    pub fn mu_v(&self, omega: f64) -> f64 {
        self.c * omega
    }
}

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
        let F = self.k * delta.powf(self.e) + self.damping(delta) * delta_dot;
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

    /// Friction coefficient `μ(v)` \[1\] at the signed slip speed `v` [m/s]
    /// (ch. 3.1.2, Adams's curve, see the module doc): odd, 0 at 0, `μ_s` at
    /// `v_s`, `μ_d` from `v_d` on. The friction force is `−μ(v) F_n`.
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
        let g = -self.mu_over_speed(slip[0].hypot(slip[1])) * F_n;
        [g * slip[0], g * slip[1]]
    }
}

impl VerticalFriction {
    /// Vertical friction torque `T_z = −c ω f_cz` [N·m] on a driving wheel
    /// about the ground normal (test 5b, DESIGN §8), for its yaw rate
    /// `omega` [rad/s] relative to the ground and its normal force `f_cz`
    /// \[N\]: it opposes the rotation.
    #[inline]
    pub fn torque(&self, omega: f64, f_cz: f64) -> f64 {
        -self.mu_v(omega) * f_cz
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::{Robot, G};
    use crate::testing::{assert_close, assert_rel};

    const DEG: f64 = std::f64::consts::PI / 180.0;

    /// A contact from the units of ch. 3.3 and table 3.11: `k` [N/cm^e],
    /// `c_max` [N/(cm/s)], `d` [cm], `v_s`, `v_d` [m/s].
    fn cm_contact(k: f64, c_max: f64, mu_s: f64, mu_d: f64, v_s: f64, v_d: f64) -> Contact {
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

    /// Central difference of `f` at `x` with step `h`.
    fn slope(f: impl Fn(f64) -> f64, x: f64, h: f64) -> f64 {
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
            assert_rel(c.normal_force(delta, 0.0), c.k * delta.powf(c.e), 1e-15);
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

    // --- Ch. 3.3 ---------------------------------------------------------

    /// Table 3.2's wheel: 10 kg on radius 0.1 m; its weight 98.1 N.
    const M_3_2: f64 = 10.0;
    const R_3_2: f64 = 0.1;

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
