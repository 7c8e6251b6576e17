//! The in-memory system: components, connections, experiment, recording
//! and plots. Every description form (TOML now, SSP later) is read into
//! this one model, so the masters never know where a system came from.
//! Each element keeps the place it was written ([`Location`]), so that
//! validation and run-time errors can name the file and line.
use crate::shared::SharedSet;
use std::fmt;
use std::path::PathBuf;

/// Where something was written: a file and a 1-based line.
#[derive(Debug, Clone, PartialEq)]
pub struct Location {
    pub file: PathBuf,
    pub line: usize,
}

impl Location {
    /// A value given on the command line (`--set`).
    pub fn command_line() -> Self {
        Self::option("--set")
    }

    /// A value given with the command-line option `flag` (`--stop`, …):
    /// messages blame the option, not the description.
    pub fn option(flag: &str) -> Self {
        Self { file: PathBuf::from(flag), line: 0 }
    }
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.line {
            0 => write!(f, "{}", self.file.display()),
            line => write!(f, "{}:{line}", self.file.display()),
        }
    }
}

/// An error in a system, named by where it was written when it was.
#[derive(Debug, Clone, PartialEq)]
pub struct SystemError {
    pub at: Option<Location>,
    pub message: String,
}

impl SystemError {
    pub fn at(at: &Location, message: impl Into<String>) -> Self {
        Self { at: Some(at.clone()), message: message.into() }
    }

    pub fn new(message: impl Into<String>) -> Self {
        Self { at: None, message: message.into() }
    }
}

impl fmt::Display for SystemError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.at {
            Some(at) => write!(f, "{at}: {}", self.message),
            None => f.write_str(&self.message),
        }
    }
}

impl std::error::Error for SystemError {}

/// A value given to a variable: its start value (parameters, inputs).
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i64),
    Boolean(bool),
    String(String),
}

/// A number as messages show it: Rust's shortest round-trip digits, in
/// exponent form when plain `{}` would spell out many zeros (`1e-300`
/// rather than 300 digits); within [1e-5, 1e16) it is exactly `{}`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Number(pub f64);

impl fmt::Display for Number {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let magnitude = self.0.abs();
        if magnitude == 0.0 || !magnitude.is_finite() || (1e-5..1e16).contains(&magnitude) {
            write!(f, "{}", self.0)
        } else {
            write!(f, "{:e}", self.0)
        }
    }
}

impl fmt::Display for Value {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Value::Real(v) => write!(f, "{}", Number(*v)),
            Value::Integer(v) => write!(f, "{v}"),
            Value::Boolean(v) => write!(f, "{v}"),
            Value::String(v) => write!(f, "{v:?}"),
        }
    }
}

/// What a setting may set: what the description's table promised, or
/// either (a `--set` on the command line).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SettingKind {
    Parameter,
    Input,
    ParameterOrInput,
}

/// A start value for one variable of a component; a later setting of the
/// same variable overrides an earlier one.
#[derive(Debug, Clone, PartialEq)]
pub struct Setting {
    pub variable: String,
    pub value: Value,
    pub kind: SettingKind,
    pub at: Location,
}

/// One FMU instance of the system.
#[derive(Debug, Clone, PartialEq)]
pub struct Component {
    pub name: String,
    /// The `.fmu` file, resolved against the description's directory.
    pub fmu: PathBuf,
    /// Multi-rate: the component steps once every `every` macro steps.
    pub every: u64,
    /// Values of parameters and start values of inputs (which inputs no
    /// connection drives keep).
    pub settings: Vec<Setting>,
    pub at: Location,
}

/// `component.variable`.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub struct Endpoint {
    pub component: String,
    pub variable: String,
}

impl Endpoint {
    /// Parses `component.variable` (the variable may contain dots).
    pub fn parse(text: &str) -> Option<Self> {
        let (component, variable) = text.trim().split_once('.')?;
        (!component.is_empty() && !variable.is_empty())
            .then(|| Self { component: component.to_owned(), variable: variable.to_owned() })
    }
}

impl fmt::Display for Endpoint {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}.{}", self.component, self.variable)
    }
}

/// `to = factor * from + offset`, read at each communication point.
#[derive(Debug, Clone, PartialEq)]
pub struct Connection {
    pub from: Endpoint,
    pub to: Endpoint,
    pub factor: f64,
    pub offset: f64,
    /// An Integer output may drive a Real input only when asked for.
    pub convert: bool,
    pub at: Location,
}

/// How components exchange values at a communication point.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Algorithm {
    /// Components step in dependency order, each reading the newest outputs.
    GaussSeidel,
    /// All components step from the previous point's outputs.
    Jacobi,
}

