//! The Foreign FMU through `fmi2::import`, as a master drives it: a start
//! set on the output `x` before initialization is x0 of the exact solution
//! `x0 + k (t - t0)`, String variables round-trip, a step past
//! `t_terminate` ends the run (fmi2Discard, fmi2Terminated) and one past
//! `t_discard` fails it, and misuse is fmi2Error, never a crash.
use fmi2::abi::*;
use fmi2::import::{Fmu, Instance};
use fmi2::schema::VariableType;

fn fmu() -> Fmu {
    Fmu::load(&fmi2::package::package_built_unit("foreign").unwrap()).unwrap()
}

fn vr(fmu: &Fmu, name: &str) -> u32 {
    fmu.model_description().variable(name).unwrap().value_reference
}

fn real(fmu: &Fmu, inst: &mut Instance, name: &str) -> f64 {
    let mut v = [0.0];
    inst.get_real(&[vr(fmu, name)], &mut v).unwrap();
    v[0]
}

fn integer(fmu: &Fmu, inst: &mut Instance, name: &str) -> i32 {
    let mut v = [0];
    inst.get_integer(&[vr(fmu, name)], &mut v).unwrap();
    v[0]
}

/// An initialized instance starting at `t0` with the Real parameters and
/// starts of `reals` set before initialization.
fn started(fmu: &Fmu, t0: f64, reals: &[(&str, f64)]) -> Instance {
    let mut inst = fmu.instantiate("foreign1", false).unwrap();
    inst.setup_experiment(None, t0, None).unwrap();
    let vrs: Vec<u32> = reals.iter().map(|(n, _)| vr(fmu, n)).collect();
    let values: Vec<f64> = reals.iter().map(|(_, v)| *v).collect();
    inst.set_real(&vrs, &values).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    inst
}

#[test]
fn the_description_has_the_variables_a_master_needs() {
    let fmu = fmu();
    let md = fmu.model_description();
    let kind = |n: &str| md.variable(n).unwrap().kind().unwrap();
    assert_eq!(kind("label"), VariableType::String);
    assert_eq!(kind("level"), VariableType::Enumeration);
    let cs = md.co_simulation.as_ref().unwrap();
    assert!(cs.can_handle_variable_communication_step_size);
    assert!(!cs.can_get_and_set_fmu_state);
}

#[test]
fn x_follows_its_exact_solution_from_the_start_a_master_set() {
    let fmu = fmu();
    let (x0, k, t0, h) = (3.0, 0.25, 0.5, 0.1);
    let mut inst = started(&fmu, t0, &[("x", x0), ("k", k)]);
    assert_eq!(real(&fmu, &mut inst, "x"), x0);
    assert_eq!(integer(&fmu, &mut inst, "counter"), 0);
    assert_eq!(integer(&fmu, &mut inst, "level"), 1, "low at counter 0");
    let mut t = t0;
    for n in 1..=15 {
        inst.do_step(t, h).unwrap();
        t += h;
        let exact = x0 + k * (t0 + n as f64 * h - t0);
        let x = real(&fmu, &mut inst, "x");
        assert!((x - exact).abs() <= 1e-12, "step {n}: x = {x}, exact {exact}");
        assert_eq!(integer(&fmu, &mut inst, "counter"), n);
        assert_eq!(integer(&fmu, &mut inst, "level"), if n % 2 == 1 { 2 } else { 1 });
    }
    assert!(!inst.get_boolean_status(fmi2Terminated).unwrap());
    let last = inst.get_real_status(fmi2LastSuccessfulTime).unwrap();
    assert!((last - 2.0).abs() < 1e-12, "{last}");
    inst.terminate().unwrap();
}

#[test]
fn strings_are_set_read_and_echoed() {
    let fmu = fmu();
    let [label, text, echo] = ["label", "text", "echo"].map(|n| vr(&fmu, n));
    let mut inst = fmu.instantiate("strings", false).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.set_string(&[label], &["left wheel"]).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    assert_eq!(inst.get_string(&[label, text, echo]).unwrap(), ["left wheel", "", "left wheel:"]);
    inst.set_string(&[text], &["ok, 100 %"]).unwrap();
    assert_eq!(inst.get_string(&[echo]).unwrap(), ["left wheel:ok, 100 %"]);
    inst.do_step(0.0, 0.1).unwrap();
    assert_eq!(inst.get_string(&[echo, label]).unwrap(), ["left wheel:ok, 100 %", "left wheel"]);
}

