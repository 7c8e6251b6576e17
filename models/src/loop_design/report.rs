//! A controller's figures, continuous and sampled side by side, each against
//! its requirement with pass or fail and the margin to it (thesis tables
//! 7.2–7.3 with eq. 7.22–7.28's bounds), plus the data for the plots:
//! Bode/Nichols points of both loop functions, the `S_p` and `T_p` loci,
//! step and ramp responses.
//!
//! A figure's margin is its slack relative to the bound, `(b − v)/|b|` under
//! an upper bound `b` and `(v − b)/|b|` over a lower one: `0` on the bound,
//! `> 0` met, and comparable across figures, so the worst one says how close
//! a design is to failing (the synthesis maximises it). Gains and peaks are
//! read in dB, as the thesis states their bounds.
//!
//! The sampled loop is the controller discretised by Tustin at the
//! specification's `Ts` around the held plant ([`SampledLoop`]). The
//! requirement on the rise time reads the definition [`Specification::rise`]
//! names; the other rise time, the overshoot at the samples and the ramp
//! error after 1 s are shown for information.

// GM, PM, S_p, T_p keep the thesis's symbols.
#![allow(non_snake_case)]

use std::fmt::Write;

use serde::{Deserialize, Serialize};

use super::analysis::{analyse, LoopAnalysis, LoopFigures, RAMP_CHECK_TIME};
use super::continuous::ContinuousLoop;
use super::frequency::dB;
use super::nichols::{locus, Locus, NicholsPoint};
use super::plant::Plant;
use super::plant_model::PlantModel;
use super::requirements::{Requirements, RiseTime, Specification};
use super::sampled::SampledLoop;
use crate::speed_controller::Controller;

/// What a requirement asks of a figure.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum Bound {
    AtMost(f64),
    AtLeast(f64),
    /// Strictly positive (stability).
    Positive,
}

/// Tolerance of [`Bound::passes`]: a figure on its bound up to rounding
/// passes (eq. 7.30's `K = K_cw` gives `e_ss = ē` exactly).
const ROUNDING: f64 = 1e-9;

impl Bound {
    /// Whether `value` meets the bound, to a relative 1e-9 (rounding).
    pub fn passes(&self, value: f64) -> bool {
        self.margin(value) >= -ROUNDING
    }

    /// The relative slack of `value` to the bound: `(b − value)/|b|` for
    /// `AtMost(b)`, `(value − b)/|b|` for `AtLeast(b)` (in the figure's unit,
    /// so dB for gains). `0` is on the bound, `> 0` met, `< 0` missed by that
    /// fraction of the bound. `Positive` has no scale: `+∞` when met, `value
    /// − 1` when not.
    pub fn margin(&self, value: f64) -> f64 {
        match *self {
            Bound::AtMost(b) => (b - value) / b.abs(),
            Bound::AtLeast(b) => (value - b) / b.abs(),
            Bound::Positive if value > 0.0 => f64::INFINITY,
            Bound::Positive => value - 1.0,
        }
    }
}

/// One figure of a loop and its requirement.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Check {
    /// What the figure is.
    pub name: &'static str,
    /// Unit of `value` and of the bound.
    pub unit: &'static str,
    /// The requirement (`None`: shown for information).
    pub bound: Option<Bound>,
    /// The figure (`+∞` for a time never reached; `None`: not defined for
    /// this loop).
    pub value: Option<f64>,
}

impl Check {
    /// `Some(pass)` for a bounded, defined figure.
    pub fn passes(&self) -> Option<bool> {
        Some(self.bound?.passes(self.value?))
    }

    /// The relative margin to the requirement ([`Bound::margin`]) of a
    /// bounded, defined figure; `None` for stability, which has no scale.
    pub fn margin(&self) -> Option<f64> {
        match self.bound? {
            Bound::Positive => None,
            bound => Some(bound.margin(self.value?)),
        }
    }
}

