//! agvsim's own settings that SSP has no form for, kept in an SSD
//! `Annotation` of type [`TYPE`] that other tools skip:
//!
//! ```xml
//! <ssc:Annotation type="org.agvsim.system">
//!   <agvsim:Settings xmlns:agvsim="urn:agvsim:ssp" step="0.001"
//!       algorithm="gauss-seidel" threads="1" tolerance="1e-10" maxIterations="100">
//!     <agvsim:Component name="ctrl_L" every="50"/>
//!     <agvsim:Recording every="10" variables="listed">
//!       <agvsim:Variable name="body.x"/>
//!     </agvsim:Recording>
//!     <agvsim:Plot file="path.svg" title="Paths" equalScale="true">
//!       <agvsim:X name="traj.x"/>
//!       <agvsim:Y name="traj.y"/>
//!     </agvsim:Plot>
//!     <agvsim:Shared source="resources/design.ssv"/>
//!     <agvsim:AllowDiffering name="transmission.n"/>
//!   </agvsim:Settings>
//! </ssc:Annotation>
//! ```
//!
//! The macro step is here too: SSP 1.0's DefaultExperiment has only a
//! start and a stop time. `variables="all"` (the default) records every
//! output, as the TOML form without `recording.variables` does.
//! `Shared` names the `.ssv` that holds the system's shared parameter set
//! ([`crate::shared`]; see [`super::write`] for how it is bound), and each
//! `AllowDiffering` a name of it the components may hold different values
//! for.
use super::xml::Element;
use crate::system::*;
use std::path::Path;

/// The annotation type of agvsim's settings.
pub const TYPE: &str = "org.agvsim.system";
const NAMESPACE: &str = "urn:agvsim:ssp";

/// What the annotation sets.
#[derive(Debug, Default)]
pub struct Settings {
    pub step: Option<f64>,
    pub algorithm: Option<Algorithm>,
    pub threads: Option<usize>,
    pub tolerance: Option<f64>,
    pub max_iterations: Option<usize>,
    /// `every` of components by (flattened) name, with where it was written.
    pub every: Vec<(String, u64, Location)>,
    pub recording: Recording,
    pub plots: Vec<Plot>,
    /// The `.ssv` of the shared parameter set, and where it is named.
    pub shared: Option<(String, Location)>,
    pub allow_differing: Vec<String>,
    /// Where the `Settings` element is, if there is one.
    pub at: Option<Location>,
}

/// The settings in the `Annotations` of the SSD root, if any.
pub fn read(root: &Element, file: &Path) -> Result<Settings, SystemError> {
    let mut settings = Settings::default();
    let Some(annotation) =
        root.list("Annotations", "Annotation").find(|a| a.attribute("type") == Some(TYPE))
    else {
        return Ok(settings);
    };
    let at = |e: &Element| Location { file: file.to_owned(), line: e.line };
    let Some(s) = annotation.first("Settings") else {
        return Err(SystemError::at(&at(annotation), format!("annotation {TYPE} has no Settings")));
    };
    settings.at = Some(at(s));
    settings.step = number(s, "step", &at(s))?;
    settings.algorithm = s
        .attribute("algorithm")
        .map(|a| a.parse().map_err(|m: String| SystemError::at(&at(s), m)))
        .transpose()?;
    settings.threads = number(s, "threads", &at(s))?;
    settings.tolerance = number(s, "tolerance", &at(s))?;
    settings.max_iterations = number(s, "maxIterations", &at(s))?;
    if let Some(shared) = s.first("Shared") {
        let source = shared
            .attribute("source")
            .ok_or_else(|| SystemError::at(&at(shared), "Shared has no source"))?;
        settings.shared = Some((source.to_owned(), at(shared)));
    }
    for a in s.children_named("AllowDiffering") {
        settings.allow_differing.push(name(a, &at(a))?.to_owned());
    }
    for c in s.children_named("Component") {
        let every: u64 = number(c, "every", &at(c))?.unwrap_or(1);
        if every == 0 {
            return Err(SystemError::at(&at(c), "every = 0 must be a positive integer"));
        }
        settings.every.push((name(c, &at(c))?.to_owned(), every, at(c)));
    }
    if let Some(r) = s.first("Recording") {
        let every: u64 = number(r, "every", &at(r))?.unwrap_or(1);
        if every == 0 {
            return Err(SystemError::at(&at(r), "recording every = 0 must be a positive integer"));
        }
        let variables = match r.attribute("variables").unwrap_or("all") {
            "all" => None,
            "listed" => Some(
                r.children_named("Variable")
                    .map(|v| Ok((endpoint(name(v, &at(v))?, &at(v))?, at(v))))
                    .collect::<Result<_, SystemError>>()?,
            ),
            other => {
                return Err(SystemError::at(
                    &at(r),
                    format!("Recording variables = '{other}' (all or listed)"),
                ))
            }
        };
        settings.recording = Recording { variables, every };
    }
    for p in s.children_named("Plot") {
        let names = |tag: &str| -> Result<Vec<Endpoint>, SystemError> {
            p.children_named(tag).map(|v| endpoint(name(v, &at(v))?, &at(v))).collect()
        };
        let (x, y) = (names("X")?, names("Y")?);
        if x.len() > 1 && x.len() != y.len() {
            return Err(SystemError::at(
                &at(p),
                format!("plot: {} X for {} Y; give one X, or one per Y", x.len(), y.len()),
            ));
        }
        settings.plots.push(Plot {
            file: p
                .attribute("file")
                .ok_or_else(|| SystemError::at(&at(p), "Plot has no file"))?
                .into(),
            title: p.attribute("title").map(str::to_owned),
            x,
            y,
            equal_scale: p.attribute("equalScale") == Some("true"),
            at: at(p),
        });
    }
    Ok(settings)
}

