//! The `Foreign` FMU, a test unit that behaves the way other tools' FMUs do
//! and the `fmi2` crate's export glue never does. It is written by hand
//! against the raw C types of [`fmi2::abi`], not with `fmi2::export_fmu!`:
//!
//! - it calls the host's variadic logger with printf formats and their
//!   arguments (`"%s has %d items (%.3f)"` on fmi2ExitInitializationMode,
//!   and every error as `"%s"` with the reason as argument, as Dymola's
//!   FMUs do), so a host that drops the arguments shows the format;
//! - it holds String variables (`label`, `text`, `echo`) and an
//!   Enumeration (`level`);
//! - it ends a run by answering `fmi2DoStep` with `fmi2Discard` and
//!   `fmi2Terminated = true` (the first step ending after `t_terminate`,
//!   like the Modelica Reference-FMUs' Stair), and fails a step with
//!   `fmi2Discard` and `fmi2Terminated = false` after `t_discard`;
//! - `x` is an output with `initial="exact"`, whose start a master may set
//!   before initialization: it is x0 of `x(t) = x0 + k (t - t0)`, exact in
//!   floating point up to one multiplication, so tests check it analytically.
//!
//! It still never crashes its host: null pointers, unknown value
//! references, wrong types and calls in the wrong state are `fmi2Error`
//! with the reason logged (the instance then in the error state until
//! fmi2Reset, as the standard has it), and no panic crosses the C boundary.
//! Its categories are all on until switched off by name; it logs them
//! whatever `loggingOn` says, as many exporters do for status messages.
//!
//! Its `modelDescription.xml` is written by hand beside this file; the two
//! describing exports hand it and `index.html` to `fmi2::package`, which
//! packages this library like every other unit.
#![allow(non_snake_case, clippy::missing_safety_doc)]
mod log;
mod slave;
mod unsupported;
mod values;

