//! The units of runs.csv's columns, for the plots' axes: a dimension's from
//! its variable's modelDescription or its robot quantity, a metric's from
//! the variables it measures (a time `.t`, a `holds` total and a settling
//! time in s, an overshoot in %).
use super::metrics::MetricKind;
use super::spec::{Sweep, Target};
use agv_models::robot::quantity;
use agvsim_engine::system::{Endpoint, System};
use fmi2::import::read_model_description;
use fmi2::schema::ModelDescription;
use std::collections::HashMap;

/// The unit of each column that has one (a unitless column is absent).
pub fn of_columns(sweep: &Sweep, base: &System) -> HashMap<String, String> {
    let mut descriptions: HashMap<String, Option<ModelDescription>> = HashMap::new();
    let mut unit = |variable: &str| -> Option<String> {
        let e = Endpoint::parse(variable)?;
        let description = descriptions.entry(e.component.clone()).or_insert_with(|| {
            let c = base.components.iter().find(|c| c.name == e.component)?;
            read_model_description(&c.fmu).ok()
        });
        description.as_ref()?.unit_of(&e.variable).map(str::to_owned)
    };
    let seconds = || Some("s".to_owned());
    let mut units = Vec::new();
    for d in &sweep.dimensions {
        let u = match &d.target {
            Target::Variable(v) => unit(v),
            Target::Robot(q) => quantity(q).map(|q| q.unit.to_owned()),
            Target::Stop => seconds(),
        };
        units.push((d.name.clone(), u));
    }
    for m in &sweep.metrics {
        let of: Vec<Option<String>> = match &m.kind {
            MetricKind::Final(v) => vec![unit(v)],
            MetricKind::Max(v) | MetricKind::Min(v) | MetricKind::Peak(v) => {
                vec![unit(v), seconds()]
            }
            MetricKind::RmsDiff(a, _) => vec![unit(a)],
            MetricKind::MaxDiff(a, _) => vec![unit(a), seconds()],
            MetricKind::Holds(_) => vec![seconds()],
            MetricKind::EndError([x, _], _) => vec![unit(x)],
            MetricKind::HeadingError(psi, _) => vec![unit(psi)],
            MetricKind::RampResponse(r) => vec![unit(&r.speed), Some("%".to_owned()), seconds()],
        };
        units.extend(m.columns().into_iter().zip(of));
    }
    (units.into_iter())
        .filter_map(|(column, u)| u.filter(|u| !u.is_empty()).map(|u| (column, u)))
        .collect()
}

/// `column [unit]`, or the column alone where it has no unit.
pub fn label(column: &str, units: &HashMap<String, String>) -> String {
    match units.get(column) {
        Some(u) => format!("{column} [{u}]"),
        None => column.to_owned(),
    }
}
