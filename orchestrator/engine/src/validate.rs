//! Checks a [`System`] against the model descriptions of its FMUs before
//! anything runs, and resolves every name into a value reference: the
//! result, a [`Plan`], is what the execution runs. `check` and `run` both
//! plan, so what the run would refuse before its first step (a value the
//! FMU or FMI 2.0 rejects, a setting the masters cannot use) is refused
//! here.
//!
//! [`plan`] goes through the description in the order of its sections:
//! the experiment and the run's own settings (`run_settings`), the
//! components (their FMUs loaded), their start values (`start_values`),
//! the connections, then what is recorded. Each error names where it was
//! written (file and line, or the command-line option) and the variable.
mod run_settings;
mod start_values;

use crate::plan::{Link, Plan, PlannedComponent, VarRef};
use crate::system::*;
use fmi2::import::FmuArchive;
use fmi2::schema::{Causality, ScalarVariable, VariableType};
use run_settings::{check_once_per_process, check_plot_files, check_run_settings};
pub(crate) use start_values::is_parameter;
use start_values::{check_shared, overridden_starts, resolve_settings, unused_shared};

/// The relative tolerance to which the macro step must divide the
/// experiment's span, so the last step ends at the stop time for the FMUs:
/// theirs, [`fmi2::TIME_TOLERANCE`].
pub const STEP_DIVIDES_SPAN: f64 = fmi2::TIME_TOLERANCE;

/// Loads the FMUs of `system` and checks everything the run will rely on.
pub fn plan(system: &System) -> Result<Plan, SystemError> {
    let (steps, last_step) = check_experiment(system)?;
    check_run_settings(system)?;
    check_plot_files(system)?;
    // A shorter last step counts apart: the rates must divide the full ones.
    let mut components = load_components(system, steps - u64::from(last_step.is_some()))?;
    check_once_per_process(system, &components)?;
    if let Some(last) = last_step {
        check_variable_steps(system, &components, last)?;
    }
    let lookup = Lookup { system, components: &components };
    let (settings, shared) = resolve_settings(system, &lookup)?;
    check_shared(system, &components, &settings, &shared)?;
    let unused_shared = unused_shared(system, &components);
    let links = resolve_connections(system, &lookup)?;
    let warnings = overridden_starts(system, &settings, &links);
    let recorded = resolve_recorded(system, &lookup)?;
    let unconnected_inputs = unconnected_inputs(&components, &links);
    let names = variable_names(&components);
    for ((c, s), b) in components.iter_mut().zip(settings).zip(shared) {
        c.settings = s.into_iter().map(|(v, value, _)| (v, value)).collect();
        c.shared = b;
    }
    Ok(Plan {
        components,
        links,
        experiment: system.experiment.clone(),
        steps,
        last_step,
        recorded,
        record_every: system.recording.every,
        unconnected_inputs,
        unused_shared,
        warnings,
        names,
    })
}

/// Each component with its FMU's description read from the archive
/// (nothing is unpacked or opened: [`crate::execution`] does that), its rate checked against the
/// number of macro steps, and no start values yet.
fn load_components(system: &System, steps: u64) -> Result<Vec<PlannedComponent>, SystemError> {
    let mut components = Vec::new();
    for c in &system.components {
        let fmu = FmuArchive::read(&c.fmu)
            .map_err(|e| SystemError::at(&c.at, format!("component '{}': {e}", c.name)))?;
        if !steps.is_multiple_of(c.every) {
            return Err(SystemError::at(
                &c.at,
                format!(
                    "component '{}': every = {} does not divide the {steps} macro steps",
                    c.name, c.every
                ),
            ));
        }
        components.push(PlannedComponent {
            name: c.name.clone(),
            fmu,
            every: c.every,
            settings: Vec::new(),
            shared: Vec::new(),
        });
    }
    Ok(components)
}

/// The connections as links: each from an output to an input driven only
/// by it, with compatible types.
fn resolve_connections(system: &System, lookup: &Lookup) -> Result<Vec<Link>, SystemError> {
    let mut links: Vec<(Link, &Location)> = Vec::new();
    for c in &system.connections {
        let (from, fsv) = lookup.variable(&c.from, &c.at)?;
        let (to, tsv) = lookup.variable(&c.to, &c.at)?;
        if fsv.causality != Causality::Output {
            return Err(SystemError::at(
                &c.at,
                format!(
                    "'{}' is {}, not an output: only outputs drive connections",
                    c.from,
                    article(fsv.causality)
                ),
            ));
        }
        if tsv.causality != Causality::Input {
            return Err(SystemError::at(
                &c.at,
                format!(
                    "'{}' is {}, not an input: connections drive inputs",
                    c.to,
                    article(tsv.causality)
                ),
            ));
        }
        if let Some((_, first)) = links.iter().find(|(l, _)| l.to == to) {
            return Err(SystemError::at(
                &c.at,
                format!("input '{}' is driven twice (first at {first})", c.to),
            ));
        }
        for (name, x) in [("factor", c.factor), ("offset", c.offset)] {
            if !x.is_finite() {
                return Err(SystemError::at(
                    &c.at,
                    format!(
                        "connection {} -> {}: {name} = {} is not a finite number",
                        c.from,
                        c.to,
                        Number(x)
                    ),
                ));
            }
        }
        check_types(c, from.kind, to.kind)?;
        links.push((Link { from, to, factor: c.factor, offset: c.offset }, &c.at));
    }
    Ok(links.into_iter().map(|(l, _)| l).collect())
}