impl std::str::FromStr for Algorithm {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "gauss-seidel" => Ok(Self::GaussSeidel),
            "jacobi" => Ok(Self::Jacobi),
            other => Err(format!("unknown algorithm '{other}' (gauss-seidel or jacobi)")),
        }
    }
}

impl fmt::Display for Algorithm {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Self::GaussSeidel => "gauss-seidel",
            Self::Jacobi => "jacobi",
        })
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct Experiment {
    /// \[s\]
    pub start: f64,
    /// \[s\]
    pub stop: f64,
    /// Macro (communication) step \[s\].
    pub step: f64,
    pub algorithm: Algorithm,
    /// Worker threads for Jacobi (1 = serial).
    pub threads: usize,
    /// Initialization: relative tolerance of the fixed point of an
    /// algebraic loop, and the iteration limit.
    pub tolerance: f64,
    pub max_iterations: usize,
}

impl Default for Experiment {
    fn default() -> Self {
        Self {
            start: 0.0,
            stop: 1.0,
            step: 1e-3,
            algorithm: Algorithm::GaussSeidel,
            threads: 1,
            tolerance: 1e-10,
            max_iterations: 100,
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct Recording {
    /// The variables to record; `None` records every output.
    pub variables: Option<Vec<(Endpoint, Location)>>,
    /// Record every N macro steps (the last step is always recorded).
    pub every: u64,
}

impl Default for Recording {
    fn default() -> Self {
        Self { variables: None, every: 1 }
    }
}

/// The files every run writes into its output directory, which no plot
/// may take.
pub const RUN_FILES: &[&str] = &["results.csv", "summary.json"];

/// An SVG plot of recorded variables against time or other variables.
#[derive(Debug, Clone, PartialEq)]
pub struct Plot {
    /// Relative to the output directory, and inside it: validation refuses
    /// absolute paths, `..` and [`RUN_FILES`]; a subdirectory is created
    /// when the plot is drawn.
    pub file: PathBuf,
    /// The title drawn above it; `None`: the file's name, humanised.
    pub title: Option<String>,
    /// Empty: every `y` against time; one: every `y` against it; as many as
    /// `y`: each `y` against its own `x` (e.g. two paths in one plot).
    pub x: Vec<Endpoint>,
    pub y: Vec<Endpoint>,
    /// One unit is as long on both axes (for paths).
    pub equal_scale: bool,
    pub at: Location,
}

impl Plot {
    /// The x of the `i`-th y, `None` for time.
    pub fn x_of(&self, i: usize) -> Option<&Endpoint> {
        match self.x.len() {
            0 => None,
            1 => self.x.first(),
            _ => self.x.get(i),
        }
    }
}

/// A whole system, as read from its description.
#[derive(Debug, Clone, PartialEq)]
pub struct System {
    /// The description file.
    pub source: PathBuf,
    pub components: Vec<Component>,
    pub connections: Vec<Connection>,
    pub experiment: Experiment,
    pub recording: Recording,
    pub plots: Vec<Plot>,
    /// The shared parameter set bound by name to every component with a
    /// parameter of that name ([`crate::shared`]), if the system names one.
    pub shared: Option<SharedSet>,
    /// Names of the shared set the components may hold different values for.
    pub allow_differing: Vec<String>,
    /// Where experiment settings were written, by key (`stop`, `step`,
    /// `threads`, `tolerance`, `max_iterations`, …): their line in the
    /// description, or the command-line option that replaced them.
    pub experiment_origins: Vec<(&'static str, Location)>,
}

impl System {
    /// Where the experiment's `key` was set: see [`Self::experiment_origins`];
    /// the description file when nothing is recorded for it (a default).
    pub fn experiment_at(&self, key: &str) -> Location {
        self.experiment_origins
            .iter()
            .rev()
            .find(|(k, _)| *k == key)
            .map_or_else(|| Location { file: self.source.clone(), line: 0 }, |(_, at)| at.clone())
    }

    pub fn component(&self, name: &str) -> Option<&Component> {
        self.components.iter().find(|c| c.name == name)
    }
}

#[cfg(test)]
mod tests {
    use super::Number;

    #[test]
    fn numbers_print_their_shortest_digits_and_tiny_or_huge_ones_in_exponent_form() {
        let shown = |x: f64| Number(x).to_string();
        assert_eq!(shown(0.1), "0.1");
        assert_eq!(shown(0.30000000000000004), "0.30000000000000004");
        assert_eq!(shown(25.0), "25");
        assert_eq!(shown(-1.5e-3), "-0.0015");
        assert_eq!(shown(1e-300), "1e-300");
        assert_eq!(shown(2.5e20), "2.5e20");
        assert_eq!(shown(0.0), "0");
        assert_eq!(shown(f64::NAN), "NaN");
        assert_eq!(shown(f64::INFINITY), "inf");
    }
}
