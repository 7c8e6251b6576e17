//! Transmission line: ideal gearbox with the drive train's friction lumped at
//! its input (thesis ch. 4.3 eq. 4.15–4.18, ch. 6.1 eq. 6.4–6.6, 6.9).
//!
//! # Gearbox
//!
//! The ratio `n = φ_in/φ_out = T_out/T_in` (eq. 4.17) gives
//!
//! ```text
//! omega_m = n omega_w
//! tau_w   = n (tau_m − tau_f(omega_m))
//! ```
//!
//! where `tau_f` is the total friction of motor and gearbox (`τ_a^tot`),
//! measured at the motor side and therefore subtracted before the ratio.
//!
//! # Friction (eq. 6.6)
//!
//! Lifted-wheel tests gave straight lines `tau = f_visc φ_m' + f_coul` for
//! `|φ_m'| <= 166.4 rad/s` (eq. 6.4, 6.5, 6.9). Eq. 6.6 regularises them with a
//! steep linear zone through the origin, continuous at `±omega_t`:
//!
//! ```text
//! tau = m_stic φ'                       |φ'| <  omega_t,   m_stic = f_coul/omega_t
//! tau = f_visc (φ' − omega_t) + f_coul   φ'  >= omega_t
//! tau = f_visc (φ' + omega_t) − f_coul   φ'  <= −omega_t
//! ```
//!
//! The thesis uses `omega_t = 0.01 rad/s`, so `m_stic = 20.7 N·m·s/rad`.
//!
//! # Co-simulation stability
//!
//! At the wheel the zone's slope is `n² m_stic` (12 937 N·m·s/rad for the
//! thesis values). Explicit coupling holds the wheel speed over a
//! communication step `h`, so the friction acts as a forward-Euler damper on
//! the wheel-side inertia `J_eff`:
//!
//! ```text
//! omega_{k+1} = omega_k (1 − h n² m_stic / J_eff)
//! ```
//!
//! It is monotone (no chatter, no sign flip at standstill) only when
//! `h n² m_stic / J_eff <= 1`, i.e. `omega_t >= h n² f_coul / J_eff`
//! ([`GearboxParameters::min_stable_omega_t`]). With `J_eff = n² J_t =
//! 0.5048 kg·m²` (eq. 7.16) and `h = 1 ms` that is 0.256 rad/s, about 26 times
//! the thesis's 0.01 rad/s.
//!
//! Widening the zone changes the physics below `omega_t`: friction there is a
//! stiff viscous damper, not stiction. A robot held by a torque `tau` below
//! breakaway creeps at `tau / m_stic` (motor side), and the breakaway torque
//! `f_coul` is reached only at `omega_t`. Above `omega_t` the line is the same,
//! shifted by `omega_t`, so the friction at speed differs from the measured
//! line by `f_visc omega_t` (about 1 mN·m here).

// Thesis symbol J_eff keeps its capital.
#![allow(non_snake_case)]

use serde::{Deserialize, Serialize};

use crate::motor::J_T;

/// Total transmission friction `τ_a^tot` at the motor side (thesis eq. 6.6).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct TransmissionFriction {
    /// Viscous coefficient `f_visc` [N·m·s/rad].
    pub f_visc: f64,
    /// Coulomb (and breakaway) torque `f_coul` [N·m].
    pub f_coul: f64,
    /// Half-width of the linear stiction zone `omega_t` [rad/s].
    pub omega_t: f64,
}

impl Default for TransmissionFriction {
    /// Eq. 6.5, the average of both wheels.
    fn default() -> Self {
        Self::EQ6_5_AVERAGE
    }
}

