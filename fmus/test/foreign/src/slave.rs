//! One instance: its state machine (FMI 2.0 ch. 4.2.4), its variables and
//! its step. Every refusal is an `Err(reason)`, which the entry points log
//! and answer with `fmi2Error`.
use crate::log::{Arg, Logger};
use fmi2::abi::*;
use std::ffi::{CStr, CString};

/// The states of the Co-Simulation state machine this unit reaches.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum State {
    Instantiated,
    Initialization,
    StepComplete,
    /// After `fmi2Discard`: read the results, then terminate or reset.
    StepFailed,
    Terminated,
    Error,
}

pub type Outcome = Result<fmi2Status, String>;

// Value references per base type, as in modelDescription.xml.
const K: u32 = 0;
const X: u32 = 1;
const T_TERMINATE: u32 = 2;
const T_DISCARD: u32 = 3;
const COUNTER: u32 = 0;
const LEVEL: u32 = 1;
const LABEL: u32 = 0;
const TEXT: u32 = 1;
const ECHO: u32 = 2;
const LOW: i32 = 1;
const HIGH: i32 = 2;

pub struct Slave {
    pub name: CString,
    pub log: Logger,
    pub state: State,
    t0: f64,
    time: f64,
    k: f64,
    x0: f64,
    x: f64,
    t_terminate: f64,
    t_discard: f64,
    counter: i32,
    label: CString,
    text: CString,
    echo: CString,
    terminated: bool,
    last_successful_time: f64,
}

impl Slave {
    pub fn new(name: CString, log: Logger) -> Self {
        let mut s = Self {
            name,
            log,
            state: State::Instantiated,
            t0: 0.0,
            time: 0.0,
            k: 1.0,
            x0: 1.0,
            x: 1.0,
            t_terminate: 1e30,
            t_discard: 1e30,
            counter: 0,
            label: c"foreign".into(),
            text: c"".into(),
            echo: CString::default(),
            terminated: false,
            last_successful_time: 0.0,
        };
        s.update_echo();
        s
    }

    /// `fmi2Reset`: the start values again, keeping the logger and its
    /// categories.
    pub fn reset(&mut self) {
        let name = std::mem::take(&mut self.name);
        *self = Self::new(name, self.log);
    }

    /// Refuses `function` unless the instance is in one of `states`.
    pub fn expect(&self, function: &str, states: &[State]) -> Result<(), String> {
        if states.contains(&self.state) {
            Ok(())
        } else {
            Err(format!("{function} is not allowed in state {:?}", self.state))
        }
    }

    pub fn setup_experiment(&mut self, start: f64) -> Outcome {
        self.expect("fmi2SetupExperiment", &[State::Instantiated])?;
        if !start.is_finite() {
            return Err(format!("startTime = {start} is not finite"));
        }
        (self.t0, self.time, self.last_successful_time) = (start, start, start);
        Ok(fmi2Status::OK)
    }

    pub fn exit_initialization_mode(&mut self) -> Outcome {
        self.expect("fmi2ExitInitializationMode", &[State::Initialization])?;
        self.x0 = self.x;
        self.update_echo();
        self.state = State::StepComplete;
        let label = self.label.clone();
        self.info(c"%s has %d items (%.3f)", &[Arg::Str(&label), Arg::Int(3), Arg::Real(0.5)]);
        Ok(fmi2Status::OK)
    }

    pub fn do_step(&mut self, t: f64, h: f64) -> Outcome {
        self.expect("fmi2DoStep", &[State::StepComplete])?;
        if !(h > 0.0 && h.is_finite()) {
            return Err(format!("communicationStepSize = {h} is not positive and finite"));
        }
        let tolerance = fmi2::TIME_TOLERANCE * t.abs().max(h);
        if !t.is_finite() || (t - self.time).abs() > tolerance {
            return Err(format!(
                "currentCommunicationPoint = {t} s is not the instance's time {} s",
                self.time
            ));
        }
        let end = t + h;
        let past = |limit: f64| end > limit + fmi2::TIME_TOLERANCE * limit.abs().max(h);
        if past(self.t_terminate) {
            (self.terminated, self.last_successful_time) = (true, self.time);
            self.state = State::StepFailed;
            let name = self.name.clone();
            self.discard(
                c"%s: the simulation ends at t = %g s",
                &[Arg::Str(&name), Arg::Real(self.time)],
            );
            return Ok(fmi2Status::DISCARD);
        }
        if past(self.t_discard) {
            self.last_successful_time = self.time;
            self.state = State::StepFailed;
            self.discard(
                c"step from %g s over %g s discarded: %s",
                &[Arg::Real(t), Arg::Real(h), Arg::Str(c"it would end after t_discard")],
            );
            return Ok(fmi2Status::DISCARD);
        }
        self.time = end;
        self.last_successful_time = end;
        self.x = self.x0 + self.k * (end - self.t0);
        self.counter = self.counter.wrapping_add(1);
        self.update_echo();
        Ok(fmi2Status::OK)
    }

    pub fn terminate(&mut self) -> Outcome {
        self.expect("fmi2Terminate", &[State::StepComplete, State::StepFailed])?;
        self.state = State::Terminated;
        Ok(fmi2Status::OK)
    }

