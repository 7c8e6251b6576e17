//! Synthesis of a speed controller `C(s) = K/s · Π (1 + s/z_i)/(1 + s/p_i)`
//! that meets every requirement of the specification in the *sampled* loop
//! (Tustin at `Ts`, the plant held), beyond the thesis's hand design.
//!
//! # Search
//!
//! The objective is the worst margin over the requirement checks of the
//! sampled loop (`report::checks`, [`Bound::margin`]), negated:
//! `(value − bound)/|bound|` for an upper bound, the mirror for a lower one,
//! gains in dB. A controller meets everything when it is `<= 0`, and
//! minimising it centres the design among the bounds. A rise time never
//! reached and a response never settled are graded by how far the response
//! falls short, so the search can climb out of them; an unstable loop scores
//! above every stable one.
//!
//! Parameters, in logarithms: `K = K_cw e^{|a|}` (so `K >= K_cw`, eq. 7.22)
//! and each `z_i`, `p_i` in [`OMEGA_RANGE`] (a pair may come out as a lead,
//! `p_i > z_i`; with `p_i` at the top of the range it is a PI zero, and
//! [`at_search_bound`] names what sits at an edge). The starts are a
//! deterministic grid of 56 around a target crossover `ω_t ∈ {1.2, 1.6} ω_c`
//! and a gain `K ∈ {1.05, 3} K_cw`: a first pair that lowers the crossover
//! from `K K_pw` to `ω_t` and sits `{30, 100}` times below it, alone or with
//! a second pair, a lag or lead of ratio 2 at `{1, 3} ω_t` or a PI zero at
//! `{3, 8} ω_t`. The search scores on a coarser frequency grid
//! (`analysis::screen`); every result is re-analysed in full.
//!
//! Two goals, in turn:
//!
//! 1. *Feasible*: the warm starts and the best four grid points are refined
//!    by Nelder–Mead (`simplex`) until one has a margin of 1 % on every
//!    requirement, or each stalls. This decides whether a `Ts` is feasible
//!    (and drives the search on `Ts` below), and is cheap because it stops
//!    early.
//! 2. *Widest*: at the `Ts` finally chosen, the first feasible design and
//!    the best four grid points are each refined until they stall, and the
//!    best is restarted three times with smaller simplices (steps 0.3, 0.1,
//!    0.03 in the logarithms), as Nelder–Mead stalls on the ridges of a
//!    maximum. The result replaces the first feasible design if its full
//!    analysis gives a wider worst margin. It is the max–min design: at the
//!    largest feasible `Ts` (21 ms for the thesis) the overshoot, the rise
//!    time and `S_p` end with equal margins, 1.85 % (the first feasible
//!    design had 1.60 %, on the rise time); at 10 ms, 23 %.
//!
//! Everything is deterministic. The widest goal costs up to 5 × 150 + 3 ×
//! 300 objective evaluations (each a sampled loop, its frequency scan and
//! its step response) at one `Ts`: the synthesis at the thesis's
//! specification, which also searches `Ts`, takes 2.8 s instead of 2.1 s
//! (`cargo bench -p agv-models --bench control`, release, one shared core).
//!
//! # When the requirements cannot be met
//!
//! The best controller's failing requirements are reported, worst first,
//! and `Ts` is searched downward: halved (with the grid) until synthesis
//! succeeds, then bisected in `ln Ts` between the last failure and the
//! success, each step warm-started from the designs on both sides. A
//! crossover above the Nyquist frequency `π/Ts` is ruled out without a
//! search. Feasibility is assumed to improve as `Ts` shrinks. The Ts found
//! is within a factor `2^{1/16}` (4.4 %) of the largest the search can meet,
//! so its margins are thin by construction: the widest design there has
//! 1.85 %. Its second pair is a PI zero with its pole clamped at the top of
//! the range (`p2 = 1e4` rad/s, which Tustin puts at `z = −0.98`); the
//! report says so.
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
pub const OMEGA_RANGE: (f64, f64) = (1e-4, 1e4);
/// Frequency grid of the search [points per decade]; the final report uses
/// the analysis's 200.
const SCREEN_PER_DECADE: usize = 50;
/// Evaluations per Nelder–Mead refinement, and grid points refined.
const REFINE_EVALS: usize = 150;
const REFINED: usize = 4;
/// Restarts of the widest-margin polish: initial steps (in logarithms), the
/// improvement below which one stalls \[1\], and its evaluations.
const POLISH_STEPS: [f64; 3] = [0.3, 0.1, 0.03];
const POLISH_TOL: f64 = 1e-4;
const POLISH_EVALS: usize = 300;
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
    let (best, failing) = attempt(plant, spec, &requirements, &[], true, Goal::Feasible)?;
    if failing.is_empty() {
        let best = best.map(|first| widest(plant, &requirements, first)).transpose()?;
        return Ok(Synthesis { best, failing, feasible: None });
    }
    let warm: Vec<Controller> = best.iter().map(|r| r.controller.clone()).collect();
    let feasible = largest_feasible(plant, spec, &requirements, warm)?;
    let feasible = feasible.map(|first| widest(plant, &requirements, first)).transpose()?;
    Ok(Synthesis { best, failing, feasible })
}

