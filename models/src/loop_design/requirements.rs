//! The speed loop's specification and the requirement figures that follow
//! from it (thesis ch. 7.3, eq. 7.20–7.28).
//!
//! # Steady state (eq. 7.20–7.22)
//!
//! A step must leave no error, so the loop is of type 1: the controller
//! carries the integrator (the plant has none). A ramp `r = R0 t` then leaves
//! `e_ss = R0 / (K_pw K_cw)`, and `e_ss <= ē` needs
//!
//! ```text
//! K_cw >= R0 K_w / ē = 250 · 0.095 / 1 = 23.75            (eq. 7.22)
//! R0 = v' n / R = 1 m/s² · 25 / 0.1 m = 250 rad/s²          (eq. 7.21, braking at 1 m/s²)
//! ```
//!
//! (The thesis's braking ramp is −250 rad/s²; the loop is linear, so the
//! sign changes only the sign of the error.)
//!
//! # Transients (eq. 7.23–7.25)
//!
//! `ŝ <= 1 %`, `t_r <= 0.2 s`, `t_s2% <= T_s N = 0.05 s · 10 = 0.5 s`, read on
//! the second-order prototype `T(s) = 1/(1 + 2ζ s/ω_n + s²/ω_n²)`:
//!
//! ```text
//! ζ    >= |ln ŝ| / sqrt(π² + ln² ŝ)               = 0.826
//! ω_nr >= (π − arccos ζ) / (t_r sqrt(1 − ζ²))     = 22.56 rad/s   (0–100 % rise time)
//! ω_ns >= −ln α / (t_s ζ)                         =  9.47 rad/s   (α = 0.02)
//! ω_n  >= max(ω_nr, ω_ns)                         = 22.56 rad/s
//! ```
//!
//! The rise-time formula is the prototype's time to first reach the final
//! value, so `t_r` is a 0–100 % rise time ([`RiseTime::ZeroToHundred`], the
//! default); a 10–90 % reading can be chosen instead.
//!
//! # Frequency domain (eq. 7.26–7.28)
//!
//! ```text
//! T_p <= 1 / (2ζ sqrt(1 − ζ²))                                        = 1.074  = 0.62 dB
//! S_p <= 2ζ sqrt(2 + 4ζ² + 2 sqrt(1 + 8ζ²)) / (sqrt(1 + 8ζ²) + 4ζ² − 1) = 1.2117 = 1.668 dB
//! ω_c >= ω_n sqrt(sqrt(1 + 4ζ⁴) − 2ζ²)                               = 12.9 rad/s
//! GM_S = S_p/(S_p − 1) = 15.15 dB    PM_S = 2 arcsin(1/(2 S_p)) = 48.74°
//! GM_T = 1 + 1/T_p     =  5.72 dB    PM_T = 2 arcsin(1/(2 T_p)) = 55.49°
//! GM >= max(GM_S, GM_T) = 15.15 dB   PM >= max(PM_S, PM_T) = 55.49°
//! ```
//!
//! The OCR prints the `S_p` denominator as `sqrt(1 + 8ζ² − 1)` (which would
//! give 2.215) and `sqrt(1 + 8ζ²) − 1` is another reading (3.357); only
//! `sqrt(1 + 8ζ²) + 4ζ² − 1` gives the printed 1.2117, and it is the peak of
//! `|S|` of the prototype loop `ω_n²/(s(s + 2ζω_n))` (DESIGN §8; tested).
//! `T_p`'s formula is the prototype's resonance peak only for `ζ < 1/√2`; at
//! `ζ = 0.826` the prototype has no resonance (`|T| <= 1`), and the thesis
//! keeps the formula's 1.074 as the bound, as does this module.
//! The margins follow because `|S| <= S_p` keeps `L` out of a circle about
//! `−1`, and `|T| <= T_p` out of another (tested on the boundary points).

// Thesis symbols (K_cw, R0, T_p, S_p, GM, PM) keep their capitals.
#![allow(non_snake_case)]

use std::f64::consts::PI;

use serde::{Deserialize, Serialize};

use super::plant_model::PlantModel;
use crate::robot::Robot;

/// Which rise time the requirement `t_r` bounds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum RiseTime {
    /// From 0 to the first time the output reaches the final value (eq.
    /// 7.25's prototype formula; table 7.3's 0.511 s).
    #[default]
    ZeroToHundred,
    /// From 10 % to 90 % of the final value.
    TenToNinety,
}

