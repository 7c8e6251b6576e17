//! Ch. 5 agreement: the real systems/validation_ch5.toml (fig. 5.1,
//! Trajectory -> InverseDynamics -> AgvBody open loop) run through `agvsim`
//! for test 4 and, by `--set`, tests 2, 3, 6a-6d and 7.
//!
//! The thesis asks for 2 % of the distance and a degree. The two models
//! carry the same masses and castor geometry, so the bounds here are the
//! effects neither model shares, each measured by switching it off or
//! halving it (`the_test_4_error_budget`), with a margin of about two:
//!
//! - the wheels' width: the forward model's wheels are 5 cm cylinders whose
//!   pressure centres move across the tread as the chassis rolls under its
//!   asymmetric load (y_m = -7.3 mm: the right wheel is 17 N heavier), so
//!   the traction forces act 0.07 mm off the inverse model's `+-b1`. Under
//!   the ±0.25 m/s² ramps that is a yaw moment of about 2 mN·m, which
//!   yaws a straight run by up to 0.035 deg and back: 5 mm sideways on
//!   test 3's 10 m. A wheel a hundredth as wide leaves under 1.5 mm.
//! - the regularised stiction (Adams's, table 3.11: v_s = 1 cm/s): every
//!   force at a wheel needs a creep of the contact, about 0.1 mm/s per
//!   per cent of friction used; on test 4 it loses 5-6 mm along the path.
//! - the contacts' compliance beyond the pitch onto the castor (which the
//!   inverse model has): the chassis pitches and rolls under the loads'
//!   changes; ten times stiffer contacts move test 4's end by 1.5 mm.
//! - the coupling step (1 ms, the torques held over it) moves the end by
//!   0.7 mm; the recording interval none (the end is the state at the
//!   stop time, and the robot rests for a second before it).
//!
//! The rolling radius under load is not a term: the forward model's
//! wheel rolls on its undeformed rim (`wheel_contact`), at `R`, as the
//! inverse model assumes.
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

/// Runs the scenario and checks its end against `metres` and `degrees`.
fn assert_agrees(name: &str, args: &[&str], metres: f64, degrees: f64) -> End {
    let end = scenario(name, args);
    assert!(
        end.position_error() <= metres,
        "{name}: the real path ends {:.4} m from the nominal end, more than {metres} m: {end:?}",
        end.position_error(),
    );
    assert!(
        end.heading_error_deg() <= degrees,
        "{name}: heading off by {:.4} deg, more than {degrees}: {end:?}",
        end.heading_error_deg()
    );
    // The thesis's own bound, which these are far inside.
    assert!(end.position_error() <= 0.02 * end.distance && end.heading_error_deg() <= 1.0);
    end
}

/// Test 4 (table 5.1): a 90 degree turn, 18.5 m in all. It ends 4 mm and
/// 0.002 deg off; its budget's terms are each under 6 mm.
const TEST_4: (f64, f64) = (0.010, 0.02);

#[test]
fn test_2_ends_on_the_nominal_pose() {
    let args =
        ["--set", "traj.turn_angle=0", "--set", "traj.v_max=0.1", "--set", "traj.t_cruise=3"];
    // 0.64 m at 0.1 m/s: the same ramps as test 3, but a tenth of its
    // distance covered while yawed, so a tenth of its sideways drift.
    assert_agrees("test 2", &[&args[..], &["--stop", "8.8"]].concat(), 0.001, 0.01);
}

#[test]
fn test_3_ends_on_the_nominal_pose() {
    let args =
        ["--set", "traj.turn_angle=0", "--set", "traj.v_max=1.0", "--set", "traj.t_cruise=3"];
    // 10 m straight: the wheels' width yaws it by up to 0.035 deg during
    // the ramps and back, which leaves it 5 mm to the side, heading true.
    assert_agrees("test 3", &[&args[..], &["--stop", "16"]].concat(), 0.010, 0.01);
}

#[test]
fn test_4_ends_on_the_nominal_pose() {
    assert_agrees("test 4", &[], TEST_4.0, TEST_4.1);
}