    fn level(&self) -> i32 {
        if self.counter % 2 != 0 {
            HIGH
        } else {
            LOW
        }
    }

    fn update_echo(&mut self) {
        let mut bytes = self.label.as_bytes().to_vec();
        bytes.push(b':');
        bytes.extend_from_slice(self.text.as_bytes());
        // Neither part holds a NUL (both came from C strings).
        self.echo = CString::new(bytes).unwrap_or_default();
    }

    fn readable(&self, function: &str) -> Result<(), String> {
        self.expect(
            function,
            &[
                State::Initialization,
                State::StepComplete,
                State::StepFailed,
                State::Terminated,
                State::Error,
            ],
        )
    }

    /// Before the end of initialization: parameters (fixed) and variables
    /// with `initial="exact"`.
    fn settable_start(&self, function: &str, name: &str) -> Result<(), String> {
        self.expect(function, &[State::Instantiated, State::Initialization])
            .map_err(|e| format!("{e}: {name} is set only before the end of initialization"))
    }

    pub fn get_real(&self, vr: u32) -> Result<f64, String> {
        self.readable("fmi2GetReal")?;
        match vr {
            K => Ok(self.k),
            X => Ok(self.x),
            T_TERMINATE => Ok(self.t_terminate),
            T_DISCARD => Ok(self.t_discard),
            _ => Err(unknown("Real", vr)),
        }
    }

    pub fn set_real(&mut self, vr: u32, value: f64) -> Result<(), String> {
        let name = match vr {
            K => "k",
            X => "x",
            T_TERMINATE => "t_terminate",
            T_DISCARD => "t_discard",
            _ => return Err(unknown("Real", vr)),
        };
        self.settable_start("fmi2SetReal", name)?;
        if value.is_nan() {
            return Err(format!("{name} = NaN"));
        }
        match vr {
            K => self.k = value,
            X => self.x = value,
            T_TERMINATE => self.t_terminate = value,
            _ => self.t_discard = value,
        }
        Ok(())
    }

    pub fn get_integer(&self, vr: u32) -> Result<i32, String> {
        self.readable("fmi2GetInteger")?;
        match vr {
            COUNTER => Ok(self.counter),
            LEVEL => Ok(self.level()),
            _ => Err(unknown("Integer or Enumeration", vr)),
        }
    }

    pub fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), String> {
        match vr {
            COUNTER => {
                self.settable_start("fmi2SetInteger", "counter")?;
                self.counter = value;
                Ok(())
            }
            LEVEL => Err("level is calculated (from counter) and cannot be set".into()),
            _ => Err(unknown("Integer or Enumeration", vr)),
        }
    }

    /// The string stays valid until the next call on this instance.
    pub fn get_string(&self, vr: u32) -> Result<&CStr, String> {
        self.readable("fmi2GetString")?;
        match vr {
            LABEL => Ok(&self.label),
            TEXT => Ok(&self.text),
            ECHO => Ok(&self.echo),
            _ => Err(unknown("String", vr)),
        }
    }

    pub fn set_string(&mut self, vr: u32, value: &CStr) -> Result<(), String> {
        match vr {
            LABEL => {
                self.settable_start("fmi2SetString", "label")?;
                self.label = value.into();
            }
            TEXT => {
                self.expect(
                    "fmi2SetString",
                    &[State::Instantiated, State::Initialization, State::StepComplete],
                )?;
                self.text = value.into();
            }
            ECHO => return Err("echo is an output and cannot be set".into()),
            _ => return Err(unknown("String", vr)),
        }
        self.update_echo();
        Ok(())
    }

    pub fn real_status(&self, kind: fmi2StatusKind) -> Result<f64, String> {
        self.after_init("fmi2GetRealStatus")?;
        if kind == fmi2LastSuccessfulTime {
            Ok(self.last_successful_time)
        } else {
            Err(format!("fmi2GetRealStatus has no status kind {kind}"))
        }
    }

    pub fn boolean_status(&self, kind: fmi2StatusKind) -> Result<fmi2Boolean, String> {
        self.after_init("fmi2GetBooleanStatus")?;
        if kind == fmi2Terminated {
            Ok(self.terminated as fmi2Boolean)
        } else {
            Err(format!("fmi2GetBooleanStatus has no status kind {kind}"))
        }
    }

    fn after_init(&self, function: &str) -> Result<(), String> {
        self.expect(function, &[State::StepComplete, State::StepFailed, State::Terminated])
    }

    fn info(&self, format: &CStr, args: &[Arg]) {
        self.log.log(&self.name, fmi2Status::OK, 0, format, args);
    }

    fn discard(&self, format: &CStr, args: &[Arg]) {
        self.log.log(&self.name, fmi2Status::DISCARD, 1, format, args);
    }

    /// Logs `reason` as C FMUs do: the format `"%s"` and the text as its
    /// argument.
    pub fn error(&self, reason: &str) {
        let text = CString::new(reason.replace('\0', " ")).unwrap_or_default();
        self.log.log(&self.name, fmi2Status::ERROR, 2, c"%s", &[Arg::Str(&text)]);
    }
}

fn unknown(kind: &str, vr: u32) -> String {
    format!("no {kind} variable has value reference {vr}")
}
