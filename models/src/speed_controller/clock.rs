//! The controller on the drive's sample clock, as the `SpeedController`
//! unit runs it between the communication points of a co-simulation.
//!
//! The samples are at `t_k = t_0 + k Ts`, `t_0` the start time (the drive's
//! clock starts with the experiment), `k` an integer counter: `Ts` is never
//! accumulated. A time `t` is on sample `k` when `|(t − t_0)/Ts − k| <= tol
//! max(k, 1)`, with `tol` the relative tolerance the clock is made with (the
//! unit gives it the FMI layer's tolerance of its own time check), so a
//! master that adds `h` repeatedly still meets the samples.
//!
//! - Sample `k` is taken by the step that starts at `t_c = t_k`, from the
//!   inputs at `t_c`; `V_a[k]` holds from `t_k` until `t_{k+1}`.
//! - On a sample instant not taken yet (at `t_0`, and after a step that ends
//!   on `t_k`), [`SampleClock::now`] previews that sample from the
//!   current inputs; between samples it is the sample last taken.
//! - A step must end on or before the next sample instant: one with a sample
//!   strictly inside it cannot take that sample from the inputs at its own
//!   instant and is refused.
#![allow(non_snake_case)]

use super::DiscreteController;
use serde::{Deserialize, Serialize};

/// One sample of the controller.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Sample {
    /// Armature voltage `V_a` \[V\].
    pub V_a: f64,
    /// Speed error `e = omega_ref − omega_meas` [rad/s].
    pub error: f64,
    pub saturated: bool,
}

/// The sample clock and the sample last taken (module doc).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SampleClock {
    /// Relative tolerance of "on a sample instant" \[1\].
    tolerance: f64,
    /// Start time `t_0` \[s\] and the current time \[s\].
    t0: f64,
    time: f64,
    /// Index of the next sample to take.
    next: u64,
    /// The last sample taken.
    held: Sample,
}

impl SampleClock {
    /// The clock at `t_0 = 0` before the first sample, with relative
    /// tolerance `tolerance` of "on a sample instant" (module doc).
    pub fn new(tolerance: f64) -> Self {
        Self { tolerance, t0: 0.0, time: 0.0, next: 0, held: Sample::default() }
    }

    /// Starts the clock at `t0` \[s\]: sample 0 is at `t0`.
    pub fn start(&mut self, t0: f64) {
        self.t0 = t0;
        self.time = t0;
    }

    /// Whether `t` \[s\] is on sample `k` at period `Ts` \[s\] (module doc).
    #[inline]
    fn on_sample(&self, Ts: f64, t: f64, k: u64) -> bool {
        ((t - self.t0) / Ts - k as f64).abs() <= self.tolerance * k.max(1) as f64
    }

    /// What the outputs of `controller` show at the clock's time for error
    /// `e` [rad/s] and feedforward `u_ff` \[V\]: the untaken sample previewed
    /// on its instant, else the sample held.
    pub fn now(&self, controller: &DiscreteController, e: f64, u_ff: f64) -> Sample {
        if self.on_sample(controller.period(), self.time, self.next) {
            let V_a = controller.output(e, u_ff);
            Sample { V_a, error: e, saturated: controller.is_saturated(V_a) }
        } else {
            self.held
        }
    }

    /// The step from `t` over `h` \[s\] with error `e` [rad/s] and
    /// feedforward `u_ff` \[V\] held: `controller` takes the sample at `t` if
    /// `t` is on the next one, and the clock moves to `t + h`. A step that
    /// passes a sample instant is refused (module doc) and changes nothing.
    pub fn step(
        &mut self,
        controller: &mut DiscreteController,
        t: f64,
        h: f64,
        e: f64,
        u_ff: f64,
    ) -> Result<(), String> {
        let Ts = controller.period();
        let take = self.on_sample(Ts, t, self.next);
        // The first sample instant the step must not pass.
        let last = self.next + u64::from(take);
        let t_last = self.t0 + last as f64 * Ts;
        if t + h > t_last && !self.on_sample(Ts, t + h, last) {
            return Err(format!(
                "the step from t_c = {t} s over h = {h} s passes the sample at t = {t_last} s \
                 (Ts = {Ts} s), which needs the inputs at its own instant; end each step on or \
                 before the next sample (h = Ts or an integer fraction of it)"
            ));
        }
        if take {
            let V_a = controller.sample(e, u_ff);
            self.held = Sample { V_a, error: e, saturated: controller.is_saturated(V_a) };
            self.next += 1;
        }
        self.time = t + h;
        Ok(())
    }
}
