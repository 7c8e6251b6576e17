//! One component at run time: its FMU instance, the value references it is
//! given and read, and the last values read from it.
//!
//! Values travel as f64 whatever their numeric FMI type (Integer and
//! Enumeration round, Boolean is 0 or 1), so a master moves them with one
//! copy loop. Strings travel beside them, on their own path (`texts`), so
//! the numbers never pay for them.
//!
//! A step answered with `fmi2Discard` is asked why: with `fmi2Terminated`
//! true the unit ends the run at its `fmi2LastSuccessfulTime` (its outputs
//! read there); without, it is a failed step, reported with its last
//! successful time. It is not retried smaller: that needs every unit to
//! get and set its state, which few FMUs offer.
use crate::execution::{Halt, RunError};
use crate::plan::VarRef;
use fmi2::abi::{fmi2LastSuccessfulTime, fmi2Status, fmi2Terminated};
use fmi2::import::{CallError, Instance};
use fmi2::schema::VariableType;
use std::time::{Duration, Instant};

/// Value references of one direction, by FMI type.
#[derive(Debug, Default, Clone)]
pub(crate) struct ByType {
    pub real: Vec<u32>,
    pub int: Vec<u32>,
    pub bool: Vec<u32>,
    /// Strings: not among the numbers of [`Self::len`] and [`Self::ordered`].
    pub string: Vec<u32>,
}

impl ByType {
    /// The distinct references of `vars`, sorted by type.
    pub fn collect(vars: impl Iterator<Item = VarRef>) -> Self {
        let mut lists = Self::default();
        for v in vars {
            let list = match v.kind {
                VariableType::Real => &mut lists.real,
                VariableType::Integer | VariableType::Enumeration => &mut lists.int,
                VariableType::Boolean => &mut lists.bool,
                VariableType::String => &mut lists.string,
            };
            if !list.contains(&v.vr) {
                list.push(v.vr);
            }
        }
        lists
    }

    /// The number of numeric references.
    pub fn len(&self) -> usize {
        self.real.len() + self.int.len() + self.bool.len()
    }

    /// Every numeric reference in the order Real, Integer, Boolean, with its type.
    pub fn ordered(&self) -> impl Iterator<Item = (VariableType, u32)> + '_ {
        fn typed(
            kind: VariableType,
            list: &[u32],
        ) -> impl Iterator<Item = (VariableType, u32)> + '_ {
            list.iter().map(move |vr| (kind, *vr))
        }
        typed(VariableType::Real, &self.real)
            .chain(typed(VariableType::Integer, &self.int))
            .chain(typed(VariableType::Boolean, &self.bool))
    }
}

pub(crate) struct Unit {
    pub name: String,
    pub inst: Instance,
    /// Inputs driven by connections, and their names (same order) for
    /// messages.
    pub set: ByType,
    pub input_names: Vec<String>,
    /// Variables read after each step (connection sources and recorded
    /// variables); their values in `values`, in the order of `get`, the
    /// strings' in `texts`.
    pub get: ByType,
    pub values: Vec<f64>,
    pub texts: Vec<String>,
    /// Reused buffers of the Integer and Boolean reads.
    ints: Vec<i32>,
    bools: Vec<bool>,
    /// Time spent in this unit's calls while stepping.
    pub busy: Duration,
    /// The time its `values` are at \[s\] (before the first step: NaN).
    pub at: f64,
}

impl Unit {
    pub fn new(
        name: String,
        inst: Instance,
        set: ByType,
        input_names: Vec<String>,
        get: ByType,
    ) -> Self {
        Self {
            name,
            inst,
            ints: vec![0; get.int.len()],
            bools: vec![false; get.bool.len()],
            values: vec![0.0; get.len()],
            texts: vec![String::new(); get.string.len()],
            set,
            input_names,
            get,
            busy: Duration::ZERO,
            at: f64::NAN,
        }
    }

    /// Where `v`'s value is in `values` (a String's: in `texts`). `get`
    /// was collected from the variables asked for here.
    pub fn slot(&self, v: VarRef) -> usize {
        let (list, base) = match v.kind {
            VariableType::Real => (&self.get.real, 0),
            VariableType::Integer | VariableType::Enumeration => {
                (&self.get.int, self.get.real.len())
            }
            VariableType::Boolean => (&self.get.bool, self.get.real.len() + self.get.int.len()),
            VariableType::String => (&self.get.string, 0),
        };
        base + list.iter().position(|vr| *vr == v.vr).expect("slot of a fetched variable")
    }

    /// The connected input at `position` of the Real, Integer, Boolean order.
    pub fn input(&self, position: usize) -> (u32, VariableType) {
        let (nr, ni) = (self.set.real.len(), self.set.int.len());
        if position < nr {
            (self.set.real[position], VariableType::Real)
        } else if position < nr + ni {
            (self.set.int[position - nr], VariableType::Integer)
        } else {
            (self.set.bool[position - nr - ni], VariableType::Boolean)
        }
    }

