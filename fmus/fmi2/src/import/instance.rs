//! An instance of a loaded FMU and its safe calls.
use super::logger::{LogRecord, LogSink, LogTarget};
use super::{Fmu, Functions};
use crate::abi::*;
use std::ffi::{CStr, CString};

/// A call that did not succeed: the function, its status and what the
/// instance logged during it.
#[derive(Debug, Clone)]
pub struct CallError {
    pub instance: String,
    pub function: &'static str,
    pub status: fmi2Status,
    pub messages: Vec<String>,
}

impl std::fmt::Display for CallError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}: {} returned {:?}", self.instance, self.function, self.status)?;
        if !self.messages.is_empty() {
            write!(f, ": {}", self.messages.join("; "))?;
        }
        Ok(())
    }
}

impl std::error::Error for CallError {}

/// A saved FMU state, owned by the instance that made it.
pub struct FmuState(fmi2FMUstate);

/// An instance of an FMU, freed on drop.
///
/// It may move between threads: FMI 2.0 (ch. 2.1.2) lets a host call an
/// instance from any thread as long as it never calls the same instance
/// from two threads at once, which `&mut self` on every call guarantees.
pub struct Instance {
    pub(super) fmu: Fmu,
    pub(super) component: fmi2Component,
    pub(super) fatal: bool,
    pub(super) _callbacks: Box<fmi2CallbackFunctions>,
    pub(super) _log_target: Box<LogTarget>,
    pub(super) log: Box<LogSink>,
}

// SAFETY: see the doc of `Instance`; the log sink is behind a Mutex.
unsafe impl Send for Instance {}

type CallResult<T> = std::result::Result<T, CallError>;

impl Instance {
    /// The loaded FMU's C functions and this instance's component pointer.
    pub fn raw(&self) -> (&Functions, fmi2Component) {
        (&self.fmu.0.functions, self.component)
    }

    pub fn name(&self) -> &str {
        &self.log.name
    }

    /// Messages logged since the last call of this function.
    pub fn take_log(&self) -> Vec<LogRecord> {
        self.log.take()
    }

    /// Turns a status into a result: `fmi2OK` and `fmi2Warning` succeed.
    fn check(&mut self, function: &'static str, status: fmi2Status) -> CallResult<fmi2Status> {
        if status <= fmi2Status::WARNING {
            return Ok(status);
        }
        self.fatal |= status == fmi2Status::FATAL;
        let records = self.log.records.lock().unwrap_or_else(|p| p.into_inner());
        Err(CallError {
            instance: self.log.name.clone(),
            function,
            status,
            messages: records.iter().rev().take(4).rev().map(|r| r.message.clone()).collect(),
        })
    }

    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> CallResult<fmi2Status> {
        let f = self.fmu.0.functions.setup_experiment;
        // SAFETY: a live component of this FMU.
        let s = unsafe {
            f(
                self.component,
                tolerance.is_some() as fmi2Boolean,
                tolerance.unwrap_or(0.0),
                start,
                stop.is_some() as fmi2Boolean,
                stop.unwrap_or(0.0),
            )
        };
        self.check("fmi2SetupExperiment", s)
    }

    /// Calls one of the functions that take only the component.
    fn call(&mut self, function: &'static str, f: fmi2TerminateTYPE) -> CallResult<fmi2Status> {
        // SAFETY: a live component of this FMU.
        let s = unsafe { f(self.component) };
        self.check(function, s)
    }

    pub fn enter_initialization_mode(&mut self) -> CallResult<fmi2Status> {
        self.call("fmi2EnterInitializationMode", self.fmu.0.functions.enter_initialization_mode)
    }

    pub fn exit_initialization_mode(&mut self) -> CallResult<fmi2Status> {
        self.call("fmi2ExitInitializationMode", self.fmu.0.functions.exit_initialization_mode)
    }

    pub fn terminate(&mut self) -> CallResult<fmi2Status> {
        self.call("fmi2Terminate", self.fmu.0.functions.terminate)
    }

    pub fn reset(&mut self) -> CallResult<fmi2Status> {
        self.call("fmi2Reset", self.fmu.0.functions.reset)
    }

    /// `fmi2DoStep(t, h)`.
    #[inline]
    pub fn do_step(&mut self, t: f64, h: f64) -> CallResult<fmi2Status> {
        // SAFETY: a live component of this FMU.
        let s = unsafe { (self.fmu.0.functions.do_step)(self.component, t, h, fmi2True) };
        self.check("fmi2DoStep", s)
    }

