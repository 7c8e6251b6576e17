//! The speed controller as the drive runs it: the sampled model of
//! [`super::sampling`], the feedforward `u_ff`, the supply limit `±V_max` and
//! anti-windup.
//!
//! At sample `k`, with the error `e[k] = omega_ref − omega_meas` [rad/s]:
//!
//! ```text
//! u[k]   = C x[k] + D e[k]                          controller output [V]
//! V_a[k] = clamp(u[k] + u_ff[k], −V_max, V_max)      feedforward added before the limit
//! x_I   += (V_a[k] − u_ff[k]) − u[k]                 back-calculation
//! Δx     = Ψ x[k] + Γ e[k]
//! x[k+1] = x[k] + Δx, unless V_a[k] is at the limit and C Δx pushes further out
//! ```
//!
//! # Anti-windup: back-calculation and conditional integration
//!
//! - *Back-calculation through the actuator model*: after each sample the
//!   integrator state `x_I` is set so that the controller would have produced
//!   exactly the voltage the drive applied (the saturated output fed back into
//!   the integrator's recursion, with one-sample tracking; Åström &
//!   Wittenmark, *Computer-Controlled Systems*, ch. 9). The integrator is the
//!   last state and feeds no other (its column of Ψ is zero), and its output
//!   weight `C_I` is 1 for every method, so this moves the output onto the
//!   limit and nothing else.
//! - *Conditional integration*: at the limit, an update that would move the
//!   output further out (under a held error, `C Δx` has the sign of the
//!   limit) is skipped for the whole state. On the loop's time scale (`t ≪
//!   1/p`) each lag is itself an integrator of the error, `x_i' ≈ p_i e`: over
//!   20 s at a 100 rad/s error the 1e-3 rad/s lag of eq. 7.30 gathers 2 rad/s,
//!   enough to keep the integrator's input positive after the error reverses
//!   to −5 rad/s. Back-calculation alone left the output stuck at the limit
//!   there.
//!
//! Together the output sits exactly on the limit and the state waits while
//! the error pushes outward, so the controller leaves the limit on the first
//! sample whose error asks for less (the second with the methods without
//! feedthrough, ZOH and forward Euler, which need one update). Conditional
//! integration alone would leave the integrator up to one sample's increment
//! beyond the limit (7 V at 100 rad/s), to be unwound first. Below the limit
//! nothing changes: the controller is exactly the linear one.
//!
//! `V_max = 0` means no limit, as `i_max = 0` does for the motor.
#![allow(non_snake_case)]

use super::{Controller, DiscreteStateSpace, Discretisation};
use nalgebra::DVector;
use serde::{Deserialize, Serialize};

/// The running controller: its sampled model, voltage limit and state.
/// A clone is a complete snapshot (FMU state).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DiscreteController {
    model: DiscreteStateSpace,
    /// Supply limit `V_max` \[V\]; `0` means no limit.
    V_max: f64,
    /// State `x[k]`: the lag states [rad/s], then the integrator \[V\].
    x: DVector<f64>,
    /// Scratch for `Ψ x`, so a sample allocates nothing.
    dx: DVector<f64>,
}

impl DiscreteController {
    /// `controller` sampled at `Ts` \[s\] by `method`, limited to `±V_max`
    /// \[V\] (`0`: no limit), at rest. The error names the bad parameter.
    pub fn new(
        controller: &Controller,
        method: Discretisation,
        Ts: f64,
        V_max: f64,
    ) -> Result<Self, String> {
        crate::non_negative("V_max", V_max)?;
        let model = controller.sample(method, Ts)?;
        let n = model.order();
        Ok(Self { model, V_max, x: DVector::zeros(n), dx: DVector::zeros(n) })
    }

    /// The armature voltage `V_a` \[V\] this sample would give for error `e`
    /// [rad/s] and feedforward `u_ff` \[V\], without taking it.
    #[inline]
    pub fn output(&self, e: f64, u_ff: f64) -> f64 {
        self.limit(self.unlimited(e) + u_ff)
    }

    /// The sample period `Ts` \[s\].
    pub fn period(&self) -> f64 {
        self.model.Ts
    }

    /// Whether `V_a` \[V\] sits at the limit.
    pub fn is_saturated(&self, V_a: f64) -> bool {
        self.V_max > 0.0 && V_a.abs() >= self.V_max
    }

    /// Takes the sample: returns `V_a[k]` \[V\] for error `e[k]` [rad/s] and
    /// feedforward `u_ff[k]` \[V\], and advances the state to `k + 1` with
    /// anti-windup (module doc).
    #[inline]
    pub fn sample(&mut self, e: f64, u_ff: f64) -> f64 {
        let u = self.unlimited(e);
        let V_a = self.limit(u + u_ff);
        // Back-calculation: the integrator (last state) takes the value that
        // gives the applied voltage.
        let I = self.x.len() - 1;
        self.x[I] += (V_a - u_ff - u) / self.model.C[I];
        self.dx.gemv(1.0, &self.model.Psi, &self.x, 0.0);
        self.dx.axpy(e, &self.model.Gamma, 1.0);
        // Conditional integration: no update that moves the output further out.
        let pushes_out = self.is_saturated(V_a) && self.model.C.tr_dot(&self.dx) * V_a > 0.0;
        if !pushes_out {
            self.x += &self.dx;
        }
        V_a
    }

