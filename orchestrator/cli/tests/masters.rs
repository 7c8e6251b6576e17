//! The masters against analytic solutions.
mod common;

use common::{column, read_csv, run, system};

/// The coupled linear pair of two FirstOrder units,
/// x1' = -x1 + 2 x2, x2' = x1 - 3 x2, x(0) = (1, 0):
/// exact x(t) = e^{At} x(0) from A's distinct eigenvalues
/// l1,2 = -2 +- sqrt 3, e^{At} = (e^{l1 t}(A - l2) - e^{l2 t}(A - l1)) / (l1 - l2).
fn exact(t: f64) -> [f64; 2] {
    let a = [[-1.0, 2.0], [1.0, -3.0]];
    let (l1, l2) = (-2.0 + 3f64.sqrt(), -2.0 - 3f64.sqrt());
    let (e1, e2) = ((l1 * t).exp(), (l2 * t).exp());
    let m = |i: usize, j: usize| {
        let id = if i == j { 1.0 } else { 0.0 };
        (e1 * (a[i][j] - l2 * id) - e2 * (a[i][j] - l1 * id)) / (l1 - l2)
    };
    [m(0, 0), m(1, 0)]
}

const PAIR: &str = r#"
[experiment]
stop = 2.0

[components.a]
fmu = "{FirstOrder}"
parameters = { k = 1.0, g = 2.0, x0 = 1.0 }

[components.b]
fmu = "{FirstOrder}"
parameters = { k = 3.0, g = 1.0, x0 = 0.0 }

connections = ["a.y -> b.u", "b.y -> a.u"]
"#;

/// Largest error against the exact solution over all rows.
fn error(algorithm: &str, h: f64) -> f64 {
    let (_dir, path) = system(PAIR);
    let (out, dir) = run(&path, &["--algorithm", algorithm, "--step", &h.to_string()]);
    assert!(out.status.success(), "{}", common::stderr(&out));
    let (header, rows) = read_csv(&dir.join("results.csv"));
    let (t, x1, x2) = (
        column(&header, &rows, "time"),
        column(&header, &rows, "a.y"),
        column(&header, &rows, "b.y"),
    );
    assert_eq!(*t.last().unwrap(), 2.0, "the run ends exactly at the stop time");
    t.iter()
        .zip(x1.iter().zip(&x2))
        .map(|(t, (x1, x2))| {
            let e = exact(*t);
            (x1 - e[0]).abs().max((x2 - e[1]).abs())
        })
        .fold(0.0, f64::max)
}

fn observed_orders(algorithm: &str) -> Vec<f64> {
    let errors: Vec<f64> = [0.02, 0.01, 0.005].iter().map(|h| error(algorithm, *h)).collect();
    errors.windows(2).map(|w| (w[0] / w[1]).log2()).collect()
}

#[test]
fn jacobi_converges_at_first_order() {
    for p in observed_orders("jacobi") {
        assert!((0.9..=1.1).contains(&p), "observed order {p}");
    }
}

#[test]
fn gauss_seidel_converges_at_first_order() {
    for p in observed_orders("gauss-seidel") {
        assert!((0.9..=1.1).contains(&p), "observed order {p}");
    }
}

#[test]
fn jacobi_on_threads_equals_serial_bit_for_bit() {
    let (_dir, path) = system(PAIR);
    let (a, out_a) = run(&path, &["--algorithm", "jacobi"]);
    assert!(a.status.success());
    let serial = std::fs::read(out_a.join("results.csv")).unwrap();
    let (b, out_b) = run(&path, &["--algorithm", "jacobi", "--threads", "2"]);
    assert!(b.status.success());
    assert_eq!(std::fs::read(out_b.join("results.csv")).unwrap(), serial);
}

#[test]
fn a_multi_rate_component_holds_its_output_between_its_steps() {
    // b steps every 4 macro steps of 0.05 s, with a communication step of 0.2 s.
    let toml = PAIR.replace(
        "fmu = \"{FirstOrder}\"\nparameters = { k = 3.0",
        "fmu = \"{FirstOrder}\"\nevery = 4\nparameters = { k = 3.0",
    );
    let (_dir, path) = system(&toml);
    let (out, dir) = run(&path, &["--step", "0.05"]);
    assert!(out.status.success(), "{}", common::stderr(&out));
    let (header, rows) = read_csv(&dir.join("results.csv"));
    let x2 = column(&header, &rows, "b.y");
    assert_eq!(rows.len(), 41);
    for block in x2[1..].chunks(4) {
        assert!(block.iter().all(|v| *v == block[0]), "held between steps: {block:?}");
    }
    assert_ne!(x2[1], x2[5]);
}

#[test]
fn a_resolvable_algebraic_loop_reaches_its_fixed_point_at_initialization() {
    // u = y + 1, y = 0.5 u: the fixed point is u = 2, y = 1.
    let (_dir, path) = system(
        r#"
[experiment]
stop = 0.1
step = 0.1
[components.g]
fmu = "{Gain}"
parameters = { K = 0.5 }
connections = [{ from = "g.y", to = "g.u", offset = 1.0 }]
"#,
    );
    let (out, dir) = run(&path, &[]);
    assert!(out.status.success(), "{}", common::stderr(&out));
    let (header, rows) = read_csv(&dir.join("results.csv"));
    let y0 = column(&header, &rows, "g.y")[0];
    assert!((y0 - 1.0).abs() < 1e-9, "y(0) = {y0}");
}
