//! The components' start values: where each comes from, which variables
//! may take one, and the values they may take.
//!
//! The shared parameter set ([`crate::shared`]) binds by name: a value of
//! it becomes the start value of every component parameter (causality
//! parameter, not constant) of that name. A component's start values, in
//! increasing precedence: its FMU's default (modelDescription), the shared
//! set, its own `parameters`, then `--set`. Names no component has are
//! allowed (listed in [`Plan::unused_shared`](crate::plan::Plan)).
//!
//! Then the components must agree: for each name of the shared set, the
//! effective start values of all components with a parameter of that name
//! are compared, and any two that differ are an error unless the name is in
//! `allow_differing`. The comparison is exact (the values, converted to the
//! variable's type, must be equal), since agreeing values come from the
//! same decimal text; the error names the disagreeing `component.variable`,
//! its value and where it was set, and the components holding the other
//! value.
//!
//! Which variables take a start value is FMI 2.0's rule ([`settable`]):
//! parameters and inputs, and also outputs and locals whose `initial` is
//! exact or approx (the Reference-FMUs' VanDerPol `x0`). A Real value must
//! be finite and an Integer one an `fmi2Integer` (32 bits), so that what
//! the FMU is given is what was written. A start value that a connection
//! replaces is kept but warned about ([`overridden_starts`]).
use super::{article, Lookup};
use crate::plan::{Link, PlannedComponent, VarRef};
use crate::system::*;
use fmi2::schema::{Causality, Initial, ScalarVariable, Variability, VariableType};

/// A resolved start value with where it was written.
type Resolved = (VarRef, Value, Location);

/// Per component, its start values, with the variables whose value is the
/// shared set's: first the shared set's values of its parameters, then
/// its settings, each a parameter or an input as it asks, converted to the
/// variable's type and within its range; a later setting of a variable
/// replaces an earlier one.
#[allow(clippy::type_complexity)]
pub(super) fn resolve_settings(
    system: &System,
    lookup: &Lookup,
) -> Result<(Vec<Vec<Resolved>>, Vec<Vec<VarRef>>), SystemError> {
    let mut settings = vec![Vec::new(); system.components.len()];
    let mut shared = vec![Vec::new(); system.components.len()];
    for (i, c) in system.components.iter().enumerate() {
        for s in system.shared.iter().flat_map(|set| &set.values) {
            let md = lookup.components[i].fmu.model_description();
            let Some(sv) = md.variable(&s.name).filter(|sv| is_parameter(sv)) else { continue };
            let Some(kind) = sv.kind() else { continue };
            let value = coerce(&s.value, sv)
                .map_err(|m| SystemError::at(&s.at, format!("'{}.{}': {m}", c.name, s.name)))?;
            let v = VarRef { component: i, vr: sv.value_reference, kind };
            settings[i].push((v, value, s.at.clone()));
            shared[i].push(v);
        }
        for s in &c.settings {
            let (v, sv) = lookup.variable(
                &Endpoint { component: c.name.clone(), variable: s.variable.clone() },
                &s.at,
            )?;
            settable(sv, s.kind)
                .map_err(|m| SystemError::at(&s.at, format!("'{}.{}' {m}", c.name, s.variable)))?;
            let value = coerce(&s.value, sv)
                .map_err(|m| SystemError::at(&s.at, format!("'{}.{}': {m}", c.name, s.variable)))?;
            settings[i].retain(|(w, _, _)| *w != v);
            settings[i].push((v, value, s.at.clone()));
            shared[i].retain(|w| *w != v);
        }
    }
    Ok((settings, shared))
}

/// Whether a setting of `kind` may give `sv` a start value; the error
/// says why not (after the variable's name). FMI 2.0 lets a master set,
/// before initialization, the inputs and every variable that is not a
/// constant and whose `initial` is `exact` or `approx` (section 2.2.7 and
/// the table of 4.2.4), such as an output's exact start; a setting from
/// `parameters` (TOML) or a parameter connector (SSP) may not set an
/// input, one from `inputs` sets inputs only.
fn settable(sv: &ScalarVariable, kind: SettingKind) -> Result<(), String> {
    let what = article(sv.causality);
    if sv.variability == Variability::Constant {
        return Err(format!(
            "cannot take a start value: it is {what} and a constant, whose value FMI 2.0 fixes in the model description"
        ));
    }
    match (sv.causality, kind) {
        (Causality::Independent, _) => Err(
            "cannot take a start value: it is the independent variable (time), which FMI 2.0 forbids setting".into(),
        ),
        (Causality::Input, SettingKind::Parameter) => Err(format!("is not a parameter (it is {what})")),
        (Causality::Input, _) => Ok(()),
        (_, SettingKind::Input) => Err(format!("is not an input (it is {what})")),
        _ => match initial(sv) {
            Some(Initial::Exact | Initial::Approx) => Ok(()),
            _ => Err(format!(
                "cannot take a start value: it is {what} with initial=\"calculated\", which the FMU computes at initialization; FMI 2.0 lets a master set only inputs and variables with initial=\"exact\" or \"approx\""
            )),
        },
    }
}