/// The smallest margin of `checks` and its figure (`None`: no figure has a
/// margin, as for an unstable loop).
pub fn worst_margin(checks: &[Check]) -> Option<(f64, &'static str)> {
    checks.iter().filter_map(|c| Some((c.margin()?, c.name))).min_by(|a, b| a.0.total_cmp(&b.0))
}

/// The figures of `f` as checks against `requirements` and `spec`. An
/// unstable loop's margins, peaks and step figures mean nothing (its
/// response grows without bound): only its decay rate is given, so no
/// other figure can pass.
pub fn checks(f: &LoopFigures, requirements: &Requirements, spec: &Specification) -> Vec<Check> {
    let mut checks = all_checks(f, requirements, spec);
    if f.decay_rate <= 0.0 {
        checks.iter_mut().skip(1).for_each(|c| c.value = None);
    }
    checks
}

/// Every figure of `f`, the decay rate first.
fn all_checks(f: &LoopFigures, requirements: &Requirements, spec: &Specification) -> Vec<Check> {
    let r = requirements;
    let never = |t: Option<f64>| Some(t.unwrap_or(f64::INFINITY));
    let rise = |definition| (spec.rise == definition).then_some(Bound::AtMost(spec.t_r));
    let check = |name, unit, bound, value| Check { name, unit, bound, value };
    vec![
        check("slowest closed-loop decay rate", "1/s", Some(Bound::Positive), Some(f.decay_rate)),
        check(
            "overshoot",
            "%",
            Some(Bound::AtMost(spec.overshoot_pct)),
            Some(f.step.overshoot_pct),
        ),
        check("overshoot at the samples", "%", None, f.overshoot_samples_pct),
        check("rise time 0-100 %", "s", rise(RiseTime::ZeroToHundred), never(f.step.t_100)),
        check("rise time 10-90 %", "s", rise(RiseTime::TenToNinety), never(f.step.t_r_10_90())),
        check("settling time", "s", Some(Bound::AtMost(spec.t_s)), never(f.step.t_s)),
        check("ramp error after 1 s", "rad/s", None, f.ramp_error_1s),
        check("steady ramp error", "rad/s", Some(Bound::AtMost(spec.e_bar)), Some(f.ramp_error_ss)),
        check(
            "crossover",
            "rad/s",
            Some(Bound::AtLeast(r.omega_c)),
            Some(f.frequency.omega_c.unwrap_or(0.0)),
        ),
        check("gain margin", "dB", Some(Bound::AtLeast(dB(r.GM))), Some(dB(f.frequency.GM))),
        check("phase margin", "deg", Some(Bound::AtLeast(r.PM_deg)), Some(f.frequency.PM_deg)),
        check("S peak", "dB", Some(Bound::AtMost(dB(r.S_p))), Some(dB(f.frequency.S_p))),
        check("T peak", "dB", Some(Bound::AtMost(dB(r.T_p))), Some(dB(f.frequency.T_p))),
    ]
}

/// A controller analysed in continuous time and sampled at `spec.Ts`, on
/// eq. 7.18's plant unless told otherwise.
#[derive(Debug, Clone)]
pub struct LoopReport<P = Plant> {
    pub plant: P,
    pub controller: Controller,
    pub spec: Specification,
    pub requirements: Requirements,
    pub continuous: LoopAnalysis,
    pub sampled: LoopAnalysis,
}

impl<P: PlantModel> LoopReport<P> {
    /// Analyses `controller` on `plant` against `spec`; the error names a bad
    /// parameter.
    pub fn new(plant: P, controller: Controller, spec: Specification) -> Result<Self, String> {
        let requirements = Requirements::new(&spec, &plant)?;
        let continuous = analyse(&ContinuousLoop::new(plant.clone(), controller.clone())?, &spec)?;
        let sampled =
            analyse(&SampledLoop::tustin(plant.clone(), controller.clone(), spec.Ts)?, &spec)?;
        Ok(Self { plant, controller, spec, requirements, continuous, sampled })
    }

