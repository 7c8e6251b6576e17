//! The fastest safe speed along a path (thesis ch. 8, item 3; issue 18):
//! time-optimal path parameterisation by reachability analysis (TOPP-RA)
//! under the inverse model's constraints ([`InverseModel::solve_towing`]).
//!
//! # The problem
//!
//! On a [`Path`] of arc length `s`, the motion is `v = ṡ`, `v̇ = s̈`,
//! `ω = κ ṡ`, `ω̇ = κ s̈ + κ' ṡ²`; with `u = s̈` and `x = ṡ²` the inverse
//! model's forces at a fixed `s` are affine in `(u, x)` (`rows.rs`), so
//! every limit is a half-plane there and each grid point's safe set is a
//! convex polygon (`polygon.rs`). The limits, as `envelope`'s `safe`:
//!
//! - each driving wheel inside its friction circle by the margin (eq. 4.3),
//!   `|f_c| <= (1 − margin) mu_s f_cz`, as an inscribed polygon of
//!   [`Vehicle::sides`] sides (exact for pure traction and pure side force,
//!   `cos(π/K)` of the circle in between: 0.9 % for the default 24 sides,
//!   so a plan at the polygon is within 1 % of the circle);
//! - both wheels loaded (`f_cz >= 0`); the castor in contact is loaded by
//!   the inverse model's switch (`rows.rs`);
//! - the motor torques within [`InverseModel::tau_m_max`] and the motor
//!   speeds within [`Vehicle::speed_max`] (0: none);
//! - gravity on the slope at the path's heading, and the cart's tow.
//!
//! The passes are in `reach.rs`: backward controllable sets, forward greedy
//! `u`, rest to rest; `t` follows exactly for a constant `u` per interval,
//! `Δt = 2 Δs / (ṡ_i + ṡ_{i+1})`.
//!
//! # Choices
//!
//! - The grid is uniform per segment (at most [`Options::ds`]), so every
//!   joint is a grid point; there `κ'` jumps (a clothoid starts), and both
//!   sides' limits apply.
//! - The non-affine parts (vertical friction, transmission friction,
//!   castor penetrations, a cart's rolling friction; see `rows.rs`) are
//!   linearised at a reference profile and the plan repeated with itself
//!   as the reference until its time changes by less than 1e-7 (at most
//!   [`MAX_ITERATIONS`]); the first reference is `ṡ = 1 m/s`, `s̈ = 0`. (Where a steep
//!   clothoid makes the limit curve climb, the discrete profile can
//!   alternate between two equally fast chatters from one repetition to
//!   the next, so the profile itself is not the convergence measure.)
//!   For the exactly affine part the fit does not depend on the reference,
//!   so the second plan repeats the first. The limits are then exact at
//!   every sample (the tests feed the samples back through the inverse
//!   model), but only at the samples: between them they hold to the grid's
//!   order.
//! - No jerk limit yet: `s̈` is piecewise constant (bang-bang), as in the
//!   thesis's trapezoids; an S-curve post-pass is future work.
//! - The bounding box `|s̈| <= 100 m/s²`, `ṡ <= 100 m/s` (`envelope::CAP`)
//!   stands for "unlimited".

mod polygon;
mod reach;
mod rows;
#[cfg(test)]
mod tests;
#[cfg(test)]
mod tests_optimal;

use crate::cart::Cart;
use crate::envelope::CAP;
use crate::environment::Slope;
use crate::inverse::{InverseModel, Solution};
use crate::kinematics::Pose;
use crate::path::Path;
use polygon::Polygon;
pub use rows::Point;

/// How many times the linearisation is repeated at most.
pub const MAX_ITERATIONS: usize = 30;

/// Which driving wheel.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Side {
    Left,
    Right,
}

/// A limit of the plan.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Constraint {
    Friction(Side),
    Lift(Side),
    Castor,
    Torque(Side),
    MotorSpeed(Side),
}

impl Constraint {
    /// A short name for tables: `friction_L`, `castor`, …
    pub fn name(&self) -> String {
        let side = |s: &Side| if *s == Side::Left { "L" } else { "R" };
        match self {
            Self::Friction(s) => format!("friction_{}", side(s)),
            Self::Lift(s) => format!("lift_{}", side(s)),
            Self::Castor => "castor".into(),
            Self::Torque(s) => format!("torque_{}", side(s)),
            Self::MotorSpeed(s) => format!("motor_speed_{}", side(s)),
        }
    }
}

/// The robot with its load case and limits, as the planner asks it.
#[derive(Debug, Clone)]
pub struct Vehicle {
    /// The inverse model with its `mu_s`, `margin` and `tau_m_max`.
    pub model: InverseModel,
    pub slope: Slope,
    pub cart: Option<Cart>,
    /// Motor speed limit [rad/s] at the motor side (0: none).
    pub speed_max: f64,
    /// Sides of the friction polygon (a multiple of 4).
    pub sides: usize,
}

