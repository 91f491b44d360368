<?xml version="1.0" encoding="UTF-8"?>
<fmiTerminalsAndIcons fmiVersion="3.0">
  <Terminals>
    <Terminal name="reference" terminalKind="reference" matchingRule="plug" description="the reference the law tracks, from another FMU (position, velocity, acceleration, jerk, which the law needs, and snap, with which a step extends them)">
      <TerminalMemberVariable variableName="x_ref" memberName="x_ref" variableKind="signal"/>
      <TerminalMemberVariable variableName="y_ref" memberName="y_ref" variableKind="signal"/>
      <TerminalMemberVariable variableName="vx_ref" memberName="vx_ref" variableKind="signal"/>
      <TerminalMemberVariable variableName="vy_ref" memberName="vy_ref" variableKind="signal"/>
      <TerminalMemberVariable variableName="ax_ref" memberName="ax_ref" variableKind="signal"/>
      <TerminalMemberVariable variableName="ay_ref" memberName="ay_ref" variableKind="signal"/>
      <TerminalMemberVariable variableName="jx_ref" memberName="jx_ref" variableKind="signal"/>
      <TerminalMemberVariable variableName="jy_ref" memberName="jy_ref" variableKind="signal"/>
      <TerminalMemberVariable variableName="sx_ref" memberName="sx_ref" variableKind="signal"/>
      <TerminalMemberVariable variableName="sy_ref" memberName="sy_ref" variableKind="signal"/>
    </Terminal>
    <Terminal name="position_3dof" terminalKind="position_3dof" matchingRule="bus" description="the vehicle's position and heading in the earth frame">
      <TerminalMemberVariable variableName="x" memberName="x" variableKind="signal"/>
      <TerminalMemberVariable variableName="y" memberName="y" variableKind="signal"/>
      <TerminalMemberVariable variableName="psi" memberName="psi" variableKind="signal"/>
    </Terminal>
    <Terminal name="velocity_3dof" terminalKind="velocity_3dof" matchingRule="bus" description="the vehicle's velocity in the body frame (surge, sway, yaw rate)">
      <TerminalMemberVariable variableName="u" memberName="u" variableKind="signal"/>
      <TerminalMemberVariable variableName="v" memberName="v" variableKind="signal"/>
      <TerminalMemberVariable variableName="r" memberName="r" variableKind="signal"/>
    </Terminal>
    <Terminal name="disturbance_3dof" terminalKind="disturbance_3dof" matchingRule="bus" description="the disturbance force and moment on the body">
      <TerminalMemberVariable variableName="tau_dis_u" memberName="tau_dis_u" variableKind="signal"/>
      <TerminalMemberVariable variableName="tau_dis_v" memberName="tau_dis_v" variableKind="signal"/>
      <TerminalMemberVariable variableName="tau_dis_r" memberName="tau_dis_r" variableKind="signal"/>
    </Terminal>
    <Terminal name="current" terminalKind="current" matchingRule="bus" description="the earth-fixed water current">
      <TerminalMemberVariable variableName="current_speed" memberName="current_speed" variableKind="signal"/>
      <TerminalMemberVariable variableName="current_direction" memberName="current_direction" variableKind="signal"/>
    </Terminal>
  </Terminals>
</fmiTerminalsAndIcons>
