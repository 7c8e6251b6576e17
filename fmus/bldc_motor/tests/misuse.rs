//! Every misuse of the FMI 2.0 interface is answered with `fmi2Error` and a
//! reason logged under `logStatusError`, never with a crash (the glue is
//! shared, so this holds for every unit built with `fmi2::export_fmu!`).
mod common;

use common::{fmu, running, vr};
use fmi2::abi::*;
use fmi2::import::{Functions, Instance};
use std::ptr::{null, null_mut};

/// Asserts that `status` is fmi2Error and that `inst` logged an error
/// whose message contains `needle`.
fn refused(inst: &Instance, status: fmi2Status, needle: &str) {
    assert_eq!(status, fmi2Status::ERROR, "expected fmi2Error for '{needle}'");
    let log = inst.take_log();
    assert!(
        log.iter().any(|r| r.status == fmi2Status::ERROR
            && r.category == "logStatusError"
            && r.message.contains(needle)),
        "no logged error containing '{needle}' in {log:?}"
    );
}

#[test]
fn calls_in_the_wrong_state_are_refused() {
    let fmu = fmu();
    let case =
        |name: &str, call: &dyn Fn(&Functions, fmi2Component) -> fmi2Status, needle: &str| {
            let inst = fmu.instantiate(name, false).unwrap();
            let (f, c) = inst.raw();
            refused(&inst, call(f, c), needle);
        };
    // SAFETY (all closures): live component, valid arguments.
    case(
        "step",
        &|f, c| unsafe { (f.do_step)(c, 0.0, 1e-3, fmi2True) },
        "fmi2DoStep is not allowed in state Instantiated",
    );
    case(
        "exit",
        &|f, c| unsafe { (f.exit_initialization_mode)(c) },
        "not allowed in state Instantiated",
    );
    case("terminate", &|f, c| unsafe { (f.terminate)(c) }, "fmi2Terminate is not allowed");
    case(
        "get",
        &|f, c| {
            let mut v = 0.0;
            unsafe { (f.get_real)(c, &2, 1, &mut v) }
        },
        "fmi2GetReal is not allowed in state Instantiated",
    );

    let mut inst = running(&fmu, "setup-late", 0.0, 0.0);
    let (f, c) = inst.raw();
    refused(
        &inst,
        unsafe { (f.setup_experiment)(c, 0, 0.0, 0.0, 0, 0.0) },
        "fmi2SetupExperiment is not allowed in state StepComplete",
    );
    // After an error only a reset (or an FMU state) brings the instance back.
    let (f, c) = inst.raw();
    refused(&inst, unsafe { (f.do_step)(c, 0.0, 1e-3, fmi2True) }, "not allowed in state Error");
    inst.reset().unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    inst.do_step(0.0, 1e-3).unwrap();
}

#[test]
fn unknown_value_references_and_wrong_types_are_refused() {
    let fmu = fmu();
    let inst = running(&fmu, "vr", 0.0, 0.0);
    let (f, c) = inst.raw();
    let mut v = 0.0;
    refused(&inst, unsafe { (f.get_real)(c, &999, 1, &mut v) }, "unknown value reference 999");

    let inst = running(&fmu, "vr-set", 0.0, 0.0);
    let (f, c) = inst.raw();
    refused(&inst, unsafe { (f.set_real)(c, &1000, 1, &1.0) }, "unknown value reference 1000");

    let inst = running(&fmu, "type", 0.0, 0.0);
    let (f, c) = inst.raw();
    let mut b = 0;
    let v_a = vr(&fmu, "V_a");
    refused(&inst, unsafe { (f.get_boolean)(c, &v_a, 1, &mut b) }, "'V_a', a Real variable");

    let inst = running(&fmu, "integer", 0.0, 0.0);
    let (f, c) = inst.raw();
    let mut i = 0;
    refused(
        &inst,
        unsafe { (f.get_integer)(c, &v_a, 1, &mut i) },
        "fmi2GetInteger: value reference",
    );
}

#[test]
fn non_finite_and_out_of_range_values_are_refused_and_change_nothing() {
    let fmu = fmu();
    let v_a = vr(&fmu, "V_a");
    for (bad, needle) in [(f64::NAN, "'V_a' = NaN"), (f64::INFINITY, "'V_a' = inf")] {
        let mut inst = running(&fmu, "nan", 12.0, 0.0);
        let (f, c) = inst.raw();
        // A valid value first in the same call must not be applied either.
        let vrs = [vr(&fmu, "omega_m"), v_a];
        refused(&inst, unsafe { (f.set_real)(c, vrs.as_ptr(), 2, [5.0, bad].as_ptr()) }, needle);
        inst.reset().unwrap();
    }
    let mut inst = fmu.instantiate("range", false).unwrap();
    let (f, c) = inst.raw();
    refused(
        &inst,
        unsafe { (f.set_real)(c, &vr(&fmu, "motor.R_a"), 1, &-1.0) },
        "'motor.R_a' = -1 is outside [0, inf] Ohm",
    );
    inst.reset().unwrap();

    // An impossible parameter passes its range but not the model's check.
    inst.set_real(&[vr(&fmu, "motor.R_a")], &[0.0]).unwrap();
    inst.enter_initialization_mode().unwrap();
    let (f, c) = inst.raw();
    refused(&inst, unsafe { (f.exit_initialization_mode)(c) }, "motor.R_a must be finite and > 0");
}

