//! The importer's logger formats what the FMU passes: a printf format and
//! its variadic arguments (FMI 2.0 ch. 2.1.5), as Foreign, like other tools'
//! FMUs, sends them. The texts expected here are what C's printf makes of
//! the formats in Foreign's source (FMPy shows the same, in
//! tests/test_foreign_fmu.py).
use fmi2::abi::*;
use fmi2::import::{Fmu, Instance, LogRecord};

fn fmu() -> Fmu {
    Fmu::load(&fmi2::package::package_built_unit("foreign").unwrap()).unwrap()
}

fn vr(fmu: &Fmu, name: &str) -> u32 {
    fmu.model_description().variable(name).unwrap().value_reference
}

fn started(fmu: &Fmu, label: &str, reals: &[(&str, f64)]) -> Instance {
    let mut inst = fmu.instantiate("left", false).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.set_string(&[vr(fmu, "label")], &[label]).unwrap();
    for (name, value) in reals {
        inst.set_real(&[vr(fmu, name)], &[*value]).unwrap();
    }
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    inst
}

#[test]
fn the_initialization_message_arrives_with_its_arguments() {
    let fmu = fmu();
    let inst = started(&fmu, "foreign", &[]);
    assert_eq!(
        inst.take_log(),
        [LogRecord {
            status: fmi2Status::OK,
            category: "logStatusOK".into(),
            message: "foreign has 3 items (0.500)".into(),
        }]
    );
}

#[test]
fn a_long_argument_is_not_cut() {
    let fmu = fmu();
    let label: String = (0..5000).map(|i| char::from(b'a' + (i % 26) as u8)).collect();
    let inst = started(&fmu, &label, &[]);
    let log = inst.take_log();
    assert_eq!(log.len(), 1);
    assert_eq!(log[0].message, format!("{label} has 3 items (0.500)"));
}

#[test]
fn a_discarded_step_names_its_reason_in_the_error() {
    let fmu = fmu();
    let mut inst = started(&fmu, "foreign", &[("t_discard", 0.35)]);
    for t in [0.0, 0.1, 0.2] {
        inst.do_step(t, 0.1).unwrap();
    }
    let e = inst.do_step(0.30000000000000004, 0.1).unwrap_err();
    let text = "step from 0.3 s over 0.1 s discarded: it would end after t_discard";
    assert_eq!(e.messages.last().map(String::as_str), Some(text), "{e}");
    assert!(e.to_string().contains(text), "{e}");
}

#[test]
fn the_end_of_the_run_is_logged_with_the_instance_and_the_time() {
    let fmu = fmu();
    let mut inst = started(&fmu, "foreign", &[("t_terminate", 0.25)]);
    inst.take_log();
    inst.do_step(0.0, 0.125).unwrap();
    inst.do_step(0.125, 0.125).unwrap();
    assert_eq!(inst.do_step(0.25, 0.125).unwrap_err().status, fmi2Status::DISCARD);
    let log = inst.take_log();
    assert_eq!(log.len(), 1, "{log:?}");
    assert_eq!(log[0].status, fmi2Status::DISCARD);
    assert_eq!(log[0].category, "logStatusDiscard");
    assert_eq!(log[0].message, "left: the simulation ends at t = 0.25 s");
}

#[test]
fn an_error_given_as_a_string_argument_reads_whole() {
    let fmu = fmu();
    let mut inst = started(&fmu, "foreign", &[]);
    let e = inst.get_real(&[9], &mut [0.0]).unwrap_err();
    assert_eq!(e.messages.last().unwrap(), "fmi2GetReal: no Real variable has value reference 9");
}
