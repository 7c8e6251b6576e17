//! The Bogacki–Shampine 3(2) pair with step-size control, on fixed-size
//! vectors: the forward model's integrator.
//!
//! # Why this method
//!
//! At the 1 ms communication steps of the closed loop the internal step is
//! bound by stability, not accuracy (`integration` module doc): the stiction
//! branch of the driving wheels' friction couples spin and chassis at about
//! −2100 1/s. What a step costs is then its right-hand-side evaluations per
//! unit of stability interval on the negative real axis: Dormand–Prince 5(4)
//! reaches `h |λ| ≈ 3.3` with 6 new evaluations per step, this pair `h |λ| ≈
//! 2.5` with 3 (its fourth stage is the next step's first, FSAL): 0.83 per
//! evaluation against 0.55. Where a step of the communication step's
//! length is stable (−2100 1/s and 1 ms) it costs 3 evaluations here
//! against 6; where it is not, two of these (6) still cost what one of
//! DOPRI5's does. The third order is plenty for steps that short: the error
//! estimate stays far below the tolerances, and test 4's end point agrees
//! with DOPRI5's at tight tolerances to a few
//! nanometres (`body::tests_integrator`).
//!
//! # Why by hand
//!
//! `ode_solvers` (the crate used before) restarts at every call, evaluating
//! the first stage anew, stores every step in `Vec`s, and has no hook for
//! the model to hand it the first stage or read the last one. Here the
//! first stage comes in from the caller and the last evaluation is at the
//! end state, which is what lets a 1 ms communication step of test 4 cost
//! 5.3 evaluations on average, the outputs included, instead of DOPRI5's 8.
//!
//! # The pair (Bogacki and Shampine 1989)
//!
//! ```text
//! k1 = f(y_n)                       k2 = f(y_n + h/2 k1)        k3 = f(y_n + 3h/4 k2)
//! y_n+1 = y_n + h (2/9 k1 + 1/3 k2 + 4/9 k3)                    k4 = f(y_n+1)
//! e     = h (−5/72 k1 + 1/12 k2 + 1/9 k3 − 1/8 k4)              (third minus second order)
//! ‖e‖   = √(mean((e_i / (atol + rtol max(|y_n,i|, |y_n+1,i|)))²))   accept if <= 1
//! h_new = h clamp(0.9 ‖e‖^(−α) ‖e_prev‖^β, 0.2, 5)               accepted: PI control, β = 0.1, α = 1/3 − 0.75 β
//! h_new = h clamp(0.9 ‖e‖^(−1/3), 0.2, 5)                       rejected (no growth right after one)
//! ```
//!
//! The PI controller (Gustafsson's, Hairer and Wanner vol. II ch. IV.2)
//! keeps the step from see-sawing where stability, not accuracy, bounds it,
//! which is where this model lives. Steps are never stretched beyond the
//! controller's proposal to reach the end of a communication step: at the
//! stability bound (about 1 ms here, where the stability function is near
//! −1) that saved 14 % of the evaluations on test 4 but left the stiff
//! wheel-spin mode ringing from step to step at the atol level, which made
//! the gearboxes' friction of a robot at rest flip sign every step
//! (`closed_loop` test of the cli).

use nalgebra::SVector;

/// Step-size bounds of the controller: safety factor and the least and
/// most the step may change by.
const SAFETY: f64 = 0.9;
const SHRINK_MAX: f64 = 0.2;
const GROW_MAX: f64 = 5.0;
const BETA: f64 = 0.1;
const ALPHA: f64 = 1.0 / 3.0 - 0.75 * BETA;

/// Tolerances and limits of one integration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Tolerances {
    /// Relative and absolute tolerance (module doc's norm).
    pub(super) rtol: f64,
    pub(super) atol: f64,
    /// Most internal steps before it is an error.
    pub(super) max_steps: u32,
}

/// Where an integration ended.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Reached<const S: usize> {
    /// State at the end time. The last call of the right-hand side was at
    /// exactly this state (the accepted step's fourth stage).
    pub(super) y: SVector<f64, S>,
    /// The rate there, `f(y)`.
    pub(super) dy: SVector<f64, S>,
    /// The step the controller proposes next \[s\] (not cut to the end).
    pub(super) h_next: f64,
    pub(super) accepted: u32,
    pub(super) rejected: u32,
    /// Evaluations of `f` (the given first stage not counted).
    pub(super) evaluations: u32,
}

