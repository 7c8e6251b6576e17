//! The controller sampled at `Ts` (thesis ch. 7.3: `Ts = 50 ms`, `ω_s =
//! 125.7 rad/s`): its discrete equivalent by Tustin, zero-order hold,
//! forward or backward Euler.
//!
//! # Methods
//!
//! Each method maps the continuous state-space model `(A, B, C, D)` of
//! [`Controller::state_space`] to the sampled model `x[k+1] = Φ x[k] + Γ
//! e[k]`, `u[k] = C_d x[k] + D_d e[k]` by the textbook formulas (Franklin,
//! Powell & Workman, *Digital Control of Dynamic Systems*, ch. 6):
//!
//! ```text
//! method           substitution            Φ                Γ          C_d      D_d
//! forward Euler    s = (z − 1)/Ts          I + A Ts         B Ts       C        D
//! backward Euler   s = (z − 1)/(z Ts)      N                N B Ts     C N      D + C N B Ts
//! Tustin           s = (2/Ts)(z − 1)/(z + 1)  M (I + A Ts/2)  M B Ts     C M      D + C M B Ts/2
//! zero-order hold  step invariant          e^(A Ts)         Θ B        C        D
//! N = (I − A Ts)⁻¹,  M = (I − A Ts/2)⁻¹,  Θ = ∫₀^Ts e^(A τ) dτ
//! ```
//!
//! Tustin is used without prewarping: its frequency axis is warped as `ω →
//! (2/Ts) tan(ω Ts/2)`, 5 % at the 15.6 rad/s crossover (16.4 rad/s), which
//! the loop analysis at `Ts` sees and the thesis's continuous design does not.
//!
//! # Numerics
//!
//! The lags of eq. 7.30 sit at 1e-4 to 4e-3 rad/s: at `Ts = 0.05 s` their
//! poles are `z = 1 − 5e-6 … 1 − 2e-4`, next to the integrator's `z = 1`. Two
//! choices keep that accurate:
//!
//! - The model is kept as `Ψ = Φ − I`, computed without the cancellation
//!   `Φ − I` would suffer (`Ψ = A Ts`, `N A Ts`, `M A Ts`, `A Θ`), and is run in
//!   incremental form `x[k+1] = x[k] + Ψ x[k] + Γ e[k]`.
//! - The difference equation's denominator is the product of the exact
//!   first-order factors `1 − r_i z⁻¹`, each pole `r_i` mapped from the
//!   continuous pole by the method's formula ([`Discretisation::pole`]); the
//!   numerator follows from the Markov parameters `h_0 = D_d`, `h_k = C_d Φ^(k−1)
//!   Γ` as `b = a * h` truncated to the order (`B(z⁻¹) = A(z⁻¹) G(z⁻¹)`). No
//!   polynomial in `s` is expanded and substituted.
//!
//! Even so, the expanded [`DifferenceEquation`] of clustered poles is ill
//! conditioned: a recursion on its coefficients drifts from the exact response
//! by ~5e-11 relative after 200 samples and ~3e-7 after 4000. It is for
//! analysis; [`super::DiscreteController`] runs the state-space model.
//!
//! [`Controller::state_space`]: super::Controller::state_space
#![allow(non_snake_case)]

use super::{evaluate, multiply, Controller};
use nalgebra::{Complex, DMatrix, DVector, RowDVector};
use serde::{Deserialize, Serialize};

/// How the continuous controller becomes a sampled one.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Discretisation {
    /// Bilinear `s = (2/Ts)(z − 1)/(z + 1)`, no prewarping.
    #[default]
    Tustin,
    /// Step invariant: the sampled step response equals the continuous one.
    Zoh,
    /// `s = (z − 1)/Ts`.
    ForwardEuler,
    /// `s = (z − 1)/(z Ts)`.
    BackwardEuler,
}

impl Discretisation {
    /// Every method, in the order the `SpeedController`'s `method`
    /// enumeration numbers them from 1.
    pub const ALL: [Self; 4] = [Self::Tustin, Self::Zoh, Self::ForwardEuler, Self::BackwardEuler];

    /// The name in TOML and in the unit's enumeration: `tustin`, `zoh`,
    /// `forward-euler`, `backward-euler`.
    pub fn name(self) -> &'static str {
        match self {
            Self::Tustin => "tustin",
            Self::Zoh => "zoh",
            Self::ForwardEuler => "forward-euler",
            Self::BackwardEuler => "backward-euler",
        }
    }

    /// The `z`-plane pole of a continuous pole `a` [1/s] at period `Ts` \[s\].
    pub fn pole(self, a: f64, Ts: f64) -> f64 {
        match self {
            Self::Tustin => (1.0 + a * Ts / 2.0) / (1.0 - a * Ts / 2.0),
            Self::Zoh => (a * Ts).exp(),
            Self::ForwardEuler => 1.0 + a * Ts,
            Self::BackwardEuler => 1.0 / (1.0 - a * Ts),
        }
    }
}

