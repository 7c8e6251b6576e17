//! Ch. 5 agreement (issue 5): the real systems/validation_ch5.toml (fig. 5.1,
//! Trajectory -> InverseDynamics -> AgvBody open loop) run through `agvsim`
//! for test 4 and, by `--set`, tests 2, 3, 6a-6d and 7. The real path must end
//! within 2 % of the distance travelled from the nominal end point with the
//! heading within 1 degree; test 7 (spin in place) within 1 degree and 2 cm
//! of its start.
mod common;

use common::{column, project_system, read_csv, run};

/// End of a run: nominal and real pose, and the nominal distance travelled.
#[derive(Debug)]
struct End {
    nominal: [f64; 3],
    real: [f64; 3],
    distance: f64,
}

impl End {
    fn position_error(&self) -> f64 {
        (self.real[0] - self.nominal[0]).hypot(self.real[1] - self.nominal[1])
    }

    fn heading_error_deg(&self) -> f64 {
        (self.real[2] - self.nominal[2]).to_degrees().abs()
    }
}

/// Runs the system with `args` (`--set`, `--stop`) and reads its end.
fn scenario(name: &str, args: &[&str]) -> End {
    let (_dir, path) = project_system("validation_ch5.toml", &[]);
    let started = std::time::Instant::now();
    let (out, dir) = run(&path, args);
    assert!(out.status.success(), "{name}: {}", common::stderr(&out));
    let path_plot = std::fs::read_to_string(dir.join("path.svg")).unwrap();
    for series in ["traj.y vs traj.x", "body.y vs body.x"] {
        assert!(path_plot.contains(series), "{name}: path.svg lacks {series}");
    }
    let (header, rows) = read_csv(&dir.join("results.csv"));
    let col = |n: &str| column(&header, &rows, n);
    let (tx, ty) = (col("traj.x"), col("traj.y"));
    let distance =
        tx.windows(2).zip(ty.windows(2)).map(|(x, y)| (x[1] - x[0]).hypot(y[1] - y[0])).sum();
    let last = |c: Vec<f64>| *c.last().unwrap();
    let end = End {
        nominal: [last(tx), last(ty), last(col("traj.psi"))],
        real: [last(col("body.x")), last(col("body.y")), last(col("body.psi"))],
        distance,
    };
    eprintln!(
        "{name}: {:.2?}; nominal end {:?}, real end {:?}, travelled {:.4} m, position error {:.4} m ({:.3} %), heading error {:.4} deg",
        started.elapsed(),
        end.nominal,
        end.real,
        end.distance,
        end.position_error(),
        100.0 * end.position_error() / end.distance,
        end.heading_error_deg()
    );
    end
}

/// The bound of a test with a turn: 2 % of the distance, 1 degree.
fn assert_agrees(name: &str, args: &[&str]) {
    let end = scenario(name, args);
    assert!(
        end.position_error() <= 0.02 * end.distance,
        "{name}: the real path ends {:.4} m from the nominal end, more than 2 % of {:.4} m: {end:?}",
        end.position_error(),
        end.distance
    );
    assert!(
        end.heading_error_deg() <= 1.0,
        "{name}: heading off by {:.4} deg: {end:?}",
        end.heading_error_deg()
    );
}

#[test]
fn test_2_ends_on_the_nominal_pose() {
    let args =
        ["--set", "traj.turn_angle=0", "--set", "traj.v_max=0.1", "--set", "traj.t_cruise=3"];
    assert_agrees("test 2", &[&args[..], &["--stop", "8.8"]].concat());
}

#[test]
fn test_3_ends_on_the_nominal_pose() {
    let args =
        ["--set", "traj.turn_angle=0", "--set", "traj.v_max=1.0", "--set", "traj.t_cruise=3"];
    assert_agrees("test 3", &[&args[..], &["--stop", "16"]].concat());
}

#[test]
fn test_4_ends_on_the_nominal_pose() {
    assert_agrees("test 4", &[]);
}

/// The longest turn (31 s at 0.05 rad/s): a yaw-moment error shows here
/// first (see `models::body::wheel_contact` on the camber spin).
#[test]
fn test_6a_ends_on_the_nominal_pose() {
    assert_agrees("test 6a", &["--set", "traj.omega_max=0.05", "--stop", "50.6"]);
}

#[test]
fn test_6b_ends_on_the_nominal_pose() {
    assert_agrees("test 6b", &["--set", "traj.v_max=0.5", "--stop", "20.5"]);
}

#[test]
fn test_6c_ends_on_the_nominal_pose() {
    assert_agrees("test 6c", &["--set", "traj.a_max=2", "--stop", "17.5"]);
}

#[test]
fn test_6d_ends_on_the_nominal_pose() {
    assert_agrees("test 6d", &["--set", "traj.alpha_max=1.4", "--stop", "23.75"]);
}

#[test]
fn test_7_spins_in_place() {
    let end =
        scenario("test 7", &["--set", "traj.v_max=0", "--set", "traj.t_cruise=0", "--stop", "7.5"]);
    let from_start = end.real[0].hypot(end.real[1]);
    assert!(from_start <= 0.02, "test 7: ends {from_start:.4} m from its start: {end:?}");
    assert!(
        end.heading_error_deg() <= 1.0,
        "test 7: heading off by {:.4} deg: {end:?}",
        end.heading_error_deg()
    );
}

/// Convergence (issue 5): halving AgvBody's solver tolerances changes the
/// final pose of test 4 by under 1 mm.
#[test]
fn halving_the_solver_tolerances_moves_the_test_4_end_by_under_a_millimetre() {
    let default = scenario("test 4", &[]);
    let tight = scenario(
        "test 4, tolerances halved",
        &["--set", "body.rtol=5e-7", "--set", "body.atol=5e-9"],
    );
    let moved = (default.real[0] - tight.real[0]).hypot(default.real[1] - tight.real[1]);
    println!("test 4: halving rtol and atol moves the end by {moved:.3e} m");
    assert!(moved < 1e-3, "{moved}");
    assert!((default.real[2] - tight.real[2]).abs() < 1e-4);
}
