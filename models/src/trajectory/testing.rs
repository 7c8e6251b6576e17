//! Helpers the trajectory tests share: the scenarios, and references
//! independent of the module's evaluation.

use super::{Lap, Profile, TurnTest};
use crate::kinematics::Motion;
use crate::kinematics::Pose;
use crate::testing::assert_close;

pub fn assert_pose(actual: Pose, expected: Pose, tol: f64) {
    assert_close(actual.x, expected.x, tol);
    assert_close(actual.y, expected.y, tol);
    assert_close(actual.psi, expected.psi, tol);
}

/// Every named scenario, with the lap's two other shapes.
pub fn scenarios() -> Vec<(&'static str, Profile)> {
    vec![
        ("test2", Profile::test2()),
        ("test3", Profile::test3()),
        ("test4", Profile::test4()),
        ("test6a", Profile::test6a()),
        ("test6b", Profile::test6b()),
        ("test6c", Profile::test6c()),
        ("test6d", Profile::test6d()),
        ("test7", Profile::test7()),
        ("jerk_limited", Profile::jerk_limited()),
        ("jerk_limited_turn", jerk_limited_turn(0.7)),
        ("jerk_limited_turn_triangular", jerk_limited_turn(0.2)),
        ("lap", Profile::lap()),
        ("stadium", stadium()),
        ("slow_corners", slow_corners()),
    ]
}

/// Test 4 with `|v''| <= 0.25 m/s³` and `|ω''| <= j_omega`.
pub fn jerk_limited_turn(j_omega: f64) -> Profile {
    TurnTest { j_max: 0.25, j_omega_max: j_omega, ..TurnTest::TEST4 }.profile().unwrap()
}

pub fn stadium() -> Profile {
    Lap { width: 0.0, ..Default::default() }.profile().unwrap()
}

/// Corners of 0.5 m: `ω_max` holds the corner speed to 0.175 m/s.
pub fn slow_corners() -> Profile {
    Lap { radius: 0.5, ..Default::default() }.profile().unwrap()
}

/// Phase start times after the first, and the end.
pub fn boundaries(profile: &Profile) -> Vec<f64> {
    profile
        .phases()
        .iter()
        .scan(0.0, |t, p| {
            *t += p.duration;
            Some(*t)
        })
        .collect()
}

/// `∫ f(motion) dt` over the profile by the trapezoidal rule with `dt`.
pub fn integral(profile: &Profile, dt: f64, f: impl Fn(Motion) -> f64) -> f64 {
    let n = (profile.duration() / dt).ceil() as usize;
    let h = profile.duration() / n as f64;
    (0..n)
        .map(|k| {
            let t = k as f64 * h;
            0.5 * h * (f(profile.motion(t)) + f(profile.motion(t + h)))
        })
        .sum()
}

/// Eq. 5.2 by classical Runge–Kutta, `substeps` per phase, reading `v`
/// and `ω` from `motion`: a reference independent of the quadrature.
pub fn rk4(profile: &Profile, substeps: usize) -> Pose {
    let rates = |t: f64, psi: f64| {
        let m = profile.motion(t);
        [m.v * psi.cos(), m.v * psi.sin(), m.omega]
    };
    let mut q = profile.start();
    let mut t0 = 0.0;
    for phase in profile.phases() {
        let h = phase.duration / substeps as f64;
        for k in 0..substeps {
            let t = t0 + k as f64 * h;
            let k1 = rates(t, q.psi);
            let k2 = rates(t + h / 2.0, q.psi + h / 2.0 * k1[2]);
            let k3 = rates(t + h / 2.0, q.psi + h / 2.0 * k2[2]);
            let k4 = rates(t + h, q.psi + h * k3[2]);
            let step = |i: usize| h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
            q = Pose { x: q.x + step(0), y: q.y + step(1), psi: q.psi + step(2) };
        }
        t0 += phase.duration;
    }
    q
}
