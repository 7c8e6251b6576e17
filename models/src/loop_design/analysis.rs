//! The figures of one speed loop, continuous or sampled, read the same way:
//! frequency figures of `L`, the step response, the ramp response and its
//! errors (thesis ch. 7.4, tables 7.2–7.3).
//!
//! A loop is anything that implements [`Loop`]: [`super::ContinuousLoop`]
//! and [`super::SampledLoop`].
//!
//! # Horizon
//!
//! The fine phase of the responses lasts `max(4 t_s, 40 T_s)` (2 s for the
//! thesis): four settling times, and at least forty samples; the tail then
//! runs to ten time constants of the slowest closed-loop pole (`response`).
//!
//! # Steady-state ramp error
//!
//! Under `r = R0 t` a stable loop's state tends to `x_a t + x_b` (in samples:
//! `x_a k + x_b`). Substituting into `x' = A x + B r` (or `x[k+1] = A x[k] +
//! B r[k]`) and matching powers of `t`:
//!
//! ```text
//! G x_a = −B R0,   G x_b = x_a,   e_ss = −C x_b        G = A      (continuous)
//! G x_a = −B R0 Ts, G x_b = x_a,  e_ss = −C x_b        G = A − I  (sampled, at the samples)
//! ```
//!
//! when `C x_a` is the reference slope (a type-1 loop; otherwise the error
//! grows without bound and `e_ss = ∞`). This reads the loop itself; the final
//! value theorem `e_ss = R0/K_v`, `K_v = K/K_w` (eq. 7.22) is its check.

// R0, K_v keep the thesis's capitals.
#![allow(non_snake_case)]

use nalgebra::{Complex, DMatrix};
use serde::{Deserialize, Serialize};

use super::frequency::{self, BodePoint, FrequencyFigures};
use super::requirements::Specification;
use super::response::{Reference, Response, StepFigures};
use super::state_space::StateSpace;

/// Time of the ramp-error reading the thesis's fig. 7.7 suggests \[s\].
pub const RAMP_CHECK_TIME: f64 = 1.0;

/// What the analysis needs of a loop.
pub trait Loop {
    /// Loop function `L` at frequency `omega` [rad/s].
    fn loop_response(&self, omega: f64) -> Complex<f64>;
    /// Frequency band `[lo, hi]` [rad/s] the analysis scans.
    fn band(&self) -> (f64, f64);
    /// Slowest decay rate of the closed loop `σ_min` [1/s]: `min −Re λ`, or
    /// `−ln|λ|/Ts` per sampled pole. `<= 0`: not stable.
    fn decay_rate(&self) -> f64;
    /// Response to `reference` with a fine phase of `t_fine` \[s\].
    fn response(&self, reference: Reference, t_fine: f64) -> Result<Response, String>;
    /// Steady-state error under the ramp `R0 t` [rad/s] (module doc).
    fn ramp_error_ss(&self, R0: f64) -> f64;
}

/// The figures of one loop.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LoopFigures {
    /// Slowest decay rate `σ_min` [1/s]; the loop is stable when `> 0`.
    pub decay_rate: f64,
    /// Crossover, margins, peaks.
    pub frequency: FrequencyFigures,
    /// Step-response figures of the motor speed (between samples too).
    pub step: StepFigures,
    /// Step overshoot read at the sample instants only \[%\] (sampled loop).
    pub overshoot_samples_pct: Option<f64>,
    /// Ramp error `r − y` at [`RAMP_CHECK_TIME`] [rad/s] (`None` when the
    /// ramp response was not run: the synthesis's [`screen`] skips it).
    pub ramp_error_1s: Option<f64>,
    /// Steady-state ramp error [rad/s] (module doc; `∞` if not stable).
    pub ramp_error_ss: f64,
}

