//! Time responses of a loop to a step or a ramp, and the figures read on
//! them: overshoot, rise times, settling time, tracking error (thesis ch.
//! 7.3–7.4, tables 7.2–7.3).
//!
//! # Exact between its points
//!
//! A response is a sequence of points `(t, r, y)`. Over its first part (the
//! *fine* phase) each point also keeps the state `z` of an autonomous linear
//! system `z' = M z` that holds the loop and its reference (`r' = ρ`, `ρ' =
//! 0`: a step is `r = 1, ρ = 0`, a ramp `r = 0, ρ = R0`), so that
//!
//! ```text
//! y(t_i + τ) = c_y e^{M τ} z_i,     r(t_i + τ) = c_r e^{M τ} z_i
//! ```
//!
//! is exact anywhere between two points. Crossing times and the peak are
//! found on the grid and refined with this formula: a root of `y − level`,
//! and a root of the slope `y' = c_y M e^{M τ} z_i` for the peak
//! (`bracket`).
//!
//! # The tail
//!
//! The lag pairs of eq. 7.30 leave closed-loop poles near their zeros, at
//! 0.004 and 0.0004 rad/s: a tail of a few hundredths of a percent that
//! creeps for hours. After the fine phase the loop's own recurrence carries
//! the response on with a stride that doubles every 32 steps, to ten time
//! constants of the slowest pole (at most [`T_MAX`]). Tail points carry no
//! state and are joined linearly; by then only modes much slower than the
//! stride are left. The overshoot and settling time see the
//! tail, so a creep out of the band after the fine phase is not missed.

// M is the standard symbol of the augmented system.
#![allow(non_snake_case)]

use nalgebra::{DMatrix, DVector, RowDVector};
use serde::{Deserialize, Serialize};

use super::bracket::root;

/// Steps per stride in the tail before the stride doubles.
pub(crate) const TAIL_STEPS: usize = 32;
/// Longest response \[s\].
pub const T_MAX: f64 = 1e6;

/// The reference a response follows.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Reference {
    /// Unit step at `t = 0` [rad/s].
    Step,
    /// Ramp `r = R0 t`, `R0` [rad/s²].
    Ramp(f64),
}

impl Reference {
    /// Initial `(r, ρ)` of the reference generator `r' = ρ, ρ' = 0`.
    pub(crate) fn generator(&self) -> (f64, f64) {
        match *self {
            Reference::Step => (1.0, 0.0),
            Reference::Ramp(R0) => (0.0, R0),
        }
    }
}

/// One point of a response.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Point {
    /// Time `t` \[s\].
    pub t: f64,
    /// Reference `r` [rad/s].
    pub r: f64,
    /// Output, the motor speed `y` [rad/s].
    pub y: f64,
}

/// A response (module doc).
#[derive(Debug, Clone)]
pub struct Response {
    points: Vec<Point>,
    /// Indices of the controller's sample instants (empty in continuous time).
    samples: Vec<usize>,
    M: DMatrix<f64>,
    /// Output and reference rows, stored as columns for `dot`.
    c_y: DVector<f64>,
    c_r: DVector<f64>,
    /// States of the fine points, `M.nrows()` numbers each.
    states: Vec<f64>,
}

/// Figures of a step response (final value 1: the loop is type 1).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct StepFigures {
    /// Overshoot `ŝ = max y − 1` \[%\] (0 if `y` never exceeds 1).
    pub overshoot_pct: f64,
    /// Time of the peak \[s\].
    pub t_peak: f64,
    /// First times `y` reaches 0.1, 0.9 and 1 \[s\].
    pub t_10: Option<f64>,
    pub t_90: Option<f64>,
    pub t_100: Option<f64>,
    /// Settling time \[s\]: after it `|y − 1| <= α` up to the end of the
    /// response (`None`: still outside at the end).
    pub t_s: Option<f64>,
}

impl StepFigures {
    /// Rise time from 10 % to 90 % \[s\].
    pub fn t_r_10_90(&self) -> Option<f64> {
        Some(self.t_90? - self.t_10?)
    }
}

impl Response {
    /// An empty response of the augmented system `M` with output rows `c_y`
    /// and `c_r`.
    pub(crate) fn new(M: DMatrix<f64>, c_y: RowDVector<f64>, c_r: RowDVector<f64>) -> Self {
        let (c_y, c_r) = (c_y.transpose(), c_r.transpose());
        Self { points: Vec::new(), samples: Vec::new(), M, c_y, c_r, states: Vec::new() }
    }

