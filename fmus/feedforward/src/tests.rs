//! The unit through its variable table, as the FMI glue reads and writes
//! it. Expected values are eq. 7.17 evaluated here from table 7.1's design
//! motor (robots/design.toml `[motor]`): R_a = 0.055 Ohm,
//! K_m = 0.1156 N.m/A, K_w = 0.095 V.s/rad.
use super::*;
use fmi2::model::{check_table, get_real, set_real};

const R_A: f64 = 0.055;
const K_M: f64 = 0.1156;
const K_W: f64 = 0.095;

fn with(values: &[(&str, f64)]) -> FeedforwardFmu {
    let mut m = FeedforwardFmu::default();
    for (name, value) in values {
        set_real(&mut m, name, *value).unwrap();
    }
    m
}

fn V_ff(m: &FeedforwardFmu) -> f64 {
    get_real(m, "V_ff").unwrap()
}

#[test]
fn table_is_valid_and_binds_the_robot_files_motor_names() {
    check_table::<FeedforwardFmu>().unwrap();
    let names: Vec<&str> = FeedforwardFmu::variables().iter().map(|v| v.name).collect();
    assert_eq!(names, ["tau_m", "omega_m", "V_ff", "gain", "motor.R_a", "motor.K_m", "motor.K_w"]);
    let v_ff = fmi2::model::variable::<FeedforwardFmu>("V_ff").unwrap();
    assert_eq!(v_ff.depends_on, ["tau_m", "omega_m"]);
}

#[test]
fn v_ff_is_eq_7_17_in_steady_state_for_the_design_motor() {
    // Cruise at 1 m/s: the motor at n v / R = 250 rad/s, with the friction
    // torque of eq. 6.6 (0.207 + 0.0042 (250 - 0.01) N.m) to hold.
    let (tau_m, omega_m) = (0.207 + 0.0042 * (250.0 - 0.01), 250.0);
    let mut m = with(&[("tau_m", tau_m), ("omega_m", omega_m)]);
    m.initialize().unwrap();
    let by_hand = R_A * tau_m / K_M + K_W * omega_m;
    // 0.055 * 1.256958 / 0.1156 + 0.095 * 250 = 0.598034 + 23.75 V
    assert!((by_hand - 24.348034).abs() < 1e-6, "{by_hand}");
    assert!((V_ff(&m) - by_hand).abs() < 1e-12, "{} V", V_ff(&m));
    // Braking while turning backwards: both terms change sign.
    let m = with(&[("tau_m", -0.8), ("omega_m", -40.0)]);
    assert!((V_ff(&m) - (R_A * -0.8 / K_M + K_W * -40.0)).abs() < 1e-12);
}

#[test]
fn the_gain_scales_the_feedforward_and_0_turns_it_off() {
    let at = |gain: f64| V_ff(&with(&[("tau_m", 0.5), ("omega_m", 100.0), ("gain", gain)]));
    let full = R_A * 0.5 / K_M + K_W * 100.0;
    assert!((at(1.0) - full).abs() < 1e-12);
    assert!((at(0.25) - 0.25 * full).abs() < 1e-12);
    assert_eq!(at(0.0), 0.0);
}

#[test]
fn another_motor_through_the_robot_files_names() {
    // A motor with twice the resistance and K_m = K_w = 0.1: at 0.5 N.m and
    // 100 rad/s, 0.11 * 0.5 / 0.1 + 0.1 * 100 = 10.55 V.
    let m = with(&[
        ("motor.R_a", 0.11),
        ("motor.K_m", 0.1),
        ("motor.K_w", 0.1),
        ("tau_m", 0.5),
        ("omega_m", 100.0),
    ]);
    assert!((V_ff(&m) - 10.55).abs() < 1e-12, "{}", V_ff(&m));
}

#[test]
fn the_output_follows_the_inputs_without_a_step() {
    let mut m = with(&[("omega_m", 10.0)]);
    m.initialize().unwrap();
    assert!((V_ff(&m) - K_W * 10.0).abs() < 1e-15);
    m.do_step(0.0, 1e-3, &mut Vec::new()).unwrap();
    set_real(&mut m, "tau_m", 1.0).unwrap();
    assert!((V_ff(&m) - (R_A / K_M + K_W * 10.0)).abs() < 1e-12);
}

#[test]
fn bad_parameters_are_refused_by_name() {
    for (name, value) in [
        ("motor.K_m", 0.0),
        ("motor.K_m", -0.1),
        ("motor.R_a", 0.0),
        ("motor.K_w", f64::NAN),
        ("motor.R_a", f64::INFINITY),
        ("gain", f64::NAN),
    ] {
        let mut m = with(&[(name, value)]);
        let err = m.initialize().unwrap_err();
        assert!(err.starts_with(name), "{name} = {value}: {err}");
    }
}
