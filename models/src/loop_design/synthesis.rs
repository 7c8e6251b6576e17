//! Synthesis of a speed controller `C(s) = K/s · Π (1 + s/z_i)/(1 + s/p_i)`
//! that meets every requirement of the specification in the *sampled* loop
//! (Tustin at `Ts`, the plant held), beyond the thesis's hand design.
//!
//! # Search
//!
//! The objective is the worst normalised violation over the requirement
//! checks of the sampled loop (`report::checks`): `(value − bound)/|bound|`
//! for an upper bound, the mirror for a lower one, gains in dB. A controller
//! meets everything when it is `<= 0`, and minimising it centres the design
//! among the bounds. A rise time never reached and a response never settled
//! are graded by how far the response falls short, so the search can climb
//! out of them; an unstable loop scores above every stable one.
//!
//! Parameters, in logarithms: `K = K_cw e^{|a|}` (so `K >= K_cw`, eq. 7.22)
//! and each `z_i`, `p_i` in `[1e-4, 1e4]` rad/s (a pair may come out as a
//! lead, `p_i > z_i`; with `p_i` at the top of the range it is a PI zero).
//! The starts are a deterministic grid of 56 around a target crossover
//! `ω_t ∈ {1.2, 1.6} ω_c` and a gain `K ∈ {1.05, 3} K_cw`: a first pair that
//! lowers the crossover from `K K_pw` to `ω_t` and sits `{30, 100}` times
//! below it, alone or with a second pair, a lag or lead of ratio 2 at `{1,
//! 3} ω_t` or a PI zero at `{3, 8} ω_t`. The best four are refined by
//! Nelder–Mead (`simplex`), which stops at a margin of 1 % on every
//! requirement, or when it stalls. The search scores on a coarser frequency
//! grid (`analysis::screen`); the result is re-analysed in full.
//!
//! # When the requirements cannot be met
//!
//! The best controller's failing requirements are reported, worst first,
//! and `Ts` is searched downward: halved (with the grid) until synthesis
//! succeeds, then bisected in `ln Ts` between the last failure and the
//! success, each step warm-started from the designs on both sides. A
//! crossover above the Nyquist frequency `π/Ts` is ruled out without a
//! search. Feasibility is assumed to improve as `Ts` shrinks.
//!
//! # Why the thesis's `Ts = 50 ms` fails
//!
//! At 50 ms the motor settles within a sample, so the held plant is nearly a
//! pure one-sample delay `G(z) ≈ 1/(K_w z)`: `ω Ts` = 37° of phase at the
//! required crossover 12.9 rad/s, and the phase crosses −180° near `π/(2
//! Ts)` = 31 rad/s. With the integrator alone `GM ≈ 2/(ω_c Ts)` = 9.8 dB at
//! `ω_c` = 12.9 rad/s, against 15.15 dB, and shaping that raises one lowers
//! the other. Bode's sensitivity integral says why: `∫₀^π ln|S(e^{jθ})| dθ =
//! 0`, and the reduction below `θ_c = ω_c Ts = 0.65` rad (about `−π θ_c/2 =
//! −1.0` for an integrator-like loop) must be repaid above it, where `|S|
//! <= S_p` = 1.2117 allows at most `ln(S_p) (π − θ_c) = 0.48`. The best
//! controller found at 50 ms misses the crossover (9.4 rad/s), `S_p` (2.2
//! dB), the overshoot and the rise time; about 21 ms is the largest `Ts`
//! that meets everything (tests).

// K, K_cw, Ts keep the thesis's symbols.
#![allow(non_snake_case)]

use super::analysis::{fine_horizon, screen, Loop};
use super::plant::Plant;
use super::report::{checks, Bound, LoopReport};
use super::requirements::{Requirements, Specification};
use super::sampled::SampledLoop;
use super::simplex::minimise;
use crate::speed_controller::{Controller, Lag};

/// Margin on every requirement at which the search stops \[1\].
const MARGIN: f64 = 0.01;
/// Range of the lag frequencies [rad/s].
const OMEGA_RANGE: (f64, f64) = (1e-4, 1e4);
/// Frequency grid of the search [points per decade]; the final report uses
/// the analysis's 200.
const SCREEN_PER_DECADE: usize = 50;
/// Evaluations per Nelder–Mead refinement, and grid points refined.
const REFINE_EVALS: usize = 150;
const REFINED: usize = 4;
/// Halvings of `Ts` and bisection steps of the downward search.
const HALVINGS: usize = 10;
const BISECTIONS: usize = 4;

