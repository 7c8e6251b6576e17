//! Constant-magnitude loci on the Nichols plane (`arg L` in degrees against
//! `|L|` in dB): the curves `|T| = |L/(1 + L)| = M` and `|S| = |1/(1 + L)| =
//! M` that the loop's frequency response must stay outside of for `T_p`
//! and `S_p` (thesis ch. 7.3, fig. 7.4a, 7.5a).
//!
//! Each locus is traced by its parameter: `T = M e^{jθ}` gives `L = T/(1 −
//! T)`, `S = M e^{jθ}` gives `L = 1/S − 1`, `θ` once round. For `M > 1`
//! neither curve encircles `L = 0`, so the phase stays within one turn and
//! is reported in (−360°, 0°], the range of the Nichols chart. `M <= 1` gives
//! open curves reaching `|L| → 0` or `∞` and is refused.

// M is the thesis-style magnitude of the locus.
#![allow(non_snake_case)]

use std::f64::consts::PI;

use nalgebra::Complex;
use serde::{Deserialize, Serialize};

use super::frequency::dB;

/// Which closed-loop function a locus bounds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Locus {
    /// `|S| = |1/(1 + L)| = M`.
    Sensitivity,
    /// `|T| = |L/(1 + L)| = M`.
    Complementary,
}

/// One point of the Nichols plane.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[allow(non_snake_case)]
pub struct NicholsPoint {
    /// `arg L` \[deg\] in (−360°, 0°].
    pub phase_deg: f64,
    /// `|L|` \[dB\].
    pub magnitude_dB: f64,
}

/// The closed curve `|S| = M` or `|T| = M` (`M` \[1\] > 1) with `points` points
/// (the first repeated at the end).
pub fn locus(kind: Locus, M: f64, points: usize) -> Result<Vec<NicholsPoint>, String> {
    crate::require(M.is_finite() && M > 1.0, "M", M, "finite and > 1")?;
    crate::require(points >= 3, "points", points as f64, ">= 3")?;
    let curve = (0..=points).map(|i| {
        let closed = Complex::from_polar(M, 2.0 * PI * (i % points) as f64 / points as f64);
        let l = match kind {
            Locus::Sensitivity => 1.0 / closed - 1.0,
            Locus::Complementary => closed / (1.0 - closed),
        };
        let mut phase = l.arg().to_degrees();
        if phase > 0.0 {
            phase -= 360.0;
        }
        NicholsPoint { phase_deg: phase, magnitude_dB: dB(l.norm()) }
    });
    Ok(curve.collect())
}

#[cfg(test)]
#[allow(non_snake_case)]
mod tests {
    use super::*;
    use crate::testing::assert_rel;

    fn to_l(p: &NicholsPoint) -> Complex<f64> {
        Complex::from_polar(10f64.powf(p.magnitude_dB / 20.0), p.phase_deg.to_radians())
    }

    #[test]
    fn loci_have_the_constant_magnitude() {
        for M in [1.074, 1.2117, 3.0] {
            for p in locus(Locus::Complementary, M, 90).unwrap() {
                let l = to_l(&p);
                assert_rel((l / (1.0 + l)).norm(), M, 1e-12);
                assert!((-360.0..=0.0).contains(&p.phase_deg), "{p:?}");
            }
            for p in locus(Locus::Sensitivity, M, 90).unwrap() {
                assert_rel((1.0 / (1.0 + to_l(&p))).norm(), M, 1e-12);
            }
        }
    }

    #[test]
    fn loci_surround_the_critical_point() {
        // The T locus of the thesis's T_p = 1.074 is the circle of centre
        // −M²/(M² − 1) and radius M/(M² − 1): from −0.518 to −14.2 on the
        // real axis, i.e. −5.71 dB to 23.05 dB at −180°.
        let M: f64 = 1.074;
        let curve = locus(Locus::Complementary, M, 360).unwrap();
        let (c, r) = (-M * M / (M * M - 1.0), M / (M * M - 1.0));
        let on_axis: Vec<f64> = curve
            .iter()
            .filter(|p| (p.phase_deg + 180.0).abs() < 1e-9)
            .map(|p| p.magnitude_dB)
            .collect();
        assert_eq!(on_axis.len(), 3, "θ = 0 (twice, closed) and θ = π");
        let (lo, hi) = on_axis.iter().fold((f64::MAX, f64::MIN), |a, &m| (a.0.min(m), a.1.max(m)));
        assert_rel(lo, dB(-(c + r)), 1e-12);
        assert_rel(hi, dB(-(c - r)), 1e-12);
        assert_eq!(curve.first(), curve.last());
    }

    #[test]
    fn magnitude_one_is_refused() {
        let err = locus(Locus::Sensitivity, 1.0, 10).unwrap_err();
        assert!(err.starts_with("M ") && err.contains("> 1"), "{err}");
    }
}