/// The specification of the speed loop (thesis ch. 7.3).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Specification {
    /// Ramp slope `R0` [rad/s²] of the steady-state requirement (eq. 7.21).
    pub R0: f64,
    /// Largest steady-state ramp error `ē` [rad/s] (eq. 7.22).
    pub e_bar: f64,
    /// Largest step overshoot `ŝ` \[%\] (eq. 7.23).
    pub overshoot_pct: f64,
    /// Largest rise time `t_r` \[s\] (eq. 7.23), read as [`Self::rise`] says.
    pub t_r: f64,
    /// Largest settling time `t_s` \[s\] into the band `±alpha` (eq. 7.23).
    pub t_s: f64,
    /// Settling band `α` \[1\] of the final value (eq. 7.25).
    pub alpha: f64,
    /// Sampling period of the controller `T_s` \[s\] (ch. 7.3).
    pub Ts: f64,
    /// Definition of the rise time.
    pub rise: RiseTime,
}

/// The sampling period of the thesis's hardware `T_s` \[s\] (ch. 7.3).
const TS_THESIS: f64 = 0.05;
/// Samples `N` that describe the transient (ch. 7.3): `t_s = T_s N`.
const N_SAMPLES: f64 = 10.0;

impl Default for Specification {
    /// The thesis's specification for the design robot (eq. 7.21–7.23).
    fn default() -> Self {
        let robot = Robot::design();
        Self {
            R0: braking_ramp(1.0, robot.n(), robot.driving_wheel.R),
            e_bar: 1.0,
            overshoot_pct: 1.0,
            t_r: 0.2,
            t_s: TS_THESIS * N_SAMPLES,
            alpha: 0.02,
            Ts: TS_THESIS,
            rise: RiseTime::ZeroToHundred,
        }
    }
}

/// Motor-shaft acceleration `φ_m'' = v' n / R` [rad/s²] of a straight braking
/// (or acceleration) at `v_dot` [m/s²] through gear ratio `n` \[1\] and wheel
/// radius `R` \[m\] (eq. 7.20–7.21).
pub fn braking_ramp(v_dot: f64, n: f64, R: f64) -> f64 {
    v_dot * n / R
}

impl Specification {
    /// Checks every field; the error names the first bad one.
    pub fn validate(&self) -> Result<(), String> {
        crate::positive("R0", self.R0)?;
        crate::positive("e_bar", self.e_bar)?;
        let s = self.overshoot_pct;
        crate::require(s.is_finite() && s > 0.0 && s < 100.0, "overshoot_pct", s, "in (0, 100)")?;
        crate::positive("t_r", self.t_r)?;
        crate::positive("t_s", self.t_s)?;
        let a = self.alpha;
        crate::require(a.is_finite() && a > 0.0 && a < 1.0, "alpha", a, "in (0, 1)")?;
        crate::positive("Ts", self.Ts)
    }
}

/// The requirement figures of eq. 7.22–7.28 (lower or upper bounds, as each
/// field says).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Requirements {
    /// Least controller gain `K_cw` [V/rad] (eq. 7.22).
    pub K_cw: f64,
    /// Least damping `ζ` \[1\] (eq. 7.25).
    pub zeta: f64,
    /// Least natural frequency for the rise time `ω_nr` [rad/s] (eq. 7.25).
    pub omega_nr: f64,
    /// Least natural frequency for the settling time `ω_ns` [rad/s] (eq. 7.25).
    pub omega_ns: f64,
    /// Least natural frequency `ω_n` [rad/s] (eq. 7.25).
    pub omega_n: f64,
    /// Largest peak of `|T|`, `T_p` \[1\] (eq. 7.26).
    pub T_p: f64,
    /// Largest peak of `|S|`, `S_p` \[1\] (eq. 7.26).
    pub S_p: f64,
    /// Least crossover frequency `ω_c` [rad/s] (eq. 7.26).
    pub omega_c: f64,
    /// Gain margin implied by `S_p`, `GM_S` \[1\] (eq. 7.27).
    pub GM_S: f64,
    /// Phase margin implied by `S_p`, `PM_S` \[deg\] (eq. 7.27).
    pub PM_S_deg: f64,
    /// Gain margin implied by `T_p`, `GM_T` \[1\] (eq. 7.27).
    pub GM_T: f64,
    /// Phase margin implied by `T_p`, `PM_T` \[deg\] (eq. 7.27).
    pub PM_T_deg: f64,
    /// Least gain margin `GM` \[1\] (eq. 7.28).
    pub GM: f64,
    /// Least phase margin `PM` \[deg\] (eq. 7.28).
    pub PM_deg: f64,
}