/// Result of [`synthesise`].
#[derive(Debug, Clone)]
pub struct Synthesis {
    /// The best controller found at the specification's `Ts`, analysed
    /// (`None` when `Ts` was ruled out without a search).
    pub best: Option<LoopReport>,
    /// The requirements it fails, worst first (empty: all met), or why `Ts`
    /// was ruled out.
    pub failing: Vec<String>,
    /// When failing: the controller synthesised at the largest `Ts` found
    /// feasible, analysed at that `Ts` (its `spec.Ts`).
    pub feasible: Option<LoopReport>,
}

impl Synthesis {
    /// Whether every requirement is met at the specification's `Ts`.
    pub fn met(&self) -> bool {
        self.failing.is_empty()
    }
}

/// Searches a controller for `plant` meeting `spec` at `spec.Ts` (module
/// doc).
pub fn synthesise(plant: &Plant, spec: &Specification) -> Result<Synthesis, String> {
    let requirements = Requirements::new(spec, plant)?;
    let (best, failing) = attempt(plant, spec, &requirements, &[], true)?;
    if failing.is_empty() {
        return Ok(Synthesis { best, failing, feasible: None });
    }
    let warm: Vec<Controller> = best.iter().map(|r| r.controller.clone()).collect();
    let feasible = largest_feasible(plant, spec, &requirements, warm)?;
    Ok(Synthesis { best, failing, feasible })
}

/// One synthesis at `spec.Ts`: the best report found and its failures.
fn attempt(
    plant: &Plant,
    spec: &Specification,
    requirements: &Requirements,
    warm: &[Controller],
    grid: bool,
) -> Result<(Option<LoopReport>, Vec<String>), String> {
    let nyquist = std::f64::consts::PI / spec.Ts;
    if requirements.omega_c >= nyquist {
        let reason = format!(
            "crossover: omega_c >= {:.4} rad/s is above the Nyquist frequency pi/Ts = {:.4} rad/s",
            requirements.omega_c, nyquist
        );
        return Ok((None, vec![reason]));
    }
    let controller = search(plant, spec, requirements, warm, grid || warm.is_empty());
    let report = LoopReport::new(*plant, controller, *spec)?;
    let mut failed: Vec<(f64, &str)> = report
        .sampled_checks()
        .iter()
        .filter(|c| c.passes() == Some(false))
        .map(|c| (c.bound.unwrap().violation(c.value.unwrap()), c.name))
        .collect();
    failed.sort_by(|a, b| b.0.total_cmp(&a.0));
    let failing = failed.iter().map(|(_, name)| name.to_string()).collect();
    Ok((Some(report), failing))
}

/// The largest `Ts` below `spec.Ts` at which synthesis succeeds (module
/// doc), with its report; `None` if none is found. `warm`: the best
/// controller at `spec.Ts`, if any.
fn largest_feasible(
    plant: &Plant,
    spec: &Specification,
    requirements: &Requirements,
    warm: Vec<Controller>,
) -> Result<Option<LoopReport>, String> {
    // One attempt at `Ts`: the report if it succeeds, and the best controller.
    let try_Ts = |Ts: f64, warm: &[Controller], grid: bool| {
        let spec = Specification { Ts, ..*spec };
        let (best, failing) = attempt(plant, &spec, requirements, warm, grid)?;
        let controller = best.as_ref().map(|r| r.controller.clone());
        Ok::<_, String>((if failing.is_empty() { best } else { None }, controller))
    };
    let (mut failed, mut failed_best) = (spec.Ts, warm);
    let mut ok = None;
    for _ in 0..HALVINGS {
        let Ts = failed / 2.0;
        let (report, best) = try_Ts(Ts, &failed_best, true)?;
        if report.is_some() {
            ok = report;
            break;
        }
        (failed, failed_best) = (Ts, best.into_iter().collect());
    }
    let Some(mut ok) = ok else { return Ok(None) };
    // Bisection, warm-started from the designs on both sides.
    for _ in 0..BISECTIONS {
        let Ts = (ok.spec.Ts * failed).sqrt();
        let warm: Vec<Controller> =
            [ok.controller.clone()].into_iter().chain(failed_best.iter().cloned()).collect();
        match try_Ts(Ts, &warm, false)? {
            (Some(report), _) => ok = report,
            (None, best) => (failed, failed_best) = (Ts, best.into_iter().collect()),
        }
    }
    Ok(Some(ok))
}

