//! The TOML form of a system (DESIGN section 6), read into [`System`].
//!
//! ```toml
//! robot = "../robots/design.toml"   # optional: the shared parameter set
//! allow_differing = ["transmission.n"]
//!
//! [experiment]
//! start = 0.0
//! stop = 25.0
//! step = 0.001                  # macro step \[s\]
//! algorithm = "gauss-seidel"    # or "jacobi"; threads = N for Jacobi
//!
//! [components.motor_L]
//! fmu = "../target/fmus/BldcMotor.fmu"   # relative to this file
//! every = 1                     # optional: step every N macro steps
//! parameters = { R_a = 0.055 }
//! inputs = { V_a = 24.0 }       # start values of inputs
//!
//! connections = [
//!   "ctrl_L.V_a -> motor_L.V_a",
//!   { from = "gear_L.tau_w", to = "body.tau_L", factor = 1.0, offset = 0.0 },
//! ]
//!
//! [recording]
//! variables = ["body.x"]        # default: every output
//! every = 10
//!
//! [[plots]]
//! file = "path.svg"
//! title = "The robot's path"    # default: the file's name ("Path")
//! x = "body.x"                  # default: time
//! y = ["body.y"]
//!
//! [[plots]]                     # one x per y: several paths in one plot
//! file = "paths.svg"
//! x = ["traj.x", "body.x"]
//! y = ["traj.y", "body.y"]
//! equal_scale = true            # one metre as long on both axes
//! ```
//!
//! `robot` names the system's shared parameter set ([`crate::shared`]),
//! relative to this file: a TOML file of named values (dotted paths of
//! nested tables) that become the start values of every component
//! parameter of the same name, below the component's own `parameters` and
//! below `--set`. Only this key is called `robot`; to the engine it is a
//! shared parameter set. `allow_differing` lists the names of that set the
//! components may deliberately hold different values for (validation
//! refuses any other disagreement, see [`crate::validate`]).
//!
//! In `parameters` and `inputs`, nested tables flatten to dotted names:
//! `parameters = { transmission.omega_t = 0.3 }` (a dotted key) sets the
//! variable `transmission.omega_t`, as `{ "transmission.omega_t" = 0.3 }`
//! does.
//!
//! `connections` may stand at the top, before any table, or, as in the
//! example above, after a component's table (where TOML puts it inside
//! that table); both are the system's connections. Unknown keys are errors.
mod raw;

use crate::shared::{self, line_of, Leaf};
use crate::system::*;
use raw::{RawConnection, RawSystem, RawX};
use std::path::Path;
use toml::Spanned;

/// Reads the TOML system at `path`.
pub fn read(path: &Path) -> Result<System, SystemError> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| SystemError::new(format!("{}: {e}", path.display())))?;
    parse(&text, path)
}