/// Both models apply the same drive law for either layout, so test 4
/// agrees as well with the rotors lumped on the axles (the Adams model's
/// layout), a Boolean robot quantity set on both units.
#[test]
fn test_4_ends_on_the_nominal_pose_with_the_coaxial_drive_too() {
    let args = [
        "--set",
        "inv.transmission.coaxial_drive=true",
        "--set",
        "body.transmission.coaxial_drive=true",
    ];
    assert_agrees("test 4, coaxial", &args, TEST_4.0, TEST_4.1);
}

/// Test 4 with the upper volume on its springs (AgvBody's
/// `upper_volume_springs`, the default 5e5 N/m and damping ratio 0.2): the
/// inverse model has no springs, so they are one more term the models do
/// not share. Stiff, they move the end by tens of micrometres (the body
/// module's `test_4_on_the_springs_ends_within_the_ch5_bounds`: 35 µm),
/// so test 4's bounds hold unchanged.
#[test]
fn test_4_with_the_upper_volume_springs_ends_on_the_nominal_pose() {
    let springs = ["--set", "body.upper_volume_springs=true"];
    let end = assert_agrees("test 4, upper volume springs", &springs, TEST_4.0, TEST_4.1);
    let rigid = scenario("test 4", &[]);
    assert!(moved(&end, &rigid) < 1e-3, "{}", moved(&end, &rigid));
}

/// Tests 6a-6d change one figure of test 4's turn: its bounds hold, but
/// for 6a's position. 6a is the longest turn (31 s at 0.05 rad/s, 44.6 m
/// in all): a yaw moment the models do not share would make it drift, and
/// its heading ends as true as test 4's. The wheels' width, which grows
/// with the distance run on the asymmetric load, takes it 20 mm off (6 mm
/// with wheels a hundredth as wide), so its bound is test 4's per metre
/// of path (24 mm), doubled.
#[test]
fn test_6a_ends_on_the_nominal_pose() {
    let args = ["--set", "traj.omega_max=0.05", "--stop", "50.6"];
    assert_agrees("test 6a", &args, 2.0 * TEST_4.0 * 44.6 / 18.5, TEST_4.1);
}

#[test]
fn test_6b_ends_on_the_nominal_pose() {
    assert_agrees("test 6b", &["--set", "traj.v_max=0.5", "--stop", "20.5"], TEST_4.0, TEST_4.1);
}

#[test]
fn test_6c_ends_on_the_nominal_pose() {
    assert_agrees("test 6c", &["--set", "traj.a_max=2", "--stop", "17.5"], TEST_4.0, TEST_4.1);
}

#[test]
fn test_6d_ends_on_the_nominal_pose() {
    assert_agrees(
        "test 6d",
        &["--set", "traj.alpha_max=1.4", "--stop", "23.75"],
        TEST_4.0,
        TEST_4.1,
    );
}

#[test]
fn test_7_spins_in_place() {
    let end =
        scenario("test 7", &["--set", "traj.v_max=0", "--set", "traj.t_cruise=0", "--stop", "7.5"]);
    // No translation to err in; the heading ends within test 4's bound.
    let from_start = end.real[0].hypot(end.real[1]);
    assert!(from_start <= 0.001, "test 7: ends {from_start:.4} m from its start: {end:?}");
    assert!(
        end.heading_error_deg() <= TEST_4.1,
        "test 7: heading off by {:.4} deg: {end:?}",
        end.heading_error_deg()
    );
}

/// Convergence: halving AgvBody's solver tolerances (1e-6, 1e-8) changes
/// the final pose of test 4 by under 1e-9 m (the bound the body's speed-ups
/// must keep).
#[test]
fn halving_the_solver_tolerances_moves_the_test_4_end_by_under_a_nanometre() {
    let default = scenario("test 4", &[]);
    let tight = scenario(
        "test 4, tolerances halved",
        &["--set", "body.rtol=5e-7", "--set", "body.atol=5e-9"],
    );
    let moved = (default.real[0] - tight.real[0]).hypot(default.real[1] - tight.real[1]);
    println!("test 4: halving rtol and atol moves the end by {moved:.3e} m");
    assert!(moved < 1e-9, "{moved}");
    assert!((default.real[2] - tight.real[2]).abs() < 1e-9);
}

