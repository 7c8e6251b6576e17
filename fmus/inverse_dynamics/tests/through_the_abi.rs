//! The InverseDynamics FMU through its exported C functions: test 1's
//! forces at rest, the Boolean outputs and the Boolean parameter, direct
//! feedthrough (outputs follow an input set after a step without another
//! step), and a bad parameter refused at fmi2ExitInitializationMode by name.
use fmi2::import::{Fmu, Instance};

fn fmu() -> Fmu {
    Fmu::load(&fmi2::package::package_built_unit("inverse_dynamics").unwrap()).unwrap()
}

fn vr(fmu: &Fmu, name: &str) -> u32 {
    fmu.model_description().variable(name).unwrap().value_reference
}

fn real(fmu: &Fmu, inst: &mut Instance, name: &str) -> f64 {
    let mut v = [0.0];
    inst.get_real(&[vr(fmu, name)], &mut v).unwrap();
    v[0]
}

fn boolean(fmu: &Fmu, inst: &mut Instance, name: &str) -> bool {
    let mut v = [false];
    inst.get_boolean(&[vr(fmu, name)], &mut v).unwrap();
    v[0]
}

fn started(fmu: &Fmu, bearing_friction: bool) -> Instance {
    let mut inst = fmu.instantiate("inv", false).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.set_boolean(&[vr(fmu, "bearing_friction")], &[bearing_friction]).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    inst
}

#[test]
fn test_1_at_rest_then_a_hard_start_on_the_rear_castor() {
    let fmu = fmu();
    let mut inst = started(&fmu, false);
    // Ch. 5 test 1: the Adams model, which carries the castors as the
    // design robot does, has 296.72 / 313.29 / 33.5 N.
    for (name, adams) in [("Fz_L", 296.72), ("Fz_R", 313.29), ("Fz_castor", 33.5)] {
        let ours = real(&fmu, &mut inst, name);
        assert!((ours - adams).abs() < 0.5, "{name} = {ours}");
    }
    assert!(boolean(&fmu, &mut inst, "castor_front"));
    assert!(boolean(&fmu, &mut inst, "safe"));

    inst.do_step(0.0, 1e-3).unwrap();
    inst.set_real(&[vr(&fmu, "v"), vr(&fmu, "v_dot")], &[0.5, 2.0]).unwrap();
    assert!(!boolean(&fmu, &mut inst, "castor_front"));
    assert!(real(&fmu, &mut inst, "Fz_castor") > 0.0);
}

#[test]
fn the_boolean_parameter_switches_the_bearing_friction() {
    let fmu = fmu();
    let cruise = |bearing| {
        let mut inst = started(&fmu, bearing);
        inst.set_real(&[vr(&fmu, "v")], &[0.5]).unwrap();
        let mut on = [false];
        inst.get_boolean(&[vr(&fmu, "bearing_friction")], &mut on).unwrap();
        assert_eq!(on[0], bearing);
        real(&fmu, &mut inst, "tau_L")
    };
    assert!(cruise(true) > cruise(false) + 0.1);
}

#[test]
fn a_bad_margin_is_refused_by_name() {
    let fmu = fmu();
    let mut inst = fmu.instantiate("bad", false).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.set_real(&[vr(&fmu, "margin")], &[1.0]).unwrap();
    inst.enter_initialization_mode().unwrap();
    let err = inst.exit_initialization_mode().unwrap_err();
    assert!(err.to_string().contains("margin"), "{err}");
}
