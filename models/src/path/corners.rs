//! Waypoints with a corner radius turned into a curvature-continuous path:
//! straight – clothoid – arc – clothoid – straight at every corner.
//!
//! A corner turning by `Δ` with radius `R` and transitions of length `Lc`
//! is a clothoid from 0 to `±1/R` (turning `Lc/(2R)`), an arc of
//! `R|Δ| − Lc`, and the mirror clothoid, so it needs `R|Δ| >= Lc`. The
//! curve is symmetric about the corner's bisector, so it starts and ends
//! the same tangent length `T` from the waypoint; `T` is read off the curve
//! itself (built from the origin heading along x, it ends at `E` heading
//! `Δ`, and the outgoing line crosses the x axis at `T = E.x − E.y / tan
//! Δ`), so no closed-form clothoid offset is needed.

use super::{Path, Segment};
use crate::kinematics::Pose;

/// Corners turning less than this \[rad\] are left sharp (no turn).
const STRAIGHT_ON: f64 = 1e-12;

/// The corner at one waypoint: its segments and tangent length \[m\].
fn corner(
    delta: f64,
    radius: f64,
    transition: f64,
    k: usize,
) -> Result<(Vec<Segment>, f64), String> {
    if delta.abs() < STRAIGHT_ON {
        return Ok((Vec::new(), 0.0));
    }
    if delta.abs() > 179f64.to_radians() {
        return Err(format!(
            "waypoint {k}: the path turns back on itself ({} deg)",
            delta.to_degrees()
        ));
    }
    let kappa = delta.signum() / radius;
    let arc = radius * delta.abs() - transition;
    if arc < -1e-12 {
        return Err(format!(
            "waypoint {k}: a {:.1} deg corner of radius {radius} m has no room for two {transition} m \
             transitions (needs radius * angle >= transition); use a larger radius or shorter transitions",
            delta.to_degrees()
        ));
    }
    let mut segments = vec![Segment::clothoid(transition, 0.0, kappa)];
    if arc > 1e-12 {
        segments.push(Segment::arc(arc, kappa));
    }
    segments.push(Segment::clothoid(transition, kappa, 0.0));
    let end = Path::new(Pose::default(), &segments)?.pose(f64::INFINITY);
    Ok((segments, end.x - end.y / delta.tan()))
}

impl Path {
    /// The path through `points` (at least two, `[x, y]` \[m\]) with every
    /// interior corner rounded to `radius` \[m\] with clothoid transitions
    /// of `transition` \[m\] (see the module doc). Errors name the waypoint
    /// (counted from 1).
    pub fn from_waypoints(
        points: &[[f64; 2]],
        radius: f64,
        transition: f64,
    ) -> Result<Self, String> {
        crate::positive("radius", radius)?;
        crate::positive("transition", transition)?;
        if points.len() < 2 {
            return Err("a path needs at least two waypoints".into());
        }
        let legs: Vec<([f64; 2], f64)> = points
            .windows(2)
            .map(|w| {
                let (dx, dy) = (w[1][0] - w[0][0], w[1][1] - w[0][1]);
                ([dx, dy], dx.hypot(dy))
            })
            .collect();
        if let Some(i) = legs.iter().position(|(_, len)| !(*len > 0.0 && len.is_finite())) {
            return Err(format!("waypoints {} and {} coincide (or are not finite)", i + 1, i + 2));
        }
        let heading = |d: [f64; 2]| d[1].atan2(d[0]);
        let mut corners = Vec::with_capacity(legs.len() - 1);
        for (k, w) in legs.windows(2).enumerate() {
            let delta = (heading(w[1].0) - heading(w[0].0) + std::f64::consts::PI)
                .rem_euclid(std::f64::consts::TAU)
                - std::f64::consts::PI;
            corners.push(corner(delta, radius, transition, k + 2)?);
        }
        let mut segments = Vec::new();
        for (i, (_, len)) in legs.iter().enumerate() {
            let before = if i > 0 { corners[i - 1].1 } else { 0.0 };
            let after = corners.get(i).map_or(0.0, |c| c.1);
            let straight = len - before - after;
            if straight < -1e-9 {
                return Err(format!(
                    "waypoints {} to {}: the leg of {len:.3} m is shorter than its corners need \
                     ({:.3} m); use a smaller radius or move the waypoints apart",
                    i + 1,
                    i + 2,
                    before + after
                ));
            }
            if straight > 1e-9 {
                segments.push(Segment::straight(straight));
            }
            if let Some(c) = corners.get(i) {
                segments.extend_from_slice(&c.0);
            }
        }
        let start = Pose { x: points[0][0], y: points[0][1], psi: heading(legs[0].0) };
        Self::new(start, &segments)
    }
}