#[test]
fn parameters_and_outputs_cannot_be_set_when_not_allowed() {
    let fmu = fmu();
    let inst = running(&fmu, "fixed", 0.0, 0.0);
    let (f, c) = inst.raw();
    refused(
        &inst,
        unsafe { (f.set_real)(c, &vr(&fmu, "motor.L_a"), 1, &1e-3) },
        "parameter 'motor.L_a' is fixed",
    );

    let inst = fmu.instantiate("output", false).unwrap();
    let (f, c) = inst.raw();
    refused(
        &inst,
        unsafe { (f.set_real)(c, &vr(&fmu, "i_a"), 1, &1.0) },
        "'i_a' is an Output and cannot be set",
    );

    // Inputs stay settable while stepping.
    let mut inst = running(&fmu, "input", 0.0, 0.0);
    inst.set_real(&[vr(&fmu, "V_a")], &[24.0]).unwrap();
}

#[test]
fn null_pointers_are_refused() {
    let fmu = fmu();
    let inst = running(&fmu, "null-vr", 0.0, 0.0);
    let (f, c) = inst.raw();
    let mut v = [0.0; 2];
    refused(&inst, unsafe { (f.get_real)(c, null(), 2, v.as_mut_ptr()) }, "vr is NULL but n = 2");

    let inst = running(&fmu, "null-value", 0.0, 0.0);
    let (f, c) = inst.raw();
    refused(
        &inst,
        unsafe { (f.set_real)(c, [0, 1].as_ptr(), 2, null()) },
        "value is NULL but n = 2",
    );

    let inst = running(&fmu, "null-state", 0.0, 0.0);
    let (f, c) = inst.raw();
    refused(&inst, unsafe { (f.get_fmu_state)(c, null_mut()) }, "output pointer is NULL");

    // A null component has no logger to report to: fmi2Error alone.
    let (f, _) = inst.raw();
    assert_eq!(unsafe { (f.do_step)(null_mut(), 0.0, 1e-3, fmi2True) }, fmi2Status::ERROR);
    unsafe { (f.free_instance)(null_mut()) };
    // n = 0 with null pointers is a valid empty call.
    let inst = running(&fmu, "empty", 0.0, 0.0);
    let (f, c) = inst.raw();
    assert_eq!(unsafe { (f.get_real)(c, null(), 0, null_mut()) }, fmi2Status::OK);
}

#[test]
fn bad_steps_are_refused() {
    let fmu = fmu();
    for (h, needle) in [
        (0.0, "communicationStepSize = 0"),
        (-1e-3, "communicationStepSize = -0.001"),
        (f64::NAN, "= NaN"),
    ] {
        let mut inst = running(&fmu, "h", 0.0, 0.0);
        let (f, c) = inst.raw();
        refused(&inst, unsafe { (f.do_step)(c, 0.0, h, fmi2True) }, needle);
        inst.reset().unwrap();
    }
    let mut inst = running(&fmu, "t", 0.0, 0.0);
    inst.do_step(0.0, 1e-3).unwrap();
    let (f, c) = inst.raw();
    refused(
        &inst,
        unsafe { (f.do_step)(c, 2e-3, 1e-3, fmi2True) },
        "currentCommunicationPoint = 0.002 s, but the FMU is at t = 0.001 s",
    );

    // A master that adds h repeatedly drifts by ULPs: accepted.
    let mut inst = running(&fmu, "drift", 0.0, 0.0);
    let mut t = 0.0;
    for _ in 0..1000 {
        inst.do_step(t, 0.1).unwrap();
        t += 0.1;
    }
    assert_ne!(t, 100.0, "the sum drifts from the exact time");
    inst.do_step(t, 0.1).unwrap();

    // Past the stop time of fmi2SetupExperiment.
    let mut inst = fmu.instantiate("stop", false).unwrap();
    inst.setup_experiment(None, 0.0, Some(1e-3)).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    let (f, c) = inst.raw();
    refused(&inst, unsafe { (f.do_step)(c, 0.0, 2e-3, fmi2True) }, "past stopTime");
}

