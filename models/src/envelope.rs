//! The safe acceleration and speed limits of the robot alone, with a towed
//! cart and on slopes (thesis ch. 8.1), found on the exact inverse model
//! ([`InverseModel::solve`]'s `safe`: both wheels loaded, both inside the
//! friction circle by the margin, both motors within their limit).
//!
//! Every limit is the largest `r >= 0` along a ray of motions that is
//! still safe, found by bisection: `[0, hi]` with `hi` doubled from 1 until
//! unsafe (at most [`CAP`]), then halved until the bracket is no wider
//! than the tolerance; the safe end is reported, so a solve at the limit
//! is safe and one a tolerance above it is not. Along each ray the unsafe
//! motions form one half-line (the friction use is a convex function over
//! a concave normal force for the straight rays), so the bracket holds the
//! only crossing.
//!
//! The rays, for each load case (cart mass, slope, `mu`) and heading on the
//! slope (uphill, downhill, across with the fall to the robot's right):
//! - forward acceleration from rest (`v = 0, v_dot = r`) and at cruise
//!   (`v = cruise`), braking from cruise (`v_dot = -r`);
//! - yaw acceleration from rest (`omega_dot = +-r`);
//! - lateral acceleration `v omega = +-r` in a steady turn at cruise;
//! - speed on a turn of the given radius (`v = r, omega = +-r/R`).
//!
//! The turning limits are searched both ways (left and right); the smaller
//! is the limit.
use crate::cart::Cart;
use crate::environment::Slope;
use crate::inverse::InverseModel;
use crate::kinematics::Motion;
use std::cell::Cell;
use std::f64::consts::TAU;

/// The largest limit searched [m/s^2, rad/s^2 or m/s].
pub const CAP: f64 = 100.0;

/// How a search ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Status {
    /// Bisected to the tolerance.
    Found,
    /// Unsafe even at `r = 0`: the limit is reported as 0.
    UnsafeAtZero,
    /// Still safe at [`CAP`]: the limit is reported as the cap.
    Capped,
}

/// A limit and how it was found.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Limit {
    pub value: f64,
    pub status: Status,
}

impl Limit {
    /// The smaller of two (left and right).
    pub fn min(self, other: Self) -> Self {
        if other.value < self.value {
            other
        } else {
            self
        }
    }
}

/// The largest `r` in `[0, cap]` with `safe(r)`, to `tolerance` (see the
/// module doc).
pub fn bisect(mut safe: impl FnMut(f64) -> bool, tolerance: f64, cap: f64) -> Limit {
    if !safe(0.0) {
        return Limit { value: 0.0, status: Status::UnsafeAtZero };
    }
    let (mut lo, mut hi) = (0.0, 1.0f64.min(cap));
    while safe(hi) {
        if hi >= cap {
            return Limit { value: cap, status: Status::Capped };
        }
        lo = hi;
        hi = (2.0 * hi).min(cap);
    }
    while hi - lo > tolerance {
        let mid = 0.5 * (lo + hi);
        if safe(mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Limit { value: lo, status: Status::Found }
}

/// The robot's heading on the slope.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Orientation {
    Uphill,
    Downhill,
    Across,
}

impl Orientation {
    pub const ALL: [Self; 3] = [Self::Uphill, Self::Downhill, Self::Across];

    pub fn name(self) -> &'static str {
        match self {
            Self::Uphill => "uphill",
            Self::Downhill => "downhill",
            Self::Across => "across",
        }
    }

    /// Heading relative to the fall direction \[deg\]: across has the fall
    /// to the robot's right.
    pub fn heading_deg(self) -> f64 {
        match self {
            Self::Uphill => 180.0,
            Self::Downhill => 0.0,
            Self::Across => 90.0,
        }
    }
}

/// One load case at one heading: what a safety query needs.
pub struct Problem {
    pub model: InverseModel,
    pub slope: Slope,
    /// Heading on the slope \[rad\] ([`Orientation::heading_deg`]).
    pub psi: f64,
    pub cart: Option<Cart>,
    solves: Cell<u64>,
}

