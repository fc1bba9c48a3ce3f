<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="FlatWagon" guid="35e09070-fdcf-11f1-b7d9-02fc00000001" generationTool="PythonFMU 0.7.0" generationDateAndTime="2026-12-22T06:16:23+00:00" variableNamingConvention="structured" description="44-DOF (48 with the three-piece bogie) flat wagon-cargo-track model with a shifted cargo centre of mass (FMI 2.0 Co-Simulation)" author="FlatWagon" license="MIT" version="0.1.0">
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
		<ScalarVariable name="body.x" valueReference="24" description="body longitudinal displacement in the track frame" causality="output" variability="continuous" initial="calculated">
			<Real unit="m"/>
		</ScalarVariable>
		<ScalarVariable name="body.y" valueReference="25" description="body lateral displacement in the track frame" causality="output" variability="continuous" initial="calculated">
			<Real unit="m"/>
		</ScalarVariable>
		<ScalarVariable name="body.z" valueReference="26" description="body vertical displacement in the track frame" causality="output" variability="continuous" initial="calculated">
			<Real unit="m"/>
		</ScalarVariable>
		<ScalarVariable name="body.roll" valueReference="27" description="body roll angle theta" causality="output" variability="continuous" initial="calculated">
			<Real unit="rad"/>
		</ScalarVariable>
		<ScalarVariable name="body.pitch" valueReference="28" description="body pitch angle phi" causality="output" variability="continuous" initial="calculated">
			<Real unit="rad"/>
		</ScalarVariable>
		<ScalarVariable name="body.yaw" valueReference="29" description="body yaw angle psi" causality="output" variability="continuous" initial="calculated">
			<Real unit="rad"/>
		</ScalarVariable>
		<ScalarVariable name="body.ay" valueReference="30" description="lateral acceleration at the body centre of mass as an accelerometer on the body reads it" causality="output" variability="continuous" initial="calculated">
			<Real unit="m/s2"/>
		</ScalarVariable>
		<ScalarVariable name="body.az" valueReference="31" description="vertical acceleration at the body centre of mass as an accelerometer on the body reads it" causality="output" variability="continuous" initial="calculated">
			<Real unit="m/s2"/>
		</ScalarVariable>
		<ScalarVariable name="cargo.y" valueReference="32" description="cargo lateral displacement y_g" causality="output" variability="continuous" initial="calculated">
			<Real unit="m"/>
		</ScalarVariable>
		<ScalarVariable name="cargo.yaw" valueReference="33" description="cargo yaw angle psi_g" causality="output" variability="continuous" initial="calculated">
			<Real unit="rad"/>
		</ScalarVariable>
		<ScalarVariable name="cargo.force[1]" valueReference="34" description="force in cargo securing element 1 (S_g1)" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="cargo.force[2]" valueReference="35" description="force in cargo securing element 2 (S_g2)" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="cargo.force[3]" valueReference="36" description="force in cargo securing element 3 (S_g3)" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="cargo.force[4]" valueReference="37" description="force in cargo securing element 4 (S_g4)" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="bogie.yaw[1]" valueReference="38" description="yaw of bogie 1 (psi_1)" causality="output" variability="continuous" initial="calculated">
			<Real unit="rad"/>
		</ScalarVariable>
		<ScalarVariable name="bogie.yaw[2]" valueReference="39" description="yaw of bogie 2 (psi_2)" causality="output" variability="continuous" initial="calculated">
			<Real unit="rad"/>
		</ScalarVariable>
		<ScalarVariable name="sideframe.yaw[1]" valueReference="40" description="yaw of the side frames of bogie 1 (psi_f1)" causality="output" variability="continuous" initial="calculated">
			<Real unit="rad"/>
		</ScalarVariable>
		<ScalarVariable name="sideframe.yaw[2]" valueReference="41" description="yaw of the side frames of bogie 2 (psi_f2)" causality="output" variability="continuous" initial="calculated">
			<Real unit="rad"/>
		</ScalarVariable>
		<ScalarVariable name="wheelset.y[1]" valueReference="42" description="lateral displacement of wheelset 1" causality="output" variability="continuous" initial="calculated">
			<Real unit="m"/>
		</ScalarVariable>
		<ScalarVariable name="wheelset.yaw[1]" valueReference="43" description="yaw angle of wheelset 1" causality="output" variability="continuous" initial="calculated">
			<Real unit="rad"/>
		</ScalarVariable>
		<ScalarVariable name="wheelset.roll[1]" valueReference="44" description="roll angle of wheelset 1" causality="output" variability="continuous" initial="calculated">
			<Real unit="rad"/>
		</ScalarVariable>
		<ScalarVariable name="wheelset.y[2]" valueReference="45" description="lateral displacement of wheelset 2" causality="output" variability="continuous" initial="calculated">
			<Real unit="m"/>
		</ScalarVariable>
		<ScalarVariable name="wheelset.yaw[2]" valueReference="46" description="yaw angle of wheelset 2" causality="output" variability="continuous" initial="calculated">
			<Real unit="rad"/>
		</ScalarVariable>
		<ScalarVariable name="wheelset.roll[2]" valueReference="47" description="roll angle of wheelset 2" causality="output" variability="continuous" initial="calculated">
			<Real unit="rad"/>
		</ScalarVariable>
		<ScalarVariable name="wheelset.y[3]" valueReference="48" description="lateral displacement of wheelset 3" causality="output" variability="continuous" initial="calculated">
			<Real unit="m"/>
		</ScalarVariable>
		<ScalarVariable name="wheelset.yaw[3]" valueReference="49" description="yaw angle of wheelset 3" causality="output" variability="continuous" initial="calculated">
			<Real unit="rad"/>
		</ScalarVariable>
		<ScalarVariable name="wheelset.roll[3]" valueReference="50" description="roll angle of wheelset 3" causality="output" variability="continuous" initial="calculated">
			<Real unit="rad"/>
		</ScalarVariable>
		<ScalarVariable name="wheelset.y[4]" valueReference="51" description="lateral displacement of wheelset 4" causality="output" variability="continuous" initial="calculated">
			<Real unit="m"/>
		</ScalarVariable>
		<ScalarVariable name="wheelset.yaw[4]" valueReference="52" description="yaw angle of wheelset 4" causality="output" variability="continuous" initial="calculated">
			<Real unit="rad"/>
		</ScalarVariable>
		<ScalarVariable name="wheelset.roll[4]" valueReference="53" description="roll angle of wheelset 4" causality="output" variability="continuous" initial="calculated">
			<Real unit="rad"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.Q[1].left" valueReference="54" description="vertical wheel-rail force (positive in compression), wheel 1 left" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.Y[1].left" valueReference="55" description="lateral force of the rail on the wheel (positive to the left), wheel 1 left" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.YQ[1].left" valueReference="56" description="ratio Y/Q, wheel 1 left" causality="output" variability="continuous" initial="calculated">
			<Real unit="1"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.Q[1].right" valueReference="57" description="vertical wheel-rail force (positive in compression), wheel 1 right" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.Y[1].right" valueReference="58" description="lateral force of the rail on the wheel (positive to the left), wheel 1 right" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.YQ[1].right" valueReference="59" description="ratio Y/Q, wheel 1 right" causality="output" variability="continuous" initial="calculated">
			<Real unit="1"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.Q[2].left" valueReference="60" description="vertical wheel-rail force (positive in compression), wheel 2 left" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.Y[2].left" valueReference="61" description="lateral force of the rail on the wheel (positive to the left), wheel 2 left" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.YQ[2].left" valueReference="62" description="ratio Y/Q, wheel 2 left" causality="output" variability="continuous" initial="calculated">
			<Real unit="1"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.Q[2].right" valueReference="63" description="vertical wheel-rail force (positive in compression), wheel 2 right" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.Y[2].right" valueReference="64" description="lateral force of the rail on the wheel (positive to the left), wheel 2 right" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.YQ[2].right" valueReference="65" description="ratio Y/Q, wheel 2 right" causality="output" variability="continuous" initial="calculated">
			<Real unit="1"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.Q[3].left" valueReference="66" description="vertical wheel-rail force (positive in compression), wheel 3 left" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.Y[3].left" valueReference="67" description="lateral force of the rail on the wheel (positive to the left), wheel 3 left" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.YQ[3].left" valueReference="68" description="ratio Y/Q, wheel 3 left" causality="output" variability="continuous" initial="calculated">
			<Real unit="1"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.Q[3].right" valueReference="69" description="vertical wheel-rail force (positive in compression), wheel 3 right" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.Y[3].right" valueReference="70" description="lateral force of the rail on the wheel (positive to the left), wheel 3 right" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.YQ[3].right" valueReference="71" description="ratio Y/Q, wheel 3 right" causality="output" variability="continuous" initial="calculated">
			<Real unit="1"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.Q[4].left" valueReference="72" description="vertical wheel-rail force (positive in compression), wheel 4 left" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.Y[4].left" valueReference="73" description="lateral force of the rail on the wheel (positive to the left), wheel 4 left" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.YQ[4].left" valueReference="74" description="ratio Y/Q, wheel 4 left" causality="output" variability="continuous" initial="calculated">
			<Real unit="1"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.Q[4].right" valueReference="75" description="vertical wheel-rail force (positive in compression), wheel 4 right" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.Y[4].right" valueReference="76" description="lateral force of the rail on the wheel (positive to the left), wheel 4 right" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.YQ[4].right" valueReference="77" description="ratio Y/Q, wheel 4 right" causality="output" variability="continuous" initial="calculated">
			<Real unit="1"/>
		</ScalarVariable>
		<ScalarVariable name="safety.derailment_coefficient" valueReference="78" description="minimum over the wheels of the derailment stability coefficient K" causality="output" variability="continuous" initial="calculated">
			<Real unit="1"/>
		</ScalarVariable>
		<ScalarVariable name="safety.max_YQ" valueReference="79" description="maximum over the wheels of Y/Q toward the flange" causality="output" variability="continuous" initial="calculated">
			<Real unit="1"/>
		</ScalarVariable>
		<ScalarVariable name="position.s" valueReference="80" description="distance travelled" causality="output" variability="continuous" initial="calculated">
			<Real unit="m"/>
		</ScalarVariable>
		<ScalarVariable name="body.ay_bogie[1]" valueReference="81" description="lateral acceleration of the body over the pivot of bogie 1 as an accelerometer on the body reads it" causality="output" variability="continuous" initial="calculated">
			<Real unit="m/s2"/>
		</ScalarVariable>
		<ScalarVariable name="body.az_bogie[1]" valueReference="82" description="vertical acceleration of the body over the pivot of bogie 1 as an accelerometer on the body reads it" causality="output" variability="continuous" initial="calculated">
			<Real unit="m/s2"/>
		</ScalarVariable>
		<ScalarVariable name="body.ay_bogie[2]" valueReference="83" description="lateral acceleration of the body over the pivot of bogie 2 as an accelerometer on the body reads it" causality="output" variability="continuous" initial="calculated">
			<Real unit="m/s2"/>
		</ScalarVariable>
		<ScalarVariable name="body.az_bogie[2]" valueReference="84" description="vertical acceleration of the body over the pivot of bogie 2 as an accelerometer on the body reads it" causality="output" variability="continuous" initial="calculated">
			<Real unit="m/s2"/>
		</ScalarVariable>
		<ScalarVariable name="wheelset.frame_force[1]" valueReference="85" description="frame force: lateral force of wheelset 1 on the bogie frame through its axle boxes (positive to the left)" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="wheelset.frame_force[2]" valueReference="86" description="frame force: lateral force of wheelset 2 on the bogie frame through its axle boxes (positive to the left)" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="wheelset.frame_force[3]" valueReference="87" description="frame force: lateral force of wheelset 3 on the bogie frame through its axle boxes (positive to the left)" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="wheelset.frame_force[4]" valueReference="88" description="frame force: lateral force of wheelset 4 on the bogie frame through its axle boxes (positive to the left)" causality="output" variability="continuous" initial="calculated">
			<Real unit="N"/>
		</ScalarVariable>
		<ScalarVariable name="body.ay_filtered" valueReference="89" description="body.ay band-limited to 0-20 Hz (two first-order low-pass stages, -3 dB at 20 Hz)" causality="output" variability="continuous" initial="calculated">
			<Real unit="m/s2"/>
		</ScalarVariable>
		<ScalarVariable name="body.az_filtered" valueReference="90" description="body.az band-limited to 0-20 Hz (two first-order low-pass stages, -3 dB at 20 Hz)" causality="output" variability="continuous" initial="calculated">
			<Real unit="m/s2"/>
		</ScalarVariable>
		<ScalarVariable name="speed" valueReference="91" description="running speed (v)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="m/s" displayUnit="km/h" min="1" max="60" start="22.22222222222222"/>
		</ScalarVariable>
		<ScalarVariable name="gravity" valueReference="92" description="gravitational acceleration (g)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="m/s2" min="9.699999999999999" max="9.9" start="9.81"/>
		</ScalarVariable>
		<ScalarVariable name="wagon.half_base" valueReference="93" description="half the wagon base 2ℓ = 9.72 m (ℓ)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="m" min="1" max="15" start="4.86"/>
		</ScalarVariable>
		<ScalarVariable name="bogie.half_wheelbase" valueReference="94" description="half the bogie wheelbase 2ℓ₁ = 1.85 m (ℓ₁)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="m" min="0.5" max="2" start="0.925"/>
		</ScalarVariable>
		<ScalarVariable name="bogie.model" valueReference="95" description="bogie model: 0 the paper's (eq. 9: both wheelsets yaw with the bolster; the warp restrained elastically), 1 three-piece (each wheelset yaws in its pedestals: clearance, friction and jaws; the wedges restrain the warp by friction, φ_y·a_w times the spring-set force)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="1" min="0" max="1" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="suspension.half_spacing" valueReference="96" description="half the lateral distance of spring sets and axle boxes (2b = 2b₁ = 2.036 m) (b, b₁)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="m" min="0.5" max="1.5" start="1.018"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.half_contact_spacing" valueReference="97" description="half the distance between wheel rolling circles (2b₂ = 1.58 m) (b₂)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="m" min="0.6" max="1" start="0.79"/>
		</ScalarVariable>
		<ScalarVariable name="track.half_rail_spacing" valueReference="98" description="half the rail-centre distance used for the cant angle (2b₀ = 1.6 m) (b₀)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="m" min="0.6" max="1" start="0.8"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.radius" valueReference="99" description="wheel rolling radius (new 950 mm wheel) (r)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="m" min="0.3" max="0.6" start="0.475"/>
		</ScalarVariable>
		<ScalarVariable name="body.height" valueReference="100" description="body centre of mass above rail" causality="parameter" variability="fixed" initial="exact">
			<Real unit="m" min="0.5" max="3" start="1.05"/>
		</ScalarVariable>
		<ScalarVariable name="body.height_above_springs" valueReference="101" description="body centre of mass above the bolster spring plane (h_w)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="m" min="0" max="2" start="0.55"/>
		</ScalarVariable>
		<ScalarVariable name="body.mass" valueReference="102" description="body mass (tare minus two bogies) (m)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="kg" min="1000" max="100000" start="11800"/>
		</ScalarVariable>
		<ScalarVariable name="body.inertia_x" valueReference="103" description="body roll inertia (I_x)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="kg*m2" min="1000" max="1000000" start="8000"/>
		</ScalarVariable>
		<ScalarVariable name="body.inertia_y" valueReference="104" description="body pitch inertia (I_y)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="kg*m2" min="10000" max="10000000" start="177000"/>
		</ScalarVariable>
		<ScalarVariable name="body.inertia_z" valueReference="105" description="body yaw inertia (I_z)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="kg*m2" min="10000" max="10000000" start="184000"/>
		</ScalarVariable>
		<ScalarVariable name="cargo.mass" valueReference="106" description="cargo mass (1 kg: the empty wagon; the cargo's own coordinates need a mass) (m_g)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="kg" min="1" max="100000" start="63000"/>
		</ScalarVariable>
		<ScalarVariable name="cargo.inertia_x" valueReference="107" description="cargo roll inertia (I_xg)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="kg*m2" min="0.1" max="10000000" start="54000"/>
		</ScalarVariable>
		<ScalarVariable name="cargo.inertia_y" valueReference="108" description="cargo pitch inertia (I_yg)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="kg*m2" min="0.1" max="10000000" start="357000"/>
		</ScalarVariable>
		<ScalarVariable name="cargo.inertia_z" valueReference="109" description="cargo yaw inertia (I_zg)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="kg*m2" min="0.1" max="10000000" start="369000"/>
		</ScalarVariable>
		<ScalarVariable name="cargo.shift_x" valueReference="110" description="longitudinal shift of the cargo centre of mass, + toward the front (A_x)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="m" min="-4" max="4" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="cargo.shift_y" valueReference="111" description="lateral shift of the cargo centre of mass, + to the left (A_y)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="m" min="-0.5" max="0.5" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="cargo.height" valueReference="112" description="cargo centre of mass above rail" causality="parameter" variability="fixed" initial="exact">
			<Real unit="m" min="0.5" max="5" start="2.3"/>
		</ScalarVariable>
		<ScalarVariable name="securing.stiffness" valueReference="113" description="lateral stiffness of each of the 4 cargo securing elements (k_g)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N/m" min="10000" max="1000000000" start="5000000"/>
		</ScalarVariable>
		<ScalarVariable name="securing.damping" valueReference="114" description="damping of each securing element (β_g)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N*s/m" min="0" max="10000000" start="20000"/>
		</ScalarVariable>
		<ScalarVariable name="securing.half_spacing" valueReference="115" description="half the distance 2ℓ_g between front and rear securing elements (ℓ_g)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="m" min="0.1" max="10" start="3"/>
		</ScalarVariable>
		<ScalarVariable name="bolster.mass" valueReference="116" description="bolster mass (m_bl)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="kg" min="50" max="5000" start="600"/>
		</ScalarVariable>
		<ScalarVariable name="bolster.inertia_x" valueReference="117" description="bolster roll inertia (I_xbl)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="kg*m2" min="1" max="10000" start="290"/>
		</ScalarVariable>
		<ScalarVariable name="bolster.inertia_y" valueReference="118" description="bolster pitch inertia (I_ybl)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="kg*m2" min="1" max="10000" start="30"/>
		</ScalarVariable>
		<ScalarVariable name="bolster.inertia_z" valueReference="119" description="bolster yaw inertia (I_zbl)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="kg*m2" min="1" max="10000" start="290"/>
		</ScalarVariable>
		<ScalarVariable name="sideframe.mass" valueReference="120" description="side frame mass (m_f)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="kg" min="50" max="5000" start="400"/>
		</ScalarVariable>
		<ScalarVariable name="sideframe.inertia_y" valueReference="121" description="side frame pitch inertia (I_yf)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="kg*m2" min="1" max="10000" start="230"/>
		</ScalarVariable>
		<ScalarVariable name="sideframe.inertia_z" valueReference="122" description="side frame yaw inertia (I_zf)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="kg*m2" min="1" max="10000" start="230"/>
		</ScalarVariable>
		<ScalarVariable name="wheelset.mass" valueReference="123" description="wheelset with axle boxes (m_k)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="kg" min="200" max="5000" start="1550"/>
		</ScalarVariable>
		<ScalarVariable name="wheelset.inertia_x" valueReference="124" description="wheelset roll and yaw inertia (I_xk = I_zk)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="kg*m2" min="50" max="10000" start="850"/>
		</ScalarVariable>
		<ScalarVariable name="wheelset.inertia_y" valueReference="125" description="wheelset spin inertia (I_yk)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="kg*m2" min="10" max="10000" start="110"/>
		</ScalarVariable>
		<ScalarVariable name="central.stiffness_z" valueReference="126" description="vertical stiffness per spring set (k_cz)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N/m" min="1000000" max="100000000" start="3930000"/>
		</ScalarVariable>
		<ScalarVariable name="central.stiffness_y" valueReference="127" description="lateral stiffness per spring set (k_cy)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N/m" min="10000" max="100000000" start="2000000"/>
		</ScalarVariable>
		<ScalarVariable name="central.stiffness_yaw" valueReference="128" description="bolster-side frame yaw (warp) stiffness per side (k_cψ)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N*m/rad" min="0" max="100000000" start="1000000"/>
		</ScalarVariable>
		<ScalarVariable name="central.friction_law" valueReference="129" description="wedge friction law: 1 load-proportional (φ times the spring-set force, the 18-100's spring-loaded wedges), 0 constant (F_cz, F_cy as in the paper's eq. 51)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="1" min="0" max="1" start="1"/>
		</ScalarVariable>
		<ScalarVariable name="central.friction_z" valueReference="130" description="wedge dry friction per spring set, vertical (constant law; the load-proportional law gives it at the loaded static load) (F_cz)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N" min="0" max="200000" start="18600"/>
		</ScalarVariable>
		<ScalarVariable name="central.friction_y" valueReference="131" description="wedge dry friction per spring set, lateral (constant law) (F_cy)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N" min="0" max="200000" start="10000"/>
		</ScalarVariable>
		<ScalarVariable name="central.friction_coefficient_z" valueReference="132" description="relative wedge friction, vertical: friction limit / compressive spring-set force (load-proportional law); F_cz at the loaded static 186.4 kN, within the 0.08-0.12 of the 18-100 wedge damper (φ_z)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="1" min="0" max="1" start="0.099790761307"/>
		</ScalarVariable>
		<ScalarVariable name="central.friction_coefficient_y" valueReference="133" description="relative wedge friction, lateral (load-proportional law): F_cy at the loaded static set force (φ_y)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="1" min="0" max="1" start="0.053650946939"/>
		</ScalarVariable>
		<ScalarVariable name="central.friction_yaw" valueReference="134" description="bolster-side frame yaw dry friction per side (F_cψ)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N*m" min="0" max="100000" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="central.wedge_lever" valueReference="135" description="half the longitudinal distance of a spring set's two wedges: the lever of their lateral friction against the warp of a three-piece bogie (the ≈ ±0.2 m of k_cψ,ps) (a_w)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="m" min="0" max="0.5" start="0.2"/>
		</ScalarVariable>
		<ScalarVariable name="central.preslip_stiffness_z" valueReference="136" description="wedge pre-slip stiffness, vertical: the wedge, column wear plates and bolster pocket deflect ≈ 0.2 mm before the wedge slides at F_cz (18.6 kN / 0.2 mm ≈ 1e8) (k_cz,ps)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N/m" min="10000" max="100000000000" start="100000000"/>
		</ScalarVariable>
		<ScalarVariable name="central.preslip_stiffness_y" valueReference="137" description="wedge pre-slip stiffness, lateral: ≈ 0.2 mm at F_cy (10 kN / 0.2 mm) (k_cy,ps)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N/m" min="10000" max="100000000000" start="50000000"/>
		</ScalarVariable>
		<ScalarVariable name="central.preslip_stiffness_yaw" valueReference="138" description="bolster-side frame yaw pre-slip stiffness: the two wedges' lateral pre-slip stiffness at their ≈ ±0.2 m lever arm (2·5e7·0.2²) (k_cψ,ps)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N*m/rad" min="10000" max="100000000000" start="4000000"/>
		</ScalarVariable>
		<ScalarVariable name="central.damping_z" valueReference="139" description="viscous damping per spring set, vertical (β_cz)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N*s/m" min="0" max="1000000" start="10000"/>
		</ScalarVariable>
		<ScalarVariable name="central.damping_y" valueReference="140" description="viscous damping per spring set, lateral (β_cy)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N*s/m" min="0" max="1000000" start="10000"/>
		</ScalarVariable>
		<ScalarVariable name="central.damping_yaw" valueReference="141" description="viscous yaw damping per side (β_cψ)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N*m*s/rad" min="0" max="1000000" start="1000"/>
		</ScalarVariable>
		<ScalarVariable name="centre_plate.friction_law" valueReference="142" description="centre-plate turning resistance: 0 the constant S_ψ of eq. (53), 1 follows the loads (μ_cp·N_plate·⅔r_cp of the bowl under its instantaneous load plus μ_sb·N_sb·b_sb of a closed side bearer)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="1" min="0" max="1" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="centre_plate.friction_moment" valueReference="143" description="centre-plate and side-bearing friction moment per bogie, eq. (53) (constant law; the load-following law gives it at the loaded static plate load) (S_ψ)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N*m" min="0" max="100000" start="9000"/>
		</ScalarVariable>
		<ScalarVariable name="centre_plate.friction_coefficient" valueReference="144" description="bowl friction coefficient (load-following law): S_ψ at the loaded static plate load with the friction radius ⅔ r_cp of a uniformly pressed flat plate; 0.245, dry steel on steel (μ_cp)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="1" min="0" max="1" start="0.245302457931"/>
		</ScalarVariable>
		<ScalarVariable name="centre_plate.preslip_stiffness" valueReference="145" description="centre-plate pre-slip stiffness: ≈ 0.07 mm of elastic slip at the plate's ≈ 0.15 m friction radius (0.45 mrad) before it turns at S_ψ (9 kN·m / 0.45 mrad) (k_ψ,ps)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N*m/rad" min="10000" max="100000000000" start="20000000"/>
		</ScalarVariable>
		<ScalarVariable name="centre_plate.height" valueReference="146" description="centre-plate bearing surface above rail (the pivot of the body on the bolster)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="m" min="0.3" max="1.5" start="0.806"/>
		</ScalarVariable>
		<ScalarVariable name="centre_plate.radius" valueReference="147" description="centre-bowl radius: the plate's face starts to lift at a roll moment of load times r_cp/3, the body tips about the bowl's edge at load times r_cp (r_cp)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="m" min="0.01" max="0.5" start="0.15"/>
		</ScalarVariable>
		<ScalarVariable name="centre_plate.roll_stiffness" valueReference="148" description="roll stiffness of the centre plate with its whole face bearing (contact and bolster flexure) (k_cp)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N*m/rad" min="100000" max="1000000000" start="30000000"/>
		</ScalarVariable>
		<ScalarVariable name="centre_plate.roll_damping" valueReference="149" description="viscous roll damping of body on bolster (≈ 20 % of critical for the bolster's roll on k_cp) (β_cp)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N*m*s/rad" min="0" max="10000000" start="40000"/>
		</ScalarVariable>
		<ScalarVariable name="side_bearer.half_spacing" valueReference="150" description="half the side-bearer spacing 2b_sb = 1.524 m (b_sb)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="m" min="0.3" max="1.2" start="0.762"/>
		</ScalarVariable>
		<ScalarVariable name="side_bearer.gap" valueReference="151" description="vertical clearance between body and bogie side bearer, per side" causality="parameter" variability="fixed" initial="exact">
			<Real unit="m" min="0" max="0.05" start="0.005"/>
		</ScalarVariable>
		<ScalarVariable name="side_bearer.stiffness" valueReference="152" description="contact stiffness of a closed side bearer (rigid cap on the bolster) (k_sb)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N/m" min="100000" max="10000000000" start="50000000"/>
		</ScalarVariable>
		<ScalarVariable name="side_bearer.friction_coefficient" valueReference="153" description="friction coefficient of a closed side bearer (steel cap on the body's wear plate): its turning resistance μ_sb·N_sb·b_sb about the centre plate (load-following law) (μ_sb)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="1" min="0" max="1" start="0.25"/>
		</ScalarVariable>
		<ScalarVariable name="axlebox.stiffness_z" valueReference="154" description="axle box vertical stiffness (k_fz)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N/m" min="10000000" max="10000000000" start="2000000000"/>
		</ScalarVariable>
		<ScalarVariable name="axlebox.stiffness_y" valueReference="155" description="axle box lateral stiffness (k_fy)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N/m" min="100000" max="1000000000" start="5000000"/>
		</ScalarVariable>
		<ScalarVariable name="axlebox.stiffness_yaw" valueReference="156" description="side frame-wheelset yaw stiffness (k_fψ)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N*m/rad" min="0" max="1000000000" start="5000000"/>
		</ScalarVariable>
		<ScalarVariable name="axlebox.friction_z" valueReference="157" description="axle box vertical dry friction (F_fz)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N" min="0" max="200000" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="axlebox.friction_y" valueReference="158" description="axle box lateral dry friction (F_fy)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N" min="0" max="200000" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="axlebox.friction_yaw" valueReference="159" description="axle box yaw dry friction (F_fψ)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N*m" min="0" max="100000" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="axlebox.preslip_stiffness_z" valueReference="160" description="axle box vertical pre-slip stiffness (as stiff as the nearly rigid axle box, k_fz) (k_fz,ps)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N/m" min="10000" max="100000000000" start="2000000000"/>
		</ScalarVariable>
		<ScalarVariable name="axlebox.preslip_stiffness_y" valueReference="161" description="axle box lateral pre-slip stiffness (adapter-pedestal contact, 20 k_fy) (k_fy,ps)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N/m" min="10000" max="100000000000" start="100000000"/>
		</ScalarVariable>
		<ScalarVariable name="axlebox.preslip_stiffness_yaw" valueReference="162" description="axle box yaw pre-slip stiffness (10 k_fψ) (k_fψ,ps)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N*m/rad" min="10000" max="100000000000" start="50000000"/>
		</ScalarVariable>
		<ScalarVariable name="axlebox.damping_z" valueReference="163" description="axle box vertical damping (≈ 15 % of critical for the nearly rigid axle box mode) (β_fz)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N*s/m" min="0" max="10000000" start="200000"/>
		</ScalarVariable>
		<ScalarVariable name="axlebox.damping_y" valueReference="164" description="axle box lateral damping (β_fy)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N*s/m" min="0" max="1000000" start="5000"/>
		</ScalarVariable>
		<ScalarVariable name="axlebox.damping_yaw" valueReference="165" description="axle box yaw damping (β_fψ)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N*m*s/rad" min="0" max="1000000" start="1000"/>
		</ScalarVariable>
		<ScalarVariable name="pedestal.friction_coefficient" valueReference="166" description="friction of the axle box sliding along the side frame's pedestal roof under its vertical load (μ_ped)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="1" min="0" max="1" start="0.2"/>
		</ScalarVariable>
		<ScalarVariable name="pedestal.clearance" valueReference="167" description="longitudinal clearance between axle box and pedestal jaw, per side (c_ped)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="m" min="0" max="0.02" start="0.003"/>
		</ScalarVariable>
		<ScalarVariable name="pedestal.stop_stiffness" valueReference="168" description="stiffness of a pedestal jaw against the axle box once the clearance has closed (not above the pre-slip stiffness: the stepper's iteration matrix carries that one) (k_ped)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N/m" min="100000" max="1000000000" start="50000000"/>
		</ScalarVariable>
		<ScalarVariable name="pedestal.preslip_stiffness" valueReference="169" description="pre-slip stiffness of the axle box on its pedestal roof (as the lateral one, k_fy,ps) (k_ped,ps)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N/m" min="10000" max="100000000000" start="100000000"/>
		</ScalarVariable>
		<ScalarVariable name="pedestal.damping" valueReference="170" description="longitudinal viscous damping of the axle box in its pedestal (as the lateral β_fy) (β_ped)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N*s/m" min="0" max="1000000" start="5000"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.conicity" valueReference="171" description="tread conicity (new 1:20 profile) (μ₀)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="1" min="0.01" max="0.5" start="0.05"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.flange_clearance" valueReference="172" description="flange clearance per side (δ)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="m" min="0" max="0.02" start="0.007"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.flange_coefficient" valueReference="173" description="cubic flange-stiffening coefficient of eq. (24) (α₁)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="1/m2" min="0" max="10000000" start="60000"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.flange_height" valueReference="174" description="flange height: a radius gain beyond it is a wheel climb (derailment)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="m" min="0.01" max="0.05" start="0.028"/>
		</ScalarVariable>
		<ScalarVariable name="wheel.flange_angle" valueReference="175" description="flange angle for the derailment stability coefficient (β)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="deg" min="30" max="85" start="60"/>
		</ScalarVariable>
		<ScalarVariable name="contact.friction" valueReference="176" description="wheel-rail friction coefficient (f_fr)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="1" min="0.01" max="1" start="0.25"/>
		</ScalarVariable>
		<ScalarVariable name="contact.creep_scale" valueReference="177" description="multiplier on the creep coefficient of eq. (29) (1 = the paper's formula)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="1" min="0.01" max="2" start="1"/>
		</ScalarVariable>
		<ScalarVariable name="contact.profile" valueReference="178" description="wheel/rail profile pair: 0 the paper's formula (eq. 24, wheel.conicity ...), else a shipped pair's contact tables (wheel.radius and wheel.half_contact_spacing then the pair's)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="1" min="0" max="4" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="contact.creep_law" valueReference="179" description="creep law: 0 Carter / eq. (29), 1 Hertz ellipse + Kalker coefficients + Polach saturation (needs a profile pair)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="1" min="0" max="1" start="0"/>
		</ScalarVariable>
		<ScalarVariable name="track.stiffness_z" valueReference="180" description="vertical track stiffness per rail under one wheel (k_z)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N/m" min="1000000" max="1000000000" start="70000000"/>
		</ScalarVariable>
		<ScalarVariable name="track.stiffness_y" valueReference="181" description="lateral track stiffness per rail under one wheel (k_y)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="N/m" min="1000000" max="1000000000" start="30000000"/>
		</ScalarVariable>
		<ScalarVariable name="track.dissipation" valueReference="182" description="track dissipation: damping = χ·stiffness (χ)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="s" min="0" max="0.1" start="0.0015"/>
		</ScalarVariable>
		<ScalarVariable name="track.inertia_z" valueReference="183" description="vertical inertial track coefficient (a_pz)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="kg" min="0" max="10000" start="500"/>
		</ScalarVariable>
		<ScalarVariable name="track.inertia_y" valueReference="184" description="lateral inertial track coefficient (a_py)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="kg" min="0" max="10000" start="200"/>
		</ScalarVariable>
		<ScalarVariable name="track.rail_mass" valueReference="185" description="lateral rail mass under one wheel (m_p)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="kg" min="10" max="10000" start="150"/>
		</ScalarVariable>
		<ScalarVariable name="solver.step" valueReference="186" description="internal integration step" causality="parameter" variability="fixed" initial="exact">
			<Real unit="s" min="1e-06" max="0.005" start="0.0005"/>
		</ScalarVariable>
		<ScalarVariable name="solver.jacobian_reuse" valueReference="187" description="steps an iteration matrix is reused (renewed earlier only when the step changes)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="1" min="1" max="1000" start="4"/>
		</ScalarVariable>
		<ScalarVariable name="solver.max_communication_step" valueReference="188" description="longest communication step the FMU accepts: a longer one is refused instead of blocking the host (at ~20x real time, 60 s of simulated time take ~3 s)" causality="parameter" variability="fixed" initial="exact">
			<Real unit="s" min="0.001" max="3600" start="60"/>
		</ScalarVariable>
	</ModelVariables>
	<ModelStructure>
		<Outputs>
			<Unknown index="25" dependencies=""/>
			<Unknown index="26" dependencies=""/>
			<Unknown index="27" dependencies=""/>
			<Unknown index="28" dependencies=""/>
			<Unknown index="29" dependencies=""/>
			<Unknown index="30" dependencies=""/>
			<Unknown index="31" dependencies=""/>
			<Unknown index="32" dependencies=""/>
			<Unknown index="33" dependencies=""/>
			<Unknown index="34" dependencies=""/>
			<Unknown index="35" dependencies=""/>
			<Unknown index="36" dependencies=""/>
			<Unknown index="37" dependencies=""/>
			<Unknown index="38" dependencies=""/>
			<Unknown index="39" dependencies=""/>
			<Unknown index="40" dependencies=""/>
			<Unknown index="41" dependencies=""/>
			<Unknown index="42" dependencies=""/>
			<Unknown index="43" dependencies=""/>
			<Unknown index="44" dependencies=""/>
			<Unknown index="45" dependencies=""/>
			<Unknown index="46" dependencies=""/>
			<Unknown index="47" dependencies=""/>
			<Unknown index="48" dependencies=""/>
			<Unknown index="49" dependencies=""/>
			<Unknown index="50" dependencies=""/>
			<Unknown index="51" dependencies=""/>
			<Unknown index="52" dependencies=""/>
			<Unknown index="53" dependencies=""/>
			<Unknown index="54" dependencies=""/>
			<Unknown index="55" dependencies=""/>
			<Unknown index="56" dependencies=""/>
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
		</Outputs>
		<InitialUnknowns>
			<Unknown index="25"/>
			<Unknown index="26"/>
			<Unknown index="27"/>
			<Unknown index="28"/>
			<Unknown index="29"/>
			<Unknown index="30"/>
			<Unknown index="31"/>
			<Unknown index="32"/>
			<Unknown index="33"/>
			<Unknown index="34"/>
			<Unknown index="35"/>
			<Unknown index="36"/>
			<Unknown index="37"/>
			<Unknown index="38"/>
			<Unknown index="39"/>
			<Unknown index="40"/>
			<Unknown index="41"/>
			<Unknown index="42"/>
			<Unknown index="43"/>
			<Unknown index="44"/>
			<Unknown index="45"/>
			<Unknown index="46"/>
			<Unknown index="47"/>
			<Unknown index="48"/>
			<Unknown index="49"/>
			<Unknown index="50"/>
			<Unknown index="51"/>
			<Unknown index="52"/>
			<Unknown index="53"/>
			<Unknown index="54"/>
			<Unknown index="55"/>
			<Unknown index="56"/>
			<Unknown index="57"/>
			<Unknown index="58"/>
			<Unknown index="59"/>
			<Unknown index="60"/>
			<Unknown index="61"/>
			<Unknown index="62"/>
			<Unknown index="63"/>
			<Unknown index="64"/>
			<Unknown index="65"/>
			<Unknown index="66"/>
			<Unknown index="67"/>
			<Unknown index="68"/>
			<Unknown index="69"/>
			<Unknown index="70"/>
			<Unknown index="71"/>
			<Unknown index="72"/>
			<Unknown index="73"/>
			<Unknown index="74"/>
			<Unknown index="75"/>
			<Unknown index="76"/>
			<Unknown index="77"/>
			<Unknown index="78"/>
			<Unknown index="79"/>
			<Unknown index="80"/>
			<Unknown index="81"/>
			<Unknown index="82"/>
			<Unknown index="83"/>
			<Unknown index="84"/>
			<Unknown index="85"/>
			<Unknown index="86"/>
			<Unknown index="87"/>
			<Unknown index="88"/>
			<Unknown index="89"/>
			<Unknown index="90"/>
			<Unknown index="91"/>
		</InitialUnknowns>
	</ModelStructure>
</fmiModelDescription>
