//! The C entry points, generic over the model: [`export_fmu!`] emits one
//! `#[no_mangle] extern "C"` shim per `fmi2*` function that calls these.
//!
//! Each function checks its pointers, runs the call inside `catch_unwind`
//! (a panic must never cross into the host), and turns an `Err(reason)`
//! into `fmi2Error`, the reason logged under `logStatusError` and the
//! instance put in the error state. A null `fmi2Component` cannot be
//! logged (there is no logger without an instance) and is answered with
//! `fmi2Error` alone.
//!
//! Logging: errors (`logStatusError`) and warnings (`logStatusWarning`) are
//! status reports, on unless switched off by name with
//! `fmi2SetDebugLogging`; `logCalls` is debug logging, on with `loggingOn`
//! at instantiation or `fmi2SetDebugLogging(c, fmi2True, 0, NULL)`.
//!
//! [`export_fmu!`]: crate::export_fmu
use crate::abi::*;
use crate::instance::{allowed, Instance, Log, Outcome};
use crate::model::{guid, CoSimModel};
use std::ffi::{c_char, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::OnceLock;

/// Runs `call` on the instance behind `c`.
///
/// # Safety
/// `c` is null or a pointer returned by [`instantiate`] for the same `M`
/// and not yet freed.
#[inline]
unsafe fn with<M: CoSimModel>(
    c: fmi2Component,
    function: &str,
    call: impl FnOnce(&mut Instance<M>) -> Outcome,
) -> fmi2Status {
    let Some(instance) = (c as *mut Instance<M>).as_mut() else {
        return fmi2Status::ERROR;
    };
    if instance.log.calls {
        instance.log.emit(fmi2Status::OK, "logCalls", function);
    }
    let outcome = catch_unwind(AssertUnwindSafe(|| call(&mut *instance))).unwrap_or_else(|panic| {
        Err(format!("{function}: internal error: {}", panic_message(&panic)))
    });
    match outcome {
        Ok(status) => status,
        Err(reason) => {
            instance.log.error(&reason);
            instance.state = crate::instance::State::Error;
            fmi2Status::ERROR
        }
    }
}

fn panic_message(panic: &Box<dyn std::any::Any + Send>) -> &str {
    panic
        .downcast_ref::<&str>()
        .copied()
        .or_else(|| panic.downcast_ref::<String>().map(String::as_str))
        .unwrap_or("panic")
}

/// A slice over `n` elements at `ptr`; `n == 0` allows a null pointer.
unsafe fn slice<'a, T>(
    ptr: *const T,
    n: usize,
    function: &str,
    name: &str,
) -> Result<&'a [T], String> {
    match (n, ptr.is_null()) {
        (0, _) => Ok(&[]),
        (_, true) => Err(format!("{function}: {name} is NULL but n = {n}")),
        _ => Ok(std::slice::from_raw_parts(ptr, n)),
    }
}

unsafe fn slice_mut<'a, T>(
    ptr: *mut T,
    n: usize,
    function: &str,
    name: &str,
) -> Result<&'a mut [T], String> {
    match (n, ptr.is_null()) {
        (0, _) => Ok(&mut []),
        (_, true) => Err(format!("{function}: {name} is NULL but n = {n}")),
        _ => Ok(std::slice::from_raw_parts_mut(ptr, n)),
    }
}

unsafe fn out<'a, T>(ptr: *mut T, function: &str) -> Result<&'a mut T, String> {
    ptr.as_mut().ok_or_else(|| format!("{function}: the output pointer is NULL"))
}

unsafe fn text(s: fmi2String) -> Option<String> {
    (!s.is_null()).then(|| CStr::from_ptr(s).to_string_lossy().into_owned())
}

pub fn get_types_platform() -> fmi2String {
    TYPES_PLATFORM.as_ptr()
}

pub fn get_version() -> fmi2String {
    VERSION.as_ptr()
}

