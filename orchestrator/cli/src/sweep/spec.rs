//! SWEEP.toml: what a sweep runs, varies, measures and requires, read with
//! every error naming the file, the line and the key (docs/sweep.md is the
//! format's reference).
//!
//! The file is read in two steps: serde into the raw tables (unknown keys
//! refused, spans kept), then checked into a [`Sweep`]. Names of variables
//! are checked against the system later, when it is planned
//! ([`super::case`]); the [`Location`]s kept here name the file's lines.
use super::metrics::{Condition, Metric, MetricKind, Ramp};
use super::output;
use super::plots::{self, SweepPlot};
use agv_models::loop_design::Specification;
use agvsim_engine::system::{Location, Value};
use serde::Deserialize;
use std::path::{Path, PathBuf};
use toml::Spanned;

/// A sweep file, checked.
#[derive(Debug, Clone)]
pub struct Sweep {
    /// The file, as named on the command line.
    pub file: PathBuf,
    /// Its text (sweep.json keeps it; its hash identifies the sweep).
    pub text: String,
    /// The system, relative to the current directory.
    pub system: PathBuf,
    /// The system as written (the case hashes use it, not where it is).
    pub system_written: String,
    pub robot: Option<PathBuf>,
    /// The robot as written.
    pub robot_written: Option<String>,
    pub set: Vec<String>,
    /// The experiment's stop time for every run (the system's if none) \[s\].
    pub stop: Option<f64>,
    /// The seed of the random dimensions (each draws from its own stream).
    pub seed: u64,
    pub keep: Keep,
    pub dimensions: Vec<Dimension>,
    pub metrics: Vec<Metric>,
    pub requirements: Vec<Requirement>,
    pub plots: Vec<SweepPlot>,
}

/// Which runs keep their results.csv (in `DIR/runs/<index>/`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Keep {
    None,
    /// Runs that errored or violate a requirement.
    Failed,
    All,
}

/// What a dimension changes.
#[derive(Debug, Clone, PartialEq)]
pub enum Target {
    /// `component.variable`: a parameter or an input's start value.
    Variable(String),
    /// A quantity of the robot file (the system's shared parameter set).
    Robot(String),
    /// The experiment's stop time.
    Stop,
}

impl Target {
    /// The canonical text of the target (case hashes, `--list`).
    pub fn key(&self) -> String {
        match self {
            Self::Variable(v) => v.clone(),
            Self::Robot(q) => format!("robot:{q}"),
            Self::Stop => "experiment:stop".to_owned(),
        }
    }
}