/// The along-track, across-track \[m\] and heading \[deg\] error of an end.
fn errors(end: &End) -> [f64; 3] {
    let (dx, dy) = (end.real[0] - end.nominal[0], end.real[1] - end.nominal[1]);
    let (s, c) = end.nominal[2].sin_cos();
    [dx * c + dy * s, -dx * s + dy * c, (end.real[2] - end.nominal[2]).to_degrees()]
}

/// How far two ends lie apart \[m\].
fn moved(a: &End, b: &End) -> f64 {
    (a.real[0] - b.real[0]).hypot(a.real[1] - b.real[1])
}

/// `--set` arguments for `pairs` (`component.variable=value`).
fn set(pairs: impl IntoIterator<Item = String>) -> Vec<String> {
    pairs.into_iter().flat_map(|p| ["--set".to_string(), p]).collect()
}

/// A robot quantity set alike in the body and the inverse model.
fn both(key: &str, value: f64) -> [String; 2] {
    ["body", "inv"].map(|unit| format!("{unit}.{key}={value}"))
}

/// Runs a scenario and prints its errors.
fn run_budget(name: &str, args: &[String]) -> End {
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let end = scenario(name, &args);
    let [along, across, heading] = errors(&end);
    println!(
        "{name}: along {:+.2} mm, across {:+.2} mm, heading {heading:+.4} deg",
        along * 1e3,
        across * 1e3
    );
    end
}

/// The terms of the module doc, each switched off or halved on test 4 (and
/// the wheels' width on test 3, where it is alone).
#[test]
fn the_test_4_error_budget() {
    let base = run_budget("test 4", &[]);

    // The coupling step: first order in h, so halving it moves the end by
    // half the term; the term is under a millimetre.
    let half_step = run_budget("test 4, step halved", &["--step".into(), "5e-4".into()]);
    assert!(moved(&base, &half_step) < 0.5e-3, "{}", moved(&base, &half_step));

    // The stiction creep is linear in v_s (the slope of the stiction branch
    // is 1.5 mu_s / v_s): a quarter of v_s and v_d takes off three quarters
    // of it, half of them a half, so the along-track errors change in the
    // ratio 3/2, and the term itself is twice the first change.
    let creep = |f: f64| {
        let pairs = [
            format!("body.wheel_contact.v_s={}", 0.01 * f),
            format!("body.wheel_contact.v_d={}", 0.1 * f),
        ];
        run_budget(&format!("test 4, stiction x {f}"), &set(pairs))
    };
    let (half, quarter) = (creep(0.5), creep(0.25));
    let first = errors(&half)[0] - errors(&base)[0];
    let ratio = (errors(&quarter)[0] - errors(&base)[0]) / first;
    assert!((ratio - 1.5).abs() < 0.2, "{ratio}");
    let term = 2.0 * first;
    assert!(term > 3e-3 && term < 8e-3, "the creep loses {term} m along the path");

    // The contacts' compliance: ten times stiffer contacts in both models.
    let stiffer = both("wheel_contact.k", 1.5848931924611141e7)
        .into_iter()
        .chain(both("castor_contact.k", 1.4264038732150028e6));
    let stiff = run_budget("test 4, contacts x 10 stiffer", &set(stiffer));
    let change = moved(&base, &stiff);
    assert!(change > 1e-3 && change < 6e-3, "{change}");
    assert!(stiff.heading_error_deg() < base.heading_error_deg());

    // The wheels' width, alone on the straight test 3: a hundredth of it
    // takes most of the sideways drift away.
    let straight = |extra: &[&str]| {
        let test_3 = ["traj.turn_angle=0", "traj.v_max=1.0", "traj.t_cruise=3"];
        let mut args = set(test_3.iter().chain(extra).map(|s| s.to_string()));
        args.extend(["--stop".into(), "16".into()]);
        args
    };
    let wide = run_budget("test 3", &straight(&[]));
    let narrow = run_budget(
        "test 3, wheels a hundredth as wide",
        &straight(&["body.driving_wheel.s_w=0.0005"]),
    );
    assert!(errors(&wide)[1].abs() > 3e-3, "{:?}", errors(&wide));
    assert!(errors(&narrow)[1].abs() < 1.5e-3, "{:?}", errors(&narrow));
}
