//! The 2-D linear programs of the reachability analysis, by hand: the
//! feasible set of one grid point in the plane `(u, x) = (s̈, ṡ²)` is a
//! convex polygon, built by clipping a bounding box with each constraint's
//! half-plane (Sutherland–Hodgman against one line, `O(vertices)` per
//! constraint). Every LP the passes need then reads off the vertices: the
//! extremes of `x` over the polygon cut by the next point's slab, and the
//! `u` interval on a line `x = const`.
//!
//! Why no LP crate: two variables and a few dozen constraints, solved
//! thousands of times per plan; the polygon is exact (no tolerance, no
//! pivoting rule, no allocation beyond one vector of a few vertices), and a
//! general solver would only add set-up cost and a dependency.

/// A half-plane `a u + b x <= c`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HalfPlane {
    pub a: f64,
    pub b: f64,
    pub c: f64,
}

impl HalfPlane {
    /// How far `(u, x)` is inside (positive) or outside.
    #[inline]
    pub fn slack(&self, u: f64, x: f64) -> f64 {
        self.c - self.a * u - self.b * x
    }
}

/// A convex polygon, vertices in order (may be degenerate or empty).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Polygon {
    pub vertices: Vec<[f64; 2]>,
}

impl Polygon {
    /// The box `[-u_max, u_max] x [0, x_max]`.
    pub fn bounding(u_max: f64, x_max: f64) -> Self {
        Self { vertices: vec![[-u_max, 0.0], [u_max, 0.0], [u_max, x_max], [-u_max, x_max]] }
    }

    /// The polygon cut by `h` (Sutherland–Hodgman against one line).
    pub fn clip(&self, h: &HalfPlane) -> Self {
        let mut out = Self::default();
        self.clip_into(h, &mut out.vertices);
        out
    }

    /// Cuts the polygon by `h` in place, with `spare` as scratch, so a
    /// point's few dozen cuts allocate nothing; most cuts miss (every
    /// vertex inside) and cost one pass.
    pub fn cut(&mut self, h: &HalfPlane, spare: &mut Vec<[f64; 2]>) {
        if self.vertices.iter().all(|v| h.slack(v[0], v[1]) >= 0.0) {
            return;
        }
        spare.clear();
        self.clip_into(h, spare);
        std::mem::swap(&mut self.vertices, spare);
    }

    fn clip_into(&self, h: &HalfPlane, out: &mut Vec<[f64; 2]>) {
        let n = self.vertices.len();
        for k in 0..n {
            let (p, q) = (self.vertices[k], self.vertices[(k + 1) % n]);
            let (sp, sq) = (h.slack(p[0], p[1]), h.slack(q[0], q[1]));
            if sp >= 0.0 {
                out.push(p);
            }
            if (sp >= 0.0) != (sq >= 0.0) {
                let t = sp / (sp - sq);
                out.push([p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])]);
            }
        }
    }

    /// Smallest and largest `x` over the vertices (`None` when empty).
    pub fn x_range(&self) -> Option<(f64, f64)> {
        let xs = self.vertices.iter().map(|v| v[1]);
        let lo = xs.clone().fold(f64::INFINITY, f64::min);
        let hi = xs.fold(f64::NEG_INFINITY, f64::max);
        (lo <= hi).then_some((lo, hi))
    }

    /// The `u` interval where the line `x = x0` crosses the polygon, or
    /// `None` when it misses it (an edge on the line counts).
    pub fn u_range(&self, x0: f64) -> Option<(f64, f64)> {
        let n = self.vertices.len();
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for k in 0..n {
            let (p, q) = (self.vertices[k], self.vertices[(k + 1) % n]);
            if p[1] == x0 {
                lo = lo.min(p[0]);
                hi = hi.max(p[0]);
            }
            if (p[1] - x0) * (q[1] - x0) < 0.0 {
                let u = p[0] + (x0 - p[1]) / (q[1] - p[1]) * (q[0] - p[0]);
                lo = lo.min(u);
                hi = hi.max(u);
            }
        }
        (lo <= hi).then_some((lo, hi))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clipping_a_box_gives_the_polygon_drawn_by_hand() {
        // The box [-2, 2] x [0, 4] cut by u + x <= 3 and -u + x <= 3: the
        // pentagon (-2, 0), (2, 0), (2, 1), (0, 3), (-2, 1), so x runs over
        // [0, 3] and at x = 2 the polygon spans u in [-1, 1].
        let p = Polygon::bounding(2.0, 4.0)
            .clip(&HalfPlane { a: 1.0, b: 1.0, c: 3.0 })
            .clip(&HalfPlane { a: -1.0, b: 1.0, c: 3.0 });
        assert_eq!(p.vertices.len(), 5);
        assert_eq!(p.x_range(), Some((0.0, 3.0)));
        let (lo, hi) = p.u_range(2.0).unwrap();
        assert!((lo + 1.0).abs() < 1e-15 && (hi - 1.0).abs() < 1e-15);
        assert_eq!(p.u_range(3.0), Some((0.0, 0.0)));
        assert_eq!(p.u_range(3.5), None);
        assert!(p.clip(&HalfPlane { a: 0.0, b: -1.0, c: -5.0 }).vertices.is_empty());
    }
}
