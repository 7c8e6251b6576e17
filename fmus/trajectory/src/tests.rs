//! The unit's tests: the family and the thesis tests, the jerk limits, the
//! parameters and the robot's geometry.

use super::*;
use std::f64::consts::FRAC_PI_2;

fn get(m: &TrajectoryFmu, name: &str) -> f64 {
    fmi2::model::get_real(m, name).unwrap()
}

fn set(m: &mut TrajectoryFmu, name: &str, value: f64) {
    fmi2::model::set_real(m, name, value).unwrap()
}

/// A model initialized with `params` and stepped to `t` in one step.
fn at(params: &[(&str, f64)], t: f64) -> TrajectoryFmu {
    let mut m = TrajectoryFmu::default();
    for (name, value) in params {
        set(&mut m, name, *value);
    }
    m.initialize().unwrap();
    if t > 0.0 {
        m.do_step(0.0, t, &mut Vec::new()).unwrap();
    }
    m
}

fn assert_close(actual: f64, expected: f64, tol: f64) {
    let err = (actual - expected).abs();
    assert!(err <= tol, "{actual} vs {expected}: error {err:e}");
}

#[test]
fn table_is_valid_and_defaults_are_test_4() {
    fmi2::model::check_table::<TrajectoryFmu>().unwrap();
    let m = TrajectoryFmu::default();
    assert_eq!(nine_phase_profile(&m.test).unwrap(), Profile::test4());
    assert_close(TEST4_DURATION, Profile::test4().duration(), 1e-12);
    assert_close(TEST4_DURATION, 24.488, 1e-3);
    for name in ["v", "omega", "x", "y", "psi", "omega_L_ref", "omega_mR_ref"] {
        assert_eq!(get(&m, name), 0.0, "{name}");
    }
}

#[test]
fn the_reference_step_adds_to_the_motor_references_only_from_its_instant() {
    // Cruise of test 4 at 250 rad/s; a 10 rad/s step at 6.05 s.
    let params = [("step_time", 6.05), ("step_size", 10.0)];
    let before = at(&params, 6.05 - 1e-6);
    assert_eq!(get(&before, "omega_mL_ref"), 250.0);
    // The instant itself, reached by 121 steps of 0.05 s (rounding included).
    let mut m = at(&params, 0.0);
    for k in 0..121 {
        m.do_step(k as f64 * 0.05, 0.05, &mut Vec::new()).unwrap();
    }
    assert_eq!((get(&m, "omega_mL_ref"), get(&m, "omega_mR_ref")), (260.0, 260.0));
    assert_eq!((get(&m, "omega_L_ref"), get(&m, "v")), (10.0, 1.0));
    let mut bad = TrajectoryFmu::default();
    set(&mut bad, "step_size", f64::NAN);
    assert_eq!(bad.initialize().unwrap_err(), "step_size must be finite, got NaN");
}

#[test]
fn cruise_phase_gives_v_max_and_the_wheel_references_of_eq_5_1() {
    // Phase 3 runs from 1 + 4 s to 9.5 s.
    let m = at(&[], 7.0);
    assert_eq!(get(&m, "v"), 1.0);
    assert_eq!(get(&m, "v_dot"), 0.0);
    assert_eq!(get(&m, "omega"), 0.0);
    assert_close(get(&m, "x"), 0.5 * 0.25 * 16.0 + 2.0, 1e-12);
    assert_eq!(get(&m, "omega_L_ref"), 10.0);
    assert_eq!(get(&m, "omega_mL_ref"), 250.0);

    // The constant turn (phase 5) starts at 10.5 s: omega_max, wheel
    // speeds (1 -+ 0.25 0.35)/0.1.
    let m = at(&[], 12.0);
    assert_eq!(get(&m, "omega"), 0.35);
    assert_close(get(&m, "omega_L_ref"), 9.125, 1e-12);
    assert_close(get(&m, "omega_R_ref"), 10.875, 1e-12);
    assert_close(get(&m, "omega_mL_ref"), 25.0 * 9.125, 1e-10);
    assert_close(get(&m, "omega_mR_ref"), 25.0 * 10.875, 1e-10);
    // The ramp turns 0.35 rad/s2 (1 s)^2 / 2, then 1.5 s at 0.35 rad/s.
    assert_close(get(&m, "psi"), 0.35 / 2.0 + 0.35 * 1.5, 1e-14);

    // The omega ramp (phase 4, 9.5 s to 10.5 s): the wheel accelerations.
    let m = at(&[], 10.0);
    assert_close(get(&m, "omega_L_dot_ref"), -0.25 * 0.35 / 0.1, 1e-12);
    assert_close(get(&m, "omega_R_dot_ref"), 0.25 * 0.35 / 0.1, 1e-12);
}