    /// Sets the connected inputs to `input` (Real, Integer, Boolean order)
    /// and the String inputs to `texts`.
    #[inline]
    fn push(&mut self, input: &[f64], texts: &[String]) -> Result<(), CallError> {
        let (nr, ni) = (self.set.real.len(), self.set.int.len());
        if nr > 0 {
            self.inst.set_real(&self.set.real, &input[..nr])?;
        }
        if ni > 0 {
            let ints: Vec<i32> = input[nr..nr + ni].iter().map(|v| v.round() as i32).collect();
            self.inst.set_integer(&self.set.int, &ints)?;
        }
        if !self.set.bool.is_empty() {
            let bools: Vec<bool> = input[nr + ni..].iter().map(|v| *v != 0.0).collect();
            self.inst.set_boolean(&self.set.bool, &bools)?;
        }
        if !texts.is_empty() {
            let texts: Vec<&str> = texts.iter().map(String::as_str).collect();
            self.inst.set_string(&self.set.string, &texts)?;
        }
        Ok(())
    }

    /// Reads every fetched variable into `values`.
    #[inline]
    pub fn fetch(&mut self) -> Result<(), CallError> {
        let (nr, ni) = (self.get.real.len(), self.get.int.len());
        if nr > 0 {
            self.inst.get_real(&self.get.real, &mut self.values[..nr])?;
        }
        if ni > 0 {
            self.inst.get_integer(&self.get.int, &mut self.ints)?;
            for (v, i) in self.values[nr..nr + ni].iter_mut().zip(&self.ints) {
                *v = f64::from(*i);
            }
        }
        if !self.get.bool.is_empty() {
            self.inst.get_boolean(&self.get.bool, &mut self.bools)?;
            for (v, b) in self.values[nr + ni..].iter_mut().zip(&self.bools) {
                *v = f64::from(u8::from(*b));
            }
        }
        if !self.get.string.is_empty() {
            self.texts = self.inst.get_string(&self.get.string)?;
        }
        Ok(())
    }

    /// Sets inputs, steps from `t` over `h`, reads outputs.
    #[inline]
    pub fn advance(&mut self, input: &[f64], texts: &[String], t: f64, h: f64) -> Result<(), Halt> {
        let began = Instant::now();
        let fail = |unit: &Self, e| Halt::Failed(unit.failure(e, input, t, String::new()));
        if let Err(e) = self.push(input, texts) {
            return Err(fail(self, e));
        }
        match self.inst.do_step(t, h) {
            Ok(_) => {}
            Err(e) if e.status == fmi2Status::DISCARD => return Err(self.discarded(e, input, t, h)),
            Err(e) => return Err(fail(self, e)),
        }
        if let Err(e) = self.fetch() {
            return Err(fail(self, e));
        }
        self.busy += began.elapsed();
        self.at = t + h;
        Ok(())
    }

    /// What a step answered with `fmi2Discard` means: the end of the run
    /// (fmi2Terminated) at the last successful time, which must lie in the
    /// step (else it is the step's start), or a failed step.
    #[cold]
    fn discarded(&mut self, e: CallError, input: &[f64], t: f64, h: f64) -> Halt {
        let last = self.inst.get_real_status(fmi2LastSuccessfulTime);
        let last = last.ok().filter(|last| (t..=t + h).contains(last));
        match self.inst.get_boolean_status(fmi2Terminated) {
            Ok(true) => match self.fetch() {
                Ok(()) => {
                    self.at = last.unwrap_or(t);
                    Halt::Terminated { component: self.name.clone(), time: self.at }
                }
                Err(e) => Halt::Failed(self.failure(e, input, t, String::new())),
            },
            terminated => {
                let last = last.map_or_else(
                    || "no fmi2LastSuccessfulTime".to_owned(),
                    |last| format!("last successful time {last} s"),
                );
                let why = match terminated {
                    Ok(_) => "not fmi2Terminated: a failed step, not retried".to_owned(),
                    Err(e) => format!("fmi2Terminated unknown: {e}"),
                };
                Halt::Failed(self.failure(e, input, t, format!(" ({last}; {why})")))
            }
        }
    }

    /// The error of a failed call at `t`, with `note` and the inputs the
    /// unit was given, so the failure can be reproduced.
    #[cold]
    fn failure(&self, e: CallError, input: &[f64], t: f64, note: String) -> RunError {
        let mut error = RunError::call(&self.name, t, e);
        error.message.push_str(&note);
        let given: Vec<String> =
            self.input_names.iter().zip(input).map(|(n, v)| format!("{n} = {v}")).collect();
        if !given.is_empty() {
            error.message.push_str(&format!(" (inputs: {})", given.join(", ")));
        }
        error
    }
}

/// Reads one numeric variable.
pub(crate) fn get_one(inst: &mut Instance, v: VarRef) -> Result<f64, CallError> {
    Ok(match v.kind {
        VariableType::Real => {
            let mut x = [0.0];
            inst.get_real(&[v.vr], &mut x)?;
            x[0]
        }
        VariableType::Integer | VariableType::Enumeration => {
            let mut x = [0];
            inst.get_integer(&[v.vr], &mut x)?;
            f64::from(x[0])
        }
        _ => {
            let mut x = [false];
            inst.get_boolean(&[v.vr], &mut x)?;
            f64::from(u8::from(x[0]))
        }
    })
}

/// Sets one numeric variable.
pub(crate) fn set_one(inst: &mut Instance, v: VarRef, value: f64) -> Result<(), CallError> {
    match v.kind {
        VariableType::Real => inst.set_real(&[v.vr], &[value]),
        VariableType::Integer | VariableType::Enumeration => {
            inst.set_integer(&[v.vr], &[value.round() as i32])
        }
        _ => inst.set_boolean(&[v.vr], &[value != 0.0]),
    }
    .map(|_| ())
}
