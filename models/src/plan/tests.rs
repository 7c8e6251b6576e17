//! The planner's premises and guarantees: the inverse model is affine in
//! `(s̈, ṡ²)` at fixed `s` once the non-affine parts are off; every sample
//! of a plan, fed back through the full inverse model, keeps every limit;
//! the plan rides a limit almost everywhere; an infeasible start is named.

use super::*;
use crate::contact::VerticalFriction;
use crate::robot::Robot;

fn vehicle() -> Vehicle {
    Vehicle::new(InverseModel::new(&Robot::design()), Slope::default(), None)
}

/// `q(u, x)` of the solve the constraints read (forces and wheel torques).
fn q(v: &Vehicle, p: &Point, u: f64, x: f64) -> Vec<f64> {
    let s = v.solve(p, u, x);
    let f = s.forces;
    [f.f_c1, f.f_c2].concat().into_iter().chain([f.f_t3z, s.tau_L, s.tau_R]).collect()
}

/// The largest deviation of `q` at `(u, x)` from the plane through
/// `(u0, 1)`, `(u0 + 1, 1)`, `(u0, 2)`, relative to the largest quantity;
/// all four points on one castor sub-model.
fn nonlinearity(v: &Vehicle, p: &Point, u0: f64, (u, x): (f64, f64)) -> f64 {
    let front = v.solve(p, u0, 1.0).castor_front;
    for (a, b) in [(u0 + 1.0, 1.0), (u0, 2.0), (u, x)] {
        assert_eq!(v.solve(p, a, b).castor_front, front, "({a}, {b}) on the other castor");
    }
    let (q0, qu, qx) = (q(v, p, u0, 1.0), q(v, p, u0 + 1.0, 1.0), q(v, p, u0, 2.0));
    let actual = q(v, p, u, x);
    let scale = actual.iter().fold(0.0f64, |m, a| m.max(a.abs()));
    (0..q0.len())
        .map(|k| {
            let fitted = q0[k] + (u - u0) * (qu[k] - q0[k]) + (x - 1.0) * (qx[k] - q0[k]);
            (fitted - actual[k]).abs()
        })
        .fold(0.0, f64::max)
        / scale
}

#[test]
fn the_forces_are_affine_in_s_ddot_and_s_dot_squared_without_the_non_affine_parts() {
    // Half way along test 4's entry clothoid: κ = 0.175 1/m, κ' = 0.35
    // 1/m², so every term of ω, ω', v ω, ω² is present.
    let p = Point { s: 7.0, kappa: 0.175, kappa_prime: 0.35, psi: 0.0875 };
    let mut v = vehicle();
    v.model.vertical_friction = VerticalFriction { c: 0.0, mu_coulomb: 0.0, ..Default::default() };
    // The castors' static penetrations (Hertz) pitch the robot by a
    // load-dependent angle: rigid contacts take that out.
    v.model.castors.wheel_contact.k *= 1e9;
    v.model.castors.castor_contact.k *= 1e9;
    // Braking (front castor, u < 0.67 m/s² here) and accelerating (the
    // rear castor takes over): affine on each side, not across.
    for (u0, point) in
        [(-2.0, (-3.3, 3.7)), (-2.0, (-0.5, 0.2)), (2.0, (4.1, 3.7)), (2.0, (1.2, 6.0))]
    {
        let e = nonlinearity(&v, &p, u0, point);
        assert!(e < 1e-9, "{point:?}: {e:e}");
    }
    // The default model's vertical friction c ω f_cz = c κ √x f_cz is not:
    // a visible departure, which is why the planner iterates.
    assert!(nonlinearity(&vehicle(), &p, -2.0, (-2.0, 6.0)) > 1e-6);
}

/// Every sample within 1e-3 of every limit, and a limit within 1 % at 95 %
/// of the samples; returns the plan.
fn check(path: &Path, v: &Vehicle) -> Plan {
    let plan = plan(path, v, &Options::default()).unwrap();
    // The repetition settles (or chatters by less than 1e-4 of the time
    // where a limit curve climbs steeply, see the module doc).
    assert!(plan.change <= 1e-4, "the linearisation settled: {}", plan.change);
    let mut tight = 0;
    for (sample, ps) in plan.samples.iter().zip(&plan.points) {
        let x = sample.v * sample.v;
        // At a joint, both sides' κ'.
        for p in ps {
            let sol = v.solve(p, sample.v_dot, x);
            for (c, ratio) in v.usage(p, x, &sol) {
                let unloaded = matches!(c, Constraint::Lift(_) | Constraint::Castor) && ratio > 0.0;
                assert!(
                    ratio <= 1.0 + 1e-3 && !unloaded,
                    "{} at s = {}: {ratio} {:?} {:?}",
                    c.name(),
                    p.s,
                    sol.forces.f_t3z,
                    (sample.v_dot, x, sol.castor_front)
                );
            }
        }
        if sample.ratio >= 0.99 {
            tight += 1;
        }
    }
    let share = tight as f64 / plan.samples.len() as f64;
    assert!(share >= 0.95, "{share}");
    plan
}

#[test]
fn test_4s_plan_keeps_every_limit_and_rides_one() {
    let plan = check(&Path::test4(), &vehicle());
    // Friction is the only limit of the bare robot.
    assert!(plan.samples.iter().all(|s| matches!(s.active, Constraint::Friction(_))));
}

#[test]
fn with_motor_limits_and_a_cart_the_plan_keeps_them_too() {
    let mut v = vehicle();
    // 1.5 N m and 300 rad/s at the motor (12 rad/s at the wheel, 1.2 m/s):
    // the bare robot's unlimited lap needs 5.6 N m and 1075 rad/s.
    v.model.tau_m_max = 1.5;
    v.speed_max = 300.0;
    v.cart = Some(crate::cart::Cart { m_L: 80.0, I_Lzz: 10.0, c_rr: 0.02, ..Default::default() });
    let plan = check(&Path::lap(), &v);
    let names: Vec<String> = plan.stretches().iter().map(|s| s.2.name()).collect();
    for limit in ["torque", "motor_speed"] {
        assert!(names.iter().any(|n| n.starts_with(limit)), "{names:?}");
    }
}

#[test]
fn an_infeasible_start_names_the_limit_and_where() {
    // 35° is past atan(0.6 · 0.9) = 28.4°: even at rest the wheels would
    // slip on a slope that steep, heading downhill.
    let mut v = vehicle();
    v.slope = Slope { angle: 35f64.to_radians(), fall_direction: 0.0 };
    let e = plan(&Path::test4(), &v, &Options::default()).unwrap_err();
    assert!(e.contains("unsafe even at rest at s = ") && e.contains("friction_"), "{e}");
}
