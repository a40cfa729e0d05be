<?xml version="1.0" encoding="UTF-8"?>
<fmiTerminalsAndIcons fmiVersion="3.0">
  <Terminals>
    <Terminal name="actuators" matchingRule="bus" description="Actuator bus: thruster forces and joint torques (eq. 2), to the plant">
      <TerminalMemberVariable variableName="tau_thr" memberName="tau_thr" variableKind="signal"/>
      <TerminalMemberVariable variableName="tau_q" memberName="tau_q" variableKind="signal"/>
    </Terminal>
    <Terminal name="sensors" matchingRule="bus" description="Sensor bus: the measured configuration xi = [eta1; eta2; q] and the applied forces, from the plant">
      <TerminalMemberVariable variableName="eta1" memberName="eta1" variableKind="signal"/>
      <TerminalMemberVariable variableName="eta2" memberName="eta2" variableKind="signal"/>
      <TerminalMemberVariable variableName="q" memberName="q" variableKind="signal"/>
      <TerminalMemberVariable variableName="thrust_measured" memberName="thrust" variableKind="signal"/>
      <TerminalMemberVariable variableName="tau_q_measured" memberName="tau_q" variableKind="signal"/>
    </Terminal>
  </Terminals>
</fmiTerminalsAndIcons>
