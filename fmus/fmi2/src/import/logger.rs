//! The host's callbacks: the logger an instance's messages arrive through,
//! and the memory functions.
use crate::abi::*;
use std::ffi::{c_void, CStr};
use std::sync::Mutex;

/// One message an instance logged.
#[derive(Debug, Clone, PartialEq)]
pub struct LogRecord {
    pub status: fmi2Status,
    pub category: String,
    pub message: String,
}

/// Where an instance's messages go; its address is the instance's
/// `componentEnvironment`.
pub(super) struct LogSink {
    pub(super) name: String,
    pub(super) echo: bool,
    pub(super) records: Mutex<Vec<LogRecord>>,
}

impl LogSink {
    pub(super) fn take(&self) -> Vec<LogRecord> {
        std::mem::take(&mut self.records.lock().unwrap_or_else(|p| p.into_inner()))
    }
}

/// A logger with the five fixed arguments of `fmi2CallbackLogger`.
pub type FixedArgumentLogger =
    unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String);

/// `f` as the standard's variadic logger type, for a host written in Rust
/// (see the module doc: stable Rust cannot define a variadic function; on
/// x86-64 System V a callee that ignores the variadic part is called
/// correctly through the variadic type, as ctypes hosts rely on too).
pub fn logger(f: FixedArgumentLogger) -> fmi2CallbackLogger {
    // SAFETY: the two types differ only in the trailing `...`, which the
    // callee never reads; the calling convention is the same.
    Some(unsafe {
        std::mem::transmute::<
            FixedArgumentLogger,
            unsafe extern "C" fn(
                fmi2ComponentEnvironment,
                fmi2String,
                fmi2Status,
                fmi2String,
                fmi2String,
                ...
            ),
        >(f)
    })
}

pub(super) unsafe extern "C" fn host_logger(
    environment: fmi2ComponentEnvironment,
    _instance_name: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    message: fmi2String,
) {
    let text = |s: fmi2String| {
        if s.is_null() {
            String::new()
        } else {
            CStr::from_ptr(s).to_string_lossy().into_owned()
        }
    };
    let Some(sink) = (environment as *const LogSink).as_ref() else {
        return;
    };
    let record =
        LogRecord { status, category: text(category), message: text(message).replace("%%", "%") };
    if sink.echo {
        eprintln!("[{}] {:?} {}: {}", sink.name, record.status, record.category, record.message);
    }
    sink.records.lock().unwrap_or_else(|p| p.into_inner()).push(record);
}

extern "C" {
    fn calloc(nobj: usize, size: usize) -> *mut c_void;
    #[link_name = "free"]
    fn c_free(obj: *mut c_void);
}

pub(super) unsafe extern "C" fn allocate(nobj: usize, size: usize) -> *mut c_void {
    calloc(nobj, size)
}

pub(super) unsafe extern "C" fn free(obj: *mut c_void) {
    c_free(obj)
}