    /// Reads Real variables into `values` (one per value reference).
    pub fn get_real(
        &mut self,
        vrs: &[fmi2ValueReference],
        values: &mut [f64],
    ) -> CallResult<fmi2Status> {
        assert_eq!(vrs.len(), values.len(), "one value per value reference");
        // SAFETY: both slices hold vrs.len() elements.
        let s = unsafe {
            (self.fmu.0.functions.get_real)(
                self.component,
                vrs.as_ptr(),
                vrs.len(),
                values.as_mut_ptr(),
            )
        };
        self.check("fmi2GetReal", s)
    }

    pub fn set_real(
        &mut self,
        vrs: &[fmi2ValueReference],
        values: &[f64],
    ) -> CallResult<fmi2Status> {
        assert_eq!(vrs.len(), values.len(), "one value per value reference");
        // SAFETY: both slices hold vrs.len() elements.
        let s = unsafe {
            (self.fmu.0.functions.set_real)(
                self.component,
                vrs.as_ptr(),
                vrs.len(),
                values.as_ptr(),
            )
        };
        self.check("fmi2SetReal", s)
    }

    pub fn get_integer(
        &mut self,
        vrs: &[fmi2ValueReference],
        values: &mut [i32],
    ) -> CallResult<fmi2Status> {
        assert_eq!(vrs.len(), values.len(), "one value per value reference");
        // SAFETY: both slices hold vrs.len() elements.
        let s = unsafe {
            (self.fmu.0.functions.get_integer)(
                self.component,
                vrs.as_ptr(),
                vrs.len(),
                values.as_mut_ptr(),
            )
        };
        self.check("fmi2GetInteger", s)
    }

    pub fn set_integer(
        &mut self,
        vrs: &[fmi2ValueReference],
        values: &[i32],
    ) -> CallResult<fmi2Status> {
        assert_eq!(vrs.len(), values.len(), "one value per value reference");
        // SAFETY: both slices hold vrs.len() elements.
        let s = unsafe {
            (self.fmu.0.functions.set_integer)(
                self.component,
                vrs.as_ptr(),
                vrs.len(),
                values.as_ptr(),
            )
        };
        self.check("fmi2SetInteger", s)
    }

    pub fn get_boolean(
        &mut self,
        vrs: &[fmi2ValueReference],
        values: &mut [bool],
    ) -> CallResult<fmi2Status> {
        assert_eq!(vrs.len(), values.len(), "one value per value reference");
        let mut raw = vec![fmi2False; vrs.len()];
        // SAFETY: both buffers hold vrs.len() elements.
        let s = unsafe {
            (self.fmu.0.functions.get_boolean)(
                self.component,
                vrs.as_ptr(),
                vrs.len(),
                raw.as_mut_ptr(),
            )
        };
        for (v, r) in values.iter_mut().zip(raw) {
            *v = r != fmi2False;
        }
        self.check("fmi2GetBoolean", s)
    }

    pub fn set_boolean(
        &mut self,
        vrs: &[fmi2ValueReference],
        values: &[bool],
    ) -> CallResult<fmi2Status> {
        assert_eq!(vrs.len(), values.len(), "one value per value reference");
        let raw: Vec<fmi2Boolean> = values.iter().map(|&b| b as fmi2Boolean).collect();
        // SAFETY: both buffers hold vrs.len() elements.
        let s = unsafe {
            (self.fmu.0.functions.set_boolean)(
                self.component,
                vrs.as_ptr(),
                vrs.len(),
                raw.as_ptr(),
            )
        };
        self.check("fmi2SetBoolean", s)
    }

    pub fn set_string(
        &mut self,
        vrs: &[fmi2ValueReference],
        values: &[&str],
    ) -> CallResult<fmi2Status> {
        assert_eq!(vrs.len(), values.len(), "one value per value reference");
        let owned: Vec<CString> =
            values.iter().map(|v| CString::new(v.replace('\0', "")).unwrap_or_default()).collect();
        let ptrs: Vec<fmi2String> = owned.iter().map(|c| c.as_ptr()).collect();
        // SAFETY: both buffers hold vrs.len() elements; the strings outlive the call.
        let s = unsafe {
            (self.fmu.0.functions.set_string)(
                self.component,
                vrs.as_ptr(),
                vrs.len(),
                ptrs.as_ptr(),
            )
        };
        self.check("fmi2SetString", s)
    }