/// `fmi2Instantiate`: null (after a logged reason) unless a Co-Simulation
/// instance of this very model is asked for. No unit reads resources, so
/// the resource location only goes to the debug log, as the folder it
/// names (or why it names none): what a user checks when a host passes a
/// location of its own.
///
/// # Safety
/// The pointers are null or valid as the standard requires.
pub unsafe fn instantiate<M: CoSimModel>(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    fmu_guid: fmi2String,
    resources: fmi2String,
    functions: *const fmi2CallbackFunctions,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    catch_unwind(|| {
        let name = text(instance_name).unwrap_or_default();
        let log = Log::new(functions, &name, logging_on != fmi2False);
        let ours = guid::<M>();
        let refusal = if name.is_empty() {
            Some("fmi2Instantiate: instanceName is NULL or empty".to_owned())
        } else if fmu_type != fmi2CoSimulation {
            Some(format!("fmi2Instantiate: fmuType = {fmu_type}; {} is Co-Simulation only", M::INFO.model_identifier))
        } else if text(fmu_guid).as_deref() != Some(ours.as_str()) {
            Some(format!(
                "fmi2Instantiate: GUID {:?} does not match this binary's {ours}: the modelDescription.xml belongs to another build",
                text(fmu_guid).unwrap_or_default()
            ))
        } else {
            None
        };
        match refusal {
            Some(reason) => {
                log.error(&reason);
                std::ptr::null_mut()
            }
            None => {
                let folder = match text(resources) {
                    None => "no resource location given".to_owned(),
                    Some(uri) => match crate::resource_uri::to_path(&uri) {
                        Ok(path) => format!("resources in {}", path.display()),
                        Err(why) => why,
                    },
                };
                log.emit(fmi2Status::OK, "logCalls", &format!("fmi2Instantiate: {folder}"));
                Box::into_raw(Box::new(Instance::<M>::new(log, ours))) as fmi2Component
            }
        }
    })
    .unwrap_or(std::ptr::null_mut())
}

/// # Safety
/// `c` is null or an instance [`instantiate`] made for this model and not yet freed.
pub unsafe fn free_instance<M: CoSimModel>(c: fmi2Component) {
    if !c.is_null() {
        // Dropping only frees memory; a panic here would be a bug in std.
        let _ = catch_unwind(|| drop(Box::from_raw(c as *mut Instance<M>)));
    }
}

/// # Safety
/// `c` is null or an instance [`instantiate`] made for this model and not yet freed; `categories` holds `n` C strings.
pub unsafe fn set_debug_logging<M: CoSimModel>(
    c: fmi2Component,
    on: fmi2Boolean,
    n: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    const F: &str = "fmi2SetDebugLogging";
    with::<M>(c, F, |inst| {
        inst.require(F, allowed::ANY)?;
        let on = on != fmi2False;
        let names = slice(categories, n, F, "categories")?;
        if names.is_empty() {
            inst.log.calls = on;
        }
        for &name in names {
            let name = text(name).ok_or_else(|| format!("{F}: a category name is NULL"))?;
            match name.as_str() {
                "logCalls" => inst.log.calls = on,
                "logStatusWarning" => inst.log.warnings = on,
                "logStatusError" => inst.log.errors = on,
                other => return Err(format!("{F}: unknown log category '{other}'")),
            }
        }
        Ok(fmi2Status::OK)
    })
}

/// # Safety
/// `c` is null or an instance [`instantiate`] made for this model and not yet freed.
pub unsafe fn setup_experiment<M: CoSimModel>(
    c: fmi2Component,
    stop_defined: fmi2Boolean,
    start: fmi2Real,
    stop: fmi2Real,
) -> fmi2Status {
    with::<M>(c, "fmi2SetupExperiment", |inst| {
        inst.setup_experiment(start, (stop_defined != fmi2False).then_some(stop))
    })
}

/// # Safety
/// `c` is null or an instance [`instantiate`] made for this model and not yet freed.
pub unsafe fn enter_initialization_mode<M: CoSimModel>(c: fmi2Component) -> fmi2Status {
    with::<M>(c, "fmi2EnterInitializationMode", Instance::enter_initialization_mode)
}

/// # Safety
/// `c` is null or an instance [`instantiate`] made for this model and not yet freed.
pub unsafe fn exit_initialization_mode<M: CoSimModel>(c: fmi2Component) -> fmi2Status {
    with::<M>(c, "fmi2ExitInitializationMode", Instance::exit_initialization_mode)
}

