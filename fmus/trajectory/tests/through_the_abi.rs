//! The Trajectory FMU through its exported C functions: parameters set
//! before initialization shape the profile, a serialized state (which holds
//! the profile) restores the time and the parameters, and a bad parameter
//! is refused at fmi2ExitInitializationMode by name.
use fmi2::import::{Fmu, Instance};

fn fmu() -> Fmu {
    Fmu::load(&fmi2::package::package_built_unit("trajectory").unwrap()).unwrap()
}

fn vr(fmu: &Fmu, name: &str) -> u32 {
    fmu.model_description().variable(name).unwrap().value_reference
}

fn read(fmu: &Fmu, inst: &mut Instance, names: &[&str]) -> Vec<f64> {
    let vrs: Vec<u32> = names.iter().map(|n| vr(fmu, n)).collect();
    let mut v = vec![0.0; vrs.len()];
    inst.get_real(&vrs, &mut v).unwrap();
    v
}

fn started(fmu: &Fmu, params: &[(&str, f64)]) -> Instance {
    let mut inst = fmu.instantiate("traj", false).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    let vrs: Vec<u32> = params.iter().map(|(n, _)| vr(fmu, n)).collect();
    let values: Vec<f64> = params.iter().map(|(_, v)| *v).collect();
    inst.set_real(&vrs, &values).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    inst
}

#[test]
fn a_serialized_state_restores_time_and_profile() {
    let fmu = fmu();
    // Test 6b: the turn at v_max = 0.5 m/s (radius 0.5/0.35 m).
    let mut inst = started(&fmu, &[("v_max", 0.5)]);
    let names = ["v", "omega", "x", "y", "psi", "omega_mR_ref"];
    let h = 0.01;
    let mut t = 0.0;
    for _ in 0..1000 {
        inst.do_step(t, h).unwrap();
        t += h;
    }
    let state = inst.get_fmu_state().unwrap();
    let bytes = inst.serialize_fmu_state(&state).unwrap();
    let at_10 = read(&fmu, &mut inst, &names);
    assert_eq!(at_10[0], 0.5);
    inst.do_step(t, h).unwrap();
    let next = read(&fmu, &mut inst, &names);

    let mut other = fmu.instantiate("other", false).unwrap();
    other.setup_experiment(None, 0.0, None).unwrap();
    other.enter_initialization_mode().unwrap();
    other.exit_initialization_mode().unwrap();
    let restored = other.deserialize_fmu_state(&bytes).unwrap();
    other.set_fmu_state(&restored).unwrap();
    assert_eq!(read(&fmu, &mut other, &names), at_10);
    other.do_step(t, h).unwrap();
    assert_eq!(read(&fmu, &mut other, &names), next);
    other.free_fmu_state(restored).unwrap();
    inst.free_fmu_state(state).unwrap();
}

#[test]
fn a_too_small_turn_is_refused_by_name() {
    let fmu = fmu();
    let mut inst = fmu.instantiate("bad", false).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.set_real(&[vr(&fmu, "turn_angle")], &[0.2]).unwrap();
    inst.enter_initialization_mode().unwrap();
    let err = inst.exit_initialization_mode().unwrap_err();
    assert!(err.to_string().contains("turn_angle"), "{err}");
}