/// How a dimension's values come.
#[derive(Debug, Clone, PartialEq)]
pub enum Values {
    Grid(Vec<Value>),
    Random { distribution: Distribution, samples: usize, latin: bool },
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Distribution {
    Uniform(f64, f64),
    Normal { mean: f64, sd: f64 },
    LogUniform(f64, f64),
}

/// One swept quantity.
#[derive(Debug, Clone)]
pub struct Dimension {
    /// Its column in runs.csv.
    pub name: String,
    pub target: Target,
    pub values: Values,
    /// Dimensions of the same zip label vary together; the groups cross.
    pub zip: Option<String>,
    pub at: Location,
}

/// `column OP number`, `column` one of the metrics' columns (its index
/// among them): a run violates it when it does not hold.
#[derive(Debug, Clone)]
pub struct Requirement {
    pub text: String,
    pub column: usize,
    pub condition: Condition,
    pub at: Location,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawSweep {
    system: Spanned<String>,
    robot: Option<Spanned<String>>,
    #[serde(default)]
    set: Vec<String>,
    stop: Option<Spanned<f64>>,
    #[serde(default)]
    seed: u64,
    keep: Option<Spanned<String>>,
    #[serde(default)]
    dimension: Vec<Spanned<RawDimension>>,
    #[serde(default)]
    metric: Vec<Spanned<RawMetric>>,
    #[serde(default)]
    require: Vec<Spanned<String>>,
    #[serde(default)]
    plot: Vec<Spanned<plots::RawPlot>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawDimension {
    variable: Option<String>,
    robot: Option<String>,
    experiment: Option<Spanned<String>>,
    name: Option<String>,
    values: Option<Spanned<Vec<toml::Value>>>,
    uniform: Option<[f64; 2]>,
    normal: Option<[f64; 2]>,
    log_uniform: Option<[f64; 2]>,
    samples: Option<usize>,
    #[serde(default)]
    latin: bool,
    zip: Option<String>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawMetric {
    name: String,
    #[serde(rename = "final")]
    final_value: Option<String>,
    max: Option<String>,
    min: Option<String>,
    peak: Option<String>,
    rms_diff: Option<[String; 2]>,
    max_diff: Option<[String; 2]>,
    holds: Option<String>,
    end_error: Option<[String; 2]>,
    heading_error: Option<String>,
    ramp_response: Option<RawRamp>,
    reference: Option<toml::Value>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawRamp {
    speed: String,
    reference: String,
    acceleration: String,
    error: Option<String>,
    /// The specification's band `α` (thesis eq. 7.23) by default.
    band: Option<f64>,
}

/// Reads and checks the sweep file at `path`.
pub fn read(path: &Path) -> Result<Sweep, String> {
    let text =
        std::fs::read_to_string(path).map_err(|e| format!("sweep file {}: {e}", path.display()))?;
    parse(text, path)
}

/// Checks the sweep file `text`, read from `path`.
pub fn parse(text: String, path: &Path) -> Result<Sweep, String> {
    let at = |offset: usize| Location { file: path.to_owned(), line: line_of(&text, offset) };
    let raw: RawSweep = toml::from_str(&text).map_err(|e| {
        format!("{}: {}", at(e.span().map_or(0, |s| s.start)), e.message().trim_end())
    })?;
    let fail = |offset: usize, message: String| format!("{}: {message}", at(offset));
    let keep = match raw.keep.as_ref().map(|k| (k.get_ref().as_str(), k.span().start)) {
        None | Some(("none", _)) => Keep::None,
        Some(("failed", _)) => Keep::Failed,
        Some(("all", _)) => Keep::All,
        Some((other, offset)) => {
            return Err(fail(
                offset,
                format!("keep = {other:?}: expected \"none\", \"failed\" or \"all\""),
            ))
        }
    };
    let stop = match raw.stop {
        Some(s) if !(s.get_ref().is_finite() && *s.get_ref() > 0.0) => {
            return Err(fail(
                s.span().start,
                format!("stop = {}: expected a time > 0 s", s.get_ref()),
            ))
        }
        s => s.map(Spanned::into_inner),
    };
    let base = path.parent().unwrap_or(Path::new(""));
    let mut dimensions = Vec::new();
    for (i, d) in raw.dimension.into_iter().enumerate() {
        let start = d.span().start;
        let dimension = dimension(d.into_inner(), at(start))
            .map_err(|(o, m)| fail(o.unwrap_or(start), format!("dimension {}: {m}", i + 1)))?;
        if reserved(&dimension.name) {
            return Err(fail(
                start,
                format!("'{}' is a column of every sweep: name the dimension", dimension.name),
            ));
        }
        if dimensions.iter().any(|o: &Dimension| o.name == dimension.name) {
            return Err(fail(start, format!("two dimensions are named '{}'", dimension.name)));
        }
        dimensions.push(dimension);
    }
    let mut metrics: Vec<Metric> = Vec::new();
    for m in raw.metric {
        let start = m.span().start;
        let m = m.into_inner();
        let name = m.name.clone();
        let metric =
            metric(m, at(start)).map_err(|e| fail(start, format!("metric '{name}': {e}")))?;
        let taken: Vec<String> = (metrics.iter().flat_map(|o| o.columns()))
            .chain(dimensions.iter().map(|d| d.name.clone()))
            .collect();
        if let Some(clash) = metric.columns().into_iter().find(|c| reserved(c) || taken.contains(c))
        {
            return Err(fail(start, format!("metric '{name}': the column '{clash}' is taken")));
        }
        metrics.push(metric);
    }
    let mut requirements = Vec::new();
    for r in raw.require {
        let start = r.span().start;
        let text = r.into_inner();
        let (name, condition) =
            Condition::parse(&text).map_err(|e| fail(start, format!("require {text:?}: {e}")))?;
        let columns: Vec<String> = metrics.iter().flat_map(|m| m.columns()).collect();
        let column = columns.iter().position(|c| *c == name).ok_or_else(|| {
            fail(
                start,
                format!(
                    "require {text:?}: no metric column '{name}' (metric columns: {})",
                    columns.join(", ")
                ),
            )
        })?;
        requirements.push(Requirement { text, column, condition, at: at(start) });
    }
    let columns: Vec<String> = (dimensions.iter().map(|d| d.name.clone()))
        .chain(metrics.iter().flat_map(|m| m.columns()))
        .collect();
    let plots = (raw.plot.into_iter())
        .map(|p| {
            let start = p.span().start;
            plots::parse(p.into_inner(), &columns, at(start)).map_err(|m| fail(start, m))
        })
        .collect::<Result<_, _>>()?;
    Ok(Sweep {
        file: path.to_owned(),
        system: base.join(raw.system.get_ref()),
        system_written: raw.system.into_inner(),
        robot: raw.robot.as_ref().map(|r| base.join(r.get_ref())),
        robot_written: raw.robot.map(Spanned::into_inner),
        set: raw.set,
        stop,
        seed: raw.seed,
        keep,
        dimensions,
        metrics,
        requirements,
        plots,
        text,
    })
}

/// Whether `name` is one of the columns every runs.csv has.
fn reserved(name: &str) -> bool {
    output::LEADING.contains(&name) || output::TRAILING.contains(&name)
}

/// The 1-based line of byte `offset` in `text`.
fn line_of(text: &str, offset: usize) -> usize {
    text[..offset.min(text.len())].bytes().filter(|&b| b == b'\n').count() + 1
}

type Failure = (Option<usize>, String);

fn dimension(d: RawDimension, at: Location) -> Result<Dimension, Failure> {
    let say = |m: &str| (None, m.to_owned());
    let target = match (d.variable, d.robot, d.experiment) {
        (Some(v), None, None) if v.contains('.') => Target::Variable(v),
        (Some(v), None, None) => {
            return Err(say(&format!("variable = {v:?}: expected component.variable")))
        }
        (None, Some(q), None) => Target::Robot(q),
        (None, None, Some(e)) if e.get_ref() == "stop" => Target::Stop,
        (None, None, Some(e)) => {
            return Err((
                Some(e.span().start),
                format!("experiment = {:?}: only \"stop\" can be swept", e.get_ref()),
            ))
        }
        _ => return Err(say("give exactly one of variable, robot or experiment")),
    };
    let name = d.name.unwrap_or_else(|| match &target {
        Target::Variable(v) => v.clone(),
        Target::Robot(q) => format!("robot.{q}"),
        Target::Stop => "stop".to_owned(),
    });
    let distributions = [
        d.uniform.map(|[a, b]| Distribution::Uniform(a, b)),
        d.normal.map(|[mean, sd]| Distribution::Normal { mean, sd }),
        d.log_uniform.map(|[a, b]| Distribution::LogUniform(a, b)),
    ];
    let mut given = distributions.into_iter().flatten();
    let values = match (d.values, given.next(), given.next()) {
        (Some(values), None, None) => {
            if d.samples.is_some() || d.latin {
                return Err(say("samples and latin belong to a random dimension, not to values"));
            }
            let offset = values.span().start;
            let list = (values.into_inner().into_iter())
                .map(|v| grid_value(v).map_err(|m| (Some(offset), format!("values: {m}"))))
                .collect::<Result<Vec<_>, _>>()?;
            if list.is_empty() {
                return Err((Some(offset), "values is empty".to_owned()));
            }
            Values::Grid(list)
        }
        (None, Some(distribution), None) => {
            check(distribution).map_err(|m| say(&m))?;
            let samples = d
                .samples
                .filter(|&n| n > 0)
                .ok_or_else(|| say("a random dimension needs samples = N (N > 0)"))?;
            Values::Random { distribution, samples, latin: d.latin }
        }
        _ => return Err(say("give exactly one of values, uniform, normal or log_uniform")),
    };
    Ok(Dimension { name, target, values, zip: d.zip, at })
}

fn check(d: Distribution) -> Result<(), String> {
    let finite = |x: f64| x.is_finite();
    match d {
        Distribution::Uniform(a, b) if finite(a) && finite(b) && a < b => Ok(()),
        Distribution::Uniform(a, b) => {
            Err(format!("uniform = [{a}, {b}]: expected finite low < high"))
        }
        Distribution::Normal { mean, sd } if finite(mean) && finite(sd) && sd > 0.0 => Ok(()),
        Distribution::Normal { mean, sd } => {
            Err(format!("normal = [{mean}, {sd}]: expected a finite mean and sd > 0"))
        }
        Distribution::LogUniform(a, b) if finite(b) && a > 0.0 && a < b => Ok(()),
        Distribution::LogUniform(a, b) => {
            Err(format!("log_uniform = [{a}, {b}]: expected 0 < low < high, finite"))
        }
    }
}

fn grid_value(v: toml::Value) -> Result<Value, String> {
    match v {
        toml::Value::Float(x) => Ok(Value::Real(x)),
        toml::Value::Integer(n) => Ok(Value::Integer(n)),
        toml::Value::Boolean(b) => Ok(Value::Boolean(b)),
        toml::Value::String(s) => Ok(Value::String(s)),
        other => Err(format!("{other} is not a number, a Boolean or a string")),
    }
}

fn metric(m: RawMetric, at: Location) -> Result<Metric, String> {
    let reference = match &m.reference {
        None => Vec::new(),
        Some(toml::Value::String(s)) => vec![s.clone()],
        Some(toml::Value::Array(a)) => (a.iter())
            .map(|v| v.as_str().map(str::to_owned).ok_or("reference: expected variable names"))
            .collect::<Result<_, _>>()?,
        Some(_) => return Err("reference: expected a variable name or a list of them".to_owned()),
    };
    let kinds = [
        m.final_value.map(MetricKind::Final),
        m.max.map(MetricKind::Max),
        m.min.map(MetricKind::Min),
        m.peak.map(MetricKind::Peak),
        m.rms_diff.map(|[a, b]| MetricKind::RmsDiff(a, b)),
        m.max_diff.map(|[a, b]| MetricKind::MaxDiff(a, b)),
        m.holds.map(MetricKind::Holds),
        m.end_error.map(|[x, y]| MetricKind::EndError([x, y], [String::new(), String::new()])),
        m.heading_error.map(|p| MetricKind::HeadingError(p, String::new())),
        m.ramp_response.map(|r| {
            MetricKind::RampResponse(Ramp {
                speed: r.speed,
                reference: r.reference,
                acceleration: r.acceleration,
                error: r.error,
                band: r.band.unwrap_or(Specification::default().alpha),
            })
        }),
    ];
    let mut given = kinds.into_iter().flatten();
    let kind = match (given.next(), given.next()) {
        (Some(k), None) => k,
        _ => return Err("give exactly one of final, max, min, peak, rms_diff, max_diff, holds, end_error, heading_error, ramp_response".to_owned()),
    };
    let kind = match (kind, reference.as_slice()) {
        (MetricKind::EndError(p, _), [x, y]) => MetricKind::EndError(p, [x.clone(), y.clone()]),
        (MetricKind::EndError(..), _) => {
            return Err("end_error needs reference = [x_ref, y_ref]".to_owned())
        }
        (MetricKind::HeadingError(p, _), [r]) => MetricKind::HeadingError(p, r.clone()),
        (MetricKind::HeadingError(..), _) => {
            return Err("heading_error needs reference = \"psi_ref\"".to_owned())
        }
        (_, [_, ..]) => return Err("reference belongs to end_error and heading_error".to_owned()),
        (k, []) => k,
    };
    if let MetricKind::Holds(c) = &kind {
        Condition::parse(c).map_err(|e| format!("holds = {c:?}: {e}"))?;
    }
    if let MetricKind::RampResponse(Ramp { band, .. }) = &kind {
        if !(*band > 0.0 && *band < 1.0) {
            return Err(format!("ramp_response: band = {band}: expected a fraction in (0, 1)"));
        }
    }
    Ok(Metric { name: m.name, kind, at })
}
