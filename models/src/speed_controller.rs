//! The speed controller as a transfer function and as the sampled difference
//! equation the `SpeedController` unit runs (thesis ch. 7.4, eq. 7.29-7.30).
//!
//! # The controller
//!
//! The velocity loop compares the motor-side reference speed with the
//! measured one and returns the armature voltage (ch. 7.2):
//!
//! ```text
//! e(s)   = omega_ref(s) − omega_meas(s)                       [rad/s]
//! C(s)   = V_a(s) / e(s) = K/s · Π_i (1 + s/z_i)/(1 + s/p_i)    [V/(rad/s)]
//! ```
//!
//! The integrator makes the loop type 1 (zero step error, ch. 7.3) and `K`
//! \[V/rad\] is the velocity constant `K_cw`: eq. 7.22 asks `K_cw >= R_0 K_w / ē
//! = 23.75` for a ramp error below 1 rad/s at 250 rad/s². Eq. 7.29 is the pure
//! integrator `23.75/s`; it crosses over at 181 rad/s with 51.7 % overshoot
//! (table 7.2). Eq. 7.30 adds two lag networks, `(z, p) = (0.004, 0.001)` and
//! `(0.0004, 0.0001)` rad/s. A lag with `p < z` keeps the gain at low
//! frequency and divides it by `z/p` above `z`: by 4 for each of these, 16 in
//! all, which moves the crossover to 15.6 rad/s (table 7.3) while the ramp
//! error of eq. 7.22 is still set by `K`.
//!
//! # Realisation
//!
//! [`Controller::state_space`] realises `C(s)` as its factors in cascade: the
//! lags first, each a first-order state `x_i` [rad/s] (a filtered error),
//! then the integrator, whose state is the controller output `u` \[V\]. The
//! state matrix is lower triangular with the poles `−p_i` and `0` on its
//! diagonal, so every discretisation maps each pole exactly, and the
//! integrator is the last state, fed by the lags and feeding nothing: the
//! state [`saturation`] resets for anti-windup.
//!
//! # Modules
//!
//! - [`sampling`]: Tustin, zero-order-hold, forward and backward Euler
//!   equivalents at the sample period `Ts`, as a discrete state-space model
//!   and as the difference equation in `z⁻¹`.
//! - [`saturation`]: the controller as the drive runs it, with the voltage
//!   limit `V_max`, anti-windup and the feedforward `u_ff`.
//! - [`clock`]: the controller on the drive's sample clock `t_0 + k Ts`,
//!   as the `SpeedController` unit steps it.
//! - [`parameters`]: the TOML form, in the `SpeedController` unit's
//!   parameter names.

// Thesis symbols (K, V_a, A, B, C, D) keep their capitals.
#![allow(non_snake_case)]

pub mod clock;
pub mod parameters;
pub mod sampling;
pub mod saturation;

pub use clock::{Sample, SampleClock};
pub use parameters::Implementation;
pub use sampling::{DifferenceEquation, DiscreteStateSpace, Discretisation};
pub use saturation::DiscreteController;

use nalgebra::{Complex, DMatrix, DVector, RowDVector};
use serde::{Deserialize, Serialize};

/// A lag (or lead) network `(1 + s/z)/(1 + s/p)`: unit gain at low
/// frequency, `p/z` at high frequency; a lag when `p < z`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Lag {
    /// Zero `z` [rad/s].
    pub z: f64,
    /// Pole `p` [rad/s].
    pub p: f64,
}

/// The speed controller `C(s) = K/s · Π (1 + s/z_i)/(1 + s/p_i)` from the
/// speed error [rad/s] to the armature voltage \[V\].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Controller {
    /// Velocity constant `K = K_cw` \[V/rad\] (eq. 7.22): `C(s) → K/s` as `s → 0`.
    pub K: f64,
    /// The lag networks, in the order they filter the error.
    pub lags: Vec<Lag>,
}

/// A continuous state-space model `x' = A x + B e`, `u = C x + D e`.
#[derive(Debug, Clone, PartialEq)]
pub struct StateSpace {
    pub A: DMatrix<f64>,
    pub B: DVector<f64>,
    pub C: RowDVector<f64>,
    pub D: f64,
}

impl Controller {
    /// Eq. 7.29: the integrator `23.75/s` that the steady-state requirements
    /// alone give (eq. 7.22).
    pub fn eq7_29() -> Self {
        Self { K: 23.75, lags: Vec::new() }
    }

