//! The schema reads model descriptions written by other tools: vendor
//! annotations, type definitions, enumerations, Model Exchange elements and
//! attributes it does not model are skipped, and what the orchestrator needs
//! is kept.
use fmi2::schema::{Causality, Initial, ModelDescription, Variability, VariableType};

const FOREIGN: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="BouncingBall" guid="{1AE5E10D-9521-4DE3-80B9-D0EAAA7D5AF1}"
    description="This model calculates the trajectory" generationTool="Reference FMUs (v0.0.29)"
    generationDateAndTime="2024-01-01T00:00:00Z" numberOfEventIndicators="1" someVendorAttribute="x">
  <ModelExchange modelIdentifier="BouncingBall" canNotUseMemoryManagementFunctions="true">
    <SourceFiles><File name="all.c"/></SourceFiles>
  </ModelExchange>
  <CoSimulation modelIdentifier="BouncingBall" canHandleVariableCommunicationStepSize="1"
      canGetAndSetFMUstate="true" canSerializeFMUstate="0"/>
  <UnitDefinitions>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="degC"><BaseUnit K="1" offset="273.15"/><DisplayUnit name="degF" factor="1.8" offset="32"/></Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Position"><Real quantity="Length" unit="m"/></SimpleType>
    <SimpleType name="Mode"><Enumeration><Item name="off" value="0"/><Item name="on" value="1"/></Enumeration></SimpleType>
  </TypeDefinitions>
  <LogCategories><Category name="logEvents"/></LogCategories>
  <DefaultExperiment startTime="0" stopTime="3" stepSize="1e-2"/>
  <VendorAnnotations><Tool name="SomeTool"><anything deep="1"/></Tool></VendorAnnotations>
  <ModelVariables>
    <ScalarVariable name="time" valueReference="0" causality="independent" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="h" valueReference="1" causality="output" initial="exact">
      <Real declaredType="Position" start="1" min="0.0" nominal="1E0"/>
      <Annotations><Tool name="SomeTool"/></Annotations>
    </ScalarVariable>
    <ScalarVariable name="der(h)" valueReference="2" causality="local">
      <Real derivative="2"/>
    </ScalarVariable>
    <ScalarVariable name="g" valueReference="3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="-9.81"/>
    </ScalarVariable>
    <ScalarVariable name="mode" valueReference="4" causality="parameter" variability="fixed">
      <Enumeration declaredType="Mode" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="count" valueReference="5" causality="output" variability="discrete">
      <Integer min="0"/>
    </ScalarVariable>
    <ScalarVariable name="flag" valueReference="6" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="label" valueReference="7" causality="parameter" variability="fixed">
      <String start="ball"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="2" dependencies="" />
      <Unknown index="6" dependencies="2  7" dependenciesKind="dependent fixed"/>
    </Outputs>
    <Derivatives><Unknown index="3"/></Derivatives>
  </ModelStructure>
</fmiModelDescription>
"#;

#[test]
fn a_foreign_description_is_read_with_what_the_orchestrator_needs() {
    let md = ModelDescription::from_xml(FOREIGN).unwrap();
    assert_eq!(md.model_name, "BouncingBall");
    let cs = md.co_simulation.as_ref().unwrap();
    assert!(cs.can_handle_variable_communication_step_size && cs.can_get_and_set_fmu_state);
    assert!(!cs.can_serialize_fmu_state);
    let units = &md.unit_definitions.as_ref().unwrap().units;
    let degc = units[1].base_unit.unwrap();
    assert_eq!((degc.k, degc.offset, degc.factor), (1, 273.15, 1.0));
    assert_eq!(units[1].display_units[0].factor, 1.8);
    let types = &md.type_definitions.as_ref().unwrap().simple_types;
    assert_eq!(types[0].real.as_ref().unwrap().unit.as_deref(), Some("m"));
    assert_eq!(types[1].enumeration.as_ref().unwrap().items[1].name, "on");
    assert_eq!(md.default_experiment.unwrap().step_size, Some(0.01));

    let h = md.variable("h").unwrap();
    assert_eq!(
        (h.causality, h.variability, h.initial),
        (Causality::Output, Variability::Continuous, Some(Initial::Exact))
    );
    let real = h.real.as_ref().unwrap();
    assert_eq!(
        (real.declared_type.as_deref(), real.start, real.min, real.nominal),
        (Some("Position"), Some(1.0), Some(0.0), Some(1.0))
    );
    assert_eq!(md.variable("der(h)").unwrap().real.as_ref().unwrap().derivative, Some(2));
    assert_eq!(md.variable("g").unwrap().unit(), Some("m/s2"));
    // A unit from the variable, else from its declared type; none for the
    // others.
    assert_eq!(md.unit_of("g"), Some("m/s2"));
    assert_eq!(md.unit_of("h"), Some("m"));
    assert_eq!((md.unit_of("der(h)"), md.unit_of("flag"), md.unit_of("nope")), (None, None, None));
    assert_eq!(md.variable("mode").unwrap().kind(), Some(VariableType::Enumeration));
    assert_eq!(md.variable("count").unwrap().kind(), Some(VariableType::Integer));
    assert_eq!(md.variable("flag").unwrap().boolean.as_ref().unwrap().start, Some(true));
    assert_eq!(
        md.variable("label").unwrap().string.as_ref().unwrap().start.as_deref(),
        Some("ball")
    );
    assert_eq!(md.variable("time").unwrap().causality, Causality::Independent);

    let outputs = &md.model_structure.outputs.as_ref().unwrap().unknowns;
    assert_eq!(outputs[0].dependencies, Some(vec![]));
    assert_eq!(outputs[1].dependencies, Some(vec![2, 7]));
    assert_eq!(
        outputs[1].dependencies_kind,
        Some(vec!["dependent".to_owned(), "fixed".to_owned()])
    );
    assert_eq!(md.model_structure.derivatives.as_ref().unwrap().unknowns[0].dependencies, None);
}

#[test]
fn written_descriptions_read_back_unchanged() {
    let md = ModelDescription::from_xml(FOREIGN).unwrap();
    let again = ModelDescription::from_xml(&md.to_xml()).unwrap();
    assert_eq!(again, md);
}

#[test]
fn other_fmi_versions_and_broken_xml_are_refused_with_a_reason() {
    let fmi3 = FOREIGN.replace("fmiVersion=\"2.0\"", "fmiVersion=\"3.0\"");
    assert!(ModelDescription::from_xml(&fmi3).unwrap_err().0.contains("only FMI 2.0"));
    let broken = FOREIGN.replace("</ModelVariables>", "");
    assert!(ModelDescription::from_xml(&broken).is_err());
    let bad_index = FOREIGN.replace("dependencies=\"2  7\"", "dependencies=\"2 x\"");
    assert!(ModelDescription::from_xml(&bad_index).unwrap_err().0.contains("'x'"));
}
