//! The two passes of reachability analysis (TOPP-RA, Pham & Pham 2018) on
//! the grid `s_0 < … < s_N`, with `u_i` constant on `[s_i, s_{i+1}]`, so
//! `x_{i+1} = x_i + 2 Δ_i u_i` exactly:
//!
//! - backward: the controllable sets `K_N = {0}` (rest at the end) and
//!   `K_i = {x : ∃u, (u, x) ∈ P_i, x + 2 Δ_i u ∈ K_{i+1}}`, an interval,
//!   read off the polygon `P_i` cut by the slab of the next set;
//! - forward: from `x_0 = 0` (rest at the start), the largest `u_i` that
//!   keeps `(u_i, x_i)` in `P_i` and lands in `K_{i+1}`.
//!
//! The greedy forward pass in the controllable sets is time-optimal for the
//! discretised problem (ibid., theorem 3).

use super::polygon::{HalfPlane, Polygon};

/// Slack on the slab of the next set, relative to its size, so rounding
/// does not empty a set whose edge the previous step reached exactly.
const EPS: f64 = 1e-12;

/// The controllable sets `[lo, hi]` of `x`, or the index of the first
/// point (from the end) where it is empty.
pub fn backward(polygons: &[Polygon], s: &[f64]) -> Result<Vec<(f64, f64)>, usize> {
    let n = polygons.len() - 1;
    let mut sets = vec![(0.0, 0.0); n + 1];
    polygons[n].u_range(0.0).ok_or(n)?;
    for i in (0..n).rev() {
        let (lo, hi) = sets[i + 1];
        let tol = EPS * (1.0 + hi);
        let two_delta = 2.0 * (s[i + 1] - s[i]);
        let cut = polygons[i]
            .clip(&HalfPlane { a: two_delta, b: 1.0, c: hi + tol })
            .clip(&HalfPlane { a: -two_delta, b: -1.0, c: -(lo - tol) });
        sets[i] = cut.x_range().ok_or(i)?;
    }
    Ok(sets)
}

/// The greedy profile `(u_i, x_i)` through the sets, from rest; `None`
/// when rest at the start is not controllable.
pub fn forward(polygons: &[Polygon], sets: &[(f64, f64)], s: &[f64]) -> Option<Vec<(f64, f64)>> {
    let n = polygons.len() - 1;
    if sets[0].0 > EPS {
        return None;
    }
    let mut out = Vec::with_capacity(n + 1);
    let mut x: f64 = 0.0;
    for i in 0..n {
        x = x.clamp(sets[i].0, sets[i].1);
        let two_delta = 2.0 * (s[i + 1] - s[i]);
        let (lo, hi) = sets[i + 1];
        let (u_lo, u_hi) = polygons[i].u_range(x).unwrap_or_else(|| nearest_u(&polygons[i], x));
        let u = u_hi.min((hi - x) / two_delta).max(u_lo.max((lo - x) / two_delta).min(u_hi));
        out.push((u, x));
        x = (x + two_delta * u).max(0.0);
    }
    // At the end, at rest: the last interval's u where the polygon allows.
    let last = out.last().map_or(0.0, |&(u, _)| u);
    let (u_lo, u_hi) = polygons[n].u_range(0.0).unwrap_or_else(|| nearest_u(&polygons[n], 0.0));
    out.push((last.clamp(u_lo, u_hi), 0.0));
    Some(out)
}

/// The `u` of the vertex nearest the line `x = x0`, for an `x` that
/// rounding put a hair outside the polygon.
fn nearest_u(p: &Polygon, x0: f64) -> (f64, f64) {
    let v = p.vertices.iter().min_by(|a, b| (a[1] - x0).abs().total_cmp(&(b[1] - x0).abs()));
    v.map_or((0.0, 0.0), |v| (v[0], v[0]))
}
