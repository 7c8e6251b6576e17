//! Inverse solves per second on one core (the target is in `cargo xtask
//! bench`'s table): the design robot on test 4's turn, sampled along the
//! profile so every solve sees a different motion, plus the same with the
//! bearing friction's fixed-point iteration on.
use agv_models::environment::{Slope, Tow};
use agv_models::inverse::InverseModel;
use agv_models::kinematics::Motion;
use agv_models::robot::{BearingFriction, Robot};
use agv_models::trajectory::Profile;
use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use std::hint::black_box;

fn samples() -> Vec<(Motion, f64)> {
    let profile = Profile::test4();
    let n = 1000;
    (0..n)
        .map(|i| {
            let t = profile.duration() * i as f64 / n as f64;
            (profile.motion(t), profile.pose(t).psi)
        })
        .collect()
}

fn solve(c: &mut Criterion) {
    let samples = samples();
    let slope = Slope { angle: 0.05, fall_direction: 0.3 };
    let mut group = c.benchmark_group("inverse");
    group.throughput(Throughput::Elements(samples.len() as u64));
    for (name, bearing) in
        [("solve", None), ("solve with bearing friction", Some(BearingFriction::default()))]
    {
        let model = InverseModel { bearing, ..InverseModel::new(&Robot::design()) };
        group.bench_function(name, |b| {
            b.iter(|| {
                for (motion, psi) in &samples {
                    black_box(model.solve(
                        black_box(motion),
                        slope.gravity(9.81, *psi),
                        &Tow::default(),
                    ));
                }
            })
        });
    }
    group.finish();
}

criterion_group!(benches, solve);
criterion_main!(benches);
