<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="3.0"
  modelName="AuvMission"
  instantiationToken="{2c6f8e4a-93d1-4b7e-a5f0-7d18c3e9b642}"
  description="Reference trajectory of the JUBILEE AUV (a preset or a waypoint mission) as the vehicle FMU's reference inputs"
  author="the auv-tracking contributors"
  version="0.1.0"
  copyright="Copyright 2026 the auv-tracking contributors"
  license="MIT OR Apache-2.0"
  generationTool="auv-mission 0.1.0"
  variableNamingConvention="flat">
  <CoSimulation
    modelIdentifier="AuvMission"
    needsExecutionTool="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canGetAndSetFMUState="true"
    canSerializeFMUState="true"
    providesDirectionalDerivatives="false"
    providesAdjointDerivatives="false"
    providesPerElementDependencies="false"
    canHandleVariableCommunicationStepSize="true"
    maxOutputDerivativeOrder="0"
    providesIntermediateUpdate="false"
    mightReturnEarlyFromDoStep="false"
    canReturnEarlyAfterIntermediateUpdate="false"
    hasEventMode="false"
    providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="m/s3">
      <BaseUnit m="1" s="-3"/>
    </Unit>
    <Unit name="m/s4">
      <BaseUnit m="1" s="-4"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="errors and fatal errors; always reported, whatever fmi3SetDebugLogging says"/>
    <Category name="logStatusDiscard" description="why a call returned fmi3Discard; always reported"/>
    <Category name="logStatusWarning" description="warnings, such as a thruster reaching max_thrust or a start value that is set but not used; on unless fmi3SetDebugLogging switches it off"/>
    <Category name="logCalls" description="every FMI function call, with its arguments"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="900.0" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="10000" description="simulation time" causality="independent" variability="continuous" unit="s"/>
    <Int32 name="scenario" valueReference="0" description="reference trajectory: 1 circle, 2 sinusoid, 3 circle_as_printed, 4 sinusoid_as_printed, 5 straight, 6 survey, 7 zigzag, 8 waypoints" causality="parameter" variability="fixed" initial="exact" min="1" max="8" start="1"/>
    <String name="waypoints" valueReference="1" description="the waypoints of scenario = waypoints, in m: &quot;x1, y1; x2, y2; ...&quot;, 2 to 64 points (default: the survey's)" causality="parameter" variability="fixed" initial="exact">
      <Start value="-34.8, 0; 109.42876039924323, 0; 109.42876039924323, 20; -9.428760399243224, 20; -9.428760399243224, 40; 109.42876039924323, 40; 109.42876039924323, 60; -9.428760399243224, 60; -9.428760399243224, 80; 109.42876039924323, 80; 109.42876039924323, 100; 0, 100"/>
    </String>
    <Float64 name="accel" valueReference="2" description="acceleration of the start phase, x_d = accel s^2 / 2" causality="parameter" variability="fixed" initial="exact" unit="m/s2" min="0.0" max="100.0" start="0.02"/>
    <Float64 name="accel_time" valueReference="3" description="length of the acceleration phase" causality="parameter" variability="fixed" initial="exact" unit="s" min="0.0" max="1000000.0" start="50.0"/>
    <Float64 name="radius" valueReference="4" description="circle radius R (scenario = circle)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" max="1000000.0" start="25.0"/>
    <Float64 name="rate" valueReference="5" description="circle angular rate w (scenario = circle); positive turns towards -y" causality="parameter" variability="fixed" initial="exact" unit="rad/s" displayUnit="deg/s" min="-100.0" max="100.0" start="0.04"/>
    <Float64 name="y_offset" valueReference="6" description="offset subtracted from y_d of the circle (scenario = circle); R keeps it continuous" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000000.0" max="1000000.0" start="25.0"/>
    <Float64 name="amplitude" valueReference="7" description="sinusoid amplitude A (scenario = sinusoid)" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000000.0" max="1000000.0" start="10.0"/>
    <Float64 name="wavenumber" valueReference="8" description="sinusoid phase rate k in q = s - accel_time (scenario = sinusoid)" causality="parameter" variability="fixed" initial="exact" unit="rad/s" min="-100.0" max="100.0" start="0.032"/>
    <Float64 name="cruise_speed" valueReference="9" description="cruise speed of a waypoint mission (scenario = survey, zigzag, waypoints)" causality="parameter" variability="fixed" initial="exact" unit="m/s" min="0.2" max="2.0" start="1.0"/>
    <Float64 name="turn_radius" valueReference="10" description="turn radius of a waypoint mission, the bound 1/R on its curvature (scenario = survey, zigzag, waypoints); 0: the model's default, the smallest radius whose steady turn at the cruise speed keeps within 80 % of the thrust rating (5.74 m at 1 m/s)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" max="1000.0" start="0.0"/>
    <Float64 name="x_ref" valueReference="11" description="reference position x_d, earth frame" causality="output" variability="continuous" unit="m"/>
    <Float64 name="y_ref" valueReference="12" description="reference position y_d, earth frame" causality="output" variability="continuous" unit="m"/>
    <Float64 name="vx_ref" valueReference="13" description="first time derivative of x_d" causality="output" variability="continuous" unit="m/s"/>
    <Float64 name="vy_ref" valueReference="14" description="first time derivative of y_d" causality="output" variability="continuous" unit="m/s"/>
    <Float64 name="ax_ref" valueReference="15" description="second time derivative of x_d" causality="output" variability="continuous" unit="m/s2"/>
    <Float64 name="ay_ref" valueReference="16" description="second time derivative of y_d" causality="output" variability="continuous" unit="m/s2"/>
    <Float64 name="jx_ref" valueReference="17" description="third time derivative of x_d" causality="output" variability="continuous" unit="m/s3"/>
    <Float64 name="jy_ref" valueReference="18" description="third time derivative of y_d" causality="output" variability="continuous" unit="m/s3"/>
    <Float64 name="psi_d" valueReference="19" description="path heading psi_d (eq. 14), atan2 of the reference's velocity, as the vehicle FMU's output psi_d" causality="output" variability="continuous" unit="rad" displayUnit="deg"/>
    <Int32 name="leg" valueReference="20" description="the waypoint leg of the reference, 1-based (leg i joins waypoints i - 1 and i; a turn counts as the leg it leads into), as the vehicle FMU's output leg; 0 where the scenario has no waypoints" causality="output" variability="discrete" min="0" max="63"/>
    <Boolean name="done" valueReference="21" description="the mission is over: the reference has passed the last waypoint (scenario = survey, zigzag, waypoints); always false for the endless trajectories" causality="output" variability="discrete"/>
    <Float64 name="sx_ref" valueReference="22" description="fourth time derivative of x_d (snap)" causality="output" variability="continuous" unit="m/s4"/>
    <Float64 name="sy_ref" valueReference="23" description="fourth time derivative of y_d (snap)" causality="output" variability="continuous" unit="m/s4"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="11" dependencies=""/>
    <Output valueReference="12" dependencies=""/>
    <Output valueReference="13" dependencies=""/>
    <Output valueReference="14" dependencies=""/>
    <Output valueReference="15" dependencies=""/>
    <Output valueReference="16" dependencies=""/>
    <Output valueReference="17" dependencies=""/>
    <Output valueReference="18" dependencies=""/>
    <Output valueReference="19" dependencies=""/>
    <Output valueReference="20" dependencies=""/>
    <Output valueReference="21" dependencies=""/>
    <Output valueReference="22" dependencies=""/>
    <Output valueReference="23" dependencies=""/>
    <InitialUnknown valueReference="11"/>
    <InitialUnknown valueReference="12"/>
    <InitialUnknown valueReference="13"/>
    <InitialUnknown valueReference="14"/>
    <InitialUnknown valueReference="15"/>
    <InitialUnknown valueReference="16"/>
    <InitialUnknown valueReference="17"/>
    <InitialUnknown valueReference="18"/>
    <InitialUnknown valueReference="19"/>
    <InitialUnknown valueReference="20"/>
    <InitialUnknown valueReference="21"/>
    <InitialUnknown valueReference="22"/>
    <InitialUnknown valueReference="23"/>
  </ModelStructure>
</fmiModelDescription>
