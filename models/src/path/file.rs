//! The path file (TOML): a start pose and either segments or waypoints.
//!
//! ```toml
//! start = { x = 0.0, y = 0.0, psi_deg = 0.0 }   # optional, default 0
//!
//! [[segment]]
//! kind = "straight"
//! length = 2.0
//!
//! [[segment]]
//! kind = "clothoid"
//! length = 1.0
//! kappa_end = 0.5           # 1/m, + left; kappa_start defaults to the
//!                           # previous segment's end curvature
//! [[segment]]
//! kind = "arc"
//! radius = 2.0              # m, + left, - right
//! angle_deg = 45.0          # or length = ...
//! ```
//!
//! or
//!
//! ```toml
//! [waypoints]
//! points = [[0.0, 0.0], [5.0, 0.0], [5.0, 5.0]]
//! radius = 1.0              # corner radius, m
//! transition = 0.5          # each clothoid's length, m
//! ```
//!
//! Errors name the file, the line and the segment (or the waypoint).

use super::{Path, Segment};
use crate::kinematics::Pose;
use serde::Deserialize;
use toml::Spanned;

/// The file as written.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct PathFile {
    #[serde(default)]
    start: Start,
    #[serde(default)]
    segment: Vec<Spanned<SegmentSpec>>,
    waypoints: Option<Waypoints>,
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct Start {
    #[serde(default)]
    x: f64,
    #[serde(default)]
    y: f64,
    #[serde(default)]
    psi_deg: f64,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
enum Kind {
    Straight,
    Arc,
    Clothoid,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct SegmentSpec {
    kind: Kind,
    length: Option<f64>,
    radius: Option<f64>,
    angle_deg: Option<f64>,
    kappa_start: Option<f64>,
    kappa_end: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Waypoints {
    points: Vec<[f64; 2]>,
    radius: f64,
    transition: f64,
}

impl SegmentSpec {
    /// The segment, after `kappa_before` (the previous end curvature).
    fn segment(&self, kappa_before: f64) -> Result<Segment, String> {
        let need =
            |name: &str, v: Option<f64>| v.ok_or(format!("a {:?} needs `{name}`", self.kind));
        let unused = |names: &[(&str, bool)]| match names.iter().find(|(_, set)| *set) {
            Some((name, _)) => Err(format!("`{name}` does not apply to a {:?}", self.kind)),
            None => Ok(()),
        };
        match self.kind {
            Kind::Straight => {
                unused(&[
                    ("radius", self.radius.is_some()),
                    ("angle_deg", self.angle_deg.is_some()),
                    ("kappa_start", self.kappa_start.is_some()),
                    ("kappa_end", self.kappa_end.is_some()),
                ])?;
                Ok(Segment::straight(need("length", self.length)?))
            }
            Kind::Arc => {
                unused(&[
                    ("kappa_start", self.kappa_start.is_some()),
                    ("kappa_end", self.kappa_end.is_some()),
                ])?;
                let radius = need("radius", self.radius)?;
                crate::require(
                    radius.is_finite() && radius != 0.0,
                    "radius",
                    radius,
                    "finite and not 0",
                )?;
                let length = match (self.length, self.angle_deg) {
                    (Some(l), None) => l,
                    (None, Some(a)) => (radius * a.to_radians()).abs(),
                    _ => return Err("an arc needs exactly one of `length` and `angle_deg`".into()),
                };
                Ok(Segment::arc(length, 1.0 / radius))
            }
            Kind::Clothoid => {
                unused(&[
                    ("radius", self.radius.is_some()),
                    ("angle_deg", self.angle_deg.is_some()),
                ])?;
                let kappa0 = self.kappa_start.unwrap_or(kappa_before);
                Ok(Segment::clothoid(
                    need("length", self.length)?,
                    kappa0,
                    need("kappa_end", self.kappa_end)?,
                ))
            }
        }
    }
}

/// Line (from 1) of byte offset `at` in `text`.
fn line(text: &str, at: usize) -> usize {
    text[..at.min(text.len())].matches('\n').count() + 1
}

impl Path {
    /// The path of a path file's `text`; `file` names it in errors.
    pub fn from_toml(text: &str, file: &str) -> Result<Self, String> {
        let spec: PathFile = toml::from_str(text).map_err(|e| format!("{file}: {e}"))?;
        let start = Pose { x: spec.start.x, y: spec.start.y, psi: spec.start.psi_deg.to_radians() };
        match (&spec.waypoints, spec.segment.is_empty()) {
            (Some(w), true) => {
                let path = Self::from_waypoints(&w.points, w.radius, w.transition)
                    .map_err(|e| format!("{file}: [waypoints]: {e}"))?;
                if spec.start.x != 0.0 || spec.start.y != 0.0 || spec.start.psi_deg != 0.0 {
                    return Err(format!(
                        "{file}: `start` does not apply to waypoints (they start at the first)"
                    ));
                }
                Ok(path)
            }
            (None, false) => {
                let mut segments = Vec::with_capacity(spec.segment.len());
                for (i, seg) in spec.segment.iter().enumerate() {
                    let before = segments.last().map_or(0.0, |s: &Segment| s.kappa1);
                    let at = line(text, seg.span().start);
                    let s = seg.get_ref().segment(before).map_err(|e| {
                        format!(
                            "{file}: line {at}: segment {} ({:?}): {e}",
                            i + 1,
                            seg.get_ref().kind
                        )
                    })?;
                    segments.push(s);
                }
                Self::build(start, &segments).map_err(|(i, e)| {
                    let at = line(text, spec.segment[i].span().start);
                    format!("{file}: line {at}: {e}")
                })
            }
            _ => Err(format!("{file}: give either [[segment]] tables or one [waypoints] table")),
        }
    }
}