use fmi2::abi::*;
use log::{Logger, CATEGORIES};
use slave::{Outcome, Slave, State};
use std::ffi::{c_char, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr::null_mut;

/// The `guid` of modelDescription.xml, which fmi2Instantiate checks.
pub const GUID: &str = "{8c4e5a51-3f0b-4d7e-9a62-0f6b1c2d7e93}";
pub const MODEL_DESCRIPTION: &str = include_str!("../modelDescription.xml");

#[no_mangle]
pub extern "C" fn agvsim_fmi2_model_description() -> *const c_char {
    concat!(include_str!("../modelDescription.xml"), "\0").as_ptr().cast()
}

#[no_mangle]
pub extern "C" fn agvsim_fmi2_documentation() -> *const c_char {
    concat!(include_str!("../index.html"), "\0").as_ptr().cast()
}

/// Runs `call` on the instance behind `c`; an `Err` is logged and puts the
/// instance in the error state.
pub(crate) unsafe fn with(
    c: fmi2Component,
    call: impl FnOnce(&mut Slave) -> Outcome,
) -> fmi2Status {
    let Some(slave) = (c as *mut Slave).as_mut() else {
        return fmi2Status::ERROR; // no instance, so no logger to tell
    };
    let outcome = catch_unwind(AssertUnwindSafe(|| call(&mut *slave)))
        .unwrap_or_else(|_| Err("internal error (a panic)".into()));
    outcome.unwrap_or_else(|reason| {
        slave.error(&reason);
        slave.state = State::Error;
        fmi2Status::ERROR
    })
}

/// The value references of a get or set call, refusing null arrays.
pub(crate) unsafe fn refs<'a, T>(
    function: &str,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const T,
) -> Result<&'a [fmi2ValueReference], String> {
    if nvr == 0 {
        return Ok(&[]);
    }
    if vr.is_null() || value.is_null() {
        return Err(format!("{function}: null vr or value array for {nvr} variables"));
    }
    Ok(std::slice::from_raw_parts(vr, nvr))
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetTypesPlatform() -> fmi2String {
    TYPES_PLATFORM.as_ptr()
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetVersion() -> fmi2String {
    VERSION.as_ptr()
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
    name: fmi2String,
    fmu_type: fmi2Type,
    guid: fmi2String,
    _resources: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    _logging_on: fmi2Boolean,
) -> fmi2Component {
    catch_unwind(|| {
        let Some(f) = functions.as_ref() else { return null_mut() };
        let log =
            Logger { callback: f.logger, environment: f.componentEnvironment, enabled: [true; 3] };
        let instance_name = if name.is_null() { c"(null)" } else { CStr::from_ptr(name) };
        let slave = Slave::new(instance_name.into(), log);
        let guid = (!guid.is_null()).then(|| CStr::from_ptr(guid).to_string_lossy());
        let refusal = if name.is_null() {
            Some("fmi2Instantiate: instanceName is null".to_owned())
        } else if fmu_type != fmi2CoSimulation {
            Some(format!("fmi2Instantiate: fmuType {fmu_type} is not fmi2CoSimulation (1)"))
        } else if guid.as_deref() != Some(GUID) {
            Some(format!("fmi2Instantiate: fmuGUID {guid:?} is not this FMU's {GUID}"))
        } else {
            None
        };
        match refusal {
            Some(reason) => {
                slave.error(&reason);
                null_mut()
            }
            None => Box::into_raw(Box::new(slave)).cast(),
        }
    })
    .unwrap_or(null_mut())
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    if !c.is_null() {
        drop(Box::from_raw(c as *mut Slave));
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    on: fmi2Boolean,
    n: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    with(c, |s| {
        let on = on != fmi2False;
        if n == 0 {
            s.log.enabled = [on; CATEGORIES.len()];
            return Ok(fmi2Status::OK);
        }
        if categories.is_null() {
            return Err(format!("fmi2SetDebugLogging: null categories array for {n}"));
        }
        for &name in std::slice::from_raw_parts(categories, n) {
            if name.is_null() {
                return Err("fmi2SetDebugLogging: a null category".into());
            }
            let name = CStr::from_ptr(name);
            let i = CATEGORIES.iter().position(|&c| c == name).ok_or_else(|| {
                format!("fmi2SetDebugLogging: no log category {}", name.to_string_lossy())
            })?;
            s.log.enabled[i] = on;
        }
        Ok(fmi2Status::OK)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    _tolerance_defined: fmi2Boolean,
    _tolerance: fmi2Real,
    start: fmi2Real,
    _stop_defined: fmi2Boolean,
    _stop: fmi2Real,
) -> fmi2Status {
    with(c, |s| s.setup_experiment(start))
}

#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    with(c, |s| {
        s.expect("fmi2EnterInitializationMode", &[State::Instantiated])?;
        s.state = State::Initialization;
        Ok(fmi2Status::OK)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    with(c, Slave::exit_initialization_mode)
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    with(c, Slave::terminate)
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    with(c, |s| {
        s.reset();
        Ok(fmi2Status::OK)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    t: fmi2Real,
    h: fmi2Real,
    _no_set_prior: fmi2Boolean,
) -> fmi2Status {
    with(c, |s| s.do_step(t, h))
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    with(c, |s| status_into(value, s.real_status(kind)?))
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    with(c, |s| status_into(value, s.boolean_status(kind)?))
}

unsafe fn status_into<T>(slot: *mut T, value: T) -> Outcome {
    if slot.is_null() {
        return Err("a status query with a null value pointer".into());
    }
    slot.write(value);
    Ok(fmi2Status::OK)
}

// Every entry point has exactly the standard's signature.
const _: fmi2InstantiateTYPE = fmi2Instantiate;
const _: fmi2FreeInstanceTYPE = fmi2FreeInstance;
const _: fmi2SetDebugLoggingTYPE = fmi2SetDebugLogging;
const _: fmi2SetupExperimentTYPE = fmi2SetupExperiment;
const _: fmi2DoStepTYPE = fmi2DoStep;
const _: fmi2GetRealStatusTYPE = fmi2GetRealStatus;
const _: fmi2GetBooleanStatusTYPE = fmi2GetBooleanStatus;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_description_carries_the_guid_instantiate_checks() {
        let md = fmi2::schema::ModelDescription::from_xml(MODEL_DESCRIPTION).unwrap();
        assert_eq!(md.guid, GUID);
        assert_eq!(md.co_simulation.unwrap().model_identifier, "Foreign");
    }
}