/// The controller of parameter vector `x` (module doc).
fn controller(x: &[f64], K_cw: f64) -> Controller {
    let (lo, hi) = (OMEGA_RANGE.0.ln(), OMEGA_RANGE.1.ln());
    let omega = |v: f64| v.clamp(lo, hi).exp();
    let lags = x[1..].chunks(2).map(|p| Lag { z: omega(p[0]), p: omega(p[1]) }).collect();
    Controller { K: K_cw * x[0].abs().exp(), lags }
}

/// The parameter vector of `c`.
fn parameters(c: &Controller, K_cw: f64) -> Vec<f64> {
    let mut x = vec![(c.K / K_cw).max(1.0).ln()];
    x.extend(c.lags.iter().flat_map(|lag| [lag.z.ln(), lag.p.ln()]));
    x
}

/// The objective (module doc) of `c` in the loop sampled at `spec.Ts`.
fn objective(plant: &Plant, spec: &Specification, r: &Requirements, c: Controller) -> f64 {
    let Ok(l) = SampledLoop::tustin(*plant, c, spec.Ts) else { return f64::MAX };
    if l.decay_rate() <= 0.0 {
        // Unstable: above every stable score, graded by the growth rate.
        return 1e3 * (1.0 - l.decay_rate() * spec.t_s);
    }
    let Ok((figures, step)) = screen(&l, spec, SCREEN_PER_DECADE) else { return f64::MAX };
    let t_fine = fine_horizon(spec);
    let y_max = step.points().iter().map(|p| p.y).fold(f64::MIN, f64::max);
    checks(&figures, r, spec)
        .iter()
        .filter_map(|check| {
            let (bound, value) = (check.bound?, check.value?);
            if value.is_finite() || !matches!(bound, Bound::AtMost(_)) {
                return Some(bound.violation(value));
            }
            // A time never reached: the shortfall of the response, on top of
            // the whole fine phase.
            let Bound::AtMost(b) = bound else { unreachable!() };
            let shortfall = (1.0 - y_max).abs().max(step.final_error().abs());
            Some((t_fine - b) / b + shortfall / spec.alpha)
        })
        .fold(f64::NEG_INFINITY, f64::max)
}

/// The starts of the search: `warm` controllers first, then (with `grid`)
/// the deterministic grid (module doc); Nelder–Mead refines the warm starts
/// and the best [`REFINED`] grid points until one meets the margin.
fn search(
    plant: &Plant,
    spec: &Specification,
    r: &Requirements,
    warm: &[Controller],
    grid: bool,
) -> Controller {
    let K_cw = r.K_cw;
    let f = |x: &[f64]| objective(plant, spec, r, controller(x, K_cw));
    let score = |x: Vec<f64>| (f(&x), x);
    let mut warm: Vec<(f64, Vec<f64>)> = warm.iter().map(|c| score(parameters(c, K_cw))).collect();
    let mut starts: Vec<(f64, Vec<f64>)> =
        if grid { grid_starts(plant, r) } else { Vec::new() }.into_iter().map(score).collect();
    starts.sort_by(|a, b| a.0.total_cmp(&b.0));
    starts.truncate(REFINED);
    warm.append(&mut starts);
    let mut best = warm
        .iter()
        .min_by(|a, b| a.0.total_cmp(&b.0))
        .map(|(fx, x)| (x.clone(), *fx))
        .expect("a warm start or the grid");
    for (_, x) in &warm {
        if best.1 <= -MARGIN {
            break;
        }
        let refined = minimise(f, x, 0.5, -MARGIN, 1e-3, REFINE_EVALS);
        if refined.1 < best.1 {
            best = refined;
        }
    }
    controller(&best.0, K_cw)
}

/// The grid of the module doc, as parameter vectors.
fn grid_starts(plant: &Plant, r: &Requirements) -> Vec<Vec<f64>> {
    let mut starts = Vec::new();
    for target in [1.2, 1.6] {
        let omega_t = target * r.omega_c;
        for gain in [1.05f64, 3.0] {
            let omega_K = gain * r.K_cw * plant.K_pw();
            for below in [30.0, 100.0] {
                let z1 = omega_t / below;
                let p1 = z1 * omega_t / omega_K;
                let first = [gain.ln(), z1.ln(), p1.ln()];
                starts.push(first.to_vec());
                let second = [(1.0, 0.5), (1.0, 2.0), (3.0, 0.5), (3.0, 2.0)]
                    .map(|(at, ratio)| (at * omega_t, at * omega_t * ratio))
                    .into_iter()
                    .chain([3.0, 8.0].map(|at| (at * omega_t, OMEGA_RANGE.1)));
                for (z2, p2) in second {
                    starts.push([&first[..], &[z2.ln(), p2.ln()]].concat());
                }
            }
        }
    }
    starts
}
