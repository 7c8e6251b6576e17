//! Cost of one `fmi2DoStep` of BldcMotor through the exported C function,
//! as a host sees it: the packaged FMU, loaded with the importer, stepped
//! at 1 ms with its inputs held. Target: under 100 ns per call.
use criterion::{criterion_group, criterion_main, Criterion};
use fmi2::import::Fmu;
use std::hint::black_box;

fn do_step(c: &mut Criterion) {
    let fmu = Fmu::load(&fmi2::package::package_built_unit("bldc_motor").unwrap()).unwrap();
    let vr = |name: &str| fmu.model_description().variable(name).unwrap().value_reference;
    let mut inst = fmu.instantiate("bench", false).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.set_real(&[vr("V_a"), vr("omega_m")], &[24.0, 100.0]).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    let h = 1e-3;
    let mut k = 0u64;
    c.bench_function("BldcMotor fmi2DoStep", |b| {
        b.iter(|| {
            inst.do_step(black_box(k as f64 * h), h).unwrap();
            k += 1;
        })
    });
}

criterion_group!(benches, do_step);
criterion_main!(benches);
