<?xml version="1.0" encoding="UTF-8"?>
<!--
  OSP Interface Specification 1.0 variable groups of the vehicle FMU
  AuvTracking (dist/AuvTracking.fmu). libcosim finds this file by its name,
  <modelName>_OspModelDescription.xml, next to the FMU.
  Names and units are those of the FMU's modelDescription.xml. Within a
  Generic group the child groups come in the order the schema's sequence
  requires (Generic, Force, Torque, LinearVelocity, AngularVelocity,
  LinearDisplacement, AngularDisplacement, LinearAcceleration); a group
  connection pairs them, and their variables, by that position.
-->
<OspModelDescription xmlns="https://open-simulation-platform.com/OspModelDescription/1.0.1" version="1.0">
  <VariableGroups>
    <!-- Inputs, read when scenario = external: the reference p = (x_d, y_d)
         and its first four time derivatives at the communication point. -->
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
    <!-- Outputs: earth-frame position and heading. -->
    <Generic name="position_3dof">
      <LinearDisplacement name="position">
        <Variable ref="x" unit="m" axis="x"/>
        <Variable ref="y" unit="m" axis="y"/>
      </LinearDisplacement>
      <AngularDisplacement name="heading">
        <Variable ref="psi" unit="rad" axis="z"/>
      </AngularDisplacement>
    </Generic>
    <!-- Outputs: body-frame surge and sway velocity, yaw rate. -->
    <Generic name="velocity_3dof">
      <LinearVelocity name="linear_velocity">
        <Variable ref="u" unit="m/s" axis="x"/>
        <Variable ref="v" unit="m/s" axis="y"/>
      </LinearVelocity>
      <AngularVelocity name="yaw_rate">
        <Variable ref="r" unit="rad/s" axis="z"/>
      </AngularVelocity>
    </Generic>
    <!-- Inputs: the body-frame disturbance force and moment. -->
    <Generic name="disturbance_3dof">
      <Force name="disturbance_force">
        <Variable ref="tau_dis_u" unit="N" axis="x"/>
        <Variable ref="tau_dis_v" unit="N" axis="y"/>
      </Force>
      <Torque name="disturbance_moment">
        <Variable ref="tau_dis_r" unit="N.m" axis="z"/>
      </Torque>
    </Generic>
    <!-- Inputs: the earth-fixed ocean current as the FMU takes it, a speed
         and the direction it flows towards (from the earth x axis). -->
    <Generic name="current">
      <LinearVelocity name="current_velocity">
        <Variable ref="current_speed" unit="m/s"/>
      </LinearVelocity>
      <AngularDisplacement name="current_heading">
        <Variable ref="current_direction" unit="rad" axis="z"/>
      </AngularDisplacement>
    </Generic>
  </VariableGroups>
</OspModelDescription>
