//! The specification's figures read off a recorded run (thesis ch. 7.3-7.4):
//! how the speed loop follows a ramp of its reference and settles at the
//! ramp's end, from the rows a co-simulation wrote.
//!
//! [`response`](super::response) computes a model's response exactly; this
//! module measures a run's, which may hold a truck, a slipping wheel or a
//! saturated drive that no linear model has. The figures are the ones the
//! ch. 7.4 test reads (a straight ramp to a cruise speed, fig. 7.14):
//!
//! - the tracking error during the ramp, the largest `|e|` while the
//!   acceleration is positive (eq. 7.22 bounds its steady value by `ē`);
//! - the overshoot of the cruise reference `ω_ref` after the ramp, in % of
//!   it (eq. 7.23's `ŝ`, here for the ramp's end rather than a step);
//! - the settling time: from the ramp's end until the speed stays within
//!   `±α ω_ref` (eq. 7.23's `t_s`), up to the next change of acceleration
//!   or the run's end. A speed still outside the band at the last row has
//!   not settled: its settling time is infinite.

/// The figures of the first acceleration ramp of a run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RampFigures {
    /// Largest `|e|` during the ramp [rad/s].
    pub error: f64,
    /// Overshoot of the cruise reference after the ramp \[%\] (0 if none).
    pub overshoot_pct: f64,
    /// Time after the ramp until the speed stays within `±α ω_ref` \[s\]
    /// (infinite if it is outside at the last row).
    pub settling: f64,
}

/// The first acceleration ramp's figures (module doc) from rows of time `t`
/// \[s\], acceleration `a` (any unit: only its sign is read), error `e`,
/// speed `w` and reference `w_ref` [rad/s], with the settling band `alpha`
/// \[1\]; `None` if no ramp starts and ends within the rows, or if it ends at
/// a zero reference.
pub fn ramp_figures(
    t: &[f64],
    a: &[f64],
    e: &[f64],
    w: &[f64],
    w_ref: &[f64],
    alpha: f64,
) -> Option<RampFigures> {
    let start = a.iter().position(|&a| a > 0.0)?;
    let end = start + a[start..].iter().position(|&a| a <= 0.0)?;
    let next = end + a[end..].iter().position(|&a| a != 0.0).unwrap_or(t.len() - end);
    let target = w_ref[end];
    if target == 0.0 {
        return None;
    }
    let error = e[start..end].iter().fold(0.0f64, |m, e| m.max(e.abs()));
    let above = |w: f64| (w - target) * target.signum();
    let overshoot = w[end..next].iter().fold(0.0f64, |m, &w| m.max(above(w)));
    let outside = |i: usize| (w[i] - target).abs() > alpha * target.abs();
    let settling = match (end..next).rev().find(|&i| outside(i)) {
        None => 0.0,
        Some(i) if i + 1 == next => f64::INFINITY,
        Some(i) => t[i + 1] - t[end],
    };
    Some(RampFigures { error, overshoot_pct: 100.0 * overshoot / target.abs(), settling })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A first-order loop `w' = (w_ref − w)/τ` on a ramp `w_ref = R t` to
    /// `R T` at `T`: during the ramp `e = R τ (1 − e^{−t/τ})`, largest at
    /// `T`; after it `w_ref − w = e(T) e^{−(t−T)/τ}`, so no overshoot and
    /// the band `α w_ref` is reached at `τ ln(e(T) / (α R T))`.
    #[test]
    #[allow(non_snake_case)]
    fn a_first_order_loop_s_figures_are_its_exponentials() {
        let (R, T, tau, alpha, dt) = (250.0, 0.5, 0.05, 0.02, 1e-4);
        let n = (1.5 / dt) as usize;
        let t: Vec<f64> = (0..=n).map(|i| i as f64 * dt).collect();
        let a: Vec<f64> = t.iter().map(|&t| if t < T { 1.0 } else { 0.0 }).collect();
        let w_ref: Vec<f64> = t.iter().map(|&t| R * t.min(T)).collect();
        let e_T = R * tau * (1.0 - (-T / tau).exp());
        let e: Vec<f64> = (t.iter())
            .map(|&t| {
                if t < T {
                    R * tau * (1.0 - (-t / tau).exp())
                } else {
                    e_T * (-(t - T) / tau).exp()
                }
            })
            .collect();
        let w: Vec<f64> = w_ref.iter().zip(&e).map(|(r, e)| r - e).collect();
        let f = ramp_figures(&t, &a, &e, &w, &w_ref, alpha).unwrap();
        // The last row of the ramp is one step short of T.
        assert!((f.error - e_T).abs() < R * dt, "{f:?}");
        assert_eq!(f.overshoot_pct, 0.0);
        let t_s = tau * (e_T / (alpha * R * T)).ln();
        assert!((f.settling - t_s).abs() < 2.0 * dt, "{} against {t_s}", f.settling);
    }

    #[test]
    fn an_overshoot_is_measured_on_either_sign_and_a_run_ending_outside_has_not_settled() {
        let t = [0.0, 0.1, 0.2, 0.3, 0.4];
        let a = [1.0, 1.0, 0.0, 0.0, 0.0];
        let w_ref = [0.0, -5.0, -10.0, -10.0, -10.0];
        // Past the reference by 1 of 10 at 0.3 s, inside 2 % at 0.4 s.
        let w = [0.0, -4.0, -9.0, -11.0, -10.1];
        let e: Vec<f64> = w_ref.iter().zip(&w).map(|(r, w)| r - w).collect();
        let f = ramp_figures(&t, &a, &e, &w, &w_ref, 0.02).unwrap();
        assert_eq!((f.error, f.overshoot_pct), (1.0, 10.0));
        assert!((f.settling - 0.2).abs() < 1e-12);
        let late = [0.0, -4.0, -9.0, -10.1, -11.0];
        let f = ramp_figures(&t, &a, &e, &late, &w_ref, 0.02).unwrap();
        assert_eq!(f.settling, f64::INFINITY);
        assert_eq!(ramp_figures(&t, &[0.0; 5], &e, &w, &w_ref, 0.02), None);
    }
}