impl TransmissionFriction {
    /// Eq. 6.5: average of both wheels.
    pub const EQ6_5_AVERAGE: Self = Self::thesis_line(0.0042, 0.207);
    /// Eq. 6.4: left wheel, lifted-wheel test.
    pub const EQ6_4_LEFT: Self = Self::thesis_line(0.0043, 0.2065);
    /// Eq. 6.4: right wheel, lifted-wheel test.
    pub const EQ6_4_RIGHT: Self = Self::thesis_line(0.0041, 0.2082);
    /// Eq. 6.9: left wheel, refined from the path tests.
    pub const EQ6_9_LEFT: Self = Self::thesis_line(0.0029, 0.207);
    /// Eq. 6.9: right wheel, refined from the path tests.
    pub const EQ6_9_RIGHT: Self = Self::thesis_line(0.0032, 0.207);

    /// A measured line with the thesis's zone half-width `omega_t = 0.01 rad/s`.
    const fn thesis_line(f_visc: f64, f_coul: f64) -> Self {
        Self { f_visc, f_coul, omega_t: 0.01 }
    }

    /// Checks that `f_visc`, `f_coul` are finite and `>= 0` and `omega_t` is
    /// finite and `> 0`; the error names the first bad parameter.
    pub fn validate(&self) -> Result<(), String> {
        crate::non_negative("f_visc", self.f_visc)?;
        crate::non_negative("f_coul", self.f_coul)?;
        crate::positive("omega_t", self.omega_t)
    }

    /// Slope of the stiction zone `m_stic = f_coul / omega_t` [N·m·s/rad].
    #[inline]
    pub fn m_stic(&self) -> f64 {
        self.f_coul / self.omega_t
    }

    /// Whether `|omega_m| < omega_t`, the linear zone of eq. 6.6.
    #[inline]
    pub fn in_stiction_zone(&self, omega_m: f64) -> bool {
        omega_m.abs() < self.omega_t
    }

    /// Friction torque [N·m] at motor speed `omega_m` [rad/s] (eq. 6.6).
    #[inline]
    pub fn torque(&self, omega_m: f64) -> f64 {
        if self.in_stiction_zone(omega_m) {
            self.m_stic() * omega_m
        } else {
            // Both outer branches of eq. 6.6 in one: s = ±1 picks the side.
            let s = omega_m.signum();
            self.f_visc * (omega_m - s * self.omega_t) + s * self.f_coul
        }
    }
}

/// Parameters of the transmission line.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct GearboxParameters {
    /// Gear ratio `n` \[1\] (eq. 4.17).
    pub n: f64,
    /// Friction at the motor side (eq. 6.6).
    pub friction: TransmissionFriction,
    /// Wheel-side inertia `J_eff` [kg·m²] the friction acts on; used only for
    /// the stability bound [`Self::min_stable_omega_t`].
    pub J_eff: f64,
}

impl Default for GearboxParameters {
    /// `n = 25`, eq. 6.5 friction, `J_eff = n² J_t` with `J_t` from eq. 7.16.
    fn default() -> Self {
        let n = 25.0;
        Self { n, friction: TransmissionFriction::default(), J_eff: n * n * J_T }
    }
}

impl GearboxParameters {
    /// Checks `n > 0`, `J_eff > 0` (both finite) and the friction; the error
    /// names the first bad parameter.
    pub fn validate(&self) -> Result<(), String> {
        crate::positive("n", self.n)?;
        crate::positive("J_eff", self.J_eff)?;
        self.friction.validate().map_err(|e| format!("friction.{e}"))
    }

    /// Smallest `omega_t` [rad/s] that keeps the stiction zone monotone under
    /// explicit coupling with communication step `h` \[s\]: `h n² f_coul / J_eff`
    /// (see the module doc).
    pub fn min_stable_omega_t(&self, h: f64) -> f64 {
        h * self.n * self.n * self.friction.f_coul / self.J_eff
    }
}

/// Ideal gearbox with lumped friction; stateless.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Gearbox {
    pub params: GearboxParameters,
}

impl Gearbox {
    pub fn new(params: GearboxParameters) -> Self {
        Self { params }
    }