    /// Eq. 7.30: `23.75/s · (1 + s/0.004)/(1 + s/0.001) · (1 + s/0.0004)/(1 + s/0.0001)`,
    /// the controller of table 7.3.
    pub fn eq7_30() -> Self {
        Self { K: 23.75, lags: vec![Lag { z: 0.004, p: 0.001 }, Lag { z: 0.0004, p: 0.0001 }] }
    }

    /// The controller with velocity constant `K` \[V/rad\] and the lag pairs
    /// `(z_i, p_i)` [rad/s], numbered from 1 as the `SpeedController`
    /// parameters are: a pair `(0, 0)` is absent (so a unit with room for two
    /// pairs can run one), any other pair must have both `> 0`. The error
    /// names the bad parameter (`K`, `z2`, …).
    pub fn from_pairs(K: f64, pairs: &[(f64, f64)]) -> Result<Self, String> {
        crate::positive("K", K)?;
        let mut lags = Vec::new();
        for (i, &(z, p)) in pairs.iter().enumerate() {
            if z == 0.0 && p == 0.0 {
                continue;
            }
            crate::positive(&format!("z{}", i + 1), z)?;
            crate::positive(&format!("p{}", i + 1), p)?;
            lags.push(Lag { z, p });
        }
        Ok(Self { K, lags })
    }

    /// Checks that `K` and every `z_i`, `p_i` are finite and `> 0`; the
    /// error names the first bad one as `K`, `z1`, `p1`, `z2`, … (1-based,
    /// as in the TOML form and the unit's parameters).
    pub fn validate(&self) -> Result<(), String> {
        crate::positive("K", self.K)?;
        for (i, lag) in self.lags.iter().enumerate() {
            crate::positive(&format!("z{}", i + 1), lag.z)?;
            crate::positive(&format!("p{}", i + 1), lag.p)?;
        }
        Ok(())
    }

    /// The frequency response `C(jω)` [V/(rad/s)] at `w = ω > 0` [rad/s].
    pub fn response(&self, w: f64) -> Complex<f64> {
        let s = Complex::new(0.0, w);
        self.lags.iter().fold(self.K / s, |c, lag| c * (1.0 + s / lag.z) / (1.0 + s / lag.p))
    }

    /// Numerator and denominator of `C(s)` as polynomials in `s`, highest
    /// power first: `K Π (s/z_i + 1)` and `s Π (s/p_i + 1)`.
    pub fn polynomials(&self) -> (Vec<f64>, Vec<f64>) {
        let mut num = vec![self.K];
        let mut den = vec![1.0, 0.0];
        for lag in &self.lags {
            num = multiply(&num, &[1.0 / lag.z, 1.0]);
            den = multiply(&den, &[1.0 / lag.p, 1.0]);
        }
        (num, den)
    }

    /// The cascade realisation (module doc): for lag `i` with input
    /// `v_{i−1}` (`v_0 = e`)
    ///
    /// ```text
    /// x_i' = p_i (v_{i−1} − x_i)          v_i = (p_i/z_i) v_{i−1} + (1 − p_i/z_i) x_i
    /// ```
    ///
    /// then the integrator `u' = K v_m`, the last state and the output.
    pub fn state_space(&self) -> StateSpace {
        let n = self.lags.len() + 1;
        let mut A = DMatrix::zeros(n, n);
        let mut B = DVector::zeros(n);
        // The signal entering the next factor, v = c x + d e.
        let mut c = RowDVector::<f64>::zeros(n);
        let mut d = 1.0;
        for (i, lag) in self.lags.iter().enumerate() {
            A.set_row(i, &(&c * lag.p));
            A[(i, i)] -= lag.p;
            B[i] = lag.p * d;
            let high = lag.p / lag.z;
            c *= high;
            c[i] += 1.0 - high;
            d *= high;
        }
        A.set_row(n - 1, &(&c * self.K));
        B[n - 1] = self.K * d;
        let mut C = RowDVector::zeros(n);
        C[n - 1] = 1.0;
        StateSpace { A, B, C, D: 0.0 }
    }
}

/// The product of two polynomials given by their coefficients (either
/// order, as long as both use the same).
pub(crate) fn multiply(x: &[f64], y: &[f64]) -> Vec<f64> {
    let mut out = vec![0.0; x.len() + y.len() - 1];
    for (i, xi) in x.iter().enumerate() {
        for (j, yj) in y.iter().enumerate() {
            out[i + j] += xi * yj;
        }
    }
    out
}