/// The sampled controller `x[k+1] = x[k] + Ψ x[k] + Γ e[k]`, `u[k] = C x[k] +
/// D e[k]` (module doc), with `e` [rad/s] and `u` \[V\].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DiscreteStateSpace {
    /// Sample period `Ts` \[s\].
    pub Ts: f64,
    pub method: Discretisation,
    /// `Ψ = Φ − I`, lower triangular.
    pub Psi: DMatrix<f64>,
    pub Gamma: DVector<f64>,
    pub C: RowDVector<f64>,
    pub D: f64,
    /// The poles in `z`, one per state, exactly mapped ([`Discretisation::pole`]).
    pub poles: Vec<f64>,
}

/// `u[k] = Σ_i b_i e[k−i] − Σ_{i≥1} a_i u[k−i]`: `C(z) = B(z⁻¹)/A(z⁻¹)` in
/// powers of `z⁻¹`, `a_0 = 1`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DifferenceEquation {
    pub b: Vec<f64>,
    pub a: Vec<f64>,
}

impl Controller {
    /// The controller sampled at `Ts` \[s\] by `method` (module doc).
    pub fn sample(&self, method: Discretisation, Ts: f64) -> Result<DiscreteStateSpace, String> {
        self.validate()?;
        crate::positive("Ts", Ts)?;
        let ss = self.state_space();
        let (A, B, C, D) = (&ss.A, &ss.B, &ss.C, ss.D);
        let n = A.nrows();
        let I = DMatrix::<f64>::identity(n, n);
        // (I − A h)⁻¹ for the implicit methods; A is lower triangular, and so
        // is the inverse when solved as such.
        let inverse =
            |h: f64| (&I - A * h).solve_lower_triangular(&I).expect("1 + p h > 0 on the diagonal");
        let (Psi, Gamma, C, D) = match method {
            Discretisation::ForwardEuler => (A * Ts, B * Ts, C.clone(), D),
            Discretisation::BackwardEuler => {
                let N = inverse(Ts);
                let NB = &N * B * Ts;
                (&N * A * Ts, NB.clone(), C * &N, D + (C * NB)[0])
            }
            Discretisation::Tustin => {
                let M = inverse(Ts / 2.0);
                let MB = &M * B * Ts;
                (&M * A * Ts, MB.clone(), C * &M, D + (C * MB)[0] / 2.0)
            }
            Discretisation::Zoh => {
                // exp([[A, I], [0, 0]] Ts) = [[e^(A Ts), Θ], [0, I]].
                let mut augmented = DMatrix::zeros(2 * n, 2 * n);
                augmented.view_mut((0, 0), (n, n)).copy_from(&(A * Ts));
                augmented.view_mut((0, n), (n, n)).copy_from(&(&I * Ts));
                let Theta = augmented.exp().view((0, n), (n, n)).into_owned();
                (A * &Theta, &Theta * B, C.clone(), D)
            }
        };
        let poles = (0..n).map(|i| method.pole(A[(i, i)], Ts)).collect();
        Ok(DiscreteStateSpace { Ts, method, Psi, Gamma, C, D, poles })
    }

    /// The difference equation of the controller sampled at `Ts` \[s\] by
    /// `method` (see the module doc on its conditioning).
    pub fn discretise(
        &self,
        method: Discretisation,
        Ts: f64,
    ) -> Result<DifferenceEquation, String> {
        Ok(self.sample(method, Ts)?.difference_equation())
    }
}

impl DiscreteStateSpace {
    /// Number of states.
    pub fn order(&self) -> usize {
        self.poles.len()
    }

    /// The frequency response `C_d(e^(jω Ts))` [V/(rad/s)] at `w = ω`
    /// [rad/s], from the state-space model (better conditioned than the
    /// difference equation's): `C ((e^(jωTs) − 1) I − Ψ)⁻¹ Γ + D`.
    pub fn response(&self, w: f64) -> Complex<f64> {
        let n = self.order();
        // e^(jθ) − 1 without the cancellation of cos θ − 1 at small θ.
        let theta = w * self.Ts;
        let delta = Complex::new(-2.0 * (theta / 2.0).sin().powi(2), theta.sin());
        let m = DMatrix::<Complex<f64>>::identity(n, n) * delta - self.Psi.map(Complex::from);
        let x = m.lu().solve(&self.Gamma.map(Complex::from)).expect("ω is not a pole");
        (self.C.map(Complex::from) * x)[0] + self.D
    }

