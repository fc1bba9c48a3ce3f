<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="LumpedTrack" guid="cdcdbe58-fe10-11f1-ac66-02fc00000001" generationTool="PythonFMU 0.7.0" generationDateAndTime="2026-12-22T14:05:55+00:00" variableNamingConvention="structured" description="The wagon's internal track per wheel (rail masses on the track springs) as a track model: wheel forces in, rail motion at the contact points out (FMI 2.0 Co-Simulation)" author="FlatWagon" license="MIT" version="0.1.0">
  <CoSimulation needsExecutionTool="true" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUstate="false" canSerializeFMUstate="false" modelIdentifier="LumpedTrack" canNotUseMemoryManagementFunctions="true" />
  <UnitDefinitions>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2" />
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2" />
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1" />
    </Unit>
    <Unit name="m">
      <BaseUnit m="1" />
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1" />
    </Unit>
    <Unit name="s">
      <BaseUnit s="1" />
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Log messages with fmi2Warning status." />
    <Category name="logStatusDiscard" description="Log messages with fmi2Discard status." />
    <Category name="logStatusError" description="Log messages with fmi2Error status." />
    <Category name="logStatusFatal" description="Log messages with fmi2Fatal status." />
    <Category name="logAll" description="Log all messages." />
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10.0" stepSize="0.0001" />
  <ModelVariables>
    <ScalarVariable name="wheelset.s[1]" valueReference="0" description="track position of the wheelset (its contact points)" causality="input" variability="continuous">
      <Real unit="m" start="0" />
    </ScalarVariable>
    <ScalarVariable name="wheelset.s[2]" valueReference="1" description="track position of the wheelset (its contact points)" causality="input" variability="continuous">
      <Real unit="m" start="0" />
    </ScalarVariable>
    <ScalarVariable name="wheelset.s[3]" valueReference="2" description="track position of the wheelset (its contact points)" causality="input" variability="continuous">
      <Real unit="m" start="0" />
    </ScalarVariable>
    <ScalarVariable name="wheelset.s[4]" valueReference="3" description="track position of the wheelset (its contact points)" causality="input" variability="continuous">
      <Real unit="m" start="0" />
    </ScalarVariable>
    <ScalarVariable name="rail.Q[1].left" valueReference="4" description="vertical force of the wheel on the rail (positive downward), wheelset 1 left wheel" causality="input" variability="continuous">
      <Real unit="N" start="0" />
    </ScalarVariable>
    <ScalarVariable name="rail.Q[1].right" valueReference="5" description="vertical force of the wheel on the rail (positive downward), wheelset 1 right wheel" causality="input" variability="continuous">
      <Real unit="N" start="0" />
    </ScalarVariable>
    <ScalarVariable name="rail.Q[2].left" valueReference="6" description="vertical force of the wheel on the rail (positive downward), wheelset 2 left wheel" causality="input" variability="continuous">
      <Real unit="N" start="0" />
    </ScalarVariable>
    <ScalarVariable name="rail.Q[2].right" valueReference="7" description="vertical force of the wheel on the rail (positive downward), wheelset 2 right wheel" causality="input" variability="continuous">
      <Real unit="N" start="0" />
    </ScalarVariable>
    <ScalarVariable name="rail.Q[3].left" valueReference="8" description="vertical force of the wheel on the rail (positive downward), wheelset 3 left wheel" causality="input" variability="continuous">
      <Real unit="N" start="0" />
    </ScalarVariable>
    <ScalarVariable name="rail.Q[3].right" valueReference="9" description="vertical force of the wheel on the rail (positive downward), wheelset 3 right wheel" causality="input" variability="continuous">
      <Real unit="N" start="0" />
    </ScalarVariable>
    <ScalarVariable name="rail.Q[4].left" valueReference="10" description="vertical force of the wheel on the rail (positive downward), wheelset 4 left wheel" causality="input" variability="continuous">
      <Real unit="N" start="0" />
    </ScalarVariable>
    <ScalarVariable name="rail.Q[4].right" valueReference="11" description="vertical force of the wheel on the rail (positive downward), wheelset 4 right wheel" causality="input" variability="continuous">
      <Real unit="N" start="0" />
    </ScalarVariable>
    <ScalarVariable name="rail.Y[1].left" valueReference="12" description="lateral force of the wheel on the rail (positive to the left), wheelset 1 left wheel" causality="input" variability="continuous">
      <Real unit="N" start="0" />
    </ScalarVariable>
    <ScalarVariable name="rail.Y[1].right" valueReference="13" description="lateral force of the wheel on the rail (positive to the left), wheelset 1 right wheel" causality="input" variability="continuous">
      <Real unit="N" start="0" />
    </ScalarVariable>
    <ScalarVariable name="rail.Y[2].left" valueReference="14" description="lateral force of the wheel on the rail (positive to the left), wheelset 2 left wheel" causality="input" variability="continuous">
      <Real unit="N" start="0" />
    </ScalarVariable>
    <ScalarVariable name="rail.Y[2].right" valueReference="15" description="lateral force of the wheel on the rail (positive to the left), wheelset 2 right wheel" causality="input" variability="continuous">
      <Real unit="N" start="0" />
    </ScalarVariable>
    <ScalarVariable name="rail.Y[3].left" valueReference="16" description="lateral force of the wheel on the rail (positive to the left), wheelset 3 left wheel" causality="input" variability="continuous">
      <Real unit="N" start="0" />
    </ScalarVariable>
    <ScalarVariable name="rail.Y[3].right" valueReference="17" description="lateral force of the wheel on the rail (positive to the left), wheelset 3 right wheel" causality="input" variability="continuous">
      <Real unit="N" start="0" />
    </ScalarVariable>
    <ScalarVariable name="rail.Y[4].left" valueReference="18" description="lateral force of the wheel on the rail (positive to the left), wheelset 4 left wheel" causality="input" variability="continuous">
      <Real unit="N" start="0" />
    </ScalarVariable>
    <ScalarVariable name="rail.Y[4].right" valueReference="19" description="lateral force of the wheel on the rail (positive to the left), wheelset 4 right wheel" causality="input" variability="continuous">
      <Real unit="N" start="0" />
    </ScalarVariable>
    <ScalarVariable name="rail.z[1].left" valueReference="20" description="rail vertical displacement at the contact point (up), wheelset 1 left wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="rail.z[1].right" valueReference="21" description="rail vertical displacement at the contact point (up), wheelset 1 right wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="rail.z[2].left" valueReference="22" description="rail vertical displacement at the contact point (up), wheelset 2 left wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="rail.z[2].right" valueReference="23" description="rail vertical displacement at the contact point (up), wheelset 2 right wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="rail.z[3].left" valueReference="24" description="rail vertical displacement at the contact point (up), wheelset 3 left wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="rail.z[3].right" valueReference="25" description="rail vertical displacement at the contact point (up), wheelset 3 right wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="rail.z[4].left" valueReference="26" description="rail vertical displacement at the contact point (up), wheelset 4 left wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="rail.z[4].right" valueReference="27" description="rail vertical displacement at the contact point (up), wheelset 4 right wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="rail.vz[1].left" valueReference="28" description="rail vertical velocity at the contact point (up), wheelset 1 left wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable name="rail.vz[1].right" valueReference="29" description="rail vertical velocity at the contact point (up), wheelset 1 right wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable name="rail.vz[2].left" valueReference="30" description="rail vertical velocity at the contact point (up), wheelset 2 left wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable name="rail.vz[2].right" valueReference="31" description="rail vertical velocity at the contact point (up), wheelset 2 right wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable name="rail.vz[3].left" valueReference="32" description="rail vertical velocity at the contact point (up), wheelset 3 left wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable name="rail.vz[3].right" valueReference="33" description="rail vertical velocity at the contact point (up), wheelset 3 right wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable name="rail.vz[4].left" valueReference="34" description="rail vertical velocity at the contact point (up), wheelset 4 left wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable name="rail.vz[4].right" valueReference="35" description="rail vertical velocity at the contact point (up), wheelset 4 right wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable name="rail.y[1].left" valueReference="36" description="rail lateral displacement at the contact point (left), wheelset 1 left wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="rail.y[1].right" valueReference="37" description="rail lateral displacement at the contact point (left), wheelset 1 right wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="rail.y[2].left" valueReference="38" description="rail lateral displacement at the contact point (left), wheelset 2 left wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="rail.y[2].right" valueReference="39" description="rail lateral displacement at the contact point (left), wheelset 2 right wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="rail.y[3].left" valueReference="40" description="rail lateral displacement at the contact point (left), wheelset 3 left wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="rail.y[3].right" valueReference="41" description="rail lateral displacement at the contact point (left), wheelset 3 right wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="rail.y[4].left" valueReference="42" description="rail lateral displacement at the contact point (left), wheelset 4 left wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="rail.y[4].right" valueReference="43" description="rail lateral displacement at the contact point (left), wheelset 4 right wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="rail.vy[1].left" valueReference="44" description="rail lateral velocity at the contact point (left), wheelset 1 left wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable name="rail.vy[1].right" valueReference="45" description="rail lateral velocity at the contact point (left), wheelset 1 right wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable name="rail.vy[2].left" valueReference="46" description="rail lateral velocity at the contact point (left), wheelset 2 left wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable name="rail.vy[2].right" valueReference="47" description="rail lateral velocity at the contact point (left), wheelset 2 right wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable name="rail.vy[3].left" valueReference="48" description="rail lateral velocity at the contact point (left), wheelset 3 left wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable name="rail.vy[3].right" valueReference="49" description="rail lateral velocity at the contact point (left), wheelset 3 right wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable name="rail.vy[4].left" valueReference="50" description="rail lateral velocity at the contact point (left), wheelset 4 left wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable name="rail.vy[4].right" valueReference="51" description="rail lateral velocity at the contact point (left), wheelset 4 right wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable name="track.stiffness_z" valueReference="52" description="vertical track stiffness per rail under one wheel (from 10 MN/m, a very soft track: below it the static wheel load sinks the rail by more than 10 mm, which the rigid profile pair's contact does not describe; at 2 MN/m the default pair has no static equilibrium) [[1e+07, 1e+09] N/m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="70000000" />
    </ScalarVariable>
    <ScalarVariable name="track.stiffness_y" valueReference="53" description="lateral track stiffness per rail under one wheel [[1e+06, 1e+09] N/m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="30000000" />
    </ScalarVariable>
    <ScalarVariable name="track.dissipation" valueReference="54" description="track dissipation: damping = χ·stiffness [[0, 0.1] s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0015" />
    </ScalarVariable>
    <ScalarVariable name="track.inertia_z" valueReference="55" description="vertical inertial track coefficient [[0, 10000] kg]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="500" />
    </ScalarVariable>
    <ScalarVariable name="track.inertia_y" valueReference="56" description="lateral inertial track coefficient [[0, 10000] kg]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="200" />
    </ScalarVariable>
    <ScalarVariable name="track.rail_mass" valueReference="57" description="lateral rail mass under one wheel [[10, 10000] kg]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="150" />
    </ScalarVariable>
    <ScalarVariable name="coupling.contact_stiffness" valueReference="58" description="the wheel's normal contact stiffness, treated implicitly over a communication step: the held wheel force follows the rail's own vertical displacement with it from the displacement the wagon held when it computed the force (the wheel held where it was); 0: the force held. Any value converges to the same coupled solution as the step shrinks; the wagon's Hertz stiffness (FlatWagon's hertz_stiffness) makes the coupling stable at far longer steps (docs/ssp.md) [[0, 1e+11] N/m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0" />
    </ScalarVariable>
    <ScalarVariable name="reference.Q[1].left" valueReference="59" description="static vertical force of wheel 1 left that `start_coupled` puts the track under (at the first step), the vertical outputs then measured from that static state (as FlexTrack's reference.Q); all reference loads 0: the loads given at the start [[0, 1e+06] N]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="0" />
    </ScalarVariable>
    <ScalarVariable name="reference.Q[1].right" valueReference="60" description="static vertical force of wheel 1 right that `start_coupled` puts the track under (at the first step), the vertical outputs then measured from that static state (as FlexTrack's reference.Q); all reference loads 0: the loads given at the start [[0, 1e+06] N]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="0" />
    </ScalarVariable>
    <ScalarVariable name="reference.Q[2].left" valueReference="61" description="static vertical force of wheel 2 left that `start_coupled` puts the track under (at the first step), the vertical outputs then measured from that static state (as FlexTrack's reference.Q); all reference loads 0: the loads given at the start [[0, 1e+06] N]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="0" />
    </ScalarVariable>
    <ScalarVariable name="reference.Q[2].right" valueReference="62" description="static vertical force of wheel 2 right that `start_coupled` puts the track under (at the first step), the vertical outputs then measured from that static state (as FlexTrack's reference.Q); all reference loads 0: the loads given at the start [[0, 1e+06] N]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="0" />
    </ScalarVariable>
    <ScalarVariable name="reference.Q[3].left" valueReference="63" description="static vertical force of wheel 3 left that `start_coupled` puts the track under (at the first step), the vertical outputs then measured from that static state (as FlexTrack's reference.Q); all reference loads 0: the loads given at the start [[0, 1e+06] N]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="0" />
    </ScalarVariable>
    <ScalarVariable name="reference.Q[3].right" valueReference="64" description="static vertical force of wheel 3 right that `start_coupled` puts the track under (at the first step), the vertical outputs then measured from that static state (as FlexTrack's reference.Q); all reference loads 0: the loads given at the start [[0, 1e+06] N]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="0" />
    </ScalarVariable>
    <ScalarVariable name="reference.Q[4].left" valueReference="65" description="static vertical force of wheel 4 left that `start_coupled` puts the track under (at the first step), the vertical outputs then measured from that static state (as FlexTrack's reference.Q); all reference loads 0: the loads given at the start [[0, 1e+06] N]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="0" />
    </ScalarVariable>
    <ScalarVariable name="reference.Q[4].right" valueReference="66" description="static vertical force of wheel 4 right that `start_coupled` puts the track under (at the first step), the vertical outputs then measured from that static state (as FlexTrack's reference.Q); all reference loads 0: the loads given at the start [[0, 1e+06] N]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="0" />
    </ScalarVariable>
    <ScalarVariable name="reference.Y[1].left" valueReference="67" description="static lateral force of wheel 1 left that `start_coupled` puts the track under (at the first step), the lateral outputs then measured from that static state (as FlexTrack's reference.Q); all reference loads 0: the loads given at the start [[-1e+06, 1e+06] N]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="0" />
    </ScalarVariable>
    <ScalarVariable name="reference.Y[1].right" valueReference="68" description="static lateral force of wheel 1 right that `start_coupled` puts the track under (at the first step), the lateral outputs then measured from that static state (as FlexTrack's reference.Q); all reference loads 0: the loads given at the start [[-1e+06, 1e+06] N]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="0" />
    </ScalarVariable>
    <ScalarVariable name="reference.Y[2].left" valueReference="69" description="static lateral force of wheel 2 left that `start_coupled` puts the track under (at the first step), the lateral outputs then measured from that static state (as FlexTrack's reference.Q); all reference loads 0: the loads given at the start [[-1e+06, 1e+06] N]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="0" />
    </ScalarVariable>
    <ScalarVariable name="reference.Y[2].right" valueReference="70" description="static lateral force of wheel 2 right that `start_coupled` puts the track under (at the first step), the lateral outputs then measured from that static state (as FlexTrack's reference.Q); all reference loads 0: the loads given at the start [[-1e+06, 1e+06] N]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="0" />
    </ScalarVariable>
    <ScalarVariable name="reference.Y[3].left" valueReference="71" description="static lateral force of wheel 3 left that `start_coupled` puts the track under (at the first step), the lateral outputs then measured from that static state (as FlexTrack's reference.Q); all reference loads 0: the loads given at the start [[-1e+06, 1e+06] N]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="0" />
    </ScalarVariable>
    <ScalarVariable name="reference.Y[3].right" valueReference="72" description="static lateral force of wheel 3 right that `start_coupled` puts the track under (at the first step), the lateral outputs then measured from that static state (as FlexTrack's reference.Q); all reference loads 0: the loads given at the start [[-1e+06, 1e+06] N]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="0" />
    </ScalarVariable>
    <ScalarVariable name="reference.Y[4].left" valueReference="73" description="static lateral force of wheel 4 left that `start_coupled` puts the track under (at the first step), the lateral outputs then measured from that static state (as FlexTrack's reference.Q); all reference loads 0: the loads given at the start [[-1e+06, 1e+06] N]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="0" />
    </ScalarVariable>
    <ScalarVariable name="reference.Y[4].right" valueReference="74" description="static lateral force of wheel 4 right that `start_coupled` puts the track under (at the first step), the lateral outputs then measured from that static state (as FlexTrack's reference.Q); all reference loads 0: the loads given at the start [[-1e+06, 1e+06] N]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="0" />
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="21" dependencies="" />
      <Unknown index="22" dependencies="" />
      <Unknown index="23" dependencies="" />
      <Unknown index="24" dependencies="" />
      <Unknown index="25" dependencies="" />
      <Unknown index="26" dependencies="" />
      <Unknown index="27" dependencies="" />
      <Unknown index="28" dependencies="" />
      <Unknown index="29" dependencies="" />
      <Unknown index="30" dependencies="" />
      <Unknown index="31" dependencies="" />
      <Unknown index="32" dependencies="" />
      <Unknown index="33" dependencies="" />
      <Unknown index="34" dependencies="" />
      <Unknown index="35" dependencies="" />
      <Unknown index="36" dependencies="" />
      <Unknown index="37" dependencies="" />
      <Unknown index="38" dependencies="" />
      <Unknown index="39" dependencies="" />
      <Unknown index="40" dependencies="" />
      <Unknown index="41" dependencies="" />
      <Unknown index="42" dependencies="" />
      <Unknown index="43" dependencies="" />
      <Unknown index="44" dependencies="" />
      <Unknown index="45" dependencies="" />
      <Unknown index="46" dependencies="" />
      <Unknown index="47" dependencies="" />
      <Unknown index="48" dependencies="" />
      <Unknown index="49" dependencies="" />
      <Unknown index="50" dependencies="" />
      <Unknown index="51" dependencies="" />
      <Unknown index="52" dependencies="" />
    </Outputs>
    <InitialUnknowns>
      <Unknown index="21" dependencies="" />
      <Unknown index="22" dependencies="" />
      <Unknown index="23" dependencies="" />
      <Unknown index="24" dependencies="" />
      <Unknown index="25" dependencies="" />
      <Unknown index="26" dependencies="" />
      <Unknown index="27" dependencies="" />
      <Unknown index="28" dependencies="" />
      <Unknown index="29" dependencies="" />
      <Unknown index="30" dependencies="" />
      <Unknown index="31" dependencies="" />
      <Unknown index="32" dependencies="" />
      <Unknown index="33" dependencies="" />
      <Unknown index="34" dependencies="" />
      <Unknown index="35" dependencies="" />
      <Unknown index="36" dependencies="" />
      <Unknown index="37" dependencies="" />
      <Unknown index="38" dependencies="" />
      <Unknown index="39" dependencies="" />
      <Unknown index="40" dependencies="" />
      <Unknown index="41" dependencies="" />
      <Unknown index="42" dependencies="" />
      <Unknown index="43" dependencies="" />
      <Unknown index="44" dependencies="" />
      <Unknown index="45" dependencies="" />
      <Unknown index="46" dependencies="" />
      <Unknown index="47" dependencies="" />
      <Unknown index="48" dependencies="" />
      <Unknown index="49" dependencies="" />
      <Unknown index="50" dependencies="" />
      <Unknown index="51" dependencies="" />
      <Unknown index="52" dependencies="" />
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
