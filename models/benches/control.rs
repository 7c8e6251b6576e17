//! The speed-controller design (thesis ch. 7.3–7.4): the requirement figures
//! of eq. 7.22–7.28, the analysis of eq. 7.30 in continuous time and sampled
//! at 50 ms (frequency figures, exact step and ramp responses), the full
//! side-by-side report, and the synthesis at the thesis's Ts = 0.05 s (which
//! fails there and searches Ts downward).
use agv_models::loop_design::{
    analyse, synthesise, ContinuousLoop, LoopReport, Plant, Requirements, SampledLoop,
    Specification,
};
use agv_models::speed_controller::Controller;
use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;

fn control(c: &mut Criterion) {
    let (plant, spec) = (Plant::default(), Specification::default());
    let mut group = c.benchmark_group("control");
    group.bench_function("requirements", |b| {
        b.iter(|| Requirements::new(black_box(&spec), black_box(&plant)).unwrap())
    });
    group.bench_function("analyse eq. 7.30 continuous", |b| {
        b.iter(|| {
            let l = ContinuousLoop::new(plant, Controller::eq7_30()).unwrap();
            analyse(&l, black_box(&spec)).unwrap()
        })
    });
    group.bench_function("analyse eq. 7.30 sampled", |b| {
        b.iter(|| {
            let l = SampledLoop::tustin(plant, Controller::eq7_30(), spec.Ts).unwrap();
            analyse(&l, black_box(&spec)).unwrap()
        })
    });
    group.bench_function("report eq. 7.30", |b| {
        b.iter(|| LoopReport::new(plant, Controller::eq7_30(), black_box(spec)).unwrap())
    });
    group.sample_size(10);
    group.bench_function("synthesis at Ts = 0.05 s", |b| {
        b.iter(|| synthesise(black_box(&plant), black_box(&spec)).unwrap())
    });
    group.finish();
}

criterion_group!(benches, control);
criterion_main!(benches);
