//! The safe-limits envelope of the default 27 load cases (3 carts x 3
//! slopes x 3 friction values, each uphill, downhill and across), from the
//! bisections through the CSV to the 27 SVGs (the target is in `cargo
//! xtask bench`'s table).
use agvsim::envelope::{self, EnvelopeOptions};
use clap::Parser;
use criterion::{criterion_group, criterion_main, Criterion};

#[derive(Parser)]
struct Command {
    #[command(flatten)]
    options: EnvelopeOptions,
}

fn default_envelope(c: &mut Criterion) {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().to_str().unwrap();
    let command = Command::parse_from(["envelope", "--out", out]);
    let mut group = c.benchmark_group("envelope");
    group.sample_size(20);
    group.bench_function("3 carts x 3 slopes x 3 mu, 3 headings", |b| {
        b.iter(|| envelope::run(&command.options).unwrap())
    });
    group.finish();
}

criterion_group!(benches, default_envelope);
criterion_main!(benches);