#[test]
fn the_pose_at_the_end_is_the_90_degree_turn() {
    let m = at(&[], TEST4_DURATION + 1.0);
    assert_close(get(&m, "psi"), FRAC_PI_2, 1e-14);
    let end = Profile::test4().pose(Profile::test4().duration());
    assert_eq!((get(&m, "x"), get(&m, "y")), (end.x, end.y));
    assert_eq!(get(&m, "v"), 0.0);
}

#[test]
fn steps_follow_the_master_time() {
    let mut m = at(&[], 0.0);
    let h = 0.01;
    for k in 0..1100 {
        m.do_step(k as f64 * h, h, &mut Vec::new()).unwrap();
    }
    let p = Profile::test4();
    assert_eq!(get(&m, "v"), p.motion(1100.0 * h).v);
    assert_eq!(get(&m, "psi"), p.pose(1100.0 * h).psi);
}

#[test]
fn thesis_tests_are_members_of_the_family() {
    let cases: [(&[(&str, f64)], Profile); 8] = [
        (&[], Profile::test4()),
        (&[("omega_max", 0.05)], Profile::test6a()),
        (&[("v_max", 0.5)], Profile::test6b()),
        (&[("a_max", 2.0)], Profile::test6c()),
        (&[("alpha_max", 1.4)], Profile::test6d()),
        (&[("v_max", 0.0), ("t_cruise", 0.0)], Profile::test7()),
        (&[("turn_angle", 0.0), ("v_max", 0.1), ("t_cruise", 3.0)], Profile::test2()),
        (&[("turn_angle", 0.0), ("v_max", 1.0), ("t_cruise", 3.0)], Profile::test3()),
    ];
    for (params, expected) in cases {
        let m = at(params, 0.0);
        assert_eq!(m.profile, expected, "{params:?}");
    }
    // Test 1: no turn, no speed, at rest throughout.
    let rest = at(&[("turn_angle", 0.0), ("v_max", 0.0)], 5.0);
    assert_eq!(rest.profile.duration(), 2.0 * (1.0 + 4.5));
    assert_eq!((get(&rest, "v"), get(&rest, "psi")), (0.0, 0.0));
}

#[test]
fn parameters_apply_before_initialization() {
    // Without a rest phase the ramp starts at t = 0: the initial
    // outputs show the a_max that was set.
    let mut m = TrajectoryFmu::default();
    set(&mut m, "t_rest", 0.0);
    set(&mut m, "a_max", 2.0);
    assert_eq!(get(&m, "v_dot"), 2.0);
    assert_eq!(get(&m, "omega_L_dot_ref"), 20.0);
}

#[test]
fn bad_parameters_are_refused_by_name() {
    for (name, value) in [
        ("a_max", 0.0),
        ("omega_max", 0.0),
        ("alpha_max", 0.0),
        ("turn_angle", 0.1),
        ("driving_wheel.R", 0.0),
        ("driving_wheel.b1", 0.0),
        ("transmission.n", 0.0),
    ] {
        let mut m = TrajectoryFmu::default();
        set(&mut m, name, value);
        let err = m.initialize().unwrap_err();
        assert!(err.starts_with(name), "{name}: {err}");
    }
    // A straight run still checks the turn's limits.
    let mut m = TrajectoryFmu::default();
    set(&mut m, "turn_angle", 0.0);
    set(&mut m, "alpha_max", 0.0);
    assert!(m.initialize().unwrap_err().starts_with("alpha_max"));
}

