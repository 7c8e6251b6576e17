//! The Feedforward FMU through its exported C functions: eq. 7.17's steady
//! state for the design motor (table 7.1, written here), direct
//! feedthrough (the output follows an input set after a step, without
//! another step), and bad parameters refused by name, a zero K_m at
//! fmi2ExitInitializationMode and a gain out of [0, 1] at the set.
use fmi2::import::{Fmu, Instance};

fn fmu() -> Fmu {
    Fmu::load(&fmi2::package::package_built_unit("feedforward").unwrap()).unwrap()
}

fn vr(fmu: &Fmu, name: &str) -> u32 {
    fmu.model_description().variable(name).unwrap().value_reference
}

fn real(fmu: &Fmu, inst: &mut Instance, name: &str) -> f64 {
    let mut v = [0.0];
    inst.get_real(&[vr(fmu, name)], &mut v).unwrap();
    v[0]
}

fn started(fmu: &Fmu, name: &str) -> Instance {
    let mut inst = fmu.instantiate(name, false).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    inst
}

#[test]
fn the_ramps_end_then_a_torque_step_between_steps() {
    let fmu = fmu();
    let mut inst = started(&fmu, "ff");
    // The end of the ch. 7.4 ramp: 0.5 m/s is 125 rad/s at the motor
    // (n = 25, R = 0.1 m); table 7.1: R_a = 0.055 Ohm, K_m = 0.1156 N.m/A,
    // K_w = 0.095 V.s/rad.
    let (tau_m, omega_m) = (0.6, 125.0);
    inst.set_real(&[vr(&fmu, "tau_m"), vr(&fmu, "omega_m")], &[tau_m, omega_m]).unwrap();
    let by_hand = 0.055 * tau_m / 0.1156 + 0.095 * omega_m;
    assert!((by_hand - 12.160467).abs() < 1e-6, "{by_hand}");
    assert!((real(&fmu, &mut inst, "V_ff") - by_hand).abs() < 1e-12);
    inst.do_step(0.0, 1e-3).unwrap();
    inst.set_real(&[vr(&fmu, "tau_m")], &[0.0]).unwrap();
    assert!((real(&fmu, &mut inst, "V_ff") - 0.095 * omega_m).abs() < 1e-12);
}

#[test]
fn a_zero_torque_constant_is_refused_by_name_at_exit_initialization() {
    let fmu = fmu();
    let mut inst = fmu.instantiate("bad", false).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.set_real(&[vr(&fmu, "motor.K_m")], &[0.0]).unwrap();
    inst.enter_initialization_mode().unwrap();
    let err = inst.exit_initialization_mode().unwrap_err();
    assert!(err.to_string().contains("motor.K_m"), "{err}");
}

#[test]
fn a_gain_beyond_1_is_refused_by_name_at_the_set() {
    let fmu = fmu();
    let mut inst = fmu.instantiate("bad", false).unwrap();
    let err = inst.set_real(&[vr(&fmu, "gain")], &[1.5]).unwrap_err();
    assert!(err.to_string().contains("gain"), "{err}");
}