/// Parses `text`, the TOML system written at `path`.
pub fn parse(text: &str, path: &Path) -> Result<System, SystemError> {
    if text.trim().is_empty() {
        return Err(SystemError::new(format!(
            "{}: the file is empty (a system needs at least one [components.NAME] with its fmu)",
            path.display()
        )));
    }
    let raw: RawSystem = toml::from_str(text).map_err(|e| {
        let line = e.span().map_or(0, |s| line_of(text, s.start));
        let message = e.message().to_owned();
        SystemError::at(&Location { file: path.to_owned(), line }, message)
    })?;
    let at = |span: std::ops::Range<usize>| Location {
        file: path.to_owned(),
        line: line_of(text, span.start),
    };
    let dir = path.parent().unwrap_or(Path::new("."));

    let e = raw.experiment;
    let default = Experiment::default();
    let algorithm = match e.algorithm {
        None => default.algorithm,
        Some(a) => a.get_ref().parse().map_err(|m: String| SystemError::at(&at(a.span()), m))?,
    };
    let mut experiment_origins = Vec::new();
    let mut value = |key: &'static str, v: Option<Spanned<f64>>, default: f64| match v {
        None => default,
        Some(v) => {
            experiment_origins.push((key, at(v.span())));
            v.into_inner()
        }
    };
    let (start, stop, step, tolerance) = (
        value("start", e.start, default.start),
        value("stop", e.stop, default.stop),
        value("step", e.step, default.step),
        value("tolerance", e.tolerance, default.tolerance),
    );
    let mut count = |key: &'static str, v: Option<Spanned<usize>>, default: usize| match v {
        None => default,
        Some(v) => {
            experiment_origins.push((key, at(v.span())));
            v.into_inner()
        }
    };
    let experiment = Experiment {
        start,
        stop,
        step,
        algorithm,
        threads: count("threads", e.threads, default.threads),
        tolerance,
        max_iterations: count("max_iterations", e.max_iterations, default.max_iterations),
    };

    let mut components = Vec::new();
    let mut raw_connections = raw.connections;
    for (name, spanned) in raw.components {
        let location = at(spanned.span());
        let c = spanned.into_inner();
        let every = match c.every {
            None => 1,
            Some(n) => positive(&n, &at(n.span()), "every")?,
        };
        let mut settings = Vec::new();
        for (table, kind) in
            [(c.parameters, SettingKind::Parameter), (c.inputs, SettingKind::Input)]
        {
            for (variable, leaf, span) in table.flatten() {
                let location = at(span);
                settings.push(Setting {
                    value: value_of(leaf, &location, &variable)?,
                    variable,
                    kind,
                    at: location,
                });
            }
        }
        raw_connections.extend(c.connections);
        components.push(Component { name, fmu: dir.join(c.fmu), every, settings, at: location });
    }
    // In the order they are written.
    components.sort_by_key(|c| c.at.line);

    let connections = raw_connections
        .into_iter()
        .map(|spanned| connection(spanned.get_ref(), at(spanned.span())))
        .collect::<Result<_, _>>()?;

    let recording = Recording {
        variables: raw
            .recording
            .variables
            .map(|vars| {
                vars.into_iter()
                    .map(|v| {
                        let location = at(v.span());
                        endpoint(v.get_ref(), &location).map(|e| (e, location))
                    })
                    .collect::<Result<_, _>>()
            })
            .transpose()?,
        every: match raw.recording.every {
            None => 1,
            Some(n) => positive(&n, &at(n.span()), "recording.every")?,
        },
    };

    let plots = raw
        .plots
        .into_iter()
        .map(|spanned| {
            let location = at(spanned.span());
            let p = spanned.into_inner();
            let x = match p.x {
                None => Vec::new(),
                Some(RawX::One(x)) => vec![x],
                Some(RawX::PerY(x)) if x.len() == p.y.len() => x,
                Some(RawX::PerY(x)) => {
                    return Err(SystemError::at(
                        &location,
                        format!(
                            "plot {}: x lists {} variables for {} y; give one x, or one per y",
                            p.file,
                            x.len(),
                            p.y.len()
                        ),
                    ))
                }
            };
            Ok(Plot {
                file: p.file.into(),
                title: p.title,
                x: x.iter().map(|x| endpoint(x, &location)).collect::<Result<_, _>>()?,
                y: p.y.iter().map(|y| endpoint(y, &location)).collect::<Result<_, _>>()?,
                equal_scale: p.equal_scale,
                at: location,
            })
        })
        .collect::<Result<_, SystemError>>()?;

    let shared = raw.robot.map(|r| shared::read(&dir.join(r))).transpose()?;
    Ok(System {
        source: path.to_owned(),
        components,
        connections,
        experiment,
        recording,
        plots,
        shared,
        allow_differing: raw.allow_differing,
        experiment_origins,
    })
}

fn positive(n: &Spanned<i64>, at: &Location, key: &str) -> Result<u64, SystemError> {
    u64::try_from(*n.get_ref()).ok().filter(|&v| v > 0).ok_or_else(|| {
        SystemError::at(at, format!("{key} = {} must be a positive integer", n.get_ref()))
    })
}

fn endpoint(text: &str, at: &Location) -> Result<Endpoint, SystemError> {
    Endpoint::parse(text).ok_or_else(|| {
        SystemError::at(at, format!("'{text}' is not of the form component.variable"))
    })
}

