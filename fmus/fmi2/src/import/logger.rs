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

/// A Rust function that receives each message already formatted, with the
/// other arguments of `fmi2CallbackLogger` as the FMU passed them.
pub type MessageSink =
    unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String);

/// What a host hands an FMU as `componentEnvironment` with
/// [`LogTarget::callbacks`]: the C logger reads it to find the sink, and
/// calls `sink(environment, instanceName, status, category, text)` with the
/// formatted text. It must outlive every instance that logs to it.
#[repr(C)]
pub struct LogTarget {
    sink: MessageSink,
    environment: *mut c_void,
}

extern "C" {
    /// The variadic logger of `format_logger.c`.
    fn agvsim_fmi2_format_logger(
        component_environment: fmi2ComponentEnvironment,
        instance_name: fmi2String,
        status: fmi2Status,
        category: fmi2String,
        message: fmi2String,
        ...
    );
}

impl LogTarget {
    pub fn new(sink: MessageSink, environment: *const c_void) -> Self {
        Self { sink, environment: environment.cast_mut() }
    }

    /// A target that appends each formatted message to `messages`, for
    /// hosts (tests) that call an FMU's C functions directly.
    pub fn collecting(messages: &Mutex<Vec<String>>) -> Self {
        unsafe extern "C" fn collect(
            environment: fmi2ComponentEnvironment,
            _: fmi2String,
            _: fmi2Status,
            _: fmi2String,
            message: fmi2String,
        ) {
            let messages = &*(environment as *const Mutex<Vec<String>>);
            let text = CStr::from_ptr(message).to_string_lossy().into_owned();
            messages.lock().unwrap_or_else(|p| p.into_inner()).push(text);
        }
        Self::new(collect, messages as *const Mutex<Vec<String>> as *const c_void)
    }

    /// Callbacks whose logger formats each message and passes it to this
    /// target; no memory functions and no `stepFinished`.
    pub fn callbacks(&self) -> fmi2CallbackFunctions {
        fmi2CallbackFunctions {
            logger: Some(agvsim_fmi2_format_logger),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: self as *const Self as *mut c_void,
        }
    }
}

/// The sink of [`crate::import::Instance`]s: the environment is their
/// [`LogSink`].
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
    let record = LogRecord { status, category: text(category), message: text(message) };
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