/// The parameters of `c` at the edge of the search range (module doc), as
/// `("p2", 1e4)`: named as the controller file names them, `z_i` and `p_i`
/// from 1.
pub fn at_search_bound(c: &Controller) -> Vec<(String, f64)> {
    let at_edge =
        |w: f64| [OMEGA_RANGE.0, OMEGA_RANGE.1].iter().any(|b| (w / b - 1.0).abs() < 1e-9);
    let mut out = Vec::new();
    for (i, lag) in c.lags.iter().enumerate() {
        for (name, w) in [("z", lag.z), ("p", lag.p)] {
            if at_edge(w) {
                out.push((format!("{name}{}", i + 1), w));
            }
        }
    }
    out
}

/// The design of widest worst margin at `first.spec.Ts`, from the first
/// feasible one `first` (module doc).
fn widest(
    plant: &Plant,
    requirements: &Requirements,
    first: LoopReport,
) -> Result<LoopReport, String> {
    let warm = [first.controller.clone()];
    let controller = search(plant, &first.spec, requirements, &warm, true, Goal::Widest);
    let report = LoopReport::new(*plant, controller, first.spec)?;
    // The search scores on a coarser grid: the full analysis has the last word.
    let worst = |r: &LoopReport| r.sampled_worst_margin().map_or(f64::NEG_INFINITY, |m| m.0);
    Ok(if worst(&report) >= worst(&first) { report } else { first })
}

/// One synthesis at `spec.Ts`: the best report found and its failures.
fn attempt(
    plant: &Plant,
    spec: &Specification,
    requirements: &Requirements,
    warm: &[Controller],
    grid: bool,
    goal: Goal,
) -> Result<(Option<LoopReport>, Vec<String>), String> {
    let nyquist = std::f64::consts::PI / spec.Ts;
    if requirements.omega_c >= nyquist {
        let reason = format!(
            "crossover: omega_c >= {:.4} rad/s is above the Nyquist frequency pi/Ts = {:.4} rad/s",
            requirements.omega_c, nyquist
        );
        return Ok((None, vec![reason]));
    }
    let controller = search(plant, spec, requirements, warm, grid || warm.is_empty(), goal);
    let report = LoopReport::new(*plant, controller, *spec)?;
    let mut failed: Vec<(f64, &str)> = report
        .sampled_checks()
        .iter()
        .filter(|c| c.passes() == Some(false))
        .map(|c| (c.bound.unwrap().margin(c.value.unwrap()), c.name))
        .collect();
    failed.sort_by(|a, b| a.0.total_cmp(&b.0));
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
        let (best, failing) = attempt(plant, &spec, requirements, warm, grid, Goal::Feasible)?;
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
                return Some(-bound.margin(value));
            }
            // A time never reached: the shortfall of the response, on top of
            // the whole fine phase.
            let Bound::AtMost(b) = bound else { unreachable!() };
            let shortfall = (1.0 - y_max).abs().max(step.final_error().abs());
            Some((t_fine - b) / b + shortfall / spec.alpha)
        })
        .fold(f64::NEG_INFINITY, f64::max)
}

/// What [`search`] stops at.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Goal {
    /// The first design with [`MARGIN`] on every requirement.
    Feasible,
    /// The widest worst margin: every start refined until it stalls, the
    /// best restarted (module doc).
    Widest,
}

/// The starts of the search: `warm` controllers first, then (with `grid`)
/// the deterministic grid (module doc); Nelder–Mead refines the warm starts
/// and the best [`REFINED`] grid points toward `goal`.
fn search(
    plant: &Plant,
    spec: &Specification,
    r: &Requirements,
    warm: &[Controller],
    grid: bool,
    goal: Goal,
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
    let target = if goal == Goal::Feasible { -MARGIN } else { f64::NEG_INFINITY };
    for (_, x) in &warm {
        if best.1 <= target {
            break;
        }
        let refined = minimise(f, x, 0.5, target, 1e-3, REFINE_EVALS);
        if refined.1 < best.1 {
            best = refined;
        }
    }
    if goal == Goal::Widest {
        // Nelder–Mead stalls on the ridges of a maximum; a fresh, smaller
        // simplex at the best point gets it moving again.
        for step in POLISH_STEPS {
            let refined = minimise(f, &best.0, step, target, POLISH_TOL, POLISH_EVALS);
            if refined.1 < best.1 {
                best = refined;
            }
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
