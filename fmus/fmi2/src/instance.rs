//! One FMU instance on the export side: the FMI 2.0 Co-Simulation state
//! machine (standard ch. 4.2.4), logging through the host's callback,
//! dispatch of `fmi2Get*`/`fmi2Set*` through the variable table, time
//! keeping and FMU-state snapshots.
//!
//! Every method returns `Err(reason)` for a misuse; [`crate::export`] logs
//! the reason (category `logStatusError`), moves the instance to the error
//! state and answers `fmi2Error`, as the standard prescribes. An instance
//! owns all its data (no globals), so instances are independent.
use crate::abi::*;
use crate::model::{Access, CoSimModel, Variable};
use crate::schema::{Causality, Variability};
use serde::{Deserialize, Serialize};
use std::ffi::{c_void, CString};

/// The Co-Simulation states an instance of ours can be in. `stepInProgress`
/// and `stepCanceled` never occur: `fmi2DoStep` is synchronous.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum State {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
}

impl State {
    const fn bit(self) -> u8 {
        1 << self as u8
    }
}

/// Sets of states in which a function may be called (the standard's table
/// in ch. 4.2.4; the `Get*` of the error state are for debugging).
pub mod allowed {
    use super::State::*;
    const fn of(states: &[super::State]) -> u8 {
        let mut mask = 0;
        let mut i = 0;
        while i < states.len() {
            mask |= states[i].bit();
            i += 1;
        }
        mask
    }
    pub const ANY: u8 =
        of(&[Instantiated, InitializationMode, StepComplete, StepFailed, Terminated, Error]);
    pub const INSTANTIATED: u8 = of(&[Instantiated]);
    pub const INITIALIZATION: u8 = of(&[InitializationMode]);
    pub const STEP_COMPLETE: u8 = of(&[StepComplete]);
    pub const TERMINATE: u8 = of(&[StepComplete, StepFailed]);
    pub const GET: u8 = of(&[InitializationMode, StepComplete, StepFailed, Terminated, Error]);
    pub const SET: u8 = of(&[Instantiated, InitializationMode, StepComplete]);
    pub const STATUS: u8 = of(&[StepComplete, StepFailed, Terminated]);
}

/// What `fmi2GetFMUstate` saves: everything that makes the instance what
/// it is, so restoring it and stepping repeats the same outputs bit for bit.
#[derive(Clone, Serialize, Deserialize)]
struct Snapshot<M> {
    state: State,
    time: f64,
    stop_time: Option<f64>,
    model: M,
}

/// The host's logger and the names it is called with.
pub struct Log {
    logger: fmi2CallbackLogger,
    environment: fmi2ComponentEnvironment,
    instance_name: CString,
    /// `logCalls`, `logStatusWarning`, `logStatusError` switched on.
    pub calls: bool,
    pub warnings: bool,
    pub errors: bool,
}

impl Log {
    /// # Safety
    /// `functions` is null or points to valid callbacks that outlive the instance.
    pub unsafe fn new(
        functions: *const fmi2CallbackFunctions,
        instance_name: &str,
        calls: bool,
    ) -> Self {
        let (logger, environment) = match functions.as_ref() {
            Some(f) => (f.logger, f.componentEnvironment),
            None => (None, std::ptr::null_mut()),
        };
        Self {
            logger,
            environment,
            instance_name: c_string(instance_name),
            calls,
            warnings: true,
            errors: true,
        }
    }

    /// Calls the host's logger. The message is a printf format for the host
    /// (FMI 2.0 ch. 2.1.5), so a literal `%` is written `%%`.
    pub fn emit(&self, status: fmi2Status, category: &str, message: &str) {
        let enabled = match category {
            "logStatusError" => self.errors,
            "logStatusWarning" => self.warnings,
            _ => self.calls,
        };
        if let (Some(logger), true) = (self.logger, enabled) {
            let category = c_string(category);
            let message = c_string(&message.replace('%', "%%"));
            // SAFETY: the host gave us this logger for this instance; all
            // strings are NUL-terminated and live across the call.
            unsafe {
                logger(
                    self.environment,
                    self.instance_name.as_ptr(),
                    status,
                    category.as_ptr(),
                    message.as_ptr(),
                )
            };
        }
    }

