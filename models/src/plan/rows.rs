//! The constraints of one grid point as half-planes in `(u, x) = (s̈, ṡ²)`:
//! the inverse model fitted affinely around a reference `(u_r, x_r)` from
//! three solves, and the limits written on the fitted quantities.
//!
//! Along the path `v = ṡ`, `v̇ = u`, `ω = κ ṡ`, `ω̇ = κ u + κ' x`, so every
//! term of table A.3 is a multiple of `u`, `x` (`v ω = κ x`, `ω² = κ² x`,
//! `ω θ̇ ∝ x`), of gravity and the tow, or a direction that depends on `κ`
//! alone (the castors' trail): at fixed `s` the forces are affine in
//! `(u, x)` (`tests.rs` checks it to 1e-9). What is not: the vertical
//! friction `c ω f_cz` (`√x` times an affine force), the transmission
//! friction in the motor torque (a function of `√x`), the castors' static
//! penetrations (Hertz, `e = 1.1`), and a cart's rolling friction (which
//! starts with motion). The fit is a tangent at the reference (one-sided
//! differences; below 0.1 m/s the secant to 0.1 m/s, exact at rest), so
//! those parts are exact at the reference; `mod.rs` repeats the plan until
//! it is its own reference.
//!
//! The castor sub-model switches where the castor in contact would unload
//! (ch. 4.4): the forces are affine on each side of the switch, not across
//! it. Each sub-model is fitted from solves on its own side (for the one
//! not at the reference, at a `u` just past the switch that the first
//! fit's castor load points to, else the nearest found by doubling steps)
//! and the rows of both are kept: the intersection is conservative, and hardly so, because the
//! sub-model not in contact has the castor pulling (a negative load), which
//! puts more load on the driving wheels, so its friction and lift rows are
//! the slack ones. No castor-load row is needed: the castor in contact
//! carries a positive load by the switch's construction.

use super::polygon::HalfPlane;
use super::{Constraint, Side, Vehicle};
use crate::envelope::CAP;
use crate::inverse::Solution;
use crate::kinematics::Motion;

/// One grid point: arc length, curvature, `dκ/ds`, world heading.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Point {
    pub s: f64,
    pub kappa: f64,
    pub kappa_prime: f64,
    pub psi: f64,
}

impl Point {
    /// The motion at `(u, x)`.
    pub fn motion(&self, u: f64, x: f64) -> Motion {
        let v = x.max(0.0).sqrt();
        Motion {
            v,
            v_dot: u,
            omega: self.kappa * v,
            omega_dot: self.kappa * u + self.kappa_prime * x,
        }
    }
}

/// Below this `ṡ²` [m²/s²] the fit in `x` is a secant to it.
const X_FLOOR: f64 = 0.01;

/// What the constraints read from a solve: `f_c1`, `f_c2` (x, y, z), the
/// castor load `f_t3z`, and the wheel torques at the motor side `tau / n`.
/// The transmission friction of eq. 6.6 is linearised apart ([`friction`]):
/// affine in the motor speed `∝ √x`, so concave in `x`, its tangent bounds
/// its size from above, which is conservative for a driving torque and
/// exact at the reference, optimistic for a braking one elsewhere.
const N: usize = 9;

fn quantities(s: &Solution, n: f64) -> [f64; N] {
    let f = &s.forces;
    [
        f.f_c1[0],
        f.f_c1[1],
        f.f_c1[2],
        f.f_c2[0],
        f.f_c2[1],
        f.f_c2[2],
        f.f_t3z,
        s.tau_L / n,
        s.tau_R / n,
    ]
}

/// The fitted quantities `q0 + qu (u − u_r) + qx (x − x_r)` of one castor
/// sub-model, and the transmission friction at the reference.
struct Affine {
    q0: [f64; N],
    qu: [f64; N],
    qx: [f64; N],
    u_r: f64,
    x_r: f64,
    /// Transmission friction at `x_r` and its slope in `x`, left and right.
    friction: [(f64, f64); 2],
}

/// The friction of each line as `(value at x_r, slope in x)`, the line
/// `sgn(c) (A (x + a²)/(2a) + B)` (see [`quantities`]): outside its
/// stiction zone (below 1e-4 m/s here) eq. 6.6 is `sgn(c) (A ṡ + B)`, `A =
/// f_visc n |c| / R`, `B = f_coul − f_visc omega_t`, `c = 1 ∓ b1 κ`, and
/// `ṡ <= (x + a²)/(2a)` is the tangent of `√x` at `a = max(√x_r, 0.1 m/s)`.
/// The floor keeps the slope bounded so the repetition settles; above it
/// the line is exact at the reference.
fn friction(vehicle: &Vehicle, p: &Point, x_r: f64) -> [(f64, f64); 2] {
    let m = &vehicle.model;
    let a = x_r.max(0.0).sqrt().max(0.1);
    [(0, -1.0), (1, 1.0)].map(|(i, sign)| {
        let line = &m.transmission[i];
        let c = 1.0 + sign * m.b1 * p.kappa;
        let big_a = line.f_visc * m.n * c.abs() / m.R;
        let big_b = line.f_coul - line.f_visc * line.omega_t;
        let slope = c.signum() * big_a / (2.0 * a);
        (c.signum() * (big_a * (x_r + a * a) / (2.0 * a) + big_b), slope)
    })
}

