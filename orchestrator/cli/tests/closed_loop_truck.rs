//! The robot pulling the docked 260 kg truck in closed loop
//! (systems/closed_loop_truck.toml, issue 14), run through `agvsim`: the
//! truck stands on its castors, the speed loops drive the ch. 7.4 ramp, and
//! on test 4 the wheels first slip where the inverse model, with the same
//! truck, says their grip runs out.
mod common;

use common::{agvsim, column, project_system, read_csv, run, RAMP_7_4};

/// The truck of the system's file: mass \[kg\] and mass centre behind the
/// rod \[m\]; its yaw inertia, a uniform 1.2 m × 0.8 m plate's.
const M_L: f64 = 260.0;
const X_ML: f64 = -0.5;
const I_LZZ: f64 = 45.07;

/// Gravity of robots/design.toml \[m/s²\] and the wheels' stiction speed
/// `v_s` of its wheel contact \[m/s\].
const G: f64 = 9.81;
const V_S: f64 = 0.01;

/// The system run with `args`, recorded every step: header and rows.
fn truck_run(args: &[&str]) -> (Vec<String>, Vec<Vec<f64>>) {
    let (_dir, path) = project_system("closed_loop_truck.toml", &[("every = 10", "every = 1")]);
    let (out, dir) = run(&path, args);
    assert!(out.status.success(), "{}", common::stderr(&out));
    read_csv(&dir.join("results.csv"))
}

/// On the ch. 7.4 ramp the truck's four castors carry its weight, none
/// lifting, and the loops bring the robot to the ramp's end point (4.75 m
/// of the reference) within 2 %, holding the heading that fixed torques
/// could not (the Chaplygin sleigh of the body's tests).
#[test]
fn on_the_ramp_the_truck_stands_on_its_castors_and_the_loops_hold_the_heading() {
    let (h, rows) = truck_run(&RAMP_7_4);
    let col = |name: &str| column(&h, &rows, name);
    let castors = ["FL", "FR", "RL", "RR"].map(|c| col(&format!("body.Fz_truck_{c}")));
    for k in 0..rows.len() {
        let total: f64 = castors.iter().map(|c| c[k]).sum();
        assert!((total - M_L * G).abs() < 1e-6 * M_L * G, "row {k}: {total} N");
        assert!(castors.iter().all(|c| c[k] > 0.0), "a truck castor lifts at row {k}");
    }
    let (x, xn) = (col("body.x"), col("traj.x"));
    let end = rows.len() - 1;
    assert!((x[end] - xn[end]).abs() < 0.02 * xn[end], "{} of {}", x[end], xn[end]);
    let psi = col("body.psi");
    assert!(psi.iter().all(|p| p.abs() < 0.05), "heading lost: {:?}", psi.last());
    // The truck's mass centre trails the robot by 0.5 m along its heading.
    let (xt, yt, y) = (col("body.x_truck"), col("body.y_truck"), col("body.y"));
    let offset = (xt[end] - x[end]).hypot(yt[end] - y[end]);
    assert!((offset - X_ML.abs()).abs() < 0.01, "{offset}");
}

/// Test 4 pulling the truck: the turn's end asks more of the left wheel's
/// grip than it has. The inverse model with the same truck (`agvsim
/// inverse`, eq. 4.25 at the hitch) puts the first instant its friction
/// use exceeds 1 at the end of the yaw deceleration; the forward model in
/// closed loop first slides a wheel (slip speed beyond `v_s`) within a
/// quarter second of it.
#[test]
fn on_test_4_a_wheel_first_slips_where_the_inverse_model_says_the_grip_runs_out() {
    let dir = tempfile::tempdir().unwrap();
    let out = agvsim(&[
        "inverse",
        "--profile",
        "test4",
        "--cart-mass",
        &M_L.to_string(),
        "--cart-x",
        &X_ML.to_string(),
        "--cart-inertia",
        &I_LZZ.to_string(),
        "--out",
        dir.path().to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", common::stderr(&out));
    let (h, rows) = read_csv(&dir.path().join("inverse.csv"));
    let (t, use_l, use_r) =
        (column(&h, &rows, "time"), column(&h, &rows, "use_L"), column(&h, &rows, "use_R"));
    let k = (0..t.len())
        .find(|&k| use_l[k].max(use_r[k]) > 1.0)
        .expect("the inverse model's grip runs out");
    let t_inverse = t[k];

    let (h, rows) = truck_run(&[]);
    let (t, slip_l, slip_r) = (
        column(&h, &rows, "time"),
        column(&h, &rows, "body.slip_L"),
        column(&h, &rows, "body.slip_R"),
    );
    let k = (0..t.len()).find(|&k| slip_l[k].max(slip_r[k]) > V_S).expect("a wheel slides");
    println!("grip runs out at {t_inverse} s (inverse model), a wheel slides at {} s (forward, closed loop)", t[k]);
    assert!((t[k] - t_inverse).abs() < 0.25, "{} s against {t_inverse} s", t[k]);
}
