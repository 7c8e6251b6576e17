//! Paths for the planner: a chain of segments of linear curvature —
//! straights, circular arcs and clothoids (Euler spirals) — with the pose,
//! the curvature `κ(s)` and its derivative `κ'(s)` exact along the arc
//! length `s`.
//!
//! A segment of length `L` runs its curvature linearly from `κ0` to `κ1`
//! (`κ0 = κ1 = 0` a straight, `κ0 = κ1` an arc, else a clothoid), so the
//! heading is a quadratic in the local arc length `σ`:
//!
//! ```text
//! ψ(σ) = ψ0 + κ0 σ + (κ1 − κ0) σ² / (2 L),     x + i y = ∫ e^{i ψ(σ)} dσ
//! ```
//!
//! The heading is exact; so is the position on straights and arcs
//! ([`Pose::along_arc`]). On a clothoid the position is a Fresnel integral,
//! computed as the trajectory's poses are (`trajectory::pose`): composite
//! 8-point Gauss–Legendre quadrature on panels short enough that
//! `|κ|max h <= 1/3` and `|κ'| h²/2 <= 1/3`, with the pose stored at every
//! panel boundary, so a query costs one panel. The rule is exact for
//! polynomials of degree 15; for a heading change below 1 rad per panel its
//! error is far below rounding (the tests check a clothoid against its
//! Fresnel series).
//!
//! Consecutive segments must join with the same curvature: a jump would
//! ask for an infinite yaw acceleration `ω' = κ' v²` at any speed, so
//! [`Path::new`] refuses it and names the segment (the fix is a clothoid
//! between them). The thesis's paths come from their profiles
//! ([`Path::from_profile`]), waypoints with a corner radius from
//! [`Path::from_waypoints`] (`corners.rs`), path files from
//! [`Path::from_toml`] (`file.rs`).

mod corners;
mod file;
#[cfg(test)]
mod tests;

use crate::kinematics::Pose;
use crate::trajectory::{Profile, GAUSS_LEGENDRE_8};

/// Curvatures closer than this \[1/m\] join continuously.
pub const KAPPA_TOLERANCE: f64 = 1e-9;

/// One segment: length \[m\], curvature at its start and end \[1/m\]
/// (positive: turning left).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Segment {
    pub length: f64,
    pub kappa0: f64,
    pub kappa1: f64,
}

impl Segment {
    pub fn straight(length: f64) -> Self {
        Self { length, kappa0: 0.0, kappa1: 0.0 }
    }
    pub fn arc(length: f64, kappa: f64) -> Self {
        Self { length, kappa0: kappa, kappa1: kappa }
    }
    pub fn clothoid(length: f64, kappa0: f64, kappa1: f64) -> Self {
        Self { length, kappa0, kappa1 }
    }

    /// What kind it is, for messages.
    pub fn kind(&self) -> &'static str {
        if self.kappa0 != self.kappa1 {
            "clothoid"
        } else if self.kappa0 == 0.0 {
            "straight"
        } else {
            "arc"
        }
    }

    /// `dκ/ds` \[1/m²\].
    fn sharpness(&self) -> f64 {
        (self.kappa1 - self.kappa0) / self.length
    }

    /// Heading change after `σ` \[rad\].
    fn turn(&self, sigma: f64) -> f64 {
        sigma * (self.kappa0 + 0.5 * self.sharpness() * sigma)
    }

    /// The segment's turn over its length \[rad\].
    pub fn angle(&self) -> f64 {
        self.turn(self.length)
    }
}

/// A segment placed on the path: its start `s`, pose, and the quadrature's
/// checkpoints (empty on straights and arcs).
#[derive(Debug, Clone, PartialEq)]
struct Placed {
    segment: Segment,
    s0: f64,
    pose0: Pose,
    panel: f64,
    checkpoints: Vec<Pose>,
}

