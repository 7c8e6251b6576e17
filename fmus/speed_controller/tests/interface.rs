//! What a host sees of the unit: the description it ships (units, the
//! feedthrough of `V_a`, the `method` enumeration), another method chosen
//! through `fmi2SetInteger`, and FMU states that repeat a run bit for bit.
mod common;

use agv_models::speed_controller::{Controller, DiscreteController, Discretisation};
use common::{fmu, get, initializing, running, set_inputs, vr};

const TS: f64 = 0.05;

#[test]
fn the_description_declares_units_feedthrough_and_the_methods() {
    let fmu = fmu();
    let md = fmu.model_description();
    let unit = |name: &str| md.variable(name).unwrap().unit().unwrap().to_owned();
    assert_eq!(unit("K"), "V/rad");
    assert_eq!((unit("z1"), unit("Ts"), unit("V_a")), ("rad/s".into(), "s".into(), "V".into()));

    let index = |name: &str| {
        md.model_variables.variables.iter().position(|v| v.name == name).unwrap() as u32 + 1
    };
    let outputs = &md.model_structure.outputs.as_ref().unwrap().unknowns;
    let v_a = outputs.iter().find(|u| u.index == index("V_a")).unwrap();
    let inputs = ["omega_ref", "omega_meas", "u_ff"].map(index).to_vec();
    assert_eq!(v_a.dependencies.as_ref(), Some(&inputs));

    let method = md.variable("method").unwrap().enumeration.as_ref().unwrap();
    assert_eq!((method.declared_type.as_deref(), method.start), (Some("Discretisation"), Some(1)));
    let types = &md.type_definitions.as_ref().unwrap().simple_types;
    let items: Vec<&str> =
        types[0].enumeration.as_ref().unwrap().items.iter().map(|i| i.name.as_str()).collect();
    assert_eq!(items, ["tustin", "zoh", "forward-euler", "backward-euler"]);
}

#[test]
fn the_zoh_method_runs_the_zoh_equivalent() {
    let fmu = fmu();
    let mut inst = initializing(&fmu, "zoh", &[("supply.V_max", 0.0)]);
    inst.set_integer(&[vr(&fmu, "method")], &[2]).unwrap();
    let mut method = [0];
    inst.get_integer(&[vr(&fmu, "method")], &mut method).unwrap();
    assert_eq!(method, [2]);
    inst.exit_initialization_mode().unwrap();
    let mut model =
        DiscreteController::new(&Controller::eq7_30(), Discretisation::Zoh, TS, 0.0).unwrap();
    set_inputs(&fmu, &mut inst, 10.0, 0.0, 0.0);
    for k in 0..100 {
        let v = get(&fmu, &mut inst, "V_a");
        let want = model.sample(10.0, 0.0);
        assert!((v - want).abs() <= 1e-14 * want.abs().max(1.0), "{k}: {v} vs {want}");
        inst.do_step(k as f64 * TS, TS).unwrap();
    }
    // A strictly proper C(s) sampled with a hold has no feedthrough.
    let mut first = initializing(&fmu, "zoh-first", &[]);
    first.set_integer(&[vr(&fmu, "method")], &[2]).unwrap();
    first.exit_initialization_mode().unwrap();
    set_inputs(&fmu, &mut first, 10.0, 0.0, 0.0);
    assert_eq!(get(&fmu, &mut first, "V_a"), 0.0);
}

#[test]
fn a_saved_state_repeats_the_run_bit_for_bit() {
    let fmu = fmu();
    let mut inst = running(&fmu, "state", &[]);
    set_inputs(&fmu, &mut inst, 50.0, 10.0, 1.0);
    let run = |inst: &mut fmi2::import::Instance, from: usize| -> Vec<u64> {
        (from..from + 30)
            .map(|i| {
                inst.do_step(i as f64 * 0.01, 0.01).unwrap();
                get(&fmu, inst, "V_a").to_bits()
            })
            .collect()
    };
    run(&mut inst, 0);
    let state = inst.get_fmu_state().unwrap();
    let bytes = inst.serialize_fmu_state(&state).unwrap();
    let first = run(&mut inst, 30);
    inst.set_fmu_state(&state).unwrap();
    assert_eq!(run(&mut inst, 30), first);
    let restored = inst.deserialize_fmu_state(&bytes).unwrap();
    inst.set_fmu_state(&restored).unwrap();
    assert_eq!(run(&mut inst, 30), first);
    inst.free_fmu_state(restored).unwrap();
    inst.free_fmu_state(state).unwrap();
}