/// # Safety
/// `c` is null or an instance [`instantiate`] made for this model and not yet freed.
pub unsafe fn terminate<M: CoSimModel>(c: fmi2Component) -> fmi2Status {
    with::<M>(c, "fmi2Terminate", Instance::terminate)
}

/// # Safety
/// `c` is null or an instance [`instantiate`] made for this model and not yet freed.
pub unsafe fn reset<M: CoSimModel>(c: fmi2Component) -> fmi2Status {
    with::<M>(c, "fmi2Reset", Instance::reset)
}

/// # Safety
/// `c` is null or an instance [`instantiate`] made for this model and not yet freed; `vr` and `value` hold `nvr` elements.
pub unsafe fn get_real<M: CoSimModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2GetReal";
    with::<M>(c, F, |inst| {
        inst.get_real(slice(vr, nvr, F, "vr")?, slice_mut(value, nvr, F, "value")?)
    })
}

/// # Safety
/// As [`get_real`].
pub unsafe fn set_real<M: CoSimModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2SetReal";
    with::<M>(c, F, |inst| inst.set_real(slice(vr, nvr, F, "vr")?, slice(value, nvr, F, "value")?))
}

/// # Safety
/// As [`get_real`].
pub unsafe fn get_boolean<M: CoSimModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    const F: &str = "fmi2GetBoolean";
    with::<M>(c, F, |inst| {
        inst.get_boolean(slice(vr, nvr, F, "vr")?, slice_mut(value, nvr, F, "value")?)
    })
}

/// # Safety
/// As [`get_real`].
pub unsafe fn set_boolean<M: CoSimModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    const F: &str = "fmi2SetBoolean";
    with::<M>(c, F, |inst| {
        inst.set_boolean(slice(vr, nvr, F, "vr")?, slice(value, nvr, F, "value")?)
    })
}

/// # Safety
/// As [`get_real`].
pub unsafe fn get_integer<M: CoSimModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    const F: &str = "fmi2GetInteger";
    with::<M>(c, F, |inst| {
        inst.get_integer(slice(vr, nvr, F, "vr")?, slice_mut(value, nvr, F, "value")?)
    })
}

/// # Safety
/// As [`get_real`].
pub unsafe fn set_integer<M: CoSimModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    const F: &str = "fmi2SetInteger";
    with::<M>(c, F, |inst| {
        inst.set_integer(slice(vr, nvr, F, "vr")?, slice(value, nvr, F, "value")?)
    })
}

/// `fmi2Get/SetString`: our models have no String variables, so only the
/// arguments are checked.
///
/// # Safety
/// As [`get_real`]; `value` holds `nvr` elements.
pub unsafe fn no_variables_of_type<M: CoSimModel, T>(
    c: fmi2Component,
    function: &'static str,
    mask: u8,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const T,
) -> fmi2Status {
    with::<M>(c, function, |inst| {
        slice(value, nvr, function, "value")?;
        inst.no_variables_of_type(function, mask, slice(vr, nvr, function, "vr")?)
    })
}

/// # Safety
/// `c` is null or an instance [`instantiate`] made for this model and not yet freed.
pub unsafe fn do_step<M: CoSimModel>(c: fmi2Component, t: fmi2Real, h: fmi2Real) -> fmi2Status {
    with::<M>(c, "fmi2DoStep", |inst| inst.do_step(t, h))
}

/// A function whose capability flag says "not supported".
///
/// # Safety
/// `c` is null or an instance [`instantiate`] made for this model and not yet freed.
pub unsafe fn unsupported<M: CoSimModel>(
    c: fmi2Component,
    function: &'static str,
    why: &'static str,
) -> fmi2Status {
    with::<M>(c, function, |_| Err(format!("{function} is not supported: {why}")))
}

/// # Safety
/// `c` is null or an instance [`instantiate`] made for this model and not yet freed; `state` is a valid pointer to a slot.
pub unsafe fn get_fmu_state<M: CoSimModel>(
    c: fmi2Component,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    const F: &str = "fmi2GetFMUstate";
    with::<M>(c, F, |inst| inst.get_fmu_state(out(state, F)?))
}

