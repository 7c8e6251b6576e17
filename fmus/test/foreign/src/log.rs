//! Logging through the host's variadic `fmi2CallbackLogger`, the way C FMUs
//! do it: a printf format and its arguments, never a finished string.
use fmi2::abi::*;
use std::ffi::CStr;

/// The categories of the modelDescription, each on until switched off by
/// name with `fmi2SetDebugLogging`.
pub const CATEGORIES: [&CStr; 3] = [c"logStatusOK", c"logStatusDiscard", c"logStatusError"];

/// The host's logger for one instance.
#[derive(Clone, Copy)]
pub struct Logger {
    pub callback: fmi2CallbackLogger,
    pub environment: fmi2ComponentEnvironment,
    pub enabled: [bool; CATEGORIES.len()],
}

/// One argument of a printf format, as C's default argument promotions pass
/// it.
#[derive(Clone, Copy)]
pub enum Arg<'a> {
    Str(&'a CStr),
    Int(i32),
    Real(f64),
}

impl Logger {
    /// Calls the logger with `format` and up to three arguments (what the
    /// unit's messages need), matching the C call `logger(env, name,
    /// status, category, format, a, b, c)`.
    pub fn log(
        &self,
        instance_name: &CStr,
        status: fmi2Status,
        category: usize,
        format: &CStr,
        args: &[Arg],
    ) {
        let Some(callback) = self.callback else { return };
        if !self.enabled[category] {
            return;
        }
        let (env, name, cat, fmt) = (
            self.environment,
            instance_name.as_ptr(),
            CATEGORIES[category].as_ptr(),
            format.as_ptr(),
        );
        // SAFETY: the host gave us this logger; every string is
        // NUL-terminated and lives across the call, and each variadic
        // argument has the C type its conversion in `format` reads.
        unsafe {
            match *args {
                [] => callback(env, name, status, cat, fmt),
                [a] => call1(callback, (env, name, status, cat, fmt), a),
                [a, b] => call2(callback, (env, name, status, cat, fmt), a, b),
                [a, b, c] => call3(callback, (env, name, status, cat, fmt), a, b, c),
                _ => callback(
                    env,
                    name,
                    status,
                    cat,
                    c"(a message with too many arguments)".as_ptr(),
                ),
            }
        }
    }
}

type Logf = unsafe extern "C" fn(
    fmi2ComponentEnvironment,
    fmi2String,
    fmi2Status,
    fmi2String,
    fmi2String,
    ...
);
type Fixed = (fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String);

// A variadic call needs its argument types at compile time, so each arity
// expands the argument kinds by hand.
macro_rules! expand {
    ($f:ident, $p:ident, [$($done:expr),*]) => {
        $f($p.0, $p.1, $p.2, $p.3, $p.4 $(, $done)*)
    };
    ($f:ident, $p:ident, [$($done:expr),*] $a:ident $($rest:ident)*) => {
        match $a {
            Arg::Str(s) => expand!($f, $p, [$($done,)* s.as_ptr()] $($rest)*),
            Arg::Int(i) => expand!($f, $p, [$($done,)* i as std::ffi::c_int] $($rest)*),
            Arg::Real(r) => expand!($f, $p, [$($done,)* r] $($rest)*),
        }
    };
}

unsafe fn call1(f: Logf, p: Fixed, a: Arg) {
    expand!(f, p, [] a)
}

unsafe fn call2(f: Logf, p: Fixed, a: Arg, b: Arg) {
    expand!(f, p, [] a b)
}

unsafe fn call3(f: Logf, p: Fixed, a: Arg, b: Arg, c: Arg) {
    expand!(f, p, [] a b c)
}