    /// Appends a fine point with its state. Only before any tail point.
    pub(crate) fn push_state(&mut self, t: f64, z: &DVector<f64>) {
        debug_assert_eq!(self.states.len(), self.points.len() * z.len());
        let (r, y) = (self.c_r.dot(z), self.c_y.dot(z));
        self.points.push(Point { t, r, y });
        self.states.extend_from_slice(z.as_slice());
    }

    /// Appends a tail point.
    pub(crate) fn push_point(&mut self, point: Point) {
        self.points.push(point);
    }

    /// Marks the last point as a sample instant.
    pub(crate) fn mark_sample(&mut self) {
        self.samples.push(self.points.len() - 1);
    }

    /// Marks the points from index `first` on as sample instants.
    pub(crate) fn mark_samples_from(&mut self, first: usize) {
        self.samples.extend(first..self.points.len());
    }

    /// The points, for plots.
    pub fn points(&self) -> &[Point] {
        &self.points
    }

    /// The points at the controller's sample instants (none in continuous
    /// time).
    pub fn sample_points(&self) -> impl Iterator<Item = &Point> {
        self.samples.iter().map(|&i| &self.points[i])
    }

    /// End of the fine phase \[s\].
    pub fn t_fine(&self) -> f64 {
        self.points[self.fine_points() - 1].t
    }

    /// End of the response \[s\].
    pub fn t_end(&self) -> f64 {
        self.points.last().map_or(0.0, |p| p.t)
    }

    fn fine_points(&self) -> usize {
        self.states.len() / self.M.nrows()
    }

    /// Whether interval `i` (from point `i` to `i + 1`) is exact.
    fn exact(&self, i: usize) -> bool {
        i + 1 < self.fine_points()
    }

    /// The state `e^{M τ} z_i`, `τ = t − t_i`, at `t` in the exact interval
    /// `i`: the exponential's Taylor series applied to `z_i`. The grid step is
    /// at most one radian of the fastest mode, so it converges to rounding in
    /// some twenty terms and costs a few products where `Matrix::exp` would
    /// cost a factorisation and squarings; `Matrix::exp` if it does not.
    fn state_in(&self, i: usize, t: f64) -> DVector<f64> {
        let n = self.M.nrows();
        let z = DVector::from_column_slice(&self.states[i * n..(i + 1) * n]);
        let tau = t - self.points[i].t;
        let (mut term, mut sum) = (z.clone(), z.clone());
        for k in 1..=60 {
            term = &self.M * term * (tau / k as f64);
            sum += &term;
            if term.amax() <= f64::EPSILON * 1e-2 * sum.amax() {
                return sum;
            }
        }
        (&self.M * tau).exp() * z
    }

    /// Slope `y'` at `t` in the exact interval `i`.
    fn slope_in(&self, i: usize, t: f64) -> f64 {
        self.c_y.dot(&(&self.M * self.state_in(i, t)))
    }

    /// `(r, y)` at time `t` in interval `i` (`t_i <= t <= t_{i+1}`).
    fn value_in(&self, i: usize, t: f64) -> (f64, f64) {
        let (a, b) = (self.points[i], self.points[(i + 1).min(self.points.len() - 1)]);
        if self.exact(i) {
            let z = self.state_in(i, t);
            (self.c_r.dot(&z), self.c_y.dot(&z))
        } else if b.t > a.t {
            let s = (t - a.t) / (b.t - a.t);
            (a.r + s * (b.r - a.r), a.y + s * (b.y - a.y))
        } else {
            (a.r, a.y)
        }
    }

    /// `(r, y)` at time `t` \[s\] within the response.
    pub fn value_at(&self, t: f64) -> Result<(f64, f64), String> {
        let (t0, t1) = (self.points[0].t, self.t_end());
        crate::require(t >= t0 && t <= t1, "t", t, &format!("within [{t0}, {t1}] s"))?;
        let i = self.points.partition_point(|p| p.t <= t).saturating_sub(1);
        Ok(self.value_in(i, t))
    }

    /// Tracking error `r − y` [rad/s] at `t` \[s\].
    pub fn error_at(&self, t: f64) -> Result<f64, String> {
        let (r, y) = self.value_at(t)?;
        Ok(r - y)
    }

