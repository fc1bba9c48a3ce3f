<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="TrackLayout" guid="cbc77b4e-fe10-11f1-b12e-02fc00000001" generationTool="PythonFMU 0.7.0" generationDateAndTime="2026-12-22T14:05:51+00:00" variableNamingConvention="structured" description="Track layout and irregularities of a FlatWagon scenario as the 24 track inputs of the wagon at its wheelsets (FMI 2.0 Co-Simulation)" author="FlatWagon" license="MIT" version="0.1.0">
  <CoSimulation needsExecutionTool="true" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUstate="true" canSerializeFMUstate="true" modelIdentifier="TrackLayout" canNotUseMemoryManagementFunctions="true" />
  <UnitDefinitions>
    <Unit name="1/m">
      <BaseUnit m="-1" />
    </Unit>
    <Unit name="m">
      <BaseUnit m="1" />
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Log messages with fmi2Warning status." />
    <Category name="logStatusDiscard" description="Log messages with fmi2Discard status." />
    <Category name="logStatusError" description="Log messages with fmi2Error status." />
    <Category name="logStatusFatal" description="Log messages with fmi2Fatal status." />
    <Category name="logAll" description="Log all messages." />
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10.0" stepSize="0.001" />
  <ModelVariables>
    <ScalarVariable name="position.s" valueReference="0" description="distance travelled by the wagon centre (FlatWagon's position.s)" causality="input" variability="continuous">
      <Real unit="m" start="0" />
    </ScalarVariable>
    <ScalarVariable name="track.curvature[1]" valueReference="1" description="track curvature (positive: curve to the left) at wheelset 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m" />
    </ScalarVariable>
    <ScalarVariable name="track.curvature[2]" valueReference="2" description="track curvature (positive: curve to the left) at wheelset 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m" />
    </ScalarVariable>
    <ScalarVariable name="track.curvature[3]" valueReference="3" description="track curvature (positive: curve to the left) at wheelset 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m" />
    </ScalarVariable>
    <ScalarVariable name="track.curvature[4]" valueReference="4" description="track curvature (positive: curve to the left) at wheelset 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m" />
    </ScalarVariable>
    <ScalarVariable name="track.superelevation[1]" valueReference="5" description="superelevation (cant) at wheelset 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="track.superelevation[2]" valueReference="6" description="superelevation (cant) at wheelset 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="track.superelevation[3]" valueReference="7" description="superelevation (cant) at wheelset 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="track.superelevation[4]" valueReference="8" description="superelevation (cant) at wheelset 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="track.eta_v[1].left" valueReference="9" description="vertical irregularity at wheelset 1 left wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="track.eta_v[1].right" valueReference="10" description="vertical irregularity at wheelset 1 right wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="track.eta_v[2].left" valueReference="11" description="vertical irregularity at wheelset 2 left wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="track.eta_v[2].right" valueReference="12" description="vertical irregularity at wheelset 2 right wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="track.eta_v[3].left" valueReference="13" description="vertical irregularity at wheelset 3 left wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="track.eta_v[3].right" valueReference="14" description="vertical irregularity at wheelset 3 right wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="track.eta_v[4].left" valueReference="15" description="vertical irregularity at wheelset 4 left wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="track.eta_v[4].right" valueReference="16" description="vertical irregularity at wheelset 4 right wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="track.eta_h[1].left" valueReference="17" description="lateral irregularity at wheelset 1 left wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="track.eta_h[1].right" valueReference="18" description="lateral irregularity at wheelset 1 right wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="track.eta_h[2].left" valueReference="19" description="lateral irregularity at wheelset 2 left wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="track.eta_h[2].right" valueReference="20" description="lateral irregularity at wheelset 2 right wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="track.eta_h[3].left" valueReference="21" description="lateral irregularity at wheelset 3 left wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="track.eta_h[3].right" valueReference="22" description="lateral irregularity at wheelset 3 right wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="track.eta_h[4].left" valueReference="23" description="lateral irregularity at wheelset 4 left wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="track.eta_h[4].right" valueReference="24" description="lateral irregularity at wheelset 4 right wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="wagon.half_base" valueReference="25" description="half the distance between the bogie centres (l)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="4.86" />
    </ScalarVariable>
    <ScalarVariable name="bogie.half_wheelbase" valueReference="26" description="half the wheelbase of a bogie (l1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.925" />
    </ScalarVariable>
    <ScalarVariable name="track.scenario" valueReference="27" description="FlatWagon scenario: TOML text, or a scenario file (relative: in resources/scenarios)" causality="parameter" variability="fixed" initial="exact">
      <String start="scenario.toml" />
    </ScalarVariable>
    <ScalarVariable name="track.run_in" valueReference="28" description="distance over which the irregularities fade in from the start (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="20" />
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="2" dependencies="1" />
      <Unknown index="3" dependencies="1" />
      <Unknown index="4" dependencies="1" />
      <Unknown index="5" dependencies="1" />
      <Unknown index="6" dependencies="1" />
      <Unknown index="7" dependencies="1" />
      <Unknown index="8" dependencies="1" />
      <Unknown index="9" dependencies="1" />
      <Unknown index="10" dependencies="1" />
      <Unknown index="11" dependencies="1" />
      <Unknown index="12" dependencies="1" />
      <Unknown index="13" dependencies="1" />
      <Unknown index="14" dependencies="1" />
      <Unknown index="15" dependencies="1" />
      <Unknown index="16" dependencies="1" />
      <Unknown index="17" dependencies="1" />
      <Unknown index="18" dependencies="1" />
      <Unknown index="19" dependencies="1" />
      <Unknown index="20" dependencies="1" />
      <Unknown index="21" dependencies="1" />
      <Unknown index="22" dependencies="1" />
      <Unknown index="23" dependencies="1" />
      <Unknown index="24" dependencies="1" />
      <Unknown index="25" dependencies="1" />
    </Outputs>
    <InitialUnknowns>
      <Unknown index="2" dependencies="1" />
      <Unknown index="3" dependencies="1" />
      <Unknown index="4" dependencies="1" />
      <Unknown index="5" dependencies="1" />
      <Unknown index="6" dependencies="1" />
      <Unknown index="7" dependencies="1" />
      <Unknown index="8" dependencies="1" />
      <Unknown index="9" dependencies="1" />
      <Unknown index="10" dependencies="1" />
      <Unknown index="11" dependencies="1" />
      <Unknown index="12" dependencies="1" />
      <Unknown index="13" dependencies="1" />
      <Unknown index="14" dependencies="1" />
      <Unknown index="15" dependencies="1" />
      <Unknown index="16" dependencies="1" />
      <Unknown index="17" dependencies="1" />
      <Unknown index="18" dependencies="1" />
      <Unknown index="19" dependencies="1" />
      <Unknown index="20" dependencies="1" />
      <Unknown index="21" dependencies="1" />
      <Unknown index="22" dependencies="1" />
      <Unknown index="23" dependencies="1" />
      <Unknown index="24" dependencies="1" />
      <Unknown index="25" dependencies="1" />
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