/// `Σ c_k x^(n−k)` for coefficients `c` highest power first (Horner).
pub(crate) fn evaluate(c: &[f64], x: Complex<f64>) -> Complex<f64> {
    c.iter().fold(Complex::new(0.0, 0.0), |acc, &ck| acc * x + ck)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::{assert_close, assert_rel};

    #[test]
    fn eq7_30_response_is_the_product_of_its_factors() {
        let c = Controller::eq7_30();
        // Far above the lags C(jω) → (K/jω)(p1 p2)/(z1 z2) = K/(16 jω).
        let w = 15.6;
        let r = c.response(w);
        assert_rel(r.norm(), 23.75 / 16.0 / w, 1e-6);
        assert_close(r.arg(), -std::f64::consts::FRAC_PI_2, 1e-3);
        // At the geometric mean of z1 and p1 the lag's phase is the
        // textbook −arcsin((z − p)/(z + p)) = −36.87°, plus lag 2's tail.
        let w = (0.004_f64 * 0.001).sqrt();
        let lag1 = -((0.004_f64 - 0.001) / (0.004 + 0.001)).asin();
        let lag2 = (w / 0.0004).atan() - (w / 0.0001).atan();
        assert_close(c.response(w).arg(), -std::f64::consts::FRAC_PI_2 + lag1 + lag2, 1e-12);
    }

    #[test]
    fn polynomials_evaluate_to_the_response() {
        let c = Controller::eq7_30();
        let (num, den) = c.polynomials();
        assert_eq!(den.len(), 4);
        assert_eq!(*den.last().unwrap(), 0.0, "one pole at the origin");
        // Leading coefficients: K/(z1 z2) and 1/(p1 p2).
        assert_rel(num[0], 23.75 / (0.004 * 0.0004), 1e-15);
        assert_rel(den[0], 1.0 / (0.001 * 0.0001), 1e-15);
        for w in [1e-4, 1e-2, 1.0, 15.6, 300.0] {
            let s = Complex::new(0.0, w);
            let ratio = evaluate(&num, s) / evaluate(&den, s) / c.response(w);
            assert_close((ratio - 1.0).norm(), 0.0, 1e-12);
        }
    }

    #[test]
    fn state_space_realises_the_transfer_function() {
        for c in [Controller::eq7_29(), Controller::eq7_30()] {
            let ss = c.state_space();
            for i in 0..ss.A.nrows() {
                for j in i + 1..ss.A.ncols() {
                    assert_eq!(ss.A[(i, j)], 0.0, "lower triangular");
                }
            }
            for w in [1e-4, 0.01, 1.0, 15.6, 300.0] {
                let jw = DMatrix::<Complex<f64>>::identity(ss.A.nrows(), ss.A.ncols())
                    * Complex::new(0.0, w)
                    - ss.A.map(Complex::from);
                let x = jw.lu().solve(&ss.B.map(Complex::from)).unwrap();
                let g = (ss.C.map(Complex::from) * x)[0] + ss.D;
                assert_close((g / c.response(w) - 1.0).norm(), 0.0, 1e-12);
            }
        }
    }

    #[test]
    fn from_pairs_skips_zero_pairs_and_names_bad_ones() {
        let c = Controller::from_pairs(23.75, &[(0.004, 0.001), (0.0, 0.0)]).unwrap();
        assert_eq!(c.lags, vec![Lag { z: 0.004, p: 0.001 }]);
        let c = Controller::from_pairs(23.75, &[(0.0, 0.0), (0.0004, 0.0001)]).unwrap();
        assert_eq!(c.lags, vec![Lag { z: 0.0004, p: 0.0001 }]);
        // The absent first pair does not renumber the second.
        let err = Controller::from_pairs(23.75, &[(0.0, 0.0), (0.0004, 0.0)]).unwrap_err();
        assert!(err.starts_with("p2 must be finite and > 0"), "{err}");
        let err = Controller::from_pairs(23.75, &[(-1.0, 0.001)]).unwrap_err();
        assert!(err.contains("z1") && err.contains("-1"), "{err}");
        let err = Controller::from_pairs(f64::NAN, &[]).unwrap_err();
        assert!(err.starts_with("K must be"), "{err}");
    }

    #[test]
    fn validate_names_the_bad_field() {
        assert_eq!(Controller::eq7_30().validate(), Ok(()));
        let mut c = Controller::eq7_30();
        c.lags[1].p = 0.0;
        let err = c.validate().unwrap_err();
        assert!(err.starts_with("p2 must be finite and > 0, got 0"), "{err}");
        c.K = -1.0;
        assert!(c.validate().unwrap_err().starts_with("K must be"));
    }
}
