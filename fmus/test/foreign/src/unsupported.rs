//! The entry points of capabilities the modelDescription denies: each is
//! `fmi2Error` with the flag that says so.
use crate::with;
use fmi2::abi::*;

unsafe fn unsupported(c: fmi2Component, function: &str, why: &str) -> fmi2Status {
    with(c, |_| Err(format!("{function} is not supported ({why})")))
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(
    c: fmi2Component,
    _kind: fmi2StatusKind,
    _value: *mut fmi2Status,
) -> fmi2Status {
    unsupported(c, "fmi2GetStatus", "fmi2DoStep never returns fmi2Pending")
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    _kind: fmi2StatusKind,
    _value: *mut fmi2Integer,
) -> fmi2Status {
    unsupported(c, "fmi2GetIntegerStatus", "FMI 2.0 defines no integer status")
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    _kind: fmi2StatusKind,
    _value: *mut fmi2String,
) -> fmi2Status {
    unsupported(c, "fmi2GetStringStatus", "fmi2DoStep never returns fmi2Pending")
}

#[no_mangle]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    unsupported(c, "fmi2CancelStep", "fmi2DoStep is synchronous")
}

const NO_STATE: &str = "canGetAndSetFMUstate = false";

#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, _s: *mut fmi2FMUstate) -> fmi2Status {
    unsupported(c, "fmi2GetFMUstate", NO_STATE)
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, _s: fmi2FMUstate) -> fmi2Status {
    unsupported(c, "fmi2SetFMUstate", NO_STATE)
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(c: fmi2Component, _s: *mut fmi2FMUstate) -> fmi2Status {
    unsupported(c, "fmi2FreeFMUstate", NO_STATE)
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    _s: fmi2FMUstate,
    _size: *mut usize,
) -> fmi2Status {
    unsupported(c, "fmi2SerializedFMUstateSize", NO_STATE)
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    _s: fmi2FMUstate,
    _bytes: *mut fmi2Byte,
    _size: usize,
) -> fmi2Status {
    unsupported(c, "fmi2SerializeFMUstate", NO_STATE)
}

#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    _bytes: *const fmi2Byte,
    _size: usize,
    _s: *mut fmi2FMUstate,
) -> fmi2Status {
    unsupported(c, "fmi2DeSerializeFMUstate", NO_STATE)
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
    unsupported(c, "fmi2GetDirectionalDerivative", "providesDirectionalDerivative = false")
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> fmi2Status {
    unsupported(c, "fmi2SetRealInputDerivatives", "canInterpolateInputs = false")
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    unsupported(c, "fmi2GetRealOutputDerivatives", "maxOutputDerivativeOrder = 0")
}

// Every entry point has exactly the standard's signature.
const _: fmi2GetStatusTYPE = fmi2GetStatus;
const _: fmi2GetIntegerStatusTYPE = fmi2GetIntegerStatus;
const _: fmi2GetStringStatusTYPE = fmi2GetStringStatus;
const _: fmi2GetFMUstateTYPE = fmi2GetFMUstate;
const _: fmi2SetFMUstateTYPE = fmi2SetFMUstate;
const _: fmi2FreeFMUstateTYPE = fmi2FreeFMUstate;
const _: fmi2SerializedFMUstateSizeTYPE = fmi2SerializedFMUstateSize;
const _: fmi2SerializeFMUstateTYPE = fmi2SerializeFMUstate;
const _: fmi2DeSerializeFMUstateTYPE = fmi2DeSerializeFMUstate;
const _: fmi2GetDirectionalDerivativeTYPE = fmi2GetDirectionalDerivative;
const _: fmi2SetRealInputDerivativesTYPE = fmi2SetRealInputDerivatives;
const _: fmi2GetRealOutputDerivativesTYPE = fmi2GetRealOutputDerivatives;
const _: fmi2CancelStepTYPE = fmi2CancelStep;