    pub fn error(&self, message: &str) {
        self.emit(fmi2Status::ERROR, "logStatusError", message);
    }
}

/// A C string of `text`, with any interior NUL dropped.
fn c_string(text: &str) -> CString {
    CString::new(text.replace('\0', "")).expect("NUL bytes were removed")
}

/// An FMU instance of model `M`.
pub struct Instance<M: CoSimModel> {
    pub log: Log,
    pub state: State,
    guid: String,
    time: f64,
    stop_time: Option<f64>,
    model: M,
    /// Reused by every `fmi2DoStep` so a step allocates nothing.
    warnings: Vec<String>,
    /// FMU states handed out and not yet freed; a pointer from elsewhere is
    /// refused instead of being dereferenced.
    saved: Vec<Box<Snapshot<M>>>,
}

/// Outcome of a method: the status to return, or the reason for `fmi2Error`.
pub type Outcome = Result<fmi2Status, String>;
const OK: Outcome = Ok(fmi2Status::OK);

impl<M: CoSimModel> Instance<M> {
    pub fn new(log: Log, guid: String) -> Self {
        Self {
            log,
            state: State::Instantiated,
            guid,
            time: 0.0,
            stop_time: None,
            model: M::default(),
            warnings: Vec::new(),
            saved: Vec::new(),
        }
    }

    /// Refuses a call made in a state the standard does not allow it in.
    #[inline]
    pub fn require(&self, function: &str, mask: u8) -> Result<(), String> {
        if self.state.bit() & mask != 0 {
            Ok(())
        } else {
            Err(format!("{function} is not allowed in state {:?}", self.state))
        }
    }

    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Outcome {
        self.require("fmi2SetupExperiment", allowed::INSTANTIATED)?;
        if !start.is_finite() {
            return Err(format!("fmi2SetupExperiment: startTime = {start} is not finite"));
        }
        if let Some(stop) = stop {
            if !(stop.is_finite() && stop >= start) {
                return Err(format!("fmi2SetupExperiment: stopTime = {stop} is not a finite time >= startTime = {start}"));
            }
        }
        self.time = start;
        self.stop_time = stop;
        self.model.set_start_time(start);
        OK
    }

    pub fn enter_initialization_mode(&mut self) -> Outcome {
        self.require("fmi2EnterInitializationMode", allowed::INSTANTIATED)?;
        self.state = State::InitializationMode;
        OK
    }

    pub fn exit_initialization_mode(&mut self) -> Outcome {
        self.require("fmi2ExitInitializationMode", allowed::INITIALIZATION)?;
        self.model.initialize()?;
        self.state = State::StepComplete;
        OK
    }

    pub fn terminate(&mut self) -> Outcome {
        self.require("fmi2Terminate", allowed::TERMINATE)?;
        self.state = State::Terminated;
        OK
    }

    /// Back to the state after `fmi2Instantiate`; saved FMU states stay
    /// valid until the host frees them.
    pub fn reset(&mut self) -> Outcome {
        self.require("fmi2Reset", allowed::ANY)?;
        self.state = State::Instantiated;
        self.time = 0.0;
        self.stop_time = None;
        self.model = M::default();
        OK
    }

