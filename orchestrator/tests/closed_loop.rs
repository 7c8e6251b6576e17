//! The closed loop of ch. 7.4 in co-simulation (issue 6): the real
//! systems/closed_loop.toml (Trajectory, two SpeedControllers, BldcMotors
//! and Gearboxes, AgvBody) run through `agvsim`.
mod common;

use common::{column, project_system, read_csv, run};

/// A run's results.csv.
struct Results {
    header: Vec<String>,
    rows: Vec<Vec<f64>>,
}

impl Results {
    fn column(&self, name: &str) -> Vec<f64> {
        column(&self.header, &self.rows, name)
    }

    fn last(&self, name: &str) -> f64 {
        *self.column(name).last().unwrap()
    }
}

/// Runs closed_loop.toml with the file `edits` and the command-line `args`.
fn closed_loop(edits: &[(&str, &str)], args: &[&str]) -> Results {
    let (_dir, path) = project_system("closed_loop.toml", edits);
    let (out, dir) = run(&path, args);
    assert!(out.status.success(), "{}", common::stderr(&out));
    let (header, rows) = read_csv(&dir.join("results.csv"));
    Results { header, rows }
}

/// Test 4 in closed loop ends within 10 cm of the nominal end point.
#[test]
fn test_4_ends_within_10_cm_of_the_nominal_end_point() {
    let r = closed_loop(&[], &[]);
    let error = (r.last("body.x") - r.last("traj.x")).hypot(r.last("body.y") - r.last("traj.y"));
    let heading = (r.last("body.psi") - r.last("traj.psi")).to_degrees();
    println!(
        "test 4 in closed loop: end point {error:.4} m from the nominal, heading {heading:.3} deg"
    );
    assert!(error < 0.10, "{error} m");
}

/// Macro steps of 1 ms and 0.25 ms (the same physics: omega_t is a fixed
/// parameter of the system) give motor speeds within 1 % of the peak
/// speed of each other over test 4.
#[test]
fn macro_steps_of_1_and_0_25_ms_give_the_same_motor_speeds() {
    let coarse = closed_loop(&[], &[]);
    let fine = closed_loop(&[], &["--step", "2.5e-4"]);
    // Recorded every 10 steps: every 10 ms and every 2.5 ms.
    let (tc, tf) = (coarse.column("time"), fine.column("time"));
    assert_eq!(tf.len(), 4 * (tc.len() - 1) + 1);
    for motor in ["gear_L.omega_m", "gear_R.omega_m"] {
        let (c, f) = (coarse.column(motor), fine.column(motor));
        let peak = c.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let worst = (0..c.len()).map(|k| (c[k] - f[4 * k]).abs()).fold(0.0, f64::max);
        println!(
            "{motor}: peak {peak:.2} rad/s, 1 ms and 0.25 ms differ by at most {worst:.4} rad/s"
        );
        assert!((tc[tc.len() - 1] - tf[tf.len() - 1]).abs() < 1e-9);
        assert!(peak > 200.0, "test 4 cruises at 250 rad/s at the motor: {peak}");
        assert!(worst <= 0.01 * peak, "{motor}: {worst} rad/s against a peak of {peak}");
    }
}

/// At rest with a zero reference for 2 s the wheels stay still and the
/// gearboxes' friction does not chatter (flip sign from step to step).
#[test]
fn at_rest_with_a_zero_reference_the_wheels_stay_still_without_chatter() {
    let r = closed_loop(
        &[("every = 10", "every = 1")],
        &["--set", "traj.v_max=0", "--set", "traj.turn_angle=0", "--stop", "2"],
    );
    for wheel in ["body.omega_L", "body.omega_R"] {
        let worst = r.column(wheel).iter().fold(0.0f64, |m, v| m.max(v.abs()));
        println!("{wheel}: at most {worst:.3e} rad/s");
        assert!(worst < 1e-3, "{wheel}: {worst} rad/s");
    }
    // The settling robot rocks the wheels slowly (a sign change every 0.1 s
    // or so, decaying from 1e-5 N.m); chatter would flip the sign on
    // consecutive steps.
    for gear in ["gear_L.tau_f", "gear_R.tau_f"] {
        let tau_f = r.column(gear);
        let changes: Vec<usize> =
            (1..tau_f.len()).filter(|&k| tau_f[k - 1] * tau_f[k] < 0.0).collect();
        let closest = changes.windows(2).map(|w| w[1] - w[0]).min().unwrap_or(usize::MAX);
        let peak = tau_f.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        println!(
            "{gear}: {} sign changes in {} steps, at least {closest} steps apart; |tau_f| <= {peak:.2e} N.m",
            changes.len(),
            tau_f.len() - 1
        );
        assert!(closest > 10, "{gear} chatters: sign changes {closest} steps apart");
    }
}