impl Placed {
    fn new(segment: Segment, s0: f64, pose0: Pose) -> Self {
        let mut placed = Self { segment, s0, pose0, panel: 0.0, checkpoints: Vec::new() };
        if segment.kappa0 != segment.kappa1 {
            let k_max = segment.kappa0.abs().max(segment.kappa1.abs());
            let by_kappa = 3.0 * k_max * segment.length;
            let by_sharpness = segment.length * (1.5 * segment.sharpness().abs()).sqrt();
            let panels = by_kappa.max(by_sharpness).ceil().max(1.0) as usize;
            placed.panel = segment.length / panels as f64;
            let mut pose = pose0;
            placed.checkpoints.push(pose);
            for k in 1..panels {
                pose =
                    placed.integrate(pose, (k - 1) as f64 * placed.panel, k as f64 * placed.panel);
                placed.checkpoints.push(pose);
            }
        }
        placed
    }

    /// The pose at `σ = b` from the pose `from` at `σ = a`, one panel of
    /// 8-point Gauss–Legendre; the heading exact.
    fn integrate(&self, from: Pose, a: f64, b: f64) -> Pose {
        let (half, mid) = (0.5 * (b - a), 0.5 * (a + b));
        let (mut sx, mut sy) = (0.0, 0.0);
        for (node, weight) in GAUSS_LEGENDRE_8 {
            for sigma in [mid - half * node, mid + half * node] {
                let (sin, cos) = (self.pose0.psi + self.segment.turn(sigma)).sin_cos();
                sx += weight * cos;
                sy += weight * sin;
            }
        }
        let psi = self.pose0.psi + self.segment.turn(b);
        Pose { x: from.x + half * sx, y: from.y + half * sy, psi }
    }

    fn pose(&self, sigma: f64) -> Pose {
        if self.checkpoints.is_empty() {
            let s = &self.segment;
            self.pose0.along_arc(sigma, s.turn(sigma))
        } else {
            let k = ((sigma / self.panel) as usize).min(self.checkpoints.len() - 1);
            self.integrate(self.checkpoints[k], k as f64 * self.panel, sigma)
        }
    }
}

/// A path of segments from a start pose, curvature continuous.
#[derive(Debug, Clone, PartialEq)]
pub struct Path {
    placed: Vec<Placed>,
    length: f64,
}

impl Path {
    /// The path of `segments` from `start`. Refuses an empty path, a
    /// segment whose length is not finite and `> 0` or whose curvature is
    /// not finite, and a curvature jump between segments; the error names
    /// the segment (`segment 3 (arc)`, counted from 1) and, for a jump, the
    /// fix.
    pub fn new(start: Pose, segments: &[Segment]) -> Result<Self, String> {
        Self::build(start, segments).map_err(|(_, e)| e)
    }

    /// [`Self::new`], with the index of the segment an error is about.
    fn build(start: Pose, segments: &[Segment]) -> Result<Self, (usize, String)> {
        if segments.is_empty() {
            return Err((0, "a path needs at least one segment".into()));
        }
        let mut placed: Vec<Placed> = Vec::with_capacity(segments.len());
        let (mut s0, mut pose) = (0.0, start);
        for (i, seg) in segments.iter().enumerate() {
            let name = format!("segment {} ({})", i + 1, seg.kind());
            crate::positive("length", seg.length).map_err(|e| (i, format!("{name}: {e}")))?;
            for (field, k) in [("kappa0", seg.kappa0), ("kappa1", seg.kappa1)] {
                crate::require(k.is_finite(), field, k, "finite")
                    .map_err(|e| (i, format!("{name}: {e}")))?;
            }
            if let Some(before) = placed.last() {
                let k_end = before.segment.kappa1;
                if (seg.kappa0 - k_end).abs() > KAPPA_TOLERANCE {
                    return Err((
                        i,
                        format!(
                        "{name}: the curvature jumps from {k_end} to {} 1/m where it starts, which \
                         needs an infinite yaw acceleration at any speed; put a clothoid from \
                         {k_end} to {} 1/m before it",
                        seg.kappa0, seg.kappa0
                    ),
                    ));
                }
            }
            let p = Placed::new(*seg, s0, pose);
            pose = p.pose(seg.length);
            s0 += seg.length;
            placed.push(p);
        }
        Ok(Self { placed, length: s0 })
    }

