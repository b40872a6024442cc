<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="ArmFatigue" guid="{bd7c19d8-8b28-45f1-b57b-bc14ade7ddac}" description="Muscle fatigue and recovery of shoulder and elbow flexion with a 5-joint arm (Ma, Chablat, Bennis, Zhang, Guillaume 2010)" author="ArmFatigue developers" version="0.1.0" license="MIT OR Apache-2.0" generationTool="fmi2 (Rust) 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="2">
  <ModelExchange modelIdentifier="ArmFatigue" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="ArmFatigue" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <SimpleType name="StrengthMode" description="where the maximum strength comes from">
      <Enumeration>
        <Item name="posture_regression" value="1" description="Chaffin-form regression in the elbow and shoulder angles"/>
        <Item name="fixed" value="2" description="mean and SD given (Table 5)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="RecoveryMode" description="when recovery acts">
      <Enumeration>
        <Item name="paper" value="1" description="fatigue while working, recovery (Eq. 3) only while resting"/>
        <Item name="simultaneous" value="2" description="fatigue and recovery at once"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="PenaltyForm" description="limit penalty of Eq. 14-15">
      <Enumeration>
        <Item name="vanishing_inside" value="1" description="(sin/2 + 1/2)^100: 1 at a limit, ~0 inside"/>
        <Item name="as_printed" value="2" description="(sin/2 + 1)^100 as printed in the paper"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="SegmentModel" description="where the arm&apos;s segments come from">
      <Enumeration>
        <Item name="body_fractions" value="1" description="Eq. 7-9: fractions of body_mass and body_height, uniform cylinders"/>
        <Item name="given" value="2" description="the upper_arm.* and forearm.* parameters (a human model&apos;s own)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="LoadSource" description="what drives the fatigue">
      <Enumeration>
        <Item name="arm" value="1" description="the built-in arm: load = max(0, -tau) of its inverse dynamics"/>
        <Item name="external" value="2" description="the inputs shoulder.torque, elbow.torque: load = max(0, torque)"/>
      </Enumeration>
    </SimpleType>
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
    <!-- Index 1 -->
    <ScalarVariable name="q1" valueReference="0" description="joint variable (modified DH; 0 = arm hanging, flexion negative); discrete: sets the strength in posture mode" causality="input" variability="discrete">
      <Real unit="rad" displayUnit="deg" start="-0.5235987755982988" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <!-- Index 2 -->
    <ScalarVariable name="q2" valueReference="1" description="joint variable (modified DH; 0 = arm hanging, flexion negative)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <!-- Index 3 -->
    <ScalarVariable name="q3" valueReference="2" description="joint variable (modified DH; 0 = arm hanging, flexion negative)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <!-- Index 4 -->
    <ScalarVariable name="q4" valueReference="3" description="joint variable (modified DH; 0 = arm hanging, flexion negative); discrete: sets the strength in posture mode" causality="input" variability="discrete">
      <Real unit="rad" displayUnit="deg" start="-1.5707963267948966" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <!-- Index 5 -->
    <ScalarVariable name="q5" valueReference="4" description="joint variable (modified DH; 0 = arm hanging, flexion negative)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <!-- Index 6 -->
    <ScalarVariable name="qd1" valueReference="5" description="joint velocity" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0" min="-200.0" max="200.0"/>
    </ScalarVariable>
    <!-- Index 7 -->
    <ScalarVariable name="qd2" valueReference="6" description="joint velocity" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0" min="-200.0" max="200.0"/>
    </ScalarVariable>
    <!-- Index 8 -->
    <ScalarVariable name="qd3" valueReference="7" description="joint velocity" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0" min="-200.0" max="200.0"/>
    </ScalarVariable>
    <!-- Index 9 -->
    <ScalarVariable name="qd4" valueReference="8" description="joint velocity" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0" min="-200.0" max="200.0"/>
    </ScalarVariable>
    <!-- Index 10 -->
    <ScalarVariable name="qd5" valueReference="9" description="joint velocity" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0" min="-200.0" max="200.0"/>
    </ScalarVariable>
    <!-- Index 11 -->
    <ScalarVariable name="qdd1" valueReference="10" description="joint acceleration" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0" min="-100000.0" max="100000.0"/>
    </ScalarVariable>
    <!-- Index 12 -->
    <ScalarVariable name="qdd2" valueReference="11" description="joint acceleration" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0" min="-100000.0" max="100000.0"/>
    </ScalarVariable>
    <!-- Index 13 -->
    <ScalarVariable name="qdd3" valueReference="12" description="joint acceleration" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0" min="-100000.0" max="100000.0"/>
    </ScalarVariable>
    <!-- Index 14 -->
    <ScalarVariable name="qdd4" valueReference="13" description="joint acceleration" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0" min="-100000.0" max="100000.0"/>
    </ScalarVariable>
    <!-- Index 15 -->
    <ScalarVariable name="qdd5" valueReference="14" description="joint acceleration" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0" min="-100000.0" max="100000.0"/>
    </ScalarVariable>
    <!-- Index 16 -->
    <ScalarVariable name="load_mass" valueReference="15" description="tool mass held in the hand" causality="input" variability="continuous">
      <Real unit="kg" start="2.5" min="0.0" max="100.0"/>
    </ScalarVariable>
    <!-- Index 17 -->
    <ScalarVariable name="thrust" valueReference="16" description="drilling thrust along the forearm axis, pushing the hand toward the elbow" causality="input" variability="continuous">
      <Real unit="N" start="24.525" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <!-- Index 18 -->
    <ScalarVariable name="force_x" valueReference="17" description="extra force on the hand, base frame (x forward, z up)" causality="input" variability="continuous">
      <Real unit="N" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <!-- Index 19 -->
    <ScalarVariable name="force_y" valueReference="18" description="extra force on the hand, base frame (x forward, z up)" causality="input" variability="continuous">
      <Real unit="N" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <!-- Index 20 -->
    <ScalarVariable name="force_z" valueReference="19" description="extra force on the hand, base frame (x forward, z up)" causality="input" variability="continuous">
      <Real unit="N" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <!-- Index 21 -->
    <ScalarVariable name="shoulder.torque" valueReference="20" description="external flexion moment, positive = flexion (as OpenSim&apos;s inverse dynamics); the load when load_source = external, ignored otherwise" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <!-- Index 22 -->
    <ScalarVariable name="elbow.torque" valueReference="21" description="external flexion moment, positive = flexion (as OpenSim&apos;s inverse dynamics); the load when load_source = external, ignored otherwise" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <!-- Index 23 -->
    <ScalarVariable name="base.pitch" valueReference="22" description="the torso&apos;s lean forward to gravity: R = Ry(pitch) Rx(roll), base frame of Table 3" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-3.141592653589793" max="3.141592653589793"/>
    </ScalarVariable>
    <!-- Index 24 -->
    <ScalarVariable name="base.roll" valueReference="23" description="the torso&apos;s lean to the right to gravity: R = Ry(pitch) Rx(roll)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-3.141592653589793" max="3.141592653589793"/>
    </ScalarVariable>
    <!-- Index 25 -->
    <ScalarVariable name="base.ax" valueReference="24" description="linear acceleration of the shoulder&apos;s centre, base frame (x forward, y left, z up)" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0" min="-500.0" max="500.0"/>
    </ScalarVariable>
    <!-- Index 26 -->
    <ScalarVariable name="base.ay" valueReference="25" description="linear acceleration of the shoulder&apos;s centre, base frame (x forward, y left, z up)" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0" min="-500.0" max="500.0"/>
    </ScalarVariable>
    <!-- Index 27 -->
    <ScalarVariable name="base.az" valueReference="26" description="linear acceleration of the shoulder&apos;s centre, base frame (x forward, y left, z up)" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0" min="-500.0" max="500.0"/>
    </ScalarVariable>
    <!-- Index 28 -->
    <ScalarVariable name="base.wx" valueReference="27" description="the torso&apos;s angular velocity, base frame" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0" min="-200.0" max="200.0"/>
    </ScalarVariable>
    <!-- Index 29 -->
    <ScalarVariable name="base.wy" valueReference="28" description="the torso&apos;s angular velocity, base frame" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0" min="-200.0" max="200.0"/>
    </ScalarVariable>
    <!-- Index 30 -->
    <ScalarVariable name="base.wz" valueReference="29" description="the torso&apos;s angular velocity, base frame" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0" min="-200.0" max="200.0"/>
    </ScalarVariable>
    <!-- Index 31 -->
    <ScalarVariable name="base.dwx" valueReference="30" description="the torso&apos;s angular acceleration, base frame" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0" min="-100000.0" max="100000.0"/>
    </ScalarVariable>
    <!-- Index 32 -->
    <ScalarVariable name="base.dwy" valueReference="31" description="the torso&apos;s angular acceleration, base frame" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0" min="-100000.0" max="100000.0"/>
    </ScalarVariable>
    <!-- Index 33 -->
    <ScalarVariable name="base.dwz" valueReference="32" description="the torso&apos;s angular acceleration, base frame" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0" min="-100000.0" max="100000.0"/>
    </ScalarVariable>
    <!-- Index 34 -->
    <ScalarVariable name="body_mass" valueReference="33" description="body mass M (Eq. 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="70.0" min="1.0" max="500.0"/>
    </ScalarVariable>
    <!-- Index 35 -->
    <ScalarVariable name="body_height" valueReference="34" description="body height H (Eq. 8)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.7" min="0.3" max="3.0"/>
    </ScalarVariable>
    <!-- Index 36 -->
    <ScalarVariable name="gravity" valueReference="35" description="gravitational acceleration" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="9.81" min="0.0" max="100.0"/>
    </ScalarVariable>
    <!-- Index 37 -->
    <ScalarVariable name="tool_offset" valueReference="36" description="tool centre of mass beyond the wrist on the forearm axis" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.02" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- Index 38 -->
    <ScalarVariable name="shoulder.fatigue_rate" valueReference="37" description="fatigue rate k (Eq. 2); the paper: 1 per minute" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" displayUnit="1/min" start="0.016666666666666666" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- Index 39 -->
    <ScalarVariable name="shoulder.recovery_rate" valueReference="38" description="recovery rate R (Eq. 3); the paper: 2.4 per minute" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" displayUnit="1/min" start="0.04" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- Index 40 -->
    <ScalarVariable name="elbow.fatigue_rate" valueReference="39" description="fatigue rate k (Eq. 2); the paper: 1 per minute" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" displayUnit="1/min" start="0.016666666666666666" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- Index 41 -->
    <ScalarVariable name="elbow.recovery_rate" valueReference="40" description="recovery rate R (Eq. 3); the paper: 2.4 per minute" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" displayUnit="1/min" start="0.04" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- Index 42 -->
    <ScalarVariable name="shoulder.strength_z" valueReference="41" description="population position z of this joint: strength = mean + z SD" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0" min="-4.0" max="4.0"/>
    </ScalarVariable>
    <!-- Index 43 -->
    <ScalarVariable name="shoulder.strength_mean" valueReference="42" description="mean flexion strength (fixed mode; Table 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="75.62" min="1.0" max="1000.0"/>
    </ScalarVariable>
    <!-- Index 44 -->
    <ScalarVariable name="shoulder.strength_sd" valueReference="43" description="SD of flexion strength (fixed mode; Table 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="17.476" min="0.0" max="500.0"/>
    </ScalarVariable>
    <!-- Index 45 -->
    <ScalarVariable name="elbow.strength_z" valueReference="44" description="population position z of this joint: strength = mean + z SD" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0" min="-4.0" max="4.0"/>
    </ScalarVariable>
    <!-- Index 46 -->
    <ScalarVariable name="elbow.strength_mean" valueReference="45" description="mean flexion strength (fixed mode; Table 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="75.141" min="1.0" max="1000.0"/>
    </ScalarVariable>
    <!-- Index 47 -->
    <ScalarVariable name="elbow.strength_sd" valueReference="46" description="SD of flexion strength (fixed mode; Table 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="18.47" min="0.0" max="500.0"/>
    </ScalarVariable>
    <!-- Index 48 -->
    <ScalarVariable name="strength.shoulder_angle_offset" valueReference="47" description="posture mode: Chaffin&apos;s shoulder angle at q1 = 0 (assumption, docs/model.md)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="1.0471975511965976" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <!-- Index 49 -->
    <ScalarVariable name="upper_arm.mass" valueReference="48" description="segment_model = given: the upper_arm&apos;s mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="1.9599300000000002" min="0.01" max="50.0"/>
    </ScalarVariable>
    <!-- Index 50 -->
    <ScalarVariable name="upper_arm.length" valueReference="49" description="segment_model = given: the upper_arm&apos;s length, shoulder to elbow" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.3162" min="0.0" max="1.5"/>
    </ScalarVariable>
    <!-- Index 51 -->
    <ScalarVariable name="upper_arm.com" valueReference="50" description="segment_model = given: the upper_arm&apos;s centre of mass, distance from the shoulder" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.1581" min="0.0" max="1.5"/>
    </ScalarVariable>
    <!-- Index 52 -->
    <ScalarVariable name="upper_arm.inertia_transverse" valueReference="51" description="segment_model = given: the upper_arm&apos;s moment of inertia about its centre of mass, across the segment" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.017095345186401562" min="0.0" max="10.0"/>
    </ScalarVariable>
    <!-- Index 53 -->
    <ScalarVariable name="upper_arm.inertia_axial" valueReference="52" description="segment_model = given: the upper_arm&apos;s moment of inertia about its own axis" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.001530926434603125" min="0.0" max="10.0"/>
    </ScalarVariable>
    <!-- Index 54 -->
    <ScalarVariable name="forearm.mass" valueReference="53" description="segment_model = given: the forearm&apos;s mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="1.61007" min="0.01" max="50.0"/>
    </ScalarVariable>
    <!-- Index 55 -->
    <ScalarVariable name="forearm.length" valueReference="54" description="segment_model = given: the forearm&apos;s length, elbow to wrist, the hand included" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.24819999999999998" min="0.0" max="1.5"/>
    </ScalarVariable>
    <!-- Index 56 -->
    <ScalarVariable name="forearm.com" valueReference="55" description="segment_model = given: the forearm&apos;s centre of mass, distance from the elbow" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.12409999999999999" min="0.0" max="1.5"/>
    </ScalarVariable>
    <!-- Index 57 -->
    <ScalarVariable name="forearm.inertia_transverse" valueReference="56" description="segment_model = given: the forearm&apos;s moment of inertia about its centre of mass, across the segment" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.008652904190098435" min="0.0" max="10.0"/>
    </ScalarVariable>
    <!-- Index 58 -->
    <ScalarVariable name="forearm.inertia_axial" valueReference="57" description="segment_model = given: the forearm&apos;s moment of inertia about its own axis" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.0007748869423968748" min="0.0" max="10.0"/>
    </ScalarVariable>
    <!-- Index 59 -->
    <ScalarVariable name="endurance_cap" valueReference="58" description="endurance reported when the joint never exhausts" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="86400.0" min="1.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 60 -->
    <ScalarVariable name="discomfort.shoulder.lower" valueReference="59" description="discomfort (Eq. 12-15), flexion angle, flexion positive" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-1.0471975511965976" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <!-- Index 61 -->
    <ScalarVariable name="discomfort.shoulder.upper" valueReference="60" description="discomfort (Eq. 12-15), flexion angle, flexion positive" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="3.141592653589793" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <!-- Index 62 -->
    <ScalarVariable name="discomfort.shoulder.neutral" valueReference="61" description="discomfort (Eq. 12-15), flexion angle, flexion positive" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <!-- Index 63 -->
    <ScalarVariable name="discomfort.shoulder.weight" valueReference="62" description="discomfort (Eq. 12-15), flexion angle, flexion positive" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- Index 64 -->
    <ScalarVariable name="discomfort.elbow.lower" valueReference="63" description="discomfort (Eq. 12-15), flexion angle, flexion positive" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <!-- Index 65 -->
    <ScalarVariable name="discomfort.elbow.upper" valueReference="64" description="discomfort (Eq. 12-15), flexion angle, flexion positive" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="2.6179938779914944" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <!-- Index 66 -->
    <ScalarVariable name="discomfort.elbow.neutral" valueReference="65" description="discomfort (Eq. 12-15), flexion angle, flexion positive" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="1.2217304763960306" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <!-- Index 67 -->
    <ScalarVariable name="discomfort.elbow.weight" valueReference="66" description="discomfort (Eq. 12-15), flexion angle, flexion positive" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- Index 68 -->
    <ScalarVariable name="tau1" valueReference="67" description="actuator torque of the built-in arm, robotics sign convention (inverse dynamics)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 69 -->
    <ScalarVariable name="tau2" valueReference="68" description="actuator torque of the built-in arm, robotics sign convention (inverse dynamics)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 70 -->
    <ScalarVariable name="tau3" valueReference="69" description="actuator torque of the built-in arm, robotics sign convention (inverse dynamics)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 71 -->
    <ScalarVariable name="tau4" valueReference="70" description="actuator torque of the built-in arm, robotics sign convention (inverse dynamics)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 72 -->
    <ScalarVariable name="tau5" valueReference="71" description="actuator torque of the built-in arm, robotics sign convention (inverse dynamics)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 73 -->
    <ScalarVariable name="shoulder.load" valueReference="72" description="flexion load (&gt;= 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 74 -->
    <ScalarVariable name="shoulder.strength_max" valueReference="73" description="maximum strength now (mean + z SD)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 75 -->
    <ScalarVariable name="shoulder.strength" valueReference="74" description="current strength (continuous state)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 76 -->
    <ScalarVariable name="shoulder.U" valueReference="75" description="fatigue index U (Eq. 1, continuous state)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- Index 77 -->
    <ScalarVariable name="shoulder.fatigue_level" valueReference="76" description="ln(strength_max/strength), Table 6 &apos;U of 30 s&apos;" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- Index 78 -->
    <ScalarVariable name="shoulder.load_ratio" valueReference="77" description="load / strength_max" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- Index 79 -->
    <ScalarVariable name="shoulder.endurance" valueReference="78" description="time left at this load until strength = load (capped)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- Index 80 -->
    <ScalarVariable name="shoulder.discomfort" valueReference="79" description="discomfort (Eq. 12) of this joint" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- Index 81 -->
    <ScalarVariable name="der(shoulder.strength)" valueReference="80" description="rate of change of the strength" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m/s" derivative="75"/>
    </ScalarVariable>
    <!-- Index 82 -->
    <ScalarVariable name="der(shoulder.U)" valueReference="81" description="rate of change of U (Eq. 1)" causality="local" variability="continuous" initial="calculated">
      <Real unit="1" derivative="76"/>
    </ScalarVariable>
    <!-- Index 83 -->
    <ScalarVariable name="elbow.load" valueReference="82" description="flexion load (&gt;= 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 84 -->
    <ScalarVariable name="elbow.strength_max" valueReference="83" description="maximum strength now (mean + z SD)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 85 -->
    <ScalarVariable name="elbow.strength" valueReference="84" description="current strength (continuous state)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 86 -->
    <ScalarVariable name="elbow.U" valueReference="85" description="fatigue index U (Eq. 1, continuous state)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- Index 87 -->
    <ScalarVariable name="elbow.fatigue_level" valueReference="86" description="ln(strength_max/strength), Table 6 &apos;U of 30 s&apos;" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- Index 88 -->
    <ScalarVariable name="elbow.load_ratio" valueReference="87" description="load / strength_max" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- Index 89 -->
    <ScalarVariable name="elbow.endurance" valueReference="88" description="time left at this load until strength = load (capped)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- Index 90 -->
    <ScalarVariable name="elbow.discomfort" valueReference="89" description="discomfort (Eq. 12) of this joint" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- Index 91 -->
    <ScalarVariable name="der(elbow.strength)" valueReference="90" description="rate of change of the strength" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m/s" derivative="85"/>
    </ScalarVariable>
    <!-- Index 92 -->
    <ScalarVariable name="der(elbow.U)" valueReference="91" description="rate of change of U (Eq. 1)" causality="local" variability="continuous" initial="calculated">
      <Real unit="1" derivative="86"/>
    </ScalarVariable>
    <!-- Index 93 -->
    <ScalarVariable name="stress_index" valueReference="92" description="stress index (Eq. 11)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- Index 94 -->
    <ScalarVariable name="discomfort" valueReference="93" description="discomfort of shoulder plus elbow (Eq. 12)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- Index 95 -->
    <ScalarVariable name="hand_x" valueReference="94" description="wrist position, base frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 96 -->
    <ScalarVariable name="hand_y" valueReference="95" description="wrist position, base frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 97 -->
    <ScalarVariable name="hand_z" valueReference="96" description="wrist position, base frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 98 -->
    <ScalarVariable name="strength_mode" valueReference="0" description="strength model" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="StrengthMode" start="2"/>
    </ScalarVariable>
    <!-- Index 99 -->
    <ScalarVariable name="recovery_mode" valueReference="1" description="recovery rule" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="RecoveryMode" start="1"/>
    </ScalarVariable>
    <!-- Index 100 -->
    <ScalarVariable name="discomfort.penalty_form" valueReference="2" description="limit penalty form (docs/model.md)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="PenaltyForm" start="1"/>
    </ScalarVariable>
    <!-- Index 101 -->
    <ScalarVariable name="load_source" valueReference="3" description="where the joint loads come from" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="LoadSource" start="1"/>
    </ScalarVariable>
    <!-- Index 102 -->
    <ScalarVariable name="segment_model" valueReference="4" description="where the segments come from" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="SegmentModel" start="1"/>
    </ScalarVariable>
    <!-- Index 103 -->
    <ScalarVariable name="resting" valueReference="0" description="the arm rests: no fatigue, recovery by Eq. 3" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- Index 104 -->
    <ScalarVariable name="stop_at_exhaustion" valueReference="1" description="end a step at the exact exhaustion time with fmi2Discard" causality="parameter" variability="tunable" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- Index 105 -->
    <ScalarVariable name="shoulder.exhausted" valueReference="2" description="strength has fallen to the load" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- Index 106 -->
    <ScalarVariable name="elbow.exhausted" valueReference="3" description="strength has fallen to the load" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
    </Outputs>
    <Derivatives>
      <Unknown index="81" dependencies="1 2 3 4 6 7 8 9 10 11 12 13 14 15 16 17 18 20 21 23 24 25 27 28 29 30 31 32 33 75 103"/>
      <Unknown index="82" dependencies="1 2 3 4 6 7 8 9 10 11 12 13 14 15 16 17 18 20 21 23 24 25 27 28 29 30 31 32 33 75 103"/>
      <Unknown index="91" dependencies="1 2 3 4 6 7 8 10 11 12 14 16 18 19 20 22 23 24 25 26 27 28 29 30 31 32 33 85 103"/>
      <Unknown index="92" dependencies="1 2 3 4 6 7 8 10 11 12 14 16 18 19 20 22 23 24 25 26 27 28 29 30 31 32 33 85 103"/>
    </Derivatives>
    <InitialUnknowns>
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
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