/// `initial` of `sv`, or its FMI 2.0 default for its causality and
/// variability (section 2.2.7): exact for parameters and constants,
/// calculated for the other outputs, locals and calculated parameters,
/// none for inputs and the independent variable.
fn initial(sv: &ScalarVariable) -> Option<Initial> {
    sv.initial.or(match (sv.causality, sv.variability) {
        (Causality::Parameter, _) => Some(Initial::Exact),
        (_, Variability::Constant) => Some(Initial::Exact),
        (Causality::Input | Causality::Independent, _) => None,
        _ => Some(Initial::Calculated),
    })
}

/// A parameter a start value may be given to.
pub(crate) fn is_parameter(sv: &ScalarVariable) -> bool {
    sv.causality == Causality::Parameter && sv.variability != Variability::Constant
}

/// Refuses components that hold different values for a name of the shared
/// set, unless `allow_differing` lists it.
pub(super) fn check_shared(
    system: &System,
    components: &[PlannedComponent],
    settings: &[Vec<Resolved>],
    shared: &[Vec<VarRef>],
) -> Result<(), SystemError> {
    let Some(set) = &system.shared else { return Ok(()) };
    for s in set.values.iter().filter(|s| !system.allow_differing.contains(&s.name)) {
        // (component.variable, value, where set, whether it is the set's)
        let mut held = Vec::new();
        for (i, c) in components.iter().enumerate() {
            let md = c.fmu.model_description();
            let Some(sv) = md.variable(&s.name).filter(|sv| is_parameter(sv)) else { continue };
            if let Some((v, value, at)) = settings[i]
                .iter()
                .find(|(v, _, _)| v.vr == sv.value_reference && Some(v.kind) == sv.kind())
            {
                held.push((format!("{}.{}", c.name, s.name), value, at, shared[i].contains(v)));
            }
        }
        // The reference: the set's value if a component holds it.
        let Some(reference) = held.iter().find(|h| h.3).or(held.first()) else { continue };
        let Some(odd) = held.iter().find(|h| h.1 != reference.1) else { continue };
        let others: Vec<_> = held.iter().filter(|h| h.1 == reference.1).collect();
        let list = |with_place: bool| {
            others
                .iter()
                .map(|(name, value, at, _)| match with_place {
                    true => format!("{name} = {value} ({at})"),
                    false => format!("{name} = {value}"),
                })
                .collect::<Vec<_>>()
                .join(", ")
        };
        let held_by = if others.iter().all(|h| h.3) {
            format!("the robot's value held by {} ({})", list(false), set.file.display())
        } else {
            format!("the value held by {}", list(true))
        };
        return Err(SystemError::new(format!(
            "{} = {} ({}) differs from {held_by}; set it in the robot file, or list \"{}\" in allow_differing",
            odd.0, odd.1, odd.2, s.name
        )));
    }
    Ok(())
}

/// The names of the shared set that no component has as a parameter.
pub(super) fn unused_shared(system: &System, components: &[PlannedComponent]) -> Vec<String> {
    let has = |name: &str| {
        components
            .iter()
            .any(|c| c.fmu.model_description().variable(name).is_some_and(is_parameter))
    };
    system
        .shared
        .iter()
        .flat_map(|set| &set.values)
        .filter(|s| !has(&s.name))
        .map(|s| s.name.clone())
        .collect()
}

/// Warnings for the start values given to inputs that a connection drives:
/// the connection's value replaces them at initialization.
pub(super) fn overridden_starts(
    system: &System,
    settings: &[Vec<Resolved>],
    links: &[Link],
) -> Vec<String> {
    let mut warnings = Vec::new();
    for (link, c) in links.iter().zip(&system.connections) {
        for (_, value, at) in settings[link.to.component].iter().filter(|(v, _, _)| *v == link.to) {
            warnings.push(format!(
                "{at}: the start value {value} of input '{}' is replaced by the connection {} -> {} ({}) at initialization",
                c.to, c.from, c.to, c.at
            ));
        }
    }
    warnings
}

