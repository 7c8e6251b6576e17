//! Frequency-domain figures of a loop function `L` given as a map `ω ↦ L`
//! (continuous `L(jω)` or sampled `L(e^{jωTs})`): crossover, margins and the
//! resonance peaks of `S = 1/(1 + L)` and `T = L/(1 + L)` (thesis ch. 7.3–7.4).
//!
//! # Method
//!
//! `L` is evaluated on a dense logarithmic grid over the band (the Bode data,
//! phase unwrapped from the principal value at the band's low end). Every
//! sign change of `ln|L|` is a gain crossover and every passage of the phase
//! through an odd multiple of −180° a phase crossover; each is refined on its
//! grid interval by a root search in `ln ω`, and each grid maximum of `|S|`
//! or `|T|` by a golden-section search. So nothing depends on the grid but
//! the chance of missing a feature narrower than a grid step.
//!
//! # Conventions
//!
//! `PM = 180° + arg L(jω_c)` (in (−180°, 180°]) at the gain crossover with the
//! smallest margin; `GM = 1/|L(jω_pc)|` at the phase crossover whose margin is
//! smallest in dB (Matlab's `margin` picks the same); no crossover gives an
//! infinite margin.

// GM, PM, S_p, T_p are the thesis's symbols.
#![allow(non_snake_case)]

use std::f64::consts::PI;

use nalgebra::Complex;
use serde::{Deserialize, Serialize};

use super::bracket::{argmax, log_grid, root};

/// Grid density of the analysis [points per decade]: resolves a resonance
/// of damping 0.01.
pub const PER_DECADE: usize = 200;

/// `20 log10 x` \[dB\] of a magnitude `x` \[1\].
pub fn dB(x: f64) -> f64 {
    20.0 * x.log10()
}

/// One point of the Bode (or Nichols) diagram of `L`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct BodePoint {
    /// Frequency `ω` [rad/s].
    pub omega: f64,
    /// `|L|` \[dB\].
    pub magnitude_dB: f64,
    /// `arg L` \[deg\], unwrapped along the grid.
    pub phase_deg: f64,
}

/// Crossover, margins and peaks of a loop.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FrequencyFigures {
    /// Gain crossover `ω_c` [rad/s] (the one with the smallest phase margin).
    pub omega_c: Option<f64>,
    /// Phase margin `PM` \[deg\] at `ω_c` (`+∞` without a crossover).
    pub PM_deg: f64,
    /// Phase crossover `ω_pc` [rad/s] of the gain margin.
    pub omega_pc: Option<f64>,
    /// Gain margin `GM = 1/|L(ω_pc)|` \[1\] (`+∞` without a phase crossover).
    pub GM: f64,
    /// Peak of `|S|`, `S_p` \[1\], and where it is [rad/s].
    pub S_p: f64,
    pub omega_S: f64,
    /// Peak of `|T|`, `T_p` \[1\], and where it is [rad/s].
    pub T_p: f64,
    pub omega_T: f64,
}

/// The figures of `l` over the band `[lo, hi]` [rad/s] on a grid of
/// `per_decade` points per decade ([`PER_DECADE`] for the analysis), and
/// the Bode data of that grid.
pub fn analyse(
    l: impl Fn(f64) -> Complex<f64>,
    lo: f64,
    hi: f64,
    per_decade: usize,
) -> Result<(FrequencyFigures, Vec<BodePoint>), String> {
    crate::positive("lo", lo)?;
    crate::require(hi.is_finite() && hi > lo, "hi", hi, "finite and > lo")?;
    crate::require(per_decade >= 1, "per_decade", per_decade as f64, ">= 1")?;
    let grid = log_grid(lo, hi, per_decade);
    let values: Vec<Complex<f64>> = grid.iter().map(|&w| l(w)).collect();
    if let Some(i) = values.iter().position(|v| !(v.re.is_finite() && v.im.is_finite())) {
        return Err(format!("loop response is not finite at omega = {} rad/s", grid[i]));
    }
    let bode = bode(&grid, &values);
    // Searches in x = ln ω keep the relative resolution uniform.
    let at = |x: f64| l(x.exp());
    let tol = 1e-12;

    let mut omega_c = None;
    let mut PM_deg = f64::INFINITY;
    let mut omega_pc = None;
    let mut GM = f64::INFINITY;
    for (i, pair) in bode.windows(2).enumerate() {
        let (x0, x1) = (grid[i].ln(), grid[i + 1].ln());
        if (pair[0].magnitude_dB > 0.0) != (pair[1].magnitude_dB > 0.0) {
            let x = root(|x| at(x).norm().ln(), x0, x1, tol);
            let pm = wrap_deg(at(x).arg().to_degrees() + 180.0);
            if pm < PM_deg {
                (omega_c, PM_deg) = (Some(x.exp()), pm);
            }
        }
        let turns = |p: f64| ((p + 180.0) / 360.0).floor();
        if turns(pair[0].phase_deg) != turns(pair[1].phase_deg) {
            // Distance of the phase from −180° (mod 360°): small and continuous here.
            let x = root(|x| wrap_rad(at(x).arg() + PI), x0, x1, tol);
            let g = 1.0 / at(x).norm();
            if dB(g).abs() < dB(GM).abs() {
                (omega_pc, GM) = (Some(x.exp()), g);
            }
        }
    }
    let sensitivity = |v: Complex<f64>| 1.0 / (1.0 + v).norm();
    let complementary = |v: Complex<f64>| (v / (1.0 + v)).norm();
    let (omega_S, S_p) = peak(&grid, &values, |x| sensitivity(at(x)), sensitivity);
    let (omega_T, T_p) = peak(&grid, &values, |x| complementary(at(x)), complementary);
    let figures = FrequencyFigures { omega_c, PM_deg, omega_pc, GM, S_p, omega_S, T_p, omega_T };
    Ok((figures, bode))
}