#[test]
fn instantiation_checks_the_guid_and_the_interface_type() {
    let fmu = fmu();
    let f = fmu.functions();
    let logged = std::sync::Mutex::new(Vec::<String>::new());
    let target = fmi2::import::LogTarget::collecting(&logged);
    let callbacks = target.callbacks();
    let guid = std::ffi::CString::new(fmu.model_description().guid.clone()).unwrap();
    let instantiate = |kind, guid: &std::ffi::CStr| unsafe {
        (f.instantiate)(c"x".as_ptr(), kind, guid.as_ptr(), null(), &callbacks, 0, 0)
    };
    assert!(instantiate(fmi2CoSimulation, c"{00000000-0000-0000-0000-000000000000}").is_null());
    assert!(instantiate(fmi2ModelExchange, &guid).is_null());
    let c = instantiate(fmi2CoSimulation, &guid);
    assert!(!c.is_null());
    unsafe { (f.free_instance)(c) };
    let logged = logged.lock().unwrap();
    assert!(logged[0].contains("does not match this binary's"), "{logged:?}");
    assert!(logged[1].contains("Co-Simulation only"), "{logged:?}");
}

#[test]
fn foreign_states_garbage_bytes_and_unsupported_functions_are_refused() {
    let fmu = fmu();
    let mut a = running(&fmu, "a", 0.0, 0.0);
    let state = a.get_fmu_state().unwrap();
    let b = running(&fmu, "b", 0.0, 0.0);
    let (f, c) = b.raw();
    // SAFETY of the test: the pointer is one the FMU itself must reject.
    let foreign: fmi2FMUstate = unsafe { std::mem::transmute_copy(&state) };
    refused(&b, unsafe { (f.set_fmu_state)(c, foreign) }, "is not an FMU state of this instance");
    a.free_fmu_state(state).unwrap();

    let mut d = running(&fmu, "bytes", 0.0, 0.0);
    let err = d.deserialize_fmu_state(b"not a state").err().unwrap();
    assert!(err.messages.iter().any(|m| m.contains("not a serialized state of this FMU")), "{err}");

    for (name, call, needle) in [
        (
            "dd",
            (|f: &Functions, c| unsafe {
                (f.get_directional_derivative)(c, null(), 0, null(), 0, null(), null_mut())
            }) as fn(&Functions, fmi2Component) -> fmi2Status,
            "providesDirectionalDerivative = false",
        ),
        ("cancel", |f, c| unsafe { (f.cancel_step)(c) }, "fmi2CancelStep is not supported"),
        (
            "derivs",
            |f, c| unsafe { (f.set_real_input_derivatives)(c, null(), 0, null(), null()) },
            "canInterpolateInputs = false",
        ),
        (
            "log",
            |f, c| unsafe { (f.set_debug_logging)(c, 1, 1, [c"logEverything".as_ptr()].as_ptr()) },
            "unknown log category 'logEverything'",
        ),
    ] {
        let inst = running(&fmu, name, 0.0, 0.0);
        let (f, c) = inst.raw();
        refused(&inst, call(f, c), needle);
    }
}

#[test]
fn status_queries_answer_what_they_can() {
    let fmu = fmu();
    let mut inst = running(&fmu, "status", 0.0, 0.0);
    inst.do_step(0.0, 0.25).unwrap();
    let (f, c) = inst.raw();
    let mut t = 0.0;
    assert_eq!(unsafe { (f.get_real_status)(c, fmi2LastSuccessfulTime, &mut t) }, fmi2Status::OK);
    assert_eq!(t, 0.25);
    let mut terminated = 1;
    assert_eq!(
        unsafe { (f.get_boolean_status)(c, fmi2Terminated, &mut terminated) },
        fmi2Status::OK
    );
    assert_eq!(terminated, fmi2False);
    let mut s = fmi2Status::OK;
    assert_eq!(unsafe { (f.get_status)(c, fmi2DoStepStatus, &mut s) }, fmi2Status::DISCARD);
}

#[test]
fn get_set_state_and_serialization_repeat_a_step_bit_for_bit() {
    let fmu = fmu();
    let out = [vr(&fmu, "i_a"), vr(&fmu, "tau_m")];
    let mut inst = running(&fmu, "state", 24.0, 30.0);
    let step_and_read = |inst: &mut Instance, t: f64| {
        inst.do_step(t, 1e-3).unwrap();
        let mut v = [0.0; 2];
        inst.get_real(&out, &mut v).unwrap();
        v.map(f64::to_bits)
    };
    step_and_read(&mut inst, 0.0);
    let state = inst.get_fmu_state().unwrap();
    let bytes = inst.serialize_fmu_state(&state).unwrap();
    let first = step_and_read(&mut inst, 1e-3);
    assert_ne!(first, step_and_read(&mut inst, 2e-3), "the current still rises");

    inst.set_fmu_state(&state).unwrap();
    assert_eq!(step_and_read(&mut inst, 1e-3), first);

    let restored = inst.deserialize_fmu_state(&bytes).unwrap();
    step_and_read(&mut inst, 2e-3);
    inst.set_fmu_state(&restored).unwrap();
    assert_eq!(step_and_read(&mut inst, 1e-3), first);
    inst.free_fmu_state(restored).unwrap();
    inst.free_fmu_state(state).unwrap();
}