/// # Safety
/// `c` is null or an instance [`instantiate`] made for this model and not yet freed.
pub unsafe fn set_fmu_state<M: CoSimModel>(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    with::<M>(c, "fmi2SetFMUstate", |inst| inst.set_fmu_state(state))
}

/// # Safety
/// As [`get_fmu_state`].
pub unsafe fn free_fmu_state<M: CoSimModel>(
    c: fmi2Component,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    const F: &str = "fmi2FreeFMUstate";
    with::<M>(c, F, |inst| inst.free_fmu_state(out(state, F)?))
}

/// # Safety
/// `c` is null or an instance [`instantiate`] made for this model and not yet freed; `size` is a valid pointer.
pub unsafe fn serialized_fmu_state_size<M: CoSimModel>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    const F: &str = "fmi2SerializedFMUstateSize";
    with::<M>(c, F, |inst| {
        *out(size, F)? = inst.serialize_fmu_state(F, state)?.len();
        Ok(fmi2Status::OK)
    })
}

/// # Safety
/// `c` is null or an instance [`instantiate`] made for this model and not yet freed; `bytes` holds `size` bytes.
pub unsafe fn serialize_fmu_state<M: CoSimModel>(
    c: fmi2Component,
    state: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    const F: &str = "fmi2SerializeFMUstate";
    with::<M>(c, F, |inst| {
        let data = inst.serialize_fmu_state(F, state)?;
        let buffer = slice_mut(bytes as *mut u8, size, F, "serializedState")?;
        let target = buffer.get_mut(..data.len()).ok_or_else(|| {
            format!(
                "{F}: size = {size} is less than the {} bytes of fmi2SerializedFMUstateSize",
                data.len()
            )
        })?;
        target.copy_from_slice(&data);
        Ok(fmi2Status::OK)
    })
}

/// # Safety
/// As [`serialize_fmu_state`]; `state` is a valid pointer to a slot.
pub unsafe fn deserialize_fmu_state<M: CoSimModel>(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    const F: &str = "fmi2DeSerializeFMUstate";
    with::<M>(c, F, |inst| {
        let data = slice(bytes as *const u8, size, F, "serializedState")?;
        inst.deserialize_fmu_state(data, out(state, F)?)
    })
}

/// The `fmi2Get*Status` family. `fmi2DoStep` never returns `fmi2Pending`,
/// so only `fmi2LastSuccessfulTime` and `fmi2Terminated` have an answer;
/// every other kind is `fmi2Discard` ("not available"), as the standard
/// says.
///
/// # Safety
/// `c` is null or an instance [`instantiate`] made for this model and not yet freed; `value` is a valid pointer.
pub unsafe fn get_status<M: CoSimModel, T>(
    c: fmi2Component,
    function: &'static str,
    kind: fmi2StatusKind,
    value: *mut T,
    answer: impl FnOnce(&Instance<M>, fmi2StatusKind) -> Option<Result<T, String>>,
) -> fmi2Status {
    with::<M>(c, function, |inst| {
        inst.require(function, allowed::STATUS)?;
        let slot = out(value, function)?;
        match answer(inst, kind) {
            Some(v) => {
                *slot = v?;
                Ok(fmi2Status::OK)
            }
            None => Ok(fmi2Status::DISCARD),
        }
    })
}

/// The `modelDescription.xml` of `M`, or `"error: ..."`: what the packager
/// asks the built library for, so the description ships with its binary.
pub fn describe<M: CoSimModel>() -> String {
    match crate::model::model_description::<M>() {
        Ok(md) => md.to_xml(),
        Err(e) => format!("error: {e}"),
    }
}

/// The text `make` gives, as a C string that lives as long as the library:
/// the describing exports of [`crate::export_fmu!`] return it.
pub fn static_text(
    cell: &'static OnceLock<CString>,
    make: impl FnOnce() -> String,
) -> *const c_char {
    cell.get_or_init(|| CString::new(make().replace('\0', "")).unwrap_or_default()).as_ptr()
}