    /// Reads String variables, copied at once: the FMU's strings are valid
    /// only until its next call (FMI 2.0 ch. 2.1.7).
    pub fn get_string(&mut self, vrs: &[fmi2ValueReference]) -> CallResult<Vec<String>> {
        let mut raw: Vec<fmi2String> = vec![std::ptr::null(); vrs.len()];
        // SAFETY: both buffers hold vrs.len() elements.
        let s = unsafe {
            (self.fmu.0.functions.get_string)(
                self.component,
                vrs.as_ptr(),
                vrs.len(),
                raw.as_mut_ptr(),
            )
        };
        // SAFETY: on success each pointer is a NUL-terminated string of the
        // FMU, still valid (no call in between); a null one reads as "".
        let values = raw
            .iter()
            .map(|&p| {
                if p.is_null() {
                    String::new()
                } else {
                    unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
                }
            })
            .collect();
        self.check("fmi2GetString", s).map(|_| values)
    }

    /// `fmi2GetBooleanStatus(kind)`: `fmi2Terminated` asks whether the slave
    /// wants the simulation to end (after an `fmi2Discard` of `fmi2DoStep`).
    pub fn get_boolean_status(&mut self, kind: fmi2StatusKind) -> CallResult<bool> {
        let mut value = fmi2False;
        // SAFETY: `value` is a valid slot.
        let s =
            unsafe { (self.fmu.0.functions.get_boolean_status)(self.component, kind, &mut value) };
        self.check("fmi2GetBooleanStatus", s).map(|_| value != fmi2False)
    }

    /// `fmi2GetRealStatus(kind)`: `fmi2LastSuccessfulTime` is the end of the
    /// last step the slave completed.
    pub fn get_real_status(&mut self, kind: fmi2StatusKind) -> CallResult<f64> {
        let mut value = 0.0;
        // SAFETY: `value` is a valid slot.
        let s = unsafe { (self.fmu.0.functions.get_real_status)(self.component, kind, &mut value) };
        self.check("fmi2GetRealStatus", s).map(|_| value)
    }

    pub fn get_fmu_state(&mut self) -> CallResult<FmuState> {
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        // SAFETY: `state` is a valid slot.
        let s = unsafe { (self.fmu.0.functions.get_fmu_state)(self.component, &mut state) };
        self.check("fmi2GetFMUstate", s).map(|_| FmuState(state))
    }

    pub fn set_fmu_state(&mut self, state: &FmuState) -> CallResult<fmi2Status> {
        // SAFETY: a state this instance made.
        let s = unsafe { (self.fmu.0.functions.set_fmu_state)(self.component, state.0) };
        self.check("fmi2SetFMUstate", s)
    }

    pub fn free_fmu_state(&mut self, mut state: FmuState) -> CallResult<fmi2Status> {
        // SAFETY: a state this instance made, freed once (it is moved in).
        let s = unsafe { (self.fmu.0.functions.free_fmu_state)(self.component, &mut state.0) };
        self.check("fmi2FreeFMUstate", s)
    }

    pub fn serialize_fmu_state(&mut self, state: &FmuState) -> CallResult<Vec<u8>> {
        let mut size = 0usize;
        // SAFETY: `size` is a valid slot.
        let s = unsafe {
            (self.fmu.0.functions.serialized_fmu_state_size)(self.component, state.0, &mut size)
        };
        self.check("fmi2SerializedFMUstateSize", s)?;
        let mut bytes = vec![0u8; size];
        // SAFETY: the buffer holds `size` bytes.
        let s = unsafe {
            (self.fmu.0.functions.serialize_fmu_state)(
                self.component,
                state.0,
                bytes.as_mut_ptr() as *mut fmi2Byte,
                size,
            )
        };
        self.check("fmi2SerializeFMUstate", s).map(|_| bytes)
    }

    pub fn deserialize_fmu_state(&mut self, bytes: &[u8]) -> CallResult<FmuState> {
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        // SAFETY: the buffer holds bytes.len() bytes; `state` is a valid slot.
        let s = unsafe {
            (self.fmu.0.functions.deserialize_fmu_state)(
                self.component,
                bytes.as_ptr() as *const fmi2Byte,
                bytes.len(),
                &mut state,
            )
        };
        self.check("fmi2DeSerializeFMUstate", s).map(|_| FmuState(state))
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        // After fmi2Fatal the standard allows no further call at all.
        if !self.fatal {
            // SAFETY: a live component, freed once.
            unsafe { (self.fmu.0.functions.free_instance)(self.component) };
        }
    }
}