#[test]
fn the_robots_wheel_and_ratio_set_the_wheel_and_motor_references() {
    // The prototype through the parameters: it keeps the design's
    // wheel and ratio, so test 4's cruise references stay.
    let proto = Robot::prototype();
    let mut m = TrajectoryFmu::default();
    let mut count = 0;
    for q in agv_models::robot::QUANTITIES {
        if fmi2::model::variable::<TrajectoryFmu>(q.name).is_ok() {
            set(&mut m, q.name, (q.get)(&proto));
            count += 1;
        }
    }
    assert_eq!(count, 3);
    m.initialize().unwrap();
    m.do_step(0.0, 12.0, &mut Vec::new()).unwrap();
    let turn = at(&[], 12.0);
    for name in ["omega_L_ref", "omega_R_ref", "omega_mL_ref", "omega_mR_ref"] {
        assert_eq!(get(&m, name), get(&turn, name), "{name}");
    }
    // A larger wheel, a wider track and another ratio in the constant
    // turn (v = 1 m/s, omega = 0.35 rad/s): eq. 5.1 and 4.17 by hand.
    let (R, b1, n) = (0.125, 0.3, 30.0);
    set(&mut m, "driving_wheel.R", R);
    set(&mut m, "driving_wheel.b1", b1);
    set(&mut m, "transmission.n", n);
    let (v, omega) = (get(&m, "v"), get(&m, "omega"));
    assert_eq!((v, omega), (1.0, 0.35));
    assert_close(get(&m, "omega_L_ref"), (v - b1 * omega) / R, 1e-12);
    assert_close(get(&m, "omega_R_ref"), (v + b1 * omega) / R, 1e-12);
    assert_close(get(&m, "omega_mL_ref"), (v - b1 * omega) / R * n, 1e-10);
    assert_close(get(&m, "omega_mR_ref"), (v + b1 * omega) / R * n, 1e-10);
}

/// An instance of the unit behind the FMI glue, with `params` set in
/// initialization mode.
fn through_the_glue(params: &[(&str, f64)]) -> fmi2::instance::Instance<TrajectoryFmu> {
    // SAFETY: no callbacks (a null pointer): the log goes nowhere.
    let log = unsafe { fmi2::instance::Log::new(std::ptr::null(), "trajectory", false) };
    let mut unit = fmi2::instance::Instance::new(log, String::new());
    unit.setup_experiment(0.0, None).unwrap();
    unit.enter_initialization_mode().unwrap();
    for (name, value) in params {
        unit.set_real(&[vr(name)], &[*value]).unwrap();
    }
    unit.exit_initialization_mode().unwrap();
    unit
}

fn vr(name: &str) -> u32 {
    TrajectoryFmu::variables().iter().position(|v| v.name == name).unwrap() as u32
}

/// Test 4 with jerk limits: `v` ramps reach `a_max` after 0.25/0.25 = 1 s
/// (ramp 1/0.25 + 1 = 5 s), `ω` ramps reach `alpha_max` after 0.35/0.7 = 0.5 s
/// (ramp 1 + 0.5 s).
const JERKS: [(&str, f64); 2] = [("j_max", 0.25), ("j_omega_max", 0.7)];

#[test]
fn zero_jerk_limits_keep_the_trapezoids_bit_for_bit() {
    let zero = [("j_max", 0.0), ("j_omega_max", 0.0)];
    assert_eq!(at(&zero, 0.0).profile, Profile::test4());
    let straight = [zero[0], zero[1], ("turn_angle", 0.0), ("v_max", 1.0), ("t_cruise", 3.0)];
    assert_eq!(at(&straight, 0.0).profile, Profile::test3());
    // Only the ramps change with a limit: the cruise and the turn stay.
    let jerky = at(&JERKS, 0.0);
    assert_ne!(jerky.profile, Profile::test4());
    assert_eq!(jerky.profile.phases().len(), 9 + 4 * 2);
}

