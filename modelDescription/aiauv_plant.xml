<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="aiauv_plant" guid="{c7762da5-f8ca-8f08-b24b-a843a91148b1}" description="Eelume-class articulated intervention AUV: 9-link floating-base chain (6-DOF base + 8 revolute joints) with added mass, strip-theory drag, gravity and buoyancy, ocean current and 7 thrusters (Borlaug, Pettersen, Gravdahl)" author="AIAUV co-simulation team" version="0.1.0" copyright="AIAUV co-simulation team" license="MIT OR Apache-2.0" generationTool="fmi2-export 0.1.0 (Rust)" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="aiauv_plant" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="m3">
      <BaseUnit m="3"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.s/m2">
      <BaseUnit kg="1" m="-1" s="-1"/>
    </Unit>
    <Unit name="N.s">
      <BaseUnit kg="1" m="1" s="-1"/>
    </Unit>
    <Unit name="N.s2">
      <BaseUnit kg="1" m="1"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logPlant" description="Plant model messages (parameters, numerical faults)"/>
    <Category name="logStatusWarning" description="Messages of calls that return fmi2Warning (always delivered)"/>
    <Category name="logStatusDiscard" description="Messages of calls that return fmi2Discard (always delivered)"/>
    <Category name="logStatusError" description="Messages of calls that return fmi2Error (always delivered)"/>
    <Category name="logStatusFatal" description="Messages of calls that return fmi2Fatal (always delivered)"/>
    <Category name="logFmiCalls" description="Every FMI function call with its scalar arguments"/>
    <Category name="logAll" description="All messages of every category"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="20.0" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="tau_thr[1]" valueReference="0" description="Commanded force of thruster 1: link 3, +z (down); saturated at thrust_max" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_thr[2]" valueReference="1" description="Commanded force of thruster 2: link 3, +y (starboard); saturated at thrust_max" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_thr[3]" valueReference="2" description="Commanded force of thruster 3: link 5, +x (forward), port; saturated at thrust_max" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_thr[4]" valueReference="3" description="Commanded force of thruster 4: link 5, +x (forward), starboard; saturated at thrust_max" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_thr[5]" valueReference="4" description="Commanded force of thruster 5: link 5, +z (down); saturated at thrust_max" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_thr[6]" valueReference="5" description="Commanded force of thruster 6: link 7, +y (starboard); saturated at thrust_max" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_thr[7]" valueReference="6" description="Commanded force of thruster 7: link 7, +z (down); saturated at thrust_max" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_q[1]" valueReference="7" description="Commanded torque of the motor of joint 1; saturated at tau_q_max[1]" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_q[2]" valueReference="8" description="Commanded torque of the motor of joint 2; saturated at tau_q_max[2]" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_q[3]" valueReference="9" description="Commanded torque of the motor of joint 3; saturated at tau_q_max[3]" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_q[4]" valueReference="10" description="Commanded torque of the motor of joint 4; saturated at tau_q_max[4]" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_q[5]" valueReference="11" description="Commanded torque of the motor of joint 5; saturated at tau_q_max[5]" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_q[6]" valueReference="12" description="Commanded torque of the motor of joint 6; saturated at tau_q_max[6]" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_q[7]" valueReference="13" description="Commanded torque of the motor of joint 7; saturated at tau_q_max[7]" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_q[8]" valueReference="14" description="Commanded torque of the motor of joint 8; saturated at tau_q_max[8]" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="current_ned[1]" valueReference="15" description="Ocean current velocity, north component (NED), constant and irrotational" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="current_ned[2]" valueReference="16" description="Ocean current velocity, east component (NED), constant and irrotational" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="current_ned[3]" valueReference="17" description="Ocean current velocity, down component (NED), constant and irrotational" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi[1]" valueReference="18" description="x, base position north (NED)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="xi[2]" valueReference="19" description="y, base position east (NED)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="xi[3]" valueReference="20" description="z, base position down (NED)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="xi[4]" valueReference="21" description="phi, base roll (R = Rz(psi) Ry(theta) Rx(phi))" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="xi[5]" valueReference="22" description="theta, base pitch" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="xi[6]" valueReference="23" description="psi, base yaw, continuous (no +-pi jumps)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="xi[7]" valueReference="24" description="q1, joint 1 (z axis of link 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="xi[8]" valueReference="25" description="q2, joint 2 (y axis of link 2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="xi[9]" valueReference="26" description="q3, joint 3 (z axis of link 3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="xi[10]" valueReference="27" description="q4, joint 4 (y axis of link 4)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="xi[11]" valueReference="28" description="q5, joint 5 (z axis of link 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="xi[12]" valueReference="29" description="q6, joint 6 (y axis of link 6)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="xi[13]" valueReference="30" description="q7, joint 7 (z axis of link 7)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="xi[14]" valueReference="31" description="q8, joint 8 (y axis of link 8)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="zeta[1]" valueReference="32" description="u, base surge velocity (body frame)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="zeta[2]" valueReference="33" description="v, base sway velocity (body frame)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="zeta[3]" valueReference="34" description="w, base heave velocity (body frame)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="zeta[4]" valueReference="35" description="p, base roll rate (body frame)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="zeta[5]" valueReference="36" description="q, base pitch rate (body frame)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="zeta[6]" valueReference="37" description="r, base yaw rate (body frame)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="zeta[7]" valueReference="38" description="dq1, joint 1 rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="zeta[8]" valueReference="39" description="dq2, joint 2 rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="zeta[9]" valueReference="40" description="dq3, joint 3 rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="zeta[10]" valueReference="41" description="dq4, joint 4 rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="zeta[11]" valueReference="42" description="dq5, joint 5 rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="zeta[12]" valueReference="43" description="dq6, joint 6 rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="zeta[13]" valueReference="44" description="dq7, joint 7 rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="zeta[14]" valueReference="45" description="dq8, joint 8 rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="ee_position[1]" valueReference="46" description="End-effector (head tip) position, north (NED)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ee_position[2]" valueReference="47" description="End-effector (head tip) position, east (NED)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ee_position[3]" valueReference="48" description="End-effector (head tip) position, down (NED)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ee_euler[1]" valueReference="49" description="End-effector orientation, roll phi" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="ee_euler[2]" valueReference="50" description="End-effector orientation, pitch theta" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="ee_euler[3]" valueReference="51" description="End-effector orientation, yaw psi (continuous)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_applied[1]" valueReference="52" description="Force thruster 1: link 3, +z (down) applies now (after saturation and lag)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_applied[2]" valueReference="53" description="Force thruster 2: link 3, +y (starboard) applies now (after saturation and lag)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_applied[3]" valueReference="54" description="Force thruster 3: link 5, +x (forward), port applies now (after saturation and lag)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_applied[4]" valueReference="55" description="Force thruster 4: link 5, +x (forward), starboard applies now (after saturation and lag)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_applied[5]" valueReference="56" description="Force thruster 5: link 5, +z (down) applies now (after saturation and lag)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_applied[6]" valueReference="57" description="Force thruster 6: link 7, +y (starboard) applies now (after saturation and lag)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_applied[7]" valueReference="58" description="Force thruster 7: link 7, +z (down) applies now (after saturation and lag)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tau_q_applied[1]" valueReference="59" description="Torque joint 1 motor applies now (the input tau_q[1] saturated at tau_q_max[1]; with thrust_applied, what a controller&apos;s observer needs whatever the master&apos;s ordering)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_q_applied[2]" valueReference="60" description="Torque joint 2 motor applies now (the input tau_q[2] saturated at tau_q_max[2]; with thrust_applied, what a controller&apos;s observer needs whatever the master&apos;s ordering)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_q_applied[3]" valueReference="61" description="Torque joint 3 motor applies now (the input tau_q[3] saturated at tau_q_max[3]; with thrust_applied, what a controller&apos;s observer needs whatever the master&apos;s ordering)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_q_applied[4]" valueReference="62" description="Torque joint 4 motor applies now (the input tau_q[4] saturated at tau_q_max[4]; with thrust_applied, what a controller&apos;s observer needs whatever the master&apos;s ordering)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_q_applied[5]" valueReference="63" description="Torque joint 5 motor applies now (the input tau_q[5] saturated at tau_q_max[5]; with thrust_applied, what a controller&apos;s observer needs whatever the master&apos;s ordering)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_q_applied[6]" valueReference="64" description="Torque joint 6 motor applies now (the input tau_q[6] saturated at tau_q_max[6]; with thrust_applied, what a controller&apos;s observer needs whatever the master&apos;s ordering)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_q_applied[7]" valueReference="65" description="Torque joint 7 motor applies now (the input tau_q[7] saturated at tau_q_max[7]; with thrust_applied, what a controller&apos;s observer needs whatever the master&apos;s ordering)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_q_applied[8]" valueReference="66" description="Torque joint 8 motor applies now (the input tau_q[8] saturated at tau_q_max[8]; with thrust_applied, what a controller&apos;s observer needs whatever the master&apos;s ordering)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="energy" valueReference="67" description="Kinetic energy (rigid body + added mass) plus potential energy of gravity and buoyancy" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="xi0[1]" valueReference="68" description="Initial value of x, base position north (NED)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi0[2]" valueReference="69" description="Initial value of y, base position east (NED)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi0[3]" valueReference="70" description="Initial value of z, base position down (NED)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi0[4]" valueReference="71" description="Initial value of phi, base roll (R = Rz(psi) Ry(theta) Rx(phi))" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi0[5]" valueReference="72" description="Initial value of theta, base pitch" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi0[6]" valueReference="73" description="Initial value of psi, base yaw, continuous (no +-pi jumps)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi0[7]" valueReference="74" description="Initial value of q1, joint 1 (z axis of link 1)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.35"/>
    </ScalarVariable>
    <ScalarVariable name="xi0[8]" valueReference="75" description="Initial value of q2, joint 2 (y axis of link 2)" causality="parameter" variability="fixed">
      <Real unit="rad" start="-0.25"/>
    </ScalarVariable>
    <ScalarVariable name="xi0[9]" valueReference="76" description="Initial value of q3, joint 3 (z axis of link 3)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="xi0[10]" valueReference="77" description="Initial value of q4, joint 4 (y axis of link 4)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.25"/>
    </ScalarVariable>
    <ScalarVariable name="xi0[11]" valueReference="78" description="Initial value of q5, joint 5 (z axis of link 5)" causality="parameter" variability="fixed">
      <Real unit="rad" start="-0.3"/>
    </ScalarVariable>
    <ScalarVariable name="xi0[12]" valueReference="79" description="Initial value of q6, joint 6 (y axis of link 6)" causality="parameter" variability="fixed">
      <Real unit="rad" start="-0.2"/>
    </ScalarVariable>
    <ScalarVariable name="xi0[13]" valueReference="80" description="Initial value of q7, joint 7 (z axis of link 7)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.25"/>
    </ScalarVariable>
    <ScalarVariable name="xi0[14]" valueReference="81" description="Initial value of q8, joint 8 (y axis of link 8)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="zeta0[1]" valueReference="82" description="Initial value of u, base surge velocity (body frame)" causality="parameter" variability="fixed">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="zeta0[2]" valueReference="83" description="Initial value of v, base sway velocity (body frame)" causality="parameter" variability="fixed">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="zeta0[3]" valueReference="84" description="Initial value of w, base heave velocity (body frame)" causality="parameter" variability="fixed">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="zeta0[4]" valueReference="85" description="Initial value of p, base roll rate (body frame)" causality="parameter" variability="fixed">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="zeta0[5]" valueReference="86" description="Initial value of q, base pitch rate (body frame)" causality="parameter" variability="fixed">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="zeta0[6]" valueReference="87" description="Initial value of r, base yaw rate (body frame)" causality="parameter" variability="fixed">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="zeta0[7]" valueReference="88" description="Initial value of dq1, joint 1 rate" causality="parameter" variability="fixed">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="zeta0[8]" valueReference="89" description="Initial value of dq2, joint 2 rate" causality="parameter" variability="fixed">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="zeta0[9]" valueReference="90" description="Initial value of dq3, joint 3 rate" causality="parameter" variability="fixed">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="zeta0[10]" valueReference="91" description="Initial value of dq4, joint 4 rate" causality="parameter" variability="fixed">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="zeta0[11]" valueReference="92" description="Initial value of dq5, joint 5 rate" causality="parameter" variability="fixed">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="zeta0[12]" valueReference="93" description="Initial value of dq6, joint 6 rate" causality="parameter" variability="fixed">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="zeta0[13]" valueReference="94" description="Initial value of dq7, joint 7 rate" causality="parameter" variability="fixed">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="zeta0[14]" valueReference="95" description="Initial value of dq8, joint 8 rate" causality="parameter" variability="fixed">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="link_length[1]" valueReference="96" description="Length of link 1 (paper Table 1)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.62"/>
    </ScalarVariable>
    <ScalarVariable name="link_length[2]" valueReference="97" description="Length of link 2 (paper Table 1)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.104"/>
    </ScalarVariable>
    <ScalarVariable name="link_length[3]" valueReference="98" description="Length of link 3 (paper Table 1)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.584"/>
    </ScalarVariable>
    <ScalarVariable name="link_length[4]" valueReference="99" description="Length of link 4 (paper Table 1)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.104"/>
    </ScalarVariable>
    <ScalarVariable name="link_length[5]" valueReference="100" description="Length of link 5 (paper Table 1)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.726"/>
    </ScalarVariable>
    <ScalarVariable name="link_length[6]" valueReference="101" description="Length of link 6 (paper Table 1)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.104"/>
    </ScalarVariable>
    <ScalarVariable name="link_length[7]" valueReference="102" description="Length of link 7 (paper Table 1)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.584"/>
    </ScalarVariable>
    <ScalarVariable name="link_length[8]" valueReference="103" description="Length of link 8 (paper Table 1)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.104"/>
    </ScalarVariable>
    <ScalarVariable name="link_length[9]" valueReference="104" description="Length of link 9 (paper Table 1)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.37"/>
    </ScalarVariable>
    <ScalarVariable name="link_volume[1]" valueReference="105" description="Displaced volume of link 1 (paper Table 1 corrected: its volumes are 10x too large)" causality="parameter" variability="fixed">
      <Real unit="m3" start="0.0143"/>
    </ScalarVariable>
    <ScalarVariable name="link_volume[2]" valueReference="106" description="Displaced volume of link 2 (paper Table 1 corrected: its volumes are 10x too large)" causality="parameter" variability="fixed">
      <Real unit="m3" start="0.006"/>
    </ScalarVariable>
    <ScalarVariable name="link_volume[3]" valueReference="107" description="Displaced volume of link 3 (paper Table 1 corrected: its volumes are 10x too large)" causality="parameter" variability="fixed">
      <Real unit="m3" start="0.0127"/>
    </ScalarVariable>
    <ScalarVariable name="link_volume[4]" valueReference="108" description="Displaced volume of link 4 (paper Table 1 corrected: its volumes are 10x too large)" causality="parameter" variability="fixed">
      <Real unit="m3" start="0.006"/>
    </ScalarVariable>
    <ScalarVariable name="link_volume[5]" valueReference="109" description="Displaced volume of link 5 (paper Table 1 corrected: its volumes are 10x too large)" causality="parameter" variability="fixed">
      <Real unit="m3" start="0.0098"/>
    </ScalarVariable>
    <ScalarVariable name="link_volume[6]" valueReference="110" description="Displaced volume of link 6 (paper Table 1 corrected: its volumes are 10x too large)" causality="parameter" variability="fixed">
      <Real unit="m3" start="0.006"/>
    </ScalarVariable>
    <ScalarVariable name="link_volume[7]" valueReference="111" description="Displaced volume of link 7 (paper Table 1 corrected: its volumes are 10x too large)" causality="parameter" variability="fixed">
      <Real unit="m3" start="0.0127"/>
    </ScalarVariable>
    <ScalarVariable name="link_volume[8]" valueReference="112" description="Displaced volume of link 8 (paper Table 1 corrected: its volumes are 10x too large)" causality="parameter" variability="fixed">
      <Real unit="m3" start="0.006"/>
    </ScalarVariable>
    <ScalarVariable name="link_volume[9]" valueReference="113" description="Displaced volume of link 9 (paper Table 1 corrected: its volumes are 10x too large)" causality="parameter" variability="fixed">
      <Real unit="m3" start="0.0078"/>
    </ScalarVariable>
    <ScalarVariable name="rho" valueReference="114" description="Water density" causality="parameter" variability="fixed">
      <Real unit="kg/m3" start="1025.0"/>
    </ScalarVariable>
    <ScalarVariable name="gravity" valueReference="115" description="Acceleration of gravity (+z in NED)" causality="parameter" variability="fixed">
      <Real unit="m/s2" start="9.81"/>
    </ScalarVariable>
    <ScalarVariable name="radius" valueReference="116" description="Radius of every module (cylinder)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.085"/>
    </ScalarVariable>
    <ScalarVariable name="buoyancy_ratio" valueReference="117" description="Buoyancy over weight of every module: 1 = neutrally buoyant, 0 = no buoyancy" causality="parameter" variability="fixed">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="cg_below_cb" valueReference="118" description="Distance of each link&apos;s centre of gravity below its centre of buoyancy (link z axis)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.015"/>
    </ScalarVariable>
    <ScalarVariable name="added_mass_axial" valueReference="119" description="Axial added-mass coefficient alpha: A11 = alpha*rho*pi*r^2*L" causality="parameter" variability="fixed">
      <Real start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="added_mass_ca" valueReference="120" description="Transverse added-mass coefficient Ca of the cylinder (sway, heave, pitch, yaw)" causality="parameter" variability="fixed">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="drag_cross_cd" valueReference="121" description="Quadratic cross-flow drag coefficient Cd (force per metre 1/2 rho 2r Cd |v_perp| v_perp)" causality="parameter" variability="fixed">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="drag_cross_linear" valueReference="122" description="Linear cross-flow damping per metre of link" causality="parameter" variability="fixed">
      <Real unit="N.s/m2" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="skin_friction_cf" valueReference="123" description="Axial skin-friction coefficient on the wetted surface of every link" causality="parameter" variability="fixed">
      <Real start="0.004"/>
    </ScalarVariable>
    <ScalarVariable name="axial_form_cd" valueReference="124" description="Axial form-drag coefficient of the two end links" causality="parameter" variability="fixed">
      <Real start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="roll_damping_quadratic" valueReference="125" description="Quadratic roll damping k per metre of link: roll moment -k L |p| p on a link of length L" causality="parameter" variability="fixed">
      <Real unit="N.s2" start="0.008"/>
    </ScalarVariable>
    <ScalarVariable name="roll_damping_linear" valueReference="126" description="Linear roll damping d per metre of link: roll moment -d L p on a link of length L" causality="parameter" variability="fixed">
      <Real unit="N.s" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_max" valueReference="127" description="Saturation of every thruster force" causality="parameter" variability="fixed">
      <Real unit="N" start="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="thruster_time_constant" valueReference="128" description="First-order thruster lag time constant (0 = ideal thrusters)" causality="parameter" variability="fixed">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dt_internal" valueReference="129" description="Largest internal RK4 step; each communication step is split into equal sub-steps no longer than this" causality="parameter" variability="fixed">
      <Real unit="s" min="1e-7" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="energy_relative" valueReference="130" description="Energy of the motion relative to the water: 1/2 nu_r^T M nu_r (rigid body + added mass, nu_r the velocity relative to the current of the last step, or the initial current_ned) plus the same potential energy as energy; constant without dissipation and inputs in a constant current (energy is not: it uses absolute velocities)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="tau_q_max[1]" valueReference="131" description="Torque limit of the motor of joint 1: the applied torque saturates at +-tau_q_max" causality="parameter" variability="fixed">
      <Real unit="N.m" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_q_max[2]" valueReference="132" description="Torque limit of the motor of joint 2: the applied torque saturates at +-tau_q_max" causality="parameter" variability="fixed">
      <Real unit="N.m" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_q_max[3]" valueReference="133" description="Torque limit of the motor of joint 3: the applied torque saturates at +-tau_q_max" causality="parameter" variability="fixed">
      <Real unit="N.m" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_q_max[4]" valueReference="134" description="Torque limit of the motor of joint 4: the applied torque saturates at +-tau_q_max" causality="parameter" variability="fixed">
      <Real unit="N.m" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_q_max[5]" valueReference="135" description="Torque limit of the motor of joint 5: the applied torque saturates at +-tau_q_max" causality="parameter" variability="fixed">
      <Real unit="N.m" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_q_max[6]" valueReference="136" description="Torque limit of the motor of joint 6: the applied torque saturates at +-tau_q_max" causality="parameter" variability="fixed">
      <Real unit="N.m" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_q_max[7]" valueReference="137" description="Torque limit of the motor of joint 7: the applied torque saturates at +-tau_q_max" causality="parameter" variability="fixed">
      <Real unit="N.m" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_q_max[8]" valueReference="138" description="Torque limit of the motor of joint 8: the applied torque saturates at +-tau_q_max" causality="parameter" variability="fixed">
      <Real unit="N.m" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_measured[1]" valueReference="139" description="Measured x, base position north (NED): xi[1] of xi_latency ago + xi_bias[1] + a Gauss-Markov drift (xi_drift_std[1], xi_drift_time) + white noise of std xi_noise_std[1], rounded to xi_quantum[1], sampled every xi_sample_period[1] (0 = every step) and held (a dropped sample holds the last value); equal to xi[1] with the default (zero) sensor parameters" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="xi_measured[2]" valueReference="140" description="Measured y, base position east (NED): xi[2] of xi_latency ago + xi_bias[2] + a Gauss-Markov drift (xi_drift_std[2], xi_drift_time) + white noise of std xi_noise_std[2], rounded to xi_quantum[2], sampled every xi_sample_period[2] (0 = every step) and held (a dropped sample holds the last value); equal to xi[2] with the default (zero) sensor parameters" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="xi_measured[3]" valueReference="141" description="Measured z, base position down (NED): xi[3] of xi_latency ago + xi_bias[3] + a Gauss-Markov drift (xi_drift_std[3], xi_drift_time) + white noise of std xi_noise_std[3], rounded to xi_quantum[3], sampled every xi_sample_period[3] (0 = every step) and held (a dropped sample holds the last value); equal to xi[3] with the default (zero) sensor parameters" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="xi_measured[4]" valueReference="142" description="Measured phi, base roll (R = Rz(psi) Ry(theta) Rx(phi)): xi[4] of xi_latency ago + xi_bias[4] + a Gauss-Markov drift (xi_drift_std[4], xi_drift_time) + white noise of std xi_noise_std[4], rounded to xi_quantum[4], sampled every xi_sample_period[4] (0 = every step) and held (a dropped sample holds the last value); equal to xi[4] with the default (zero) sensor parameters" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="xi_measured[5]" valueReference="143" description="Measured theta, base pitch: xi[5] of xi_latency ago + xi_bias[5] + a Gauss-Markov drift (xi_drift_std[5], xi_drift_time) + white noise of std xi_noise_std[5], rounded to xi_quantum[5], sampled every xi_sample_period[5] (0 = every step) and held (a dropped sample holds the last value); equal to xi[5] with the default (zero) sensor parameters" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="xi_measured[6]" valueReference="144" description="Measured psi, base yaw, continuous (no +-pi jumps): xi[6] of xi_latency ago + xi_bias[6] + a Gauss-Markov drift (xi_drift_std[6], xi_drift_time) + white noise of std xi_noise_std[6], rounded to xi_quantum[6], sampled every xi_sample_period[6] (0 = every step) and held (a dropped sample holds the last value); equal to xi[6] with the default (zero) sensor parameters" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="xi_measured[7]" valueReference="145" description="Measured q1, joint 1 (z axis of link 1): xi[7] of xi_latency ago + xi_bias[7] + a Gauss-Markov drift (xi_drift_std[7], xi_drift_time) + white noise of std xi_noise_std[7], rounded to xi_quantum[7], sampled every xi_sample_period[7] (0 = every step) and held (a dropped sample holds the last value); equal to xi[7] with the default (zero) sensor parameters" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="xi_measured[8]" valueReference="146" description="Measured q2, joint 2 (y axis of link 2): xi[8] of xi_latency ago + xi_bias[8] + a Gauss-Markov drift (xi_drift_std[8], xi_drift_time) + white noise of std xi_noise_std[8], rounded to xi_quantum[8], sampled every xi_sample_period[8] (0 = every step) and held (a dropped sample holds the last value); equal to xi[8] with the default (zero) sensor parameters" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="xi_measured[9]" valueReference="147" description="Measured q3, joint 3 (z axis of link 3): xi[9] of xi_latency ago + xi_bias[9] + a Gauss-Markov drift (xi_drift_std[9], xi_drift_time) + white noise of std xi_noise_std[9], rounded to xi_quantum[9], sampled every xi_sample_period[9] (0 = every step) and held (a dropped sample holds the last value); equal to xi[9] with the default (zero) sensor parameters" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="xi_measured[10]" valueReference="148" description="Measured q4, joint 4 (y axis of link 4): xi[10] of xi_latency ago + xi_bias[10] + a Gauss-Markov drift (xi_drift_std[10], xi_drift_time) + white noise of std xi_noise_std[10], rounded to xi_quantum[10], sampled every xi_sample_period[10] (0 = every step) and held (a dropped sample holds the last value); equal to xi[10] with the default (zero) sensor parameters" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="xi_measured[11]" valueReference="149" description="Measured q5, joint 5 (z axis of link 5): xi[11] of xi_latency ago + xi_bias[11] + a Gauss-Markov drift (xi_drift_std[11], xi_drift_time) + white noise of std xi_noise_std[11], rounded to xi_quantum[11], sampled every xi_sample_period[11] (0 = every step) and held (a dropped sample holds the last value); equal to xi[11] with the default (zero) sensor parameters" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="xi_measured[12]" valueReference="150" description="Measured q6, joint 6 (y axis of link 6): xi[12] of xi_latency ago + xi_bias[12] + a Gauss-Markov drift (xi_drift_std[12], xi_drift_time) + white noise of std xi_noise_std[12], rounded to xi_quantum[12], sampled every xi_sample_period[12] (0 = every step) and held (a dropped sample holds the last value); equal to xi[12] with the default (zero) sensor parameters" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="xi_measured[13]" valueReference="151" description="Measured q7, joint 7 (z axis of link 7): xi[13] of xi_latency ago + xi_bias[13] + a Gauss-Markov drift (xi_drift_std[13], xi_drift_time) + white noise of std xi_noise_std[13], rounded to xi_quantum[13], sampled every xi_sample_period[13] (0 = every step) and held (a dropped sample holds the last value); equal to xi[13] with the default (zero) sensor parameters" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="xi_measured[14]" valueReference="152" description="Measured q8, joint 8 (y axis of link 8): xi[14] of xi_latency ago + xi_bias[14] + a Gauss-Markov drift (xi_drift_std[14], xi_drift_time) + white noise of std xi_noise_std[14], rounded to xi_quantum[14], sampled every xi_sample_period[14] (0 = every step) and held (a dropped sample holds the last value); equal to xi[14] with the default (zero) sensor parameters" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="xi_noise_std[1]" valueReference="153" description="Standard deviation of the white Gaussian noise on xi_measured[1] (x)" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_noise_std[2]" valueReference="154" description="Standard deviation of the white Gaussian noise on xi_measured[2] (y)" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_noise_std[3]" valueReference="155" description="Standard deviation of the white Gaussian noise on xi_measured[3] (z)" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_noise_std[4]" valueReference="156" description="Standard deviation of the white Gaussian noise on xi_measured[4] (phi)" causality="parameter" variability="fixed">
      <Real unit="rad" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_noise_std[5]" valueReference="157" description="Standard deviation of the white Gaussian noise on xi_measured[5] (theta)" causality="parameter" variability="fixed">
      <Real unit="rad" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_noise_std[6]" valueReference="158" description="Standard deviation of the white Gaussian noise on xi_measured[6] (psi)" causality="parameter" variability="fixed">
      <Real unit="rad" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_noise_std[7]" valueReference="159" description="Standard deviation of the white Gaussian noise on xi_measured[7] (q1)" causality="parameter" variability="fixed">
      <Real unit="rad" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_noise_std[8]" valueReference="160" description="Standard deviation of the white Gaussian noise on xi_measured[8] (q2)" causality="parameter" variability="fixed">
      <Real unit="rad" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_noise_std[9]" valueReference="161" description="Standard deviation of the white Gaussian noise on xi_measured[9] (q3)" causality="parameter" variability="fixed">
      <Real unit="rad" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_noise_std[10]" valueReference="162" description="Standard deviation of the white Gaussian noise on xi_measured[10] (q4)" causality="parameter" variability="fixed">
      <Real unit="rad" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_noise_std[11]" valueReference="163" description="Standard deviation of the white Gaussian noise on xi_measured[11] (q5)" causality="parameter" variability="fixed">
      <Real unit="rad" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_noise_std[12]" valueReference="164" description="Standard deviation of the white Gaussian noise on xi_measured[12] (q6)" causality="parameter" variability="fixed">
      <Real unit="rad" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_noise_std[13]" valueReference="165" description="Standard deviation of the white Gaussian noise on xi_measured[13] (q7)" causality="parameter" variability="fixed">
      <Real unit="rad" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_noise_std[14]" valueReference="166" description="Standard deviation of the white Gaussian noise on xi_measured[14] (q8)" causality="parameter" variability="fixed">
      <Real unit="rad" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_bias[1]" valueReference="167" description="Constant bias of xi_measured[1] (x)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_bias[2]" valueReference="168" description="Constant bias of xi_measured[2] (y)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_bias[3]" valueReference="169" description="Constant bias of xi_measured[3] (z)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_bias[4]" valueReference="170" description="Constant bias of xi_measured[4] (phi)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_bias[5]" valueReference="171" description="Constant bias of xi_measured[5] (theta)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_bias[6]" valueReference="172" description="Constant bias of xi_measured[6] (psi)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_bias[7]" valueReference="173" description="Constant bias of xi_measured[7] (q1)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_bias[8]" valueReference="174" description="Constant bias of xi_measured[8] (q2)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_bias[9]" valueReference="175" description="Constant bias of xi_measured[9] (q3)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_bias[10]" valueReference="176" description="Constant bias of xi_measured[10] (q4)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_bias[11]" valueReference="177" description="Constant bias of xi_measured[11] (q5)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_bias[12]" valueReference="178" description="Constant bias of xi_measured[12] (q6)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_bias[13]" valueReference="179" description="Constant bias of xi_measured[13] (q7)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_bias[14]" valueReference="180" description="Constant bias of xi_measured[14] (q8)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_quantum[1]" valueReference="181" description="Quantisation step of xi_measured[1] (x): the value is rounded to the nearest multiple; 0 = none" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_quantum[2]" valueReference="182" description="Quantisation step of xi_measured[2] (y): the value is rounded to the nearest multiple; 0 = none" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_quantum[3]" valueReference="183" description="Quantisation step of xi_measured[3] (z): the value is rounded to the nearest multiple; 0 = none" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_quantum[4]" valueReference="184" description="Quantisation step of xi_measured[4] (phi): the value is rounded to the nearest multiple; 0 = none" causality="parameter" variability="fixed">
      <Real unit="rad" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_quantum[5]" valueReference="185" description="Quantisation step of xi_measured[5] (theta): the value is rounded to the nearest multiple; 0 = none" causality="parameter" variability="fixed">
      <Real unit="rad" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_quantum[6]" valueReference="186" description="Quantisation step of xi_measured[6] (psi): the value is rounded to the nearest multiple; 0 = none" causality="parameter" variability="fixed">
      <Real unit="rad" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_quantum[7]" valueReference="187" description="Quantisation step of xi_measured[7] (q1): the value is rounded to the nearest multiple; 0 = none" causality="parameter" variability="fixed">
      <Real unit="rad" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_quantum[8]" valueReference="188" description="Quantisation step of xi_measured[8] (q2): the value is rounded to the nearest multiple; 0 = none" causality="parameter" variability="fixed">
      <Real unit="rad" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_quantum[9]" valueReference="189" description="Quantisation step of xi_measured[9] (q3): the value is rounded to the nearest multiple; 0 = none" causality="parameter" variability="fixed">
      <Real unit="rad" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_quantum[10]" valueReference="190" description="Quantisation step of xi_measured[10] (q4): the value is rounded to the nearest multiple; 0 = none" causality="parameter" variability="fixed">
      <Real unit="rad" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_quantum[11]" valueReference="191" description="Quantisation step of xi_measured[11] (q5): the value is rounded to the nearest multiple; 0 = none" causality="parameter" variability="fixed">
      <Real unit="rad" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_quantum[12]" valueReference="192" description="Quantisation step of xi_measured[12] (q6): the value is rounded to the nearest multiple; 0 = none" causality="parameter" variability="fixed">
      <Real unit="rad" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_quantum[13]" valueReference="193" description="Quantisation step of xi_measured[13] (q7): the value is rounded to the nearest multiple; 0 = none" causality="parameter" variability="fixed">
      <Real unit="rad" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_quantum[14]" valueReference="194" description="Quantisation step of xi_measured[14] (q8): the value is rounded to the nearest multiple; 0 = none" causality="parameter" variability="fixed">
      <Real unit="rad" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_dropout_probability" valueReference="195" description="Probability that a sample of xi_measured is dropped: every element then holds the last measured value (the initial sample is never dropped)" causality="parameter" variability="fixed">
      <Real min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="thruster_failure_time" valueReference="196" description="Time from which thruster thruster_failure_index delivers only thruster_failure_factor x its force (a step that contains it is split there)" causality="parameter" variability="fixed">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="thruster_failure_factor" valueReference="197" description="Fraction of its (saturated, lagged) force the failed thruster delivers: 0 = stuck at zero force, 0.5 = half; thrust_applied shows it, the controller is not told" causality="parameter" variability="fixed">
      <Real min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_sample_period[1]" valueReference="198" description="Sample period of xi_measured[1] (x): a sample at the first communication point at or after each start time + j x period, held until the next; 0 = every step" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_sample_period[2]" valueReference="199" description="Sample period of xi_measured[2] (y): a sample at the first communication point at or after each start time + j x period, held until the next; 0 = every step" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_sample_period[3]" valueReference="200" description="Sample period of xi_measured[3] (z): a sample at the first communication point at or after each start time + j x period, held until the next; 0 = every step" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_sample_period[4]" valueReference="201" description="Sample period of xi_measured[4] (phi): a sample at the first communication point at or after each start time + j x period, held until the next; 0 = every step" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_sample_period[5]" valueReference="202" description="Sample period of xi_measured[5] (theta): a sample at the first communication point at or after each start time + j x period, held until the next; 0 = every step" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_sample_period[6]" valueReference="203" description="Sample period of xi_measured[6] (psi): a sample at the first communication point at or after each start time + j x period, held until the next; 0 = every step" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_sample_period[7]" valueReference="204" description="Sample period of xi_measured[7] (q1): a sample at the first communication point at or after each start time + j x period, held until the next; 0 = every step" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_sample_period[8]" valueReference="205" description="Sample period of xi_measured[8] (q2): a sample at the first communication point at or after each start time + j x period, held until the next; 0 = every step" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_sample_period[9]" valueReference="206" description="Sample period of xi_measured[9] (q3): a sample at the first communication point at or after each start time + j x period, held until the next; 0 = every step" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_sample_period[10]" valueReference="207" description="Sample period of xi_measured[10] (q4): a sample at the first communication point at or after each start time + j x period, held until the next; 0 = every step" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_sample_period[11]" valueReference="208" description="Sample period of xi_measured[11] (q5): a sample at the first communication point at or after each start time + j x period, held until the next; 0 = every step" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_sample_period[12]" valueReference="209" description="Sample period of xi_measured[12] (q6): a sample at the first communication point at or after each start time + j x period, held until the next; 0 = every step" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_sample_period[13]" valueReference="210" description="Sample period of xi_measured[13] (q7): a sample at the first communication point at or after each start time + j x period, held until the next; 0 = every step" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_sample_period[14]" valueReference="211" description="Sample period of xi_measured[14] (q8): a sample at the first communication point at or after each start time + j x period, held until the next; 0 = every step" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_latency" valueReference="212" description="Latency of xi_measured: the reading reported is of xi at the latest communication point at or before xi_latency ago (at most 255 steps)" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_drift_std[1]" valueReference="213" description="Stationary standard deviation of the first-order Gauss-Markov drift on xi_measured[1] (x); 0 = none" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_drift_std[2]" valueReference="214" description="Stationary standard deviation of the first-order Gauss-Markov drift on xi_measured[2] (y); 0 = none" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_drift_std[3]" valueReference="215" description="Stationary standard deviation of the first-order Gauss-Markov drift on xi_measured[3] (z); 0 = none" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_drift_std[4]" valueReference="216" description="Stationary standard deviation of the first-order Gauss-Markov drift on xi_measured[4] (phi); 0 = none" causality="parameter" variability="fixed">
      <Real unit="rad" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_drift_std[5]" valueReference="217" description="Stationary standard deviation of the first-order Gauss-Markov drift on xi_measured[5] (theta); 0 = none" causality="parameter" variability="fixed">
      <Real unit="rad" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_drift_std[6]" valueReference="218" description="Stationary standard deviation of the first-order Gauss-Markov drift on xi_measured[6] (psi); 0 = none" causality="parameter" variability="fixed">
      <Real unit="rad" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_drift_std[7]" valueReference="219" description="Stationary standard deviation of the first-order Gauss-Markov drift on xi_measured[7] (q1); 0 = none" causality="parameter" variability="fixed">
      <Real unit="rad" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_drift_std[8]" valueReference="220" description="Stationary standard deviation of the first-order Gauss-Markov drift on xi_measured[8] (q2); 0 = none" causality="parameter" variability="fixed">
      <Real unit="rad" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_drift_std[9]" valueReference="221" description="Stationary standard deviation of the first-order Gauss-Markov drift on xi_measured[9] (q3); 0 = none" causality="parameter" variability="fixed">
      <Real unit="rad" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_drift_std[10]" valueReference="222" description="Stationary standard deviation of the first-order Gauss-Markov drift on xi_measured[10] (q4); 0 = none" causality="parameter" variability="fixed">
      <Real unit="rad" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_drift_std[11]" valueReference="223" description="Stationary standard deviation of the first-order Gauss-Markov drift on xi_measured[11] (q5); 0 = none" causality="parameter" variability="fixed">
      <Real unit="rad" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_drift_std[12]" valueReference="224" description="Stationary standard deviation of the first-order Gauss-Markov drift on xi_measured[12] (q6); 0 = none" causality="parameter" variability="fixed">
      <Real unit="rad" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_drift_std[13]" valueReference="225" description="Stationary standard deviation of the first-order Gauss-Markov drift on xi_measured[13] (q7); 0 = none" causality="parameter" variability="fixed">
      <Real unit="rad" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_drift_std[14]" valueReference="226" description="Stationary standard deviation of the first-order Gauss-Markov drift on xi_measured[14] (q8); 0 = none" causality="parameter" variability="fixed">
      <Real unit="rad" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi_drift_time" valueReference="227" description="Correlation time of the Gauss-Markov drift of xi_measured (&gt; 0 when an xi_drift_std is not 0)" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="quadrature_points" valueReference="0" description="Gauss-Legendre points per link for the cross-flow drag integral" causality="parameter" variability="fixed">
      <Integer min="1" max="8" start="4"/>
    </ScalarVariable>
    <ScalarVariable name="noise_seed" valueReference="1" description="Seed of the sensor-noise generator (SplitMix64 started at the seed&apos;s 32 bits): the same seed gives the same xi_measured sequence" causality="parameter" variability="fixed">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="thruster_failure_index" valueReference="2" description="Thruster that fails at thruster_failure_time (1..7, the order of tau_thr); 0 = none" causality="parameter" variability="fixed">
      <Integer min="0" max="7" start="0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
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
      <Unknown index="131"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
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
      <Unknown index="131"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
