//! The metrics a sweep declares, computed while a run goes by an
//! [`Observer`] of streaming accumulators (no row is kept), at the rows the
//! system records (its `[recording] every`), and the conditions of `holds`
//! metrics and of requirements.
//!
//! - `final`: the value at the last row; `max`, `min`, `peak` (largest
//!   |x|): the value and its time (a second column `NAME.t`), the first
//!   time it is reached;
//! - `rms_diff`: the root mean square of `a - b` over the rows; `max_diff`:
//!   the largest |a - b| and its time;
//! - `holds`: the time a condition `variable OP number` holds, each
//!   interval between rows counted when it holds at the interval's start;
//! - `end_error`: the distance of `(x, y)` from `(x_ref, y_ref)` at the
//!   last row; `heading_error`: |psi - psi_ref| wrapped into [0, pi] there;
//! - `ramp_response`: the speed loop's figures on the first acceleration
//!   ramp (thesis ch. 7.3-7.4, `agv_models::loop_design::measured`): the
//!   error during it, the overshoot and the settling time after it. The
//!   one accumulator that keeps rows (its four variables'), since the ramp's
//!   end, and so the window, is known only once it has passed.
//!
//! NaN values (a unit that ended the run early) are skipped.
use agv_models::loop_design::measured;
use agvsim_engine::execution::RunReport;
use agvsim_engine::observer::Observer;
use agvsim_engine::system::Location;

#[derive(Debug, Clone)]
pub struct Metric {
    pub name: String,
    pub kind: MetricKind,
    pub at: Location,
}

#[derive(Debug, Clone, PartialEq)]
pub enum MetricKind {
    Final(String),
    Max(String),
    Min(String),
    Peak(String),
    RmsDiff(String, String),
    MaxDiff(String, String),
    /// The condition's text, `variable OP number`.
    Holds(String),
    /// The position and the reference position.
    EndError([String; 2], [String; 2]),
    /// The heading and the reference heading \[rad\].
    HeadingError(String, String),
    RampResponse(Ramp),
}

/// The variables of a `ramp_response` metric and its settling band.
#[derive(Debug, Clone, PartialEq)]
pub struct Ramp {
    /// The speed, its reference and the acceleration whose sign marks the ramp.
    pub speed: String,
    pub reference: String,
    pub acceleration: String,
    /// The error read during the ramp (`reference − speed` if none).
    pub error: Option<String>,
    /// The settling band `α` \[1\] of the reference.
    pub band: f64,
}

/// The columns of a `ramp_response` metric after its name.
const RAMP_COLUMNS: [&str; 3] = ["error", "overshoot_pct", "settling"];

impl Metric {
    /// Its columns in runs.csv: the name, and `NAME.t` for the kinds that
    /// say when.
    pub fn columns(&self) -> Vec<String> {
        match self.kind {
            MetricKind::Max(_)
            | MetricKind::Min(_)
            | MetricKind::Peak(_)
            | MetricKind::MaxDiff(..) => {
                vec![self.name.clone(), format!("{}.t", self.name)]
            }
            MetricKind::RampResponse(_) => {
                RAMP_COLUMNS.iter().map(|c| format!("{}.{c}", self.name)).collect()
            }
            _ => vec![self.name.clone()],
        }
    }