fn name<'a>(e: &'a Element, at: &Location) -> Result<&'a str, SystemError> {
    e.attribute("name").ok_or_else(|| SystemError::at(at, format!("<{}> has no name", e.name)))
}

fn endpoint(text: &str, at: &Location) -> Result<Endpoint, SystemError> {
    Endpoint::parse(text).ok_or_else(|| {
        SystemError::at(at, format!("'{text}' is not of the form component.variable"))
    })
}

fn number<T: std::str::FromStr>(
    e: &Element,
    key: &str,
    at: &Location,
) -> Result<Option<T>, SystemError> {
    e.attribute(key)
        .map(|v| {
            v.trim().parse().map_err(|_| {
                SystemError::at(
                    at,
                    format!("{} {key} = '{v}' is not a valid number", e.local_name()),
                )
            })
        })
        .transpose()
}

/// The annotation of `system`'s settings, for writing; `shared` is the
/// `.ssv` of its shared parameter set.
pub fn annotation(system: &System, shared: Option<&str>) -> Element {
    let e = &system.experiment;
    let mut s = Element::new("agvsim:Settings")
        .with("xmlns:agvsim", NAMESPACE)
        .with("step", e.step)
        .with("algorithm", e.algorithm)
        .with("threads", e.threads)
        .with("tolerance", e.tolerance)
        .with("maxIterations", e.max_iterations);
    for c in system.components.iter().filter(|c| c.every != 1) {
        s = s.child(Element::new("agvsim:Component").with("name", &c.name).with("every", c.every));
    }
    let r = &system.recording;
    let mut recording = Element::new("agvsim:Recording").with("every", r.every);
    recording = match &r.variables {
        None => recording.with("variables", "all"),
        Some(vars) => vars.iter().fold(recording.with("variables", "listed"), |rec, (v, _)| {
            rec.child(Element::new("agvsim:Variable").with("name", v))
        }),
    };
    s = s.child(recording);
    for p in &system.plots {
        let mut plot = Element::new("agvsim:Plot").with("file", p.file.display());
        if let Some(title) = &p.title {
            plot = plot.with("title", title);
        }
        if p.equal_scale {
            plot = plot.with("equalScale", "true");
        }
        for x in &p.x {
            plot = plot.child(Element::new("agvsim:X").with("name", x));
        }
        for y in &p.y {
            plot = plot.child(Element::new("agvsim:Y").with("name", y));
        }
        s = s.child(plot);
    }
    if let Some(source) = shared {
        s = s.child(Element::new("agvsim:Shared").with("source", source));
    }
    for name in &system.allow_differing {
        s = s.child(Element::new("agvsim:AllowDiffering").with("name", name));
    }
    Element::new("ssc:Annotation").with("type", TYPE).child(s)
}
