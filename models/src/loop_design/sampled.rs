//! The speed loop as the drive runs it: the controller sampled at `Ts` (by
//! Tustin unless told otherwise, [`crate::speed_controller::sampling`]), its output
//! held over each period, and the continuous motor in between (thesis ch.
//! 7.3: `Ts = 50 ms`).
//!
//! # Model
//!
//! At the sample instants the plant is its exact zero-order-hold equivalent
//! `(Φ, Γ)` (`state_space::zoh`), so the sampled loop is the discrete
//! unity-feedback loop of `C(z)` and `G_w(z)`, and
//!
//! ```text
//! L(e^{jωTs}) = C(e^{jωTs}) G_w(e^{jωTs}),   0 < ω < π/Ts
//! ```
//!
//! is its loop function up to the Nyquist frequency.
//!
//! # Between the samples
//!
//! The motor speed between samples is the continuous plant under the held
//! voltage `u[k]`: over each period the response carries the state `[x_p,
//! u, r, ρ]` of `x_p' = A_p x_p + B_p u`, `u' = 0` (and the reference
//! generator), propagated exactly on sub-steps of at most the inverse of
//! the plant's fastest pole (at least four per sample, at most 1000). The
//! overshoot of this output is the one the requirement bounds; the
//! overshoot at the samples alone is reported beside it. After the fine
//! phase the tail runs on the sample-to-sample map.

// Φ, Γ, M, K_pw keep their symbols.
#![allow(non_snake_case)]

use std::f64::consts::PI;

use nalgebra::{Complex, DMatrix, DVector, RowDVector};

use super::analysis::{self, Loop};
use super::continuous::corners;
use super::plant::Plant;
use super::plant_model::PlantModel;
use super::response::{tail_end, Reference, Response};
use super::state_space::{self, feedback, from_discrete, rational, zoh, StateSpace};
use crate::speed_controller::{Controller, DiscreteStateSpace, Discretisation};

/// The loop with the controller sampled at `Ts` and the plant held (eq.
/// 7.18's unless told otherwise).
#[derive(Debug, Clone)]
pub struct SampledLoop<P = Plant> {
    pub plant: P,
    pub controller: Controller,
    /// Sample period `Ts` \[s\].
    pub Ts: f64,
    pub method: Discretisation,
    /// The continuous plant.
    plant_ss: StateSpace,
    /// The sampled controller.
    controller_d: DiscreteStateSpace,
    /// `G_w(z)` of the held plant: numerator, denominator in `z`.
    plant_z: (Vec<f64>, Vec<f64>),
    /// The discrete closed loop `r[k] → y[k]`, state `[plant; controller]`.
    closed: StateSpace,
    poles: Vec<Complex<f64>>,
}

impl<P: PlantModel> SampledLoop<P> {
    /// The loop of `controller` sampled at `Ts` \[s\] by `method` around the
    /// held `plant`; the error names a bad parameter.
    pub fn new(
        plant: P,
        controller: Controller,
        Ts: f64,
        method: Discretisation,
    ) -> Result<Self, String> {
        let plant_ss = plant.state_space()?;
        let controller_d = controller.sample(method, Ts)?;
        let plant_d = zoh(&plant_ss, Ts)?;
        let plant_z = state_space::polynomials(&plant_d);
        let closed = feedback(&plant_d, &from_discrete(&controller_d))?;
        let poles = state_space::poles(&closed);
        Ok(Self { plant, controller, Ts, method, plant_ss, controller_d, plant_z, closed, poles })
    }

    /// The thesis's loop: Tustin at `Ts`.
    pub fn tustin(plant: P, controller: Controller, Ts: f64) -> Result<Self, String> {
        Self::new(plant, controller, Ts, Discretisation::Tustin)
    }

    /// Closed-loop poles in `z`.
    pub fn poles(&self) -> &[Complex<f64>] {
        &self.poles
    }

    /// The sampled controller.
    pub fn controller_d(&self) -> &DiscreteStateSpace {
        &self.controller_d
    }
}

