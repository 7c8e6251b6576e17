//! FMI 2.0 Co-Simulation for agvsim: the C interface ([`abi`]), the
//! `modelDescription.xml` schema ([`schema`]), the trait a unit implements
//! ([`model`]) and the glue that turns it into an FMU ([`instance`],
//! [`export`], [`export_fmu!`]), the packager that writes the `.fmu`
//! ([`package`]), and the importer that loads any FMI 2.0 Co-Simulation FMU
//! ([`import`]) for the orchestrator and every test host.
//!
//! A unit crate is a `cdylib` that declares its model and calls the macro:
//!
//! ```text
//! fmi2::export_fmu!(BldcMotorFmu);
//! ```
pub mod abi;
pub mod export;
pub mod import;
pub mod instance;
pub mod model;
pub mod package;
pub mod platform;
pub mod resource_uri;
pub mod schema;
pub mod units;

pub use model::{Access, CoSimModel, Enumeration, ModelInfo, Variable};

/// The relative tolerance to which an instance takes the master's time:
/// `fmi2DoStep` accepts a current communication point within `TIME_TOLERANCE
/// max(|t|, h)` of its own time (masters that add `h` repeatedly drift by a
/// few ULPs) and a step that ends that close past the stop time. Masters and
/// units that need the same notion of "the same instant" use this one.
pub const TIME_TOLERANCE: f64 = 1e-9;

