//! The closed loop of ch. 7.4 in co-simulation (issue 6): the real
//! systems/closed_loop.toml (Trajectory, two SpeedControllers, BldcMotors
//! and Gearboxes, AgvBody) run through `agvsim`.
mod common;

use common::{column, project_system, read_csv, run, Results};

/// Runs closed_loop.toml with the file `edits` and the command-line `args`.
fn closed_loop(edits: &[(&str, &str)], args: &[&str]) -> Results {
    let (_dir, path) = project_system("closed_loop.toml", edits);
    let (out, dir) = run(&path, args);
    assert!(out.status.success(), "{}", common::stderr(&out));
    Results::read(&dir.join("results.csv"))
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

/// The sampled-loop analysis of eq. 7.30 on the thesis's plant (eq. 7.18,
/// `agvsim design`): Tustin controller at Ts = 50 ms around the held plant.
fn sampled_step_analysis() -> agv_models::loop_design::response::StepFigures {
    use agv_models::loop_design::report::LoopReport;
    use agv_models::loop_design::{Plant, Specification};
    use agv_models::speed_controller::Controller;
    LoopReport::new(Plant::default(), Controller::eq7_30(), Specification::default())
        .unwrap()
        .sampled
        .figures
        .step
}

/// Overshoot \[%\] and 2 % settling time \[s\] of a unit-step response given
/// as `(t, y)` from the step on.
fn step_figures(y: &[(f64, f64)]) -> (f64, f64) {
    let peak = y.iter().map(|p| p.1).fold(f64::MIN, f64::max);
    let settling = y.iter().filter(|p| (p.1 - 1.0).abs() > 0.02).map(|p| p.0).fold(0.0, f64::max);
    (100.0 * (peak - 1.0), settling)
}

/// The co-simulated speed loop around a rigid drive, the plant the analysis
/// assumes (eq. 7.18: BldcMotor, a frictionless Gearbox and the wheel-side
/// inertia `n^2 J_t` of eq. 7.16 integrated by FirstOrder), under a unit
/// step at t = 0, a sample instant: its settling is the sampled-loop
/// analysis's within 1 %, its overshoot within 3 % (27.6 % against 27.1 %:
/// the explicit coupling of motor, gearbox and wheel at the 0.25 ms step
/// lags the fast peak between samples; at a 1 ms step 29.96 %).
#[test]
fn the_speed_loop_around_the_thesis_plant_steps_as_the_sampled_analysis() {
    let j_wheel = agv_models::motor::J_T * 25.0 * 25.0;
    let (_dir, path) = common::system(&format!(
        r#"[experiment]
stop = 1.0
step = 2.5e-4

[components.ctrl]
fmu = "{{SpeedController}}"
inputs = {{ omega_ref = 1.0 }}

[components.motor]
fmu = "{{BldcMotor}}"

[components.gear]
fmu = "{{Gearbox}}"
parameters = {{ "transmission.left.f_visc" = 0.0, "transmission.left.f_coul" = 0.0 }}

[components.wheel]
fmu = "{{FirstOrder}}"
parameters = {{ k = 0.0, g = {g}, x0 = 0.0 }}

connections = [
  "ctrl.V_a -> motor.V_a",
  "motor.tau_m -> gear.tau_m",
  "gear.omega_m -> motor.omega_m",
  "gear.omega_m -> ctrl.omega_meas",
  "gear.tau_w -> wheel.u",
  "wheel.y -> gear.omega_w",
]
"#,
        g = 1.0 / j_wheel
    ));
    let (out, dir) = run(&path, &[]);
    assert!(out.status.success(), "{}", common::stderr(&out));
    let (header, rows) = read_csv(&dir.join("results.csv"));
    let (t, y) = (column(&header, &rows, "time"), column(&header, &rows, "gear.omega_m"));
    let (overshoot, settling) = step_figures(&t.into_iter().zip(y).collect::<Vec<_>>());
    let analysis = sampled_step_analysis();
    let expected = analysis.t_s.unwrap();
    println!(
        "rigid drive: overshoot {overshoot:.3} % (analysis {:.3} %), settling {settling:.4} s (analysis {expected:.4} s)",
        analysis.overshoot_pct
    );
    assert!((overshoot - analysis.overshoot_pct).abs() <= 0.03 * analysis.overshoot_pct);
    assert!((settling - expected).abs() <= 0.01 * expected);
}

/// The sampled-loop analysis of eq. 7.30 on the robot's drive train
/// linearised about the cruise of the run below (1 m/s straight, castor
/// friction on, eq. 6.5's gearbox friction).
fn robot_step_analysis() -> agv_models::loop_design::response::StepFigures {
    use agv_models::loop_design::report::LoopReport;
    use agv_models::loop_design::{RobotPlant, Specification};
    use agv_models::speed_controller::Controller;
    let plant = RobotPlant::closed_loop_cruise().unwrap();
    LoopReport::new(plant, Controller::eq7_30(), Specification::default())
        .unwrap()
        .sampled
        .figures
        .step
}

/// Overshoot \[%\] and 2 % settling time \[s\] of the responses of the left
/// motor, the right and their mean to a small step (1 rad/s) of both
/// motor-speed references at cruise (250 rad/s), taken at the sample
/// instant t = 6 s, in the closed loop run with the extra `args`: the step's
/// own response is the run with the step minus the run without it (which
/// removes what is left of the ramp's error). Also checks the front castor
/// stays down.
fn cruise_step(args: &[&str]) -> [(f64, f64); 3] {
    const T_STEP: f64 = 6.0;
    let cruise = ["--set", "traj.turn_angle=0", "--set", "traj.t_cruise=4", "--stop", "8"];
    let step = ["--set", "traj.step_time=6", "--set", "traj.step_size=1"];
    let every_step = [("every = 10", "every = 1")];
    let base = closed_loop(&every_step, &[&cruise[..], args].concat());
    let stepped = closed_loop(&every_step, &[&cruise[..], &step[..], args].concat());
    let t = base.column("time");
    let castor = stepped.column("body.Fz_front");
    let lowest =
        (0..t.len()).filter(|&k| t[k] >= T_STEP).map(|k| castor[k]).fold(f64::MAX, f64::min);
    assert!(lowest > 20.0, "the front castor stays down under a small step: {lowest} N");
    let motor = |name: &str| (base.column(name), stepped.column(name));
    let ((bl, sl), (br, sr)) = (motor("gear_L.omega_m"), motor("gear_R.omega_m"));
    let mean = |l: &[f64], r: &[f64]| l.iter().zip(r).map(|(a, b)| 0.5 * (a + b)).collect();
    [(bl.clone(), sl.clone()), (br.clone(), sr.clone()), (mean(&bl, &br), mean(&sl, &sr))].map(
        |(b, s): (Vec<f64>, Vec<f64>)| {
            let y: Vec<(f64, f64)> = (0..t.len())
                .filter(|&k| t[k] >= T_STEP - 1e-9)
                .map(|k| (t[k] - T_STEP, s[k] - b[k]))
                .collect();
            step_figures(&y)
        },
    )
}

/// A small step (1 rad/s) of both motor-speed references at cruise (250
/// rad/s), taken at the sample instant t = 6 s, on the robot.
///
/// Against the sampled analysis of the robot's drive train linearised about
/// the cruise (`RobotPlant`: 25.31 %, 0.454 s), at a 0.25 ms step, each motor
/// and their mean (the analysed output) agree within 10 %: overshoot 25.95
/// % (left), 25.80 % (right), 25.88 % (mean), 2.0-2.5 % above; settling
/// 0.453-0.454 s, within 0.3 %. (With `transmission.coaxial_drive`, the
/// rotors' reaction about the axles, the analysis has 25.64 % and 0.500 s,
/// and the left motor's smaller last swing of the 4 Hz pitch oscillation
/// ended its settling 45 ms earlier than the right one's.)
///
/// At the system's own 1 ms step the overshoot is 28.3-28.6 %, 12 % above
/// the analysis: the explicit coupling of motor, gearbox and wheel at 1 ms
/// lags the fast peak between samples by as much on the rigid drive (29.96
/// % at 1 ms against 27.6 % at 0.25 ms and the analysis's 27.07 %). The
/// settling, 0.45 s, does not depend on the step.
///
/// Against eq. 7.18 (the thesis's rigid drive, 27.07 %, 0.354 s), kept as
/// the record of the difference: at 1 ms the overshoot is within 10 %, but
/// the settling is 28 % longer. The linearised robot shows why. Its
/// slowest poles, -5.2 ± 25.7j 1/s (4.1 Hz, damping 0.20), are the
/// chassis pitching on its castor contact (the mode's largest body
/// coordinate is the pitch rate): each drive's reaction torque excites it,
/// and the encoder measures the wheel relative to the chassis, so the loop
/// sees `n` times the pitch rate. Freezing the pitch in the linearisation
/// gives back eq. 7.18's settling (0.3535 against 0.3537 s), and so does
/// removing the reaction torque from the pitch balance (0.354 s); the
/// gearbox's friction slope `f_visc` lowers the overshoot by 1.3 points
/// (26.61 % without it) and the static gain by 2 % (1/(K_w + R_a f_visc /
/// K_m)) without moving the settling.
#[test]
fn a_small_reference_step_at_cruise_overshoots_as_the_sampled_analysis() {
    let rigid = sampled_step_analysis();
    let robot = robot_step_analysis();
    let (rigid_t_s, robot_t_s) = (rigid.t_s.unwrap(), robot.t_s.unwrap());
    let motors = ["gear_L.omega_m", "gear_R.omega_m", "mean"];
    for (motor, (overshoot, settling)) in motors.iter().zip(cruise_step(&[])) {
        println!(
            "1 ms, {motor}: overshoot {overshoot:.2} % (eq. 7.18 {:.2} %), 2 % settling {settling:.3} s (eq. 7.18 {rigid_t_s:.3} s)",
            rigid.overshoot_pct
        );
        assert!((overshoot - rigid.overshoot_pct).abs() <= 0.1 * rigid.overshoot_pct);
        assert!(settling >= rigid_t_s && settling <= 1.5 * rigid_t_s, "{settling}");
    }
    for (motor, (overshoot, settling)) in motors.iter().zip(cruise_step(&["--step", "2.5e-4"])) {
        println!(
            "0.25 ms, {motor}: overshoot {overshoot:.2} % (robot {:.2} %), 2 % settling {settling:.3} s (robot {robot_t_s:.3} s)",
            robot.overshoot_pct
        );
        assert!(
            (overshoot - robot.overshoot_pct).abs() <= 0.1 * robot.overshoot_pct,
            "{motor}: overshoot {overshoot} %"
        );
        assert!((settling - robot_t_s).abs() <= 0.1 * robot_t_s, "{motor}: settling {settling} s");
    }
}
