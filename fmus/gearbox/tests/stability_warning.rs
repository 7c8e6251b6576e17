//! The Gearbox warns, once per step size, when its stiction zone is too
//! narrow for explicit coupling at that step and its J_eff
//! (omega_t < h n^2 f_coul / J_eff), and stays silent when it is wide enough.
use fmi2::abi::fmi2Status;
use fmi2::import::{Fmu, Instance};

fn gearbox(omega_t: f64) -> Instance {
    let fmu = Fmu::load(&fmi2::package::package_built_unit("gearbox").unwrap()).unwrap();
    let vr = |name: &str| fmu.model_description().variable(name).unwrap().value_reference;
    let mut inst = fmu.instantiate("gear", false).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.set_real(&[vr("transmission.omega_t")], &[omega_t]).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    inst
}

fn warnings(inst: &Instance) -> Vec<String> {
    inst.take_log()
        .into_iter()
        .filter(|r| r.status == fmi2Status::WARNING && r.category == "logStatusWarning")
        .map(|r| r.message)
        .collect()
}

#[test]
fn the_thesis_zone_is_too_narrow_at_one_millisecond() {
    // Default J_eff = n^2 J_t = 0.5048 kg.m2: the bound at 1 ms is 0.2563 rad/s.
    let mut inst = gearbox(0.01);
    assert_eq!(inst.do_step(0.0, 1e-3).unwrap(), fmi2Status::WARNING);
    let w = warnings(&inst);
    assert_eq!(w.len(), 1, "{w:?}");
    assert!(
        w[0].contains("omega_t = 0.01 rad/s is below h n^2 f_coul / J_eff = 0.2563 rad/s"),
        "{w:?}"
    );
    // Once per step size.
    assert_eq!(inst.do_step(1e-3, 1e-3).unwrap(), fmi2Status::OK);
    assert!(warnings(&inst).is_empty());
    // A new step size is checked again: 1e-5 s needs only 0.0026 rad/s.
    assert_eq!(inst.do_step(2e-3, 1e-5).unwrap(), fmi2Status::OK);
    assert!(warnings(&inst).is_empty());
}

#[test]
fn a_zone_wide_enough_for_the_step_gives_no_warning() {
    let mut inst = gearbox(0.26);
    assert_eq!(inst.do_step(0.0, 1e-3).unwrap(), fmi2Status::OK);
    assert!(warnings(&inst).is_empty());
}