#[test]
fn a_step_past_t_terminate_ends_the_run_at_its_start() {
    let fmu = fmu();
    let mut inst = started(&fmu, 0.0, &[("t_terminate", 1.0)]);
    let (h, mut t) = (0.1, 0.0);
    for _ in 0..10 {
        inst.do_step(t, h).unwrap();
        t += h; // 0.9999999999999999 after ten steps
    }
    let e = inst.do_step(t, h).unwrap_err();
    assert_eq!(e.status, fmi2Status::DISCARD);
    assert!(inst.get_boolean_status(fmi2Terminated).unwrap());
    let last = inst.get_real_status(fmi2LastSuccessfulTime).unwrap();
    assert!((last - 1.0).abs() < 1e-12, "{last}");
    assert_eq!(integer(&fmu, &mut inst, "counter"), 10);
    assert!((real(&fmu, &mut inst, "x") - 2.0).abs() < 1e-12, "x = 1 + 1 s * 1/s");
    // No step after the end; the instance is then reset (or terminated).
    assert_eq!(inst.do_step(t, h).unwrap_err().status, fmi2Status::ERROR);
    inst.reset().unwrap();
}

#[test]
fn a_step_past_t_discard_fails_without_ending_the_run() {
    let fmu = fmu();
    let mut inst = started(&fmu, 0.0, &[("t_discard", 0.35)]);
    for (i, t) in [0.0, 0.1, 0.2].into_iter().enumerate() {
        inst.do_step(t, 0.1).unwrap();
        assert_eq!(integer(&fmu, &mut inst, "counter"), i as i32 + 1);
    }
    let e = inst.do_step(0.30000000000000004, 0.1).unwrap_err();
    assert_eq!(e.status, fmi2Status::DISCARD);
    assert!(!inst.get_boolean_status(fmi2Terminated).unwrap());
    let last = inst.get_real_status(fmi2LastSuccessfulTime).unwrap();
    assert!((last - 0.3).abs() < 1e-12, "{last}");
    assert_eq!(integer(&fmu, &mut inst, "counter"), 3);
    inst.terminate().unwrap();
}

#[test]
fn misuse_is_an_error_never_a_crash() {
    let fmu = fmu();
    let error = |r: Result<fmi2Status, fmi2::import::CallError>| r.unwrap_err().status;
    // Unknown value references and wrong types.
    let mut inst = started(&fmu, 0.0, &[]);
    assert_eq!(error(inst.get_real(&[9], &mut [0.0])), fmi2Status::ERROR);
    inst.reset().unwrap();
    assert_eq!(error(inst.set_boolean(&[0], &[true])), fmi2Status::ERROR);
    inst.reset().unwrap();
    // A parameter after initialization, a calculated output at any time.
    let mut inst = started(&fmu, 0.0, &[]);
    assert_eq!(error(inst.set_real(&[vr(&fmu, "k")], &[2.0])), fmi2Status::ERROR);
    let mut inst = started(&fmu, 0.0, &[]);
    assert_eq!(error(inst.set_string(&[vr(&fmu, "echo")], &["x"])), fmi2Status::ERROR);
    // A step at the wrong time, and from the wrong state.
    let mut inst = started(&fmu, 0.0, &[]);
    assert_eq!(error(inst.do_step(0.5, 0.1)), fmi2Status::ERROR);
    let mut inst = fmu.instantiate("early", false).unwrap();
    assert_eq!(error(inst.do_step(0.0, 0.1)), fmi2Status::ERROR);

    // Null pointers through the raw functions.
    let f = fmu.functions();
    let inst = started(&fmu, 0.0, &[]);
    let (_, c) = inst.raw();
    unsafe {
        assert_eq!((f.do_step)(std::ptr::null_mut(), 0.0, 0.1, fmi2True), fmi2Status::ERROR);
        let mut v = 0.0;
        assert_eq!((f.get_real)(c, std::ptr::null(), 1, &mut v), fmi2Status::ERROR);
        assert_eq!((f.reset)(c), fmi2Status::OK);
        let vr0 = 1u32;
        let null_string: fmi2String = std::ptr::null();
        assert_eq!((f.set_string)(c, &vr0, 1, &null_string), fmi2Status::ERROR);
        assert_eq!((f.reset)(c), fmi2Status::OK);
        assert_eq!(
            (f.get_boolean_status)(c, fmi2Terminated, std::ptr::null_mut()),
            fmi2Status::ERROR
        );
        let name = c"wrong guid";
        let callbacks = fmi2CallbackFunctions {
            logger: None,
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: std::ptr::null_mut(),
        };
        let other = (f.instantiate)(
            name.as_ptr(),
            fmi2CoSimulation,
            c"{0}".as_ptr(),
            c"".as_ptr(),
            &callbacks,
            0,
            0,
        );
        assert!(other.is_null());
        assert!((f.instantiate)(
            name.as_ptr(),
            fmi2CoSimulation,
            c"".as_ptr(),
            c"".as_ptr(),
            std::ptr::null(),
            0,
            0
        )
        .is_null());
    }
}
