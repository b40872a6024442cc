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
    <Float64Type name="unit=m" unit="m"/>
    <Float64Type name="unit=m/s2" unit="m/s2"/>
    <Float64Type name="unit=1/s,displayUnit=1/min" unit="1/s" displayUnit="1/min"/>
    <Float64Type name="unit=1" unit="1"/>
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
    <Float64 name="body_mass" valueReference="22" description="body mass M (Eq. 7)" causality="parameter" variability="fixed" initial="exact" declaredType="unit=kg" start="70.0" min="1.0" max="500.0"/>
    <Float64 name="body_height" valueReference="23" description="body height H (Eq. 8)" causality="parameter" variability="fixed" initial="exact" declaredType="unit=m" start="1.7" min="0.3" max="3.0"/>
    <Float64 name="gravity" valueReference="24" description="gravitational acceleration" causality="parameter" variability="fixed" initial="exact" declaredType="unit=m/s2" start="9.81" min="0.0" max="100.0"/>
    <Float64 name="tool_offset" valueReference="25" description="tool centre of mass beyond the wrist on the forearm axis" causality="parameter" variability="fixed" initial="exact" declaredType="unit=m" start="0.02" min="0.0" max="1.0"/>
    <Float64 name="shoulder.fatigue_rate" valueReference="26" description="fatigue rate k (Eq. 2); the paper: 1 per minute" causality="parameter" variability="fixed" initial="exact" declaredType="unit=1/s,displayUnit=1/min" start="0.016666666666666666" min="0.0" max="1.0"/>
    <Float64 name="shoulder.recovery_rate" valueReference="27" description="recovery rate R (Eq. 3); the paper: 2.4 per minute" causality="parameter" variability="fixed" initial="exact" declaredType="unit=1/s,displayUnit=1/min" start="0.04" min="0.0" max="1.0"/>
    <Float64 name="elbow.fatigue_rate" valueReference="28" description="fatigue rate k (Eq. 2); the paper: 1 per minute" causality="parameter" variability="fixed" initial="exact" declaredType="unit=1/s,displayUnit=1/min" start="0.016666666666666666" min="0.0" max="1.0"/>
    <Float64 name="elbow.recovery_rate" valueReference="29" description="recovery rate R (Eq. 3); the paper: 2.4 per minute" causality="parameter" variability="fixed" initial="exact" declaredType="unit=1/s,displayUnit=1/min" start="0.04" min="0.0" max="1.0"/>
    <Float64 name="shoulder.strength_z" valueReference="30" description="population position z of this joint: strength = mean + z SD" causality="parameter" variability="fixed" initial="exact" declaredType="unit=1" start="0.0" min="-4.0" max="4.0"/>
    <Float64 name="shoulder.strength_mean" valueReference="31" description="mean flexion strength (fixed mode; Table 5)" causality="parameter" variability="fixed" initial="exact" declaredType="unit=N.m" start="75.62" min="1.0" max="1000.0"/>
    <Float64 name="shoulder.strength_sd" valueReference="32" description="SD of flexion strength (fixed mode; Table 5)" causality="parameter" variability="fixed" initial="exact" declaredType="unit=N.m" start="17.476" min="0.0" max="500.0"/>
    <Float64 name="elbow.strength_z" valueReference="33" description="population position z of this joint: strength = mean + z SD" causality="parameter" variability="fixed" initial="exact" declaredType="unit=1" start="0.0" min="-4.0" max="4.0"/>
    <Float64 name="elbow.strength_mean" valueReference="34" description="mean flexion strength (fixed mode; Table 5)" causality="parameter" variability="fixed" initial="exact" declaredType="unit=N.m" start="75.141" min="1.0" max="1000.0"/>
    <Float64 name="elbow.strength_sd" valueReference="35" description="SD of flexion strength (fixed mode; Table 5)" causality="parameter" variability="fixed" initial="exact" declaredType="unit=N.m" start="18.47" min="0.0" max="500.0"/>
    <Float64 name="strength.shoulder_angle_offset" valueReference="36" description="posture mode: Chaffin&apos;s shoulder angle at q1 = 0 (assumption, docs/model.md)" causality="parameter" variability="fixed" initial="exact" declaredType="unit=rad,displayUnit=deg" start="1.0471975511965976" min="-6.283185307179586" max="6.283185307179586"/>
    <Float64 name="endurance_cap" valueReference="37" description="endurance reported when the joint never exhausts" causality="parameter" variability="fixed" initial="exact" declaredType="unit=s" start="86400.0" min="1.0" max="1000000000.0"/>
    <Float64 name="discomfort.shoulder.lower" valueReference="38" description="discomfort (Eq. 12-15), flexion angle, flexion positive" causality="parameter" variability="fixed" initial="exact" declaredType="unit=rad,displayUnit=deg" start="-1.0471975511965976" min="-6.283185307179586" max="6.283185307179586"/>
    <Float64 name="discomfort.shoulder.upper" valueReference="39" description="discomfort (Eq. 12-15), flexion angle, flexion positive" causality="parameter" variability="fixed" initial="exact" declaredType="unit=rad,displayUnit=deg" start="3.141592653589793" min="-6.283185307179586" max="6.283185307179586"/>
    <Float64 name="discomfort.shoulder.neutral" valueReference="40" description="discomfort (Eq. 12-15), flexion angle, flexion positive" causality="parameter" variability="fixed" initial="exact" declaredType="unit=rad,displayUnit=deg" start="0.0" min="-6.283185307179586" max="6.283185307179586"/>
    <Float64 name="discomfort.shoulder.weight" valueReference="41" description="discomfort (Eq. 12-15), flexion angle, flexion positive" causality="parameter" variability="fixed" initial="exact" declaredType="unit=1" start="1.0" min="0.0" max="1000000.0"/>
    <Float64 name="discomfort.elbow.lower" valueReference="42" description="discomfort (Eq. 12-15), flexion angle, flexion positive" causality="parameter" variability="fixed" initial="exact" declaredType="unit=rad,displayUnit=deg" start="0.0" min="-6.283185307179586" max="6.283185307179586"/>
    <Float64 name="discomfort.elbow.upper" valueReference="43" description="discomfort (Eq. 12-15), flexion angle, flexion positive" causality="parameter" variability="fixed" initial="exact" declaredType="unit=rad,displayUnit=deg" start="2.6179938779914944" min="-6.283185307179586" max="6.283185307179586"/>
    <Float64 name="discomfort.elbow.neutral" valueReference="44" description="discomfort (Eq. 12-15), flexion angle, flexion positive" causality="parameter" variability="fixed" initial="exact" declaredType="unit=rad,displayUnit=deg" start="1.2217304763960306" min="-6.283185307179586" max="6.283185307179586"/>
    <Float64 name="discomfort.elbow.weight" valueReference="45" description="discomfort (Eq. 12-15), flexion angle, flexion positive" causality="parameter" variability="fixed" initial="exact" declaredType="unit=1" start="1.0" min="0.0" max="1000000.0"/>
    <Float64 name="tau1" valueReference="46" description="actuator torque of the built-in arm, robotics sign convention (inverse dynamics)" causality="output" variability="continuous" initial="calculated" declaredType="unit=N.m"/>
    <Float64 name="tau2" valueReference="47" description="actuator torque of the built-in arm, robotics sign convention (inverse dynamics)" causality="output" variability="continuous" initial="calculated" declaredType="unit=N.m"/>
    <Float64 name="tau3" valueReference="48" description="actuator torque of the built-in arm, robotics sign convention (inverse dynamics)" causality="output" variability="continuous" initial="calculated" declaredType="unit=N.m"/>
    <Float64 name="tau4" valueReference="49" description="actuator torque of the built-in arm, robotics sign convention (inverse dynamics)" causality="output" variability="continuous" initial="calculated" declaredType="unit=N.m"/>
    <Float64 name="tau5" valueReference="50" description="actuator torque of the built-in arm, robotics sign convention (inverse dynamics)" causality="output" variability="continuous" initial="calculated" declaredType="unit=N.m"/>
    <Float64 name="shoulder.load" valueReference="51" description="flexion load (&gt;= 0)" causality="output" variability="continuous" initial="calculated" declaredType="unit=N.m"/>
    <Float64 name="shoulder.strength_max" valueReference="52" description="maximum strength now (mean + z SD)" causality="output" variability="continuous" initial="calculated" declaredType="unit=N.m"/>
    <Float64 name="shoulder.strength" valueReference="53" description="current strength (continuous state)" causality="output" variability="continuous" initial="calculated" declaredType="unit=N.m"/>
    <Float64 name="shoulder.U" valueReference="54" description="fatigue index U (Eq. 1, continuous state)" causality="output" variability="continuous" initial="calculated" declaredType="unit=s"/>
    <Float64 name="shoulder.fatigue_level" valueReference="55" description="ln(strength_max/strength), Table 6 &apos;U of 30 s&apos;" causality="output" variability="continuous" initial="calculated" declaredType="unit=1"/>
    <Float64 name="shoulder.load_ratio" valueReference="56" description="load / strength_max" causality="output" variability="continuous" initial="calculated" declaredType="unit=1"/>
    <Float64 name="shoulder.endurance" valueReference="57" description="time left at this load until strength = load (capped)" causality="output" variability="continuous" initial="calculated" declaredType="unit=s"/>
    <Float64 name="shoulder.discomfort" valueReference="58" description="discomfort (Eq. 12) of this joint" causality="output" variability="continuous" initial="calculated" declaredType="unit=1"/>
    <Float64 name="der(shoulder.strength)" valueReference="59" description="rate of change of the strength" causality="local" variability="continuous" initial="calculated" declaredType="unit=N.m/s" derivative="53"/>
    <Float64 name="der(shoulder.U)" valueReference="60" description="rate of change of U (Eq. 1)" causality="local" variability="continuous" initial="calculated" declaredType="unit=1" derivative="54"/>
    <Float64 name="elbow.load" valueReference="61" description="flexion load (&gt;= 0)" causality="output" variability="continuous" initial="calculated" declaredType="unit=N.m"/>
    <Float64 name="elbow.strength_max" valueReference="62" description="maximum strength now (mean + z SD)" causality="output" variability="continuous" initial="calculated" declaredType="unit=N.m"/>
    <Float64 name="elbow.strength" valueReference="63" description="current strength (continuous state)" causality="output" variability="continuous" initial="calculated" declaredType="unit=N.m"/>
    <Float64 name="elbow.U" valueReference="64" description="fatigue index U (Eq. 1, continuous state)" causality="output" variability="continuous" initial="calculated" declaredType="unit=s"/>
    <Float64 name="elbow.fatigue_level" valueReference="65" description="ln(strength_max/strength), Table 6 &apos;U of 30 s&apos;" causality="output" variability="continuous" initial="calculated" declaredType="unit=1"/>
    <Float64 name="elbow.load_ratio" valueReference="66" description="load / strength_max" causality="output" variability="continuous" initial="calculated" declaredType="unit=1"/>
    <Float64 name="elbow.endurance" valueReference="67" description="time left at this load until strength = load (capped)" causality="output" variability="continuous" initial="calculated" declaredType="unit=s"/>
    <Float64 name="elbow.discomfort" valueReference="68" description="discomfort (Eq. 12) of this joint" causality="output" variability="continuous" initial="calculated" declaredType="unit=1"/>
    <Float64 name="der(elbow.strength)" valueReference="69" description="rate of change of the strength" causality="local" variability="continuous" initial="calculated" declaredType="unit=N.m/s" derivative="63"/>
    <Float64 name="der(elbow.U)" valueReference="70" description="rate of change of U (Eq. 1)" causality="local" variability="continuous" initial="calculated" declaredType="unit=1" derivative="64"/>
    <Float64 name="stress_index" valueReference="71" description="stress index (Eq. 11)" causality="output" variability="continuous" initial="calculated" declaredType="unit=1"/>
    <Float64 name="discomfort" valueReference="72" description="discomfort of shoulder plus elbow (Eq. 12)" causality="output" variability="continuous" initial="calculated" declaredType="unit=1"/>
    <Float64 name="hand_x" valueReference="73" description="wrist position, base frame" causality="output" variability="continuous" initial="calculated" declaredType="unit=m"/>
    <Float64 name="hand_y" valueReference="74" description="wrist position, base frame" causality="output" variability="continuous" initial="calculated" declaredType="unit=m"/>
    <Float64 name="hand_z" valueReference="75" description="wrist position, base frame" causality="output" variability="continuous" initial="calculated" declaredType="unit=m"/>
    <Enumeration name="strength_mode" valueReference="1000000" description="strength model" causality="parameter" variability="fixed" initial="exact" declaredType="StrengthMode" start="2"/>
    <Enumeration name="recovery_mode" valueReference="1000001" description="recovery rule" causality="parameter" variability="fixed" initial="exact" declaredType="RecoveryMode" start="1"/>
    <Enumeration name="discomfort.penalty_form" valueReference="1000002" description="limit penalty form (docs/model.md)" causality="parameter" variability="fixed" initial="exact" declaredType="PenaltyForm" start="1"/>
    <Enumeration name="load_source" valueReference="1000003" description="where the joint loads come from" causality="parameter" variability="fixed" initial="exact" declaredType="LoadSource" start="1"/>
    <Boolean name="resting" valueReference="2000000" description="the arm rests: no fatigue, recovery by Eq. 3" causality="input" variability="discrete" start="false"/>
    <Boolean name="stop_at_exhaustion" valueReference="2000001" description="end a step at the exact exhaustion time with fmi2Discard" causality="parameter" variability="tunable" initial="exact" start="false"/>
    <Boolean name="shoulder.exhausted" valueReference="2000002" description="strength has fallen to the load" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="elbow.exhausted" valueReference="2000003" description="strength has fallen to the load" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="eventIndicator_1" valueReference="3000001" description="Event indicator 1 (a state event where it changes sign)" causality="local" variability="continuous"/>
    <Float64 name="eventIndicator_2" valueReference="3000002" description="Event indicator 2 (a state event where it changes sign)" causality="local" variability="continuous"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="46"/>
    <Output valueReference="47"/>
    <Output valueReference="48"/>
    <Output valueReference="49"/>
    <Output valueReference="50"/>
    <Output valueReference="51"/>
    <Output valueReference="52"/>
    <Output valueReference="53"/>
    <Output valueReference="54"/>
    <Output valueReference="55"/>
    <Output valueReference="56"/>
    <Output valueReference="57"/>
    <Output valueReference="58"/>
    <Output valueReference="61"/>
    <Output valueReference="62"/>
    <Output valueReference="63"/>
    <Output valueReference="64"/>
    <Output valueReference="65"/>
    <Output valueReference="66"/>
    <Output valueReference="67"/>
    <Output valueReference="68"/>
    <Output valueReference="71"/>
    <Output valueReference="72"/>
    <Output valueReference="73"/>
    <Output valueReference="74"/>
    <Output valueReference="75"/>
    <Output valueReference="2000002"/>
    <Output valueReference="2000003"/>
    <ContinuousStateDerivative valueReference="59" dependencies="0 1 2 3 5 6 7 8 9 10 11 12 13 14 15 16 17 19 20 53 2000000"/>
    <ContinuousStateDerivative valueReference="60" dependencies="0 1 2 3 5 6 7 8 9 10 11 12 13 14 15 16 17 19 20 53 2000000"/>
    <ContinuousStateDerivative valueReference="69" dependencies="0 1 2 3 5 6 7 9 10 11 13 15 17 18 19 21 63 2000000"/>
    <ContinuousStateDerivative valueReference="70" dependencies="0 1 2 3 5 6 7 9 10 11 13 15 17 18 19 21 63 2000000"/>
    <InitialUnknown valueReference="46"/>
    <InitialUnknown valueReference="47"/>
    <InitialUnknown valueReference="48"/>
    <InitialUnknown valueReference="49"/>
    <InitialUnknown valueReference="50"/>
    <InitialUnknown valueReference="51"/>
    <InitialUnknown valueReference="52"/>
    <InitialUnknown valueReference="53"/>
    <InitialUnknown valueReference="54"/>
    <InitialUnknown valueReference="55"/>
    <InitialUnknown valueReference="56"/>
    <InitialUnknown valueReference="57"/>
    <InitialUnknown valueReference="58"/>
    <InitialUnknown valueReference="59"/>
    <InitialUnknown valueReference="60"/>
    <InitialUnknown valueReference="61"/>
    <InitialUnknown valueReference="62"/>
    <InitialUnknown valueReference="63"/>
    <InitialUnknown valueReference="64"/>
    <InitialUnknown valueReference="65"/>
    <InitialUnknown valueReference="66"/>
    <InitialUnknown valueReference="67"/>
    <InitialUnknown valueReference="68"/>
    <InitialUnknown valueReference="69"/>
    <InitialUnknown valueReference="70"/>
    <InitialUnknown valueReference="71"/>
    <InitialUnknown valueReference="72"/>
    <InitialUnknown valueReference="73"/>
    <InitialUnknown valueReference="74"/>
    <InitialUnknown valueReference="75"/>
    <InitialUnknown valueReference="2000002"/>
    <InitialUnknown valueReference="2000003"/>
    <EventIndicator valueReference="3000001"/>
    <EventIndicator valueReference="3000002"/>
  </ModelStructure>
</fmiModelDescription>
