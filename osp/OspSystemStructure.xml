<?xml version="1.0" encoding="UTF-8"?>
<!--
  The survey mission flown by the vehicle, two FMUs in one OSP system:
  mission (AuvMission.fmu, scenario 6: the survey preset) sends its
  reference, the variable group `reference`, to auv (AuvTracking.fmu,
  scenario 9: external), which tracks it with the paper's law. Both step
  at the base step, 0.01 s, the vehicle's internal RK4 step.
  `make osp` (python -m auvtools.osp.make_osp) writes dist/osp/: this file, the two
  FMUs and their <modelName>_OspModelDescription.xml side by side. Run it
  with cosim-cli (`cosim run dist/osp`) or libcosimpy
  (`CosimExecution.from_osp_config_file("dist/osp")`); osp/README.md.
-->
<OspSystemStructure xmlns="http://opensimulationplatform.com/MSMI/OSPSystemStructure" version="0.1">
  <StartTime>0.0</StartTime>
  <EndTime>900.0</EndTime>
  <BaseStepSize>0.01</BaseStepSize>
  <Algorithm>fixedStep</Algorithm>
  <Simulators>
    <Simulator name="mission" source="AuvMission.fmu">
      <InitialValues>
        <InitialValue variable="scenario"><Integer value="6"/></InitialValue>
      </InitialValues>
    </Simulator>
    <Simulator name="auv" source="AuvTracking.fmu">
      <InitialValues>
        <InitialValue variable="scenario"><Integer value="9"/></InitialValue>
      </InitialValues>
    </Simulator>
  </Simulators>
  <Connections>
    <VariableGroupConnection>
      <VariableGroup simulator="mission" name="reference"/>
      <VariableGroup simulator="auv" name="reference"/>
    </VariableGroupConnection>
  </Connections>
</OspSystemStructure>
