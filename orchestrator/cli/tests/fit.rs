//! `agvsim fit` (issue 13): the friction lines of thesis ch. 6.1 from the
//! built-in tables 6.1-6.2 or a user's CSV. The expected figures are the
//! normal equations worked by hand (exact rationals) over the tables:
//! left 0.0043101893 x + 0.2065680826, right 0.0041296906 x + 0.2084882301.
mod common;

use agv_models::robot::Robot;
use common::{agvsim, stderr};

#[test]
fn the_thesis_tables_give_the_lines_and_a_robot_file_that_reads_back() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("f");
    // From elsewhere than the workspace: the data are built in.
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_agvsim"))
        .args(["fit", "--out", out.to_str().unwrap()])
        .current_dir(dir.path())
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    let stdout = String::from_utf8_lossy(&o.stdout);
    let line = |wheel: &str| {
        stdout.lines().find(|l| l.trim_start().starts_with(wheel)).unwrap_or_default().to_owned()
    };
    for (wheel, figures) in [
        ("left:", "f_visc = 0.00431 N.m.s/rad, f_coul = 0.2066 N.m (eq. 6.4: 0.0043 x + 0.2065)"),
        ("right:", "f_visc = 0.00413 N.m.s/rad, f_coul = 0.2085 N.m (eq. 6.4: 0.0041 x + 0.2082)"),
    ] {
        assert!(line(wheel).contains(figures), "{stdout}");
    }
    assert!(line("right:").contains("valid for |omega_m| <= 166.4 rad/s"), "{stdout}");
    assert!(line("left:").contains("RMS residual 0.0167 N.m"), "{stdout}");
    assert!(line("mean:").contains("(eq. 6.5: 0.0042 x + 0.207)"), "{stdout}");

    // friction.toml is a partial robot file: read over the design robot it
    // changes the two friction lines only.
    let toml = std::fs::read_to_string(out.join("friction.toml")).unwrap();
    let robot = Robot::from_toml(&toml).unwrap();
    let (l, r) = (robot.transmission.left, robot.transmission.right);
    for (got, expected) in [
        (l.f_visc, 0.0043101893),
        (l.f_coul, 0.2065680826),
        (r.f_visc, 0.0041296906),
        (r.f_coul, 0.2084882301),
    ] {
        assert!((got - expected).abs() < 1e-10, "{got} vs {expected}\n{toml}");
    }
    let mut expected = Robot::design();
    expected.transmission.left = l;
    expected.transmission.right = r;
    assert_eq!(robot, expected);
    let svg = std::fs::read_to_string(out.join("friction.svg")).unwrap();
    assert!(svg.contains("<circle") && svg.contains("<polyline"), "points and lines");
    assert!(svg.contains("motor speed omega_m [rad/s]"));
}

#[test]
fn a_user_csv_is_fitted_and_a_bad_number_is_refused_with_file_and_line() {
    let dir = tempfile::tempdir().unwrap();
    let good = dir.path().join("mine.csv");
    // Exact lines: left 0.002 x + 0.1, right 0.003 x + 0.2.
    let rows = "wheel,omega_m,tau_a\nleft,10,0.12\nleft,100,0.3\nright,20,0.26\nright,200,0.8\n";
    std::fs::write(&good, rows).unwrap();
    let out = dir.path().join("f");
    let o = agvsim(&["fit", good.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(stdout.contains("left: f_visc = 0.00200 N.m.s/rad, f_coul = 0.1000 N.m"), "{stdout}");
    assert!(stdout.contains("right: f_visc = 0.00300 N.m.s/rad, f_coul = 0.2000 N.m"), "{stdout}");
    assert!(stdout.contains("RMS residual 0.0000 N.m"), "{stdout}");

    let bad = dir.path().join("bad.csv");
    std::fs::write(&bad, "# my robot\nwheel,omega_m,tau_a\nleft,10,0.12\nleft,1O0,0.3\n").unwrap();
    let o = agvsim(&["fit", bad.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    assert!(!o.status.success());
    let expected = format!("{}: line 4: omega_m '1O0' is not a finite number", bad.display());
    assert!(stderr(&o).contains(&expected), "{}", stderr(&o));
}
