<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="ArmFatigue" instantiationToken="{bd7c19d8-8b28-45f1-b57b-bc14ade7ddac}" description="Muscle fatigue and recovery of shoulder and elbow flexion with a 5-joint arm (Ma, Chablat, Bennis, Zhang, Guillaume 2010)" author="ArmFatigue developers" version="0.1.0" license="MIT OR Apache-2.0" generationTool="fmi2 (Rust) 0.1.0" variableNamingConvention="flat">
  <ModelExchange modelIdentifier="ArmFatigue" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" needsCompletedIntegratorStep="false" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="ArmFatigue" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="true" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232" offset="0.0"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232" offset="0.0"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
      <DisplayUnit name="deg/s2" factor="57.29577951308232" offset="0.0"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
      <DisplayUnit name="1/min" factor="60.0" offset="0.0"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m/s">
      <BaseUnit kg="1" m="2" s="-3"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="unit=rad,displayUnit=deg" unit="rad" displayUnit="deg"/>
    <Float64Type name="unit=rad/s,displayUnit=deg/s" unit="rad/s" displayUnit="deg/s"/>
    <Float64Type name="unit=rad/s2,displayUnit=deg/s2" unit="rad/s2" displayUnit="deg/s2"/>
    <Float64Type name="unit=kg" unit="kg"/>
    <Float64Type name="unit=N" unit="N"/>
    <Float64Type name="unit=N.m" unit="N.m"/>
    <Float64Type name="unit=m/s2" unit="m/s2"/>
    <Float64Type name="unit=m" unit="m"/>
    <Float64Type name="unit=1/s,displayUnit=1/min" unit="1/s" displayUnit="1/min"/>
    <Float64Type name="unit=1" unit="1"/>
    <Float64Type name="unit=kg.m2" unit="kg.m2"/>
    <Float64Type name="unit=s" unit="s"/>
    <Float64Type name="unit=N.m/s" unit="N.m/s"/>
    <EnumerationType name="StrengthMode" description="where the maximum strength comes from">
      <Item name="posture_regression" value="1" description="Chaffin-form regression in the elbow and shoulder angles"/>
      <Item name="fixed" value="2" description="mean and SD given (Table 5)"/>
    </EnumerationType>
    <EnumerationType name="RecoveryMode" description="when recovery acts">
      <Item name="paper" value="1" description="fatigue while working, recovery (Eq. 3) only while resting"/>
      <Item name="simultaneous" value="2" description="fatigue and recovery at once"/>
    </EnumerationType>
    <EnumerationType name="PenaltyForm" description="limit penalty of Eq. 14-15">
      <Item name="vanishing_inside" value="1" description="(sin/2 + 1/2)^100: 1 at a limit, ~0 inside"/>
      <Item name="as_printed" value="2" description="(sin/2 + 1)^100 as printed in the paper"/>
    </EnumerationType>
    <EnumerationType name="SegmentModel" description="where the arm&apos;s segments come from">
      <Item name="body_fractions" value="1" description="Eq. 7-9: fractions of body_mass and body_height, uniform cylinders"/>
      <Item name="given" value="2" description="the upper_arm.* and forearm.* parameters (a human model&apos;s own)"/>
    </EnumerationType>
    <EnumerationType name="LoadSource" description="what drives the fatigue">
      <Item name="arm" value="1" description="the built-in arm: load = max(0, -tau) of its inverse dynamics"/>
      <Item name="external" value="2" description="the inputs shoulder.torque, elbow.torque: load = max(0, torque)"/>
    </EnumerationType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Messages with status fmi2Warning"/>
    <Category name="logStatusDiscard" description="Messages with status fmi2Discard"/>
    <Category name="logStatusError" description="Messages with status fmi2Error (always logged)"/>
    <Category name="logStatusFatal" description="Messages with status fmi2Fatal (always logged)"/>
    <Category name="logAll" description="Switches all categories at once"/>
    <Category name="logEvents" description="Model Exchange events: state jumps, requests to end the simulation"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="600.0" stepSize="1.0"/>
  <ModelVariables>
    <Float64 name="time" valueReference="3000000" description="Simulation time" causality="independent" variability="continuous"/>
    <Float64 name="q1" valueReference="0" description="joint variable (modified DH; 0 = arm hanging, flexion negative); discrete: sets the strength in posture mode" causality="input" variability="discrete" declaredType="unit=rad,displayUnit=deg" start="-0.5235987755982988" min="-6.283185307179586" max="6.283185307179586"/>
    <Float64 name="q2" valueReference="1" description="joint variable (modified DH; 0 = arm hanging, flexion negative)" causality="input" variability="continuous" declaredType="unit=rad,displayUnit=deg" start="0.0" min="-6.283185307179586" max="6.283185307179586"/>
    <Float64 name="q3" valueReference="2" description="joint variable (modified DH; 0 = arm hanging, flexion negative)" causality="input" variability="continuous" declaredType="unit=rad,displayUnit=deg" start="0.0" min="-6.283185307179586" max="6.283185307179586"/>
    <Float64 name="q4" valueReference="3" description="joint variable (modified DH; 0 = arm hanging, flexion negative); discrete: sets the strength in posture mode" causality="input" variability="discrete" declaredType="unit=rad,displayUnit=deg" start="-1.5707963267948966" min="-6.283185307179586" max="6.283185307179586"/>
    <Float64 name="q5" valueReference="4" description="joint variable (modified DH; 0 = arm hanging, flexion negative)" causality="input" variability="continuous" declaredType="unit=rad,displayUnit=deg" start="0.0" min="-6.283185307179586" max="6.283185307179586"/>
    <Float64 name="qd1" valueReference="5" description="joint velocity" causality="input" variability="continuous" declaredType="unit=rad/s,displayUnit=deg/s" start="0.0" min="-200.0" max="200.0"/>
    <Float64 name="qd2" valueReference="6" description="joint velocity" causality="input" variability="continuous" declaredType="unit=rad/s,displayUnit=deg/s" start="0.0" min="-200.0" max="200.0"/>
    <Float64 name="qd3" valueReference="7" description="joint velocity" causality="input" variability="continuous" declaredType="unit=rad/s,displayUnit=deg/s" start="0.0" min="-200.0" max="200.0"/>
    <Float64 name="qd4" valueReference="8" description="joint velocity" causality="input" variability="continuous" declaredType="unit=rad/s,displayUnit=deg/s" start="0.0" min="-200.0" max="200.0"/>
    <Float64 name="qd5" valueReference="9" description="joint velocity" causality="input" variability="continuous" declaredType="unit=rad/s,displayUnit=deg/s" start="0.0" min="-200.0" max="200.0"/>
    <Float64 name="qdd1" valueReference="10" description="joint acceleration" causality="input" variability="continuous" declaredType="unit=rad/s2,displayUnit=deg/s2" start="0.0" min="-100000.0" max="100000.0"/>
    <Float64 name="qdd2" valueReference="11" description="joint acceleration" causality="input" variability="continuous" declaredType="unit=rad/s2,displayUnit=deg/s2" start="0.0" min="-100000.0" max="100000.0"/>
    <Float64 name="qdd3" valueReference="12" description="joint acceleration" causality="input" variability="continuous" declaredType="unit=rad/s2,displayUnit=deg/s2" start="0.0" min="-100000.0" max="100000.0"/>
    <Float64 name="qdd4" valueReference="13" description="joint acceleration" causality="input" variability="continuous" declaredType="unit=rad/s2,displayUnit=deg/s2" start="0.0" min="-100000.0" max="100000.0"/>
    <Float64 name="qdd5" valueReference="14" description="joint acceleration" causality="input" variability="continuous" declaredType="unit=rad/s2,displayUnit=deg/s2" start="0.0" min="-100000.0" max="100000.0"/>
    <Float64 name="load_mass" valueReference="15" description="tool mass held in the hand" causality="input" variability="continuous" declaredType="unit=kg" start="2.5" min="0.0" max="100.0"/>
    <Float64 name="thrust" valueReference="16" description="drilling thrust along the forearm axis, pushing the hand toward the elbow" causality="input" variability="continuous" declaredType="unit=N" start="24.525" min="-10000.0" max="10000.0"/>
    <Float64 name="force_x" valueReference="17" description="extra force on the hand, base frame (x forward, z up)" causality="input" variability="continuous" declaredType="unit=N" start="0.0" min="-10000.0" max="10000.0"/>
    <Float64 name="force_y" valueReference="18" description="extra force on the hand, base frame (x forward, z up)" causality="input" variability="continuous" declaredType="unit=N" start="0.0" min="-10000.0" max="10000.0"/>
    <Float64 name="force_z" valueReference="19" description="extra force on the hand, base frame (x forward, z up)" causality="input" variability="continuous" declaredType="unit=N" start="0.0" min="-10000.0" max="10000.0"/>
    <Float64 name="shoulder.torque" valueReference="20" description="external flexion moment, positive = flexion (as OpenSim&apos;s inverse dynamics); the load when load_source = external, ignored otherwise" causality="input" variability="continuous" declaredType="unit=N.m" start="0.0" min="-10000.0" max="10000.0"/>
    <Float64 name="elbow.torque" valueReference="21" description="external flexion moment, positive = flexion (as OpenSim&apos;s inverse dynamics); the load when load_source = external, ignored otherwise" causality="input" variability="continuous" declaredType="unit=N.m" start="0.0" min="-10000.0" max="10000.0"/>
    <Float64 name="base.pitch" valueReference="22" description="the torso&apos;s lean forward to gravity: R = Ry(pitch) Rx(roll), base frame of Table 3" causality="input" variability="continuous" declaredType="unit=rad,displayUnit=deg" start="0.0" min="-3.141592653589793" max="3.141592653589793"/>
    <Float64 name="base.roll" valueReference="23" description="the torso&apos;s lean to the right to gravity: R = Ry(pitch) Rx(roll)" causality="input" variability="continuous" declaredType="unit=rad,displayUnit=deg" start="0.0" min="-3.141592653589793" max="3.141592653589793"/>
    <Float64 name="base.ax" valueReference="24" description="linear acceleration of the shoulder&apos;s centre, base frame (x forward, y left, z up)" causality="input" variability="continuous" declaredType="unit=m/s2" start="0.0" min="-500.0" max="500.0"/>
    <Float64 name="base.ay" valueReference="25" description="linear acceleration of the shoulder&apos;s centre, base frame (x forward, y left, z up)" causality="input" variability="continuous" declaredType="unit=m/s2" start="0.0" min="-500.0" max="500.0"/>
    <Float64 name="base.az" valueReference="26" description="linear acceleration of the shoulder&apos;s centre, base frame (x forward, y left, z up)" causality="input" variability="continuous" declaredType="unit=m/s2" start="0.0" min="-500.0" max="500.0"/>
    <Float64 name="base.wx" valueReference="27" description="the torso&apos;s angular velocity, base frame" causality="input" variability="continuous" declaredType="unit=rad/s,displayUnit=deg/s" start="0.0" min="-200.0" max="200.0"/>
    <Float64 name="base.wy" valueReference="28" description="the torso&apos;s angular velocity, base frame" causality="input" variability="continuous" declaredType="unit=rad/s,displayUnit=deg/s" start="0.0" min="-200.0" max="200.0"/>
    <Float64 name="base.wz" valueReference="29" description="the torso&apos;s angular velocity, base frame" causality="input" variability="continuous" declaredType="unit=rad/s,displayUnit=deg/s" start="0.0" min="-200.0" max="200.0"/>
    <Float64 name="base.dwx" valueReference="30" description="the torso&apos;s angular acceleration, base frame" causality="input" variability="continuous" declaredType="unit=rad/s2,displayUnit=deg/s2" start="0.0" min="-100000.0" max="100000.0"/>
    <Float64 name="base.dwy" valueReference="31" description="the torso&apos;s angular acceleration, base frame" causality="input" variability="continuous" declaredType="unit=rad/s2,displayUnit=deg/s2" start="0.0" min="-100000.0" max="100000.0"/>
    <Float64 name="base.dwz" valueReference="32" description="the torso&apos;s angular acceleration, base frame" causality="input" variability="continuous" declaredType="unit=rad/s2,displayUnit=deg/s2" start="0.0" min="-100000.0" max="100000.0"/>
    <Float64 name="body_mass" valueReference="33" description="body mass M (Eq. 7)" causality="parameter" variability="fixed" initial="exact" declaredType="unit=kg" start="70.0" min="1.0" max="500.0"/>
    <Float64 name="body_height" valueReference="34" description="body height H (Eq. 8)" causality="parameter" variability="fixed" initial="exact" declaredType="unit=m" start="1.7" min="0.3" max="3.0"/>
    <Float64 name="gravity" valueReference="35" description="gravitational acceleration" causality="parameter" variability="fixed" initial="exact" declaredType="unit=m/s2" start="9.81" min="0.0" max="100.0"/>
    <Float64 name="tool_offset" valueReference="36" description="tool centre of mass beyond the wrist on the forearm axis" causality="parameter" variability="fixed" initial="exact" declaredType="unit=m" start="0.02" min="0.0" max="1.0"/>
    <Float64 name="shoulder.fatigue_rate" valueReference="37" description="fatigue rate k (Eq. 2); the paper: 1 per minute" causality="parameter" variability="fixed" initial="exact" declaredType="unit=1/s,displayUnit=1/min" start="0.016666666666666666" min="0.0" max="1.0"/>
    <Float64 name="shoulder.recovery_rate" valueReference="38" description="recovery rate R (Eq. 3); the paper: 2.4 per minute" causality="parameter" variability="fixed" initial="exact" declaredType="unit=1/s,displayUnit=1/min" start="0.04" min="0.0" max="1.0"/>
    <Float64 name="elbow.fatigue_rate" valueReference="39" description="fatigue rate k (Eq. 2); the paper: 1 per minute" causality="parameter" variability="fixed" initial="exact" declaredType="unit=1/s,displayUnit=1/min" start="0.016666666666666666" min="0.0" max="1.0"/>
    <Float64 name="elbow.recovery_rate" valueReference="40" description="recovery rate R (Eq. 3); the paper: 2.4 per minute" causality="parameter" variability="fixed" initial="exact" declaredType="unit=1/s,displayUnit=1/min" start="0.04" min="0.0" max="1.0"/>
    <Float64 name="shoulder.strength_z" valueReference="41" description="population position z of this joint: strength = mean + z SD" causality="parameter" variability="fixed" initial="exact" declaredType="unit=1" start="0.0" min="-4.0" max="4.0"/>
    <Float64 name="shoulder.strength_mean" valueReference="42" description="mean flexion strength (fixed mode; Table 5)" causality="parameter" variability="fixed" initial="exact" declaredType="unit=N.m" start="75.62" min="1.0" max="1000.0"/>
    <Float64 name="shoulder.strength_sd" valueReference="43" description="SD of flexion strength (fixed mode; Table 5)" causality="parameter" variability="fixed" initial="exact" declaredType="unit=N.m" start="17.476" min="0.0" max="500.0"/>
    <Float64 name="elbow.strength_z" valueReference="44" description="population position z of this joint: strength = mean + z SD" causality="parameter" variability="fixed" initial="exact" declaredType="unit=1" start="0.0" min="-4.0" max="4.0"/>
    <Float64 name="elbow.strength_mean" valueReference="45" description="mean flexion strength (fixed mode; Table 5)" causality="parameter" variability="fixed" initial="exact" declaredType="unit=N.m" start="75.141" min="1.0" max="1000.0"/>
    <Float64 name="elbow.strength_sd" valueReference="46" description="SD of flexion strength (fixed mode; Table 5)" causality="parameter" variability="fixed" initial="exact" declaredType="unit=N.m" start="18.47" min="0.0" max="500.0"/>
    <Float64 name="strength.shoulder_angle_offset" valueReference="47" description="posture mode: Chaffin&apos;s shoulder angle at q1 = 0 (assumption, docs/model.md)" causality="parameter" variability="fixed" initial="exact" declaredType="unit=rad,displayUnit=deg" start="1.0471975511965976" min="-6.283185307179586" max="6.283185307179586"/>
    <Float64 name="upper_arm.mass" valueReference="48" description="segment_model = given: the upper_arm&apos;s mass" causality="parameter" variability="fixed" initial="exact" declaredType="unit=kg" start="1.9599300000000002" min="0.01" max="50.0"/>
    <Float64 name="upper_arm.length" valueReference="49" description="segment_model = given: the upper_arm&apos;s length, shoulder to elbow" causality="parameter" variability="fixed" initial="exact" declaredType="unit=m" start="0.3162" min="0.0" max="1.5"/>
    <Float64 name="upper_arm.com" valueReference="50" description="segment_model = given: the upper_arm&apos;s centre of mass, distance from the shoulder" causality="parameter" variability="fixed" initial="exact" declaredType="unit=m" start="0.1581" min="0.0" max="1.5"/>
    <Float64 name="upper_arm.inertia_transverse" valueReference="51" description="segment_model = given: the upper_arm&apos;s moment of inertia about its centre of mass, across the segment" causality="parameter" variability="fixed" initial="exact" declaredType="unit=kg.m2" start="0.017095345186401562" min="0.0" max="10.0"/>
    <Float64 name="upper_arm.inertia_axial" valueReference="52" description="segment_model = given: the upper_arm&apos;s moment of inertia about its own axis" causality="parameter" variability="fixed" initial="exact" declaredType="unit=kg.m2" start="0.001530926434603125" min="0.0" max="10.0"/>
    <Float64 name="forearm.mass" valueReference="53" description="segment_model = given: the forearm&apos;s mass" causality="parameter" variability="fixed" initial="exact" declaredType="unit=kg" start="1.61007" min="0.01" max="50.0"/>
    <Float64 name="forearm.length" valueReference="54" description="segment_model = given: the forearm&apos;s length, elbow to wrist, the hand included" causality="parameter" variability="fixed" initial="exact" declaredType="unit=m" start="0.24819999999999998" min="0.0" max="1.5"/>
    <Float64 name="forearm.com" valueReference="55" description="segment_model = given: the forearm&apos;s centre of mass, distance from the elbow" causality="parameter" variability="fixed" initial="exact" declaredType="unit=m" start="0.12409999999999999" min="0.0" max="1.5"/>
    <Float64 name="forearm.inertia_transverse" valueReference="56" description="segment_model = given: the forearm&apos;s moment of inertia about its centre of mass, across the segment" causality="parameter" variability="fixed" initial="exact" declaredType="unit=kg.m2" start="0.008652904190098435" min="0.0" max="10.0"/>
    <Float64 name="forearm.inertia_axial" valueReference="57" description="segment_model = given: the forearm&apos;s moment of inertia about its own axis" causality="parameter" variability="fixed" initial="exact" declaredType="unit=kg.m2" start="0.0007748869423968748" min="0.0" max="10.0"/>
    <Float64 name="endurance_cap" valueReference="58" description="endurance reported when the joint never exhausts" causality="parameter" variability="fixed" initial="exact" declaredType="unit=s" start="86400.0" min="1.0" max="1000000000.0"/>
    <Float64 name="discomfort.shoulder.lower" valueReference="59" description="discomfort (Eq. 12-15), flexion angle, flexion positive" causality="parameter" variability="fixed" initial="exact" declaredType="unit=rad,displayUnit=deg" start="-1.0471975511965976" min="-6.283185307179586" max="6.283185307179586"/>
    <Float64 name="discomfort.shoulder.upper" valueReference="60" description="discomfort (Eq. 12-15), flexion angle, flexion positive" causality="parameter" variability="fixed" initial="exact" declaredType="unit=rad,displayUnit=deg" start="3.141592653589793" min="-6.283185307179586" max="6.283185307179586"/>
    <Float64 name="discomfort.shoulder.neutral" valueReference="61" description="discomfort (Eq. 12-15), flexion angle, flexion positive" causality="parameter" variability="fixed" initial="exact" declaredType="unit=rad,displayUnit=deg" start="0.0" min="-6.283185307179586" max="6.283185307179586"/>
    <Float64 name="discomfort.shoulder.weight" valueReference="62" description="discomfort (Eq. 12-15), flexion angle, flexion positive" causality="parameter" variability="fixed" initial="exact" declaredType="unit=1" start="1.0" min="0.0" max="1000000.0"/>
    <Float64 name="discomfort.elbow.lower" valueReference="63" description="discomfort (Eq. 12-15), flexion angle, flexion positive" causality="parameter" variability="fixed" initial="exact" declaredType="unit=rad,displayUnit=deg" start="0.0" min="-6.283185307179586" max="6.283185307179586"/>
    <Float64 name="discomfort.elbow.upper" valueReference="64" description="discomfort (Eq. 12-15), flexion angle, flexion positive" causality="parameter" variability="fixed" initial="exact" declaredType="unit=rad,displayUnit=deg" start="2.6179938779914944" min="-6.283185307179586" max="6.283185307179586"/>
    <Float64 name="discomfort.elbow.neutral" valueReference="65" description="discomfort (Eq. 12-15), flexion angle, flexion positive" causality="parameter" variability="fixed" initial="exact" declaredType="unit=rad,displayUnit=deg" start="1.2217304763960306" min="-6.283185307179586" max="6.283185307179586"/>
    <Float64 name="discomfort.elbow.weight" valueReference="66" description="discomfort (Eq. 12-15), flexion angle, flexion positive" causality="parameter" variability="fixed" initial="exact" declaredType="unit=1" start="1.0" min="0.0" max="1000000.0"/>
    <Float64 name="tau1" valueReference="67" description="actuator torque of the built-in arm, robotics sign convention (inverse dynamics)" causality="output" variability="continuous" initial="calculated" declaredType="unit=N.m"/>
    <Float64 name="tau2" valueReference="68" description="actuator torque of the built-in arm, robotics sign convention (inverse dynamics)" causality="output" variability="continuous" initial="calculated" declaredType="unit=N.m"/>
    <Float64 name="tau3" valueReference="69" description="actuator torque of the built-in arm, robotics sign convention (inverse dynamics)" causality="output" variability="continuous" initial="calculated" declaredType="unit=N.m"/>
    <Float64 name="tau4" valueReference="70" description="actuator torque of the built-in arm, robotics sign convention (inverse dynamics)" causality="output" variability="continuous" initial="calculated" declaredType="unit=N.m"/>
    <Float64 name="tau5" valueReference="71" description="actuator torque of the built-in arm, robotics sign convention (inverse dynamics)" causality="output" variability="continuous" initial="calculated" declaredType="unit=N.m"/>
    <Float64 name="shoulder.load" valueReference="72" description="flexion load (&gt;= 0)" causality="output" variability="continuous" initial="calculated" declaredType="unit=N.m"/>
    <Float64 name="shoulder.strength_max" valueReference="73" description="maximum strength now (mean + z SD)" causality="output" variability="continuous" initial="calculated" declaredType="unit=N.m"/>
    <Float64 name="shoulder.strength" valueReference="74" description="current strength (continuous state)" causality="output" variability="continuous" initial="calculated" declaredType="unit=N.m"/>
    <Float64 name="shoulder.U" valueReference="75" description="fatigue index U (Eq. 1, continuous state)" causality="output" variability="continuous" initial="calculated" declaredType="unit=s"/>
    <Float64 name="shoulder.fatigue_level" valueReference="76" description="ln(strength_max/strength), Table 6 &apos;U of 30 s&apos;" causality="output" variability="continuous" initial="calculated" declaredType="unit=1"/>
    <Float64 name="shoulder.load_ratio" valueReference="77" description="load / strength_max" causality="output" variability="continuous" initial="calculated" declaredType="unit=1"/>
    <Float64 name="shoulder.endurance" valueReference="78" description="time left at this load until strength = load (capped)" causality="output" variability="continuous" initial="calculated" declaredType="unit=s"/>
    <Float64 name="shoulder.discomfort" valueReference="79" description="discomfort (Eq. 12) of this joint" causality="output" variability="continuous" initial="calculated" declaredType="unit=1"/>
    <Float64 name="der(shoulder.strength)" valueReference="80" description="rate of change of the strength" causality="local" variability="continuous" initial="calculated" declaredType="unit=N.m/s" derivative="74"/>
    <Float64 name="der(shoulder.U)" valueReference="81" description="rate of change of U (Eq. 1)" causality="local" variability="continuous" initial="calculated" declaredType="unit=1" derivative="75"/>
    <Float64 name="elbow.load" valueReference="82" description="flexion load (&gt;= 0)" causality="output" variability="continuous" initial="calculated" declaredType="unit=N.m"/>
    <Float64 name="elbow.strength_max" valueReference="83" description="maximum strength now (mean + z SD)" causality="output" variability="continuous" initial="calculated" declaredType="unit=N.m"/>
    <Float64 name="elbow.strength" valueReference="84" description="current strength (continuous state)" causality="output" variability="continuous" initial="calculated" declaredType="unit=N.m"/>
    <Float64 name="elbow.U" valueReference="85" description="fatigue index U (Eq. 1, continuous state)" causality="output" variability="continuous" initial="calculated" declaredType="unit=s"/>
    <Float64 name="elbow.fatigue_level" valueReference="86" description="ln(strength_max/strength), Table 6 &apos;U of 30 s&apos;" causality="output" variability="continuous" initial="calculated" declaredType="unit=1"/>
    <Float64 name="elbow.load_ratio" valueReference="87" description="load / strength_max" causality="output" variability="continuous" initial="calculated" declaredType="unit=1"/>
    <Float64 name="elbow.endurance" valueReference="88" description="time left at this load until strength = load (capped)" causality="output" variability="continuous" initial="calculated" declaredType="unit=s"/>
    <Float64 name="elbow.discomfort" valueReference="89" description="discomfort (Eq. 12) of this joint" causality="output" variability="continuous" initial="calculated" declaredType="unit=1"/>
    <Float64 name="der(elbow.strength)" valueReference="90" description="rate of change of the strength" causality="local" variability="continuous" initial="calculated" declaredType="unit=N.m/s" derivative="84"/>
    <Float64 name="der(elbow.U)" valueReference="91" description="rate of change of U (Eq. 1)" causality="local" variability="continuous" initial="calculated" declaredType="unit=1" derivative="85"/>
    <Float64 name="stress_index" valueReference="92" description="stress index (Eq. 11)" causality="output" variability="continuous" initial="calculated" declaredType="unit=1"/>
    <Float64 name="discomfort" valueReference="93" description="discomfort of shoulder plus elbow (Eq. 12)" causality="output" variability="continuous" initial="calculated" declaredType="unit=1"/>
    <Float64 name="hand_x" valueReference="94" description="wrist position, base frame" causality="output" variability="continuous" initial="calculated" declaredType="unit=m"/>
    <Float64 name="hand_y" valueReference="95" description="wrist position, base frame" causality="output" variability="continuous" initial="calculated" declaredType="unit=m"/>
    <Float64 name="hand_z" valueReference="96" description="wrist position, base frame" causality="output" variability="continuous" initial="calculated" declaredType="unit=m"/>
    <Enumeration name="strength_mode" valueReference="1000000" description="strength model" causality="parameter" variability="fixed" initial="exact" declaredType="StrengthMode" start="2"/>
    <Enumeration name="recovery_mode" valueReference="1000001" description="recovery rule" causality="parameter" variability="fixed" initial="exact" declaredType="RecoveryMode" start="1"/>
    <Enumeration name="discomfort.penalty_form" valueReference="1000002" description="limit penalty form (docs/model.md)" causality="parameter" variability="fixed" initial="exact" declaredType="PenaltyForm" start="1"/>
    <Enumeration name="load_source" valueReference="1000003" description="where the joint loads come from" causality="parameter" variability="fixed" initial="exact" declaredType="LoadSource" start="1"/>
    <Enumeration name="segment_model" valueReference="1000004" description="where the segments come from" causality="parameter" variability="fixed" initial="exact" declaredType="SegmentModel" start="1"/>
    <Boolean name="resting" valueReference="2000000" description="the arm rests: no fatigue, recovery by Eq. 3" causality="input" variability="discrete" start="false"/>
    <Boolean name="stop_at_exhaustion" valueReference="2000001" description="end a step at the exact exhaustion time with fmi2Discard" causality="parameter" variability="tunable" initial="exact" start="false"/>
    <Boolean name="shoulder.exhausted" valueReference="2000002" description="strength has fallen to the load" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="elbow.exhausted" valueReference="2000003" description="strength has fallen to the load" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="eventIndicator_1" valueReference="3000001" description="Event indicator 1 (a state event where it changes sign)" causality="local" variability="continuous"/>
    <Float64 name="eventIndicator_2" valueReference="3000002" description="Event indicator 2 (a state event where it changes sign)" causality="local" variability="continuous"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="67"/>
    <Output valueReference="68"/>
    <Output valueReference="69"/>
    <Output valueReference="70"/>
    <Output valueReference="71"/>
    <Output valueReference="72"/>
    <Output valueReference="73"/>
    <Output valueReference="74"/>
    <Output valueReference="75"/>
    <Output valueReference="76"/>
    <Output valueReference="77"/>
    <Output valueReference="78"/>
    <Output valueReference="79"/>
    <Output valueReference="82"/>
    <Output valueReference="83"/>
    <Output valueReference="84"/>
    <Output valueReference="85"/>
    <Output valueReference="86"/>
    <Output valueReference="87"/>
    <Output valueReference="88"/>
    <Output valueReference="89"/>
    <Output valueReference="92"/>
    <Output valueReference="93"/>
    <Output valueReference="94"/>
    <Output valueReference="95"/>
    <Output valueReference="96"/>
    <Output valueReference="2000002"/>
    <Output valueReference="2000003"/>
    <ContinuousStateDerivative valueReference="80" dependencies="0 1 2 3 5 6 7 8 9 10 11 12 13 14 15 16 17 19 20 22 23 24 26 27 28 29 30 31 32 74 2000000"/>
    <ContinuousStateDerivative valueReference="81" dependencies="0 1 2 3 5 6 7 8 9 10 11 12 13 14 15 16 17 19 20 22 23 24 26 27 28 29 30 31 32 74 2000000"/>
    <ContinuousStateDerivative valueReference="90" dependencies="0 1 2 3 5 6 7 9 10 11 13 15 17 18 19 21 22 23 24 25 26 27 28 29 30 31 32 84 2000000"/>
    <ContinuousStateDerivative valueReference="91" dependencies="0 1 2 3 5 6 7 9 10 11 13 15 17 18 19 21 22 23 24 25 26 27 28 29 30 31 32 84 2000000"/>
    <InitialUnknown valueReference="67"/>
    <InitialUnknown valueReference="68"/>
    <InitialUnknown valueReference="69"/>
    <InitialUnknown valueReference="70"/>
    <InitialUnknown valueReference="71"/>
    <InitialUnknown valueReference="72"/>
    <InitialUnknown valueReference="73"/>
    <InitialUnknown valueReference="74"/>
    <InitialUnknown valueReference="75"/>
    <InitialUnknown valueReference="76"/>
    <InitialUnknown valueReference="77"/>
    <InitialUnknown valueReference="78"/>
    <InitialUnknown valueReference="79"/>
    <InitialUnknown valueReference="80"/>
    <InitialUnknown valueReference="81"/>
    <InitialUnknown valueReference="82"/>
    <InitialUnknown valueReference="83"/>
    <InitialUnknown valueReference="84"/>
    <InitialUnknown valueReference="85"/>
    <InitialUnknown valueReference="86"/>
    <InitialUnknown valueReference="87"/>
    <InitialUnknown valueReference="88"/>
    <InitialUnknown valueReference="89"/>
    <InitialUnknown valueReference="90"/>
    <InitialUnknown valueReference="91"/>
    <InitialUnknown valueReference="92"/>
    <InitialUnknown valueReference="93"/>
    <InitialUnknown valueReference="94"/>
    <InitialUnknown valueReference="95"/>
    <InitialUnknown valueReference="96"/>
    <InitialUnknown valueReference="2000002"/>
    <InitialUnknown valueReference="2000003"/>
    <EventIndicator valueReference="3000001"/>
    <EventIndicator valueReference="3000002"/>
  </ModelStructure>
</fmiModelDescription>
