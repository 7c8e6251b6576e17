//! Reading a system description, TOML or SSP, into the one system model,
//! with the changes a caller asks for applied on top.
use crate::shared;
use crate::system::{Endpoint, Location, Setting, SettingKind, System, SystemError};
use crate::{ssp, system_toml};
use std::path::{Path, PathBuf};

/// What a caller changes in a system after reading it (the command line
/// of `agvsim`: `--stop`, `--step`, `--algorithm`, `--threads`, `--set`,
/// `--robot`).
#[derive(Debug, Default, Clone)]
pub struct Overrides {
    pub stop: Option<f64>,
    pub step: Option<f64>,
    pub algorithm: Option<String>,
    pub threads: Option<usize>,
    /// `component.variable=value`: a parameter or an input start value.
    pub set: Vec<String>,
    /// A shared parameter file ([`crate::shared`]) replacing the system's.
    pub robot: Option<PathBuf>,
}

/// Reads a system description and applies the overrides.
pub fn load(path: &Path, overrides: &Overrides) -> Result<System, SystemError> {
    // Both forms land in the one system model (DESIGN section 6).
    let mut system = if ssp::is_ssp(path) { ssp::read(path)? } else { system_toml::read(path)? };
    let e = &mut system.experiment;
    // What the options replace is theirs to answer for in messages.
    let origins = &mut system.experiment_origins;
    if let Some(stop) = overrides.stop {
        e.stop = stop;
        origins.push(("stop", Location::option("--stop")));
    }
    if let Some(step) = overrides.step {
        e.step = step;
        origins.push(("step", Location::option("--step")));
    }
    if let Some(a) = &overrides.algorithm {
        e.algorithm =
            a.parse().map_err(|m: String| SystemError::new(format!("--algorithm: {m}")))?;
    }
    if let Some(t) = overrides.threads {
        e.threads = t;
        origins.push(("threads", Location::option("--threads")));
    }
    if let Some(robot) = &overrides.robot {
        system.shared = Some(shared::read(robot)?);
    }
    for text in &overrides.set {
        let bad = || SystemError::new(format!("--set {text}: expected component.variable=value"));
        let (name, value) = text.split_once('=').ok_or_else(bad)?;
        let target = Endpoint::parse(name).ok_or_else(bad)?;
        let component =
            system.components.iter_mut().find(|c| c.name == target.component).ok_or_else(|| {
                SystemError::new(format!("--set {text}: unknown component '{}'", target.component))
            })?;
        component.settings.push(Setting {
            variable: target.variable,
            value: system_toml::parse_value(value),
            kind: SettingKind::ParameterOrInput,
            at: Location::command_line(),
        });
    }
    Ok(system)
}
