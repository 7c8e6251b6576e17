//! One-dimensional searches on a bracket, refining what a dense grid found:
//! the crossing of a level (crossover frequencies, rise and settling times,
//! the zero slope at a response's peak) and the top of a peak (the
//! resonance peaks of `|S|` and `|T|`).
//!
//! Written here rather than taken from a crate: each is a dozen lines, the
//! bracket always comes from a grid scan (so no global search is needed),
//! and the optimisation crates' generic machinery would cost more than the
//! functions it replaces.

/// A root of `f` in `[a, b]`, where `f(a)` and `f(b)` have opposite signs (or
/// one is zero): regula falsi with the Illinois modification (superlinear,
/// and never leaves the bracket), until the bracket or the last step is
/// within `tol`.
pub(crate) fn root(mut f: impl FnMut(f64) -> f64, mut a: f64, mut b: f64, tol: f64) -> f64 {
    let (mut fa, mut fb) = (f(a), f(b));
    if fa == 0.0 {
        return a;
    }
    if fb == 0.0 || fa.signum() == fb.signum() {
        return b;
    }
    // +1 when the last two steps both moved `b`, −1 when both moved `a`.
    let mut side = 0;
    let mut previous = f64::NAN;
    for _ in 0..100 {
        if (b - a).abs() <= tol {
            break;
        }
        let c = (a * fb - b * fa) / (fb - fa);
        let fc = f(c);
        if fc == 0.0 || (c - previous).abs() <= tol {
            return c;
        }
        previous = c;
        if fc.signum() == fb.signum() {
            (b, fb) = (c, fc);
            if side == 1 {
                fa *= 0.5;
            }
            side = 1;
        } else {
            (a, fa) = (c, fc);
            if side == -1 {
                fb *= 0.5;
            }
            side = -1;
        }
    }
    if fa.abs() < fb.abs() {
        a
    } else {
        b
    }
}

/// The maximiser of `f`, unimodal on `[a, b]`, to `|b − a| <= tol`, and the
/// maximum: golden-section search.
pub(crate) fn argmax(
    mut f: impl FnMut(f64) -> f64,
    mut a: f64,
    mut b: f64,
    tol: f64,
) -> (f64, f64) {
    const INV_PHI: f64 = 0.618_033_988_749_894_9;
    let mut c = b - INV_PHI * (b - a);
    let mut d = a + INV_PHI * (b - a);
    let (mut fc, mut fd) = (f(c), f(d));
    while (b - a).abs() > tol {
        if fc >= fd {
            (b, d, fd) = (d, c, fc);
            c = b - INV_PHI * (b - a);
            fc = f(c);
        } else {
            (a, c, fc) = (c, d, fd);
            d = a + INV_PHI * (b - a);
            fd = f(d);
        }
    }
    if fc >= fd {
        (c, fc)
    } else {
        (d, fd)
    }
}

/// `per_decade` points per decade from `lo` to `hi` (both included), `0 < lo
/// < hi`.
pub(crate) fn log_grid(lo: f64, hi: f64, per_decade: usize) -> Vec<f64> {
    let decades = (hi / lo).log10();
    let n = ((decades * per_decade as f64).ceil() as usize).max(1);
    (0..=n).map(|i| lo * (hi / lo).powf(i as f64 / n as f64)).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::assert_close;

    #[test]
    fn root_finds_a_crossing_from_either_side() {
        let x = root(|x| x * x * x - 2.0, 0.0, 3.0, 1e-14);
        assert_close(x, 2f64.cbrt(), 1e-13);
        let x = root(|x| (-x).exp() - 0.1, 10.0, 0.0, 1e-14);
        assert_close(x, 10f64.ln(), 1e-13);
        // A flat-then-steep function that plain regula falsi crawls on.
        let mut calls = 0;
        let x = root(
            |x| {
                calls += 1;
                x.powi(9) - 1e-9
            },
            0.0,
            1.0,
            1e-12,
        );
        assert_close(x, 0.1, 1e-11);
        assert!(calls < 100, "{calls}");
    }

    #[test]
    fn argmax_finds_the_peak() {
        // Values resolve the abscissa of a smooth peak to sqrt(ε) only.
        let (x, fx) = argmax(|x| 3.0 - (x - 0.7).powi(2), 0.0, 2.0, 1e-10);
        assert_close(x, 0.7, 1e-7);
        assert_close(fx, 3.0, 1e-15);
        let (x, _) = argmax(|x| x.sin(), 0.0, 3.0, 1e-10);
        assert_close(x, std::f64::consts::FRAC_PI_2, 1e-7);
    }

    #[test]
    fn log_grid_spans_the_band() {
        let g = log_grid(0.01, 100.0, 10);
        assert_eq!(g.len(), 41);
        assert_close(g[0], 0.01, 1e-15);
        assert_close(g[40], 100.0, 1e-12);
        assert_close(g[10], 0.1, 1e-15);
    }
}