impl Vehicle {
    pub fn new(model: InverseModel, slope: Slope, cart: Option<Cart>) -> Self {
        Self { model, slope, cart, speed_max: 0.0, sides: 24 }
    }

    /// The inverse model's answer at `p` for `(u, x) = (s̈, ṡ²)`.
    pub fn solve(&self, p: &Point, u: f64, x: f64) -> Solution {
        self.model.solve_towing(&p.motion(u, x), &self.slope, p.psi, self.cart.as_ref()).0
    }

    /// How much of each limit the solution `sol` at `p`, `x = ṡ²` uses (1:
    /// at the limit); lift counts 1 when a wheel is unloaded, the castor
    /// when even the one in contact would pull (`f_t3z < -1 N`), else 0.
    pub fn usage(&self, p: &Point, x: f64, sol: &Solution) -> Vec<(Constraint, f64)> {
        let m = &self.model;
        let f = &sol.forces;
        let unloaded = |f_z: f64| if f_z <= 1e-6 { 1.0 } else { 0.0 };
        let mut out = vec![
            (Constraint::Friction(Side::Left), sol.use_L / (1.0 - m.margin)),
            (Constraint::Friction(Side::Right), sol.use_R / (1.0 - m.margin)),
            (Constraint::Lift(Side::Left), unloaded(f.f_c1[2])),
            (Constraint::Lift(Side::Right), unloaded(f.f_c2[2])),
            // The inverse model switches on the rigid contacts' load, so
            // near the switch the load with the penetrations can be a
            // fraction of a newton negative (0.24 N seen with a cart).
            (Constraint::Castor, if f.f_t3z < -1.0 { 1.0 } else { 0.0 }),
        ];
        if m.tau_m_max > 0.0 {
            out.push((Constraint::Torque(Side::Left), sol.tau_mL.abs() / m.tau_m_max));
            out.push((Constraint::Torque(Side::Right), sol.tau_mR.abs() / m.tau_m_max));
        }
        if self.speed_max > 0.0 {
            let v = x.max(0.0).sqrt();
            for (side, sign) in [(Side::Left, -1.0), (Side::Right, 1.0)] {
                let speed = m.n * v * (1.0 + sign * m.b1 * p.kappa).abs() / m.R;
                out.push((Constraint::MotorSpeed(side), speed / self.speed_max));
            }
        }
        out
    }
}

/// Grid options.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Options {
    /// Largest grid step \[m\].
    pub ds: f64,
}

impl Default for Options {
    fn default() -> Self {
        Self { ds: 0.01 }
    }
}

/// One sample of a plan.
#[derive(Debug, Clone, Copy)]
pub struct Sample {
    pub s: f64,
    pub t: f64,
    pub v: f64,
    pub v_dot: f64,
    pub omega: f64,
    pub omega_dot: f64,
    pub pose: Pose,
    pub kappa: f64,
    /// The largest safe speed at this `s` alone (the limit curve) [m/s].
    pub v_limit: f64,
    /// The inverse model at the sample (after the joint, at a joint).
    pub solution: Solution,
    /// The limit used most, and how much of it.
    pub active: Constraint,
    pub ratio: f64,
}

/// A plan: the samples and the traversal time.
#[derive(Debug, Clone)]
pub struct Plan {
    pub samples: Vec<Sample>,
    pub time: f64,
    /// Repetitions of the linearisation, and the last relative change of
    /// the traversal time.
    pub iterations: usize,
    pub change: f64,
    /// The grid points (with both sides of each joint).
    pub points: Vec<Vec<Point>>,
}

impl Plan {
    /// Stretches `(s_start, s_end, constraint)` of one active limit.
    pub fn stretches(&self) -> Vec<(f64, f64, Constraint)> {
        let mut out: Vec<(f64, f64, Constraint)> = Vec::new();
        for w in self.samples.windows(2) {
            match out.last_mut() {
                Some(last) if last.2 == w[0].active => last.1 = w[1].s,
                _ => out.push((w[0].s, w[1].s, w[0].active)),
            }
        }
        out
    }
}

/// The grid: per segment uniform with steps of at most `ds`; at a joint
/// the points of both sides (`κ'` before and after).
fn grid(path: &Path, ds: f64) -> Vec<Vec<Point>> {
    let point = |s: f64, kappa_prime: f64| Point {
        s,
        kappa: path.kappa(s),
        kappa_prime,
        psi: path.pose(s).psi,
    };
    let mut out: Vec<Vec<Point>> = Vec::new();
    let mut s0 = 0.0;
    for seg in path.segments() {
        let k_prime = (seg.kappa1 - seg.kappa0) / seg.length;
        let n = (seg.length / ds).ceil().max(1.0) as usize;
        for k in 0..n {
            let s = s0 + seg.length * k as f64 / n as f64;
            match out.last_mut() {
                Some(joint) if k == 0 => joint.push(point(s, k_prime)),
                _ => out.push(vec![point(s, k_prime)]),
            }
        }
        s0 += seg.length;
        out.push(vec![point(s0, k_prime)]);
    }
    out
}

