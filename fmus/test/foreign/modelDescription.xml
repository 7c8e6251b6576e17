<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Foreign" guid="{8c4e5a51-3f0b-4d7e-9a62-0f6b1c2d7e93}" description="Test unit written by hand against the C interface, behaving as other tools' FMUs do: printf-style log messages, String variables, and a run it ends with fmi2Discard + fmi2Terminated" version="0.1.0" generationTool="agvsim (hand-written)" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Foreign" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="false" canSerializeFMUstate="false" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Level">
      <Enumeration>
        <Item name="low" value="1" description="counter is even"/>
        <Item name="high" value="2" description="counter is odd"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusOK" description="Information: what initialization found"/>
    <Category name="logStatusDiscard" description="A step refused: the run ends here, or the step failed"/>
    <Category name="logStatusError" description="Errors: a call was refused"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="2" stepSize="0.1"/>
  <ModelVariables>
    <ScalarVariable name="k" valueReference="0" description="slope: dx/dt = k" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="x" valueReference="1" description="x(t) = x0 + k (t - t0), x0 its value at the end of initialization" causality="output" variability="continuous" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <ScalarVariable name="t_terminate" valueReference="2" description="the first step ending after it is refused and ends the run (fmi2Terminated)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="1e30"/>
    </ScalarVariable>
    <ScalarVariable name="t_discard" valueReference="3" description="a step ending after it is refused as a failed step (fmi2Discard)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="1e30"/>
    </ScalarVariable>
    <ScalarVariable name="counter" valueReference="0" description="successful steps (plus its start)" causality="output" variability="discrete" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="level" valueReference="1" description="high when counter is odd, else low" causality="output" variability="discrete" initial="calculated">
      <Enumeration declaredType="Level"/>
    </ScalarVariable>
    <ScalarVariable name="label" valueReference="0" description="the first part of echo" causality="parameter" variability="fixed" initial="exact">
      <String start="foreign"/>
    </ScalarVariable>
    <ScalarVariable name="text" valueReference="1" description="the second part of echo" causality="input" variability="discrete">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="echo" valueReference="2" description="label + &quot;:&quot; + text" causality="output" variability="discrete" initial="calculated">
      <String/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="2" dependencies=""/>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="9" dependencies="8"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="6" dependencies="5"/>
      <Unknown index="9" dependencies="7 8"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
