<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="FlatWagon" guid="8407ffd6-fe10-11f1-a21e-02fc00000001" generationTool="PythonFMU 0.7.0" generationDateAndTime="2026-12-22T14:03:51+00:00" variableNamingConvention="structured" description="44-DOF (48 with the three-piece bogie) flat wagon-cargo-track model with a shifted cargo centre of mass (FMI 2.0 Co-Simulation)" author="FlatWagon" license="MIT" version="0.1.0">
	<CoSimulation needsExecutionTool="true" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUstate="true" canSerializeFMUstate="true" modelIdentifier="FlatWagon" canNotUseMemoryManagementFunctions="true"/>
	<UnitDefinitions>
		<Unit name="1">
			<BaseUnit/>
		</Unit>
		<Unit name="1/m">
			<BaseUnit m="-1"/>
		</Unit>
		<Unit name="1/m2">
			<BaseUnit m="-2"/>
		</Unit>
		<Unit name="N">
			<BaseUnit kg="1" m="1" s="-2"/>
		</Unit>
		<Unit name="N*m">
			<BaseUnit kg="1" m="2" s="-2"/>
		</Unit>
		<Unit name="N*m*s/rad">
			<BaseUnit kg="1" m="2" s="-1" rad="-1"/>
		</Unit>
		<Unit name="N*m/rad">
			<BaseUnit kg="1" m="2" s="-2" rad="-1"/>
		</Unit>
		<Unit name="N*s/m">
			<BaseUnit kg="1" s="-1"/>
		</Unit>
		<Unit name="N/m">
			<BaseUnit kg="1" s="-2"/>
		</Unit>
		<Unit name="deg">
			<BaseUnit rad="1" factor="0.017453292519943295"/>
		</Unit>
		<Unit name="kg">
			<BaseUnit kg="1"/>
		</Unit>
		<Unit name="kg*m2">
			<BaseUnit kg="1" m="2"/>
		</Unit>
		<Unit name="m">
			<BaseUnit m="1"/>
		</Unit>
		<Unit name="m/s">
			<BaseUnit m="1" s="-1"/>
			<DisplayUnit name="km/h" factor="3.6"/>
		</Unit>
		<Unit name="m/s2">
			<BaseUnit m="1" s="-2"/>
		</Unit>
		<Unit name="rad">
			<BaseUnit rad="1"/>
		</Unit>
		<Unit name="s">
			<BaseUnit s="1"/>
		</Unit>
	</UnitDefinitions>
	<LogCategories>
		<Category name="logStatusWarning" description="Log messages with fmi2Warning status."/>
		<Category name="logStatusDiscard" description="Log messages with fmi2Discard status."/>
		<Category name="logStatusError" description="Log messages with fmi2Error status."/>
		<Category name="logStatusFatal" description="Log messages with fmi2Fatal status."/>
		<Category name="logAll" description="Log all messages."/>
	</LogCategories>
	<DefaultExperiment startTime="0.0" stopTime="10.0" stepSize="0.001"/>
	<ModelVariables>
		<ScalarVariable name="track.curvature[1]" valueReference="0" description="track curvature at wheelset 1 (positive: curve to the left)" causality="input" variability="continuous">
			<Real unit="1/m" min="-0.02" max="0.02" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="track.curvature[2]" valueReference="1" description="track curvature at wheelset 2 (positive: curve to the left)" causality="input" variability="continuous">
			<Real unit="1/m" min="-0.02" max="0.02" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="track.curvature[3]" valueReference="2" description="track curvature at wheelset 3 (positive: curve to the left)" causality="input" variability="continuous">
			<Real unit="1/m" min="-0.02" max="0.02" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="track.curvature[4]" valueReference="3" description="track curvature at wheelset 4 (positive: curve to the left)" causality="input" variability="continuous">
			<Real unit="1/m" min="-0.02" max="0.02" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="track.superelevation[1]" valueReference="4" description="superelevation (cant) at wheelset 1" causality="input" variability="continuous">
			<Real unit="m" min="-0.25" max="0.25" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="track.superelevation[2]" valueReference="5" description="superelevation (cant) at wheelset 2" causality="input" variability="continuous">
			<Real unit="m" min="-0.25" max="0.25" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="track.superelevation[3]" valueReference="6" description="superelevation (cant) at wheelset 3" causality="input" variability="continuous">
			<Real unit="m" min="-0.25" max="0.25" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="track.superelevation[4]" valueReference="7" description="superelevation (cant) at wheelset 4" causality="input" variability="continuous">
			<Real unit="m" min="-0.25" max="0.25" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="track.eta_v[1].left" valueReference="8" description="vertical irregularity under wheel 1 left" causality="input" variability="continuous">
			<Real unit="m" min="-0.05" max="0.05" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="track.eta_v[1].right" valueReference="9" description="vertical irregularity under wheel 1 right" causality="input" variability="continuous">
			<Real unit="m" min="-0.05" max="0.05" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="track.eta_v[2].left" valueReference="10" description="vertical irregularity under wheel 2 left" causality="input" variability="continuous">
			<Real unit="m" min="-0.05" max="0.05" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="track.eta_v[2].right" valueReference="11" description="vertical irregularity under wheel 2 right" causality="input" variability="continuous">
			<Real unit="m" min="-0.05" max="0.05" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="track.eta_v[3].left" valueReference="12" description="vertical irregularity under wheel 3 left" causality="input" variability="continuous">
			<Real unit="m" min="-0.05" max="0.05" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="track.eta_v[3].right" valueReference="13" description="vertical irregularity under wheel 3 right" causality="input" variability="continuous">
			<Real unit="m" min="-0.05" max="0.05" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="track.eta_v[4].left" valueReference="14" description="vertical irregularity under wheel 4 left" causality="input" variability="continuous">
			<Real unit="m" min="-0.05" max="0.05" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="track.eta_v[4].right" valueReference="15" description="vertical irregularity under wheel 4 right" causality="input" variability="continuous">
			<Real unit="m" min="-0.05" max="0.05" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="track.eta_h[1].left" valueReference="16" description="lateral irregularity under wheel 1 left" causality="input" variability="continuous">
			<Real unit="m" min="-0.05" max="0.05" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="track.eta_h[1].right" valueReference="17" description="lateral irregularity under wheel 1 right" causality="input" variability="continuous">
			<Real unit="m" min="-0.05" max="0.05" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="track.eta_h[2].left" valueReference="18" description="lateral irregularity under wheel 2 left" causality="input" variability="continuous">
			<Real unit="m" min="-0.05" max="0.05" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="track.eta_h[2].right" valueReference="19" description="lateral irregularity under wheel 2 right" causality="input" variability="continuous">
			<Real unit="m" min="-0.05" max="0.05" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="track.eta_h[3].left" valueReference="20" description="lateral irregularity under wheel 3 left" causality="input" variability="continuous">
			<Real unit="m" min="-0.05" max="0.05" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="track.eta_h[3].right" valueReference="21" description="lateral irregularity under wheel 3 right" causality="input" variability="continuous">
			<Real unit="m" min="-0.05" max="0.05" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="track.eta_h[4].left" valueReference="22" description="lateral irregularity under wheel 4 left" causality="input" variability="continuous">
			<Real unit="m" min="-0.05" max="0.05" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="track.eta_h[4].right" valueReference="23" description="lateral irregularity under wheel 4 right" causality="input" variability="continuous">
			<Real unit="m" min="-0.05" max="0.05" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="rail.z[1].left" valueReference="24" description="rail vertical displacement (up) at the contact point of wheel 1 left (external track)" causality="input" variability="continuous">
			<Real unit="m" min="-0.05" max="0.05" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="rail.z[1].right" valueReference="25" description="rail vertical displacement (up) at the contact point of wheel 1 right (external track)" causality="input" variability="continuous">
			<Real unit="m" min="-0.05" max="0.05" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="rail.z[2].left" valueReference="26" description="rail vertical displacement (up) at the contact point of wheel 2 left (external track)" causality="input" variability="continuous">
			<Real unit="m" min="-0.05" max="0.05" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="rail.z[2].right" valueReference="27" description="rail vertical displacement (up) at the contact point of wheel 2 right (external track)" causality="input" variability="continuous">
			<Real unit="m" min="-0.05" max="0.05" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="rail.z[3].left" valueReference="28" description="rail vertical displacement (up) at the contact point of wheel 3 left (external track)" causality="input" variability="continuous">
			<Real unit="m" min="-0.05" max="0.05" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="rail.z[3].right" valueReference="29" description="rail vertical displacement (up) at the contact point of wheel 3 right (external track)" causality="input" variability="continuous">
			<Real unit="m" min="-0.05" max="0.05" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="rail.z[4].left" valueReference="30" description="rail vertical displacement (up) at the contact point of wheel 4 left (external track)" causality="input" variability="continuous">
			<Real unit="m" min="-0.05" max="0.05" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="rail.z[4].right" valueReference="31" description="rail vertical displacement (up) at the contact point of wheel 4 right (external track)" causality="input" variability="continuous">
			<Real unit="m" min="-0.05" max="0.05" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="rail.vz[1].left" valueReference="32" description="rail vertical velocity (up) at the contact point of wheel 1 left (external track)" causality="input" variability="continuous">
			<Real unit="m/s" min="-50" max="50" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="rail.vz[1].right" valueReference="33" description="rail vertical velocity (up) at the contact point of wheel 1 right (external track)" causality="input" variability="continuous">
			<Real unit="m/s" min="-50" max="50" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="rail.vz[2].left" valueReference="34" description="rail vertical velocity (up) at the contact point of wheel 2 left (external track)" causality="input" variability="continuous">
			<Real unit="m/s" min="-50" max="50" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="rail.vz[2].right" valueReference="35" description="rail vertical velocity (up) at the contact point of wheel 2 right (external track)" causality="input" variability="continuous">
			<Real unit="m/s" min="-50" max="50" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="rail.vz[3].left" valueReference="36" description="rail vertical velocity (up) at the contact point of wheel 3 left (external track)" causality="input" variability="continuous">
			<Real unit="m/s" min="-50" max="50" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="rail.vz[3].right" valueReference="37" description="rail vertical velocity (up) at the contact point of wheel 3 right (external track)" causality="input" variability="continuous">
			<Real unit="m/s" min="-50" max="50" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="rail.vz[4].left" valueReference="38" description="rail vertical velocity (up) at the contact point of wheel 4 left (external track)" causality="input" variability="continuous">
			<Real unit="m/s" min="-50" max="50" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="rail.vz[4].right" valueReference="39" description="rail vertical velocity (up) at the contact point of wheel 4 right (external track)" causality="input" variability="continuous">
			<Real unit="m/s" min="-50" max="50" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="rail.y[1].left" valueReference="40" description="rail lateral displacement (left) at the contact point of wheel 1 left (external track)" causality="input" variability="continuous">
			<Real unit="m" min="-0.05" max="0.05" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="rail.y[1].right" valueReference="41" description="rail lateral displacement (left) at the contact point of wheel 1 right (external track)" causality="input" variability="continuous">
			<Real unit="m" min="-0.05" max="0.05" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="rail.y[2].left" valueReference="42" description="rail lateral displacement (left) at the contact point of wheel 2 left (external track)" causality="input" variability="continuous">
			<Real unit="m" min="-0.05" max="0.05" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="rail.y[2].right" valueReference="43" description="rail lateral displacement (left) at the contact point of wheel 2 right (external track)" causality="input" variability="continuous">
			<Real unit="m" min="-0.05" max="0.05" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="rail.y[3].left" valueReference="44" description="rail lateral displacement (left) at the contact point of wheel 3 left (external track)" causality="input" variability="continuous">
			<Real unit="m" min="-0.05" max="0.05" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="rail.y[3].right" valueReference="45" description="rail lateral displacement (left) at the contact point of wheel 3 right (external track)" causality="input" variability="continuous">
			<Real unit="m" min="-0.05" max="0.05" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="rail.y[4].left" valueReference="46" description="rail lateral displacement (left) at the contact point of wheel 4 left (external track)" causality="input" variability="continuous">
			<Real unit="m" min="-0.05" max="0.05" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="rail.y[4].right" valueReference="47" description="rail lateral displacement (left) at the contact point of wheel 4 right (external track)" causality="input" variability="continuous">
			<Real unit="m" min="-0.05" max="0.05" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="rail.vy[1].left" valueReference="48" description="rail lateral velocity (left) at the contact point of wheel 1 left (external track)" causality="input" variability="continuous">
			<Real unit="m/s" min="-50" max="50" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="rail.vy[1].right" valueReference="49" description="rail lateral velocity (left) at the contact point of wheel 1 right (external track)" causality="input" variability="continuous">
			<Real unit="m/s" min="-50" max="50" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="rail.vy[2].left" valueReference="50" description="rail lateral velocity (left) at the contact point of wheel 2 left (external track)" causality="input" variability="continuous">
			<Real unit="m/s" min="-50" max="50" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="rail.vy[2].right" valueReference="51" description="rail lateral velocity (left) at the contact point of wheel 2 right (external track)" causality="input" variability="continuous">
			<Real unit="m/s" min="-50" max="50" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="rail.vy[3].left" valueReference="52" description="rail lateral velocity (left) at the contact point of wheel 3 left (external track)" causality="input" variability="continuous">
			<Real unit="m/s" min="-50" max="50" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="rail.vy[3].right" valueReference="53" description="rail lateral velocity (left) at the contact point of wheel 3 right (external track)" causality="input" variability="continuous">
			<Real unit="m/s" min="-50" max="50" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="rail.vy[4].left" valueReference="54" description="rail lateral velocity (left) at the contact point of wheel 4 left (external track)" causality="input" variability="continuous">
			<Real unit="m/s" min="-50" max="50" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="rail.vy[4].right" valueReference="55" description="rail lateral velocity (left) at the contact point of wheel 4 right (external track)" causality="input" variability="continuous">
			<Real unit="m/s" min="-50" max="50" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="body.x" valueReference="56" description="body longitudinal displacement in the track frame" causality="output" variability="continuous" initial="calculated">
			<Real unit="m"/>
		</ScalarVariable>
		<ScalarVariable name="body.y" valueReference="57" description="body lateral displacement in the track frame" causality="output" variability="continuous" initial="calculated">
			<Real unit="m"/>
		</ScalarVariable>
		<ScalarVariable name="body.z" valueReference="58" description="body vertical displacement in the track frame" causality="output" variability="continuous" initial="calculated">
			<Real unit="m"/>
		</ScalarVariable>
		<ScalarVariable name="body.roll" valueReference="59" description="body roll angle theta" causality="output" variability="continuous" initial="calculated">
			<Real unit="rad"/>
		</ScalarVariable>
		<ScalarVariable name="body.pitch" valueReference="60" description="body pitch angle phi" causality="output" variability="continuous" initial="calculated">
			<Real unit="rad"/>
		</ScalarVariable>
		<ScalarVariable name="body.yaw" valueReference="61" description="body yaw angle psi" causality="output" variability="continuous" initial="calculated">
			<Real unit="rad"/>
		</ScalarVariable>
		<ScalarVariable name="body.ay" valueReference="62" description="lateral acceleration at the body centre of mass as an accelerometer on the body reads it" causality="output" variability="continuous" initial="calculated">
			<Real unit="m/s2"/>
		</ScalarVariable>
		<ScalarVariable name="body.az" valueReference="63" description="vertical acceleration at the body centre of mass as an accelerometer on the body reads it" causality="output" variability="continuous" initial="calculated">
			<Real unit="m/s2"/>
		</ScalarVariable>
		<ScalarVariable name="cargo.y" valueReference="64" description="cargo lateral displacement y_g" causality="output" variability="continuous" initial="calculated">
			<Real unit="m"/>
		</ScalarVariable>
		<ScalarVariable name="cargo.yaw" valueReference="65" description="cargo yaw angle psi_g" causality="output" variability="continuous" initial="calculated">
			<Real unit="rad"/>
		</ScalarVariable>
		<ScalarVariable name="cargo.force[1]" valueReference="66" description="force in cargo securing element 1 (S_g1)" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="cargo.force[2]" valueReference="67" description="force in cargo securing element 2 (S_g2)" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="cargo.force[3]" valueReference="68" description="force in cargo securing element 3 (S_g3)" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="cargo.force[4]" valueReference="69" description="force in cargo securing element 4 (S_g4)" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="bogie.yaw[1]" valueReference="70" description="yaw of bogie 1 (psi_1)" causality="output" variability="continuous" initial="calculated">
			<Real unit="rad"/>
		</ScalarVariable>
		<ScalarVariable name="bogie.yaw[2]" valueReference="71" description="yaw of bogie 2 (psi_2)" causality="output" variability="continuous" initial="calculated">
			<Real unit="rad"/>
		</ScalarVariable>
		<ScalarVariable name="sideframe.yaw[1]" valueReference="72" description="yaw of the side frames of bogie 1 (psi_f1)" causality="output" variability="continuous" initial="calculated">
			<Real unit="rad"/>
		</ScalarVariable>
		<ScalarVariable name="sideframe.yaw[2]" valueReference="73" description="yaw of the side frames of bogie 2 (psi_f2)" causality="output" variability="continuous" initial="calculated">
			<Real unit="rad"/>
		</ScalarVariable>
		<ScalarVariable name="wheelset.y[1]" valueReference="74" description="lateral displacement of wheelset 1" causality="output" variability="continuous" initial="calculated">
			<Real unit="m"/>
		</ScalarVariable>
		<ScalarVariable name="wheelset.yaw[1]" valueReference="75" description="yaw angle of wheelset 1" causality="output" variability="continuous" initial="calculated">
			<Real unit="rad"/>
		</ScalarVariable>
		<ScalarVariable name="wheelset.roll[1]" valueReference="76" description="roll angle of wheelset 1" causality="output" variability="continuous" initial="calculated">
			<Real unit="rad"/>
		</ScalarVariable>
		<ScalarVariable name="wheelset.y[2]" valueReference="77" description="lateral displacement of wheelset 2" causality="output" variability="continuous" initial="calculated">
			<Real unit="m"/>
		</ScalarVariable>
		<ScalarVariable name="wheelset.yaw[2]" valueReference="78" description="yaw angle of wheelset 2" causality="output" variability="continuous" initial="calculated">
			<Real unit="rad"/>
		</ScalarVariable>
		<ScalarVariable name="wheelset.roll[2]" valueReference="79" description="roll angle of wheelset 2" causality="output" variability="continuous" initial="calculated">
			<Real unit="rad"/>
		</ScalarVariable>
		<ScalarVariable name="wheelset.y[3]" valueReference="80" description="lateral displacement of wheelset 3" causality="output" variability="continuous" initial="calculated">
			<Real unit="m"/>
		</ScalarVariable>
		<ScalarVariable name="wheelset.yaw[3]" valueReference="81" description="yaw angle of wheelset 3" causality="output" variability="continuous" initial="calculated">
			<Real unit="rad"/>
		</ScalarVariable>
		<ScalarVariable name="wheelset.roll[3]" valueReference="82" description="roll angle of wheelset 3" causality="output" variability="continuous" initial="calculated">
			<Real unit="rad"/>
		</ScalarVariable>
		<ScalarVariable name="wheelset.y[4]" valueReference="83" description="lateral displacement of wheelset 4" causality="output" variability="continuous" initial="calculated">
			<Real unit="m"/>
		</ScalarVariable>
		<ScalarVariable name="wheelset.yaw[4]" valueReference="84" description="yaw angle of wheelset 4" causality="output" variability="continuous" initial="calculated">
			<Real unit="rad"/>
		</ScalarVariable>
		<ScalarVariable name="wheelset.roll[4]" valueReference="85" description="roll angle of wheelset 4" causality="output" variability="continuous" initial="calculated">
			<Real unit="rad"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.Q[1].left" valueReference="86" description="vertical wheel-rail force (positive in compression), wheel 1 left" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.Y[1].left" valueReference="87" description="lateral force of the rail on the wheel (positive to the left), wheel 1 left" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.YQ[1].left" valueReference="88" description="ratio Y/Q, wheel 1 left" causality="output" variability="continuous" initial="calculated">
			<Real unit="1"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.Q[1].right" valueReference="89" description="vertical wheel-rail force (positive in compression), wheel 1 right" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.Y[1].right" valueReference="90" description="lateral force of the rail on the wheel (positive to the left), wheel 1 right" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.YQ[1].right" valueReference="91" description="ratio Y/Q, wheel 1 right" causality="output" variability="continuous" initial="calculated">
			<Real unit="1"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.Q[2].left" valueReference="92" description="vertical wheel-rail force (positive in compression), wheel 2 left" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.Y[2].left" valueReference="93" description="lateral force of the rail on the wheel (positive to the left), wheel 2 left" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.YQ[2].left" valueReference="94" description="ratio Y/Q, wheel 2 left" causality="output" variability="continuous" initial="calculated">
			<Real unit="1"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.Q[2].right" valueReference="95" description="vertical wheel-rail force (positive in compression), wheel 2 right" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.Y[2].right" valueReference="96" description="lateral force of the rail on the wheel (positive to the left), wheel 2 right" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.YQ[2].right" valueReference="97" description="ratio Y/Q, wheel 2 right" causality="output" variability="continuous" initial="calculated">
			<Real unit="1"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.Q[3].left" valueReference="98" description="vertical wheel-rail force (positive in compression), wheel 3 left" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.Y[3].left" valueReference="99" description="lateral force of the rail on the wheel (positive to the left), wheel 3 left" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.YQ[3].left" valueReference="100" description="ratio Y/Q, wheel 3 left" causality="output" variability="continuous" initial="calculated">
			<Real unit="1"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.Q[3].right" valueReference="101" description="vertical wheel-rail force (positive in compression), wheel 3 right" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.Y[3].right" valueReference="102" description="lateral force of the rail on the wheel (positive to the left), wheel 3 right" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.YQ[3].right" valueReference="103" description="ratio Y/Q, wheel 3 right" causality="output" variability="continuous" initial="calculated">
			<Real unit="1"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.Q[4].left" valueReference="104" description="vertical wheel-rail force (positive in compression), wheel 4 left" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.Y[4].left" valueReference="105" description="lateral force of the rail on the wheel (positive to the left), wheel 4 left" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.YQ[4].left" valueReference="106" description="ratio Y/Q, wheel 4 left" causality="output" variability="continuous" initial="calculated">
			<Real unit="1"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.Q[4].right" valueReference="107" description="vertical wheel-rail force (positive in compression), wheel 4 right" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.Y[4].right" valueReference="108" description="lateral force of the rail on the wheel (positive to the left), wheel 4 right" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.YQ[4].right" valueReference="109" description="ratio Y/Q, wheel 4 right" causality="output" variability="continuous" initial="calculated">
			<Real unit="1"/>
		</ScalarVariable>
		<ScalarVariable name="safety.derailment_coefficient" valueReference="110" description="minimum over the wheels of the derailment stability coefficient K" causality="output" variability="continuous" initial="calculated">
			<Real unit="1"/>
		</ScalarVariable>
		<ScalarVariable name="safety.max_YQ" valueReference="111" description="maximum over the wheels of Y/Q toward the flange" causality="output" variability="continuous" initial="calculated">
			<Real unit="1"/>
		</ScalarVariable>
		<ScalarVariable name="position.s" valueReference="112" description="distance travelled" causality="output" variability="continuous" initial="calculated">
			<Real unit="m"/>
		</ScalarVariable>
		<ScalarVariable name="body.ay_bogie[1]" valueReference="113" description="lateral acceleration of the body over the pivot of bogie 1 as an accelerometer on the body reads it" causality="output" variability="continuous" initial="calculated">
			<Real unit="m/s2"/>
		</ScalarVariable>
		<ScalarVariable name="body.az_bogie[1]" valueReference="114" description="vertical acceleration of the body over the pivot of bogie 1 as an accelerometer on the body reads it" causality="output" variability="continuous" initial="calculated">
			<Real unit="m/s2"/>
		</ScalarVariable>
		<ScalarVariable name="body.ay_bogie[2]" valueReference="115" description="lateral acceleration of the body over the pivot of bogie 2 as an accelerometer on the body reads it" causality="output" variability="continuous" initial="calculated">
			<Real unit="m/s2"/>
		</ScalarVariable>
		<ScalarVariable name="body.az_bogie[2]" valueReference="116" description="vertical acceleration of the body over the pivot of bogie 2 as an accelerometer on the body reads it" causality="output" variability="continuous" initial="calculated">
			<Real unit="m/s2"/>
		</ScalarVariable>
		<ScalarVariable name="wheelset.frame_force[1]" valueReference="117" description="frame force: lateral force of wheelset 1 on the bogie frame through its axle boxes (positive to the left)" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="wheelset.frame_force[2]" valueReference="118" description="frame force: lateral force of wheelset 2 on the bogie frame through its axle boxes (positive to the left)" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="wheelset.frame_force[3]" valueReference="119" description="frame force: lateral force of wheelset 3 on the bogie frame through its axle boxes (positive to the left)" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="wheelset.frame_force[4]" valueReference="120" description="frame force: lateral force of wheelset 4 on the bogie frame through its axle boxes (positive to the left)" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="body.ay_filtered" valueReference="121" description="body.ay band-limited to 0-20 Hz (two first-order low-pass stages, -3 dB at 20 Hz)" causality="output" variability="continuous" initial="calculated">
			<Real unit="m/s2"/>
		</ScalarVariable>
		<ScalarVariable name="body.az_filtered" valueReference="122" description="body.az band-limited to 0-20 Hz (two first-order low-pass stages, -3 dB at 20 Hz)" causality="output" variability="continuous" initial="calculated">
			<Real unit="m/s2"/>
		</ScalarVariable>
		<ScalarVariable name="rail.Q[1].left" valueReference="123" description="vertical force of the wheel on the rail (positive downward; = wheel.Q), wheel 1 left (for a track model)" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="rail.Q[1].right" valueReference="124" description="vertical force of the wheel on the rail (positive downward; = wheel.Q), wheel 1 right (for a track model)" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="rail.Q[2].left" valueReference="125" description="vertical force of the wheel on the rail (positive downward; = wheel.Q), wheel 2 left (for a track model)" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="rail.Q[2].right" valueReference="126" description="vertical force of the wheel on the rail (positive downward; = wheel.Q), wheel 2 right (for a track model)" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="rail.Q[3].left" valueReference="127" description="vertical force of the wheel on the rail (positive downward; = wheel.Q), wheel 3 left (for a track model)" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="rail.Q[3].right" valueReference="128" description="vertical force of the wheel on the rail (positive downward; = wheel.Q), wheel 3 right (for a track model)" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="rail.Q[4].left" valueReference="129" description="vertical force of the wheel on the rail (positive downward; = wheel.Q), wheel 4 left (for a track model)" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="rail.Q[4].right" valueReference="130" description="vertical force of the wheel on the rail (positive downward; = wheel.Q), wheel 4 right (for a track model)" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="rail.Y[1].left" valueReference="131" description="lateral force of the wheel on the rail (positive to the left; = -wheel.Y), wheel 1 left (for a track model)" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="rail.Y[1].right" valueReference="132" description="lateral force of the wheel on the rail (positive to the left; = -wheel.Y), wheel 1 right (for a track model)" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="rail.Y[2].left" valueReference="133" description="lateral force of the wheel on the rail (positive to the left; = -wheel.Y), wheel 2 left (for a track model)" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="rail.Y[2].right" valueReference="134" description="lateral force of the wheel on the rail (positive to the left; = -wheel.Y), wheel 2 right (for a track model)" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="rail.Y[3].left" valueReference="135" description="lateral force of the wheel on the rail (positive to the left; = -wheel.Y), wheel 3 left (for a track model)" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="rail.Y[3].right" valueReference="136" description="lateral force of the wheel on the rail (positive to the left; = -wheel.Y), wheel 3 right (for a track model)" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="rail.Y[4].left" valueReference="137" description="lateral force of the wheel on the rail (positive to the left; = -wheel.Y), wheel 4 left (for a track model)" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="rail.Y[4].right" valueReference="138" description="lateral force of the wheel on the rail (positive to the left; = -wheel.Y), wheel 4 right (for a track model)" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="wheelset.s[1]" valueReference="139" description="track position of wheelset 1 (its contact points)" causality="output" variability="continuous" initial="calculated">
			<Real unit="m"/>
		</ScalarVariable>
		<ScalarVariable name="wheelset.s[2]" valueReference="140" description="track position of wheelset 2 (its contact points)" causality="output" variability="continuous" initial="calculated">
			<Real unit="m"/>
		</ScalarVariable>
		<ScalarVariable name="wheelset.s[3]" valueReference="141" description="track position of wheelset 3 (its contact points)" causality="output" variability="continuous" initial="calculated">
			<Real unit="m"/>
		</ScalarVariable>
		<ScalarVariable name="wheelset.s[4]" valueReference="142" description="track position of wheelset 4 (its contact points)" causality="output" variability="continuous" initial="calculated">
			<Real unit="m"/>
		</ScalarVariable>
		<ScalarVariable name="speed" valueReference="143" description="running speed (v)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="m/s" displayUnit="km/h" min="1" max="60" start="22.22222222222222"/>
		</ScalarVariable>
		<ScalarVariable name="gravity" valueReference="144" description="gravitational acceleration (g)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="m/s2" min="9.699999999999999" max="9.9" start="9.81"/>
		</ScalarVariable>
		<ScalarVariable name="wagon.half_base" valueReference="145" description="half the wagon base 2ℓ = 9.72 m (ℓ)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="m" min="1" max="15" start="4.86"/>
		</ScalarVariable>
		<ScalarVariable name="bogie.half_wheelbase" valueReference="146" description="half the bogie wheelbase 2ℓ₁ = 1.85 m (ℓ₁)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="m" min="0.5" max="2" start="0.925"/>
		</ScalarVariable>
		<ScalarVariable name="bogie.model" valueReference="147" description="bogie model: 0 the paper's (eq. 9: both wheelsets yaw with the bolster; the warp restrained elastically), 1 three-piece (each wheelset yaws in its pedestals: clearance, friction and jaws; the wedges restrain the warp by friction, φ_y·a_w times the spring-set force)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="1" min="0" max="1" start="1"/>
		</ScalarVariable>
		<ScalarVariable name="suspension.half_spacing" valueReference="148" description="half the lateral distance of spring sets and axle boxes (2b = 2b₁ = 2.036 m) (b, b₁)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="m" min="0.5" max="1.5" start="1.018"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.half_contact_spacing" valueReference="149" description="half the distance between wheel rolling circles (2b₂ = 1.58 m) (b₂)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="m" min="0.6" max="1" start="0.79"/>
		</ScalarVariable>
		<ScalarVariable name="track.half_rail_spacing" valueReference="150" description="half the rail-centre distance used for the cant angle (2b₀ = 1.6 m) (b₀)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="m" min="0.6" max="1" start="0.8"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.radius" valueReference="151" description="wheel rolling radius (new 950 mm wheel) (r)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="m" min="0.3" max="0.6" start="0.475"/>
		</ScalarVariable>
		<ScalarVariable name="body.height" valueReference="152" description="body centre of mass above rail" causality="parameter" variability="fixed" initial="exact">
			<Real unit="m" min="0.5" max="3" start="1.05"/>
		</ScalarVariable>
		<ScalarVariable name="body.height_above_springs" valueReference="153" description="body centre of mass above the bolster spring plane (h_w)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="m" min="0" max="2" start="0.55"/>
		</ScalarVariable>
		<ScalarVariable name="body.mass" valueReference="154" description="body mass (tare minus two bogies) (m)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="kg" min="1000" max="100000" start="11800"/>
		</ScalarVariable>
		<ScalarVariable name="body.inertia_x" valueReference="155" description="body roll inertia (I_x)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="kg*m2" min="1000" max="1000000" start="8000"/>
		</ScalarVariable>
		<ScalarVariable name="body.inertia_y" valueReference="156" description="body pitch inertia (I_y)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="kg*m2" min="10000" max="10000000" start="177000"/>
		</ScalarVariable>
		<ScalarVariable name="body.inertia_z" valueReference="157" description="body yaw inertia (I_z)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="kg*m2" min="10000" max="10000000" start="184000"/>
		</ScalarVariable>
		<ScalarVariable name="cargo.mass" valueReference="158" description="cargo mass (1 kg: the empty wagon; the cargo's own coordinates need a mass) (m_g)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="kg" min="1" max="100000" start="63000"/>
		</ScalarVariable>
		<ScalarVariable name="cargo.inertia_x" valueReference="159" description="cargo roll inertia (I_xg)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="kg*m2" min="0.1" max="10000000" start="54000"/>
		</ScalarVariable>
		<ScalarVariable name="cargo.inertia_y" valueReference="160" description="cargo pitch inertia (I_yg)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="kg*m2" min="0.1" max="10000000" start="357000"/>
		</ScalarVariable>
		<ScalarVariable name="cargo.inertia_z" valueReference="161" description="cargo yaw inertia (I_zg)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="kg*m2" min="0.1" max="10000000" start="369000"/>
		</ScalarVariable>
		<ScalarVariable name="cargo.shift_x" valueReference="162" description="longitudinal shift of the cargo centre of mass, + toward the front (A_x)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="m" min="-4" max="4" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="cargo.shift_y" valueReference="163" description="lateral shift of the cargo centre of mass, + to the left (A_y)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="m" min="-0.5" max="0.5" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="cargo.height" valueReference="164" description="cargo centre of mass above rail" causality="parameter" variability="fixed" initial="exact">
			<Real unit="m" min="0.5" max="5" start="2.3"/>
		</ScalarVariable>
		<ScalarVariable name="securing.stiffness" valueReference="165" description="lateral stiffness of each of the 4 cargo securing elements (k_g)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N/m" min="10000" max="1000000000" start="5000000"/>
		</ScalarVariable>
		<ScalarVariable name="securing.damping" valueReference="166" description="damping of each securing element (β_g)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N*s/m" min="0" max="10000000" start="20000"/>
		</ScalarVariable>
		<ScalarVariable name="securing.half_spacing" valueReference="167" description="half the distance 2ℓ_g between front and rear securing elements (ℓ_g)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="m" min="0.1" max="10" start="3"/>
		</ScalarVariable>
		<ScalarVariable name="bolster.mass" valueReference="168" description="bolster mass (m_bl)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="kg" min="50" max="5000" start="600"/>
		</ScalarVariable>
		<ScalarVariable name="bolster.inertia_x" valueReference="169" description="bolster roll inertia (I_xbl)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="kg*m2" min="1" max="10000" start="290"/>
		</ScalarVariable>
		<ScalarVariable name="bolster.inertia_y" valueReference="170" description="bolster pitch inertia (I_ybl)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="kg*m2" min="1" max="10000" start="30"/>
		</ScalarVariable>
		<ScalarVariable name="bolster.inertia_z" valueReference="171" description="bolster yaw inertia (I_zbl)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="kg*m2" min="1" max="10000" start="290"/>
		</ScalarVariable>
		<ScalarVariable name="sideframe.mass" valueReference="172" description="side frame mass (m_f)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="kg" min="50" max="5000" start="400"/>
		</ScalarVariable>
		<ScalarVariable name="sideframe.inertia_y" valueReference="173" description="side frame pitch inertia (I_yf)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="kg*m2" min="1" max="10000" start="230"/>
		</ScalarVariable>
		<ScalarVariable name="sideframe.inertia_z" valueReference="174" description="side frame yaw inertia (I_zf)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="kg*m2" min="1" max="10000" start="230"/>
		</ScalarVariable>
		<ScalarVariable name="wheelset.mass" valueReference="175" description="wheelset with axle boxes (m_k)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="kg" min="200" max="5000" start="1550"/>
		</ScalarVariable>
		<ScalarVariable name="wheelset.inertia_x" valueReference="176" description="wheelset roll and yaw inertia (I_xk = I_zk)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="kg*m2" min="50" max="10000" start="850"/>
		</ScalarVariable>
		<ScalarVariable name="wheelset.inertia_y" valueReference="177" description="wheelset spin inertia (I_yk)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="kg*m2" min="10" max="10000" start="110"/>
		</ScalarVariable>
		<ScalarVariable name="central.stiffness_z" valueReference="178" description="vertical stiffness per spring set (k_cz)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N/m" min="1000000" max="100000000" start="3930000"/>
		</ScalarVariable>
		<ScalarVariable name="central.stiffness_y" valueReference="179" description="lateral stiffness per spring set (k_cy)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N/m" min="10000" max="100000000" start="2000000"/>
		</ScalarVariable>
		<ScalarVariable name="central.stiffness_yaw" valueReference="180" description="bolster-side frame yaw (warp) stiffness per side (k_cψ)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N*m/rad" min="0" max="100000000" start="1000000"/>
		</ScalarVariable>
		<ScalarVariable name="central.friction_law" valueReference="181" description="wedge friction law: 1 load-proportional (φ times the spring-set force, the 18-100's spring-loaded wedges), 0 constant (F_cz, F_cy as in the paper's eq. 51)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="1" min="0" max="1" start="1"/>
		</ScalarVariable>
		<ScalarVariable name="central.friction_z" valueReference="182" description="wedge dry friction per spring set, vertical (constant law; the load-proportional law gives it at the loaded static load) (F_cz)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N" min="0" max="200000" start="18600"/>
		</ScalarVariable>
		<ScalarVariable name="central.friction_y" valueReference="183" description="wedge dry friction per spring set, lateral (constant law) (F_cy)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N" min="0" max="200000" start="10000"/>
		</ScalarVariable>
		<ScalarVariable name="central.friction_coefficient_z" valueReference="184" description="relative wedge friction, vertical: friction limit / compressive spring-set force (load-proportional law); F_cz at the loaded static 186.4 kN, within the 0.08-0.12 of the 18-100 wedge damper (φ_z)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="1" min="0" max="1" start="0.099790761307"/>
		</ScalarVariable>
		<ScalarVariable name="central.friction_coefficient_y" valueReference="185" description="relative wedge friction, lateral (load-proportional law): F_cy at the loaded static set force (φ_y)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="1" min="0" max="1" start="0.053650946939"/>
		</ScalarVariable>
		<ScalarVariable name="central.friction_yaw" valueReference="186" description="bolster-side frame yaw dry friction per side (F_cψ)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N*m" min="0" max="100000" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="central.wedge_lever" valueReference="187" description="half the longitudinal distance of a spring set's two wedges: the lever of their lateral friction against the warp of a three-piece bogie (the ≈ ±0.2 m of k_cψ,ps) (a_w)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="m" min="0" max="0.5" start="0.2"/>
		</ScalarVariable>
		<ScalarVariable name="central.preslip_stiffness_z" valueReference="188" description="wedge pre-slip stiffness, vertical: the wedge, column wear plates and bolster pocket deflect ≈ 0.2 mm before the wedge slides at F_cz (18.6 kN / 0.2 mm ≈ 1e8) (k_cz,ps)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N/m" min="10000" max="100000000000" start="100000000"/>
		</ScalarVariable>
		<ScalarVariable name="central.preslip_stiffness_y" valueReference="189" description="wedge pre-slip stiffness, lateral: ≈ 0.2 mm at F_cy (10 kN / 0.2 mm) (k_cy,ps)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N/m" min="10000" max="100000000000" start="50000000"/>
		</ScalarVariable>
		<ScalarVariable name="central.preslip_stiffness_yaw" valueReference="190" description="bolster-side frame yaw pre-slip stiffness: the two wedges' lateral pre-slip stiffness at their ≈ ±0.2 m lever arm (2·5e7·0.2²) (k_cψ,ps)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N*m/rad" min="10000" max="100000000000" start="4000000"/>
		</ScalarVariable>
		<ScalarVariable name="central.damping_z" valueReference="191" description="viscous damping per spring set, vertical (β_cz)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N*s/m" min="0" max="1000000" start="10000"/>
		</ScalarVariable>
		<ScalarVariable name="central.damping_y" valueReference="192" description="viscous damping per spring set, lateral (β_cy)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N*s/m" min="0" max="1000000" start="10000"/>
		</ScalarVariable>
		<ScalarVariable name="central.damping_yaw" valueReference="193" description="viscous yaw damping per side (β_cψ)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N*m*s/rad" min="0" max="1000000" start="1000"/>
		</ScalarVariable>
		<ScalarVariable name="centre_plate.friction_law" valueReference="194" description="centre-plate turning resistance: 0 the constant S_ψ of eq. (53), 1 follows the loads (μ_cp·N_plate·⅔r_cp of the bowl under its instantaneous load plus μ_sb·N_sb·b_sb of a closed side bearer)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="1" min="0" max="1" start="1"/>
		</ScalarVariable>
		<ScalarVariable name="centre_plate.friction_moment" valueReference="195" description="centre-plate and side-bearing friction moment per bogie, eq. (53) (constant law; the load-following law gives it at the loaded static plate load) (S_ψ)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N*m" min="0" max="100000" start="9000"/>
		</ScalarVariable>
		<ScalarVariable name="centre_plate.friction_coefficient" valueReference="196" description="bowl friction coefficient (load-following law): S_ψ at the loaded static plate load with the friction radius ⅔ r_cp of a uniformly pressed flat plate; 0.245, dry steel on steel (μ_cp)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="1" min="0" max="1" start="0.245302457931"/>
		</ScalarVariable>
		<ScalarVariable name="centre_plate.preslip_stiffness" valueReference="197" description="centre-plate pre-slip stiffness: ≈ 0.07 mm of elastic slip at the plate's ≈ 0.15 m friction radius (0.45 mrad) before it turns at S_ψ (9 kN·m / 0.45 mrad) (k_ψ,ps)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N*m/rad" min="10000" max="100000000000" start="20000000"/>
		</ScalarVariable>
		<ScalarVariable name="centre_plate.height" valueReference="198" description="centre-plate bearing surface above rail (the pivot of the body on the bolster)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="m" min="0.3" max="1.5" start="0.806"/>
		</ScalarVariable>
		<ScalarVariable name="centre_plate.radius" valueReference="199" description="centre-bowl radius: the plate's face starts to lift at a roll moment of load times r_cp/3, the body tips about the bowl's edge at load times r_cp (r_cp)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="m" min="0.01" max="0.5" start="0.15"/>
		</ScalarVariable>
		<ScalarVariable name="centre_plate.roll_stiffness" valueReference="200" description="roll stiffness of the centre plate with its whole face bearing (contact and bolster flexure) (k_cp)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N*m/rad" min="100000" max="1000000000" start="30000000"/>
		</ScalarVariable>
		<ScalarVariable name="centre_plate.roll_damping" valueReference="201" description="viscous roll damping of body on bolster (≈ 20 % of critical for the bolster's roll on k_cp) (β_cp)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N*m*s/rad" min="0" max="10000000" start="40000"/>
		</ScalarVariable>
		<ScalarVariable name="side_bearer.half_spacing" valueReference="202" description="half the side-bearer spacing 2b_sb = 1.524 m (b_sb)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="m" min="0.3" max="1.2" start="0.762"/>
		</ScalarVariable>
		<ScalarVariable name="side_bearer.gap" valueReference="203" description="vertical clearance between body and bogie side bearer, per side" causality="parameter" variability="fixed" initial="exact">
			<Real unit="m" min="0" max="0.05" start="0.005"/>
		</ScalarVariable>
		<ScalarVariable name="side_bearer.stiffness" valueReference="204" description="contact stiffness of a closed side bearer (rigid cap on the bolster) (k_sb)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N/m" min="100000" max="10000000000" start="50000000"/>
		</ScalarVariable>
		<ScalarVariable name="side_bearer.friction_coefficient" valueReference="205" description="friction coefficient of a closed side bearer (steel cap on the body's wear plate): its turning resistance μ_sb·N_sb·b_sb about the centre plate (load-following law) (μ_sb)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="1" min="0" max="1" start="0.25"/>
		</ScalarVariable>
		<ScalarVariable name="axlebox.stiffness_z" valueReference="206" description="axle box vertical stiffness (k_fz)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N/m" min="10000000" max="10000000000" start="2000000000"/>
		</ScalarVariable>
		<ScalarVariable name="axlebox.stiffness_y" valueReference="207" description="axle box lateral stiffness (k_fy)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N/m" min="100000" max="1000000000" start="5000000"/>
		</ScalarVariable>
		<ScalarVariable name="axlebox.stiffness_yaw" valueReference="208" description="side frame-wheelset yaw stiffness (k_fψ)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N*m/rad" min="0" max="1000000000" start="5000000"/>
		</ScalarVariable>
		<ScalarVariable name="axlebox.friction_z" valueReference="209" description="axle box vertical dry friction (F_fz)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N" min="0" max="200000" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="axlebox.friction_y" valueReference="210" description="axle box lateral dry friction (F_fy)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N" min="0" max="200000" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="axlebox.friction_yaw" valueReference="211" description="axle box yaw dry friction (F_fψ)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N*m" min="0" max="100000" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="axlebox.preslip_stiffness_z" valueReference="212" description="axle box vertical pre-slip stiffness (as stiff as the nearly rigid axle box, k_fz) (k_fz,ps)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N/m" min="10000" max="100000000000" start="2000000000"/>
		</ScalarVariable>
		<ScalarVariable name="axlebox.preslip_stiffness_y" valueReference="213" description="axle box lateral pre-slip stiffness (adapter-pedestal contact, 20 k_fy) (k_fy,ps)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N/m" min="10000" max="100000000000" start="100000000"/>
		</ScalarVariable>
		<ScalarVariable name="axlebox.preslip_stiffness_yaw" valueReference="214" description="axle box yaw pre-slip stiffness (10 k_fψ) (k_fψ,ps)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N*m/rad" min="10000" max="100000000000" start="50000000"/>
		</ScalarVariable>
		<ScalarVariable name="axlebox.damping_z" valueReference="215" description="axle box vertical damping (≈ 15 % of critical for the nearly rigid axle box mode) (β_fz)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N*s/m" min="0" max="10000000" start="200000"/>
		</ScalarVariable>
		<ScalarVariable name="axlebox.damping_y" valueReference="216" description="axle box lateral damping (β_fy)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N*s/m" min="0" max="1000000" start="5000"/>
		</ScalarVariable>
		<ScalarVariable name="axlebox.damping_yaw" valueReference="217" description="axle box yaw damping (β_fψ)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N*m*s/rad" min="0" max="1000000" start="1000"/>
		</ScalarVariable>
		<ScalarVariable name="pedestal.friction_coefficient" valueReference="218" description="friction of the axle box sliding along the side frame's pedestal roof under its vertical load (μ_ped)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="1" min="0" max="1" start="0.2"/>
		</ScalarVariable>
		<ScalarVariable name="pedestal.clearance" valueReference="219" description="longitudinal clearance between axle box and pedestal jaw, per side (c_ped)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="m" min="0" max="0.02" start="0.003"/>
		</ScalarVariable>
		<ScalarVariable name="pedestal.stop_stiffness" valueReference="220" description="stiffness of a pedestal jaw against the axle box once the clearance has closed (not above the pre-slip stiffness: the stepper's iteration matrix carries that one) (k_ped)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N/m" min="100000" max="1000000000" start="50000000"/>
		</ScalarVariable>
		<ScalarVariable name="pedestal.preslip_stiffness" valueReference="221" description="pre-slip stiffness of the axle box on its pedestal roof (as the lateral one, k_fy,ps) (k_ped,ps)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N/m" min="10000" max="100000000000" start="100000000"/>
		</ScalarVariable>
		<ScalarVariable name="pedestal.damping" valueReference="222" description="longitudinal viscous damping of the axle box in its pedestal (as the lateral β_fy) (β_ped)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N*s/m" min="0" max="1000000" start="5000"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.conicity" valueReference="223" description="tread conicity of the paper's profile (contact.profile = 0, new 1:20 tread); on a profile pair the contact does not use it (only the linear analysis' kinematic wavelength and the stability verdict's amplitude window) (μ₀)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="1" min="0.01" max="0.5" start="0.05"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.flange_clearance" valueReference="224" description="flange clearance per side (δ)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="m" min="0" max="0.02" start="0.007"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.flange_coefficient" valueReference="225" description="cubic flange-stiffening coefficient of eq. (24) (α₁)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="1/m2" min="0" max="10000000" start="60000"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.flange_height" valueReference="226" description="flange height: a radius gain beyond it is a wheel climb (derailment)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="m" min="0.01" max="0.05" start="0.028"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.flange_angle" valueReference="227" description="flange angle for the derailment stability coefficient (β)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="deg" min="30" max="85" start="60"/>
		</ScalarVariable>
		<ScalarVariable name="contact.friction" valueReference="228" description="wheel-rail friction coefficient (f_fr)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="1" min="0.01" max="1" start="0.25"/>
		</ScalarVariable>
		<ScalarVariable name="contact.creep_scale" valueReference="229" description="multiplier on the creep coefficient of eq. (29) (1 = the paper's formula)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="1" min="0.01" max="2" start="1"/>
		</ScalarVariable>
		<ScalarVariable name="contact.profile" valueReference="230" description="wheel/rail profile pair: 0 the paper's formula (eq. 24, wheel.conicity ...), else a shipped pair's contact tables (wheel.radius and wheel.half_contact_spacing then the pair's)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="1" min="0" max="4" start="2"/>
		</ScalarVariable>
		<ScalarVariable name="contact.creep_law" valueReference="231" description="creep law: 0 Carter / eq. (29), 1 Hertz ellipse + Kalker coefficients + Polach saturation (needs a profile pair)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="1" min="0" max="1" start="1"/>
		</ScalarVariable>
		<ScalarVariable name="track.stiffness_z" valueReference="232" description="vertical track stiffness per rail under one wheel (from 10 MN/m, a very soft track: below it the static wheel load sinks the rail by more than 10 mm, which the rigid profile pair's contact does not describe; at 2 MN/m the default pair has no static equilibrium) (k_z)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N/m" min="10000000" max="1000000000" start="70000000"/>
		</ScalarVariable>
		<ScalarVariable name="track.stiffness_y" valueReference="233" description="lateral track stiffness per rail under one wheel (k_y)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N/m" min="1000000" max="1000000000" start="30000000"/>
		</ScalarVariable>
		<ScalarVariable name="track.dissipation" valueReference="234" description="track dissipation: damping = χ·stiffness (χ)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="s" min="0" max="0.1" start="0.0015"/>
		</ScalarVariable>
		<ScalarVariable name="track.inertia_z" valueReference="235" description="vertical inertial track coefficient (a_pz)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="kg" min="0" max="10000" start="500"/>
		</ScalarVariable>
		<ScalarVariable name="track.inertia_y" valueReference="236" description="lateral inertial track coefficient (a_py)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="kg" min="0" max="10000" start="200"/>
		</ScalarVariable>
		<ScalarVariable name="track.rail_mass" valueReference="237" description="lateral rail mass under one wheel (m_p)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="kg" min="10" max="10000" start="150"/>
		</ScalarVariable>
		<ScalarVariable name="track.model" valueReference="238" description="track model: 0 internal (the rail masses and track springs above), 1 external (a track model coupled through the rail.* inputs and outputs; the wheel meets its rail through the Hertz contact stiffness, docs/fmu.md)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="1" min="0" max="1" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="contact.rail_crown_radius" valueReference="239" description="transverse radius of the rail head's running surface (R65, GOST R 51685: 300 mm), for the Hertz contact stiffness of the external track (R_r)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="m" min="0.05" max="2" start="0.3"/>
		</ScalarVariable>
		<ScalarVariable name="solver.step" valueReference="240" description="internal integration step" causality="parameter" variability="fixed" initial="exact">
			<Real unit="s" min="1e-06" max="0.005" start="0.0005"/>
		</ScalarVariable>
		<ScalarVariable name="solver.jacobian_reuse" valueReference="241" description="steps an iteration matrix is reused (renewed earlier only when the step changes)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="1" min="1" max="1000" start="2"/>
		</ScalarVariable>
		<ScalarVariable name="solver.max_communication_step" valueReference="242" description="longest communication step the FMU accepts: a longer one is refused instead of blocking the host (at ~20x real time, 60 s of simulated time take ~3 s)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="s" min="0.001" max="3600" start="60"/>
		</ScalarVariable>
	</ModelVariables>
	<ModelStructure>
		<Outputs>
			<Unknown index="57" dependencies=""/>
			<Unknown index="58" dependencies=""/>
			<Unknown index="59" dependencies=""/>
			<Unknown index="60" dependencies=""/>
			<Unknown index="61" dependencies=""/>
			<Unknown index="62" dependencies=""/>
			<Unknown index="63" dependencies=""/>
			<Unknown index="64" dependencies=""/>
			<Unknown index="65" dependencies=""/>
			<Unknown index="66" dependencies=""/>
			<Unknown index="67" dependencies=""/>
			<Unknown index="68" dependencies=""/>
			<Unknown index="69" dependencies=""/>
			<Unknown index="70" dependencies=""/>
			<Unknown index="71" dependencies=""/>
			<Unknown index="72" dependencies=""/>
			<Unknown index="73" dependencies=""/>
			<Unknown index="74" dependencies=""/>
			<Unknown index="75" dependencies=""/>
			<Unknown index="76" dependencies=""/>
			<Unknown index="77" dependencies=""/>
			<Unknown index="78" dependencies=""/>
			<Unknown index="79" dependencies=""/>
			<Unknown index="80" dependencies=""/>
			<Unknown index="81" dependencies=""/>
			<Unknown index="82" dependencies=""/>
			<Unknown index="83" dependencies=""/>
			<Unknown index="84" dependencies=""/>
			<Unknown index="85" dependencies=""/>
			<Unknown index="86" dependencies=""/>
			<Unknown index="87" dependencies=""/>
			<Unknown index="88" dependencies=""/>
			<Unknown index="89" dependencies=""/>
			<Unknown index="90" dependencies=""/>
			<Unknown index="91" dependencies=""/>
			<Unknown index="92" dependencies=""/>
			<Unknown index="93" dependencies=""/>
			<Unknown index="94" dependencies=""/>
			<Unknown index="95" dependencies=""/>
			<Unknown index="96" dependencies=""/>
			<Unknown index="97" dependencies=""/>
			<Unknown index="98" dependencies=""/>
			<Unknown index="99" dependencies=""/>
			<Unknown index="100" dependencies=""/>
			<Unknown index="101" dependencies=""/>
			<Unknown index="102" dependencies=""/>
			<Unknown index="103" dependencies=""/>
			<Unknown index="104" dependencies=""/>
			<Unknown index="105" dependencies=""/>
			<Unknown index="106" dependencies=""/>
			<Unknown index="107" dependencies=""/>
			<Unknown index="108" dependencies=""/>
			<Unknown index="109" dependencies=""/>
			<Unknown index="110" dependencies=""/>
			<Unknown index="111" dependencies=""/>
			<Unknown index="112" dependencies=""/>
			<Unknown index="113" dependencies=""/>
			<Unknown index="114" dependencies=""/>
			<Unknown index="115" dependencies=""/>
			<Unknown index="116" dependencies=""/>
			<Unknown index="117" dependencies=""/>
			<Unknown index="118" dependencies=""/>
			<Unknown index="119" dependencies=""/>
			<Unknown index="120" dependencies=""/>
			<Unknown index="121" dependencies=""/>
			<Unknown index="122" dependencies=""/>
			<Unknown index="123" dependencies=""/>
			<Unknown index="124" dependencies=""/>
			<Unknown index="125" dependencies=""/>
			<Unknown index="126" dependencies=""/>
			<Unknown index="127" dependencies=""/>
			<Unknown index="128" dependencies=""/>
			<Unknown index="129" dependencies=""/>
			<Unknown index="130" dependencies=""/>
			<Unknown index="131" dependencies=""/>
			<Unknown index="132" dependencies=""/>
			<Unknown index="133" dependencies=""/>
			<Unknown index="134" dependencies=""/>
			<Unknown index="135" dependencies=""/>
			<Unknown index="136" dependencies=""/>
			<Unknown index="137" dependencies=""/>
			<Unknown index="138" dependencies=""/>
			<Unknown index="139" dependencies=""/>
			<Unknown index="140" dependencies=""/>
			<Unknown index="141" dependencies=""/>
			<Unknown index="142" dependencies=""/>
			<Unknown index="143" dependencies=""/>
		</Outputs>
		<InitialUnknowns>
			<Unknown index="57" dependencies=""/>
			<Unknown index="58" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="59" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="60" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="61" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="62" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="63" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="64" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="65" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="66" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="67" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="68" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="69" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="70" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="71" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="72" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="73" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="74" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="75" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="76" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="77" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="78" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="79" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="80" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="81" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="82" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="83" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="84" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="85" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="86" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="87" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="88" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="89" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="90" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="91" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="92" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="93" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="94" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="95" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="96" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="97" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="98" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="99" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="100" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="101" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="102" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="103" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="104" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="105" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="106" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="107" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="108" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="109" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="110" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="111" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="112" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="113" dependencies=""/>
			<Unknown index="114" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="115" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="116" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="117" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="118" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="119" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="120" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="121" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="122" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="123" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="124" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="125" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="126" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="127" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="128" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="129" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="130" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="131" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="132" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="133" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="134" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="135" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="136" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="137" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="138" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="139" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243"/>
			<Unknown index="140" dependencies="146 147"/>
			<Unknown index="141" dependencies="146 147"/>
			<Unknown index="142" dependencies="146 147"/>
			<Unknown index="143" dependencies="146 147"/>
		</InitialUnknowns>
	</ModelStructure>
</fmiModelDescription>