#[test]
fn jerk_limited_accelerations_are_continuous_and_bounded_through_the_glue() {
    let mut unit = through_the_glue(&JERKS);
    let names = ["v", "v_dot", "omega", "omega_dot", "psi"].map(vr);
    let read = |unit: &fmi2::instance::Instance<TrajectoryFmu>| {
        let mut values = [0.0; 5];
        unit.get_real(&names, &mut values).unwrap();
        values
    };
    // The run lasts 2 (1 + 5 + 4.5) + π/2/0.35 + 1.5 = 26.488 s.
    let h = 1e-3;
    let mut samples = vec![read(&unit)];
    for k in 0..27_000 {
        unit.do_step(k as f64 * h, h).unwrap();
        samples.push(read(&unit));
    }
    let (mut a_top, mut alpha_top) = (0.0f64, 0.0f64);
    for (k, w) in samples.windows(2).enumerate() {
        let ([v0, a0, w0, al0, _], [v1, a1, w1, al1, _]) = (w[0], w[1]);
        // |d(v_dot)/dt| <= j_max: no jump larger than j_max h.
        assert!((a1 - a0).abs() <= 0.25 * h * (1.0 + 1e-9), "v_dot at step {k}");
        assert!((al1 - al0).abs() <= 0.7 * h * (1.0 + 1e-9), "omega_dot at step {k}");
        // v_dot and omega_dot are the slopes of v and omega: the trapezoidal
        // rule is exact for a linear acceleration and off by at most
        // (2 j) h^2/8 across a kink where the jerk turns from +j to -j.
        assert!(((v1 - v0) / h - (a0 + a1) / 2.0).abs() <= 0.25 * h / 4.0 + 1e-10, "v at {k}");
        assert!(((w1 - w0) / h - (al0 + al1) / 2.0).abs() <= 0.7 * h / 4.0 + 1e-10, "ω at {k}");
        a_top = a_top.max(a1.abs());
        alpha_top = alpha_top.max(al1.abs());
    }
    assert_close(a_top, 0.25, 1e-12);
    assert_close(alpha_top, 0.35, 1e-12);
    // At rest after the end, to the rounding the jerk pieces leave on ω.
    let [v, v_dot, omega, omega_dot, psi] = samples[27_000];
    assert_eq!([v, v_dot, omega_dot], [0.0; 3]);
    assert!(omega.abs() <= 1e-15, "{omega:e}");
    assert_close(psi, FRAC_PI_2, 1e-14);
}

#[test]
fn jerk_limited_ramps_last_their_closed_form() {
    // Both ramps reach their accelerations: Δv/a_max + a_max/j_max = 5 s,
    // Δω/alpha_max + alpha_max/j_omega_max = 1.5 s; the constant turn is
    // shorter by the 0.5 s the ω ramps gain.
    let m = at(&JERKS, 0.0);
    let duration = 2.0 * (1.0 + 5.0 + 4.5) + FRAC_PI_2 / 0.35 + 1.5;
    assert_close(m.profile.duration(), duration, 1e-12);
    let cruise = at(&JERKS, 1.0 + 5.0);
    assert_close(get(&cruise, "v"), 1.0, 1e-15);
    assert_eq!(get(&cruise, "v_dot"), 0.0);
    let ramping = at(&JERKS, 1.0 + 5.0 - 1e-3);
    assert!(get(&ramping, "v") < 1.0 && get(&ramping, "v_dot") > 0.0);
    // Half way up the ω ramp, at 1 + 5 + 4.5 + 0.75 s: alpha_max.
    let turning = at(&JERKS, 11.25);
    assert_close(get(&turning, "omega_dot"), 0.35, 1e-15);
    assert_close(get(&turning, "omega"), 0.35 / 2.0, 1e-15);

    // Triangular: Δv = 0.1 < a_max^2/j_max = 0.25 on a straight run: the
    // ramp lasts 2 sqrt(0.1/0.25) s and v_dot peaks at sqrt(0.1 0.25).
    let t_ramp = 2.0 * (0.1f64 / 0.25).sqrt();
    let straight = [("turn_angle", 0.0), ("v_max", 0.1), ("t_cruise", 3.0), ("j_max", 0.25)];
    let m = at(&straight, 0.0);
    assert_close(m.profile.duration(), 2.0 * (1.0 + t_ramp) + 6.0, 1e-12);
    let peak = at(&straight, 1.0 + t_ramp / 2.0);
    assert_close(get(&peak, "v_dot"), (0.1f64 * 0.25).sqrt(), 1e-15);
    assert_close(get(&peak, "v"), 0.05, 1e-15);
}