/// The value converted to the variable's type, and within its [min, max].
fn coerce(value: &Value, sv: &ScalarVariable) -> Result<Value, String> {
    let kind = sv.kind().expect("resolved variables have a type");
    let v = match (kind, value) {
        (VariableType::Real, Value::Real(x)) => Value::Real(*x),
        (VariableType::Real, Value::Integer(i)) => Value::Real(*i as f64),
        (VariableType::Integer | VariableType::Enumeration, Value::Integer(i)) => {
            Value::Integer(*i)
        }
        (VariableType::Boolean, Value::Boolean(b)) => Value::Boolean(*b),
        (VariableType::String, Value::String(s)) => Value::String(s.clone()),
        (kind, value) => return Err(format!("{value} is not a value of a {kind:?} variable")),
    };
    match &v {
        Value::Real(x) if !x.is_finite() => {
            return Err(format!("{v} is not a finite number: a Real start value must be finite"))
        }
        Value::Integer(i) if i32::try_from(*i).is_err() => {
            return Err(format!(
                "{i} is outside the range of an FMI 2.0 Integer (fmi2Integer, 32 bits): [{}, {}]",
                i32::MIN,
                i32::MAX
            ))
        }
        _ => {}
    }
    let (min, max) = match (&v, &sv.real, sv.integer.as_ref().or(sv.enumeration.as_ref())) {
        (Value::Real(x), Some(r), _) => (r.min.filter(|m| x < m), r.max.filter(|m| x > m)),
        (Value::Integer(i), _, Some(a)) => (
            a.min.filter(|m| i < &(*m as i64)).map(f64::from),
            a.max.filter(|m| i > &(*m as i64)).map(f64::from),
        ),
        _ => (None, None),
    };
    if min.is_some() || max.is_some() {
        let (lo, hi) = match (&sv.real, sv.integer.as_ref().or(sv.enumeration.as_ref())) {
            (Some(r), _) => (r.min, r.max),
            (_, Some(a)) => (a.min.map(f64::from), a.max.map(f64::from)),
            _ => (None, None),
        };
        return Err(format!(
            "{v} is outside [{}, {}]",
            lo.map_or("-inf".into(), |m| Number(m).to_string()),
            hi.map_or("inf".into(), |m| Number(m).to_string())
        ));
    }
    Ok(v)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn variable(
        causality: Causality,
        variability: Variability,
        initial: Option<Initial>,
    ) -> ScalarVariable {
        ScalarVariable {
            name: "v".into(),
            value_reference: 0,
            description: None,
            causality,
            variability,
            initial,
            can_handle_multiple_set_per_time_instant: None,
            real: Some(Default::default()),
            integer: None,
            boolean: None,
            string: None,
            enumeration: None,
        }
    }

    #[test]
    fn start_values_go_where_fmi_2_allows_them_before_initialization() {
        use Causality as C;
        use Variability as V;
        let ok = |c, v, i, kind| settable(&variable(c, v, i), kind);
        let any = SettingKind::ParameterOrInput;
        // Outputs and locals with an exact or approx start (VanDerPol's x0).
        assert!(ok(C::Output, V::Continuous, Some(Initial::Exact), SettingKind::Parameter).is_ok());
        assert!(ok(C::Local, V::Continuous, Some(Initial::Approx), any).is_ok());
        assert!(ok(C::CalculatedParameter, V::Fixed, Some(Initial::Approx), any).is_ok());
        assert!(ok(C::Parameter, V::Tunable, None, any).is_ok());
        assert!(ok(C::Input, V::Continuous, None, SettingKind::Input).is_ok());
        // What the standard forbids, with its reason.
        let calculated = ok(C::Output, V::Continuous, None, any).unwrap_err();
        assert!(calculated.contains("an output with initial=\"calculated\""), "{calculated}");
        let calculated = ok(C::CalculatedParameter, V::Fixed, None, any).unwrap_err();
        assert!(calculated.contains("initial=\"calculated\""), "{calculated}");
        let constant = ok(C::Output, V::Constant, None, any).unwrap_err();
        assert!(constant.contains("a constant, whose value FMI 2.0 fixes"), "{constant}");
        let time = ok(C::Independent, V::Continuous, None, any).unwrap_err();
        assert!(time.contains("the independent variable (time)"), "{time}");
        // The table a setting comes from must match.
        assert_eq!(
            ok(C::Input, V::Continuous, None, SettingKind::Parameter).unwrap_err(),
            "is not a parameter (it is an input)"
        );
        assert_eq!(
            ok(C::Output, V::Continuous, Some(Initial::Exact), SettingKind::Input).unwrap_err(),
            "is not an input (it is an output)"
        );
    }

    #[test]
    fn start_values_are_finite_reals_and_32_bit_integers() {
        let real = variable(Causality::Parameter, Variability::Fixed, None);
        assert_eq!(
            coerce(&Value::Real(f64::NAN), &real).unwrap_err(),
            "NaN is not a finite number: a Real start value must be finite"
        );
        assert!(coerce(&Value::Real(f64::NEG_INFINITY), &real).is_err());
        let int = ScalarVariable { real: None, integer: Some(Default::default()), ..real };
        assert_eq!(coerce(&Value::Integer(2147483647), &int), Ok(Value::Integer(2147483647)));
        assert_eq!(coerce(&Value::Integer(-2147483648), &int), Ok(Value::Integer(-2147483648)));
        assert_eq!(
            coerce(&Value::Integer(4294967297), &int).unwrap_err(),
            "4294967297 is outside the range of an FMI 2.0 Integer (fmi2Integer, 32 bits): [-2147483648, 2147483647]"
        );
        assert!(coerce(&Value::Integer(-2147483649), &int).is_err());
    }
}
