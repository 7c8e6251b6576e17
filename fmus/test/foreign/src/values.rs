//! `fmi2Get*` and `fmi2Set*`: each value reference answered by
//! [`Slave`], the first refusal ending the call.
use crate::slave::Slave;
use crate::{refs, with};
use fmi2::abi::*;
use std::ffi::{CStr, CString};

unsafe fn get<T>(
    c: fmi2Component,
    function: &str,
    (vr, nvr, value): (*const fmi2ValueReference, usize, *mut T),
    read: impl Fn(&Slave, u32) -> Result<T, String>,
) -> fmi2Status {
    with(c, |s| {
        for (i, &r) in refs(function, vr, nvr, value)?.iter().enumerate() {
            value.add(i).write(read(s, r).map_err(|e| format!("{function}: {e}"))?);
        }
        Ok(fmi2Status::OK)
    })
}

unsafe fn set<T: Copy>(
    c: fmi2Component,
    function: &str,
    (vr, nvr, value): (*const fmi2ValueReference, usize, *const T),
    write: impl Fn(&mut Slave, u32, T) -> Result<(), String>,
) -> fmi2Status {
    with(c, |s| {
        for (i, &r) in refs(function, vr, nvr, value)?.iter().enumerate() {
            write(s, r, *value.add(i)).map_err(|e| format!("{function}: {e}"))?;
        }
        Ok(fmi2Status::OK)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    get(c, "fmi2GetReal", (vr, nvr, value), Slave::get_real)
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    get(c, "fmi2GetInteger", (vr, nvr, value), Slave::get_integer)
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    get(c, "fmi2GetBoolean", (vr, nvr, value), |_, r| Err(no_boolean(r)))
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    get(c, "fmi2GetString", (vr, nvr, value), |s, r| s.get_string(r).map(CStr::as_ptr))
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    set(c, "fmi2SetReal", (vr, nvr, value), Slave::set_real)
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    set(c, "fmi2SetInteger", (vr, nvr, value), Slave::set_integer)
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    set(c, "fmi2SetBoolean", (vr, nvr, value), |_, r, _| Err(no_boolean(r)))
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    set(c, "fmi2SetString", (vr, nvr, value), |s, r, v: fmi2String| {
        if v.is_null() {
            return Err(format!("a null string for value reference {r}"));
        }
        s.set_string(r, &CString::from(CStr::from_ptr(v)))
    })
}

fn no_boolean(vr: u32) -> String {
    format!("no Boolean variable has value reference {vr} (the unit has none)")
}

// Every entry point has exactly the standard's signature.
const _: fmi2GetRealTYPE = fmi2GetReal;
const _: fmi2GetIntegerTYPE = fmi2GetInteger;
const _: fmi2GetBooleanTYPE = fmi2GetBoolean;
const _: fmi2GetStringTYPE = fmi2GetString;
const _: fmi2SetRealTYPE = fmi2SetReal;
const _: fmi2SetIntegerTYPE = fmi2SetInteger;
const _: fmi2SetBooleanTYPE = fmi2SetBoolean;
const _: fmi2SetStringTYPE = fmi2SetString;
