<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="3.0"
  modelName="AuvTracking"
  instantiationToken="{77ab9f63-bc63-4fd5-9e23-f8fb13f96e63}"
  description="JUBILEE AUV in the horizontal plane with a backstepping trajectory-tracking controller"
  author="the auv-tracking contributors"
  version="0.1.0"
  copyright="Copyright 2026 the auv-tracking contributors"
  license="MIT OR Apache-2.0"
  generationTool="auv-fmu 0.1.0"
  variableNamingConvention="flat">
  <ModelExchange
    modelIdentifier="AuvTracking"
    needsExecutionTool="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canGetAndSetFMUState="true"
    canSerializeFMUState="true"
    providesDirectionalDerivatives="false"
    providesAdjointDerivatives="false"
    providesPerElementDependencies="false"
    needsCompletedIntegratorStep="true"
    providesEvaluateDiscreteStates="false"/>
  <CoSimulation
    modelIdentifier="AuvTracking"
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
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="1/m">
      <BaseUnit m="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N/s">
      <BaseUnit kg="1" m="1" s="-3"/>
    </Unit>
    <Unit name="N.m/s">
      <BaseUnit kg="1" m="2" s="-3"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m">
      <BaseUnit kg="1" m="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="kg/s">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="kg/m">
      <BaseUnit kg="1" m="-1"/>
    </Unit>
    <Unit name="kg.m/s">
      <BaseUnit kg="1" m="1" s="-1"/>
    </Unit>
    <Unit name="kg.m2/s">
      <BaseUnit kg="1" m="2" s="-1"/>
    </Unit>
    <Unit name="N.s2/rad2">
      <BaseUnit kg="1" m="1" rad="-2"/>
      <DisplayUnit name="N/rpm2" factor="0.010966227112321508"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="errors and fatal errors; always reported, whatever fmi3SetDebugLogging says"/>
    <Category name="logStatusDiscard" description="why a call returned fmi3Discard; always reported"/>
    <Category name="logStatusWarning" description="warnings, such as a thruster reaching max_thrust or a start value that is set but not used; on unless fmi3SetDebugLogging switches it off"/>
    <Category name="logCalls" description="every FMI function call, with its arguments"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="500.0" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="10000" description="simulation time" causality="independent" variability="continuous" unit="s"/>
    <Int32 name="scenario" valueReference="0" description="reference trajectory: 1 circle, 2 sinusoid, 3 circle_as_printed, 4 sinusoid_as_printed, 5 straight, 6 survey, 7 zigzag, 8 waypoints, 9 external" causality="parameter" variability="fixed" initial="exact" min="1" max="9" start="1"/>
    <Int32 name="controller" valueReference="1" description="who sets tau_u and tau_r: 1 backstepping, 2 open_loop, 3 compensated" causality="parameter" variability="fixed" initial="exact" min="1" max="3" start="1"/>
    <Float64 name="C1" valueReference="2" description="gain C1 on the heading error in alpha_r (eq. 20)" causality="parameter" variability="tunable" initial="exact" unit="rad/s" min="0.0" max="1000.0" start="0.1"/>
    <Float64 name="C2" valueReference="3" description="gain C2 on the surge error u_e (eq. 19)" causality="parameter" variability="tunable" initial="exact" unit="1/s" min="0.0" max="1000.0" start="0.1"/>
    <Float64 name="C3" valueReference="4" description="gain C3 on the yaw-rate error r_e (eq. 19)" causality="parameter" variability="tunable" initial="exact" unit="1/s" min="0.0" max="1000.0" start="1.5"/>
    <Float64 name="K1" valueReference="5" description="gain K1 on the along-track error x_e (eq. 20)" causality="parameter" variability="tunable" initial="exact" unit="1/s" min="0.0" max="1000.0" start="2.0"/>
    <Float64 name="K2" valueReference="6" description="gain K2 on the cross-track error z1 (eq. 20); the paper prints 2, which makes D_r cross zero near 0.76 m/s" causality="parameter" variability="tunable" initial="exact" unit="1/m" min="0.0" max="1000.0" start="0.5"/>
    <Boolean name="exact_rates" valueReference="7" description="differentiate beta and gamma exactly in (19) (true) or hold them constant as the paper does (false)" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Float64 name="m" valueReference="8" description="mass (Table II)" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0.0" max="1000000.0" start="39.0"/>
    <Float64 name="Iz" valueReference="9" description="yaw moment of inertia (Table II)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0.0" max="1000000.0" start="3.7"/>
    <Float64 name="xg" valueReference="10" description="longitudinal position of the centre of gravity (not in the paper; 0)" causality="parameter" variability="fixed" initial="exact" unit="m" min="-100.0" max="100.0" start="0.0"/>
    <Float64 name="X_udot" valueReference="11" description="added mass in surge, SNAME sign (Table II)" causality="parameter" variability="fixed" initial="exact" unit="kg" min="-1000000.0" max="1000000.0" start="-1.17"/>
    <Float64 name="Y_vdot" valueReference="12" description="added mass in sway, SNAME sign (Table II)" causality="parameter" variability="fixed" initial="exact" unit="kg" min="-1000000.0" max="1000000.0" start="-34.84"/>
    <Float64 name="Y_rdot" valueReference="13" description="added mass, sway force from yaw acceleration (Table II, kg.m/rad)" causality="parameter" variability="fixed" initial="exact" unit="kg.m" min="-1000000.0" max="1000000.0" start="1.04"/>
    <Float64 name="N_vdot" valueReference="14" description="added inertia, yaw moment from sway acceleration (Table II)" causality="parameter" variability="fixed" initial="exact" unit="kg.m" min="-1000000.0" max="1000000.0" start="-1.04"/>
    <Float64 name="N_rdot" valueReference="15" description="added inertia in yaw, SNAME sign (Table II, kg.m2/rad)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="-1000000.0" max="1000000.0" start="-2.66"/>
    <Float64 name="X_u" valueReference="16" description="surge linear drag, SNAME sign (Table II)" causality="parameter" variability="fixed" initial="exact" unit="kg/s" min="-1000000.0" max="1000000.0" start="-2.12"/>
    <Float64 name="X_uu" valueReference="17" description="surge quadratic drag X_u|u|, SNAME sign (Table II)" causality="parameter" variability="fixed" initial="exact" unit="kg/m" min="-1000000.0" max="1000000.0" start="-7.41"/>
    <Float64 name="Y_v" valueReference="18" description="sway linear drag, SNAME sign (Table II)" causality="parameter" variability="fixed" initial="exact" unit="kg/s" min="-1000000.0" max="1000000.0" start="-62.45"/>
    <Float64 name="Y_r" valueReference="19" description="sway force from yaw rate (Table II)" causality="parameter" variability="fixed" initial="exact" unit="kg.m/s" min="-1000000.0" max="1000000.0" start="0.12"/>
    <Float64 name="Y_vv" valueReference="20" description="sway quadratic drag Y_v|v|, SNAME sign (Table II)" causality="parameter" variability="fixed" initial="exact" unit="kg/m" min="-1000000.0" max="1000000.0" start="-112.21"/>
    <Float64 name="Y_rr" valueReference="21" description="sway quadratic force Y_r|r| (Table II, kg.m/rad2)" causality="parameter" variability="fixed" initial="exact" unit="kg.m" min="-1000000.0" max="1000000.0" start="0.25"/>
    <Float64 name="N_v" valueReference="22" description="yaw moment from sway velocity (Table II)" causality="parameter" variability="fixed" initial="exact" unit="kg.m/s" min="-1000000.0" max="1000000.0" start="12.0"/>
    <Float64 name="N_r" valueReference="23" description="yaw linear drag, SNAME sign (Table II)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2/s" min="-1000000.0" max="1000000.0" start="-31.25"/>
    <Float64 name="N_vv" valueReference="24" description="yaw quadratic moment N_v|v| (Table II)" causality="parameter" variability="fixed" initial="exact" unit="kg" min="-1000000.0" max="1000000.0" start="2.24"/>
    <Float64 name="N_rr" valueReference="25" description="yaw quadratic drag N_r|r|, SNAME sign (Table II, kg.m2/rad2)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="-1000000.0" max="1000000.0" start="-59.75"/>
    <Float64 name="accel" valueReference="26" description="acceleration of the start phase, x_d = accel s^2 / 2" causality="parameter" variability="fixed" initial="exact" unit="m/s2" min="0.0" max="100.0" start="0.02"/>
    <Float64 name="accel_time" valueReference="27" description="length of the acceleration phase" causality="parameter" variability="fixed" initial="exact" unit="s" min="0.0" max="1000000.0" start="50.0"/>
    <Float64 name="radius" valueReference="28" description="circle radius R (scenario = circle)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" max="1000000.0" start="25.0"/>
    <Float64 name="rate" valueReference="29" description="circle angular rate w (scenario = circle); positive turns towards -y" causality="parameter" variability="fixed" initial="exact" unit="rad/s" displayUnit="deg/s" min="-100.0" max="100.0" start="0.04"/>
    <Float64 name="y_offset" valueReference="30" description="offset subtracted from y_d of the circle (scenario = circle); R keeps it continuous" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000000.0" max="1000000.0" start="25.0"/>
    <Float64 name="amplitude" valueReference="31" description="sinusoid amplitude A (scenario = sinusoid)" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000000.0" max="1000000.0" start="10.0"/>
    <Float64 name="wavenumber" valueReference="32" description="sinusoid phase rate k in q = s - accel_time (scenario = sinusoid)" causality="parameter" variability="fixed" initial="exact" unit="rad/s" min="-100.0" max="100.0" start="0.032"/>
    <Float64 name="lever" valueReference="33" description="half the lateral distance between the thrusters (assumed; not in the paper)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.001" max="100.0" start="0.15"/>
    <Float64 name="k_thrust" valueReference="34" description="thrust coefficient k of T = k n|n| with n in rad/s, N/(rad/s)^2 (default: 2.9 kgf at 1500 rpm = 50 pi rad/s)" causality="parameter" variability="fixed" initial="exact" unit="N.s2/rad2" displayUnit="N/rpm2" min="1e-10" max="100.0" start="0.001152600807256713"/>
    <Float64 name="max_thrust" valueReference="35" description="largest thrust of one thruster when saturation is on (2.9 kgf)" causality="parameter" variability="fixed" initial="exact" unit="N" min="0.0" max="1000000.0" start="28.439284999999998"/>
    <Boolean name="saturate" valueReference="36" description="clip each thrust to max_thrust (the paper does not)" causality="parameter" variability="tunable" initial="exact" start="false"/>
    <Boolean name="start_on_reference" valueReference="37" description="start at rest with the transformed point on the reference (x = -m23/m22, y = 0, psi = 0); x0..r0 are then not used, and any of them set gets a warning from fmi3ExitInitializationMode" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Float64 name="x0" valueReference="38" description="initial x (start_on_reference = false)" causality="parameter" variability="fixed" initial="exact" unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="y0" valueReference="39" description="initial y (start_on_reference = false)" causality="parameter" variability="fixed" initial="exact" unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="psi0" valueReference="40" description="initial heading (start_on_reference = false)" causality="parameter" variability="fixed" initial="exact" unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    <Float64 name="u0" valueReference="41" description="initial surge velocity (start_on_reference = false)" causality="parameter" variability="fixed" initial="exact" unit="m/s" min="-100.0" max="100.0" start="0.0"/>
    <Float64 name="v0" valueReference="42" description="initial sway velocity (start_on_reference = false)" causality="parameter" variability="fixed" initial="exact" unit="m/s" min="-100.0" max="100.0" start="0.0"/>
    <Float64 name="r0" valueReference="43" description="initial yaw rate (start_on_reference = false)" causality="parameter" variability="fixed" initial="exact" unit="rad/s" displayUnit="deg/s" min="-100.0" max="100.0" start="0.0"/>
    <Float64 name="step" valueReference="44" description="internal RK4 step; each doStep takes ceil(h / step) equal substeps" causality="parameter" variability="fixed" initial="exact" unit="s" min="1e-6" max="1.0" start="0.01"/>
    <Float64 name="tau_dis_u" valueReference="45" description="body-frame disturbance force in surge (the paper's case: 5)" causality="input" variability="continuous" unit="N" min="-1000000.0" max="1000000.0" start="0.0"/>
    <Float64 name="tau_dis_v" valueReference="46" description="body-frame disturbance force in sway (the paper's case: 5)" causality="input" variability="continuous" unit="N" min="-1000000.0" max="1000000.0" start="0.0"/>
    <Float64 name="tau_dis_r" valueReference="47" description="body-frame disturbance moment in yaw (the paper's case: 2)" causality="input" variability="continuous" unit="N.m" min="-1000000.0" max="1000000.0" start="0.0"/>
    <Float64 name="tau_u_in" valueReference="48" description="surge force commanded when controller = open_loop" causality="input" variability="continuous" unit="N" min="-1000000.0" max="1000000.0" start="0.0"/>
    <Float64 name="tau_r_in" valueReference="49" description="yaw moment commanded when controller = open_loop" causality="input" variability="continuous" unit="N.m" min="-1000000.0" max="1000000.0" start="0.0"/>
    <Float64 name="L_obs" valueReference="50" description="bandwidth of the disturbance observer of the compensated controller" causality="parameter" variability="tunable" initial="exact" unit="1/s" min="0.001" max="100.0" start="2.0"/>
    <Float64 name="dis_max_force" valueReference="51" description="largest surge or sway disturbance force the compensated controller cancels" causality="parameter" variability="tunable" initial="exact" unit="N" min="0.001" max="10000.0" start="20.0"/>
    <Float64 name="dis_max_moment" valueReference="52" description="largest yaw disturbance moment the compensated controller cancels" causality="parameter" variability="tunable" initial="exact" unit="N.m" min="0.001" max="10000.0" start="5.0"/>
    <Float64 name="x" valueReference="53" description="earth-frame position x (north)" causality="output" variability="continuous" unit="m" nominal="10.0"/>
    <Float64 name="y" valueReference="54" description="earth-frame position y (east)" causality="output" variability="continuous" unit="m" nominal="10.0"/>
    <Float64 name="psi" valueReference="55" description="heading, continuous (not wrapped)" causality="output" variability="continuous" unit="rad" displayUnit="deg" nominal="1.0"/>
    <Float64 name="u" valueReference="56" description="surge velocity" causality="output" variability="continuous" unit="m/s" nominal="1.0"/>
    <Float64 name="v" valueReference="57" description="sway velocity" causality="output" variability="continuous" unit="m/s" nominal="1.0"/>
    <Float64 name="r" valueReference="58" description="yaw rate" causality="output" variability="continuous" unit="rad/s" displayUnit="deg/s" nominal="1.0"/>
    <Float64 name="x_d" valueReference="59" description="reference x_d" causality="output" variability="continuous" unit="m"/>
    <Float64 name="y_d" valueReference="60" description="reference y_d" causality="output" variability="continuous" unit="m"/>
    <Float64 name="psi_d" valueReference="61" description="path heading psi_d (eq. 14)" causality="output" variability="continuous" unit="rad" displayUnit="deg"/>
    <Float64 name="x_e" valueReference="62" description="tangential error of the transformed point (eq. 13)" causality="output" variability="continuous" unit="m"/>
    <Float64 name="y_e" valueReference="63" description="cross-track error of the transformed point (eq. 13)" causality="output" variability="continuous" unit="m"/>
    <Float64 name="psi_e" valueReference="64" description="modified heading error psi - psi_d + delta (eq. 16)" causality="output" variability="continuous" unit="rad" displayUnit="deg"/>
    <Float64 name="heading_error" valueReference="65" description="heading error psi - psi_d, wrapped to (-pi, pi]" causality="output" variability="continuous" unit="rad" displayUnit="deg"/>
    <Float64 name="pos_error" valueReference="66" description="position error sqrt(x_e^2 + y_e^2)" causality="output" variability="continuous" unit="m"/>
    <Float64 name="tau_u" valueReference="67" description="surge force acting on the vehicle" causality="output" variability="continuous" unit="N"/>
    <Float64 name="tau_r" valueReference="68" description="yaw moment acting on the vehicle" causality="output" variability="continuous" unit="N.m"/>
    <Float64 name="n_p" valueReference="69" description="port thruster speed" causality="output" variability="continuous" unit="rad/s" displayUnit="rpm"/>
    <Float64 name="n_s" valueReference="70" description="starboard thruster speed" causality="output" variability="continuous" unit="rad/s" displayUnit="rpm"/>
    <Float64 name="delta" valueReference="71" description="controller state delta (eq. 6)" causality="output" variability="continuous" unit="rad" displayUnit="deg" nominal="1.0"/>
    <Float64 name="D_r" valueReference="72" description="controller margin D_r (eq. 20); the step fails below 0.1; 0 when the law is not running (controller = open_loop)" causality="output" variability="continuous"/>
    <Float64 name="delta_den" valueReference="73" description="denominator of eq. (6); the step fails (model exchange: the derivatives are discarded) when |delta_den| &lt; 1e-3 m/s unless eq. (6) is the 0/0 of a straight path (numerator within 1e-12 m/s2, |delta| within 1e-12 rad); 0 when the law is not running (controller = open_loop)" causality="output" variability="continuous" unit="m/s"/>
    <Float64 name="tau_dis_u_hat" valueReference="74" description="the compensated law's estimate of tau_dis_u (its disturbance observer); 0 for the other controllers" causality="output" variability="continuous" unit="N"/>
    <Float64 name="tau_dis_v_hat" valueReference="75" description="the compensated law's estimate of tau_dis_v; 0 for the other controllers" causality="output" variability="continuous" unit="N"/>
    <Float64 name="tau_dis_r_hat" valueReference="76" description="the compensated law's estimate of tau_dis_r; 0 for the other controllers" causality="output" variability="continuous" unit="N.m"/>
    <Boolean name="saturated" valueReference="77" description="a thruster is at max_thrust" causality="output" variability="discrete"/>
    <Float64 name="z_u" valueReference="78" description="state of the compensated law's disturbance observer in surge (a model-exchange state; constant 0 for the other controllers)" causality="local" variability="continuous" unit="N" nominal="10.0"/>
    <Float64 name="z_v" valueReference="79" description="state of the disturbance observer in sway (a model-exchange state)" causality="local" variability="continuous" unit="N" nominal="10.0"/>
    <Float64 name="z_r" valueReference="80" description="state of the disturbance observer in yaw (a model-exchange state)" causality="local" variability="continuous" unit="N.m" nominal="10.0"/>
    <Float64 name="der_x" valueReference="81" description="time derivative of x" causality="local" variability="continuous" unit="m/s" derivative="53"/>
    <Float64 name="der_y" valueReference="82" description="time derivative of y" causality="local" variability="continuous" unit="m/s" derivative="54"/>
    <Float64 name="der_psi" valueReference="83" description="time derivative of psi" causality="local" variability="continuous" unit="rad/s" derivative="55"/>
    <Float64 name="der_u" valueReference="84" description="time derivative of u" causality="local" variability="continuous" unit="m/s2" derivative="56"/>
    <Float64 name="der_v" valueReference="85" description="time derivative of v" causality="local" variability="continuous" unit="m/s2" derivative="57"/>
    <Float64 name="der_r" valueReference="86" description="time derivative of r" causality="local" variability="continuous" unit="rad/s2" derivative="58"/>
    <Float64 name="der_delta" valueReference="87" description="time derivative of delta (eq. 6)" causality="local" variability="continuous" unit="rad/s" derivative="71"/>
    <Float64 name="der_z_u" valueReference="88" description="time derivative of z_u" causality="local" variability="continuous" unit="N/s" derivative="78"/>
    <Float64 name="der_z_v" valueReference="89" description="time derivative of z_v" causality="local" variability="continuous" unit="N/s" derivative="79"/>
    <Float64 name="der_z_r" valueReference="90" description="time derivative of z_r" causality="local" variability="continuous" unit="N.m/s" derivative="80"/>
    <Float64 name="current_speed" valueReference="91" description="speed of the earth-fixed ocean current" causality="input" variability="continuous" unit="m/s" min="0.0" max="2.0" start="0.0"/>
    <Float64 name="current_direction" valueReference="92" description="direction the current flows towards, from the earth x axis like psi" causality="input" variability="continuous" unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    <Float64 name="K_int" valueReference="93" description="rate at which the compensated controller's integral estimate takes over a constant body disturbance (0: off)" causality="parameter" variability="tunable" initial="exact" unit="1/s" min="0.0" max="100.0" start="0.02"/>
    <Float64 name="K_cur" valueReference="94" description="rate of the compensated controller's estimate of the earth-fixed current (0: off)" causality="parameter" variability="tunable" initial="exact" unit="1/s" min="0.0" max="100.0" start="0.05"/>
    <Float64 name="u_r" valueReference="95" description="surge velocity relative to the water, u - u_c (u_c: the current along the bow)" causality="output" variability="continuous" unit="m/s"/>
    <Float64 name="v_r" valueReference="96" description="sway velocity relative to the water, v - v_c (v_c: the current towards starboard)" causality="output" variability="continuous" unit="m/s"/>
    <Float64 name="crab_angle" valueReference="97" description="crab angle atan2(v, u): the course over ground less the heading; 0 at rest" causality="output" variability="continuous" unit="rad" displayUnit="deg"/>
    <Float64 name="current_x_hat" valueReference="98" description="the compensated law's estimate of the current's earth-frame velocity along x, its speed limited to 2 m/s; 0 for the other controllers" causality="output" variability="continuous" unit="m/s"/>
    <Float64 name="current_y_hat" valueReference="99" description="the compensated law's estimate of the current's earth-frame velocity along y; 0 for the other controllers" causality="output" variability="continuous" unit="m/s"/>
    <Float64 name="b_u" valueReference="100" description="integral part of the compensated law's surge disturbance estimate (a model-exchange state; constant 0 for the other controllers and with K_int = 0)" causality="local" variability="continuous" unit="N" nominal="10.0"/>
    <Float64 name="b_v" valueReference="101" description="integral part of the sway disturbance estimate (a model-exchange state)" causality="local" variability="continuous" unit="N" nominal="10.0"/>
    <Float64 name="b_r" valueReference="102" description="integral part of the yaw disturbance estimate (a model-exchange state)" causality="local" variability="continuous" unit="N.m" nominal="10.0"/>
    <Float64 name="c_x" valueReference="103" description="the compensated law's estimate of the current's x velocity before its speed is limited (a model-exchange state; constant 0 for the other controllers and with K_cur = 0)" causality="local" variability="continuous" unit="m/s" nominal="1.0"/>
    <Float64 name="c_y" valueReference="104" description="the estimate of the current's y velocity before its speed is limited (a model-exchange state)" causality="local" variability="continuous" unit="m/s" nominal="1.0"/>
    <Float64 name="der_b_u" valueReference="105" description="time derivative of b_u" causality="local" variability="continuous" unit="N/s" derivative="100"/>
    <Float64 name="der_b_v" valueReference="106" description="time derivative of b_v" causality="local" variability="continuous" unit="N/s" derivative="101"/>
    <Float64 name="der_b_r" valueReference="107" description="time derivative of b_r" causality="local" variability="continuous" unit="N.m/s" derivative="102"/>
    <Float64 name="der_c_x" valueReference="108" description="time derivative of c_x" causality="local" variability="continuous" unit="m/s2" derivative="103"/>
    <Float64 name="der_c_y" valueReference="109" description="time derivative of c_y" causality="local" variability="continuous" unit="m/s2" derivative="104"/>
    <Float64 name="ubar_d" valueReference="110" description="reference speed ubar_d = |p'| (eq. 8)" causality="output" variability="continuous" unit="m/s"/>
    <Float64 name="rbar_d" valueReference="111" description="reference yaw rate rbar_d (eq. 8): the reference's speed times its signed curvature" causality="output" variability="continuous" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="cruise_speed" valueReference="112" description="cruise speed of a waypoint mission (scenario = survey, zigzag, waypoints)" causality="parameter" variability="fixed" initial="exact" unit="m/s" min="0.2" max="2.0" start="1.0"/>
    <Float64 name="turn_radius" valueReference="113" description="turn radius of a waypoint mission, the bound 1/R on its curvature (scenario = survey, zigzag, waypoints); 0: the model's default, the smallest radius whose steady turn at the cruise speed keeps within 80 % of the thrust rating (5.74 m at 1 m/s)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" max="1000.0" start="0.0"/>
    <Int32 name="leg" valueReference="114" description="the waypoint leg tracked, 1-based (leg i joins waypoints i - 1 and i; a turn counts as the leg it leads into); 0 where the scenario has no waypoints" causality="output" variability="discrete" min="0" max="63"/>
    <String name="waypoints" valueReference="115" description="the waypoints of scenario = waypoints, in m: &quot;x1, y1; x2, y2; ...&quot;, 2 to 64 points (default: the survey's)" causality="parameter" variability="fixed" initial="exact">
      <Start value="-34.8, 0; 109.42876039924323, 0; 109.42876039924323, 20; -9.428760399243224, 20; -9.428760399243224, 40; 109.42876039924323, 40; 109.42876039924323, 60; -9.428760399243224, 60; -9.428760399243224, 80; 109.42876039924323, 80; 109.42876039924323, 100; 0, 100"/>
    </String>
    <Float64 name="x_ref" valueReference="116" description="reference position x_d, earth frame" causality="input" variability="continuous" unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="y_ref" valueReference="117" description="reference position y_d, earth frame" causality="input" variability="continuous" unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="vx_ref" valueReference="118" description="first time derivative of x_d" causality="input" variability="continuous" unit="m/s" min="-100.0" max="100.0" start="0.0"/>
    <Float64 name="vy_ref" valueReference="119" description="first time derivative of y_d" causality="input" variability="continuous" unit="m/s" min="-100.0" max="100.0" start="0.0"/>
    <Float64 name="ax_ref" valueReference="120" description="second time derivative of x_d" causality="input" variability="continuous" unit="m/s2" min="-1000.0" max="1000.0" start="0.0"/>
    <Float64 name="ay_ref" valueReference="121" description="second time derivative of y_d" causality="input" variability="continuous" unit="m/s2" min="-1000.0" max="1000.0" start="0.0"/>
    <Float64 name="jx_ref" valueReference="122" description="third time derivative of x_d" causality="input" variability="continuous" unit="m/s3" min="-10000.0" max="10000.0" start="0.0"/>
    <Float64 name="jy_ref" valueReference="123" description="third time derivative of y_d" causality="input" variability="continuous" unit="m/s3" min="-10000.0" max="10000.0" start="0.0"/>
    <Float64 name="sx_ref" valueReference="124" description="fourth time derivative of x_d (snap)" causality="input" variability="continuous" unit="m/s4" min="-100000.0" max="100000.0" start="0.0"/>
    <Float64 name="sy_ref" valueReference="125" description="fourth time derivative of y_d (snap)" causality="input" variability="continuous" unit="m/s4" min="-100000.0" max="100000.0" start="0.0"/>
    <Boolean name="plant_own" valueReference="126" description="the plant moves with coefficients of its own, plant_m .. plant_N_rr, while the law and its observer keep m .. N_rr as their model (a model error); false: the plant is the law's model and plant_m .. plant_N_rr are not used" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="plant_m" valueReference="127" description="mass of the plant alone (plant_own = true); m is the law's model" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0.0" max="1000000.0" start="39.0"/>
    <Float64 name="plant_Iz" valueReference="128" description="yaw moment of inertia of the plant alone (plant_own = true); Iz is the law's model" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0.0" max="1000000.0" start="3.7"/>
    <Float64 name="plant_xg" valueReference="129" description="centre of gravity of the plant alone (plant_own = true); xg is the law's model" causality="parameter" variability="fixed" initial="exact" unit="m" min="-100.0" max="100.0" start="0.0"/>
    <Float64 name="plant_X_udot" valueReference="130" description="added mass in surge of the plant alone (plant_own = true); X_udot is the law's model" causality="parameter" variability="fixed" initial="exact" unit="kg" min="-1000000.0" max="1000000.0" start="-1.17"/>
    <Float64 name="plant_Y_vdot" valueReference="131" description="added mass in sway of the plant alone (plant_own = true); Y_vdot is the law's model" causality="parameter" variability="fixed" initial="exact" unit="kg" min="-1000000.0" max="1000000.0" start="-34.84"/>
    <Float64 name="plant_Y_rdot" valueReference="132" description="added mass of the plant alone (plant_own = true); Y_rdot is the law's model" causality="parameter" variability="fixed" initial="exact" unit="kg.m" min="-1000000.0" max="1000000.0" start="1.04"/>
    <Float64 name="plant_N_vdot" valueReference="133" description="added inertia of the plant alone (plant_own = true); N_vdot is the law's model" causality="parameter" variability="fixed" initial="exact" unit="kg.m" min="-1000000.0" max="1000000.0" start="-1.04"/>
    <Float64 name="plant_N_rdot" valueReference="134" description="added inertia in yaw of the plant alone (plant_own = true); N_rdot is the law's model" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="-1000000.0" max="1000000.0" start="-2.66"/>
    <Float64 name="plant_X_u" valueReference="135" description="surge linear drag of the plant alone (plant_own = true); X_u is the law's model" causality="parameter" variability="fixed" initial="exact" unit="kg/s" min="-1000000.0" max="1000000.0" start="-2.12"/>
    <Float64 name="plant_X_uu" valueReference="136" description="surge quadratic drag of the plant alone (plant_own = true); X_uu is the law's model" causality="parameter" variability="fixed" initial="exact" unit="kg/m" min="-1000000.0" max="1000000.0" start="-7.41"/>
    <Float64 name="plant_Y_v" valueReference="137" description="sway linear drag of the plant alone (plant_own = true); Y_v is the law's model" causality="parameter" variability="fixed" initial="exact" unit="kg/s" min="-1000000.0" max="1000000.0" start="-62.45"/>
    <Float64 name="plant_Y_r" valueReference="138" description="sway force from yaw rate of the plant alone (plant_own = true); Y_r is the law's model" causality="parameter" variability="fixed" initial="exact" unit="kg.m/s" min="-1000000.0" max="1000000.0" start="0.12"/>
    <Float64 name="plant_Y_vv" valueReference="139" description="sway quadratic drag of the plant alone (plant_own = true); Y_vv is the law's model" causality="parameter" variability="fixed" initial="exact" unit="kg/m" min="-1000000.0" max="1000000.0" start="-112.21"/>
    <Float64 name="plant_Y_rr" valueReference="140" description="sway quadratic force of the plant alone (plant_own = true); Y_rr is the law's model" causality="parameter" variability="fixed" initial="exact" unit="kg.m" min="-1000000.0" max="1000000.0" start="0.25"/>
    <Float64 name="plant_N_v" valueReference="141" description="yaw moment from sway velocity of the plant alone (plant_own = true); N_v is the law's model" causality="parameter" variability="fixed" initial="exact" unit="kg.m/s" min="-1000000.0" max="1000000.0" start="12.0"/>
    <Float64 name="plant_N_r" valueReference="142" description="yaw linear drag of the plant alone (plant_own = true); N_r is the law's model" causality="parameter" variability="fixed" initial="exact" unit="kg.m2/s" min="-1000000.0" max="1000000.0" start="-31.25"/>
    <Float64 name="plant_N_vv" valueReference="143" description="yaw quadratic moment of the plant alone (plant_own = true); N_vv is the law's model" causality="parameter" variability="fixed" initial="exact" unit="kg" min="-1000000.0" max="1000000.0" start="2.24"/>
    <Float64 name="plant_N_rr" valueReference="144" description="yaw quadratic drag of the plant alone (plant_own = true); N_rr is the law's model" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="-1000000.0" max="1000000.0" start="-59.75"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="53" dependencies=""/>
    <Output valueReference="54" dependencies=""/>
    <Output valueReference="55" dependencies=""/>
    <Output valueReference="56" dependencies=""/>
    <Output valueReference="57" dependencies=""/>
    <Output valueReference="58" dependencies=""/>
    <Output valueReference="59" dependencies="116 117 118 119 120 121 122 123"/>
    <Output valueReference="60" dependencies="116 117 118 119 120 121 122 123"/>
    <Output valueReference="61" dependencies="116 117 118 119 120 121 122 123"/>
    <Output valueReference="62" dependencies="116 117 118 119 120 121 122 123"/>
    <Output valueReference="63" dependencies="116 117 118 119 120 121 122 123"/>
    <Output valueReference="64" dependencies="116 117 118 119 120 121 122 123"/>
    <Output valueReference="65" dependencies="116 117 118 119 120 121 122 123"/>
    <Output valueReference="66" dependencies="116 117 118 119 120 121 122 123"/>
    <Output valueReference="67" dependencies="48 49 116 117 118 119 120 121 122 123"/>
    <Output valueReference="68" dependencies="48 49 116 117 118 119 120 121 122 123"/>
    <Output valueReference="69" dependencies="48 49 116 117 118 119 120 121 122 123"/>
    <Output valueReference="70" dependencies="48 49 116 117 118 119 120 121 122 123"/>
    <Output valueReference="71" dependencies=""/>
    <Output valueReference="72" dependencies="116 117 118 119 120 121 122 123"/>
    <Output valueReference="73" dependencies="116 117 118 119 120 121 122 123"/>
    <Output valueReference="74" dependencies=""/>
    <Output valueReference="75" dependencies=""/>
    <Output valueReference="76" dependencies=""/>
    <Output valueReference="77" dependencies="48 49 116 117 118 119 120 121 122 123"/>
    <Output valueReference="95" dependencies="91 92"/>
    <Output valueReference="96" dependencies="91 92"/>
    <Output valueReference="97" dependencies=""/>
    <Output valueReference="98" dependencies=""/>
    <Output valueReference="99" dependencies=""/>
    <Output valueReference="110" dependencies="116 117 118 119 120 121 122 123"/>
    <Output valueReference="111" dependencies="116 117 118 119 120 121 122 123"/>
    <Output valueReference="114" dependencies=""/>
    <ContinuousStateDerivative valueReference="81"/>
    <ContinuousStateDerivative valueReference="82"/>
    <ContinuousStateDerivative valueReference="83"/>
    <ContinuousStateDerivative valueReference="84"/>
    <ContinuousStateDerivative valueReference="85"/>
    <ContinuousStateDerivative valueReference="86"/>
    <ContinuousStateDerivative valueReference="87"/>
    <ContinuousStateDerivative valueReference="88"/>
    <ContinuousStateDerivative valueReference="89"/>
    <ContinuousStateDerivative valueReference="90"/>
    <ContinuousStateDerivative valueReference="105"/>
    <ContinuousStateDerivative valueReference="106"/>
    <ContinuousStateDerivative valueReference="107"/>
    <ContinuousStateDerivative valueReference="108"/>
    <ContinuousStateDerivative valueReference="109"/>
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
    <InitialUnknown valueReference="95"/>
    <InitialUnknown valueReference="96"/>
    <InitialUnknown valueReference="97"/>
    <InitialUnknown valueReference="98"/>
    <InitialUnknown valueReference="99"/>
    <InitialUnknown valueReference="100"/>
    <InitialUnknown valueReference="101"/>
    <InitialUnknown valueReference="102"/>
    <InitialUnknown valueReference="103"/>
    <InitialUnknown valueReference="104"/>
    <InitialUnknown valueReference="105"/>
    <InitialUnknown valueReference="106"/>
    <InitialUnknown valueReference="107"/>
    <InitialUnknown valueReference="108"/>
    <InitialUnknown valueReference="109"/>
    <InitialUnknown valueReference="110"/>
    <InitialUnknown valueReference="111"/>
    <InitialUnknown valueReference="114"/>
  </ModelStructure>
</fmiModelDescription>