/// The recorded variables with their column names: those the recording
/// lists (by default every output), then whatever the plots draw that is
/// not among them (numbers: a String cannot be plotted).
fn resolve_recorded(
    system: &System,
    lookup: &Lookup,
) -> Result<Vec<(VarRef, String)>, SystemError> {
    let mut recorded = Vec::new();
    match &system.recording.variables {
        Some(vars) => {
            for (e, at) in vars {
                recorded.push((lookup.variable(e, at)?.0, e.to_string()));
            }
        }
        None => {
            for (i, c) in lookup.components.iter().enumerate() {
                for v in &c.fmu.model_description().model_variables.variables {
                    if v.causality == Causality::Output && v.kind().is_some() {
                        let kind = v.kind().expect("checked");
                        recorded.push((
                            VarRef { component: i, vr: v.value_reference, kind },
                            format!("{}.{}", c.name, v.name),
                        ));
                    }
                }
            }
        }
    }
    for p in &system.plots {
        for e in p.x.iter().chain(&p.y) {
            let v = lookup.variable(e, &p.at)?.0;
            if v.kind == VariableType::String {
                let message =
                    format!("plot {}: '{e}' is a String; plots draw numbers", p.file.display());
                return Err(SystemError::at(&p.at, message));
            }
            if !recorded.iter().any(|(r, _)| *r == v) {
                recorded.push((v, e.to_string()));
            }
        }
    }
    Ok(recorded)
}

/// `component.variable` of every input no link drives.
fn unconnected_inputs(components: &[PlannedComponent], links: &[Link]) -> Vec<String> {
    let mut unconnected = Vec::new();
    for (i, c) in components.iter().enumerate() {
        for v in &c.fmu.model_description().model_variables.variables {
            if v.causality == Causality::Input
                && !links.iter().any(|l| l.to.component == i && l.to.vr == v.value_reference)
            {
                unconnected.push(format!("{}.{}", c.name, v.name));
            }
        }
    }
    unconnected
}

/// Per component, each typed variable's reference, type and name.
fn variable_names(components: &[PlannedComponent]) -> Vec<Vec<(u32, VariableType, String)>> {
    components
        .iter()
        .map(|c| {
            c.fmu
                .model_description()
                .model_variables
                .variables
                .iter()
                .filter_map(|v| Some((v.value_reference, v.kind()?, v.name.clone())))
                .collect()
        })
        .collect()
}

/// "an input", "a parameter", … for messages.
fn article(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "a parameter",
        Causality::CalculatedParameter => "a calculated parameter",
        Causality::Input => "an input",
        Causality::Output => "an output",
        Causality::Local => "a local variable",
        Causality::Independent => "the independent variable",
    }
}

/// Step, start and stop; returns the number of macro steps and, when the
/// step does not divide the span, the length of the shorter last one.
fn check_experiment(system: &System) -> Result<(u64, Option<f64>), SystemError> {
    let e = &system.experiment;
    // The line (or the command-line option) that set the value at fault.
    let here = |key: &str| system.experiment_at(key);
    if !(e.step.is_finite() && e.step > 0.0) {
        return Err(SystemError::at(
            &here("step"),
            format!("experiment.step = {} s must be positive", Number(e.step)),
        ));
    }
    if !(e.start.is_finite() && e.stop.is_finite() && e.stop > e.start) {
        return Err(SystemError::at(
            &here("stop"),
            format!(
                "experiment: stop = {} s must be after start = {} s",
                Number(e.stop),
                Number(e.start)
            ),
        ));
    }
    let span = e.stop - e.start;
    let mut steps = (span / e.step).round();
    let mut last_step = None;
    if (steps * e.step - span).abs() > STEP_DIVIDES_SPAN * span {
        // Full steps, then a shorter one to the stop time.
        let full = (span / e.step).floor();
        last_step = Some(e.stop - (e.start + full * e.step));
        steps = full + 1.0;
    }
    // Time is start + k step in f64: beyond 2^53 steps k itself is not exact.
    const MAX_STEPS: f64 = (1u64 << 53) as f64;
    if steps > MAX_STEPS {
        return Err(SystemError::at(
            &here("step"),
            format!(
                "experiment: stop - start = {span:e} s is {steps:e} steps of {} s, more than the 2^53 that time in double precision can count",
                Number(e.step)
            ),
        ));
    }
    Ok((steps as u64, last_step))
}