    /// The variables it reads.
    fn variables(&self) -> Vec<&str> {
        match &self.kind {
            MetricKind::Final(v)
            | MetricKind::Max(v)
            | MetricKind::Min(v)
            | MetricKind::Peak(v) => {
                vec![v]
            }
            MetricKind::RmsDiff(a, b)
            | MetricKind::MaxDiff(a, b)
            | MetricKind::HeadingError(a, b) => {
                vec![a, b]
            }
            // Parsed when the sweep was read: the name is before the operator.
            MetricKind::Holds(c) => vec![c.split(['<', '>']).next().unwrap_or_default().trim()],
            MetricKind::EndError([x, y], [xr, yr]) => vec![x, y, xr, yr],
            MetricKind::RampResponse(r) => {
                let mut v = vec![r.speed.as_str(), &r.reference, &r.acceleration];
                v.extend(r.error.as_deref());
                v
            }
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Op {
    Less,
    LessEqual,
    Greater,
    GreaterEqual,
}

/// `OP number`, the right side of `name OP number`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Condition {
    pub op: Op,
    pub threshold: f64,
}

impl Condition {
    /// `name OP number` (OP: `<`, `<=`, `>`, `>=`) into the name and the
    /// condition.
    pub fn parse(text: &str) -> Result<(String, Self), String> {
        let expected = "expected `name OP number` with OP one of <, <=, >, >=";
        let at = text.find(['<', '>']).ok_or(expected)?;
        let (name, rest) = text.split_at(at);
        let (op, number) = match rest.as_bytes() {
            [b'<', b'=', ..] => (Op::LessEqual, &rest[2..]),
            [b'>', b'=', ..] => (Op::GreaterEqual, &rest[2..]),
            [b'<', ..] => (Op::Less, &rest[1..]),
            _ => (Op::Greater, &rest[1..]),
        };
        let name = name.trim();
        let threshold: f64 = number.trim().parse().map_err(|_| expected)?;
        if name.is_empty() || name.contains(char::is_whitespace) || !threshold.is_finite() {
            return Err(expected.to_owned());
        }
        Ok((name.to_owned(), Self { op, threshold }))
    }

    /// Whether `x` meets it (NaN never does).
    pub fn holds(&self, x: f64) -> bool {
        match self.op {
            Op::Less => x < self.threshold,
            Op::LessEqual => x <= self.threshold,
            Op::Greater => x > self.threshold,
            Op::GreaterEqual => x >= self.threshold,
        }
    }
}

/// One metric's running state; the columns are positions in a row.
#[derive(Debug, Clone)]
enum Accumulator {
    Final {
        column: usize,
        value: f64,
    },
    /// max of `sign * x` (min: sign -1; peak: |x|).
    Extreme {
        column: usize,
        sign: f64,
        abs: bool,
        value: f64,
        time: f64,
    },
    RmsDiff {
        a: usize,
        b: usize,
        sum: f64,
        n: u64,
    },
    MaxDiff {
        a: usize,
        b: usize,
        value: f64,
        time: f64,
    },
    Holds {
        column: usize,
        condition: Condition,
        total: f64,
        previous: Option<(f64, bool)>,
    },
    EndError {
        columns: [usize; 4],
        value: f64,
    },
    HeadingError {
        a: usize,
        b: usize,
        value: f64,
    },
    /// The columns of the speed, the reference, the acceleration and the
    /// error (the reference's again, with `subtract`, if the error is
    /// `reference − speed`), and the rows `[t, a, e, w, w_ref]` so far.
    Ramp {
        columns: [usize; 4],
        subtract: bool,
        band: f64,
        rows: Vec<[f64; 5]>,
    },
}

/// The metrics of one run, fed by the run's rows.
pub struct MetricObserver {
    accumulators: Vec<Accumulator>,
}

impl MetricObserver {
    /// The accumulators of `metrics` over rows of the columns `names`
    /// (the plan's recorded variables); the error names a metric's
    /// variable that is not recorded, where the metric was written.
    pub fn new(metrics: &[Metric], names: &[String]) -> Result<Self, String> {
        let mut accumulators = Vec::new();
        for m in metrics {
            let mut columns = Vec::new();
            for v in m.variables() {
                let column = names.iter().position(|n| n == v).ok_or_else(|| {
                    format!(
                        "{}: metric '{}': '{v}' is not a recorded variable of the system",
                        m.at, m.name
                    )
                })?;
                columns.push(column);
            }
            let extreme = |sign, abs| Accumulator::Extreme {
                column: columns[0],
                sign,
                abs,
                value: f64::NEG_INFINITY,
                time: f64::NAN,
            };
            accumulators.push(match &m.kind {
                MetricKind::Final(_) => Accumulator::Final { column: columns[0], value: f64::NAN },
                MetricKind::Max(_) => extreme(1.0, false),
                MetricKind::Min(_) => extreme(-1.0, false),
                MetricKind::Peak(_) => extreme(1.0, true),
                MetricKind::RmsDiff(..) => {
                    Accumulator::RmsDiff { a: columns[0], b: columns[1], sum: 0.0, n: 0 }
                }
                MetricKind::MaxDiff(..) => Accumulator::MaxDiff {
                    a: columns[0],
                    b: columns[1],
                    value: f64::NEG_INFINITY,
                    time: f64::NAN,
                },
                MetricKind::Holds(text) => Accumulator::Holds {
                    column: columns[0],
                    condition: Condition::parse(text)?.1,
                    total: 0.0,
                    previous: None,
                },
                MetricKind::EndError(..) => Accumulator::EndError {
                    columns: [columns[0], columns[1], columns[2], columns[3]],
                    value: f64::NAN,
                },
                MetricKind::HeadingError(..) => {
                    Accumulator::HeadingError { a: columns[0], b: columns[1], value: f64::NAN }
                }
                MetricKind::RampResponse(r) => Accumulator::Ramp {
                    columns: [
                        columns[0],
                        columns[1],
                        columns[2],
                        *columns.get(3).unwrap_or(&columns[1]),
                    ],
                    subtract: r.error.is_none(),
                    band: r.band,
                    rows: Vec::new(),
                },
            });
        }
        Ok(Self { accumulators })
    }

    /// The values, in the order of the metrics' columns (NaN where a
    /// metric saw no value).
    pub fn values(&self) -> Vec<f64> {
        let mut out = Vec::new();
        for a in &self.accumulators {
            match a {
                Accumulator::Final { value, .. }
                | Accumulator::EndError { value, .. }
                | Accumulator::HeadingError { value, .. } => out.push(*value),
                Accumulator::Extreme { sign, abs, value, time, .. } => {
                    let v = if value.is_finite() {
                        value * if *abs { 1.0 } else { *sign }
                    } else {
                        f64::NAN
                    };
                    out.extend([v, *time]);
                }
                Accumulator::MaxDiff { value, time, .. } => {
                    out.extend([if value.is_finite() { *value } else { f64::NAN }, *time]);
                }
                Accumulator::RmsDiff { sum, n, .. } => {
                    out.push(if *n == 0 { f64::NAN } else { (sum / *n as f64).sqrt() });
                }
                Accumulator::Holds { total, .. } => out.push(*total),
                Accumulator::Ramp { band, rows, .. } => {
                    let column = |k: usize| rows.iter().map(|r| r[k]).collect::<Vec<f64>>();
                    let (t, a, e, w, r) = (column(0), column(1), column(2), column(3), column(4));
                    out.extend(match measured::ramp_figures(&t, &a, &e, &w, &r, *band) {
                        Some(f) => [f.error, f.overshoot_pct, f.settling],
                        None => [f64::NAN; 3],
                    });
                }
            }
        }
        out
    }
}

impl Observer for MetricObserver {
    fn row(&mut self, t: f64, values: &[f64], _texts: &[String]) -> Result<(), String> {
        for a in &mut self.accumulators {
            match a {
                Accumulator::Final { column, value } => {
                    if !values[*column].is_nan() {
                        *value = values[*column];
                    }
                }
                Accumulator::Extreme { column, sign, abs, value, time } => {
                    let x = values[*column];
                    let x = if *abs { x.abs() } else { *sign * x };
                    if x > *value {
                        (*value, *time) = (x, t);
                    }
                }
                Accumulator::RmsDiff { a, b, sum, n } => {
                    let d = values[*a] - values[*b];
                    if !d.is_nan() {
                        *sum += d * d;
                        *n += 1;
                    }
                }
                Accumulator::MaxDiff { a, b, value, time } => {
                    let d = (values[*a] - values[*b]).abs();
                    if d > *value {
                        (*value, *time) = (d, t);
                    }
                }
                Accumulator::Holds { column, condition, total, previous } => {
                    if let Some((t0, true)) = *previous {
                        *total += t - t0;
                    }
                    *previous = Some((t, condition.holds(values[*column])));
                }
                Accumulator::EndError { columns: [x, y, xr, yr], value } => {
                    let d = (values[*x] - values[*xr]).hypot(values[*y] - values[*yr]);
                    if !d.is_nan() {
                        *value = d;
                    }
                }
                Accumulator::HeadingError { a, b, value } => {
                    let d = (values[*a] - values[*b]).rem_euclid(std::f64::consts::TAU);
                    if !d.is_nan() {
                        *value = d.min(std::f64::consts::TAU - d);
                    }
                }
                Accumulator::Ramp { columns: [w, r, a, e], subtract, rows, .. } => {
                    let e = if *subtract { values[*r] - values[*w] } else { values[*e] };
                    let row = [t, values[*a], e, values[*w], values[*r]];
                    if row.iter().all(|x| !x.is_nan()) {
                        rows.push(row);
                    }
                }
            }
        }
        Ok(())
    }

    fn finish(&mut self, _report: &RunReport) -> Result<(), String> {
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn metric(name: &str, kind: MetricKind) -> Metric {
        Metric { name: name.to_owned(), kind, at: Location { file: "s.toml".into(), line: 1 } }
    }

    #[test]
    fn each_kind_accumulates_what_it_says_over_the_rows() {
        let s = |v: &str| v.to_owned();
        let metrics = [
            metric("peak", MetricKind::Peak(s("a"))),
            metric("max", MetricKind::Max(s("a"))),
            metric("rms", MetricKind::RmsDiff(s("a"), s("b"))),
            metric("maxd", MetricKind::MaxDiff(s("a"), s("b"))),
            metric("end", MetricKind::EndError([s("a"), s("b")], [s("x"), s("y")])),
            metric("psi", MetricKind::HeadingError(s("a"), s("b"))),
        ];
        let names = [s("a"), s("b"), s("x"), s("y")];
        let mut m = MetricObserver::new(&metrics, &names).unwrap();
        // a: 1, -3, 2, NaN; b: 0, 1, 2, 0.5 (the NaN row is skipped).
        let rows = [
            [1.0, 0.0, 0.0, 0.0],
            [-3.0, 1.0, 0.0, 0.0],
            [2.0, 2.0, 0.0, 0.0],
            [f64::NAN, 0.5, 0.0, 0.0],
        ];
        for (i, r) in rows.iter().enumerate() {
            m.row(i as f64 * 0.5, r, &[]).unwrap();
        }
        let v = m.values();
        let rms = ((1.0 + 16.0 + 0.0) / 3.0f64).sqrt();
        // The last row's a is NaN: the end and heading metrics keep the row before (a = 2, b = 2).
        let expected = [3.0, 0.5, 2.0, 1.0, rms, 4.0, 0.5, 8f64.sqrt(), 0.0];
        assert_eq!(v.len(), expected.len());
        for (got, want) in v.iter().zip(expected) {
            assert!((got - want).abs() < 1e-12, "{v:?}");
        }
        // Headings 3 rad apart and -3 rad apart are 2 pi - 3 = 0.283 apart round the circle.
        let mut h = MetricObserver::new(&metrics[5..], &names).unwrap();
        h.row(0.0, &[3.0, -3.0, 0.0, 0.0], &[]).unwrap();
        assert!((h.values()[0] - (std::f64::consts::TAU - 6.0)).abs() < 1e-12);
        let unknown = MetricObserver::new(&[metric("f", MetricKind::Final(s("q")))], &names);
        assert_eq!(
            unknown.err().unwrap(),
            "s.toml:1: metric 'f': 'q' is not a recorded variable of the system"
        );
    }

    #[test]
    fn a_ramp_response_reads_its_window_and_takes_reference_minus_speed_without_an_error() {
        let s = |v: &str| v.to_owned();
        let ramp = |error: Option<&str>| {
            let r = Ramp {
                speed: s("w"),
                reference: s("r"),
                acceleration: s("a"),
                error: error.map(s),
                band: 0.02,
            };
            metric("ramp", MetricKind::RampResponse(r))
        };
        let names = [s("a"), s("w"), s("r"), s("e")];
        // Ramp to -10 until 0.2 s; past it by 1 at 0.3 s (10 %), within 2 % from 0.4 s.
        // `e` is 5 during the ramp, where r - w is at most 1.
        let rows = [
            [1.0, 0.0, 0.0, 5.0],
            [1.0, -4.0, -5.0, 5.0],
            [0.0, -9.0, -10.0, 0.0],
            [0.0, -11.0, -10.0, 0.0],
            [0.0, -10.1, -10.0, 0.0],
        ];
        for (error, expected) in [(None, [1.0, 10.0, 0.2]), (Some("e"), [5.0, 10.0, 0.2])] {
            let metrics = [ramp(error)];
            assert_eq!(metrics[0].columns(), ["ramp.error", "ramp.overshoot_pct", "ramp.settling"]);
            let mut m = MetricObserver::new(&metrics, &names).unwrap();
            for (i, r) in rows.iter().enumerate() {
                m.row(i as f64 * 0.1, r, &[]).unwrap();
            }
            let v = m.values();
            for (got, want) in v.iter().zip(expected) {
                assert!((got - want).abs() < 1e-12, "{error:?}: {v:?}");
            }
        }
    }

    #[test]
    fn conditions_parse_their_operator_and_number() {
        let (name, c) = Condition::parse("body.use_L >= 0.9").unwrap();
        assert_eq!((name.as_str(), c.op, c.threshold), ("body.use_L", Op::GreaterEqual, 0.9));
        let (_, c) = Condition::parse("x<-1e-3").unwrap();
        assert_eq!((c.op, c.threshold), (Op::Less, -1e-3));
        assert!(!c.holds(f64::NAN));
        for bad in ["x = 1", "x > y", "> 1", "a b > 1", "x > inf"] {
            assert!(Condition::parse(bad).is_err(), "{bad}");
        }
    }
}
