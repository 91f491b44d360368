<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="AuvTracking"
  guid="{77ab9f63-bc63-4fd5-9e23-f8fb13f96e63}"
  description="JUBILEE AUV in the horizontal plane with a backstepping trajectory-tracking controller"
  author="the auv-tracking contributors"
  version="0.1.0"
  copyright="Copyright 2026 the auv-tracking contributors"
  license="MIT OR Apache-2.0"
  generationTool="auv-fmu 0.1.0"
  variableNamingConvention="flat"
  numberOfEventIndicators="0">
  <ModelExchange
    modelIdentifier="AuvTracking"
    needsExecutionTool="false"
    completedIntegratorStepNotNeeded="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="false"/>
  <CoSimulation
    modelIdentifier="AuvTracking"
    needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="false"
    maxOutputDerivativeOrder="0"
    canRunAsynchronuously="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="false"/>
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
    <Category name="logStatusError" description="errors and fatal errors; always reported, whatever fmi2SetDebugLogging says"/>
    <Category name="logStatusDiscard" description="why a call returned fmi2Discard; always reported"/>
    <Category name="logStatusWarning" description="warnings, such as a thruster reaching max_thrust or a start value that is set but not used; on unless fmi2SetDebugLogging switches it off"/>
    <Category name="logCalls" description="every FMI function call, with its arguments"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="500.0" stepSize="0.01"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="scenario" valueReference="0" description="reference trajectory: 1 circle, 2 sinusoid, 3 circle_as_printed, 4 sinusoid_as_printed, 5 straight, 6 survey, 7 zigzag, 8 waypoints, 9 external" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="9" start="1"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="controller" valueReference="1" description="who sets tau_u and tau_r: 1 backstepping, 2 open_loop, 3 compensated" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="3" start="1"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="C1" valueReference="2" description="gain C1 on the heading error in alpha_r (eq. 20)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad/s" min="0.0" max="1000.0" start="0.1"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="C2" valueReference="3" description="gain C2 on the surge error u_e (eq. 19)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/s" min="0.0" max="1000.0" start="0.1"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="C3" valueReference="4" description="gain C3 on the yaw-rate error r_e (eq. 19)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/s" min="0.0" max="1000.0" start="1.5"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="K1" valueReference="5" description="gain K1 on the along-track error x_e (eq. 20)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/s" min="0.0" max="1000.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="K2" valueReference="6" description="gain K2 on the cross-track error z1 (eq. 20); the paper prints 2, which makes D_r cross zero near 0.76 m/s" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/m" min="0.0" max="1000.0" start="0.5"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="exact_rates" valueReference="7" description="differentiate beta and gamma exactly in (19) (true) or hold them constant as the paper does (false)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="m" valueReference="8" description="mass (Table II)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.0" max="1000000.0" start="39.0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="Iz" valueReference="9" description="yaw moment of inertia (Table II)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0" max="1000000.0" start="3.7"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="xg" valueReference="10" description="longitudinal position of the centre of gravity (not in the paper; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="X_udot" valueReference="11" description="added mass in surge, SNAME sign (Table II)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="-1000000.0" max="1000000.0" start="-1.17"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="Y_vdot" valueReference="12" description="added mass in sway, SNAME sign (Table II)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="-1000000.0" max="1000000.0" start="-34.84"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="Y_rdot" valueReference="13" description="added mass, sway force from yaw acceleration (Table II, kg.m/rad)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m" min="-1000000.0" max="1000000.0" start="1.04"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="N_vdot" valueReference="14" description="added inertia, yaw moment from sway acceleration (Table II)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m" min="-1000000.0" max="1000000.0" start="-1.04"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="N_rdot" valueReference="15" description="added inertia in yaw, SNAME sign (Table II, kg.m2/rad)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000.0" max="1000000.0" start="-2.66"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="X_u" valueReference="16" description="surge linear drag, SNAME sign (Table II)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/s" min="-1000000.0" max="1000000.0" start="-2.12"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="X_uu" valueReference="17" description="surge quadratic drag X_u|u|, SNAME sign (Table II)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m" min="-1000000.0" max="1000000.0" start="-7.41"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="Y_v" valueReference="18" description="sway linear drag, SNAME sign (Table II)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/s" min="-1000000.0" max="1000000.0" start="-62.45"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="Y_r" valueReference="19" description="sway force from yaw rate (Table II)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m/s" min="-1000000.0" max="1000000.0" start="0.12"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="Y_vv" valueReference="20" description="sway quadratic drag Y_v|v|, SNAME sign (Table II)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m" min="-1000000.0" max="1000000.0" start="-112.21"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="Y_rr" valueReference="21" description="sway quadratic force Y_r|r| (Table II, kg.m/rad2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m" min="-1000000.0" max="1000000.0" start="0.25"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="N_v" valueReference="22" description="yaw moment from sway velocity (Table II)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m/s" min="-1000000.0" max="1000000.0" start="12.0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="N_r" valueReference="23" description="yaw linear drag, SNAME sign (Table II)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2/s" min="-1000000.0" max="1000000.0" start="-31.25"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="N_vv" valueReference="24" description="yaw quadratic moment N_v|v| (Table II)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="-1000000.0" max="1000000.0" start="2.24"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="N_rr" valueReference="25" description="yaw quadratic drag N_r|r|, SNAME sign (Table II, kg.m2/rad2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000.0" max="1000000.0" start="-59.75"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="accel" valueReference="26" description="acceleration of the start phase, x_d = accel s^2 / 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0.0" max="100.0" start="0.02"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="accel_time" valueReference="27" description="length of the acceleration phase" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="1000000.0" start="50.0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="radius" valueReference="28" description="circle radius R (scenario = circle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="1000000.0" start="25.0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="rate" valueReference="29" description="circle angular rate w (scenario = circle); positive turns towards -y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="-100.0" max="100.0" start="0.04"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="y_offset" valueReference="30" description="offset subtracted from y_d of the circle (scenario = circle); R keeps it continuous" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000.0" max="1000000.0" start="25.0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="amplitude" valueReference="31" description="sinusoid amplitude A (scenario = sinusoid)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000.0" max="1000000.0" start="10.0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="wavenumber" valueReference="32" description="sinusoid phase rate k in q = s - accel_time (scenario = sinusoid)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-100.0" max="100.0" start="0.032"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="lever" valueReference="33" description="half the lateral distance between the thrusters (assumed; not in the paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="100.0" start="0.15"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="k_thrust" valueReference="34" description="thrust coefficient k of T = k n|n| with n in rad/s, N/(rad/s)^2 (default: 2.9 kgf at 1500 rpm = 50 pi rad/s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2/rad2" displayUnit="N/rpm2" min="1e-10" max="100.0" start="0.001152600807256713"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="max_thrust" valueReference="35" description="largest thrust of one thruster when saturation is on (2.9 kgf)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" max="1000000.0" start="28.439284999999998"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="saturate" valueReference="36" description="clip each thrust to max_thrust (the paper does not)" causality="parameter" variability="tunable" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="start_on_reference" valueReference="37" description="start at rest with the transformed point on the reference (x = -m23/m22, y = 0, psi = 0); x0..r0 are then not used, and any of them set gets a warning from fmi2ExitInitializationMode" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="x0" valueReference="38" description="initial x (start_on_reference = false)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="y0" valueReference="39" description="initial y (start_on_reference = false)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="psi0" valueReference="40" description="initial heading (start_on_reference = false)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="u0" valueReference="41" description="initial surge velocity (start_on_reference = false)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="v0" valueReference="42" description="initial sway velocity (start_on_reference = false)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="r0" valueReference="43" description="initial yaw rate (start_on_reference = false)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="step" valueReference="44" description="internal RK4 step; each doStep takes ceil(h / step) equal substeps" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-6" max="1.0" start="0.01"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="tau_dis_u" valueReference="45" description="body-frame disturbance force in surge (the paper's case: 5)" causality="input" variability="continuous">
      <Real unit="N" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="tau_dis_v" valueReference="46" description="body-frame disturbance force in sway (the paper's case: 5)" causality="input" variability="continuous">
      <Real unit="N" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="tau_dis_r" valueReference="47" description="body-frame disturbance moment in yaw (the paper's case: 2)" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="tau_u_in" valueReference="48" description="surge force commanded when controller = open_loop" causality="input" variability="continuous">
      <Real unit="N" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="tau_r_in" valueReference="49" description="yaw moment commanded when controller = open_loop" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="L_obs" valueReference="50" description="bandwidth of the disturbance observer of the compensated controller" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/s" min="0.001" max="100.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="dis_max_force" valueReference="51" description="largest surge or sway disturbance force the compensated controller cancels" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" min="0.001" max="10000.0" start="20.0"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="dis_max_moment" valueReference="52" description="largest yaw disturbance moment the compensated controller cancels" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m" min="0.001" max="10000.0" start="5.0"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="x" valueReference="53" description="earth-frame position x (north)" causality="output" variability="continuous">
      <Real unit="m" nominal="10.0"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="y" valueReference="54" description="earth-frame position y (east)" causality="output" variability="continuous">
      <Real unit="m" nominal="10.0"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="psi" valueReference="55" description="heading, continuous (not wrapped)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" nominal="1.0"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="u" valueReference="56" description="surge velocity" causality="output" variability="continuous">
      <Real unit="m/s" nominal="1.0"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="v" valueReference="57" description="sway velocity" causality="output" variability="continuous">
      <Real unit="m/s" nominal="1.0"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="r" valueReference="58" description="yaw rate" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" nominal="1.0"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="x_d" valueReference="59" description="reference x_d" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="y_d" valueReference="60" description="reference y_d" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="psi_d" valueReference="61" description="path heading psi_d (eq. 14)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="x_e" valueReference="62" description="tangential error of the transformed point (eq. 13)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="y_e" valueReference="63" description="cross-track error of the transformed point (eq. 13)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="psi_e" valueReference="64" description="modified heading error psi - psi_d + delta (eq. 16)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="heading_error" valueReference="65" description="heading error psi - psi_d, wrapped to (-pi, pi]" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="pos_error" valueReference="66" description="position error sqrt(x_e^2 + y_e^2)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="tau_u" valueReference="67" description="surge force acting on the vehicle" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="tau_r" valueReference="68" description="yaw moment acting on the vehicle" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="n_p" valueReference="69" description="port thruster speed" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="n_s" valueReference="70" description="starboard thruster speed" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="delta" valueReference="71" description="controller state delta (eq. 6)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" nominal="1.0"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="D_r" valueReference="72" description="controller margin D_r (eq. 20); the step fails below 0.1; 0 when the law is not running (controller = open_loop)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="delta_den" valueReference="73" description="denominator of eq. (6); the step fails (model exchange: the derivatives are discarded) when |delta_den| &lt; 1e-3 m/s unless eq. (6) is the 0/0 of a straight path (numerator within 1e-12 m/s2, |delta| within 1e-12 rad); 0 when the law is not running (controller = open_loop)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="tau_dis_u_hat" valueReference="74" description="the compensated law's estimate of tau_dis_u (its disturbance observer); 0 for the other controllers" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="tau_dis_v_hat" valueReference="75" description="the compensated law's estimate of tau_dis_v; 0 for the other controllers" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="tau_dis_r_hat" valueReference="76" description="the compensated law's estimate of tau_dis_r; 0 for the other controllers" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="saturated" valueReference="77" description="a thruster is at max_thrust" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="z_u" valueReference="78" description="state of the compensated law's disturbance observer in surge (a model-exchange state; constant 0 for the other controllers)" causality="local" variability="continuous">
      <Real unit="N" nominal="10.0"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="z_v" valueReference="79" description="state of the disturbance observer in sway (a model-exchange state)" causality="local" variability="continuous">
      <Real unit="N" nominal="10.0"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="z_r" valueReference="80" description="state of the disturbance observer in yaw (a model-exchange state)" causality="local" variability="continuous">
      <Real unit="N.m" nominal="10.0"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="der_x" valueReference="81" description="time derivative of x" causality="local" variability="continuous">
      <Real unit="m/s" derivative="54"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="der_y" valueReference="82" description="time derivative of y" causality="local" variability="continuous">
      <Real unit="m/s" derivative="55"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="der_psi" valueReference="83" description="time derivative of psi" causality="local" variability="continuous">
      <Real unit="rad/s" derivative="56"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="der_u" valueReference="84" description="time derivative of u" causality="local" variability="continuous">
      <Real unit="m/s2" derivative="57"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="der_v" valueReference="85" description="time derivative of v" causality="local" variability="continuous">
      <Real unit="m/s2" derivative="58"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="der_r" valueReference="86" description="time derivative of r" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="59"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="der_delta" valueReference="87" description="time derivative of delta (eq. 6)" causality="local" variability="continuous">
      <Real unit="rad/s" derivative="72"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="der_z_u" valueReference="88" description="time derivative of z_u" causality="local" variability="continuous">
      <Real unit="N/s" derivative="79"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="der_z_v" valueReference="89" description="time derivative of z_v" causality="local" variability="continuous">
      <Real unit="N/s" derivative="80"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="der_z_r" valueReference="90" description="time derivative of z_r" causality="local" variability="continuous">
      <Real unit="N.m/s" derivative="81"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="current_speed" valueReference="91" description="speed of the earth-fixed ocean current" causality="input" variability="continuous">
      <Real unit="m/s" min="0.0" max="2.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="current_direction" valueReference="92" description="direction the current flows towards, from the earth x axis like psi" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="K_int" valueReference="93" description="rate at which the compensated controller's integral estimate takes over a constant body disturbance (0: off)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/s" min="0.0" max="100.0" start="0.02"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="K_cur" valueReference="94" description="rate of the compensated controller's estimate of the earth-fixed current (0: off)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/s" min="0.0" max="100.0" start="0.05"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="u_r" valueReference="95" description="surge velocity relative to the water, u - u_c (u_c: the current along the bow)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="v_r" valueReference="96" description="sway velocity relative to the water, v - v_c (v_c: the current towards starboard)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="crab_angle" valueReference="97" description="crab angle atan2(v, u): the course over ground less the heading; 0 at rest" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="current_x_hat" valueReference="98" description="the compensated law's estimate of the current's earth-frame velocity along x, its speed limited to 2 m/s; 0 for the other controllers" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="current_y_hat" valueReference="99" description="the compensated law's estimate of the current's earth-frame velocity along y; 0 for the other controllers" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="b_u" valueReference="100" description="integral part of the compensated law's surge disturbance estimate (a model-exchange state; constant 0 for the other controllers and with K_int = 0)" causality="local" variability="continuous">
      <Real unit="N" nominal="10.0"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="b_v" valueReference="101" description="integral part of the sway disturbance estimate (a model-exchange state)" causality="local" variability="continuous">
      <Real unit="N" nominal="10.0"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="b_r" valueReference="102" description="integral part of the yaw disturbance estimate (a model-exchange state)" causality="local" variability="continuous">
      <Real unit="N.m" nominal="10.0"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="c_x" valueReference="103" description="the compensated law's estimate of the current's x velocity before its speed is limited (a model-exchange state; constant 0 for the other controllers and with K_cur = 0)" causality="local" variability="continuous">
      <Real unit="m/s" nominal="1.0"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="c_y" valueReference="104" description="the estimate of the current's y velocity before its speed is limited (a model-exchange state)" causality="local" variability="continuous">
      <Real unit="m/s" nominal="1.0"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="der_b_u" valueReference="105" description="time derivative of b_u" causality="local" variability="continuous">
      <Real unit="N/s" derivative="101"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="der_b_v" valueReference="106" description="time derivative of b_v" causality="local" variability="continuous">
      <Real unit="N/s" derivative="102"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="der_b_r" valueReference="107" description="time derivative of b_r" causality="local" variability="continuous">
      <Real unit="N.m/s" derivative="103"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="der_c_x" valueReference="108" description="time derivative of c_x" causality="local" variability="continuous">
      <Real unit="m/s2" derivative="104"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="der_c_y" valueReference="109" description="time derivative of c_y" causality="local" variability="continuous">
      <Real unit="m/s2" derivative="105"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="ubar_d" valueReference="110" description="reference speed ubar_d = |p'| (eq. 8)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="rbar_d" valueReference="111" description="reference yaw rate rbar_d (eq. 8): the reference's speed times its signed curvature" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="cruise_speed" valueReference="112" description="cruise speed of a waypoint mission (scenario = survey, zigzag, waypoints)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0.2" max="2.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="turn_radius" valueReference="113" description="turn radius of a waypoint mission, the bound 1/R on its curvature (scenario = survey, zigzag, waypoints); 0: the model's default, the smallest radius whose steady turn at the cruise speed keeps within 80 % of the thrust rating (5.74 m at 1 m/s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="leg" valueReference="114" description="the waypoint leg tracked, 1-based (leg i joins waypoints i - 1 and i; a turn counts as the leg it leads into); 0 where the scenario has no waypoints" causality="output" variability="discrete">
      <Integer min="0" max="63"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="waypoints" valueReference="115" description="the waypoints of scenario = waypoints, in m: &quot;x1, y1; x2, y2; ...&quot;, 2 to 64 points (default: the survey's)" causality="parameter" variability="fixed" initial="exact">
      <String start="-34.8, 0; 109.42876039924323, 0; 109.42876039924323, 20; -9.428760399243224, 20; -9.428760399243224, 40; 109.42876039924323, 40; 109.42876039924323, 60; -9.428760399243224, 60; -9.428760399243224, 80; 109.42876039924323, 80; 109.42876039924323, 100; 0, 100"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="x_ref" valueReference="116" description="reference position x_d, earth frame" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="y_ref" valueReference="117" description="reference position y_d, earth frame" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="vx_ref" valueReference="118" description="first time derivative of x_d" causality="input" variability="continuous">
      <Real unit="m/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="vy_ref" valueReference="119" description="first time derivative of y_d" causality="input" variability="continuous">
      <Real unit="m/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="ax_ref" valueReference="120" description="second time derivative of x_d" causality="input" variability="continuous">
      <Real unit="m/s2" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="ay_ref" valueReference="121" description="second time derivative of y_d" causality="input" variability="continuous">
      <Real unit="m/s2" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="jx_ref" valueReference="122" description="third time derivative of x_d" causality="input" variability="continuous">
      <Real unit="m/s3" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="jy_ref" valueReference="123" description="third time derivative of y_d" causality="input" variability="continuous">
      <Real unit="m/s3" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="sx_ref" valueReference="124" description="fourth time derivative of x_d (snap)" causality="input" variability="continuous">
      <Real unit="m/s4" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="sy_ref" valueReference="125" description="fourth time derivative of y_d (snap)" causality="input" variability="continuous">
      <Real unit="m/s4" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="plant_own" valueReference="126" description="the plant moves with coefficients of its own, plant_m .. plant_N_rr, while the law and its observer keep m .. N_rr as their model (a model error); false: the plant is the law's model and plant_m .. plant_N_rr are not used" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="plant_m" valueReference="127" description="mass of the plant alone (plant_own = true); m is the law's model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.0" max="1000000.0" start="39.0"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="plant_Iz" valueReference="128" description="yaw moment of inertia of the plant alone (plant_own = true); Iz is the law's model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0" max="1000000.0" start="3.7"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="plant_xg" valueReference="129" description="centre of gravity of the plant alone (plant_own = true); xg is the law's model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="plant_X_udot" valueReference="130" description="added mass in surge of the plant alone (plant_own = true); X_udot is the law's model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="-1000000.0" max="1000000.0" start="-1.17"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="plant_Y_vdot" valueReference="131" description="added mass in sway of the plant alone (plant_own = true); Y_vdot is the law's model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="-1000000.0" max="1000000.0" start="-34.84"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="plant_Y_rdot" valueReference="132" description="added mass of the plant alone (plant_own = true); Y_rdot is the law's model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m" min="-1000000.0" max="1000000.0" start="1.04"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="plant_N_vdot" valueReference="133" description="added inertia of the plant alone (plant_own = true); N_vdot is the law's model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m" min="-1000000.0" max="1000000.0" start="-1.04"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="plant_N_rdot" valueReference="134" description="added inertia in yaw of the plant alone (plant_own = true); N_rdot is the law's model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000.0" max="1000000.0" start="-2.66"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="plant_X_u" valueReference="135" description="surge linear drag of the plant alone (plant_own = true); X_u is the law's model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/s" min="-1000000.0" max="1000000.0" start="-2.12"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="plant_X_uu" valueReference="136" description="surge quadratic drag of the plant alone (plant_own = true); X_uu is the law's model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m" min="-1000000.0" max="1000000.0" start="-7.41"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="plant_Y_v" valueReference="137" description="sway linear drag of the plant alone (plant_own = true); Y_v is the law's model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/s" min="-1000000.0" max="1000000.0" start="-62.45"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="plant_Y_r" valueReference="138" description="sway force from yaw rate of the plant alone (plant_own = true); Y_r is the law's model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m/s" min="-1000000.0" max="1000000.0" start="0.12"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="plant_Y_vv" valueReference="139" description="sway quadratic drag of the plant alone (plant_own = true); Y_vv is the law's model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m" min="-1000000.0" max="1000000.0" start="-112.21"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="plant_Y_rr" valueReference="140" description="sway quadratic force of the plant alone (plant_own = true); Y_rr is the law's model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m" min="-1000000.0" max="1000000.0" start="0.25"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="plant_N_v" valueReference="141" description="yaw moment from sway velocity of the plant alone (plant_own = true); N_v is the law's model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m/s" min="-1000000.0" max="1000000.0" start="12.0"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="plant_N_r" valueReference="142" description="yaw linear drag of the plant alone (plant_own = true); N_r is the law's model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2/s" min="-1000000.0" max="1000000.0" start="-31.25"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="plant_N_vv" valueReference="143" description="yaw quadratic moment of the plant alone (plant_own = true); N_vv is the law's model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="-1000000.0" max="1000000.0" start="2.24"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="plant_N_rr" valueReference="144" description="yaw quadratic drag of the plant alone (plant_own = true); N_rr is the law's model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000.0" max="1000000.0" start="-59.75"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies="117 118 119 120 121 122 123 124"/>
      <Unknown index="61" dependencies="117 118 119 120 121 122 123 124"/>
      <Unknown index="62" dependencies="117 118 119 120 121 122 123 124"/>
      <Unknown index="63" dependencies="117 118 119 120 121 122 123 124"/>
      <Unknown index="64" dependencies="117 118 119 120 121 122 123 124"/>
      <Unknown index="65" dependencies="117 118 119 120 121 122 123 124"/>
      <Unknown index="66" dependencies="117 118 119 120 121 122 123 124"/>
      <Unknown index="67" dependencies="117 118 119 120 121 122 123 124"/>
      <Unknown index="68" dependencies="49 50 117 118 119 120 121 122 123 124"/>
      <Unknown index="69" dependencies="49 50 117 118 119 120 121 122 123 124"/>
      <Unknown index="70" dependencies="49 50 117 118 119 120 121 122 123 124"/>
      <Unknown index="71" dependencies="49 50 117 118 119 120 121 122 123 124"/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="73" dependencies="117 118 119 120 121 122 123 124"/>
      <Unknown index="74" dependencies="117 118 119 120 121 122 123 124"/>
      <Unknown index="75" dependencies=""/>
      <Unknown index="76" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies="49 50 117 118 119 120 121 122 123 124"/>
      <Unknown index="96" dependencies="92 93"/>
      <Unknown index="97" dependencies="92 93"/>
      <Unknown index="98" dependencies=""/>
      <Unknown index="99" dependencies=""/>
      <Unknown index="100" dependencies=""/>
      <Unknown index="111" dependencies="117 118 119 120 121 122 123 124"/>
      <Unknown index="112" dependencies="117 118 119 120 121 122 123 124"/>
      <Unknown index="115" dependencies=""/>
    </Outputs>
    <Derivatives>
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
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
    </Derivatives>
    <InitialUnknowns>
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
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="115"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
