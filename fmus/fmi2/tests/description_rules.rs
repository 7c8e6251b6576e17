//! Model descriptions that break FMI 2.0 are refused when read, naming the
//! rule and the variables; what the standard allows (aliases above all, as
//! Dymola writes them) still loads.
mod common;
use fmi2::schema::ModelDescription;

fn read(variables: &str) -> Result<ModelDescription, String> {
    ModelDescription::from_xml(&common::description("M", variables)).map_err(|e| e.to_string())
}

fn refused(variables: &str, parts: &[&str]) {
    let e = read(variables).expect_err("refused");
    for part in parts {
        assert!(e.contains(part), "{part:?} not in: {e}");
    }
}

const PARAMETER_P: &str = r#"<ScalarVariable name="p" valueReference="0" causality="parameter" variability="fixed"><Real start="1"/></ScalarVariable>"#;

#[test]
fn duplicate_names_are_refused() {
    refused(
        &format!(
            r#"{PARAMETER_P}
            <ScalarVariable name="p" valueReference="1" causality="output"><Real/></ScalarVariable>"#
        ),
        &["\"p\"", "variables 1 and 2", "unique"],
    );
}

#[test]
fn aliases_with_one_start_load() {
    let md = read(&format!(
        r#"{PARAMETER_P}
        <ScalarVariable name="p_alias" valueReference="0" causality="local" variability="fixed"><Real unit="m"/></ScalarVariable>
        <ScalarVariable name="y" valueReference="1" causality="output"><Real/></ScalarVariable>
        <ScalarVariable name="y_alias" valueReference="1" causality="local"><Real/></ScalarVariable>
        <ScalarVariable name="n" valueReference="0" causality="output" variability="discrete"><Integer/></ScalarVariable>"#
    ))
    .unwrap();
    assert_eq!(md.model_variables.variables.len(), 5);
}

#[test]
fn two_starts_in_one_alias_set_are_refused() {
    refused(
        &format!(
            r#"{PARAMETER_P}
            <ScalarVariable name="q" valueReference="0" causality="parameter" variability="tunable"><Real start="2"/></ScalarVariable>"#
        ),
        &[
            "\"p\", \"q\"",
            "value reference 0",
            "at most one non-constant variable of an alias set has a start",
        ],
    );
}

#[test]
fn integers_and_enumerations_share_their_value_references() {
    refused(
        r#"<ScalarVariable name="n" valueReference="3" causality="parameter" variability="fixed"><Integer start="1"/></ScalarVariable>
        <ScalarVariable name="mode" valueReference="3" causality="parameter" variability="fixed"><Enumeration declaredType="Mode" start="2"/></ScalarVariable>"#,
        &["Integer/Enumeration", "\"n\", \"mode\"", "value reference 3"],
    );
}

#[test]
fn a_constant_aliased_with_a_variable_is_refused() {
    refused(
        r#"<ScalarVariable name="c" valueReference="4" causality="local" variability="constant"><Real start="3"/></ScalarVariable>
        <ScalarVariable name="v" valueReference="4" causality="output"><Real/></ScalarVariable>"#,
        &["constant \"c\"", "non-constant \"v\"", "value reference 4"],
    );
}

#[test]
fn an_input_without_a_start_is_refused() {
    refused(
        r#"<ScalarVariable name="u" valueReference="0" causality="input"><Real/></ScalarVariable>"#,
        &["input \"u\" has no start"],
    );
}

#[test]
fn a_continuous_parameter_is_refused_also_by_default() {
    for variability in [r#" variability="continuous""#, ""] {
        refused(
            &format!(
                r#"<ScalarVariable name="k" valueReference="0" causality="parameter"{variability}><Real start="1"/></ScalarVariable>"#
            ),
            &["parameter \"k\" has variability continuous", "fixed or tunable"],
        );
    }
}

#[test]
fn two_type_elements_are_refused() {
    refused(
        r#"<ScalarVariable name="w" valueReference="0" causality="output"><Real/><Integer/></ScalarVariable>"#,
        &["\"w\" has 2 type elements (Real, Integer)", "exactly one"],
    );
}

#[test]
fn every_broken_rule_is_named_at_once() {
    refused(
        r#"<ScalarVariable name="u" valueReference="0" causality="input"><Real/></ScalarVariable>
        <ScalarVariable name="k" valueReference="1" causality="parameter"><Real start="1"/></ScalarVariable>"#,
        &["input \"u\"", "parameter \"k\""],
    );
}