fn connection(raw: &RawConnection, at: Location) -> Result<Connection, SystemError> {
    let (from, to, factor, offset, convert) = match raw {
        RawConnection::Arrow(text) => {
            let (from, to) = text.split_once("->").ok_or_else(|| {
                SystemError::at(
                    &at,
                    format!("connection '{text}' is not of the form \"a.x -> b.u\""),
                )
            })?;
            (from, to, None, None, None)
        }
        RawConnection::Table(t) => (t.from.as_str(), t.to.as_str(), t.factor, t.offset, t.convert),
    };
    Ok(Connection {
        from: endpoint(from, &at)?,
        to: endpoint(to, &at)?,
        factor: factor.unwrap_or(1.0),
        offset: offset.unwrap_or(0.0),
        convert: convert.unwrap_or(false),
        at,
    })
}

fn value_of(leaf: Leaf, at: &Location, variable: &str) -> Result<Value, SystemError> {
    Ok(match leaf {
        Leaf::Float(f) => Value::Real(f),
        Leaf::Integer(i) => Value::Integer(i),
        Leaf::Boolean(b) => Value::Boolean(b),
        Leaf::String(s) => Value::String(s),
        Leaf::Other(what) => {
            return Err(SystemError::at(
                at,
                format!("'{variable}' is {what}: a value must be a number, a Boolean or a string"),
            ))
        }
    })
}