impl Problem {
    pub fn new(model: InverseModel, slope: Slope, psi: f64, cart: Option<Cart>) -> Self {
        Self { model, slope, psi, cart, solves: Cell::new(0) }
    }

    /// Whether `m` is safe (with the cart's tow, if any).
    pub fn safe(&self, m: Motion) -> bool {
        self.solves.set(self.solves.get() + 1);
        self.model.solve_towing(&m, &self.slope, self.psi, self.cart.as_ref()).0.safe
    }

    /// How many safety queries (inverse solves) were made so far.
    pub fn solves(&self) -> u64 {
        self.solves.get()
    }
}

/// The limits of one load case and heading; turning limits left and right.
#[derive(Debug, Clone, Copy)]
pub struct Limits {
    pub accel_rest: Limit,
    pub accel_cruise: Limit,
    pub braking: Limit,
    pub yaw_accel: [Limit; 2],
    pub lateral_accel: [Limit; 2],
    pub turn_speed: [Limit; 2],
}

/// Searches every limit of the module doc.
pub fn limits(p: &Problem, cruise: f64, radius: f64, tolerance: f64) -> Limits {
    let m = |v, v_dot, omega, omega_dot| Motion { v, v_dot, omega, omega_dot };
    let find = |ray: &dyn Fn(f64) -> Motion| bisect(|r| p.safe(ray(r)), tolerance, CAP);
    let sides = |ray: &dyn Fn(f64, f64) -> Motion| [1.0, -1.0].map(|side| find(&|r| ray(r, side)));
    Limits {
        accel_rest: find(&|r| m(0.0, r, 0.0, 0.0)),
        accel_cruise: find(&|r| m(cruise, r, 0.0, 0.0)),
        braking: find(&|r| m(cruise, -r, 0.0, 0.0)),
        yaw_accel: sides(&|r, side| m(0.0, 0.0, 0.0, side * r)),
        lateral_accel: sides(&|r, side| m(cruise, 0.0, side * r / cruise, 0.0)),
        turn_speed: sides(&|r, side| m(r, 0.0, side * r / radius, 0.0)),
    }
}

/// A closed boundary polygon, or `None` where the origin is unsafe.
pub type Boundary = Option<Vec<(f64, f64)>>;

/// The boundary of the safe region at `v = cruise` in the plane of the
/// longitudinal acceleration `v_dot` and the lateral acceleration `v omega`,
/// along `directions` rays from the origin; `None` when the origin (steady
/// cruise) is unsafe. The polygon is closed (first point repeated).
pub fn boundary(p: &Problem, cruise: f64, tolerance: f64, directions: usize) -> Boundary {
    let mut points = Vec::with_capacity(directions + 1);
    for k in 0..directions {
        let (s, c) = (TAU * k as f64 / directions as f64).sin_cos();
        let ray =
            |r: f64| Motion { v: cruise, v_dot: r * c, omega: r * s / cruise, omega_dot: 0.0 };
        let limit = bisect(|r| p.safe(ray(r)), tolerance, CAP);
        if limit.status == Status::UnsafeAtZero {
            return None;
        }
        points.push((limit.value * c, limit.value * s));
    }
    points.push(points[0]);
    Some(points)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bisection_reports_the_safe_end_within_the_tolerance() {
        let limit = bisect(|r| r <= 2.5, 1e-4, CAP);
        assert_eq!(limit.status, Status::Found);
        assert!(limit.value <= 2.5 && 2.5 - limit.value <= 1e-4, "{limit:?}");
    }

    #[test]
    fn bisection_marks_unsafe_at_zero_and_capped() {
        assert_eq!(
            bisect(|_| false, 1e-4, CAP),
            Limit { value: 0.0, status: Status::UnsafeAtZero }
        );
        assert_eq!(bisect(|_| true, 1e-4, CAP), Limit { value: CAP, status: Status::Capped });
    }
}