/// The time-optimal plan of `path` for `vehicle`, rest to rest (module
/// doc). Fails where no safe motion gets through, naming the limit and
/// where.
pub fn plan(path: &Path, vehicle: &Vehicle, options: &Options) -> Result<Plan, String> {
    crate::positive("ds", options.ds)?;
    crate::require(
        vehicle.sides >= 4 && vehicle.sides.is_multiple_of(4),
        "sides",
        vehicle.sides as f64,
        "a multiple of 4",
    )?;
    vehicle.model.validate()?;
    let points = grid(path, options.ds);
    let s: Vec<f64> = points.iter().map(|p| p[0].s).collect();
    let mut reference = vec![(0.0, 1.0); points.len()];
    let (mut rows, mut spare) = (Vec::new(), Vec::new());
    let (mut iterations, mut change, mut last_time) = (0, f64::INFINITY, f64::INFINITY);
    let mut polygons = Vec::with_capacity(points.len());
    while iterations < MAX_ITERATIONS && change > 1e-7 {
        iterations += 1;
        polygons.clear();
        for (ps, &(u_r, x_r)) in points.iter().zip(&reference) {
            rows.clear();
            for p in ps {
                rows::rows(vehicle, p, u_r, x_r, &mut rows);
            }
            let mut poly = Polygon::bounding(CAP, CAP * CAP);
            for (h, _) in &rows {
                poly.cut(h, &mut spare);
            }
            polygons.push(poly);
        }
        let sets =
            reach::backward(&polygons, &s).map_err(|i| blocked(vehicle, &points[i], path))?;
        let profile = reach::forward(&polygons, &sets, &s)
            .ok_or_else(|| blocked(vehicle, &points[0], path))?;
        let time = traversal_time(&s, &profile);
        change = (time - last_time).abs() / time;
        last_time = time;
        reference = profile;
    }
    let mut samples = Vec::with_capacity(points.len());
    let mut t = 0.0;
    for (i, (ps, &(u, x))) in points.iter().zip(&reference).enumerate() {
        if i > 0 {
            t += traversal_time(&s[i - 1..=i], &reference[i - 1..=i]);
        }
        let p = ps.last().expect("a grid point has a side");
        let solution = vehicle.solve(p, u, x);
        let motion = p.motion(u, x);
        let (active, ratio) = vehicle
            .usage(p, x, &solution)
            .into_iter()
            .fold((Constraint::Castor, f64::NEG_INFINITY), |a, b| if b.1 > a.1 { b } else { a });
        samples.push(Sample {
            s: p.s,
            t,
            v: motion.v,
            v_dot: motion.v_dot,
            omega: motion.omega,
            omega_dot: motion.omega_dot,
            pose: path.pose(p.s),
            kappa: p.kappa,
            v_limit: polygons[i].x_range().map_or(0.0, |r| r.1.sqrt()),
            solution,
            active,
            ratio,
        });
    }
    let time = traversal_time(&s, &reference);
    Ok(Plan { samples, time, iterations, change, points })
}

/// The time to run `profile` `(u_i, x_i)` over the grid `s`, exact for a
/// constant `u` per interval: `Δt = 2 Δs / (ṡ_i + ṡ_{i+1})`.
fn traversal_time(s: &[f64], profile: &[(f64, f64)]) -> f64 {
    (1..s.len())
        .map(|i| 2.0 * (s[i] - s[i - 1]) / (profile[i - 1].1.sqrt() + profile[i].1.sqrt()))
        .sum()
}

/// Why no safe motion passes `points`: the limits broken at rest there,
/// or, when rest is safe, the tightest one.
fn blocked(vehicle: &Vehicle, points: &[Point], path: &Path) -> String {
    let p = &points[0];
    let at = format!("s = {:.3} m (segment {})", p.s, path.segment_at(p.s));
    let usage = vehicle.usage(p, 0.0, &vehicle.solve(p, 0.0, 0.0));
    let broken: Vec<String> = usage
        .iter()
        .filter(|(_, r)| *r > 1.0 - 1e-12)
        .map(|(c, r)| {
            if matches!(c, Constraint::Lift(_) | Constraint::Castor) {
                format!("{} (unloaded)", c.name())
            } else {
                format!("{} at {:.3} of its limit", c.name(), r)
            }
        })
        .collect();
    if broken.is_empty() {
        let (c, r) = usage.iter().fold((Constraint::Castor, f64::NEG_INFINITY), |a, b| {
            if b.1 > a.1 {
                *b
            } else {
                a
            }
        });
        format!("no safe speed profile passes {at}: rest is safe there, the tightest limit is {} at {r:.3}", c.name())
    } else {
        format!("unsafe even at rest at {at}: {}", broken.join(", "))
    }
}