    /// Tracking error at the end of the response [rad/s].
    pub fn final_error(&self) -> f64 {
        self.points.last().map_or(0.0, |p| p.r - p.y)
    }

    /// The first time `y` reaches `level` from below, refined.
    fn first_reach(&self, level: f64) -> Option<f64> {
        let i = self.points.windows(2).position(|w| w[0].y < level && w[1].y >= level)?;
        let (a, b) = (self.points[i].t, self.points[i + 1].t);
        Some(root(|t| self.value_in(i, t).1 - level, a, b, 1e-12 * b.max(1.0)))
    }

    /// `(t, y)` of the highest point: the grid maximum, refined where the
    /// slope changes sign in an exact interval next to it (a tail maximum
    /// is a grid point).
    fn peak(&self) -> (f64, f64) {
        let (i, _) = self.points.iter().enumerate().fold((0, f64::NEG_INFINITY), |best, (i, p)| {
            if p.y > best.1 {
                (i, p.y)
            } else {
                best
            }
        });
        let mut best = (self.points[i].t, self.points[i].y);
        for j in [i.saturating_sub(1), i] {
            if !self.exact(j) {
                continue;
            }
            let (a, b) = (self.points[j].t, self.points[j + 1].t);
            if self.slope_in(j, a) > 0.0 && self.slope_in(j, b) < 0.0 {
                let t = root(|t| self.slope_in(j, t), a, b, 1e-12 * b.max(1.0));
                let y = self.value_in(j, t).1;
                if y > best.1 {
                    best = (t, y);
                }
            }
        }
        best
    }

    /// Step figures with the settling band `alpha` \[1\].
    pub fn step_figures(&self, alpha: f64) -> StepFigures {
        let (t_peak, y_peak) = self.peak();
        let outside = |p: &Point| (p.y - 1.0).abs() > alpha;
        let t_s = match self.points.iter().rposition(outside) {
            Some(last) if last + 1 == self.points.len() => None,
            Some(last) => {
                let (a, b) = (self.points[last].t, self.points[last + 1].t);
                let f = |t: f64| (self.value_in(last, t).1 - 1.0).abs() - alpha;
                Some(root(f, a, b, 1e-12 * b.max(1.0)))
            }
            None => Some(0.0),
        };
        StepFigures {
            overshoot_pct: 100.0 * (y_peak - 1.0).max(0.0),
            t_peak,
            t_10: self.first_reach(0.1),
            t_90: self.first_reach(0.9),
            t_100: self.first_reach(1.0),
            t_s,
        }
    }

    /// Continues the response from state `z` at `t` with the recurrence `z ←
    /// P z` of one step `dt`, the stride doubling every [`TAIL_STEPS`] steps,
    /// until `t_end`; `(y, r) = (c_y z, c_r z)` from `outputs = (c_y, c_r)`.
    pub(crate) fn push_tail(
        &mut self,
        mut P: DMatrix<f64>,
        mut z: DVector<f64>,
        mut t: f64,
        mut dt: f64,
        outputs: (&RowDVector<f64>, &RowDVector<f64>),
        t_end: f64,
    ) {
        let end = t_end.min(T_MAX);
        let (c_y, c_r) = (outputs.0.transpose(), outputs.1.transpose());
        while t < end {
            for _ in 0..TAIL_STEPS {
                z = &P * z;
                t += dt;
                let (r, y) = (c_r.dot(&z), c_y.dot(&z));
                self.push_point(Point { t, r, y });
                if t >= end {
                    return;
                }
            }
            P = &P * &P;
            dt *= 2.0;
        }
    }
}