    /// Advances from `t` (which must be the instance's own time, to a tiny
    /// relative tolerance for masters that accumulate `h`) to `t + h`.
    pub fn do_step(&mut self, t: f64, h: f64) -> Outcome {
        self.require("fmi2DoStep", allowed::STEP_COMPLETE)?;
        if !(h.is_finite() && h > 0.0) {
            return Err(format!("fmi2DoStep: communicationStepSize = {h} is not a positive step"));
        }
        let tolerance = crate::TIME_TOLERANCE * t.abs().max(h);
        if !t.is_finite() || (t - self.time).abs() > tolerance {
            return Err(format!(
                "fmi2DoStep: currentCommunicationPoint = {t} s, but the FMU is at t = {} s",
                self.time
            ));
        }
        if let Some(stop) = self.stop_time {
            if t + h > stop + crate::TIME_TOLERANCE * stop.abs().max(h) {
                return Err(format!("fmi2DoStep: t + h = {} s is past stopTime = {stop} s", t + h));
            }
        }
        self.warnings.clear();
        if let Err(reason) = self.model.do_step(t, h, &mut self.warnings) {
            return Err(format!("fmi2DoStep at t = {t} s: {reason}"));
        }
        self.time = t + h;
        if self.warnings.is_empty() {
            return OK;
        }
        for w in &self.warnings {
            self.log.emit(fmi2Status::WARNING, "logStatusWarning", &format!("t = {t} s: {w}"));
        }
        Ok(fmi2Status::WARNING)
    }