/// Integrates `y' = f(y)` from `y0` at `t0` to `t_end` \[s\], first stage
/// `dy0 = f(y0)` given, trying `h0` first and never stepping more than
/// `h_max`. An `Err` says why (a non-finite error norm, which a NaN in `f`
/// causes, or too many steps) and when.
pub(super) fn integrate<const S: usize>(
    mut f: impl FnMut(&SVector<f64, S>) -> SVector<f64, S>,
    y0: SVector<f64, S>,
    dy0: SVector<f64, S>,
    (t0, t_end): (f64, f64),
    (h0, h_max): (f64, f64),
    tol: Tolerances,
) -> Result<Reached<S>, String> {
    let (mut t, mut y, mut k1) = (t0, y0, dy0);
    let mut h = h0.min(h_max);
    let mut out = Reached { y, dy: k1, h_next: h, accepted: 0, rejected: 0, evaluations: 0 };
    let mut just_rejected = false;
    let mut previous: f64 = 1e-4;
    while t < t_end {
        if out.accepted + out.rejected >= tol.max_steps {
            return Err(format!(
                "{} steps did not reach t = {t_end} s (at t = {t} s)",
                tol.max_steps
            ));
        }
        // The last step lands on t_end exactly; one that would leave a
        // sliver of less than 1 % of itself takes the sliver with it.
        let remaining = t_end - t;
        let last = h >= 0.99 * remaining;
        let step = if last { remaining } else { h };
        let k2 = f(&(y + k1 * (0.5 * step)));
        let k3 = f(&(y + k2 * (0.75 * step)));
        let y1 = y + (k1 * (2.0 / 9.0) + k2 * (1.0 / 3.0) + k3 * (4.0 / 9.0)) * step;
        let k4 = f(&y1);
        out.evaluations += 3;
        let e = (k1 * (-5.0 / 72.0) + k2 * (1.0 / 12.0) + k3 * (1.0 / 9.0) + k4 * (-0.125)) * step;
        let norm = error_norm(&e, &y, &y1, tol);
        if !norm.is_finite() {
            return Err(format!("the error estimate is {norm} in the step from t = {t} s"));
        }
        let factor = if norm <= 1.0 {
            SAFETY * norm.max(1e-10).powf(-ALPHA) * previous.powf(BETA)
        } else {
            SAFETY * norm.powf(-1.0 / 3.0)
        }
        .clamp(SHRINK_MAX, GROW_MAX);
        if norm <= 1.0 {
            previous = norm.max(1e-4);
            t = if last { t_end } else { t + step };
            (y, k1) = (y1, k4);
            out.accepted += 1;
            // After a rejection the step that passed is not grown at once.
            h = (step * if just_rejected { factor.min(1.0) } else { factor }).min(h_max);
            just_rejected = false;
        } else {
            out.rejected += 1;
            h = step * factor;
            just_rejected = true;
        }
    }
    out.y = y;
    out.dy = k1;
    out.h_next = h;
    Ok(out)
}

/// The module doc's weighted RMS norm of the error estimate `e` of the step
/// from `y` to `y1`.
fn error_norm<const S: usize>(
    e: &SVector<f64, S>,
    y: &SVector<f64, S>,
    y1: &SVector<f64, S>,
    tol: Tolerances,
) -> f64 {
    let sum: f64 = (0..S)
        .map(|i| {
            let scale = tol.atol + tol.rtol * y[i].abs().max(y1[i].abs());
            (e[i] / scale).powi(2)
        })
        .sum();
    (sum / S as f64).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector2;

    const TOL: Tolerances = Tolerances { rtol: 1e-9, atol: 1e-12, max_steps: 100_000 };

    #[test]
    fn exact_for_a_cubic_and_third_order_on_a_decay() {
        // y' = 3 t² (as the autonomous pair (y, t)): a cubic, integrated
        // exactly by a third-order method in any step.
        let f = |y: &Vector2<f64>| Vector2::new(3.0 * y[1] * y[1], 1.0);
        let y0 = Vector2::new(0.0, 0.0);
        let loose = Tolerances { rtol: 1.0, atol: 1.0, ..TOL };
        let r = integrate(f, y0, f(&y0), (0.0, 2.0), (0.5, 0.5), loose).unwrap();
        assert!((r.y[0] - 8.0).abs() < 1e-13, "{}", r.y[0]);
        assert_eq!((r.accepted, r.rejected, r.evaluations), (4, 0, 12));
        // y' = −y in fixed steps h: the global error at t = 1 falls as h³.
        let decay = |y: &Vector2<f64>| Vector2::new(-y[0], 0.0);
        let error = |h: f64| {
            let y0 = Vector2::new(1.0, 0.0);
            let r = integrate(decay, y0, decay(&y0), (0.0, 1.0), (h, h), loose).unwrap();
            (r.y[0] - (-1.0f64).exp()).abs()
        };
        let order = (error(0.02) / error(0.01)).log2();
        assert!((order - 3.0).abs() < 0.05, "observed order {order}");
    }

    #[test]
    fn the_controller_meets_the_tolerance_and_lands_on_the_end() {
        // The harmonic oscillator for 10 periods: the solution's error
        // stays within a small multiple of the tolerance per unit time.
        let f = |y: &Vector2<f64>| Vector2::new(y[1], -y[0]);
        let y0 = Vector2::new(1.0, 0.0);
        let t_end = 20.0 * std::f64::consts::PI;
        let r = integrate(f, y0, f(&y0), (0.0, t_end), (0.1, 1.0), TOL).unwrap();
        let (c, s) = (t_end.cos(), t_end.sin());
        let error = (r.y - Vector2::new(c, -s)).norm();
        assert!(error < 1e-6, "{error}");
        assert!(r.accepted > 100, "{}", r.accepted);
        // The last evaluation is the rate at the end state.
        assert!((r.dy - f(&r.y)).norm() == 0.0);
    }

    #[test]
    fn a_nan_rate_is_an_error_that_says_when() {
        // Steps of 1/8: the step from 0.25 is the first to see y[1] > 0.3.
        let f = |y: &Vector2<f64>| Vector2::new(if y[1] > 0.3 { f64::NAN } else { 0.0 }, 1.0);
        let y0 = Vector2::zeros();
        let e = integrate(f, y0, f(&y0), (0.0, 1.0), (0.125, 0.125), TOL).unwrap_err();
        assert!(e.contains("NaN") && e.contains("from t = 0.25 s"), "{e}");
        let few = Tolerances { max_steps: 3, ..TOL };
        let e = integrate(
            |_: &Vector2<f64>| Vector2::new(1.0, 1.0),
            y0,
            y0,
            (0.0, 1.0),
            (0.1, 0.1),
            few,
        );
        assert!(e.unwrap_err().contains("3 steps"));
    }
}