    /// Motor speed `omega_m = n omega_w` [rad/s] from wheel speed `omega_w` [rad/s].
    #[inline]
    pub fn omega_m(&self, omega_w: f64) -> f64 {
        self.params.n * omega_w
    }

    /// Friction torque `tau_f` [N·m] at the motor side, at motor speed `omega_m`.
    #[inline]
    pub fn tau_f(&self, omega_m: f64) -> f64 {
        self.params.friction.torque(omega_m)
    }

    /// Wheel torque `tau_w = n (tau_m − tau_f(n omega_w))` [N·m] from motor
    /// torque `tau_m` [N·m] and wheel speed `omega_w` [rad/s].
    #[inline]
    pub fn tau_w(&self, tau_m: f64, omega_w: f64) -> f64 {
        self.params.n * (tau_m - self.tau_f(self.omega_m(omega_w)))
    }
}

/// Inertias of one transmission line (thesis ch. 4.3).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct TransmissionInertia {
    /// Wheel about its axle `J_w` [kg·m²].
    pub J_w: f64,
    /// Motor rotor `J_mot` [kg·m²], at the motor shaft.
    pub J_mot: f64,
    /// Gearbox `J_rid` [kg·m²], at its input shaft.
    pub J_rid: f64,
}

impl Default for TransmissionInertia {
    /// Ch. 4.3: `J_w = 40e-4`, `J_mot = 1.890e-4`, `J_rid = 1.387e-4` kg·m².
    fn default() -> Self {
        Self { J_w: 40e-4, J_mot: 1.890e-4, J_rid: 1.387e-4 }
    }
}