    fn variable(
        &self,
        function: &str,
        vr: fmi2ValueReference,
    ) -> Result<&'static Variable<M>, String> {
        M::variables()
            .get(vr as usize)
            .ok_or_else(|| format!("{function}: unknown value reference {vr}"))
    }

    fn wrong_type(function: &str, v: &Variable<M>, vr: fmi2ValueReference) -> String {
        format!("{function}: value reference {vr} is '{}', a {} variable", v.name, v.type_name())
    }

    /// Which variables a set may change in the current state (the
    /// standard's conditions 1, 3 and 6 of ch. 4.2.4).
    fn check_settable(&self, function: &str, v: &Variable<M>) -> Result<(), String> {
        use {Causality::*, State::*};
        match (self.state, v.causality, v.variability) {
            (Instantiated | InitializationMode, Parameter | Input, _) => Ok(()),
            (StepComplete, Input, _) | (StepComplete, Parameter, Variability::Tunable) => Ok(()),
            (StepComplete, Parameter, _) => Err(format!(
                "{function}: parameter '{}' is fixed; set it before fmi2ExitInitializationMode",
                v.name
            )),
            _ => Err(format!("{function}: '{}' is an {:?} and cannot be set", v.name, v.causality)),
        }
    }

    /// After a set that was applied: tells the model when it changed a
    /// parameter ([`crate::CoSimModel::on_parameter_change`]).
    fn parameters_set(&mut self, vrs: &[fmi2ValueReference]) {
        let variables = M::variables();
        if vrs.iter().any(|vr| variables[*vr as usize].is_parameter()) {
            self.model.on_parameter_change();
        }
    }

    pub fn get_real(&self, vrs: &[fmi2ValueReference], values: &mut [fmi2Real]) -> Outcome {
        const F: &str = "fmi2GetReal";
        self.require(F, allowed::GET)?;
        for (vr, value) in vrs.iter().zip(values) {
            let v = self.variable(F, *vr)?;
            *value = v.read_real(&self.model).ok_or_else(|| Self::wrong_type(F, v, *vr))?;
        }
        OK
    }

    /// Checks every value before it applies any, so a refused call changes
    /// nothing.
    pub fn set_real(&mut self, vrs: &[fmi2ValueReference], values: &[fmi2Real]) -> Outcome {
        const F: &str = "fmi2SetReal";
        self.require(F, allowed::SET)?;
        for (vr, value) in vrs.iter().zip(values) {
            let v = self.variable(F, *vr)?;
            if !v.is_real() {
                return Err(Self::wrong_type(F, v, *vr));
            }
            self.check_settable(F, v)?;
            if !value.is_finite() {
                return Err(format!("{F}: '{}' = {value} is not a finite number", v.name));
            }
            if v.min.is_some_and(|min| *value < min) || v.max.is_some_and(|max| *value > max) {
                return Err(format!(
                    "{F}: '{}' = {value} is outside [{}, {}] {}",
                    v.name,
                    v.min.unwrap_or(f64::NEG_INFINITY),
                    v.max.unwrap_or(f64::INFINITY),
                    v.unit
                ));
            }
        }
        for (vr, value) in vrs.iter().zip(values) {
            M::variables()[*vr as usize].write_real(&mut self.model, *value);
        }
        self.parameters_set(vrs);
        OK
    }

    pub fn get_boolean(&self, vrs: &[fmi2ValueReference], values: &mut [fmi2Boolean]) -> Outcome {
        const F: &str = "fmi2GetBoolean";
        self.require(F, allowed::GET)?;
        for (vr, value) in vrs.iter().zip(values) {
            let v = self.variable(F, *vr)?;
            match v.read_boolean(&self.model) {
                Some(b) => *value = b as fmi2Boolean,
                None => return Err(Self::wrong_type(F, v, *vr)),
            }
        }
        OK
    }

    pub fn set_boolean(&mut self, vrs: &[fmi2ValueReference], values: &[fmi2Boolean]) -> Outcome {
        const F: &str = "fmi2SetBoolean";
        self.require(F, allowed::SET)?;
        for vr in vrs {
            let v = self.variable(F, *vr)?;
            if v.read_boolean(&self.model).is_none() {
                return Err(Self::wrong_type(F, v, *vr));
            }
            self.check_settable(F, v)?;
        }
        for (vr, value) in vrs.iter().zip(values) {
            M::variables()[*vr as usize].write_boolean(&mut self.model, *value != fmi2False);
        }
        self.parameters_set(vrs);
        OK
    }

    /// Reads Enumeration variables (the only Integer-valued ones we have).
    pub fn get_integer(&self, vrs: &[fmi2ValueReference], values: &mut [fmi2Integer]) -> Outcome {
        const F: &str = "fmi2GetInteger";
        self.require(F, allowed::GET)?;
        for (vr, value) in vrs.iter().zip(values) {
            let v = self.variable(F, *vr)?;
            match v.access {
                Access::Enumeration(_, get, _) => *value = get(&self.model),
                _ => return Err(Self::wrong_type(F, v, *vr)),
            }
        }
        OK
    }

    /// Sets Enumeration variables; a value that is not an item is refused,
    /// and a refused call changes nothing.
    pub fn set_integer(&mut self, vrs: &[fmi2ValueReference], values: &[fmi2Integer]) -> Outcome {
        const F: &str = "fmi2SetInteger";
        self.require(F, allowed::SET)?;
        for (vr, value) in vrs.iter().zip(values) {
            let v = self.variable(F, *vr)?;
            let Access::Enumeration(e, ..) = v.access else {
                return Err(Self::wrong_type(F, v, *vr));
            };
            self.check_settable(F, v)?;
            if e.item(*value).is_none() {
                return Err(format!(
                    "{F}: '{}' = {value} is not an item of {} ({})",
                    v.name,
                    e.name,
                    e.legend()
                ));
            }
        }
        for (vr, value) in vrs.iter().zip(values) {
            if let Access::Enumeration(_, _, Some(set)) = M::variables()[*vr as usize].access {
                set(&mut self.model, *value);
            }
        }
        self.parameters_set(vrs);
        OK
    }

    /// Get/set of a type the model has no variables of (String):
    /// an empty call succeeds, any value reference is refused by name.
    pub fn no_variables_of_type(
        &self,
        function: &str,
        mask: u8,
        vrs: &[fmi2ValueReference],
    ) -> Outcome {
        self.require(function, mask)?;
        match vrs.first() {
            None => OK,
            Some(vr) => Err(Self::wrong_type(function, self.variable(function, *vr)?, *vr)),
        }
    }

    // ---- FMU state (standard ch. 2.1.8) ----

    fn snapshot(&self) -> Snapshot<M> {
        Snapshot {
            state: self.state,
            time: self.time,
            stop_time: self.stop_time,
            model: self.model.clone(),
        }
    }

    fn saved_index(&self, function: &str, state: fmi2FMUstate) -> Result<usize, String> {
        self.saved.iter().position(|s| std::ptr::eq(&**s, state as *const Snapshot<M>)).ok_or_else(
            || format!("{function}: {state:?} is not an FMU state of this instance (or was freed)"),
        )
    }

    /// Stores `snapshot` in `*slot`: over the state already there if the
    /// host passes one of ours, else in a new one.
    fn store(&mut self, function: &str, slot: &mut fmi2FMUstate, snapshot: Snapshot<M>) -> Outcome {
        if slot.is_null() {
            let mut boxed = Box::new(snapshot);
            *slot = &mut *boxed as *mut Snapshot<M> as *mut c_void;
            self.saved.push(boxed);
        } else {
            let i = self.saved_index(function, *slot)?;
            *self.saved[i] = snapshot;
        }
        OK
    }

    pub fn get_fmu_state(&mut self, slot: &mut fmi2FMUstate) -> Outcome {
        self.require("fmi2GetFMUstate", allowed::ANY)?;
        let snapshot = self.snapshot();
        self.store("fmi2GetFMUstate", slot, snapshot)
    }

    pub fn set_fmu_state(&mut self, state: fmi2FMUstate) -> Outcome {
        self.require("fmi2SetFMUstate", allowed::ANY)?;
        let s = &self.saved[self.saved_index("fmi2SetFMUstate", state)?];
        (self.state, self.time, self.stop_time, self.model) =
            (s.state, s.time, s.stop_time, s.model.clone());
        OK
    }

    pub fn free_fmu_state(&mut self, slot: &mut fmi2FMUstate) -> Outcome {
        self.require("fmi2FreeFMUstate", allowed::ANY)?;
        if !slot.is_null() {
            let i = self.saved_index("fmi2FreeFMUstate", *slot)?;
            self.saved.swap_remove(i);
            *slot = std::ptr::null_mut();
        }
        OK
    }

    /// The header that ties serialized bytes to this model and interface.
    fn serial_header(&self) -> String {
        format!("agvsim-fmi2-state/1 {} {}", M::INFO.model_identifier, self.guid)
    }

    /// The bytes of a saved state, for `function` (`fmi2SerializeFMUstate`
    /// or `fmi2SerializedFMUstateSize`, which errors name).
    pub fn serialize_fmu_state(
        &self,
        function: &str,
        state: fmi2FMUstate,
    ) -> Result<Vec<u8>, String> {
        self.require(function, allowed::ANY)?;
        let s = &self.saved[self.saved_index(function, state)?];
        postcard::to_stdvec(&(self.serial_header(), &**s)).map_err(|e| format!("{function}: {e}"))
    }

    pub fn deserialize_fmu_state(&mut self, bytes: &[u8], slot: &mut fmi2FMUstate) -> Outcome {
        const F: &str = "fmi2DeSerializeFMUstate";
        self.require(F, allowed::ANY)?;
        let (header, snapshot): (String, Snapshot<M>) = postcard::from_bytes(bytes)
            .map_err(|e| format!("{F}: not a serialized state of this FMU ({e})"))?;
        if header != self.serial_header() {
            return Err(format!("{F}: the bytes are a state of '{header}', not of this FMU"));
        }
        self.store(F, slot, snapshot)
    }

    // ---- status (standard ch. 4.2.3) ----

    /// `fmi2GetRealStatus(fmi2LastSuccessfulTime)`: the instance's time.
    pub fn last_successful_time(&self) -> Result<f64, String> {
        self.require("fmi2GetRealStatus", allowed::STATUS)?;
        Ok(self.time)
    }
}
