//! Cost of one `fmi2DoStep` of SpeedController through the exported C
//! function, as a host sees it: the packaged FMU, loaded with the importer,
//! stepped at `h = Ts/50 = 1 ms` (one step in 50 takes a sample) and at
//! `h = Ts` (every step takes one), inputs held.
use criterion::{criterion_group, criterion_main, Criterion};
use fmi2::import::Fmu;
use std::hint::black_box;

fn do_step(c: &mut Criterion) {
    let fmu = Fmu::load(&fmi2::package::package_built_unit("speed_controller").unwrap()).unwrap();
    let vr = |name: &str| fmu.model_description().variable(name).unwrap().value_reference;
    for (label, h) in [("h = 1 ms", 1e-3), ("h = Ts", 0.05)] {
        let mut inst = fmu.instantiate("bench", false).unwrap();
        inst.setup_experiment(None, 0.0, None).unwrap();
        inst.set_real(&[vr("omega_ref"), vr("omega_meas")], &[100.0, 99.0]).unwrap();
        inst.enter_initialization_mode().unwrap();
        inst.exit_initialization_mode().unwrap();
        let mut k = 0u64;
        c.bench_function(&format!("SpeedController fmi2DoStep, {label}"), |b| {
            b.iter(|| {
                inst.do_step(black_box(k as f64 * h), h).unwrap();
                k += 1;
            })
        });
    }
}

criterion_group!(benches, do_step);
criterion_main!(benches);
