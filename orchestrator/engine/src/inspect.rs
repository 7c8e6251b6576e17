//! What an FMU offers, read from its model description (`agvsim inspect`).
use fmi2::schema::{ModelDescription, ScalarVariable};
use std::fmt::Write;
use std::path::Path;

/// The [`report`] of the FMU at `fmu`.
pub fn inspect(fmu: &Path) -> Result<String, String> {
    fmi2::import::read_model_description(fmu).map(|md| report(&md)).map_err(|e| e.to_string())
}

/// The report: identity, capability flags, default experiment, variables.
pub fn report(md: &ModelDescription) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "{} (FMI {}, guid {})", md.model_name, md.fmi_version, md.guid);
    if let Some(d) = &md.description {
        let _ = writeln!(out, "  {d}");
    }
    if let Some(cs) = &md.co_simulation {
        let flags = [
            (
                "canHandleVariableCommunicationStepSize",
                cs.can_handle_variable_communication_step_size,
            ),
            ("canGetAndSetFMUstate", cs.can_get_and_set_fmu_state),
            ("canSerializeFMUstate", cs.can_serialize_fmu_state),
            ("canInterpolateInputs", cs.can_interpolate_inputs),
            ("providesDirectionalDerivative", cs.provides_directional_derivative),
            ("canBeInstantiatedOnlyOncePerProcess", cs.can_be_instantiated_only_once_per_process),
        ];
        let _ = writeln!(out, "Co-Simulation, modelIdentifier {}", cs.model_identifier);
        for (name, on) in flags {
            let _ = writeln!(out, "  {name:<40} {on}");
        }
    }
    if let Some(e) = &md.default_experiment {
        let show = |v: Option<f64>| v.map_or("-".into(), |v| v.to_string());
        let _ = writeln!(
            out,
            "default experiment: start {} s, stop {} s, step {} s",
            show(e.start_time),
            show(e.stop_time),
            show(e.step_size)
        );
    }
    let _ = writeln!(
        out,
        "{:<16} {:<10} {:<8} {:<10} {:>12}  description",
        "variable", "causality", "type", "unit", "start"
    );
    for v in &md.model_variables.variables {
        let _ = writeln!(
            out,
            "{:<16} {:<10} {:<8} {:<10} {:>12}  {}",
            v.name,
            format!("{:?}", v.causality).to_lowercase(),
            v.kind().map_or("?".into(), |k| format!("{k:?}")),
            v.unit().unwrap_or(""),
            start(v),
            v.description.as_deref().unwrap_or("")
        );
    }
    out
}

fn start(v: &ScalarVariable) -> String {
    if let Some(r) = &v.real {
        return r.start.map_or(String::new(), |s| s.to_string());
    }
    if let Some(b) = &v.boolean {
        return b.start.map_or(String::new(), |s| s.to_string());
    }
    if let Some(i) = v.integer.as_ref().or(v.enumeration.as_ref()) {
        return i.start.map_or(String::new(), |s| s.to_string());
    }
    v.string.as_ref().and_then(|s| s.start.clone()).unwrap_or_default()
}
