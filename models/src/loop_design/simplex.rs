//! Nelder–Mead simplex minimisation (Nelder & Mead 1965, with the standard
//! coefficients: reflection 1, expansion 2, contraction ½, shrink ½), the
//! local refinement of the controller synthesis.
//!
//! Written here rather than taken from a crate: the objective is a
//! non-smooth maximum of requirement violations (no gradients), the search
//! is a few dozen iterations in at most five dimensions, and the method is
//! forty lines; an optimisation framework would add a dependency for it.

/// Minimises `f` from the simplex around `x0` (steps `step` along each axis)
/// until `f <= target`, the best value has improved by less than `tol` over
/// the last `10 (n + 1)` evaluations, or `max_evals` evaluations. Returns the
/// best point and its value.
pub(crate) fn minimise(
    mut f: impl FnMut(&[f64]) -> f64,
    x0: &[f64],
    step: f64,
    target: f64,
    tol: f64,
    max_evals: usize,
) -> (Vec<f64>, f64) {
    let n = x0.len();
    let mut simplex: Vec<(Vec<f64>, f64)> = (0..=n)
        .map(|i| {
            let mut x = x0.to_vec();
            if i > 0 {
                x[i - 1] += step;
            }
            let fx = f(&x);
            (x, fx)
        })
        .collect();
    let mut evals = n + 1;
    let patience = 10 * (n + 1);
    // The best value at the last real improvement, and when it was reached.
    let mut reference = (f64::INFINITY, 0);
    // x_c + t (x_w − x_c): the reflection, expansion and contractions of the worst.
    let along = |c: &[f64], w: &[f64], t: f64| -> Vec<f64> {
        c.iter().zip(w).map(|(ci, wi)| ci + t * (wi - ci)).collect()
    };
    loop {
        simplex.sort_by(|a, b| a.1.total_cmp(&b.1));
        let (best, worst) = (simplex[0].1, simplex[n].1);
        if best < reference.0 - tol {
            reference = (best, evals);
        }
        if best <= target || evals >= max_evals || evals - reference.1 > patience {
            return simplex.swap_remove(0);
        }
        let centroid: Vec<f64> = (0..n)
            .map(|j| simplex[..n].iter().map(|(x, _)| x[j]).sum::<f64>() / n as f64)
            .collect();
        let w = simplex[n].0.clone();
        let reflected = along(&centroid, &w, -1.0);
        let fr = f(&reflected);
        evals += 1;
        if fr < best {
            let expanded = along(&centroid, &w, -2.0);
            let fe = f(&expanded);
            evals += 1;
            simplex[n] = if fe < fr { (expanded, fe) } else { (reflected, fr) };
        } else if fr < simplex[n - 1].1 {
            simplex[n] = (reflected, fr);
        } else {
            // Contract outside (toward the reflection) or inside (toward the worst).
            let t = if fr < worst { -0.5 } else { 0.5 };
            let contracted = along(&centroid, &w, t);
            let fc = f(&contracted);
            evals += 1;
            if fc < fr.min(worst) {
                simplex[n] = (contracted, fc);
            } else {
                let x_best = simplex[0].0.clone();
                for (x, fx) in simplex[1..].iter_mut() {
                    *x = along(&x_best, x, 0.5);
                    *fx = f(x);
                }
                evals += n;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::assert_close;

    #[test]
    fn finds_the_minimum_of_rosenbrock() {
        let rosenbrock = |x: &[f64]| 100.0 * (x[1] - x[0] * x[0]).powi(2) + (1.0 - x[0]).powi(2);
        let (x, fx) = minimise(rosenbrock, &[-1.2, 1.0], 0.5, f64::NEG_INFINITY, 1e-12, 5000);
        assert_close(x[0], 1.0, 1e-5);
        assert_close(x[1], 1.0, 1e-5);
        assert!(fx < 1e-10, "{fx}");
    }

    #[test]
    fn finds_the_minimum_of_a_non_smooth_maximum() {
        // max(|x − 1|, |y + 2|, |z|): the shape of the synthesis objective.
        let f = |x: &[f64]| (x[0] - 1.0).abs().max((x[1] + 2.0).abs()).max(x[2].abs());
        let (x, fx) = minimise(f, &[0.0, 0.0, 0.0], 1.0, f64::NEG_INFINITY, 1e-10, 5000);
        assert!(fx < 1e-6, "{fx} at {x:?}");
    }

    #[test]
    fn stops_at_the_target_and_the_budget() {
        let mut calls = 0;
        let (_, fx) = minimise(
            |x: &[f64]| {
                calls += 1;
                x[0] * x[0]
            },
            &[3.0],
            1.0,
            1.0,
            0.0,
            1000,
        );
        assert!(fx <= 1.0 && calls < 20, "{fx} after {calls}");
        let mut calls = 0;
        minimise(
            |x: &[f64]| {
                calls += 1;
                (x[0] - 5.0).powi(2)
            },
            &[0.0],
            0.1,
            -1.0,
            0.0,
            7,
        );
        // The budget is checked per iteration; one iteration costs at most 2.
        assert!((7..=8).contains(&calls), "{calls}");
    }
}
