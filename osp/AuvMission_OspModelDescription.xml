<?xml version="1.0" encoding="UTF-8"?>
<!--
  OSP Interface Specification 1.0 variable groups of the mission FMU
  AuvMission (dist/AuvMission.fmu). libcosim finds this file by its name,
  <modelName>_OspModelDescription.xml, next to the FMU.
  The group reference has the structure and order of the vehicle's input
  group of the same name (AuvTracking_OspModelDescription.xml): a
  VariableGroupConnection pairs nested groups and variables by position.
-->
<OspModelDescription xmlns="https://open-simulation-platform.com/OspModelDescription/1.0.1" version="1.0">
  <VariableGroups>
    <!-- Outputs: the mission's reference p = (x_d, y_d) and its first four
         time derivatives at the communication point. -->
    <Generic name="reference">
      <Generic name="reference_jerk">
        <Variable ref="jx_ref" unit="m/s3" axis="x"/>
        <Variable ref="jy_ref" unit="m/s3" axis="y"/>
      </Generic>
      <Generic name="reference_snap">
        <Variable ref="sx_ref" unit="m/s4" axis="x"/>
        <Variable ref="sy_ref" unit="m/s4" axis="y"/>
      </Generic>
      <LinearVelocity name="reference_velocity">
        <Variable ref="vx_ref" unit="m/s" axis="x"/>
        <Variable ref="vy_ref" unit="m/s" axis="y"/>
      </LinearVelocity>
      <LinearDisplacement name="reference_position">
        <Variable ref="x_ref" unit="m" axis="x"/>
        <Variable ref="y_ref" unit="m" axis="y"/>
      </LinearDisplacement>
      <LinearAcceleration name="reference_acceleration">
        <Variable ref="ax_ref" unit="m/s2" axis="x"/>
        <Variable ref="ay_ref" unit="m/s2" axis="y"/>
      </LinearAcceleration>
    </Generic>
    <!-- Outputs: the path heading, the leg being flown (1-based) and
         whether the mission is past its last waypoint. -->
    <Generic name="mission_status">
      <Variable ref="psi_d" unit="rad"/>
      <Variable ref="leg"/>
      <Variable ref="done"/>
    </Generic>
  </VariableGroups>
</OspModelDescription>