    /// The path the profile's logic centre drives (its phases with `v > 0`;
    /// rests are skipped): a phase with `ω = 0` is a straight, one at
    /// constant `v` a clothoid from `ω0/v` to `ω1/v` (an arc when `ω` is
    /// held). Refuses phases that change `v` and `ω` together, jerks, and
    /// spins in place, which have no path of this kind.
    pub fn from_profile(profile: &Profile) -> Result<Self, String> {
        let (mut v, mut omega) = (0.0, 0.0);
        let mut segments = Vec::new();
        for (i, p) in profile.phases().iter().enumerate() {
            let name = format!("phase {}", i + 1);
            if p.v_jerk != 0.0 || p.omega_jerk != 0.0 {
                return Err(format!("{name} has a jerk: only trapezoidal profiles have a path"));
            }
            let (v1, omega1) = (v + p.v_dot * p.duration, omega + p.omega_dot * p.duration);
            let length = 0.5 * (v + v1) * p.duration;
            if omega == 0.0 && omega1 == 0.0 {
                if length > 0.0 {
                    segments.push(Segment::straight(length));
                }
            } else if p.v_dot == 0.0 && v > 0.0 {
                segments.push(Segment::clothoid(length, omega / v, omega1 / v));
            } else {
                return Err(format!("{name} turns while v changes or spins in place: no path"));
            }
            (v, omega) = (v1, omega1);
        }
        Self::new(profile.start(), &segments)
    }

    /// Test 4's path (ch. 5, table 5.1): 2 + 4.5 m straight, a clothoid to
    /// `0.35 rad/s / 1 m/s`, the arc, the clothoid back, 4.5 + 2 m.
    pub fn test4() -> Self {
        Self::from_profile(&Profile::test4()).expect("test 4 is a trapezoidal turn")
    }

    /// The lap of ch. 6.3 (fig. 6.1, [`crate::trajectory::Lap::default`]).
    pub fn lap() -> Self {
        Self::from_profile(&Profile::lap()).expect("the lap is trapezoidal")
    }

    /// Total length \[m\].
    pub fn length(&self) -> f64 {
        self.length
    }

    /// The segments in order.
    pub fn segments(&self) -> impl Iterator<Item = &Segment> {
        self.placed.iter().map(|p| &p.segment)
    }

    /// Index of the segment holding `s` (clamped to the path) and `σ` in it.
    fn locate(&self, s: f64) -> (&Placed, f64) {
        let s = s.clamp(0.0, self.length);
        let i = self.placed.partition_point(|p| p.s0 <= s).saturating_sub(1);
        let p = &self.placed[i];
        (p, (s - p.s0).min(p.segment.length))
    }

    /// Pose at arc length `s` \[m\] (clamped to `[0, length]`).
    pub fn pose(&self, s: f64) -> Pose {
        let (p, sigma) = self.locate(s);
        p.pose(sigma)
    }

    /// Curvature `κ(s)` \[1/m\].
    pub fn kappa(&self, s: f64) -> f64 {
        let (p, sigma) = self.locate(s);
        p.segment.kappa0 + p.segment.sharpness() * sigma
    }

    /// `dκ/ds` \[1/m²\] (the segment's, right-continuous at a joint).
    pub fn kappa_prime(&self, s: f64) -> f64 {
        self.locate(s).0.segment.sharpness()
    }

    /// The number of the segment (from 1) holding `s`.
    pub fn segment_at(&self, s: f64) -> usize {
        let (p, _) = self.locate(s);
        self.placed.iter().position(|q| std::ptr::eq(q, p)).unwrap_or(0) + 1
    }
}