impl Requirements {
    /// The figures of `spec` for `plant` (which gives `K_pw`, `1/K_w` for eq.
    /// 7.18).
    pub fn new(spec: &Specification, plant: &impl PlantModel) -> Result<Self, String> {
        spec.validate()?;
        plant.validate()?;
        let K_cw = spec.R0 / (spec.e_bar * plant.K_pw());
        let ln_s = (spec.overshoot_pct / 100.0).ln();
        let zeta = ln_s.abs() / (PI * PI + ln_s * ln_s).sqrt();
        let z2 = zeta * zeta;
        let omega_nr = (PI - zeta.acos()) / (spec.t_r * (1.0 - z2).sqrt());
        let omega_ns = -spec.alpha.ln() / (spec.t_s * zeta);
        let omega_n = omega_nr.max(omega_ns);
        let T_p = 1.0 / (2.0 * zeta * (1.0 - z2).sqrt());
        let r = (1.0 + 8.0 * z2).sqrt();
        let S_p = 2.0 * zeta * (2.0 + 4.0 * z2 + 2.0 * r).sqrt() / (r + 4.0 * z2 - 1.0);
        let omega_c = omega_n * ((1.0 + 4.0 * z2 * z2).sqrt() - 2.0 * z2).sqrt();
        let GM_S = S_p / (S_p - 1.0);
        let PM_S_deg = (2.0 * (1.0 / (2.0 * S_p)).asin()).to_degrees();
        let GM_T = 1.0 + 1.0 / T_p;
        let PM_T_deg = (2.0 * (1.0 / (2.0 * T_p)).asin()).to_degrees();
        Ok(Self {
            K_cw,
            zeta,
            omega_nr,
            omega_ns,
            omega_n,
            T_p,
            S_p,
            omega_c,
            GM_S,
            PM_S_deg,
            GM_T,
            PM_T_deg,
            GM: GM_S.max(GM_T),
            PM_deg: PM_S_deg.max(PM_T_deg),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::loop_design::frequency::dB;
    use crate::loop_design::plant::Plant;
    use crate::testing::assert_rel;
    use nalgebra::Complex;

    fn thesis() -> Requirements {
        Requirements::new(&Specification::default(), &Plant::default()).unwrap()
    }

    #[test]
    fn specification_of_ch_7_3() {
        let s = Specification::default();
        assert_rel(s.R0, 250.0, 1e-12);
        assert_rel(s.t_s, 0.5, 1e-12);
        assert_eq!(s.validate(), Ok(()));
    }

    #[test]
    fn specification_reads_from_toml() {
        let s: Specification = toml::from_str("Ts = 0.02\nrise = \"ten-to-ninety\"").unwrap();
        assert_eq!(
            s,
            Specification { Ts: 0.02, rise: RiseTime::TenToNinety, ..Default::default() }
        );
        let err = toml::from_str::<Specification>("t_settle = 1.0").unwrap_err().to_string();
        assert!(err.contains("t_settle"), "{err}");
    }

    #[test]
    fn requirement_figures_of_eq_7_22_to_7_28_to_the_printed_digits() {
        let r = thesis();
        assert_eq!(format!("{:.2}", r.K_cw), "23.75");
        assert_eq!(format!("{:.3}", r.zeta), "0.826");
        assert_eq!(format!("{:.2}", r.omega_nr), "22.56");
        assert_eq!(format!("{:.2}", r.omega_ns), "9.47");
        assert_eq!(r.omega_n, r.omega_nr);
        assert_eq!(format!("{:.3}", r.T_p), "1.074");
        assert_eq!(format!("{:.2}", dB(r.T_p)), "0.62");
        assert_eq!(format!("{:.4}", r.S_p), "1.2117");
        assert_eq!(format!("{:.3}", dB(r.S_p)), "1.668");
        assert_eq!(format!("{:.1}", r.omega_c), "12.9");
        assert_eq!(format!("{:.2}", r.GM_S), "5.72");
        assert_eq!(format!("{:.2}", dB(r.GM_S)), "15.15");
        assert_eq!(format!("{:.2}", r.PM_S_deg), "48.74");
        assert_eq!(format!("{:.2}", r.GM_T), "1.93");
        assert_eq!(format!("{:.2}", dB(r.GM_T)), "5.72");
        assert_eq!(format!("{:.2}", r.PM_T_deg), "55.49");
        assert_eq!((r.GM, r.PM_deg), (r.GM_S, r.PM_T_deg));
    }

    /// Peak of `f` on a fine log grid over `[1e-3, 1e3] ω_n`.
    fn grid_peak(f: impl Fn(f64) -> f64, omega_n: f64) -> f64 {
        (0..=120_000).map(|i| f(omega_n * 10f64.powf(-3.0 + i as f64 * 5e-5))).fold(0.0, f64::max)
    }

    #[test]
    fn peaks_and_crossover_are_those_of_the_prototype_loop() {
        // L = ω_n²/(s(s + 2ζω_n)) gives T of eq. 7.24. ζ = 0.5 (ŝ = 16.3 %)
        // has a resonance, so T_p's formula applies too.
        for overshoot_pct in [1.0, 16.3] {
            let spec = Specification { overshoot_pct, ..Default::default() };
            let r = Requirements::new(&spec, &Plant::default()).unwrap();
            let (z, wn) = (r.zeta, r.omega_n);
            let l = |w: f64| {
                let s = Complex::new(0.0, w);
                Complex::from(wn * wn) / (s * (s + 2.0 * z * wn))
            };
            let s_peak = grid_peak(|w| (1.0 / (1.0 + l(w))).norm(), wn);
            assert_rel(s_peak, r.S_p, 1e-7);
            assert_rel(l(r.omega_c).norm(), 1.0, 1e-12);
            let t_peak = grid_peak(|w| (l(w) / (1.0 + l(w))).norm(), wn);
            if z < 0.5f64.sqrt() {
                assert_rel(t_peak, r.T_p, 1e-7);
            } else {
                // No resonance: the prototype's |T| peaks at 1 (ω → 0; the
                // grid starts at 1e-3 ω_n).
                assert_rel(t_peak, 1.0, 1e-6);
            }
        }
    }

    #[test]
    fn margins_put_the_loop_on_the_peak_circles() {
        // L = −1/GM on the negative real axis and L = e^{−j(π − PM)} on the
        // unit circle lie exactly on |S| = S_p or |T| = T_p.
        let r = thesis();
        let S = |l: Complex<f64>| 1.0 / (1.0 + l).norm();
        let T = |l: Complex<f64>| (l / (1.0 + l)).norm();
        let on_circle = |pm_deg: f64| Complex::from_polar(1.0, -PI + pm_deg.to_radians());
        assert_rel(S(Complex::from(-1.0 / r.GM_S)), r.S_p, 1e-12);
        assert_rel(S(on_circle(r.PM_S_deg)), r.S_p, 1e-12);
        assert_rel(T(Complex::from(-1.0 / r.GM_T)), r.T_p, 1e-12);
        assert_rel(T(on_circle(r.PM_T_deg)), r.T_p, 1e-12);
    }

    #[test]
    fn gain_scales_with_the_ramp_and_the_error() {
        let spec = Specification { R0: 500.0, e_bar: 0.5, ..Default::default() };
        let r = Requirements::new(&spec, &Plant::default()).unwrap();
        assert_rel(r.K_cw, 4.0 * 23.75, 1e-12);
        assert_rel(braking_ramp(-1.0, 25.0, 0.1), -250.0, 1e-12);
    }

    #[test]
    fn bad_specification_names_the_field() {
        let spec = Specification { alpha: 1.5, ..Default::default() };
        let err = Requirements::new(&spec, &Plant::default()).unwrap_err();
        assert!(err.starts_with("alpha ") && err.contains("1.5"), "{err}");
        let spec = Specification { overshoot_pct: 0.0, ..Default::default() };
        let err = spec.validate().unwrap_err();
        assert!(err.starts_with("overshoot_pct "), "{err}");
        let plant = Plant { K_w: f64::NAN, ..Plant::default() };
        let err = Requirements::new(&Specification::default(), &plant).unwrap_err();
        assert!(err.starts_with("K_w "), "{err}");
    }
}
