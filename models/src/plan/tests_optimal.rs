//! Time optimality: the 1-D case by hand, grid convergence, and a finer
//! grid as the independent optimum.

use super::*;
use crate::envelope::{bisect, Problem};
use crate::kinematics::Motion;
use crate::path::Segment;
use crate::robot::Robot;

fn vehicle() -> Vehicle {
    Vehicle::new(InverseModel::new(&Robot::design()), Slope::default(), None)
}

fn time(path: &Path, ds: f64) -> f64 {
    plan(path, &vehicle(), &Options { ds }).unwrap().time
}

/// The acceleration `a` where the more loaded side of the friction circle
/// is reached on a straight: there `ω = 0`, so the forces depend on `a`
/// alone, affinely on each castor sub-model (tests.rs); from two solves
/// `a1`, `a2` on the sub-model in contact, the root of `|f_cx(a)| = (1 −
/// margin) mu f_cz(a)` for each wheel, the smaller.
fn friction_bound(model: &InverseModel, a1: f64, a2: f64) -> f64 {
    let solve = |a: f64| {
        let motion = Motion { v: 0.0, v_dot: a, omega: 0.0, omega_dot: 0.0 };
        model.solve(&motion, Slope::default().gravity(model.g, 0.0), &Default::default())
    };
    let (s1, s2) = (solve(a1), solve(a2));
    assert_eq!(s1.castor_front, s2.castor_front, "both on one sub-model");
    let k = (1.0 - model.margin) * model.mu_s * a1.signum();
    let root = |f1: [f64; 3], f2: [f64; 3]| {
        // g(a) = f_cx − k f_cz, linear: g1 + (a − a1) (g2 − g1) / (a2 − a1) = 0.
        let (g1, g2) = (f1[0] - k * f1[2], f2[0] - k * f2[2]);
        a1 - g1 * (a2 - a1) / (g2 - g1)
    };
    let (l, r) = (root(s1.forces.f_c1, s2.forces.f_c1), root(s1.forces.f_c2, s2.forces.f_c2));
    if a1 > 0.0 {
        l.min(r)
    } else {
        l.max(r)
    }
}

#[test]
fn a_straight_limited_by_friction_takes_the_bang_bang_time() {
    // From rest to rest over L: accelerate at a_a, brake at a_b, meeting at
    // v_p² = 2 a_a a_b L / (a_a + a_b); T = v_p / a_a + v_p / a_b (= 2
    // sqrt(L/a) when a_a = a_b = a). Accelerating loads the rear castor,
    // braking the front one (the mass centre ahead of the axle), so the two
    // bounds differ.
    let model = InverseModel::new(&Robot::design());
    let a_a = friction_bound(&model, 3.0, 4.0);
    let a_b = -friction_bound(&model, -3.0, -4.0);
    // The envelope's bisection on the full safety verdict agrees, to the
    // castors' Hertz penetrations (not affine, 2e-5 of a here).
    let p = Problem::new(model, Slope::default(), 0.0, None);
    let m = |a| Motion { v: 0.0, v_dot: a, omega: 0.0, omega_dot: 0.0 };
    let (acc, brake) =
        (bisect(|r| p.safe(m(r)), 1e-9, 100.0), bisect(|r| p.safe(m(-r)), 1e-9, 100.0));
    let agree = |a: f64, b: f64| (a - b).abs() / b < 1e-4;
    assert!(agree(acc.value, a_a) && agree(brake.value, a_b), "{a_a} {a_b} {acc:?} {brake:?}");
    let length = 5.0;
    let v_p = (2.0 * a_a * a_b * length / (a_a + a_b)).sqrt();
    let expected = v_p / a_a + v_p / a_b;
    let path = Path::new(Pose::default(), &[Segment::straight(length)]).unwrap();
    let plan = plan(&path, &vehicle(), &Options::default()).unwrap();
    assert!((plan.time - expected).abs() / expected < 1e-3, "{} vs {expected}", plan.time);
    let peak = plan.samples.iter().fold(0.0f64, |m, s| m.max(s.v));
    assert!((peak - v_p).abs() / v_p < 2e-3, "{peak} vs {v_p}");
}

#[test]
fn halving_ds_changes_test_4s_time_by_less_than_a_thousandth() {
    let path = Path::test4();
    let (coarse, fine) = (time(&path, 0.01), time(&path, 0.005));
    assert!((coarse - fine).abs() / fine < 1e-3, "{coarse} vs {fine}");
}

#[test]
fn test_4s_time_is_within_half_a_percent_of_a_four_times_finer_grid() {
    // The independent optimum: the same problem on a grid four times
    // finer (0.0025 m), which resolves the bang-bang switches and the
    // clothoids' limit curves four times better.
    let path = Path::test4();
    let (plan, finer) = (time(&path, 0.01), time(&path, 0.0025));
    assert!((plan - finer).abs() / finer < 5e-3, "{plan} vs {finer}");
    // Far faster than the thesis's hand-chosen profile (24.5 s), which
    // uses a fraction of the friction circle.
    assert!(plan < 0.5 * crate::trajectory::Profile::test4().duration());
}