/// End of a response's tail \[s\]: ten time constants of the slowest decay
/// rate `sigma_min` [1/s] past `t_fine`, or just `t_fine` when the loop does
/// not decay (unstable or marginal).
pub(crate) fn tail_end(t_fine: f64, sigma_min: f64) -> f64 {
    if sigma_min > 0.0 {
        (t_fine + 10.0 / sigma_min).min(T_MAX)
    } else {
        t_fine
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::assert_close;

    /// Second-order prototype `ω_n²/(s² + 2ζω_n s + ω_n²)` driven by the
    /// reference generator: state `[x, x', r, ρ]`.
    fn prototype(zeta: f64, wn: f64, reference: Reference, h: f64, n: usize) -> Response {
        let M = DMatrix::from_row_slice(
            4,
            4,
            &[
                0.0,
                1.0,
                0.0,
                0.0, //
                -wn * wn,
                -2.0 * zeta * wn,
                wn * wn,
                0.0, //
                0.0,
                0.0,
                0.0,
                1.0, //
                0.0,
                0.0,
                0.0,
                0.0,
            ],
        );
        let c_y = RowDVector::from_row_slice(&[1.0, 0.0, 0.0, 0.0]);
        let c_r = RowDVector::from_row_slice(&[0.0, 0.0, 1.0, 0.0]);
        let mut response = Response::new(M.clone(), c_y.clone(), c_r.clone());
        let (r0, rho) = reference.generator();
        let mut z = DVector::from_column_slice(&[0.0, 0.0, r0, rho]);
        let E = (&M * h).exp();
        for i in 0..=n {
            response.push_state(i as f64 * h, &z);
            if i < n {
                z = &E * z;
            }
        }
        let t = n as f64 * h;
        response.push_tail(E, z, t, h, (&c_y, &c_r), tail_end(t, zeta * wn));
        response
    }

    #[test]
    fn step_figures_of_the_second_order_prototype_are_analytic() {
        let (zeta, wn) = (0.3, 10.0);
        // A coarse grid: the figures come from the refinement, not the grid.
        let f = prototype(zeta, wn, Reference::Step, 0.02, 100).step_figures(0.02);
        let wd = wn * (1.0 - zeta * zeta).sqrt();
        let phi = zeta.acos();
        assert_close(f.t_peak, std::f64::consts::PI / wd, 1e-9);
        let overshoot = 100.0 * (-zeta * std::f64::consts::PI / (1.0 - zeta * zeta).sqrt()).exp();
        assert_close(f.overshoot_pct, overshoot, 1e-9);
        assert_close(f.t_100.unwrap(), (std::f64::consts::PI - phi) / wd, 1e-9);
        // y(t) = 1 − e^{−ζω_n t} sin(ω_d t + φ)/sqrt(1 − ζ²), checked at the crossings.
        let y = |t: f64| 1.0 - (-zeta * wn * t).exp() * (wd * t + phi).sin() / phi.sin();
        assert_close(y(f.t_10.unwrap()), 0.1, 1e-9);
        assert_close(y(f.t_90.unwrap()), 0.9, 1e-9);
        let ts = f.t_s.unwrap();
        assert_close((y(ts) - 1.0).abs(), 0.02, 1e-9);
        // Nothing later leaves the band: the envelope at t_s is above 0.02.
        assert!((-zeta * wn * ts).exp() / phi.sin() > 0.02);
        assert!((1..2000).all(|k| (y(ts + k as f64 * 1e-3) - 1.0).abs() <= 0.02 + 1e-12));
    }

    #[test]
    fn ramp_error_of_the_prototype_is_2_zeta_over_omega_n() {
        // Type 1 loop ω_n²/(s(s + 2ζω_n)): K_v = ω_n/(2ζ), e_ss = R0 2ζ/ω_n.
        let (zeta, wn, R0) = (0.7, 20.0, 250.0);
        let r = prototype(zeta, wn, Reference::Ramp(R0), 1e-3, 1000);
        assert_close(r.final_error(), R0 * 2.0 * zeta / wn, 1e-9);
        assert!(r.t_end() > 10.0 / (zeta * wn));
        let (ref_1, _) = r.value_at(0.5).unwrap();
        assert_close(ref_1, R0 * 0.5, 1e-12);
        // The tail joins points linearly; the ramp is linear, so still exact.
        let t = r.t_fine() + 0.3;
        let (rt, yt) = r.value_at(t).unwrap();
        assert_close(rt, R0 * t, 1e-9);
        assert_close(rt - yt, R0 * 2.0 * zeta / wn, 1e-6);
        assert!(r.value_at(-1.0).unwrap_err().starts_with("t "));
    }

    #[test]
    fn overdamped_response_never_reaches_one() {
        let f = prototype(2.0, 10.0, Reference::Step, 0.01, 200).step_figures(0.02);
        assert_eq!(f.t_100, None);
        assert_eq!(f.overshoot_pct, 0.0);
        assert!(f.t_s.is_some() && f.t_r_10_90().is_some());
        // Undamped: no tail, and it never settles.
        let f = prototype(0.0, 10.0, Reference::Step, 0.01, 500).step_figures(0.02);
        assert_eq!(f.t_s, None);
        assert_close(f.overshoot_pct, 100.0, 1e-6);
    }
}
