//! The run's own settings, checked before the FMUs are loaded where they
//! can be: a component to run, initialization's tolerance and iteration
//! limit, Jacobi's threads, and plot files inside the output directory;
//! and, once they are loaded, FMUs that allow one instance per process.
//!
//! `canBeInstantiatedOnlyOncePerProcess`: agvsim refuses a second
//! component on such an FMU rather than hosting it in another process;
//! every component runs in agvsim's one process.
//!
//! A plot's file may name a subdirectory of `--out` that does not exist:
//! it is created when the plot is drawn, so `check` and `run` agree.
use crate::plan::PlannedComponent;
use crate::system::*;

/// What the run relies on besides the FMUs and the experiment's times: a
/// component to run, initialization's tolerance and iteration limit, and
/// Jacobi's threads (no more than the components it steps).
pub(super) fn check_run_settings(system: &System) -> Result<(), SystemError> {
    if system.components.is_empty() {
        return Err(SystemError::at(
            &Location { file: system.source.clone(), line: 0 },
            "the system has no components: there is nothing to run",
        ));
    }
    let e = &system.experiment;
    if !(e.tolerance.is_finite() && e.tolerance >= 0.0) {
        return Err(SystemError::at(
            &system.experiment_at("tolerance"),
            format!(
                "experiment.tolerance = {} must be a finite number >= 0 (the relative change that ends an algebraic loop's iteration)",
                Number(e.tolerance)
            ),
        ));
    }
    if e.max_iterations == 0 {
        return Err(SystemError::at(
            &system.experiment_at("max_iterations"),
            "experiment.max_iterations = 0 must be at least 1 (the iterations an algebraic loop may take at initialization)",
        ));
    }
    let n = system.components.len();
    if !(1..=n).contains(&e.threads) {
        return Err(SystemError::at(
            &system.experiment_at("threads"),
            format!(
                "experiment.threads = {} must be from 1 to the system's {n} components (Jacobi steps each component on one thread)",
                e.threads
            ),
        ));
    }
    Ok(())
}

/// Plot files stay inside the output directory: relative paths of plain
/// names, none a file the run itself writes ([`RUN_FILES`]) and no two the
/// same. (A subdirectory is created when the plot is drawn.)
pub(super) fn check_plot_files(system: &System) -> Result<(), SystemError> {
    use std::path::{Component, PathBuf};
    let names = |p: &Plot| -> PathBuf {
        p.file.components().filter(|c| matches!(c, Component::Normal(_))).collect()
    };
    for (i, p) in system.plots.iter().enumerate() {
        let file = p.file.display();
        let inside =
            p.file.components().all(|c| matches!(c, Component::Normal(_) | Component::CurDir));
        if !inside || names(p).as_os_str().is_empty() {
            return Err(SystemError::at(
                &p.at,
                format!("plot file '{file}' must be a relative path inside the output directory (a name, or names joined by '/'; no absolute path, no '..')"),
            ));
        }
        if let Some(own) = RUN_FILES.iter().find(|f| names(p) == std::path::Path::new(f)) {
            return Err(SystemError::at(
                &p.at,
                format!("plot file '{file}' would overwrite the run's {own}"),
            ));
        }
        if let Some(first) = system.plots[..i].iter().find(|q| names(q) == names(p)) {
            return Err(SystemError::at(
                &p.at,
                format!("plot file '{file}' is also the file of the plot at {}", first.at),
            ));
        }
    }
    Ok(())
}

/// Refuses two or more components on one FMU (one GUID) whose model
/// description sets `canBeInstantiatedOnlyOncePerProcess`: agvsim runs
/// every component in its own process and does not host instances out of
/// it, so such instances would share the FMU's globals.
pub(super) fn check_once_per_process(
    system: &System,
    components: &[PlannedComponent],
) -> Result<(), SystemError> {
    for (i, c) in components.iter().enumerate() {
        let md = c.fmu.model_description();
        if !md.co_simulation.as_ref().is_some_and(|cs| cs.can_be_instantiated_only_once_per_process)
        {
            continue;
        }
        let same: Vec<usize> = (0..components.len())
            .filter(|&j| components[j].fmu.model_description().guid == md.guid)
            .collect();
        if same.len() > 1 && same[0] == i {
            let names: Vec<String> =
                same.iter().map(|&j| format!("'{}'", components[j].name)).collect();
            return Err(SystemError::at(
                &system.components[same[1]].at,
                format!(
                    "components {} are instances of {} (guid {}), whose modelDescription sets canBeInstantiatedOnlyOncePerProcess=\"true\": agvsim runs every component in one process, so only one component may use it",
                    names.join(", "),
                    md.model_name,
                    md.guid
                ),
            ));
        }
    }
    Ok(())
}