    /// `u = C x + D e` \[V\].
    #[inline]
    fn unlimited(&self, e: f64) -> f64 {
        self.model.C.tr_dot(&self.x) + self.model.D * e
    }

    #[inline]
    fn limit(&self, V: f64) -> f64 {
        if self.V_max > 0.0 {
            V.clamp(-self.V_max, self.V_max)
        } else {
            V
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::assert_close;

    const TS: f64 = 0.05;

    fn eq7_30(V_max: f64) -> DiscreteController {
        DiscreteController::new(&Controller::eq7_30(), Discretisation::Tustin, TS, V_max).unwrap()
    }

    /// The Tustin sections of eq. 7.30 by hand, in cascade: lag 1, lag 2,
    /// integrator (`b0 + b1 q`)/(`1 + a1 q`).
    fn sections() -> [(f64, f64, f64); 3] {
        let c = 2.0 / TS;
        let lag = |z: f64, p: f64| {
            let d0 = 1.0 + c / p;
            ((1.0 + c / z) / d0, (1.0 - c / z) / d0, (1.0 - c / p) / d0)
        };
        let g = 23.75 * TS / 2.0;
        [lag(0.004, 0.001), lag(0.0004, 0.0001), (g, g, -1.0)]
    }

    fn cascade(e: &[f64]) -> Vec<f64> {
        let mut signal = e.to_vec();
        for (b0, b1, a1) in sections() {
            let (mut x_prev, mut y_prev) = (0.0, 0.0);
            for v in signal.iter_mut() {
                let y = b0 * *v + b1 * x_prev - a1 * y_prev;
                (x_prev, y_prev) = (*v, y);
                *v = y;
            }
        }
        signal
    }

    #[test]
    fn below_the_limit_it_is_the_linear_controller_plus_feedforward() {
        let e: Vec<f64> = (0..400).map(|k| 10.0 * (0.3 * k as f64).sin() + 5.0).collect();
        let expected = cascade(&e);
        let mut c = eq7_30(0.0);
        for (k, (&ek, uk)) in e.iter().zip(expected).enumerate() {
            let u_ff = 0.1 * k as f64;
            assert_close(c.output(ek, u_ff), uk + u_ff, 1e-12 * (1.0 + uk.abs()));
            assert_close(c.sample(ek, u_ff), uk + u_ff, 1e-12 * (1.0 + uk.abs()));
        }
    }

    #[test]
    fn the_output_is_clamped_and_flagged() {
        let mut c = eq7_30(2.0);
        let mut last = 0.0;
        for _ in 0..100 {
            last = c.sample(100.0, 0.5);
        }
        assert_eq!(last, 2.0);
        assert!(c.is_saturated(last));
        // The feedforward alone may saturate too.
        assert_eq!(c.output(0.0, -10.0), -2.0);
    }

    #[test]
    fn after_a_long_saturation_the_output_leaves_the_limit_at_once() {
        let V_max = 12.0;
        let (push, pull) = (100.0, -5.0);
        for (method, samples) in [(Discretisation::Tustin, 1), (Discretisation::Zoh, 2)] {
            let new =
                |V_max| DiscreteController::new(&Controller::eq7_30(), method, TS, V_max).unwrap();
            let (mut c, mut free) = (new(V_max), new(0.0));
            // 20 s at the limit: the unlimited controller climbs to ~1500 V.
            for _ in 0..400 {
                assert!(c.sample(push, 0.0) <= V_max);
                free.sample(push, 0.0);
            }
            assert!(free.output(push, 0.0) > 100.0 * V_max, "{}", free.output(push, 0.0));
            let after: Vec<f64> = (0..samples + 1).map(|_| c.sample(pull, 0.0)).collect();
            assert!(after[samples - 1] < V_max && after[samples] < after[samples - 1], "{after:?}");
            // Without anti-windup the output would stay at the limit for seconds.
            let limited = |v: f64| v.clamp(-V_max, V_max);
            let stuck = (0..).take_while(|_| limited(free.sample(pull, 0.0)) >= V_max).count();
            assert!(stuck > 100, "{method:?}: {stuck}");
        }
    }

    #[test]
    fn at_the_limit_the_state_waits_and_resumes_with_the_error() {
        let mut c = eq7_30(12.0);
        for _ in 0..100 {
            c.sample(100.0, 0.0);
        }
        let held = c.x.clone();
        assert_eq!(c.sample(100.0, 0.0), 12.0);
        assert_eq!(c.x, held, "pushed outward: no update");
        // The output sits on the limit: a slightly smaller error leaves it by
        // the feedthrough D Δe alone.
        let v = c.sample(99.0, 0.0);
        assert_close(v, 12.0 - c.model.D, 1e-12);
    }

    #[test]
    fn a_negative_limit_is_refused() {
        let err = DiscreteController::new(&Controller::eq7_30(), Discretisation::Tustin, TS, -1.0)
            .unwrap_err();
        assert!(err.starts_with("V_max must be finite and >= 0"), "{err}");
    }
}
