<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="FlexTrack" guid="ccafc69c-fe10-11f1-b612-02fc00000001" generationTool="PythonFMU 0.7.0" generationDateAndTime="2026-12-22T14:05:53+00:00" variableNamingConvention="structured" description="Two R65 rails on discrete pad-sleeper-ballast supports (Euler-Bernoulli beams, Newmark): wheel forces in, rail motion at the contact points out (FMI 2.0 Co-Simulation)" author="FlatWagon" license="MIT" version="0.1.0">
  <CoSimulation needsExecutionTool="true" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUstate="false" canSerializeFMUstate="false" modelIdentifier="FlexTrack" canNotUseMemoryManagementFunctions="true" />
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit />
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2" />
    </Unit>
    <Unit name="N s/m">
      <BaseUnit kg="1" s="-1" />
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2" />
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2" />
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1" />
    </Unit>
    <Unit name="kg/m">
      <BaseUnit kg="1" m="-1" />
    </Unit>
    <Unit name="m">
      <BaseUnit m="1" />
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1" />
    </Unit>
    <Unit name="m4">
      <BaseUnit m="4" />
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
  <DefaultExperiment startTime="0.0" stopTime="10.0" stepSize="0.001" />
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
    <ScalarVariable name="rail.youngs_modulus" valueReference="52" description="Young's modulus of rail steel [[1.5e+11, 2.5e+11] Pa]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" start="210000000000" />
    </ScalarVariable>
    <ScalarVariable name="rail.second_moment_z" valueReference="53" description="R65 second moment of area for vertical bending (about the horizontal axis) [[1e-06, 0.0001] m4]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m4" start="3.54e-05" />
    </ScalarVariable>
    <ScalarVariable name="rail.second_moment_y" valueReference="54" description="R65 second moment of area for lateral bending (about the vertical axis) [[1e-07, 0.0001] m4]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m4" start="5.69e-06" />
    </ScalarVariable>
    <ScalarVariable name="rail.mass_per_length" valueReference="55" description="R65 rail mass per metre [[10, 200] kg/m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m" start="64.72" />
    </ScalarVariable>
    <ScalarVariable name="sleeper.spacing" valueReference="56" description="sleeper spacing (1840 sleepers per km) [[0.3, 1] m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.5434782608695652" />
    </ScalarVariable>
    <ScalarVariable name="sleeper.mass" valueReference="57" description="sleeper mass (each rail carries half vertically) [[10, 1000] kg]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="340" />
    </ScalarVariable>
    <ScalarVariable name="pad.stiffness_z" valueReference="58" description="vertical rail-pad stiffness per rail seat [[1e+06, 5e+09] N/m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="225000000" />
    </ScalarVariable>
    <ScalarVariable name="pad.damping_z" valueReference="59" description="vertical rail-pad damping per rail seat [[0, 1e+07] N s/m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N s/m" start="50000" />
    </ScalarVariable>
    <ScalarVariable name="pad.stiffness_y" valueReference="60" description="lateral rail-pad (fastening) stiffness per rail seat [[1e+06, 5e+09] N/m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="15000000" />
    </ScalarVariable>
    <ScalarVariable name="pad.damping_y" valueReference="61" description="lateral rail-pad (fastening) damping per rail seat [[0, 1e+07] N s/m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N s/m" start="50000" />
    </ScalarVariable>
    <ScalarVariable name="ballast.stiffness_z" valueReference="62" description="vertical ballast/subgrade stiffness under one half sleeper [[1e+06, 5e+09] N/m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="20000000" />
    </ScalarVariable>
    <ScalarVariable name="ballast.damping_z" valueReference="63" description="vertical ballast/subgrade damping under one half sleeper (loss factor 1 at sqrt(k_b/(m_s/2))) [[0, 1e+07] N s/m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N s/m" start="58300" />
    </ScalarVariable>
    <ScalarVariable name="ballast.stiffness_y" valueReference="64" description="lateral ballast resistance stiffness per sleeper [[1e+06, 5e+09] N/m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="40000000" />
    </ScalarVariable>
    <ScalarVariable name="ballast.damping_y" valueReference="65" description="lateral ballast damping per sleeper (loss factor 1 at sqrt(k_by/m_s)) [[0, 1e+07] N s/m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N s/m" start="117000" />
    </ScalarVariable>
    <ScalarVariable name="segment.start" valueReference="66" description="track position of the segment's first sleeper [[-1e+06, 1e+06] m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-20" />
    </ScalarVariable>
    <ScalarVariable name="segment.length" valueReference="67" description="segment length (rounded up to whole sleeper bays) [[20, 5000] m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="300" />
    </ScalarVariable>
    <ScalarVariable name="segment.margin" valueReference="68" description="closest approach of a wheel to a segment end (the deflection's decay length is a few metres) [[2, 100] m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="8" />
    </ScalarVariable>
    <ScalarVariable name="mesh.elements_per_bay" valueReference="69" description="beam elements per sleeper bay (integer) [[1, 16] 1]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="2" />
    </ScalarVariable>
    <ScalarVariable name="solver.step" valueReference="70" description="Newmark time step (the largest; a call's interval is split evenly) [[1e-06, 0.01] s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0005" />
    </ScalarVariable>
    <ScalarVariable name="coupling.contact_stiffness" valueReference="71" description="the wheel's normal contact stiffness, treated implicitly over a call: the held wheel load follows the rail's own vertical displacement at the wheel with it, from the displacement the wagon held when it computed the load (the wheel held where it was); 0: the load held. Any value converges to the same coupled solution as the step shrinks; the wagon's Hertz stiffness keeps the coupling stable at far longer steps (docs/ssp.md) [[0, 1e+11] N/m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0" />
    </ScalarVariable>
    <ScalarVariable name="reference.Q[1].left" valueReference="72" description="static load of wheel 1 left that `start_coupled` puts the track under (at the first step), the vertical outputs then measured from that static state: a wagon in equilibrium on rails at zero starts in equilibrium on the loaded track whatever a master passes at initialisation; all 0: the loads given at the start [[0, 1e+06] N]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="0" />
    </ScalarVariable>
    <ScalarVariable name="reference.Q[1].right" valueReference="73" description="static load of wheel 1 right that `start_coupled` puts the track under (at the first step), the vertical outputs then measured from that static state: a wagon in equilibrium on rails at zero starts in equilibrium on the loaded track whatever a master passes at initialisation; all 0: the loads given at the start [[0, 1e+06] N]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="0" />
    </ScalarVariable>
    <ScalarVariable name="reference.Q[2].left" valueReference="74" description="static load of wheel 2 left that `start_coupled` puts the track under (at the first step), the vertical outputs then measured from that static state: a wagon in equilibrium on rails at zero starts in equilibrium on the loaded track whatever a master passes at initialisation; all 0: the loads given at the start [[0, 1e+06] N]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="0" />
    </ScalarVariable>
    <ScalarVariable name="reference.Q[2].right" valueReference="75" description="static load of wheel 2 right that `start_coupled` puts the track under (at the first step), the vertical outputs then measured from that static state: a wagon in equilibrium on rails at zero starts in equilibrium on the loaded track whatever a master passes at initialisation; all 0: the loads given at the start [[0, 1e+06] N]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="0" />
    </ScalarVariable>
    <ScalarVariable name="reference.Q[3].left" valueReference="76" description="static load of wheel 3 left that `start_coupled` puts the track under (at the first step), the vertical outputs then measured from that static state: a wagon in equilibrium on rails at zero starts in equilibrium on the loaded track whatever a master passes at initialisation; all 0: the loads given at the start [[0, 1e+06] N]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="0" />
    </ScalarVariable>
    <ScalarVariable name="reference.Q[3].right" valueReference="77" description="static load of wheel 3 right that `start_coupled` puts the track under (at the first step), the vertical outputs then measured from that static state: a wagon in equilibrium on rails at zero starts in equilibrium on the loaded track whatever a master passes at initialisation; all 0: the loads given at the start [[0, 1e+06] N]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="0" />
    </ScalarVariable>
    <ScalarVariable name="reference.Q[4].left" valueReference="78" description="static load of wheel 4 left that `start_coupled` puts the track under (at the first step), the vertical outputs then measured from that static state: a wagon in equilibrium on rails at zero starts in equilibrium on the loaded track whatever a master passes at initialisation; all 0: the loads given at the start [[0, 1e+06] N]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="0" />
    </ScalarVariable>
    <ScalarVariable name="reference.Q[4].right" valueReference="79" description="static load of wheel 4 right that `start_coupled` puts the track under (at the first step), the vertical outputs then measured from that static state: a wagon in equilibrium on rails at zero starts in equilibrium on the loaded track whatever a master passes at initialisation; all 0: the loads given at the start [[0, 1e+06] N]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="0" />
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="21" dependencies="1" />
      <Unknown index="22" dependencies="1" />
      <Unknown index="23" dependencies="2" />
      <Unknown index="24" dependencies="2" />
      <Unknown index="25" dependencies="3" />
      <Unknown index="26" dependencies="3" />
      <Unknown index="27" dependencies="4" />
      <Unknown index="28" dependencies="4" />
      <Unknown index="29" dependencies="1" />
      <Unknown index="30" dependencies="1" />
      <Unknown index="31" dependencies="2" />
      <Unknown index="32" dependencies="2" />
      <Unknown index="33" dependencies="3" />
      <Unknown index="34" dependencies="3" />
      <Unknown index="35" dependencies="4" />
      <Unknown index="36" dependencies="4" />
      <Unknown index="37" dependencies="1" />
      <Unknown index="38" dependencies="1" />
      <Unknown index="39" dependencies="2" />
      <Unknown index="40" dependencies="2" />
      <Unknown index="41" dependencies="3" />
      <Unknown index="42" dependencies="3" />
      <Unknown index="43" dependencies="4" />
      <Unknown index="44" dependencies="4" />
      <Unknown index="45" dependencies="1" />
      <Unknown index="46" dependencies="1" />
      <Unknown index="47" dependencies="2" />
      <Unknown index="48" dependencies="2" />
      <Unknown index="49" dependencies="3" />
      <Unknown index="50" dependencies="3" />
      <Unknown index="51" dependencies="4" />
      <Unknown index="52" dependencies="4" />
    </Outputs>
    <InitialUnknowns>
      <Unknown index="21" dependencies="1" />
      <Unknown index="22" dependencies="1" />
      <Unknown index="23" dependencies="2" />
      <Unknown index="24" dependencies="2" />
      <Unknown index="25" dependencies="3" />
      <Unknown index="26" dependencies="3" />
      <Unknown index="27" dependencies="4" />
      <Unknown index="28" dependencies="4" />
      <Unknown index="29" dependencies="1" />
      <Unknown index="30" dependencies="1" />
      <Unknown index="31" dependencies="2" />
      <Unknown index="32" dependencies="2" />
      <Unknown index="33" dependencies="3" />
      <Unknown index="34" dependencies="3" />
      <Unknown index="35" dependencies="4" />
      <Unknown index="36" dependencies="4" />
      <Unknown index="37" dependencies="1" />
      <Unknown index="38" dependencies="1" />
      <Unknown index="39" dependencies="2" />
      <Unknown index="40" dependencies="2" />
      <Unknown index="41" dependencies="3" />
      <Unknown index="42" dependencies="3" />
      <Unknown index="43" dependencies="4" />
      <Unknown index="44" dependencies="4" />
      <Unknown index="45" dependencies="1" />
      <Unknown index="46" dependencies="1" />
      <Unknown index="47" dependencies="2" />
      <Unknown index="48" dependencies="2" />
      <Unknown index="49" dependencies="3" />
      <Unknown index="50" dependencies="3" />
      <Unknown index="51" dependencies="4" />
      <Unknown index="52" dependencies="4" />
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