/// Emits every FMI 2.0 Co-Simulation entry point for the model type `$m`
/// (plus the two describing functions the packager reads the
/// `modelDescription.xml` and documentation from). Each shim only forwards
/// to [`export`]; the `const` checks pin every signature to [`abi`].
#[macro_export]
macro_rules! export_fmu {
    ($m:ty) => {
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        mod fmi2_entry_points {
            use super::*;
            use std::ffi::c_char;
            use $crate::abi::*;
            use $crate::export as x;

            #[no_mangle]
            pub extern "C" fn agvsim_fmi2_model_description() -> *const c_char {
                static TEXT: std::sync::OnceLock<std::ffi::CString> = std::sync::OnceLock::new();
                x::static_text(&TEXT, x::describe::<$m>)
            }
            #[no_mangle]
            pub extern "C" fn agvsim_fmi2_documentation() -> *const c_char {
                static TEXT: std::sync::OnceLock<std::ffi::CString> = std::sync::OnceLock::new();
                x::static_text(&TEXT, $crate::package::documentation_html::<$m>)
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetTypesPlatform() -> fmi2String {
                x::get_types_platform()
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetVersion() -> fmi2String {
                x::get_version()
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetDebugLogging(
                c: fmi2Component,
                on: fmi2Boolean,
                n: usize,
                categories: *const fmi2String,
            ) -> fmi2Status {
                x::set_debug_logging::<$m>(c, on, n, categories)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Instantiate(
                name: fmi2String,
                fmu_type: fmi2Type,
                guid: fmi2String,
                resources: fmi2String,
                functions: *const fmi2CallbackFunctions,
                _visible: fmi2Boolean,
                logging_on: fmi2Boolean,
            ) -> fmi2Component {
                x::instantiate::<$m>(name, fmu_type, guid, resources, functions, logging_on)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
                x::free_instance::<$m>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetupExperiment(
                c: fmi2Component,
                _tolerance_defined: fmi2Boolean,
                _tolerance: fmi2Real,
                start: fmi2Real,
                stop_defined: fmi2Boolean,
                stop: fmi2Real,
            ) -> fmi2Status {
                x::setup_experiment::<$m>(c, stop_defined, start, stop)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
                x::enter_initialization_mode::<$m>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
                x::exit_initialization_mode::<$m>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
                x::terminate::<$m>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
                x::reset::<$m>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *mut fmi2Real,
            ) -> fmi2Status {
                x::get_real::<$m>(c, vr, nvr, value)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *mut fmi2Integer,
            ) -> fmi2Status {
                x::get_integer::<$m>(c, vr, nvr, value)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *mut fmi2Boolean,
            ) -> fmi2Status {
                x::get_boolean::<$m>(c, vr, nvr, value)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *mut fmi2String,
            ) -> fmi2Status {
                x::no_variables_of_type::<$m, _>(
                    c,
                    "fmi2GetString",
                    $crate::instance::allowed::GET,
                    vr,
                    nvr,
                    value,
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *const fmi2Real,
            ) -> fmi2Status {
                x::set_real::<$m>(c, vr, nvr, value)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *const fmi2Integer,
            ) -> fmi2Status {
                x::set_integer::<$m>(c, vr, nvr, value)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *const fmi2Boolean,
            ) -> fmi2Status {
                x::set_boolean::<$m>(c, vr, nvr, value)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *const fmi2String,
            ) -> fmi2Status {
                x::no_variables_of_type::<$m, _>(
                    c,
                    "fmi2SetString",
                    $crate::instance::allowed::SET,
                    vr,
                    nvr,
                    value,
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetFMUstate(
                c: fmi2Component,
                state: *mut fmi2FMUstate,
            ) -> fmi2Status {
                x::get_fmu_state::<$m>(c, state)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetFMUstate(
                c: fmi2Component,
                state: fmi2FMUstate,
            ) -> fmi2Status {
                x::set_fmu_state::<$m>(c, state)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeFMUstate(
                c: fmi2Component,
                state: *mut fmi2FMUstate,
            ) -> fmi2Status {
                x::free_fmu_state::<$m>(c, state)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
                c: fmi2Component,
                state: fmi2FMUstate,
                size: *mut usize,
            ) -> fmi2Status {
                x::serialized_fmu_state_size::<$m>(c, state, size)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: fmi2Component,
                state: fmi2FMUstate,
                bytes: *mut fmi2Byte,
                size: usize,
            ) -> fmi2Status {
                x::serialize_fmu_state::<$m>(c, state, bytes, size)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: fmi2Component,
                bytes: *const fmi2Byte,
                size: usize,
                state: *mut fmi2FMUstate,
            ) -> fmi2Status {
                x::deserialize_fmu_state::<$m>(c, bytes, size, state)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
                c: fmi2Component,
                _unknown: *const fmi2ValueReference,
                _n_unknown: usize,
                _known: *const fmi2ValueReference,
                _n_known: usize,
                _dv_known: *const fmi2Real,
                _dv_unknown: *mut fmi2Real,
            ) -> fmi2Status {
                x::unsupported::<$m>(
                    c,
                    "fmi2GetDirectionalDerivative",
                    "providesDirectionalDerivative = false",
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: fmi2Component,
                _vr: *const fmi2ValueReference,
                _nvr: usize,
                _order: *const fmi2Integer,
                _value: *const fmi2Real,
            ) -> fmi2Status {
                x::unsupported::<$m>(
                    c,
                    "fmi2SetRealInputDerivatives",
                    "canInterpolateInputs = false",
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: fmi2Component,
                _vr: *const fmi2ValueReference,
                _nvr: usize,
                _order: *const fmi2Integer,
                _value: *mut fmi2Real,
            ) -> fmi2Status {
                x::unsupported::<$m>(
                    c,
                    "fmi2GetRealOutputDerivatives",
                    "maxOutputDerivativeOrder = 0",
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DoStep(
                c: fmi2Component,
                t: fmi2Real,
                h: fmi2Real,
                _no_set_prior: fmi2Boolean,
            ) -> fmi2Status {
                x::do_step::<$m>(c, t, h)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
                x::unsupported::<$m>(
                    c,
                    "fmi2CancelStep",
                    "fmi2DoStep is synchronous, so no step is ever in progress",
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStatus(
                c: fmi2Component,
                kind: fmi2StatusKind,
                value: *mut fmi2Status,
            ) -> fmi2Status {
                x::get_status::<$m, fmi2Status>(c, "fmi2GetStatus", kind, value, |_, _| None)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealStatus(
                c: fmi2Component,
                kind: fmi2StatusKind,
                value: *mut fmi2Real,
            ) -> fmi2Status {
                x::get_status::<$m, fmi2Real>(c, "fmi2GetRealStatus", kind, value, |inst, kind| {
                    (kind == fmi2LastSuccessfulTime).then(|| inst.last_successful_time())
                })
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(
                c: fmi2Component,
                kind: fmi2StatusKind,
                value: *mut fmi2Integer,
            ) -> fmi2Status {
                x::get_status::<$m, fmi2Integer>(c, "fmi2GetIntegerStatus", kind, value, |_, _| {
                    None
                })
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(
                c: fmi2Component,
                kind: fmi2StatusKind,
                value: *mut fmi2Boolean,
            ) -> fmi2Status {
                // Our units never ask the master to stop early.
                x::get_status::<$m, fmi2Boolean>(
                    c,
                    "fmi2GetBooleanStatus",
                    kind,
                    value,
                    |_, kind| (kind == fmi2Terminated).then_some(Ok(fmi2False)),
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStringStatus(
                c: fmi2Component,
                kind: fmi2StatusKind,
                value: *mut fmi2String,
            ) -> fmi2Status {
                x::get_status::<$m, fmi2String>(c, "fmi2GetStringStatus", kind, value, |_, _| None)
            }

            // Every shim has exactly the standard's signature.
            const _: fmi2GetTypesPlatformTYPE = fmi2GetTypesPlatform;
            const _: fmi2GetVersionTYPE = fmi2GetVersion;
            const _: fmi2SetDebugLoggingTYPE = fmi2SetDebugLogging;
            const _: fmi2InstantiateTYPE = fmi2Instantiate;
            const _: fmi2FreeInstanceTYPE = fmi2FreeInstance;
            const _: fmi2SetupExperimentTYPE = fmi2SetupExperiment;
            const _: fmi2EnterInitializationModeTYPE = fmi2EnterInitializationMode;
            const _: fmi2ExitInitializationModeTYPE = fmi2ExitInitializationMode;
            const _: fmi2TerminateTYPE = fmi2Terminate;
            const _: fmi2ResetTYPE = fmi2Reset;
            const _: fmi2GetRealTYPE = fmi2GetReal;
            const _: fmi2GetIntegerTYPE = fmi2GetInteger;
            const _: fmi2GetBooleanTYPE = fmi2GetBoolean;
            const _: fmi2GetStringTYPE = fmi2GetString;
            const _: fmi2SetRealTYPE = fmi2SetReal;
            const _: fmi2SetIntegerTYPE = fmi2SetInteger;
            const _: fmi2SetBooleanTYPE = fmi2SetBoolean;
            const _: fmi2SetStringTYPE = fmi2SetString;
            const _: fmi2GetFMUstateTYPE = fmi2GetFMUstate;
            const _: fmi2SetFMUstateTYPE = fmi2SetFMUstate;
            const _: fmi2FreeFMUstateTYPE = fmi2FreeFMUstate;
            const _: fmi2SerializedFMUstateSizeTYPE = fmi2SerializedFMUstateSize;
            const _: fmi2SerializeFMUstateTYPE = fmi2SerializeFMUstate;
            const _: fmi2DeSerializeFMUstateTYPE = fmi2DeSerializeFMUstate;
            const _: fmi2GetDirectionalDerivativeTYPE = fmi2GetDirectionalDerivative;
            const _: fmi2SetRealInputDerivativesTYPE = fmi2SetRealInputDerivatives;
            const _: fmi2GetRealOutputDerivativesTYPE = fmi2GetRealOutputDerivatives;
            const _: fmi2DoStepTYPE = fmi2DoStep;
            const _: fmi2CancelStepTYPE = fmi2CancelStep;
            const _: fmi2GetStatusTYPE = fmi2GetStatus;
            const _: fmi2GetRealStatusTYPE = fmi2GetRealStatus;
            const _: fmi2GetIntegerStatusTYPE = fmi2GetIntegerStatus;
            const _: fmi2GetBooleanStatusTYPE = fmi2GetBooleanStatus;
            const _: fmi2GetStringStatusTYPE = fmi2GetStringStatus;
        }
    };
}
