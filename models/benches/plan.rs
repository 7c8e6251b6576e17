//! Planning time (the target is in `cargo xtask bench`'s table, issue 18:
//! under 50 ms): test 4's path at ds = 0.01 m for the design robot, flat,
//! no cart, friction limits only, every repetition of the linearisation.
use agv_models::environment::Slope;
use agv_models::inverse::InverseModel;
use agv_models::path::Path;
use agv_models::plan::{plan, Options, Vehicle};
use agv_models::robot::Robot;
use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;

fn planning(c: &mut Criterion) {
    let path = Path::test4();
    let vehicle = Vehicle::new(InverseModel::new(&Robot::design()), Slope::default(), None);
    let mut group = c.benchmark_group("plan");
    group.sample_size(20);
    group.bench_function("test 4, ds = 0.01 m", |b| {
        b.iter(|| black_box(plan(black_box(&path), &vehicle, &Options { ds: 0.01 }).unwrap()))
    });
    group.finish();
}

criterion_group!(benches, planning);
criterion_main!(benches);