/// Bode data of `values` on `grid`, the phase unwrapped.
fn bode(grid: &[f64], values: &[Complex<f64>]) -> Vec<BodePoint> {
    let mut previous: Option<f64> = None;
    grid.iter()
        .zip(values)
        .map(|(&omega, v)| {
            let mut phase = v.arg().to_degrees();
            if let Some(p) = previous {
                phase += 360.0 * ((p - phase) / 360.0).round();
            }
            previous = Some(phase);
            BodePoint { omega, magnitude_dB: dB(v.norm()), phase_deg: phase }
        })
        .collect()
}

/// The grid maximum of `of(L)` refined on its neighbours by `refine(ln ω)`.
fn peak(
    grid: &[f64],
    values: &[Complex<f64>],
    refine: impl FnMut(f64) -> f64,
    of: impl Fn(Complex<f64>) -> f64,
) -> (f64, f64) {
    let (i, _) = values
        .iter()
        .map(|&v| of(v))
        .enumerate()
        .fold((0, f64::NEG_INFINITY), |best, (i, m)| if m > best.1 { (i, m) } else { best });
    let a = grid[i.saturating_sub(1)].ln();
    let b = grid[(i + 1).min(grid.len() - 1)].ln();
    let (x, m) = argmax(refine, a, b, 1e-10);
    (x.exp(), m)
}

/// `deg` wrapped into (−180°, 180°].
fn wrap_deg(deg: f64) -> f64 {
    let w = deg - 360.0 * (deg / 360.0).round();
    if w <= -180.0 {
        w + 360.0
    } else {
        w
    }
}

/// `rad` wrapped into (−π, π].
fn wrap_rad(rad: f64) -> f64 {
    wrap_deg(rad.to_degrees()).to_radians()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::{assert_close, assert_rel};

    /// `L = k / (s (1 + s)²)`: type 1 with a triple phase lag.
    fn third_order(k: f64) -> impl Fn(f64) -> Complex<f64> {
        move |w| {
            let s = Complex::new(0.0, w);
            Complex::from(k) / (s * (1.0 + s) * (1.0 + s))
        }
    }

    #[test]
    fn margins_of_a_third_order_loop_are_analytic() {
        // Phase −90° − 2 atan ω = −180° at ω = 1, where |L| = k/2: GM = 2/k.
        let (f, _) = analyse(third_order(0.5), 1e-3, 1e3, PER_DECADE).unwrap();
        assert_rel(f.omega_pc.unwrap(), 1.0, 1e-10);
        assert_rel(f.GM, 4.0, 1e-10);
        // Crossover: k = ω (1 + ω²).
        let w = f.omega_c.unwrap();
        assert_rel(w * (1.0 + w * w), 0.5, 1e-10);
        assert_rel(f.PM_deg, 90.0 - 2.0 * w.atan().to_degrees(), 1e-10);
    }

    #[test]
    fn peaks_are_the_maxima_of_s_and_t() {
        let l = third_order(1.0);
        let (f, _) = analyse(&l, 1e-3, 1e3, PER_DECADE).unwrap();
        // Independent: a brute-force scan with a 1e-6 relative step near the peaks.
        let scan = |g: &dyn Fn(Complex<f64>) -> f64, w0: f64| {
            (0..200_000).map(|i| g(l(w0 * (0.9 + i as f64 * 1e-6)))).fold(0.0, f64::max)
        };
        let s = |v: Complex<f64>| 1.0 / (1.0 + v).norm();
        let t = |v: Complex<f64>| (v / (1.0 + v)).norm();
        assert_rel(f.S_p, scan(&s, f.omega_S), 1e-9);
        assert_rel(f.T_p, scan(&t, f.omega_T), 1e-9);
        assert_close(s(l(f.omega_S)), f.S_p, 1e-15);
    }

    #[test]
    fn bode_phase_is_unwrapped() {
        let (_, bode) = analyse(third_order(1.0), 1e-3, 1e3, PER_DECADE).unwrap();
        // From −90° down to −270°, with no 360° jump.
        assert_close(bode[0].phase_deg, -90.1, 0.05);
        assert_close(bode.last().unwrap().phase_deg, -269.9, 0.05);
        assert!(bode.windows(2).all(|p| (p[1].phase_deg - p[0].phase_deg).abs() < 5.0));
        assert_close(bode[0].magnitude_dB, 60.0, 1e-3);
    }

    #[test]
    fn no_crossover_gives_infinite_margins() {
        // L = 0.5/(1 + s): never reaches 0 dB or −180°.
        let l = |w: f64| Complex::from(0.5) / Complex::new(1.0, w);
        let (f, _) = analyse(l, 1e-2, 1e2, PER_DECADE).unwrap();
        assert_eq!((f.omega_c, f.omega_pc), (None, None));
        assert_eq!((f.PM_deg, f.GM), (f64::INFINITY, f64::INFINITY));
        // |S| = |1 + s|/|1.5 + s| peaks at 1 as ω → ∞.
        assert_close(f.S_p, (1.0 + 1e4f64).sqrt() / (2.25 + 1e4f64).sqrt(), 1e-12);
    }

    #[test]
    fn bad_band_and_response_are_errors() {
        assert!(analyse(third_order(1.0), 1.0, 0.5, PER_DECADE).unwrap_err().starts_with("hi "));
        let err = analyse(|_| Complex::from(f64::NAN), 1.0, 10.0, PER_DECADE).unwrap_err();
        assert!(err.contains("not finite"), "{err}");
    }
}