    /// Checks of the continuous loop.
    pub fn continuous_checks(&self) -> Vec<Check> {
        checks(&self.continuous.figures, &self.requirements, &self.spec)
    }

    /// Checks of the sampled loop.
    pub fn sampled_checks(&self) -> Vec<Check> {
        checks(&self.sampled.figures, &self.requirements, &self.spec)
    }

    /// Names of the requirements the sampled loop fails.
    pub fn sampled_failures(&self) -> Vec<&'static str> {
        self.sampled_checks().iter().filter(|c| c.passes() == Some(false)).map(|c| c.name).collect()
    }

    /// The sampled loop's smallest margin and its figure.
    pub fn sampled_worst_margin(&self) -> Option<(f64, &'static str)> {
        worst_margin(&self.sampled_checks())
    }

    /// The requirement loci on the Nichols plane: `|S| = S_p`, `|T| = T_p`
    /// (`points` points each).
    pub fn loci(&self, points: usize) -> Result<[Vec<NicholsPoint>; 2], String> {
        let r = &self.requirements;
        Ok([locus(Locus::Sensitivity, r.S_p, points)?, locus(Locus::Complementary, r.T_p, points)?])
    }

    /// The side-by-side table in Markdown, each figure with its margin
    /// ([`Check::margin`]), and the worst margin of each loop.
    pub fn table(&self) -> String {
        let mut out = String::new();
        let s = &self.spec;
        let _ = writeln!(
            out,
            "| figure | requirement | continuous | | margin | sampled, Tustin at Ts = {} s | | margin |",
            s.Ts
        );
        let _ = writeln!(out, "|---|---|---|---|---|---|---|---|");
        let (continuous, sampled) = (self.continuous_checks(), self.sampled_checks());
        for (c, d) in continuous.iter().zip(&sampled) {
            let bound = match c.bound {
                Some(Bound::AtMost(b)) => format!("<= {} {}", number(b), c.unit),
                Some(Bound::AtLeast(b)) => format!(">= {} {}", number(b), c.unit),
                Some(Bound::Positive) => "> 0 (stable)".to_string(),
                None => "-".to_string(),
            };
            let value = |k: &Check| {
                k.value.map_or("-".to_string(), |v| format!("{} {}", number(v), k.unit))
            };
            let mark = |k: &Check| match k.passes() {
                Some(true) => "pass",
                Some(false) => "FAIL",
                None => "",
            };
            let margin = |k: &Check| k.margin().map_or(String::new(), percent);
            let _ = writeln!(
                out,
                "| {} | {} | {} | {} | {} | {} | {} | {} |",
                c.name,
                bound,
                value(c),
                mark(c),
                margin(c),
                value(d),
                mark(d),
                margin(d)
            );
        }
        let _ = writeln!(out, "\nRamp of {} rad/s^2; error read at {RAMP_CHECK_TIME} s.", s.R0);
        let worst = |checks: &[Check]| {
            worst_margin(checks).map_or("none (unstable)".to_string(), |(m, name)| {
                format!("{} ({name})", percent(m))
            })
        };
        let _ = writeln!(
            out,
            "Margin: the slack to the requirement relative to it, (limit - value)/limit for an \
             upper bound and (value - limit)/limit for a lower one (gains in dB); 0 is on the \
             bound. Worst margin: continuous {}, sampled {}.",
            worst(&continuous),
            worst(&sampled)
        );
        out
    }
}

/// A margin as a signed percentage.
fn percent(m: f64) -> String {
    if m.is_infinite() {
        return number(m);
    }
    format!("{:+.2} %", 100.0 * m)
}

/// Four significant digits, `inf` for infinity.
fn number(x: f64) -> String {
    if x.is_infinite() {
        return if x > 0.0 { "inf".into() } else { "-inf".into() };
    }
    if x == 0.0 || !x.is_finite() {
        return format!("{x}");
    }
    let digits = (3 - x.abs().log10().floor() as i32).max(0) as usize;
    format!("{x:.digits$}")
}
