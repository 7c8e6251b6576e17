//! Every misuse of the unit is an `fmi2Error` with a reason that names the
//! parameter or the step.
mod common;

use common::{fmu, initializing, running, vr};
use fmi2::import::Instance;

/// The messages the last failed call logged, joined.
fn reason(result: Result<fmi2::abi::fmi2Status, fmi2::import::CallError>) -> String {
    result.expect_err("the call must fail").messages.join("; ")
}

fn leaving(inst: &mut Instance) -> String {
    reason(inst.exit_initialization_mode())
}

#[test]
fn impossible_parameters_are_refused_when_initialization_ends() {
    let fmu = fmu();
    for (params, needle) in [
        (&[("Ts", 0.0)][..], "Ts must be finite and > 0, got 0"),
        (&[("z1", 0.0)][..], "z1 must be finite and > 0, got 0"),
        (&[("z2", 0.0), ("p2", 0.0), ("p1", 0.0)][..], "p1 must be finite and > 0, got 0"),
        (&[("K", 0.0)][..], "K must be finite and > 0, got 0"),
    ] {
        let mut inst = initializing(&fmu, "bad", params);
        let why = leaving(&mut inst);
        assert!(why.contains(needle), "{params:?}: {why}");
    }
}

#[test]
fn out_of_range_values_are_refused_when_set() {
    let fmu = fmu();
    for (name, value, needle) in [
        ("supply.V_max", -1.0, "'supply.V_max' = -1 is outside [0, inf] V"),
        ("Ts", -0.05, "'Ts' = -0.05 is outside [0, inf] s"),
        ("p2", f64::NAN, "'p2' = NaN is not a finite number"),
        ("omega_meas", f64::INFINITY, "'omega_meas' = inf is not a finite number"),
    ] {
        let mut inst = fmu.instantiate("range", false).unwrap();
        let why = reason(inst.set_real(&[vr(&fmu, name)], &[value]));
        assert!(why.contains(needle), "{name}: {why}");
    }
    let mut inst = fmu.instantiate("method", false).unwrap();
    let why = reason(inst.set_integer(&[vr(&fmu, "method")], &[5]));
    assert!(why.contains("'method' = 5 is not an item of Discretisation (1 = tustin, 2 = zoh, 3 = forward-euler, 4 = backward-euler)"), "{why}");
}

#[test]
fn parameters_are_fixed_once_running() {
    let fmu = fmu();
    let mut inst = running(&fmu, "fixed", &[]);
    let why = reason(inst.set_real(&[vr(&fmu, "Ts")], &[0.01]));
    assert!(why.contains("parameter 'Ts' is fixed"), "{why}");
    let mut inst = running(&fmu, "fixed-method", &[]);
    let why = reason(inst.set_integer(&[vr(&fmu, "method")], &[2]));
    assert!(why.contains("parameter 'method' is fixed"), "{why}");
}