impl<P: PlantModel> Loop for SampledLoop<P> {
    /// With Tustin, `C(e^{jωTs})` is the continuous `C` at the warped
    /// frequency `(2/Ts) tan(ωTs/2)` (the substitution `s = (2/Ts)(z −
    /// 1)/(z + 1)` at `z = e^{jωTs}`): exact, and cheaper and better
    /// conditioned than the sampled model's linear solve, which the other
    /// methods use.
    fn loop_response(&self, omega: f64) -> Complex<f64> {
        let z = Complex::new(0.0, omega * self.Ts).exp();
        let (num, den) = &self.plant_z;
        let c = match self.method {
            Discretisation::Tustin => {
                self.controller.response(2.0 / self.Ts * (omega * self.Ts / 2.0).tan())
            }
            _ => self.controller_d.response(omega),
        };
        c * rational(num, den, z)
    }

    /// From two decades below the lowest corner to just short of the Nyquist
    /// frequency `π/Ts` (where Tustin's zero at `z = −1` gives `L = 0`).
    fn band(&self) -> (f64, f64) {
        let nyquist = PI / self.Ts * (1.0 - 1e-6);
        let (lo, _) = corners(&self.plant, &self.controller);
        ((lo / 100.0).min(nyquist / 1e3), nyquist)
    }

    fn decay_rate(&self) -> f64 {
        analysis::decay_rate_sampled(&self.poles, self.Ts)
    }

    fn response(&self, reference: Reference, t_fine: f64) -> Result<Response, String> {
        crate::positive("t_fine", t_fine)?;
        let Ts = self.Ts;
        let (p, c) = (&self.plant_ss, &self.controller_d);
        let (np, nc) = (p.B.len(), c.order());
        // The sample-to-sample map with the sampled reference generator.
        let n = np + nc;
        let mut P = DMatrix::identity(n + 2, n + 2);
        P.view_mut((0, 0), (n, n)).copy_from(&self.closed.A);
        P.view_mut((0, n), (n, 1)).copy_from(&self.closed.B);
        P[(n, n + 1)] = Ts;
        // Between samples: [x_p, u, r, ρ] with u held: u' = 0, r' = ρ, ρ' = 0.
        let mut M = DMatrix::zeros(np + 3, np + 3);
        M.view_mut((0, 0), (np, np)).copy_from(&p.A);
        M.view_mut((0, np), (np, 1)).copy_from(&p.B);
        M[(np + 1, np + 2)] = 1.0;
        let fastest = state_space::poles(p).iter().map(|l| l.norm()).fold(0.0, f64::max);
        let sub = ((Ts * fastest).ceil() as usize).clamp(4, 1000);
        let h = Ts / sub as f64;
        let E = (&M * h).exp();
        let mut c_y = RowDVector::zeros(np + 3);
        c_y.columns_mut(0, np).copy_from(&p.C);
        let mut c_r = RowDVector::zeros(np + 3);
        c_r[np + 1] = 1.0;

        let (r0, rho) = reference.generator();
        let mut zeta = DVector::zeros(n + 2);
        (zeta[n], zeta[n + 1]) = (r0, rho);
        let mut response = Response::new(M, c_y, c_r);
        let samples = (t_fine / Ts).ceil() as usize;
        let mut scratch = DVector::zeros(np + 3);
        for k in 0..=samples {
            let x_p = zeta.rows(0, np);
            let e = zeta[n] - (&p.C * x_p)[0];
            let u = (&c.C * zeta.rows(np, nc))[0] + c.D * e;
            let mut f = DVector::zeros(np + 3);
            f.rows_mut(0, np).copy_from(&x_p);
            (f[np], f[np + 1], f[np + 2]) = (u, zeta[n], zeta[n + 1]);
            let t_k = k as f64 * Ts;
            response.push_state(t_k, &f);
            response.mark_sample();
            if k == samples {
                break;
            }
            for j in 1..sub {
                scratch.gemv(1.0, &E, &f, 0.0);
                std::mem::swap(&mut f, &mut scratch);
                response.push_state(t_k + j as f64 * h, &f);
            }
            zeta = &P * zeta;
        }
        // The tail at the samples: y = C_p x_p, r = ζ_r.
        let mut c_y = RowDVector::zeros(n + 2);
        c_y.columns_mut(0, np).copy_from(&p.C);
        let mut c_r = RowDVector::zeros(n + 2);
        c_r[n] = 1.0;
        let t = samples as f64 * Ts;
        let first_tail = response.points().len();
        response.push_tail(P, zeta, t, Ts, (&c_y, &c_r), tail_end(t, self.decay_rate()));
        response.mark_samples_from(first_tail);
        Ok(response)
    }

    fn ramp_error_ss(&self, R0: f64) -> f64 {
        analysis::ramp_error_ss(&self.closed, R0 * self.Ts, true)
    }
}
