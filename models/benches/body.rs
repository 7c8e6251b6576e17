//! AgvBody's model alone on ch. 5 test 4 (24.49 s) driven by recorded
//! torques (the inverse model's, computed beforehand at each 1 ms
//! communication step), on one core; `cargo xtask bench` turns the time
//! into microseconds per communication step against its target. The same
//! with the real robot's four castors
//! (`castor_layout = four`, 23 states instead of 19), and with castor
//! friction on (the closed loop's setting: the swivels' stiction is the
//! stiffest mode), and with the upper volume on its springs (25 states),
//! and with a 260 kg truck docked over the axle (the 6 × 6 solve of
//! `body::truck` in every evaluation; the robot alone's torques move it
//! slower, which does not change the cost). Prints the internal
//! steps and right-hand-side evaluations of one run of each.
#![allow(non_snake_case)]

use agv_models::body::{Body, BodyInputs, BodyParameters, CastorLayout, UpperVolumeSprings};
use agv_models::cart::Cart;
use agv_models::environment::{Slope, Tow};
use agv_models::inverse::InverseModel;
use agv_models::kinematics::Pose;
use agv_models::robot::Robot;
use agv_models::trajectory::Profile;
use criterion::{criterion_group, criterion_main, Criterion};

const H: f64 = 1e-3;

fn recorded_torques() -> Vec<(f64, f64)> {
    let profile = Profile::test4();
    let inverse = InverseModel::new(&Robot::design());
    let steps = (profile.duration() / H).round() as usize;
    (0..steps)
        .map(|k| {
            let t = k as f64 * H;
            let g = Slope::default().gravity(9.81, profile.pose(t).psi);
            let s = inverse.solve(&profile.motion(t), g, &Tow::default());
            (s.tau_L, s.tau_R)
        })
        .collect()
}

fn run(torques: &[(f64, f64)], params: BodyParameters) -> Body {
    let mut body = Body::new(&Robot::design(), params, Pose::default()).unwrap();
    for &(tau_L, tau_R) in torques {
        body.step(BodyInputs { tau_L, tau_R, mu_scale: 1.0 }, H).unwrap();
    }
    body
}

fn test_4(c: &mut Criterion) {
    let torques = recorded_torques();
    let four = BodyParameters { castor_layout: CastorLayout::Four, ..Default::default() };
    let friction = BodyParameters { castor_friction: true, ..Default::default() };
    let springs = UpperVolumeSprings { enabled: true, ..Default::default() };
    let springs = BodyParameters { springs, ..Default::default() };
    let cart = Cart { m_L: 260.0, I_Lzz: 45.07, ..Cart::NONE };
    let truck = BodyParameters { cart, ..Default::default() };
    let cases = [
        ("test 4 (24.49 s simulated)", BodyParameters::default()),
        ("test 4, four castors (24.49 s simulated)", four),
        ("test 4, castor friction (24.49 s simulated)", friction),
        ("test 4, upper volume springs (24.49 s simulated)", springs),
        ("test 4, docked 260 kg truck (24.49 s simulated)", truck),
    ];
    for (name, params) in cases {
        let stats = run(&torques, params).stats();
        println!(
            "{name}, {} communication steps of 1 ms: {} accepted and {} rejected internal steps, {} right-hand-side evaluations",
            stats.communication_steps, stats.accepted_steps, stats.rejected_steps, stats.rhs_evaluations
        );
    }
    let mut group = c.benchmark_group("body");
    group.sample_size(10);
    for (name, params) in cases {
        group.bench_function(name, |b| b.iter(|| run(&torques, params)));
    }
    group.finish();
}

criterion_group!(benches, test_4);
criterion_main!(benches);