    /// The difference equation (module doc): `a = Π (1 − r_i z⁻¹)`, `b = a *
    /// h` truncated to the order, `h` the Markov parameters.
    pub fn difference_equation(&self) -> DifferenceEquation {
        let a = self.poles.iter().fold(vec![1.0], |a, r| multiply(&a, &[1.0, -r]));
        let n = self.order();
        let mut h = vec![self.D];
        let mut g = self.Gamma.clone();
        for _ in 0..n {
            h.push((&self.C * &g)[0]);
            g += &self.Psi * &g;
        }
        let b = (0..=n).map(|j| (0..=j).map(|i| a[i] * h[j - i]).sum()).collect();
        DifferenceEquation { b, a }
    }
}

impl DifferenceEquation {
    /// The frequency response `B(e^(−jωTs))/A(e^(−jωTs))` at `w = ω` [rad/s]
    /// for sample period `Ts` \[s\].
    pub fn response(&self, w: f64, Ts: f64) -> Complex<f64> {
        let q = Complex::new(0.0, -w * Ts).exp();
        // Horner in z⁻¹ wants the highest power first.
        let reversed = |c: &[f64]| c.iter().rev().copied().collect::<Vec<_>>();
        evaluate(&reversed(&self.b), q) / evaluate(&reversed(&self.a), q)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::speed_controller::Lag;
    use crate::testing::{assert_close, assert_rel};

    const TS: f64 = 0.05;

    fn integrator() -> Controller {
        Controller { K: 23.75, lags: Vec::new() }
    }

    fn one_lag() -> Controller {
        Controller { K: 23.75, lags: vec![Lag { z: 0.004, p: 0.001 }] }
    }

    fn assert_coefficients(actual: &[f64], expected: &[f64], rel: f64) {
        assert_eq!(actual.len(), expected.len(), "{actual:?} vs {expected:?}");
        let scale = expected.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
        for (x, y) in actual.iter().zip(expected) {
            assert_close(*x, *y, rel * scale);
        }
    }

    #[test]
    fn the_integrator_has_the_textbook_equivalents() {
        // K/s: Tustin K Ts/2 (1 + z⁻¹)/(1 − z⁻¹); forward Euler (and ZOH,
        // the same for an integrator) K Ts z⁻¹/(1 − z⁻¹); backward Euler
        // K Ts/(1 − z⁻¹).
        let k = 23.75 * TS;
        for (method, b) in [
            (Discretisation::Tustin, [k / 2.0, k / 2.0]),
            (Discretisation::Zoh, [0.0, k]),
            (Discretisation::ForwardEuler, [0.0, k]),
            (Discretisation::BackwardEuler, [k, 0.0]),
        ] {
            let de = integrator().discretise(method, TS).unwrap();
            assert_coefficients(&de.a, &[1.0, -1.0], 1e-15);
            assert_coefficients(&de.b, &b, 1e-15);
        }
    }

    #[test]
    fn a_single_lag_has_the_closed_forms_by_hand() {
        let (K, z, p) = (23.75, 0.004, 0.001);
        let c = 2.0 / TS;
        // Tustin, factor by factor: K Ts/2 (1 + q)/(1 − q) · (n0 + n1 q)/(d0 + d1 q),
        // n = (1 ± c/z), d = (1 ± c/p).
        let (n0, n1, d0, d1) = (1.0 + c / z, 1.0 - c / z, 1.0 + c / p, 1.0 - c / p);
        let g = K * TS / 2.0 / d0;
        let tustin = (vec![g * n0, g * (n0 + n1), g * n1], vec![1.0, d1 / d0 - 1.0, -d1 / d0]);
        // ZOH by partial fractions: C(s) = K/s + K (p/z − 1)/(s + p), and the
        // step-invariant equivalents of the two terms are K Ts z⁻¹/(1 − z⁻¹)
        // and K (p/z − 1) (1 − r)/p · z⁻¹/(1 − r z⁻¹), r = e^(−p Ts).
        let r = (-p * TS).exp();
        let rho = K * (p / z - 1.0) * -(-p * TS).exp_m1() / p;
        let zoh = (vec![0.0, K * TS + rho, -K * TS * r - rho], vec![1.0, -(1.0 + r), r]);
        for (method, (b, a)) in [(Discretisation::Tustin, tustin), (Discretisation::Zoh, zoh)] {
            let de = one_lag().discretise(method, TS).unwrap();
            assert_coefficients(&de.a, &a, 1e-14);
            assert_coefficients(&de.b, &b, 1e-12);
        }
    }

    #[test]
    fn eq7_30_tustin_equals_the_product_of_its_factors() {
        // Each factor substituted alone, then multiplied: the textbook way.
        let c = 2.0 / TS;
        let mut b = vec![23.75 * TS / 2.0, 23.75 * TS / 2.0];
        let mut a = vec![1.0, -1.0];
        for (z, p) in [(0.004, 0.001), (0.0004, 0.0001)] {
            let d0 = 1.0 + c / p;
            b = multiply(&b, &[(1.0 + c / z) / d0, (1.0 - c / z) / d0]);
            a = multiply(&a, &[1.0, (1.0 - c / p) / d0]);
        }
        let de = Controller::eq7_30().discretise(Discretisation::Tustin, TS).unwrap();
        assert_coefficients(&de.a, &a, 1e-15);
        assert_coefficients(&de.b, &b, 1e-13);
    }

    #[test]
    fn every_method_keeps_the_integrator_and_the_lags_unit_dc_gain() {
        for method in Discretisation::ALL {
            let ss = Controller::eq7_30().sample(method, TS).unwrap();
            let de = ss.difference_equation();
            // The integrator: a pole exactly at z = 1, so Σ a_i = 0.
            assert_eq!(ss.poles[2], 1.0, "{method:?}");
            assert_close(de.a.iter().sum(), 0.0, 1e-15);
            // The lags' DC gain: their steady state under a constant error
            // is x = −Ψ_ll⁻¹ Γ_l e, and the integrator's input, the last
            // row of Ψ applied to it plus Γ_I e, must be K Ts e exactly
            // (the ramp slope of K/s).
            let n = ss.order();
            let lags = ss.Psi.view((0, 0), (n - 1, n - 1)).into_owned();
            let x = -lags.solve_lower_triangular(&ss.Gamma.rows(0, n - 1).into_owned()).unwrap();
            let slope = (ss.Psi.view((n - 1, 0), (1, n - 1)) * &x)[0] + ss.Gamma[n - 1];
            assert_rel(slope, 23.75 * TS, 1e-12);
        }
    }

    #[test]
    fn tustin_response_is_the_warped_continuous_one() {
        let c = Controller::eq7_30();
        let ss = c.sample(Discretisation::Tustin, TS).unwrap();
        for w in [1e-5, 1e-3, 0.1, 1.0, 15.6, 60.0] {
            let warped = 2.0 / TS * (w * TS / 2.0).tan();
            assert_close((ss.response(w) / c.response(warped) - 1.0).norm(), 0.0, 1e-11);
        }
    }

    #[test]
    fn every_method_matches_the_continuous_response_at_low_frequency() {
        let c = Controller::eq7_30();
        for method in Discretisation::ALL {
            let ss = c.sample(method, TS).unwrap();
            let de = ss.difference_equation();
            for w in [1e-5, 1e-3] {
                // First-order methods err by O(ω Ts) in phase (the ZOH's
                // half-sample delay, Euler's shift); 1e-4 at these ω.
                let exact = c.response(w);
                assert_close((ss.response(w) / exact - 1.0).norm(), 0.0, 1e-4);
            }
            // The difference equation agrees with the state space where it is
            // well conditioned, away from the clustered poles.
            for w in [1.0, 15.6, 60.0] {
                assert_close((de.response(w, TS) / ss.response(w) - 1.0).norm(), 0.0, 1e-9);
            }
        }
    }

    #[test]
    fn bad_inputs_name_the_parameter() {
        let err = Controller::eq7_30().discretise(Discretisation::Zoh, 0.0).unwrap_err();
        assert!(err.starts_with("Ts must be finite and > 0"), "{err}");
        let mut c = Controller::eq7_30();
        c.lags[0].z = f64::INFINITY;
        let err = c.sample(Discretisation::Tustin, TS).unwrap_err();
        assert!(err.starts_with("z1 must be"), "{err}");
    }

    #[test]
    fn methods_have_their_toml_names() {
        for m in Discretisation::ALL {
            let parsed: Discretisation = toml::Value::String(m.name().into()).try_into().unwrap();
            assert_eq!(parsed, m);
        }
        assert_eq!(Discretisation::default(), Discretisation::Tustin);
    }
}