/// Parses the value of a `--set comp.var=value`: a Boolean, an integer, a
/// number, or else a string.
pub fn parse_value(text: &str) -> Value {
    match text.trim() {
        "true" => Value::Boolean(true),
        "false" => Value::Boolean(false),
        t => t
            .parse::<i64>()
            .map(Value::Integer)
            .or_else(|_| t.parse::<f64>().map(Value::Real))
            .unwrap_or_else(|_| Value::String(t.to_owned())),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const TEXT: &str = r#"[experiment]
stop = 2
step = 0.5
algorithm = "jacobi"

[components.b]
fmu = "units/B.fmu"
parameters = { k = 3, on = true }

[components.a]
fmu = "/abs/A.fmu"
every = 2
inputs = { u = 1.5 }

connections = [
  "a.y -> b.u",
  { from = "b.y", to = "a.u", factor = 2.0, offset = -1.0 },
]

[recording]
variables = ["a.y"]
every = 2

[[plots]]
file = "p.svg"
y = ["b.y"]
"#;

    #[test]
    fn the_design_example_form_reads_into_the_system_model() {
        let s = parse(TEXT, Path::new("/sys/s.toml")).unwrap();
        assert_eq!(
            (s.experiment.stop, s.experiment.step, s.experiment.algorithm),
            (2.0, 0.5, Algorithm::Jacobi)
        );
        // Components in the order written, FMU paths against the file's directory.
        let names: Vec<&str> = s.components.iter().map(|c| c.name.as_str()).collect();
        assert_eq!(names, ["b", "a"]);
        assert_eq!(s.components[0].fmu, Path::new("/sys/units/B.fmu"));
        assert_eq!(s.components[1].fmu, Path::new("/abs/A.fmu"));
        assert_eq!(s.components[1].every, 2);
        let k = &s.components[0].settings[0];
        assert_eq!(
            (k.variable.as_str(), &k.value, k.kind, k.at.line),
            ("k", &Value::Integer(3), SettingKind::Parameter, 8)
        );
        assert_eq!(s.components[1].settings[0].kind, SettingKind::Input);
        // The connections written after [components.a] are the system's.
        assert_eq!(s.connections.len(), 2);
        assert_eq!(
            (s.connections[1].factor, s.connections[1].offset, s.connections[1].at.line),
            (2.0, -1.0, 17)
        );
        assert_eq!(s.connections[0].to, Endpoint::parse("b.u").unwrap());
        assert_eq!(s.recording.every, 2);
        assert_eq!(s.plots[0].y, [Endpoint::parse("b.y").unwrap()]);
    }

    #[test]
    fn malformed_entries_are_named_with_their_line() {
        let bad = TEXT.replace("\"a.y -> b.u\"", "\"a.y => b.u\"");
        let e = parse(&bad, Path::new("s.toml")).unwrap_err();
        assert_eq!(
            e.to_string(),
            "s.toml:16: connection 'a.y => b.u' is not of the form \"a.x -> b.u\""
        );
        let e = parse(&TEXT.replace("every = 2\ninputs", "every = 0\ninputs"), Path::new("s.toml"))
            .unwrap_err();
        assert_eq!(e.to_string(), "s.toml:12: every = 0 must be a positive integer");
        let e = parse(&TEXT.replace("stop = 2", "stopp = 2"), Path::new("s.toml")).unwrap_err();
        assert!(e.to_string().starts_with("s.toml:2: unknown field `stopp`"), "{e}");
    }

    #[test]
    fn a_connection_table_is_as_strict_as_every_other_table() {
        let table = r#"{ from = "b.y", to = "a.u", factor = 2.0, offset = -1.0 }"#;
        let parse_with = |t: &str| parse(&TEXT.replace(table, t), Path::new("s.toml"));
        let e = parse_with(r#"{ from = "b.y", to = "a.u", factr = 2 }"#).unwrap_err();
        assert_eq!(
            e.to_string(),
            "s.toml:17: unknown field `factr`, expected one of `from`, `to`, `factor`, `offset`, `convert`"
        );
        let e = parse_with(r#"{ from = "b.y", to = "a.u", factor = "2" }"#).unwrap_err();
        assert_eq!(e.to_string(), "s.toml:17: invalid type: string \"2\", expected f64");
        let e = parse_with(r#"{ from = "b.y" }"#).unwrap_err();
        assert_eq!(e.to_string(), "s.toml:17: missing field `to`");
        let e = parse_with("3").unwrap_err();
        assert!(
            e.to_string().starts_with(
                "s.toml:17: invalid type: integer `3`, expected a connection: \"a.y -> b.u\" or {"
            ),
            "{e}"
        );
        // An integer factor is a number like any other.
        let s = parse_with(r#"{ from = "b.y", to = "a.u", factor = 2 }"#).unwrap();
        assert_eq!(s.connections[1].factor, 2.0);
    }

    #[test]
    fn experiment_settings_remember_their_lines_and_an_empty_file_is_named() {
        let s = parse(TEXT, Path::new("s.toml")).unwrap();
        assert_eq!(s.experiment_at("step"), Location { file: "s.toml".into(), line: 3 });
        // Not written: the file, without a line.
        assert_eq!(s.experiment_at("tolerance"), Location { file: "s.toml".into(), line: 0 });
        let e = parse(" \n", Path::new("s.toml")).unwrap_err();
        assert!(e.to_string().starts_with("s.toml: the file is empty"), "{e}");
    }

    #[test]
    fn a_plot_takes_one_x_per_y_or_names_the_mismatch() {
        let paths = "[[plots]]\nfile = \"q.svg\"\nx = [\"a.y\", \"b.y\"]\ny = [\"b.y\", \"a.y\"]\nequal_scale = true\n";
        let s = parse(&format!("{TEXT}{paths}"), Path::new("s.toml")).unwrap();
        let p = &s.plots[1];
        assert!(p.equal_scale && !s.plots[0].equal_scale);
        assert_eq!(p.x_of(1), Some(&Endpoint::parse("b.y").unwrap()));
        assert_eq!(s.plots[0].x_of(0), None);
        let three = paths.replace("y = [\"b.y\", \"a.y\"]", "y = [\"b.y\", \"a.y\", \"a.y\"]");
        let e = parse(&format!("{TEXT}{three}"), Path::new("s.toml")).unwrap_err();
        assert_eq!(
            e.to_string(),
            "s.toml:27: plot q.svg: x lists 2 variables for 3 y; give one x, or one per y"
        );
    }

    #[test]
    fn command_line_values_are_typed() {
        assert_eq!(parse_value("true"), Value::Boolean(true));
        assert_eq!(parse_value("3"), Value::Integer(3));
        assert_eq!(parse_value("2.5e-3"), Value::Real(2.5e-3));
        assert_eq!(parse_value("left"), Value::String("left".into()));
    }
}