/// A shorter last step (of `last` s) needs every unit to take a step of
/// another size.
fn check_variable_steps(
    system: &System,
    components: &[PlannedComponent],
    last: f64,
) -> Result<(), SystemError> {
    let fixed: Vec<&str> = (components.iter())
        .filter(|c| {
            let cs = c.fmu.model_description().co_simulation.as_ref();
            !cs.is_some_and(|cs| cs.can_handle_variable_communication_step_size)
        })
        .map(|c| c.name.as_str())
        .collect();
    if fixed.is_empty() {
        return Ok(());
    }
    let e = &system.experiment;
    Err(SystemError::at(
        &system.experiment_at("step"),
        format!(
            "experiment.step = {} s does not divide stop - start = {} s (to a relative {STEP_DIVIDES_SPAN:e}): the last step would be {} s, and {} cannot change the step size (canHandleVariableCommunicationStepSize is false)",
            Number(e.step),
            Number(e.stop - e.start),
            Number(last),
            fixed.iter().map(|n| format!("'{n}'")).collect::<Vec<_>>().join(", ")
        ),
    ))
}

struct Lookup<'a> {
    system: &'a System,
    components: &'a [PlannedComponent],
}

impl Lookup<'_> {
    /// Resolves `component.variable`, or names what is unknown.
    fn variable(
        &self,
        e: &Endpoint,
        at: &Location,
    ) -> Result<(VarRef, &ScalarVariable), SystemError> {
        let Some(i) = self.system.components.iter().position(|c| c.name == e.component) else {
            let known: Vec<&str> = self.system.components.iter().map(|c| c.name.as_str()).collect();
            return Err(SystemError::at(
                at,
                format!(
                    "unknown component '{}' in '{e}' (components: {})",
                    e.component,
                    known.join(", ")
                ),
            ));
        };
        let md = self.components[i].fmu.model_description();
        let sv = md.variable(&e.variable).ok_or_else(|| {
            let suffix = format!(".{}", e.variable);
            let mut near =
                md.model_variables.variables.iter().filter(|v| v.name.ends_with(&suffix));
            let hint = match (near.next(), near.next()) {
                (Some(v), None) => format!("; did you mean '{}'?", v.name),
                _ => String::new(),
            };
            SystemError::at(
                at,
                format!(
                    "unknown variable '{}' in '{e}': {} has no such variable{hint}",
                    e.variable, md.model_name
                ),
            )
        })?;
        let kind = sv.kind().ok_or_else(|| {
            SystemError::at(at, format!("'{e}' has no type element in its model description"))
        })?;
        Ok((VarRef { component: i, vr: sv.value_reference, kind }, sv))
    }
}

fn check_types(c: &Connection, from: VariableType, to: VariableType) -> Result<(), SystemError> {
    use VariableType::*;
    let numeric = |k| matches!(k, Integer | Enumeration);
    let ok = match (from, to) {
        (Real, Real) | (Boolean, Boolean) | (String, String) => true,
        (a, b) if numeric(a) && numeric(b) => true,
        (a, Real) if numeric(a) => c.convert,
        _ => false,
    };
    if !ok {
        let hint = if numeric(from) && to == Real {
            " (write the connection as a table with convert = true)"
        } else {
            ""
        };
        return Err(SystemError::at(
            &c.at,
            format!("'{}' is a {from:?} but '{}' is a {to:?}{hint}", c.from, c.to),
        ));
    }
    // A Boolean connection may carry one of the four maps of {0, 1} onto
    // itself (SSP's BooleanMappingTransformation): identity, negation,
    // constant false, constant true.
    let boolean_map = to == Boolean
        && matches!((c.factor, c.offset), (1.0, 0.0) | (-1.0, 1.0) | (0.0, 0.0) | (0.0, 1.0));
    if to != Real && !boolean_map && (c.factor != 1.0 || c.offset != 0.0) {
        return Err(SystemError::at(
            &c.at,
            format!("factor and offset apply to Real inputs only; '{}' is a {to:?}", c.to),
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use VariableType::*;

    fn link(convert: bool, factor: f64) -> Connection {
        Connection {
            from: Endpoint::parse("a.n").unwrap(),
            to: Endpoint::parse("b.u").unwrap(),
            factor,
            offset: 0.0,
            convert,
            at: Location { file: "s.toml".into(), line: 3 },
        }
    }

    #[test]
    fn integer_to_real_needs_an_explicit_conversion() {
        let refused = check_types(&link(false, 1.0), Integer, Real).unwrap_err();
        assert_eq!(refused.to_string(), "s.toml:3: 'a.n' is a Integer but 'b.u' is a Real (write the connection as a table with convert = true)");
        assert!(check_types(&link(true, 1.0), Integer, Real).is_ok());
        assert!(check_types(&link(true, 2.0), Enumeration, Real).is_ok());
        assert!(check_types(&link(false, 1.0), Enumeration, Integer).is_ok());
    }

    #[test]
    fn reals_never_drive_integers_or_booleans_and_factors_need_reals() {
        assert!(check_types(&link(true, 1.0), Real, Integer).is_err());
        assert!(check_types(&link(false, 1.0), Real, Boolean).is_err());
        assert!(check_types(&link(false, 1.0), Boolean, Boolean).is_ok());
        let scaled = check_types(&link(false, 2.0), Integer, Integer).unwrap_err();
        assert!(scaled.message.contains("factor and offset apply to Real inputs only"), "{scaled}");
    }
}