#[test]
fn a_jerk_limited_straight_run_ends_at_its_closed_form_distance() {
    // Ch. 8.2's straight (`StraightTest::JERK_LIMITED`): each ramp is jerk
    // 0.25 for 1 s, 0.25 m/s2 for 3 s, jerk -0.25 for 1 s, piece by piece
    // x = v0 T + a0 T^2/2 + j T^3/6 (and v = v0 + a0 T + j T^2/2).
    let piece = |(x, v): (f64, f64), (t, a, j): (f64, f64, f64)| {
        (x + v * t + a * t * t / 2.0 + j * t.powi(3) / 6.0, v + a * t + j * t * t / 2.0)
    };
    let up = [(1.0, 0.0, 0.25), (3.0, 0.25, 0.0), (1.0, 0.25, -0.25)];
    let (ramp, v_top) = up.into_iter().fold((0.0, 0.0), piece);
    assert_close(v_top, 1.0, 1e-15);
    // Up, a 6 s cruise, and down (the same distance by symmetry).
    let distance = 2.0 * ramp + 6.0;
    assert_close(distance, 11.0, 1e-12);
    let params = [("turn_angle", 0.0), ("v_max", 1.0), ("t_cruise", 3.0), ("j_max", 0.25)];
    let m = at(&params, 30.0);
    assert_eq!(m.profile, Profile::jerk_limited());
    assert_close(get(&m, "x"), distance, 1e-12);
    assert_eq!((get(&m, "y"), get(&m, "psi"), get(&m, "v")), (0.0, 0.0, 0.0));
}

#[test]
fn a_jerk_limited_turn_still_ends_at_turn_angle() {
    // j_omega_max = 0.35 is the edge: the ω ramps reach alpha_max and at once
    // leave it (Δω = alpha_max^2/j_omega_max).
    for (angle, j_omega) in [(FRAC_PI_2, 0.7), (-1.0, 0.2), (FRAC_PI_2, 0.35)] {
        let params = [("turn_angle", angle), ("j_max", 0.25), ("j_omega_max", j_omega)];
        let m = at(&params, 60.0);
        assert_close(get(&m, "psi"), angle, 1e-14);
        assert_eq!(get(&m, "v"), 0.0);
        assert!(get(&m, "omega").abs() <= 1e-15, "{}", get(&m, "omega"));
        // The profile is symmetric in time, so a 90° turn's path is symmetric
        // about the diagonal: it ends at x = y.
        if angle == FRAC_PI_2 {
            assert_close(get(&m, "x"), get(&m, "y"), 1e-12);
        }
    }
}

#[test]
fn bad_jerk_limits_are_refused_by_name() {
    for name in ["j_max", "j_omega_max"] {
        for value in [-0.1, f64::NAN] {
            let mut m = TrajectoryFmu::default();
            set(&mut m, name, value);
            let err = m.initialize().unwrap_err();
            assert!(err.starts_with(&format!("{name} must be finite and >= 0")), "{err}");
            // The glue refuses them when they are set.
            // SAFETY: no callbacks (a null pointer).
            let log = unsafe { fmi2::instance::Log::new(std::ptr::null(), "t", false) };
            let mut unit = fmi2::instance::Instance::<TrajectoryFmu>::new(log, String::new());
            let err = unit.set_real(&[vr(name)], &[value]).unwrap_err();
            assert!(err.contains(&format!("'{name}'")), "{err}");
        }
    }
    // So slow an ω ramp turns more than the turn: 2 0.35 sqrt(0.35/0.01) rad.
    let mut m = TrajectoryFmu::default();
    set(&mut m, "j_omega_max", 0.01);
    assert!(m.initialize().unwrap_err().starts_with("turn_angle"));
}

/// The `*_ahead` outputs are the outputs `preview` later: read at 9.95 s
/// with a 50 ms preview they are the others at 10 s (test 4's turn ramp,
/// where everything moves), the reference step included; without a
/// preview they are the others now.
#[test]
fn the_ahead_outputs_are_the_outputs_preview_later() {
    let step = [("step_time", 9.97), ("step_size", 10.0)];
    let now = at(&step, 10.0);
    let ahead = at(&[step[0], step[1], ("preview", 0.05)], 9.95);
    let same = at(&step, 10.0);
    for (out, of) in [
        ("v_ahead", "v"),
        ("v_dot_ahead", "v_dot"),
        ("omega_ahead", "omega"),
        ("omega_dot_ahead", "omega_dot"),
        ("psi_ahead", "psi"),
        ("omega_mL_ahead", "omega_mL_ref"),
        ("omega_mR_ahead", "omega_mR_ref"),
    ] {
        assert_close(get(&ahead, out), get(&now, of), 1e-12);
        assert_eq!(get(&same, out), get(&same, of), "{out} without a preview");
    }
    assert!(
        get(&ahead, "omega") < get(&now, "omega") - 1e-3,
        "the turn ramps up: a real look-ahead"
    );
    let mut m = TrajectoryFmu::default();
    set(&mut m, "preview", f64::NAN);
    assert!(m.initialize().unwrap_err().contains("preview"));
}