impl TransmissionInertia {
    /// Total inertia at the wheel `J_tot = J_w + n² J_mot + n² J_rid`
    /// [kg·m²] (eq. 4.18): what a lifted wheel spins up with.
    pub fn J_tot(&self, n: f64) -> f64 {
        self.J_w + n * n * (self.J_mot + self.J_rid)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::assert_close;

    #[test]
    fn eq_6_6_matches_thesis_numbers() {
        let f = TransmissionFriction::default();
        assert_close(f.m_stic(), 20.7, 1e-12);
        // Top of the measured range: 0.0042 (166.4 − 0.01) + 0.207.
        assert_close(f.torque(166.4), 0.905838, 1e-12);
        assert_close(f.torque(0.005), 0.1035, 1e-12);
        assert!(f.in_stiction_zone(0.0099) && !f.in_stiction_zone(0.01));
    }

    #[test]
    fn eq_6_6_is_continuous_and_odd() {
        let f = TransmissionFriction::default();
        let w_t = f.omega_t;
        let inside = w_t * (1.0 - 1e-12);
        assert_close(f.torque(inside), f.torque(w_t), 1e-10);
        assert_close(f.torque(-inside), f.torque(-w_t), 1e-10);
        for w in [0.0, 0.003, 0.01, 0.5, 10.0, 166.4] {
            assert_eq!(f.torque(-w), -f.torque(w), "at {w} rad/s");
        }
    }

    #[test]
    fn presets_have_thesis_coefficients() {
        let presets = [
            (TransmissionFriction::EQ6_5_AVERAGE, 0.0042, 0.207),
            (TransmissionFriction::EQ6_4_LEFT, 0.0043, 0.2065),
            (TransmissionFriction::EQ6_4_RIGHT, 0.0041, 0.2082),
            (TransmissionFriction::EQ6_9_LEFT, 0.0029, 0.207),
            (TransmissionFriction::EQ6_9_RIGHT, 0.0032, 0.207),
        ];
        for (f, f_visc, f_coul) in presets {
            assert_eq!((f.f_visc, f.f_coul, f.omega_t), (f_visc, f_coul, 0.01));
            assert_eq!(f.validate(), Ok(()));
        }
        // Eq. 6.5 is the average of eq. 6.4, rounded to the thesis's digits.
        let (l, r) = (TransmissionFriction::EQ6_4_LEFT, TransmissionFriction::EQ6_4_RIGHT);
        let avg = TransmissionFriction::EQ6_5_AVERAGE;
        assert_close((l.f_visc + r.f_visc) / 2.0, avg.f_visc, 1e-12);
        assert_close((l.f_coul + r.f_coul) / 2.0, avg.f_coul, 5e-4);
    }

    #[test]
    fn ideal_gearbox_ratio_and_power() {
        let frictionless = Gearbox::new(GearboxParameters {
            friction: TransmissionFriction { f_visc: 0.0, f_coul: 0.0, omega_t: 0.01 },
            ..Default::default()
        });
        // Eq. 4.17: n = φ_in/φ_out = T_out/T_in.
        assert_eq!(frictionless.omega_m(2.0), 50.0);
        assert_eq!(frictionless.tau_w(0.4, 2.0), 10.0);

        // With friction, the wheel gets the motor power minus the friction loss.
        let gearbox = Gearbox::default();
        let (tau_m, omega_w) = (0.8, 3.0);
        let omega_m = gearbox.omega_m(omega_w);
        let wheel_power = gearbox.tau_w(tau_m, omega_w) * omega_w;
        let input_power = (tau_m - gearbox.tau_f(omega_m)) * omega_m;
        assert_close(wheel_power, input_power, 1e-12);
    }

    #[test]
    fn min_stable_omega_t_at_one_millisecond() {
        let p = GearboxParameters::default();
        assert_close(p.J_eff, 0.5048, 1e-4);
        assert_close(p.min_stable_omega_t(1e-3), 1e-3 * 625.0 * 0.207 / 0.5048, 1e-4);
        assert_close(p.min_stable_omega_t(1e-3), 0.256, 1e-3);
    }

    /// Explicit coupling, no motor torque: the wheel speed is held over `h`
    /// while the friction acts, i.e. forward Euler on `J_eff omega_w' = tau_w`.
    /// Starts inside the stiction zone; `factor` scales `omega_t` to the bound.
    fn coupled_wheel_speeds(factor: f64) -> Vec<f64> {
        let h = 1e-3;
        let mut p = GearboxParameters::default();
        p.friction.omega_t = factor * p.min_stable_omega_t(h);
        let gearbox = Gearbox::new(p);
        let mut omega_w = 0.5 * p.friction.omega_t / p.n;
        (0..20)
            .map(|_| {
                omega_w += h * gearbox.tau_w(0.0, omega_w) / p.J_eff;
                omega_w
            })
            .collect()
    }

    #[test]
    fn stiction_zone_is_monotone_only_above_the_bound() {
        let above = coupled_wheel_speeds(1.1);
        assert!(above.iter().all(|&w| w > 0.0), "{above:?}");
        assert!(above.windows(2).all(|w| w[1] < w[0]), "{above:?}");

        // Just below the bound and well below it: the sign flips every step.
        for factor in [0.9, 0.3] {
            let below = coupled_wheel_speeds(factor);
            assert!(below.windows(2).all(|w| w[0] * w[1] < 0.0), "{below:?}");
        }
    }

    #[test]
    fn validate_names_the_bad_parameter() {
        assert_eq!(GearboxParameters::default().validate(), Ok(()));

        let zero_n = GearboxParameters { n: 0.0, ..Default::default() };
        assert!(zero_n.validate().unwrap_err().starts_with("n "));

        let mut bad_zone = GearboxParameters::default();
        bad_zone.friction.omega_t = 0.0;
        let err = bad_zone.validate().unwrap_err();
        assert!(err.starts_with("friction.omega_t"), "{err}");
    }

    #[test]
    fn lifted_wheel_inertia_is_eq_4_18() {
        // 0.004 + 625 (1.890e-4 + 1.387e-4) kg·m²
        assert_close(TransmissionInertia::default().J_tot(25.0), 0.2088125, 1e-12);
    }
}