/// A loop's figures and the data behind them, for tables and plots.
#[derive(Debug, Clone)]
pub struct LoopAnalysis {
    pub figures: LoopFigures,
    /// `L` on the analysis grid (Bode and Nichols plots).
    pub bode: Vec<BodePoint>,
    /// Unit-step response.
    pub step: Response,
    /// Response to the ramp `R0 t` of the specification.
    pub ramp: Response,
}

/// Fine phase of the responses \[s\] (module doc).
pub fn fine_horizon(spec: &Specification) -> f64 {
    (4.0 * spec.t_s).max(40.0 * spec.Ts)
}

/// Analyses `l` against the time scales of `spec`.
pub fn analyse(l: &impl Loop, spec: &Specification) -> Result<LoopAnalysis, String> {
    let (mut figures, bode, step) = figures(l, spec, frequency::PER_DECADE)?;
    let ramp = l.response(Reference::Ramp(spec.R0), fine_horizon(spec))?;
    figures.ramp_error_1s = Some(ramp.error_at(RAMP_CHECK_TIME.min(ramp.t_end()))?);
    Ok(LoopAnalysis { figures, bode, step, ramp })
}

/// The figures the requirements bound, on a frequency grid of `per_decade`
/// points per decade and without the ramp response: the synthesis's quick
/// look. Returns the step response too.
pub fn screen(
    l: &impl Loop,
    spec: &Specification,
    per_decade: usize,
) -> Result<(LoopFigures, Response), String> {
    let (figures, _, step) = figures(l, spec, per_decade)?;
    Ok((figures, step))
}

fn figures(
    l: &impl Loop,
    spec: &Specification,
    per_decade: usize,
) -> Result<(LoopFigures, Vec<BodePoint>, Response), String> {
    spec.validate()?;
    let (lo, hi) = l.band();
    let (frequency, bode) = frequency::analyse(|w| l.loop_response(w), lo, hi, per_decade)?;
    let step = l.response(Reference::Step, fine_horizon(spec))?;
    let overshoot_samples_pct = step
        .sample_points()
        .map(|p| p.y)
        .reduce(f64::max)
        .map(|peak| 100.0 * (peak - 1.0).max(0.0));
    let decay_rate = l.decay_rate();
    let figures = LoopFigures {
        decay_rate,
        frequency,
        step: step.step_figures(spec.alpha),
        overshoot_samples_pct,
        ramp_error_1s: None,
        // An unstable loop has no steady state.
        ramp_error_ss: if decay_rate > 0.0 { l.ramp_error_ss(spec.R0) } else { f64::INFINITY },
    };
    Ok((figures, bode, step))
}

/// Slowest decay rate of continuous poles `λ` [1/s]: `min −Re λ`.
pub(crate) fn decay_rate_continuous(poles: &[Complex<f64>]) -> f64 {
    poles.iter().map(|p| -p.re).fold(f64::INFINITY, f64::min)
}

/// Slowest decay rate of sampled poles `λ` at `Ts` \[s\]: `min −ln|λ| / Ts`.
pub(crate) fn decay_rate_sampled(poles: &[Complex<f64>], Ts: f64) -> f64 {
    poles.iter().map(|p| -p.norm().ln() / Ts).fold(f64::INFINITY, f64::min)
}

/// Steady-state ramp error of the closed loop `r → y` (module doc) for the
/// slope `slope` per unit of time (`R0`) or per sample (`R0 Ts`); `discrete`
/// selects `G = A − I`.
pub(crate) fn ramp_error_ss(closed: &StateSpace, slope: f64, discrete: bool) -> f64 {
    let n = closed.B.len();
    let G = if discrete { &closed.A - DMatrix::identity(n, n) } else { closed.A.clone() };
    let lu = G.lu();
    let Some(x_a) = lu.solve(&(-&closed.B * slope)) else {
        return f64::INFINITY;
    };
    if ((&closed.C * &x_a)[0] - slope).abs() > 1e-9 * slope.abs() {
        return f64::INFINITY;
    }
    match lu.solve(&x_a) {
        Some(x_b) => -(&closed.C * x_b)[0],
        None => f64::INFINITY,
    }
}