impl Affine {
    /// The tangent at `(u_r, x_r)` of the sub-model `front` (the castor in
    /// contact is the front one), from solves on that sub-model's side:
    /// when the reference is on the other side, the nearest `u` on this
    /// side at the same `x` (`None` when there is none within the box).
    fn fit(
        vehicle: &Vehicle,
        p: &Point,
        u_r: f64,
        x_r: f64,
        front: Option<bool>,
    ) -> Option<(Self, bool)> {
        let solve = |u, x| vehicle.solve(p, u, x);
        let mut u0 = u_r;
        let mut base = solve(u0, x_r);
        let front = front.unwrap_or(base.castor_front);
        let mut step = 1e-2;
        while base.castor_front != front {
            if step > CAP {
                return None;
            }
            for u in [u_r + step, u_r - step] {
                let sol = solve(u, x_r);
                if sol.castor_front == front {
                    (u0, base) = (u, sol);
                    break;
                }
            }
            step *= 2.0;
        }
        let side = |du: f64, dx: f64| {
            [1.0, -1.0].into_iter().find_map(|sign| {
                let (u, x) = (u0 + sign * du, (x_r + sign * dx).max(0.0));
                let sol = solve(u, x);
                (sol.castor_front == front && (u, x) != (u0, x_r)).then_some((sol, u - u0, x - x_r))
            })
        };
        let n = vehicle.model.n;
        let q0 = quantities(&base, n);
        let (su, du, _) = side(1e-4, 0.0)?;
        // Below 0.1 m/s the secant to 0.1 m/s: what starts with motion (a
        // cart's rolling friction, the √x of the vertical friction) would
        // give a tangent at rest an unbounded slope.
        let dx = if x_r < X_FLOOR { X_FLOOR } else { 1e-4 * (1.0 + x_r) };
        let (sx, _, dx) = side(0.0, dx)?;
        let (qa, qb) = (quantities(&su, n), quantities(&sx, n));
        let fit = Self {
            q0,
            qu: std::array::from_fn(|k| (qa[k] - q0[k]) / du),
            qx: std::array::from_fn(|k| (qb[k] - q0[k]) / dx),
            u_r: u0,
            x_r,
            friction: friction(vehicle, p, x_r),
        };
        Some((fit, front))
    }

    /// Where the other sub-model likely starts: a little past the `u` where
    /// this one's castor load reaches 0 (the switch), or `None`.
    fn beyond_switch(&self) -> Option<f64> {
        let (load, slope) = (self.q0[6], self.qu[6]);
        let u = self.u_r - load / slope;
        u.is_finite().then(|| u + (u - self.u_r).signum() * (0.01 + 0.01 * u.abs()))
    }

    /// The half-plane `w · q(u, x) <= bound`.
    fn row(&self, w: &[(usize, f64)], bound: f64) -> HalfPlane {
        let dot = |q: &[f64; N]| w.iter().map(|&(k, c)| c * q[k]).sum::<f64>();
        let (a, b) = (dot(&self.qu), dot(&self.qx));
        HalfPlane { a, b, c: bound - dot(&self.q0) + a * self.u_r + b * self.x_r }
    }
}

/// The half-planes of one point for the reference `(u_r, x_r)`, each with
/// the constraint it stands for.
pub fn rows(
    vehicle: &Vehicle,
    p: &Point,
    u_r: f64,
    x_r: f64,
    out: &mut Vec<(HalfPlane, Constraint)>,
) {
    // The reference's sub-model, then the other, searched from past the
    // switch the first one's castor load points to.
    if let Some((own, front)) = Affine::fit(vehicle, p, u_r, x_r, None) {
        sub_model_rows(vehicle, &own, out);
        let start = own.beyond_switch().unwrap_or(u_r);
        if let Some((other, _)) = Affine::fit(vehicle, p, start, x_r, Some(!front)) {
            sub_model_rows(vehicle, &other, out);
        }
    }
    if vehicle.speed_max > 0.0 {
        // |n θ̇| = n |1 ∓ b1 κ| ṡ / R <= speed_max: a bound on x alone.
        let m = &vehicle.model;
        for (side, sign) in [(Side::Left, -1.0), (Side::Right, 1.0)] {
            let per = m.n * (1.0 + sign * m.b1 * p.kappa).abs() / m.R;
            if per > 0.0 {
                let x_max = (vehicle.speed_max / per).powi(2);
                out.push((HalfPlane { a: 0.0, b: 1.0, c: x_max }, Constraint::MotorSpeed(side)));
            }
        }
    }
}

/// The rows of one castor sub-model's fit.
fn sub_model_rows(vehicle: &Vehicle, fit: &Affine, out: &mut Vec<(HalfPlane, Constraint)>) {
    let m = &vehicle.model;
    let sides = vehicle.sides;
    // The inscribed polygon of the friction circle of radius
    // (1 − margin) mu f_cz: vertices at 2πk/K (so pure traction and pure
    // side force reach the circle), edges at cos(π/K) of the radius.
    let inscribed = (1.0 - m.margin) * m.mu_s * (std::f64::consts::PI / sides as f64).cos();
    for (side, base) in [(Side::Left, 0), (Side::Right, 3)] {
        for k in 0..sides {
            let phi = std::f64::consts::PI * (2 * k + 1) as f64 / sides as f64;
            let (sin, cos) = phi.sin_cos();
            let w = [(base, cos), (base + 1, sin), (base + 2, -inscribed)];
            out.push((fit.row(&w, 0.0), Constraint::Friction(side)));
        }
        out.push((fit.row(&[(base + 2, -1.0)], 0.0), Constraint::Lift(side)));
    }
    if m.tau_m_max > 0.0 {
        for (side, k) in [(Side::Left, 7), (Side::Right, 8)] {
            // sign (tau/n + fr0 + fr' (x − x_r)) <= tau_m_max.
            let (fr0, slope) = fit.friction[k - 7];
            for sign in [1.0, -1.0] {
                let mut row = fit.row(&[(k, sign)], m.tau_m_max - sign * (fr0 - slope * fit.x_r));
                row.b += sign * slope;
                out.push((row, Constraint::Torque(side)));
            }
        }
    }
}
