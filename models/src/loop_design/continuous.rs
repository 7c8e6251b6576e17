//! The speed loop in continuous time, as the thesis designs it: `L(s) =
//! C(s) G_w(s)` with the controller of [`crate::speed_controller`] and the plant of
//! eq. 7.18 (ch. 7.4).
//!
//! The closed loop is the controller's cascade realisation
//! ([`Controller::state_space`]) around the plant's, and its responses are
//! propagated exactly on a fine grid (`response`): the grid step is the
//! inverse of the fastest closed-loop pole (one radian of its oscillation or
//! decay), so every mode is resolved, and at most a thousandth of the fine
//! phase.

// M and A, B keep their symbols.
#![allow(non_snake_case)]

use nalgebra::{Complex, DMatrix, DVector, RowDVector};

use super::analysis::{self, Loop};
use super::plant::Plant;
use super::plant_model::PlantModel;
use super::response::{tail_end, Reference, Response};
use super::state_space::{self, feedback, StateSpace};
use crate::speed_controller::Controller;

/// `L(s) = C(s) G_w(s)` and its unity-feedback loop, around eq. 7.18's
/// plant unless told otherwise.
#[derive(Debug, Clone)]
pub struct ContinuousLoop<P = Plant> {
    pub plant: P,
    pub controller: Controller,
    /// The closed loop `r → y`, state `[plant; controller]`.
    closed: StateSpace,
    poles: Vec<Complex<f64>>,
}

impl<P: PlantModel> ContinuousLoop<P> {
    /// The loop of `controller` around `plant`; the error names a bad
    /// parameter of either.
    pub fn new(plant: P, controller: Controller) -> Result<Self, String> {
        controller.validate()?;
        let closed = feedback(&plant.state_space()?, &controller.state_space())?;
        let poles = state_space::poles(&closed);
        Ok(Self { plant, controller, closed, poles })
    }

    /// Closed-loop poles [1/s].
    pub fn poles(&self) -> &[Complex<f64>] {
        &self.poles
    }
}

/// Corner frequencies of plant and controller [rad/s], for the band.
pub(crate) fn corners(plant: &impl PlantModel, controller: &Controller) -> (f64, f64) {
    let mut all = plant.corners();
    all.push(controller.K * plant.K_pw());
    all.extend(controller.lags.iter().flat_map(|lag| [lag.z, lag.p]));
    let lo = all.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = all.iter().copied().fold(0.0, f64::max);
    (lo, hi)
}

/// The closed loop `x' = A x + B r` with the reference generator `r' = ρ,
/// ρ' = 0` appended: `M = [[A, B, 0], [0, 0, 1], [0, 0, 0]]`.
pub(crate) fn with_generator(A: &DMatrix<f64>, B: &DVector<f64>) -> DMatrix<f64> {
    let n = B.len();
    let mut M = DMatrix::zeros(n + 2, n + 2);
    M.view_mut((0, 0), (n, n)).copy_from(A);
    M.view_mut((0, n), (n, 1)).copy_from(B);
    M[(n, n + 1)] = 1.0;
    M
}

impl<P: PlantModel> Loop for ContinuousLoop<P> {
    fn loop_response(&self, omega: f64) -> Complex<f64> {
        self.controller.response(omega) * self.plant.response(omega)
    }

    /// Two decades beyond the extreme corner frequencies.
    fn band(&self) -> (f64, f64) {
        let (lo, hi) = corners(&self.plant, &self.controller);
        (lo / 100.0, hi * 100.0)
    }

    fn decay_rate(&self) -> f64 {
        analysis::decay_rate_continuous(&self.poles)
    }

    fn response(&self, reference: Reference, t_fine: f64) -> Result<Response, String> {
        crate::positive("t_fine", t_fine)?;
        let n = self.closed.B.len();
        let M = with_generator(&self.closed.A, &self.closed.B);
        let mut c_y = RowDVector::zeros(n + 2);
        c_y.columns_mut(0, n).copy_from(&self.closed.C);
        let mut c_r = RowDVector::zeros(n + 2);
        c_r[n] = 1.0;
        let fastest = self.poles.iter().map(|p| p.norm()).fold(0.0, f64::max);
        let steps = ((t_fine * fastest).ceil() as usize).max(1000);
        let h = t_fine / steps as f64;
        let E = (&M * h).exp();
        let (r0, rho) = reference.generator();
        let mut z = DVector::zeros(n + 2);
        (z[n], z[n + 1]) = (r0, rho);
        let mut response = Response::new(M, c_y.clone(), c_r.clone());
        let mut scratch = DVector::zeros(n + 2);
        for i in 0..=steps {
            response.push_state(i as f64 * h, &z);
            if i < steps {
                scratch.gemv(1.0, &E, &z, 0.0);
                std::mem::swap(&mut z, &mut scratch);
            }
        }
        let t_end = tail_end(t_fine, self.decay_rate());
        response.push_tail(E, z, t_fine, h, (&c_y, &c_r), t_end);
        Ok(response)
    }

    fn ramp_error_ss(&self, R0: f64) -> f64 {
        analysis::ramp_error_ss(&self.closed, R0, false)
    }
}
