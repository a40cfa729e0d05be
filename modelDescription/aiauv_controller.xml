<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="aiauv_controller" guid="{e327c867-42a3-83bf-bf7f-44ad26419903}" description="Trajectory-tracking controller of the Eelume-class AIAUV: inverse-kinematics reference, third-order sliding-mode observer, adaptive super-twisting control and thruster allocation (Borlaug, Pettersen, Gravdahl)" author="AIAUV co-simulation team" version="0.1.0" copyright="AIAUV co-simulation team" license="MIT OR Apache-2.0" generationTool="fmi2-export 0.1.0 (Rust)" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="aiauv_controller" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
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
    <Unit name="1/s2">
      <BaseUnit s="-2"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logController" description="Controller messages (parameters, singular configurations, saturation, faults)"/>
    <Category name="logStatusWarning" description="Messages of calls that return fmi2Warning (always delivered)"/>
    <Category name="logStatusDiscard" description="Messages of calls that return fmi2Discard (always delivered)"/>
    <Category name="logStatusError" description="Messages of calls that return fmi2Error (always delivered)"/>
    <Category name="logStatusFatal" description="Messages of calls that return fmi2Fatal (always delivered)"/>
    <Category name="logFmiCalls" description="Every FMI function call with its scalar arguments"/>
    <Category name="logAll" description="All messages of every category"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="20.0" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="xi[1]" valueReference="0" description="Measured configuration x (connect from the plant&apos;s xi[1])" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi[2]" valueReference="1" description="Measured configuration y (connect from the plant&apos;s xi[2])" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi[3]" valueReference="2" description="Measured configuration z (connect from the plant&apos;s xi[3])" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi[4]" valueReference="3" description="Measured configuration phi (connect from the plant&apos;s xi[4])" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi[5]" valueReference="4" description="Measured configuration theta (connect from the plant&apos;s xi[5])" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi[6]" valueReference="5" description="Measured configuration psi (connect from the plant&apos;s xi[6])" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xi[7]" valueReference="6" description="Measured configuration q1 (connect from the plant&apos;s xi[7])" causality="input" variability="continuous">
      <Real unit="rad" start="0.35"/>
    </ScalarVariable>
    <ScalarVariable name="xi[8]" valueReference="7" description="Measured configuration q2 (connect from the plant&apos;s xi[8])" causality="input" variability="continuous">
      <Real unit="rad" start="-0.25"/>
    </ScalarVariable>
    <ScalarVariable name="xi[9]" valueReference="8" description="Measured configuration q3 (connect from the plant&apos;s xi[9])" causality="input" variability="continuous">
      <Real unit="rad" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="xi[10]" valueReference="9" description="Measured configuration q4 (connect from the plant&apos;s xi[10])" causality="input" variability="continuous">
      <Real unit="rad" start="0.25"/>
    </ScalarVariable>
    <ScalarVariable name="xi[11]" valueReference="10" description="Measured configuration q5 (connect from the plant&apos;s xi[11])" causality="input" variability="continuous">
      <Real unit="rad" start="-0.3"/>
    </ScalarVariable>
    <ScalarVariable name="xi[12]" valueReference="11" description="Measured configuration q6 (connect from the plant&apos;s xi[12])" causality="input" variability="continuous">
      <Real unit="rad" start="-0.2"/>
    </ScalarVariable>
    <ScalarVariable name="xi[13]" valueReference="12" description="Measured configuration q7 (connect from the plant&apos;s xi[13])" causality="input" variability="continuous">
      <Real unit="rad" start="0.25"/>
    </ScalarVariable>
    <ScalarVariable name="xi[14]" valueReference="13" description="Measured configuration q8 (connect from the plant&apos;s xi[14])" causality="input" variability="continuous">
      <Real unit="rad" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="ee_setpoint_position[1]" valueReference="14" description="End-effector set-point position, north (NED)" causality="input" variability="continuous">
      <Real unit="m" start="2.826711"/>
    </ScalarVariable>
    <ScalarVariable name="ee_setpoint_position[2]" valueReference="15" description="End-effector set-point position, east (NED)" causality="input" variability="continuous">
      <Real unit="m" start="1.072058"/>
    </ScalarVariable>
    <ScalarVariable name="ee_setpoint_position[3]" valueReference="16" description="End-effector set-point position, down (NED)" causality="input" variability="continuous">
      <Real unit="m" start="0.399203"/>
    </ScalarVariable>
    <ScalarVariable name="ee_setpoint_euler[1]" valueReference="17" description="End-effector set-point orientation, roll phi (R = Rz(psi) Ry(theta) Rx(phi), to NED)" causality="input" variability="continuous">
      <Real unit="rad" start="-0.072836"/>
    </ScalarVariable>
    <ScalarVariable name="ee_setpoint_euler[2]" valueReference="18" description="End-effector set-point orientation, pitch theta (R = Rz(psi) Ry(theta) Rx(phi), to NED)" causality="input" variability="continuous">
      <Real unit="rad" start="-0.037298"/>
    </ScalarVariable>
    <ScalarVariable name="ee_setpoint_euler[3]" valueReference="19" description="End-effector set-point orientation, yaw psi (R = Rz(psi) Ry(theta) Rx(phi), to NED)" causality="input" variability="continuous">
      <Real unit="rad" start="0.685034"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_measured[1]" valueReference="20" description="Force thruster 1: link 3, +z (down) applied over the last communication step, as the plant reports it (connect from the plant&apos;s thrust_applied[1]; used when observer_force_source = 1)" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_measured[2]" valueReference="21" description="Force thruster 2: link 3, +y (starboard) applied over the last communication step, as the plant reports it (connect from the plant&apos;s thrust_applied[2]; used when observer_force_source = 1)" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_measured[3]" valueReference="22" description="Force thruster 3: link 5, +x (forward), port applied over the last communication step, as the plant reports it (connect from the plant&apos;s thrust_applied[3]; used when observer_force_source = 1)" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_measured[4]" valueReference="23" description="Force thruster 4: link 5, +x (forward), starboard applied over the last communication step, as the plant reports it (connect from the plant&apos;s thrust_applied[4]; used when observer_force_source = 1)" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_measured[5]" valueReference="24" description="Force thruster 5: link 5, +z (down) applied over the last communication step, as the plant reports it (connect from the plant&apos;s thrust_applied[5]; used when observer_force_source = 1)" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_measured[6]" valueReference="25" description="Force thruster 6: link 7, +y (starboard) applied over the last communication step, as the plant reports it (connect from the plant&apos;s thrust_applied[6]; used when observer_force_source = 1)" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_measured[7]" valueReference="26" description="Force thruster 7: link 7, +z (down) applied over the last communication step, as the plant reports it (connect from the plant&apos;s thrust_applied[7]; used when observer_force_source = 1)" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_q_measured[1]" valueReference="27" description="Torque of joint 1 motor applied over the last communication step (connect from the plant&apos;s tau_q_applied[1]; used when observer_force_source = 1)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_q_measured[2]" valueReference="28" description="Torque of joint 2 motor applied over the last communication step (connect from the plant&apos;s tau_q_applied[2]; used when observer_force_source = 1)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_q_measured[3]" valueReference="29" description="Torque of joint 3 motor applied over the last communication step (connect from the plant&apos;s tau_q_applied[3]; used when observer_force_source = 1)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_q_measured[4]" valueReference="30" description="Torque of joint 4 motor applied over the last communication step (connect from the plant&apos;s tau_q_applied[4]; used when observer_force_source = 1)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_q_measured[5]" valueReference="31" description="Torque of joint 5 motor applied over the last communication step (connect from the plant&apos;s tau_q_applied[5]; used when observer_force_source = 1)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_q_measured[6]" valueReference="32" description="Torque of joint 6 motor applied over the last communication step (connect from the plant&apos;s tau_q_applied[6]; used when observer_force_source = 1)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_q_measured[7]" valueReference="33" description="Torque of joint 7 motor applied over the last communication step (connect from the plant&apos;s tau_q_applied[7]; used when observer_force_source = 1)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_q_measured[8]" valueReference="34" description="Torque of joint 8 motor applied over the last communication step (connect from the plant&apos;s tau_q_applied[8]; used when observer_force_source = 1)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_thr[1]" valueReference="35" description="Commanded force of thruster 1: link 3, +z (down), within +-thrust_max (connect to the plant&apos;s tau_thr[1])" causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tau_thr[2]" valueReference="36" description="Commanded force of thruster 2: link 3, +y (starboard), within +-thrust_max (connect to the plant&apos;s tau_thr[2])" causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tau_thr[3]" valueReference="37" description="Commanded force of thruster 3: link 5, +x (forward), port, within +-thrust_max (connect to the plant&apos;s tau_thr[3])" causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tau_thr[4]" valueReference="38" description="Commanded force of thruster 4: link 5, +x (forward), starboard, within +-thrust_max (connect to the plant&apos;s tau_thr[4])" causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tau_thr[5]" valueReference="39" description="Commanded force of thruster 5: link 5, +z (down), within +-thrust_max (connect to the plant&apos;s tau_thr[5])" causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tau_thr[6]" valueReference="40" description="Commanded force of thruster 6: link 7, +y (starboard), within +-thrust_max (connect to the plant&apos;s tau_thr[6])" causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tau_thr[7]" valueReference="41" description="Commanded force of thruster 7: link 7, +z (down), within +-thrust_max (connect to the plant&apos;s tau_thr[7])" causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tau_q[1]" valueReference="42" description="Commanded torque of joint 1 motor, cancelling the thrusters&apos; joint torques, within +-tau_q_max[1] (connect to the plant&apos;s tau_q[1])" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_q[2]" valueReference="43" description="Commanded torque of joint 2 motor, cancelling the thrusters&apos; joint torques, within +-tau_q_max[2] (connect to the plant&apos;s tau_q[2])" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_q[3]" valueReference="44" description="Commanded torque of joint 3 motor, cancelling the thrusters&apos; joint torques, within +-tau_q_max[3] (connect to the plant&apos;s tau_q[3])" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_q[4]" valueReference="45" description="Commanded torque of joint 4 motor, cancelling the thrusters&apos; joint torques, within +-tau_q_max[4] (connect to the plant&apos;s tau_q[4])" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_q[5]" valueReference="46" description="Commanded torque of joint 5 motor, cancelling the thrusters&apos; joint torques, within +-tau_q_max[5] (connect to the plant&apos;s tau_q[5])" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_q[6]" valueReference="47" description="Commanded torque of joint 6 motor, cancelling the thrusters&apos; joint torques, within +-tau_q_max[6] (connect to the plant&apos;s tau_q[6])" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_q[7]" valueReference="48" description="Commanded torque of joint 7 motor, cancelling the thrusters&apos; joint torques, within +-tau_q_max[7] (connect to the plant&apos;s tau_q[7])" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_q[8]" valueReference="49" description="Commanded torque of joint 8 motor, cancelling the thrusters&apos; joint torques, within +-tau_q_max[8] (connect to the plant&apos;s tau_q[8])" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="xi_d[1]" valueReference="50" description="Reference configuration x1_d = xi_d (CLIK), x" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="xi_d[2]" valueReference="51" description="Reference configuration x1_d = xi_d (CLIK), y" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="xi_d[3]" valueReference="52" description="Reference configuration x1_d = xi_d (CLIK), z" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="xi_d[4]" valueReference="53" description="Reference configuration x1_d = xi_d (CLIK), phi" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="xi_d[5]" valueReference="54" description="Reference configuration x1_d = xi_d (CLIK), theta" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="xi_d[6]" valueReference="55" description="Reference configuration x1_d = xi_d (CLIK), psi" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="xi_d[7]" valueReference="56" description="Reference configuration x1_d = xi_d (CLIK), q1" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="xi_d[8]" valueReference="57" description="Reference configuration x1_d = xi_d (CLIK), q2" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="xi_d[9]" valueReference="58" description="Reference configuration x1_d = xi_d (CLIK), q3" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="xi_d[10]" valueReference="59" description="Reference configuration x1_d = xi_d (CLIK), q4" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="xi_d[11]" valueReference="60" description="Reference configuration x1_d = xi_d (CLIK), q5" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="xi_d[12]" valueReference="61" description="Reference configuration x1_d = xi_d (CLIK), q6" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="xi_d[13]" valueReference="62" description="Reference configuration x1_d = xi_d (CLIK), q7" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="xi_d[14]" valueReference="63" description="Reference configuration x1_d = xi_d (CLIK), q8" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_d[1]" valueReference="64" description="Reference body-fixed velocity zeta_d (eq 6), x" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_d[2]" valueReference="65" description="Reference body-fixed velocity zeta_d (eq 6), y" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_d[3]" valueReference="66" description="Reference body-fixed velocity zeta_d (eq 6), z" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_d[4]" valueReference="67" description="Reference body-fixed velocity zeta_d (eq 6), phi" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_d[5]" valueReference="68" description="Reference body-fixed velocity zeta_d (eq 6), theta" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_d[6]" valueReference="69" description="Reference body-fixed velocity zeta_d (eq 6), psi" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_d[7]" valueReference="70" description="Reference body-fixed velocity zeta_d (eq 6), q1" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_d[8]" valueReference="71" description="Reference body-fixed velocity zeta_d (eq 6), q2" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_d[9]" valueReference="72" description="Reference body-fixed velocity zeta_d (eq 6), q3" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_d[10]" valueReference="73" description="Reference body-fixed velocity zeta_d (eq 6), q4" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_d[11]" valueReference="74" description="Reference body-fixed velocity zeta_d (eq 6), q5" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_d[12]" valueReference="75" description="Reference body-fixed velocity zeta_d (eq 6), q6" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_d[13]" valueReference="76" description="Reference body-fixed velocity zeta_d (eq 6), q7" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_d[14]" valueReference="77" description="Reference body-fixed velocity zeta_d (eq 6), q8" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="x1_hat[1]" valueReference="78" description="Observer estimate of x1 = xi (eq 10), x" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="x1_hat[2]" valueReference="79" description="Observer estimate of x1 = xi (eq 10), y" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="x1_hat[3]" valueReference="80" description="Observer estimate of x1 = xi (eq 10), z" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="x1_hat[4]" valueReference="81" description="Observer estimate of x1 = xi (eq 10), phi" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="x1_hat[5]" valueReference="82" description="Observer estimate of x1 = xi (eq 10), theta" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="x1_hat[6]" valueReference="83" description="Observer estimate of x1 = xi (eq 10), psi" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="x1_hat[7]" valueReference="84" description="Observer estimate of x1 = xi (eq 10), q1" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="x1_hat[8]" valueReference="85" description="Observer estimate of x1 = xi (eq 10), q2" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="x1_hat[9]" valueReference="86" description="Observer estimate of x1 = xi (eq 10), q3" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="x1_hat[10]" valueReference="87" description="Observer estimate of x1 = xi (eq 10), q4" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="x1_hat[11]" valueReference="88" description="Observer estimate of x1 = xi (eq 10), q5" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="x1_hat[12]" valueReference="89" description="Observer estimate of x1 = xi (eq 10), q6" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="x1_hat[13]" valueReference="90" description="Observer estimate of x1 = xi (eq 10), q7" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="x1_hat[14]" valueReference="91" description="Observer estimate of x1 = xi (eq 10), q8" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="x2_hat[1]" valueReference="92" description="Observer estimate of x2 = J(eta2) zeta (eq 10), x" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="x2_hat[2]" valueReference="93" description="Observer estimate of x2 = J(eta2) zeta (eq 10), y" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="x2_hat[3]" valueReference="94" description="Observer estimate of x2 = J(eta2) zeta (eq 10), z" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="x2_hat[4]" valueReference="95" description="Observer estimate of x2 = J(eta2) zeta (eq 10), phi" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="x2_hat[5]" valueReference="96" description="Observer estimate of x2 = J(eta2) zeta (eq 10), theta" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="x2_hat[6]" valueReference="97" description="Observer estimate of x2 = J(eta2) zeta (eq 10), psi" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="x2_hat[7]" valueReference="98" description="Observer estimate of x2 = J(eta2) zeta (eq 10), q1" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="x2_hat[8]" valueReference="99" description="Observer estimate of x2 = J(eta2) zeta (eq 10), q2" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="x2_hat[9]" valueReference="100" description="Observer estimate of x2 = J(eta2) zeta (eq 10), q3" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="x2_hat[10]" valueReference="101" description="Observer estimate of x2 = J(eta2) zeta (eq 10), q4" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="x2_hat[11]" valueReference="102" description="Observer estimate of x2 = J(eta2) zeta (eq 10), q5" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="x2_hat[12]" valueReference="103" description="Observer estimate of x2 = J(eta2) zeta (eq 10), q6" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="x2_hat[13]" valueReference="104" description="Observer estimate of x2 = J(eta2) zeta (eq 10), q7" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="x2_hat[14]" valueReference="105" description="Observer estimate of x2 = J(eta2) zeta (eq 10), q8" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="x3_hat[1]" valueReference="106" description="Observer estimate of the unknown acceleration F (eq 12), x" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="x3_hat[2]" valueReference="107" description="Observer estimate of the unknown acceleration F (eq 12), y" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="x3_hat[3]" valueReference="108" description="Observer estimate of the unknown acceleration F (eq 12), z" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="x3_hat[4]" valueReference="109" description="Observer estimate of the unknown acceleration F (eq 12), phi" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="x3_hat[5]" valueReference="110" description="Observer estimate of the unknown acceleration F (eq 12), theta" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="x3_hat[6]" valueReference="111" description="Observer estimate of the unknown acceleration F (eq 12), psi" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="x3_hat[7]" valueReference="112" description="Observer estimate of the unknown acceleration F (eq 12), q1" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="x3_hat[8]" valueReference="113" description="Observer estimate of the unknown acceleration F (eq 12), q2" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="x3_hat[9]" valueReference="114" description="Observer estimate of the unknown acceleration F (eq 12), q3" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="x3_hat[10]" valueReference="115" description="Observer estimate of the unknown acceleration F (eq 12), q4" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="x3_hat[11]" valueReference="116" description="Observer estimate of the unknown acceleration F (eq 12), q5" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="x3_hat[12]" valueReference="117" description="Observer estimate of the unknown acceleration F (eq 12), q6" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="x3_hat[13]" valueReference="118" description="Observer estimate of the unknown acceleration F (eq 12), q7" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="x3_hat[14]" valueReference="119" description="Observer estimate of the unknown acceleration F (eq 12), q8" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="sigma[1]" valueReference="120" description="Sliding variable sigma_hat = (x1_hat - x1_d) + (x2_hat - x2_d) (eq 15; the rate part counts with 1 s), x" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="sigma[2]" valueReference="121" description="Sliding variable sigma_hat = (x1_hat - x1_d) + (x2_hat - x2_d) (eq 15; the rate part counts with 1 s), y" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="sigma[3]" valueReference="122" description="Sliding variable sigma_hat = (x1_hat - x1_d) + (x2_hat - x2_d) (eq 15; the rate part counts with 1 s), z" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="sigma[4]" valueReference="123" description="Sliding variable sigma_hat = (x1_hat - x1_d) + (x2_hat - x2_d) (eq 15; the rate part counts with 1 s), phi" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="sigma[5]" valueReference="124" description="Sliding variable sigma_hat = (x1_hat - x1_d) + (x2_hat - x2_d) (eq 15; the rate part counts with 1 s), theta" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="sigma[6]" valueReference="125" description="Sliding variable sigma_hat = (x1_hat - x1_d) + (x2_hat - x2_d) (eq 15; the rate part counts with 1 s), psi" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="sigma[7]" valueReference="126" description="Sliding variable sigma_hat = (x1_hat - x1_d) + (x2_hat - x2_d) (eq 15; the rate part counts with 1 s), q1" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="sigma[8]" valueReference="127" description="Sliding variable sigma_hat = (x1_hat - x1_d) + (x2_hat - x2_d) (eq 15; the rate part counts with 1 s), q2" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="sigma[9]" valueReference="128" description="Sliding variable sigma_hat = (x1_hat - x1_d) + (x2_hat - x2_d) (eq 15; the rate part counts with 1 s), q3" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="sigma[10]" valueReference="129" description="Sliding variable sigma_hat = (x1_hat - x1_d) + (x2_hat - x2_d) (eq 15; the rate part counts with 1 s), q4" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="sigma[11]" valueReference="130" description="Sliding variable sigma_hat = (x1_hat - x1_d) + (x2_hat - x2_d) (eq 15; the rate part counts with 1 s), q5" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="sigma[12]" valueReference="131" description="Sliding variable sigma_hat = (x1_hat - x1_d) + (x2_hat - x2_d) (eq 15; the rate part counts with 1 s), q6" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="sigma[13]" valueReference="132" description="Sliding variable sigma_hat = (x1_hat - x1_d) + (x2_hat - x2_d) (eq 15; the rate part counts with 1 s), q7" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="sigma[14]" valueReference="133" description="Sliding variable sigma_hat = (x1_hat - x1_d) + (x2_hat - x2_d) (eq 15; the rate part counts with 1 s), q8" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="alpha[1]" valueReference="134" description="Adaptive super-twisting gain alpha (eq 17-19), x" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="alpha[2]" valueReference="135" description="Adaptive super-twisting gain alpha (eq 17-19), y" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="alpha[3]" valueReference="136" description="Adaptive super-twisting gain alpha (eq 17-19), z" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="alpha[4]" valueReference="137" description="Adaptive super-twisting gain alpha (eq 17-19), phi" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="alpha[5]" valueReference="138" description="Adaptive super-twisting gain alpha (eq 17-19), theta" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="alpha[6]" valueReference="139" description="Adaptive super-twisting gain alpha (eq 17-19), psi" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="alpha[7]" valueReference="140" description="Adaptive super-twisting gain alpha (eq 17-19), q1" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="alpha[8]" valueReference="141" description="Adaptive super-twisting gain alpha (eq 17-19), q2" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="alpha[9]" valueReference="142" description="Adaptive super-twisting gain alpha (eq 17-19), q3" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="alpha[10]" valueReference="143" description="Adaptive super-twisting gain alpha (eq 17-19), q4" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="alpha[11]" valueReference="144" description="Adaptive super-twisting gain alpha (eq 17-19), q5" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="alpha[12]" valueReference="145" description="Adaptive super-twisting gain alpha (eq 17-19), q6" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="alpha[13]" valueReference="146" description="Adaptive super-twisting gain alpha (eq 17-19), q7" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="alpha[14]" valueReference="147" description="Adaptive super-twisting gain alpha (eq 17-19), q8" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="ee_error[1]" valueReference="148" description="Set-point minus measured end-effector pose (from xi and the controller&apos;s model), north (NED)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ee_error[2]" valueReference="149" description="Set-point minus measured end-effector pose (from xi and the controller&apos;s model), east (NED)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ee_error[3]" valueReference="150" description="Set-point minus measured end-effector pose (from xi and the controller&apos;s model), down (NED)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ee_error[4]" valueReference="151" description="Set-point minus measured end-effector pose (from xi and the controller&apos;s model), rotation vector about north (NED)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="ee_error[5]" valueReference="152" description="Set-point minus measured end-effector pose (from xi and the controller&apos;s model), rotation vector about east (NED)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="ee_error[6]" valueReference="153" description="Set-point minus measured end-effector pose (from xi and the controller&apos;s model), rotation vector about down (NED)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="L[1]" valueReference="154" description="Observer gain L: k1 = 6 L^(1/3), k2 = 11 L^(1/2), k3 = 6 L (eq 11; paper: 6), channel 1 (x)" causality="parameter" variability="fixed">
      <Real start="6.0"/>
    </ScalarVariable>
    <ScalarVariable name="L[2]" valueReference="155" description="Observer gain L: k1 = 6 L^(1/3), k2 = 11 L^(1/2), k3 = 6 L (eq 11; paper: 6), channel 2 (y)" causality="parameter" variability="fixed">
      <Real start="6.0"/>
    </ScalarVariable>
    <ScalarVariable name="L[3]" valueReference="156" description="Observer gain L: k1 = 6 L^(1/3), k2 = 11 L^(1/2), k3 = 6 L (eq 11; paper: 6), channel 3 (z)" causality="parameter" variability="fixed">
      <Real start="6.0"/>
    </ScalarVariable>
    <ScalarVariable name="L[4]" valueReference="157" description="Observer gain L: k1 = 6 L^(1/3), k2 = 11 L^(1/2), k3 = 6 L (eq 11; paper: 6), channel 4 (phi)" causality="parameter" variability="fixed">
      <Real start="6.0"/>
    </ScalarVariable>
    <ScalarVariable name="L[5]" valueReference="158" description="Observer gain L: k1 = 6 L^(1/3), k2 = 11 L^(1/2), k3 = 6 L (eq 11; paper: 6), channel 5 (theta)" causality="parameter" variability="fixed">
      <Real start="6.0"/>
    </ScalarVariable>
    <ScalarVariable name="L[6]" valueReference="159" description="Observer gain L: k1 = 6 L^(1/3), k2 = 11 L^(1/2), k3 = 6 L (eq 11; paper: 6), channel 6 (psi)" causality="parameter" variability="fixed">
      <Real start="6.0"/>
    </ScalarVariable>
    <ScalarVariable name="L[7]" valueReference="160" description="Observer gain L: k1 = 6 L^(1/3), k2 = 11 L^(1/2), k3 = 6 L (eq 11; paper: 6), channel 7 (q1)" causality="parameter" variability="fixed">
      <Real start="6.0"/>
    </ScalarVariable>
    <ScalarVariable name="L[8]" valueReference="161" description="Observer gain L: k1 = 6 L^(1/3), k2 = 11 L^(1/2), k3 = 6 L (eq 11; paper: 6), channel 8 (q2)" causality="parameter" variability="fixed">
      <Real start="6.0"/>
    </ScalarVariable>
    <ScalarVariable name="L[9]" valueReference="162" description="Observer gain L: k1 = 6 L^(1/3), k2 = 11 L^(1/2), k3 = 6 L (eq 11; paper: 6), channel 9 (q3)" causality="parameter" variability="fixed">
      <Real start="6.0"/>
    </ScalarVariable>
    <ScalarVariable name="L[10]" valueReference="163" description="Observer gain L: k1 = 6 L^(1/3), k2 = 11 L^(1/2), k3 = 6 L (eq 11; paper: 6), channel 10 (q4)" causality="parameter" variability="fixed">
      <Real start="6.0"/>
    </ScalarVariable>
    <ScalarVariable name="L[11]" valueReference="164" description="Observer gain L: k1 = 6 L^(1/3), k2 = 11 L^(1/2), k3 = 6 L (eq 11; paper: 6), channel 11 (q5)" causality="parameter" variability="fixed">
      <Real start="6.0"/>
    </ScalarVariable>
    <ScalarVariable name="L[12]" valueReference="165" description="Observer gain L: k1 = 6 L^(1/3), k2 = 11 L^(1/2), k3 = 6 L (eq 11; paper: 6), channel 12 (q6)" causality="parameter" variability="fixed">
      <Real start="6.0"/>
    </ScalarVariable>
    <ScalarVariable name="L[13]" valueReference="166" description="Observer gain L: k1 = 6 L^(1/3), k2 = 11 L^(1/2), k3 = 6 L (eq 11; paper: 6), channel 13 (q7)" causality="parameter" variability="fixed">
      <Real start="6.0"/>
    </ScalarVariable>
    <ScalarVariable name="L[14]" valueReference="167" description="Observer gain L: k1 = 6 L^(1/3), k2 = 11 L^(1/2), k3 = 6 L (eq 11; paper: 6), channel 14 (q8)" causality="parameter" variability="fixed">
      <Real start="6.0"/>
    </ScalarVariable>
    <ScalarVariable name="epsilon[1]" valueReference="168" description="STA epsilon of beta (eq 18; paper: 1e-4), channel 1 (x)" causality="parameter" variability="fixed">
      <Real start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="epsilon[2]" valueReference="169" description="STA epsilon of beta (eq 18; paper: 1e-4), channel 2 (y)" causality="parameter" variability="fixed">
      <Real start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="epsilon[3]" valueReference="170" description="STA epsilon of beta (eq 18; paper: 1e-4), channel 3 (z)" causality="parameter" variability="fixed">
      <Real start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="epsilon[4]" valueReference="171" description="STA epsilon of beta (eq 18; paper: 1e-4), channel 4 (phi)" causality="parameter" variability="fixed">
      <Real start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="epsilon[5]" valueReference="172" description="STA epsilon of beta (eq 18; paper: 1e-4), channel 5 (theta)" causality="parameter" variability="fixed">
      <Real start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="epsilon[6]" valueReference="173" description="STA epsilon of beta (eq 18; paper: 1e-4), channel 6 (psi)" causality="parameter" variability="fixed">
      <Real start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="epsilon[7]" valueReference="174" description="STA epsilon of beta (eq 18; paper: 1e-4), channel 7 (q1)" causality="parameter" variability="fixed">
      <Real start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="epsilon[8]" valueReference="175" description="STA epsilon of beta (eq 18; paper: 1e-4), channel 8 (q2)" causality="parameter" variability="fixed">
      <Real start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="epsilon[9]" valueReference="176" description="STA epsilon of beta (eq 18; paper: 1e-4), channel 9 (q3)" causality="parameter" variability="fixed">
      <Real start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="epsilon[10]" valueReference="177" description="STA epsilon of beta (eq 18; paper: 1e-4), channel 10 (q4)" causality="parameter" variability="fixed">
      <Real start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="epsilon[11]" valueReference="178" description="STA epsilon of beta (eq 18; paper: 1e-4), channel 11 (q5)" causality="parameter" variability="fixed">
      <Real start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="epsilon[12]" valueReference="179" description="STA epsilon of beta (eq 18; paper: 1e-4), channel 12 (q6)" causality="parameter" variability="fixed">
      <Real start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="epsilon[13]" valueReference="180" description="STA epsilon of beta (eq 18; paper: 1e-4), channel 13 (q7)" causality="parameter" variability="fixed">
      <Real start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="epsilon[14]" valueReference="181" description="STA epsilon of beta (eq 18; paper: 1e-4), channel 14 (q8)" causality="parameter" variability="fixed">
      <Real start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="lambda[1]" valueReference="182" description="STA lambda of beta (eq 18; paper: 0.1 base, 5 joints), channel 1 (x)" causality="parameter" variability="fixed">
      <Real start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="lambda[2]" valueReference="183" description="STA lambda of beta (eq 18; paper: 0.1 base, 5 joints), channel 2 (y)" causality="parameter" variability="fixed">
      <Real start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="lambda[3]" valueReference="184" description="STA lambda of beta (eq 18; paper: 0.1 base, 5 joints), channel 3 (z)" causality="parameter" variability="fixed">
      <Real start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="lambda[4]" valueReference="185" description="STA lambda of beta (eq 18; paper: 0.1 base, 5 joints), channel 4 (phi)" causality="parameter" variability="fixed">
      <Real start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="lambda[5]" valueReference="186" description="STA lambda of beta (eq 18; paper: 0.1 base, 5 joints), channel 5 (theta)" causality="parameter" variability="fixed">
      <Real start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="lambda[6]" valueReference="187" description="STA lambda of beta (eq 18; paper: 0.1 base, 5 joints), channel 6 (psi)" causality="parameter" variability="fixed">
      <Real start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="lambda[7]" valueReference="188" description="STA lambda of beta (eq 18; paper: 0.1 base, 5 joints), channel 7 (q1)" causality="parameter" variability="fixed">
      <Real start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="lambda[8]" valueReference="189" description="STA lambda of beta (eq 18; paper: 0.1 base, 5 joints), channel 8 (q2)" causality="parameter" variability="fixed">
      <Real start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="lambda[9]" valueReference="190" description="STA lambda of beta (eq 18; paper: 0.1 base, 5 joints), channel 9 (q3)" causality="parameter" variability="fixed">
      <Real start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="lambda[10]" valueReference="191" description="STA lambda of beta (eq 18; paper: 0.1 base, 5 joints), channel 10 (q4)" causality="parameter" variability="fixed">
      <Real start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="lambda[11]" valueReference="192" description="STA lambda of beta (eq 18; paper: 0.1 base, 5 joints), channel 11 (q5)" causality="parameter" variability="fixed">
      <Real start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="lambda[12]" valueReference="193" description="STA lambda of beta (eq 18; paper: 0.1 base, 5 joints), channel 12 (q6)" causality="parameter" variability="fixed">
      <Real start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="lambda[13]" valueReference="194" description="STA lambda of beta (eq 18; paper: 0.1 base, 5 joints), channel 13 (q7)" causality="parameter" variability="fixed">
      <Real start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="lambda[14]" valueReference="195" description="STA lambda of beta (eq 18; paper: 0.1 base, 5 joints), channel 14 (q8)" causality="parameter" variability="fixed">
      <Real start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="gamma1[1]" valueReference="196" description="STA gamma1 of the adaptation (eq 19; paper: 1), channel 1 (x)" causality="parameter" variability="fixed">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="gamma1[2]" valueReference="197" description="STA gamma1 of the adaptation (eq 19; paper: 1), channel 2 (y)" causality="parameter" variability="fixed">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="gamma1[3]" valueReference="198" description="STA gamma1 of the adaptation (eq 19; paper: 1), channel 3 (z)" causality="parameter" variability="fixed">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="gamma1[4]" valueReference="199" description="STA gamma1 of the adaptation (eq 19; paper: 1), channel 4 (phi)" causality="parameter" variability="fixed">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="gamma1[5]" valueReference="200" description="STA gamma1 of the adaptation (eq 19; paper: 1), channel 5 (theta)" causality="parameter" variability="fixed">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="gamma1[6]" valueReference="201" description="STA gamma1 of the adaptation (eq 19; paper: 1), channel 6 (psi)" causality="parameter" variability="fixed">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="gamma1[7]" valueReference="202" description="STA gamma1 of the adaptation (eq 19; paper: 1), channel 7 (q1)" causality="parameter" variability="fixed">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="gamma1[8]" valueReference="203" description="STA gamma1 of the adaptation (eq 19; paper: 1), channel 8 (q2)" causality="parameter" variability="fixed">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="gamma1[9]" valueReference="204" description="STA gamma1 of the adaptation (eq 19; paper: 1), channel 9 (q3)" causality="parameter" variability="fixed">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="gamma1[10]" valueReference="205" description="STA gamma1 of the adaptation (eq 19; paper: 1), channel 10 (q4)" causality="parameter" variability="fixed">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="gamma1[11]" valueReference="206" description="STA gamma1 of the adaptation (eq 19; paper: 1), channel 11 (q5)" causality="parameter" variability="fixed">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="gamma1[12]" valueReference="207" description="STA gamma1 of the adaptation (eq 19; paper: 1), channel 12 (q6)" causality="parameter" variability="fixed">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="gamma1[13]" valueReference="208" description="STA gamma1 of the adaptation (eq 19; paper: 1), channel 13 (q7)" causality="parameter" variability="fixed">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="gamma1[14]" valueReference="209" description="STA gamma1 of the adaptation (eq 19; paper: 1), channel 14 (q8)" causality="parameter" variability="fixed">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega1[1]" valueReference="210" description="STA omega1 of the adaptation (eq 19; paper: 8), channel 1 (x)" causality="parameter" variability="fixed">
      <Real start="8.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega1[2]" valueReference="211" description="STA omega1 of the adaptation (eq 19; paper: 8), channel 2 (y)" causality="parameter" variability="fixed">
      <Real start="8.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega1[3]" valueReference="212" description="STA omega1 of the adaptation (eq 19; paper: 8), channel 3 (z)" causality="parameter" variability="fixed">
      <Real start="8.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega1[4]" valueReference="213" description="STA omega1 of the adaptation (eq 19; paper: 8), channel 4 (phi)" causality="parameter" variability="fixed">
      <Real start="8.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega1[5]" valueReference="214" description="STA omega1 of the adaptation (eq 19; paper: 8), channel 5 (theta)" causality="parameter" variability="fixed">
      <Real start="8.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega1[6]" valueReference="215" description="STA omega1 of the adaptation (eq 19; paper: 8), channel 6 (psi)" causality="parameter" variability="fixed">
      <Real start="8.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega1[7]" valueReference="216" description="STA omega1 of the adaptation (eq 19; paper: 8), channel 7 (q1)" causality="parameter" variability="fixed">
      <Real start="8.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega1[8]" valueReference="217" description="STA omega1 of the adaptation (eq 19; paper: 8), channel 8 (q2)" causality="parameter" variability="fixed">
      <Real start="8.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega1[9]" valueReference="218" description="STA omega1 of the adaptation (eq 19; paper: 8), channel 9 (q3)" causality="parameter" variability="fixed">
      <Real start="8.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega1[10]" valueReference="219" description="STA omega1 of the adaptation (eq 19; paper: 8), channel 10 (q4)" causality="parameter" variability="fixed">
      <Real start="8.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega1[11]" valueReference="220" description="STA omega1 of the adaptation (eq 19; paper: 8), channel 11 (q5)" causality="parameter" variability="fixed">
      <Real start="8.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega1[12]" valueReference="221" description="STA omega1 of the adaptation (eq 19; paper: 8), channel 12 (q6)" causality="parameter" variability="fixed">
      <Real start="8.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega1[13]" valueReference="222" description="STA omega1 of the adaptation (eq 19; paper: 8), channel 13 (q7)" causality="parameter" variability="fixed">
      <Real start="8.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega1[14]" valueReference="223" description="STA omega1 of the adaptation (eq 19; paper: 8), channel 14 (q8)" causality="parameter" variability="fixed">
      <Real start="8.0"/>
    </ScalarVariable>
    <ScalarVariable name="alpha_m[1]" valueReference="224" description="STA boundary alpha_m of the adaptation (eq 19; paper: 0.005), channel 1 (x)" causality="parameter" variability="fixed">
      <Real start="0.005"/>
    </ScalarVariable>
    <ScalarVariable name="alpha_m[2]" valueReference="225" description="STA boundary alpha_m of the adaptation (eq 19; paper: 0.005), channel 2 (y)" causality="parameter" variability="fixed">
      <Real start="0.005"/>
    </ScalarVariable>
    <ScalarVariable name="alpha_m[3]" valueReference="226" description="STA boundary alpha_m of the adaptation (eq 19; paper: 0.005), channel 3 (z)" causality="parameter" variability="fixed">
      <Real start="0.005"/>
    </ScalarVariable>
    <ScalarVariable name="alpha_m[4]" valueReference="227" description="STA boundary alpha_m of the adaptation (eq 19; paper: 0.005), channel 4 (phi)" causality="parameter" variability="fixed">
      <Real start="0.005"/>
    </ScalarVariable>
    <ScalarVariable name="alpha_m[5]" valueReference="228" description="STA boundary alpha_m of the adaptation (eq 19; paper: 0.005), channel 5 (theta)" causality="parameter" variability="fixed">
      <Real start="0.005"/>
    </ScalarVariable>
    <ScalarVariable name="alpha_m[6]" valueReference="229" description="STA boundary alpha_m of the adaptation (eq 19; paper: 0.005), channel 6 (psi)" causality="parameter" variability="fixed">
      <Real start="0.005"/>
    </ScalarVariable>
    <ScalarVariable name="alpha_m[7]" valueReference="230" description="STA boundary alpha_m of the adaptation (eq 19; paper: 0.005), channel 7 (q1)" causality="parameter" variability="fixed">
      <Real start="0.005"/>
    </ScalarVariable>
    <ScalarVariable name="alpha_m[8]" valueReference="231" description="STA boundary alpha_m of the adaptation (eq 19; paper: 0.005), channel 8 (q2)" causality="parameter" variability="fixed">
      <Real start="0.005"/>
    </ScalarVariable>
    <ScalarVariable name="alpha_m[9]" valueReference="232" description="STA boundary alpha_m of the adaptation (eq 19; paper: 0.005), channel 9 (q3)" causality="parameter" variability="fixed">
      <Real start="0.005"/>
    </ScalarVariable>
    <ScalarVariable name="alpha_m[10]" valueReference="233" description="STA boundary alpha_m of the adaptation (eq 19; paper: 0.005), channel 10 (q4)" causality="parameter" variability="fixed">
      <Real start="0.005"/>
    </ScalarVariable>
    <ScalarVariable name="alpha_m[11]" valueReference="234" description="STA boundary alpha_m of the adaptation (eq 19; paper: 0.005), channel 11 (q5)" causality="parameter" variability="fixed">
      <Real start="0.005"/>
    </ScalarVariable>
    <ScalarVariable name="alpha_m[12]" valueReference="235" description="STA boundary alpha_m of the adaptation (eq 19; paper: 0.005), channel 12 (q6)" causality="parameter" variability="fixed">
      <Real start="0.005"/>
    </ScalarVariable>
    <ScalarVariable name="alpha_m[13]" valueReference="236" description="STA boundary alpha_m of the adaptation (eq 19; paper: 0.005), channel 13 (q7)" causality="parameter" variability="fixed">
      <Real start="0.005"/>
    </ScalarVariable>
    <ScalarVariable name="alpha_m[14]" valueReference="237" description="STA boundary alpha_m of the adaptation (eq 19; paper: 0.005), channel 14 (q8)" causality="parameter" variability="fixed">
      <Real start="0.005"/>
    </ScalarVariable>
    <ScalarVariable name="alpha0[1]" valueReference="238" description="Initial adaptive gain alpha (not given in the paper), channel 1 (x)" causality="parameter" variability="fixed">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="alpha0[2]" valueReference="239" description="Initial adaptive gain alpha (not given in the paper), channel 2 (y)" causality="parameter" variability="fixed">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="alpha0[3]" valueReference="240" description="Initial adaptive gain alpha (not given in the paper), channel 3 (z)" causality="parameter" variability="fixed">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="alpha0[4]" valueReference="241" description="Initial adaptive gain alpha (not given in the paper), channel 4 (phi)" causality="parameter" variability="fixed">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="alpha0[5]" valueReference="242" description="Initial adaptive gain alpha (not given in the paper), channel 5 (theta)" causality="parameter" variability="fixed">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="alpha0[6]" valueReference="243" description="Initial adaptive gain alpha (not given in the paper), channel 6 (psi)" causality="parameter" variability="fixed">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="alpha0[7]" valueReference="244" description="Initial adaptive gain alpha (not given in the paper), channel 7 (q1)" causality="parameter" variability="fixed">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="alpha0[8]" valueReference="245" description="Initial adaptive gain alpha (not given in the paper), channel 8 (q2)" causality="parameter" variability="fixed">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="alpha0[9]" valueReference="246" description="Initial adaptive gain alpha (not given in the paper), channel 9 (q3)" causality="parameter" variability="fixed">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="alpha0[10]" valueReference="247" description="Initial adaptive gain alpha (not given in the paper), channel 10 (q4)" causality="parameter" variability="fixed">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="alpha0[11]" valueReference="248" description="Initial adaptive gain alpha (not given in the paper), channel 11 (q5)" causality="parameter" variability="fixed">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="alpha0[12]" valueReference="249" description="Initial adaptive gain alpha (not given in the paper), channel 12 (q6)" causality="parameter" variability="fixed">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="alpha0[13]" valueReference="250" description="Initial adaptive gain alpha (not given in the paper), channel 13 (q7)" causality="parameter" variability="fixed">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="alpha0[14]" valueReference="251" description="Initial adaptive gain alpha (not given in the paper), channel 14 (q8)" causality="parameter" variability="fixed">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="ik_weight_base_linear" valueReference="252" description="IK weight W of the base linear velocity (large: the joints do most of the work). Not given in the paper" causality="parameter" variability="fixed">
      <Real start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="ik_weight_base_angular" valueReference="253" description="IK weight W of the base angular velocity. Not given in the paper" causality="parameter" variability="fixed">
      <Real start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="ik_weight_joint" valueReference="254" description="IK weight W of a joint rate away from its limits (raised towards the limits, Chan-Dubey)" causality="parameter" variability="fixed">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="ik_damping_max" valueReference="255" description="IK damped least squares: damping mu^2 reached at a kinematic singularity (0 away from it)" causality="parameter" variability="fixed">
      <Real start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="ik_singular_threshold" valueReference="256" description="IK: smallest eigenvalue of J W^-1 J^T below which damping starts" causality="parameter" variability="fixed">
      <Real start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="ik_gain_position" valueReference="257" description="CLIK gain on the end-effector position error" causality="parameter" variability="fixed">
      <Real unit="1/s" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="ik_gain_orientation" valueReference="258" description="CLIK gain on the end-effector orientation error" causality="parameter" variability="fixed">
      <Real unit="1/s" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="ik_max_speed" valueReference="259" description="Largest commanded end-effector speed of the CLIK (norm limit of K e)" causality="parameter" variability="fixed">
      <Real unit="m/s" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="ik_max_rate" valueReference="260" description="Largest commanded end-effector angular rate of the CLIK" causality="parameter" variability="fixed">
      <Real unit="rad/s" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="ik_filter_time_constant" valueReference="261" description="Time constant of the critically damped filter on zeta_d (keeps x1_d_dot and x2_d_dot continuous)" causality="parameter" variability="fixed">
      <Real unit="s" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="joint_limit" valueReference="262" description="Joint limit of the reference (the real robot&apos;s +-65 deg)" causality="parameter" variability="fixed">
      <Real unit="rad" start="1.1344640137963142"/>
    </ScalarVariable>
    <ScalarVariable name="joint_limit_activation" valueReference="263" description="Fraction of joint_limit where the joint-limit barrier (weighting and null-space term) starts" causality="parameter" variability="fixed">
      <Real start="0.7"/>
    </ScalarVariable>
    <ScalarVariable name="ik_nullspace_gain" valueReference="264" description="Gain of the null-space term pushing joints away from their limits" causality="parameter" variability="fixed">
      <Real unit="1/s" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="alloc_singular_threshold" valueReference="265" description="Allocation: smallest eigenvalue of T_base T_base^T below which damping starts" causality="parameter" variability="fixed">
      <Real start="1e-5"/>
    </ScalarVariable>
    <ScalarVariable name="alloc_damping_max" valueReference="266" description="Allocation damped least squares: damping mu^2 at a singular thruster configuration" causality="parameter" variability="fixed">
      <Real start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="measurement_gate" valueReference="267" description="Largest credible jump [m or rad] of any xi element from the observer&apos;s one-step prediction; a sample beyond it (a master handing 0.0 before its first exchange, a sensor spike) is replaced by the prediction, with a warning. 0 = off" causality="parameter" variability="fixed">
      <Real start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="link_length[1]" valueReference="268" description="Controller model: length of link 1 (paper Table 1)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.62"/>
    </ScalarVariable>
    <ScalarVariable name="link_length[2]" valueReference="269" description="Controller model: length of link 2 (paper Table 1)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.104"/>
    </ScalarVariable>
    <ScalarVariable name="link_length[3]" valueReference="270" description="Controller model: length of link 3 (paper Table 1)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.584"/>
    </ScalarVariable>
    <ScalarVariable name="link_length[4]" valueReference="271" description="Controller model: length of link 4 (paper Table 1)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.104"/>
    </ScalarVariable>
    <ScalarVariable name="link_length[5]" valueReference="272" description="Controller model: length of link 5 (paper Table 1)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.726"/>
    </ScalarVariable>
    <ScalarVariable name="link_length[6]" valueReference="273" description="Controller model: length of link 6 (paper Table 1)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.104"/>
    </ScalarVariable>
    <ScalarVariable name="link_length[7]" valueReference="274" description="Controller model: length of link 7 (paper Table 1)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.584"/>
    </ScalarVariable>
    <ScalarVariable name="link_length[8]" valueReference="275" description="Controller model: length of link 8 (paper Table 1)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.104"/>
    </ScalarVariable>
    <ScalarVariable name="link_length[9]" valueReference="276" description="Controller model: length of link 9 (paper Table 1)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.37"/>
    </ScalarVariable>
    <ScalarVariable name="link_volume[1]" valueReference="277" description="Controller model: volume of link 1 (paper Table 1 corrected: its volumes are 10x too large)" causality="parameter" variability="fixed">
      <Real unit="m3" start="0.0143"/>
    </ScalarVariable>
    <ScalarVariable name="link_volume[2]" valueReference="278" description="Controller model: volume of link 2 (paper Table 1 corrected: its volumes are 10x too large)" causality="parameter" variability="fixed">
      <Real unit="m3" start="0.006"/>
    </ScalarVariable>
    <ScalarVariable name="link_volume[3]" valueReference="279" description="Controller model: volume of link 3 (paper Table 1 corrected: its volumes are 10x too large)" causality="parameter" variability="fixed">
      <Real unit="m3" start="0.0127"/>
    </ScalarVariable>
    <ScalarVariable name="link_volume[4]" valueReference="280" description="Controller model: volume of link 4 (paper Table 1 corrected: its volumes are 10x too large)" causality="parameter" variability="fixed">
      <Real unit="m3" start="0.006"/>
    </ScalarVariable>
    <ScalarVariable name="link_volume[5]" valueReference="281" description="Controller model: volume of link 5 (paper Table 1 corrected: its volumes are 10x too large)" causality="parameter" variability="fixed">
      <Real unit="m3" start="0.0098"/>
    </ScalarVariable>
    <ScalarVariable name="link_volume[6]" valueReference="282" description="Controller model: volume of link 6 (paper Table 1 corrected: its volumes are 10x too large)" causality="parameter" variability="fixed">
      <Real unit="m3" start="0.006"/>
    </ScalarVariable>
    <ScalarVariable name="link_volume[7]" valueReference="283" description="Controller model: volume of link 7 (paper Table 1 corrected: its volumes are 10x too large)" causality="parameter" variability="fixed">
      <Real unit="m3" start="0.0127"/>
    </ScalarVariable>
    <ScalarVariable name="link_volume[8]" valueReference="284" description="Controller model: volume of link 8 (paper Table 1 corrected: its volumes are 10x too large)" causality="parameter" variability="fixed">
      <Real unit="m3" start="0.006"/>
    </ScalarVariable>
    <ScalarVariable name="link_volume[9]" valueReference="285" description="Controller model: volume of link 9 (paper Table 1 corrected: its volumes are 10x too large)" causality="parameter" variability="fixed">
      <Real unit="m3" start="0.0078"/>
    </ScalarVariable>
    <ScalarVariable name="rho" valueReference="286" description="Controller model: water density (masses rho V, added mass in M(q))" causality="parameter" variability="fixed">
      <Real unit="kg/m3" start="1025.0"/>
    </ScalarVariable>
    <ScalarVariable name="gravity" valueReference="287" description="Controller model: gravity. Enters only the observer&apos;s start (observer_start_from_model): the control law treats g(q, eta2) as part of the unknown F of eq (12), estimated by the observer" causality="parameter" variability="fixed">
      <Real unit="m/s2" start="9.81"/>
    </ScalarVariable>
    <ScalarVariable name="radius" valueReference="288" description="Controller model: module radius (inertia, added mass)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.085"/>
    </ScalarVariable>
    <ScalarVariable name="buoyancy_ratio" valueReference="289" description="Controller model: buoyancy over weight. Enters only the observer&apos;s start (observer_start_from_model): g(q, eta2) is part of the observer&apos;s unknown F of eq (12)" causality="parameter" variability="fixed">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="cg_below_cb" valueReference="290" description="Controller model: centre of gravity below the centre of buoyancy (enters M(q))" causality="parameter" variability="fixed">
      <Real unit="m" start="0.015"/>
    </ScalarVariable>
    <ScalarVariable name="added_mass_axial" valueReference="291" description="Controller model: axial added-mass coefficient alpha (enters M(q))" causality="parameter" variability="fixed">
      <Real start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="added_mass_ca" valueReference="292" description="Controller model: transverse added-mass coefficient Ca (enters M(q))" causality="parameter" variability="fixed">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_max" valueReference="293" description="Thrust limit the allocation respects (paper Section 4.3: 50 N)" causality="parameter" variability="fixed">
      <Real unit="N" start="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_q_max[1]" valueReference="294" description="Torque limit of joint motor 1 the allocation respects (set it to the plant&apos;s tau_q_max[1])" causality="parameter" variability="fixed">
      <Real unit="N.m" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_q_max[2]" valueReference="295" description="Torque limit of joint motor 2 the allocation respects (set it to the plant&apos;s tau_q_max[2])" causality="parameter" variability="fixed">
      <Real unit="N.m" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_q_max[3]" valueReference="296" description="Torque limit of joint motor 3 the allocation respects (set it to the plant&apos;s tau_q_max[3])" causality="parameter" variability="fixed">
      <Real unit="N.m" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_q_max[4]" valueReference="297" description="Torque limit of joint motor 4 the allocation respects (set it to the plant&apos;s tau_q_max[4])" causality="parameter" variability="fixed">
      <Real unit="N.m" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_q_max[5]" valueReference="298" description="Torque limit of joint motor 5 the allocation respects (set it to the plant&apos;s tau_q_max[5])" causality="parameter" variability="fixed">
      <Real unit="N.m" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_q_max[6]" valueReference="299" description="Torque limit of joint motor 6 the allocation respects (set it to the plant&apos;s tau_q_max[6])" causality="parameter" variability="fixed">
      <Real unit="N.m" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_q_max[7]" valueReference="300" description="Torque limit of joint motor 7 the allocation respects (set it to the plant&apos;s tau_q_max[7])" causality="parameter" variability="fixed">
      <Real unit="N.m" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_q_max[8]" valueReference="301" description="Torque limit of joint motor 8 the allocation respects (set it to the plant&apos;s tau_q_max[8])" causality="parameter" variability="fixed">
      <Real unit="N.m" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="pd_kp[1]" valueReference="302" description="PD baseline (control_law = 1): stiffness Kp of e_ddot = -Kp e - Kd e_dot, channel 1 (x)" causality="parameter" variability="fixed">
      <Real unit="1/s2" start="16.0"/>
    </ScalarVariable>
    <ScalarVariable name="pd_kp[2]" valueReference="303" description="PD baseline (control_law = 1): stiffness Kp of e_ddot = -Kp e - Kd e_dot, channel 2 (y)" causality="parameter" variability="fixed">
      <Real unit="1/s2" start="16.0"/>
    </ScalarVariable>
    <ScalarVariable name="pd_kp[3]" valueReference="304" description="PD baseline (control_law = 1): stiffness Kp of e_ddot = -Kp e - Kd e_dot, channel 3 (z)" causality="parameter" variability="fixed">
      <Real unit="1/s2" start="16.0"/>
    </ScalarVariable>
    <ScalarVariable name="pd_kp[4]" valueReference="305" description="PD baseline (control_law = 1): stiffness Kp of e_ddot = -Kp e - Kd e_dot, channel 4 (phi)" causality="parameter" variability="fixed">
      <Real unit="1/s2" start="16.0"/>
    </ScalarVariable>
    <ScalarVariable name="pd_kp[5]" valueReference="306" description="PD baseline (control_law = 1): stiffness Kp of e_ddot = -Kp e - Kd e_dot, channel 5 (theta)" causality="parameter" variability="fixed">
      <Real unit="1/s2" start="16.0"/>
    </ScalarVariable>
    <ScalarVariable name="pd_kp[6]" valueReference="307" description="PD baseline (control_law = 1): stiffness Kp of e_ddot = -Kp e - Kd e_dot, channel 6 (psi)" causality="parameter" variability="fixed">
      <Real unit="1/s2" start="16.0"/>
    </ScalarVariable>
    <ScalarVariable name="pd_kp[7]" valueReference="308" description="PD baseline (control_law = 1): stiffness Kp of e_ddot = -Kp e - Kd e_dot, channel 7 (q1)" causality="parameter" variability="fixed">
      <Real unit="1/s2" start="16.0"/>
    </ScalarVariable>
    <ScalarVariable name="pd_kp[8]" valueReference="309" description="PD baseline (control_law = 1): stiffness Kp of e_ddot = -Kp e - Kd e_dot, channel 8 (q2)" causality="parameter" variability="fixed">
      <Real unit="1/s2" start="16.0"/>
    </ScalarVariable>
    <ScalarVariable name="pd_kp[9]" valueReference="310" description="PD baseline (control_law = 1): stiffness Kp of e_ddot = -Kp e - Kd e_dot, channel 9 (q3)" causality="parameter" variability="fixed">
      <Real unit="1/s2" start="16.0"/>
    </ScalarVariable>
    <ScalarVariable name="pd_kp[10]" valueReference="311" description="PD baseline (control_law = 1): stiffness Kp of e_ddot = -Kp e - Kd e_dot, channel 10 (q4)" causality="parameter" variability="fixed">
      <Real unit="1/s2" start="16.0"/>
    </ScalarVariable>
    <ScalarVariable name="pd_kp[11]" valueReference="312" description="PD baseline (control_law = 1): stiffness Kp of e_ddot = -Kp e - Kd e_dot, channel 11 (q5)" causality="parameter" variability="fixed">
      <Real unit="1/s2" start="16.0"/>
    </ScalarVariable>
    <ScalarVariable name="pd_kp[12]" valueReference="313" description="PD baseline (control_law = 1): stiffness Kp of e_ddot = -Kp e - Kd e_dot, channel 12 (q6)" causality="parameter" variability="fixed">
      <Real unit="1/s2" start="16.0"/>
    </ScalarVariable>
    <ScalarVariable name="pd_kp[13]" valueReference="314" description="PD baseline (control_law = 1): stiffness Kp of e_ddot = -Kp e - Kd e_dot, channel 13 (q7)" causality="parameter" variability="fixed">
      <Real unit="1/s2" start="16.0"/>
    </ScalarVariable>
    <ScalarVariable name="pd_kp[14]" valueReference="315" description="PD baseline (control_law = 1): stiffness Kp of e_ddot = -Kp e - Kd e_dot, channel 14 (q8)" causality="parameter" variability="fixed">
      <Real unit="1/s2" start="16.0"/>
    </ScalarVariable>
    <ScalarVariable name="pd_kd[1]" valueReference="316" description="PD baseline (control_law = 1): damping Kd of e_ddot = -Kp e - Kd e_dot, channel 1 (x)" causality="parameter" variability="fixed">
      <Real unit="1/s" start="8.0"/>
    </ScalarVariable>
    <ScalarVariable name="pd_kd[2]" valueReference="317" description="PD baseline (control_law = 1): damping Kd of e_ddot = -Kp e - Kd e_dot, channel 2 (y)" causality="parameter" variability="fixed">
      <Real unit="1/s" start="8.0"/>
    </ScalarVariable>
    <ScalarVariable name="pd_kd[3]" valueReference="318" description="PD baseline (control_law = 1): damping Kd of e_ddot = -Kp e - Kd e_dot, channel 3 (z)" causality="parameter" variability="fixed">
      <Real unit="1/s" start="8.0"/>
    </ScalarVariable>
    <ScalarVariable name="pd_kd[4]" valueReference="319" description="PD baseline (control_law = 1): damping Kd of e_ddot = -Kp e - Kd e_dot, channel 4 (phi)" causality="parameter" variability="fixed">
      <Real unit="1/s" start="8.0"/>
    </ScalarVariable>
    <ScalarVariable name="pd_kd[5]" valueReference="320" description="PD baseline (control_law = 1): damping Kd of e_ddot = -Kp e - Kd e_dot, channel 5 (theta)" causality="parameter" variability="fixed">
      <Real unit="1/s" start="8.0"/>
    </ScalarVariable>
    <ScalarVariable name="pd_kd[6]" valueReference="321" description="PD baseline (control_law = 1): damping Kd of e_ddot = -Kp e - Kd e_dot, channel 6 (psi)" causality="parameter" variability="fixed">
      <Real unit="1/s" start="8.0"/>
    </ScalarVariable>
    <ScalarVariable name="pd_kd[7]" valueReference="322" description="PD baseline (control_law = 1): damping Kd of e_ddot = -Kp e - Kd e_dot, channel 7 (q1)" causality="parameter" variability="fixed">
      <Real unit="1/s" start="8.0"/>
    </ScalarVariable>
    <ScalarVariable name="pd_kd[8]" valueReference="323" description="PD baseline (control_law = 1): damping Kd of e_ddot = -Kp e - Kd e_dot, channel 8 (q2)" causality="parameter" variability="fixed">
      <Real unit="1/s" start="8.0"/>
    </ScalarVariable>
    <ScalarVariable name="pd_kd[9]" valueReference="324" description="PD baseline (control_law = 1): damping Kd of e_ddot = -Kp e - Kd e_dot, channel 9 (q3)" causality="parameter" variability="fixed">
      <Real unit="1/s" start="8.0"/>
    </ScalarVariable>
    <ScalarVariable name="pd_kd[10]" valueReference="325" description="PD baseline (control_law = 1): damping Kd of e_ddot = -Kp e - Kd e_dot, channel 10 (q4)" causality="parameter" variability="fixed">
      <Real unit="1/s" start="8.0"/>
    </ScalarVariable>
    <ScalarVariable name="pd_kd[11]" valueReference="326" description="PD baseline (control_law = 1): damping Kd of e_ddot = -Kp e - Kd e_dot, channel 11 (q5)" causality="parameter" variability="fixed">
      <Real unit="1/s" start="8.0"/>
    </ScalarVariable>
    <ScalarVariable name="pd_kd[12]" valueReference="327" description="PD baseline (control_law = 1): damping Kd of e_ddot = -Kp e - Kd e_dot, channel 12 (q6)" causality="parameter" variability="fixed">
      <Real unit="1/s" start="8.0"/>
    </ScalarVariable>
    <ScalarVariable name="pd_kd[13]" valueReference="328" description="PD baseline (control_law = 1): damping Kd of e_ddot = -Kp e - Kd e_dot, channel 13 (q7)" causality="parameter" variability="fixed">
      <Real unit="1/s" start="8.0"/>
    </ScalarVariable>
    <ScalarVariable name="pd_kd[14]" valueReference="329" description="PD baseline (control_law = 1): damping Kd of e_ddot = -Kp e - Kd e_dot, channel 14 (q8)" causality="parameter" variability="fixed">
      <Real unit="1/s" start="8.0"/>
    </ScalarVariable>
    <ScalarVariable name="ik_bend_gain" valueReference="330" description="Gain of the IK null-space bend barrier: while the reference&apos;s bend |q_d| (norm over the 8 joints) is below ik_bend_min, the joints bend out along their present shape at k (ik_bend_min - |q_d|) and the base keeps the end effector on its task. Straight, the thrusters cannot hold the base roll (0 = off)" causality="parameter" variability="fixed">
      <Real unit="1/s" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="ik_bend_min" valueReference="331" description="Smallest bend |q_d| (norm over the 8 joints) the IK bend barrier keeps (the scenario&apos;s bent start: 0.755)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="ik_bend_shape[1]" valueReference="332" description="Joint 1 of the shape (its direction only) the bend barrier bends a straight body into (default: the scenario&apos;s bent start)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.35"/>
    </ScalarVariable>
    <ScalarVariable name="ik_bend_shape[2]" valueReference="333" description="Joint 2 of the shape (its direction only) the bend barrier bends a straight body into (default: the scenario&apos;s bent start)" causality="parameter" variability="fixed">
      <Real unit="rad" start="-0.25"/>
    </ScalarVariable>
    <ScalarVariable name="ik_bend_shape[3]" valueReference="334" description="Joint 3 of the shape (its direction only) the bend barrier bends a straight body into (default: the scenario&apos;s bent start)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="ik_bend_shape[4]" valueReference="335" description="Joint 4 of the shape (its direction only) the bend barrier bends a straight body into (default: the scenario&apos;s bent start)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.25"/>
    </ScalarVariable>
    <ScalarVariable name="ik_bend_shape[5]" valueReference="336" description="Joint 5 of the shape (its direction only) the bend barrier bends a straight body into (default: the scenario&apos;s bent start)" causality="parameter" variability="fixed">
      <Real unit="rad" start="-0.3"/>
    </ScalarVariable>
    <ScalarVariable name="ik_bend_shape[6]" valueReference="337" description="Joint 6 of the shape (its direction only) the bend barrier bends a straight body into (default: the scenario&apos;s bent start)" causality="parameter" variability="fixed">
      <Real unit="rad" start="-0.2"/>
    </ScalarVariable>
    <ScalarVariable name="ik_bend_shape[7]" valueReference="338" description="Joint 7 of the shape (its direction only) the bend barrier bends a straight body into (default: the scenario&apos;s bent start)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.25"/>
    </ScalarVariable>
    <ScalarVariable name="ik_bend_shape[8]" valueReference="339" description="Joint 8 of the shape (its direction only) the bend barrier bends a straight body into (default: the scenario&apos;s bent start)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="thruster_time_constant" valueReference="340" description="First-order time constant the controller assumes for the thrusters (set it to the plant&apos;s thruster_time_constant; a factor 2 off either way is tolerated). 0 (default) = ideal thrusters, the paper&apos;s controller, which settles with at most ~2 ms of lag. &gt; 0: the base channels&apos; super-twisting is gain-limited to the bandwidth 1/T, the joint torques are computed for the thrust the plant will apply (from thrust_measured), the output delay is detected from the joint torques; needs observer_force_source = 1" causality="parameter" variability="fixed">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="observer_bandwidth[1]" valueReference="341" description="For measurement noise: bandwidth omega_o of the observer&apos;s linear band. Inside |e1| &lt; L / omega_o^3 the injections (11) are linear (poles about omega_o) and the control law leaves this element&apos;s injections out, so sensor noise is filtered instead of being differentiated. 0 (default) = the paper&apos;s observer (dead-beat at rest; it loses the set-point from ~1e-8 of white noise), channel 1 (x)" causality="parameter" variability="fixed">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="observer_bandwidth[2]" valueReference="342" description="For measurement noise: bandwidth omega_o of the observer&apos;s linear band. Inside |e1| &lt; L / omega_o^3 the injections (11) are linear (poles about omega_o) and the control law leaves this element&apos;s injections out, so sensor noise is filtered instead of being differentiated. 0 (default) = the paper&apos;s observer (dead-beat at rest; it loses the set-point from ~1e-8 of white noise), channel 2 (y)" causality="parameter" variability="fixed">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="observer_bandwidth[3]" valueReference="343" description="For measurement noise: bandwidth omega_o of the observer&apos;s linear band. Inside |e1| &lt; L / omega_o^3 the injections (11) are linear (poles about omega_o) and the control law leaves this element&apos;s injections out, so sensor noise is filtered instead of being differentiated. 0 (default) = the paper&apos;s observer (dead-beat at rest; it loses the set-point from ~1e-8 of white noise), channel 3 (z)" causality="parameter" variability="fixed">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="observer_bandwidth[4]" valueReference="344" description="For measurement noise: bandwidth omega_o of the observer&apos;s linear band. Inside |e1| &lt; L / omega_o^3 the injections (11) are linear (poles about omega_o) and the control law leaves this element&apos;s injections out, so sensor noise is filtered instead of being differentiated. 0 (default) = the paper&apos;s observer (dead-beat at rest; it loses the set-point from ~1e-8 of white noise), channel 4 (phi)" causality="parameter" variability="fixed">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="observer_bandwidth[5]" valueReference="345" description="For measurement noise: bandwidth omega_o of the observer&apos;s linear band. Inside |e1| &lt; L / omega_o^3 the injections (11) are linear (poles about omega_o) and the control law leaves this element&apos;s injections out, so sensor noise is filtered instead of being differentiated. 0 (default) = the paper&apos;s observer (dead-beat at rest; it loses the set-point from ~1e-8 of white noise), channel 5 (theta)" causality="parameter" variability="fixed">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="observer_bandwidth[6]" valueReference="346" description="For measurement noise: bandwidth omega_o of the observer&apos;s linear band. Inside |e1| &lt; L / omega_o^3 the injections (11) are linear (poles about omega_o) and the control law leaves this element&apos;s injections out, so sensor noise is filtered instead of being differentiated. 0 (default) = the paper&apos;s observer (dead-beat at rest; it loses the set-point from ~1e-8 of white noise), channel 6 (psi)" causality="parameter" variability="fixed">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="observer_bandwidth[7]" valueReference="347" description="For measurement noise: bandwidth omega_o of the observer&apos;s linear band. Inside |e1| &lt; L / omega_o^3 the injections (11) are linear (poles about omega_o) and the control law leaves this element&apos;s injections out, so sensor noise is filtered instead of being differentiated. 0 (default) = the paper&apos;s observer (dead-beat at rest; it loses the set-point from ~1e-8 of white noise), channel 7 (q1)" causality="parameter" variability="fixed">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="observer_bandwidth[8]" valueReference="348" description="For measurement noise: bandwidth omega_o of the observer&apos;s linear band. Inside |e1| &lt; L / omega_o^3 the injections (11) are linear (poles about omega_o) and the control law leaves this element&apos;s injections out, so sensor noise is filtered instead of being differentiated. 0 (default) = the paper&apos;s observer (dead-beat at rest; it loses the set-point from ~1e-8 of white noise), channel 8 (q2)" causality="parameter" variability="fixed">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="observer_bandwidth[9]" valueReference="349" description="For measurement noise: bandwidth omega_o of the observer&apos;s linear band. Inside |e1| &lt; L / omega_o^3 the injections (11) are linear (poles about omega_o) and the control law leaves this element&apos;s injections out, so sensor noise is filtered instead of being differentiated. 0 (default) = the paper&apos;s observer (dead-beat at rest; it loses the set-point from ~1e-8 of white noise), channel 9 (q3)" causality="parameter" variability="fixed">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="observer_bandwidth[10]" valueReference="350" description="For measurement noise: bandwidth omega_o of the observer&apos;s linear band. Inside |e1| &lt; L / omega_o^3 the injections (11) are linear (poles about omega_o) and the control law leaves this element&apos;s injections out, so sensor noise is filtered instead of being differentiated. 0 (default) = the paper&apos;s observer (dead-beat at rest; it loses the set-point from ~1e-8 of white noise), channel 10 (q4)" causality="parameter" variability="fixed">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="observer_bandwidth[11]" valueReference="351" description="For measurement noise: bandwidth omega_o of the observer&apos;s linear band. Inside |e1| &lt; L / omega_o^3 the injections (11) are linear (poles about omega_o) and the control law leaves this element&apos;s injections out, so sensor noise is filtered instead of being differentiated. 0 (default) = the paper&apos;s observer (dead-beat at rest; it loses the set-point from ~1e-8 of white noise), channel 11 (q5)" causality="parameter" variability="fixed">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="observer_bandwidth[12]" valueReference="352" description="For measurement noise: bandwidth omega_o of the observer&apos;s linear band. Inside |e1| &lt; L / omega_o^3 the injections (11) are linear (poles about omega_o) and the control law leaves this element&apos;s injections out, so sensor noise is filtered instead of being differentiated. 0 (default) = the paper&apos;s observer (dead-beat at rest; it loses the set-point from ~1e-8 of white noise), channel 12 (q6)" causality="parameter" variability="fixed">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="observer_bandwidth[13]" valueReference="353" description="For measurement noise: bandwidth omega_o of the observer&apos;s linear band. Inside |e1| &lt; L / omega_o^3 the injections (11) are linear (poles about omega_o) and the control law leaves this element&apos;s injections out, so sensor noise is filtered instead of being differentiated. 0 (default) = the paper&apos;s observer (dead-beat at rest; it loses the set-point from ~1e-8 of white noise), channel 13 (q7)" causality="parameter" variability="fixed">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="observer_bandwidth[14]" valueReference="354" description="For measurement noise: bandwidth omega_o of the observer&apos;s linear band. Inside |e1| &lt; L / omega_o^3 the injections (11) are linear (poles about omega_o) and the control law leaves this element&apos;s injections out, so sensor noise is filtered instead of being differentiated. 0 (default) = the paper&apos;s observer (dead-beat at rest; it loses the set-point from ~1e-8 of white noise), channel 14 (q8)" causality="parameter" variability="fixed">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="sta_bandwidth" valueReference="355" description="For measurement noise: largest gain omega_c of the super-twisting algorithm on every channel; near the sliding surface it becomes a PI of proportional gain omega_c (alpha held) instead of a step that zeroes sigma at once. 0 (default) = the paper&apos;s algorithm" causality="parameter" variability="fixed">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ik_level_gain" valueReference="356" description="Gain k_l of the IK null-space levelling term: while the largest thrust is above half of thrust_max (full gain at 0.8), the reference descends the robot&apos;s hydrostatic potential in the end-effector task&apos;s null space, so the body takes a shape whose restoring moments the thrusters can hold (the rate is k_l W^-1 g(xi_d) / (W BG)). 0 (default) = off" causality="parameter" variability="fixed">
      <Real unit="1/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="thruster_effectiveness[1]" valueReference="357" description="Force thruster 1 applies per newton commanded, as the allocation uses it: 1 unless thruster_fault_detection found it failed (then its estimate from thrust_measured, 0 when dead)" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="thruster_effectiveness[2]" valueReference="358" description="Force thruster 2 applies per newton commanded, as the allocation uses it: 1 unless thruster_fault_detection found it failed (then its estimate from thrust_measured, 0 when dead)" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="thruster_effectiveness[3]" valueReference="359" description="Force thruster 3 applies per newton commanded, as the allocation uses it: 1 unless thruster_fault_detection found it failed (then its estimate from thrust_measured, 0 when dead)" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="thruster_effectiveness[4]" valueReference="360" description="Force thruster 4 applies per newton commanded, as the allocation uses it: 1 unless thruster_fault_detection found it failed (then its estimate from thrust_measured, 0 when dead)" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="thruster_effectiveness[5]" valueReference="361" description="Force thruster 5 applies per newton commanded, as the allocation uses it: 1 unless thruster_fault_detection found it failed (then its estimate from thrust_measured, 0 when dead)" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="thruster_effectiveness[6]" valueReference="362" description="Force thruster 6 applies per newton commanded, as the allocation uses it: 1 unless thruster_fault_detection found it failed (then its estimate from thrust_measured, 0 when dead)" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="thruster_effectiveness[7]" valueReference="363" description="Force thruster 7 applies per newton commanded, as the allocation uses it: 1 unless thruster_fault_detection found it failed (then its estimate from thrust_measured, 0 when dead)" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="ik_unload_gain" valueReference="364" description="Gain k_u of the IK null-space unloading term: while the largest thrust is above half of thrust_max and so is the thrust the reference&apos;s shape needs (to hold its gravity and buoyancy, or for a 1 N.m roll correction), the reference descends that needed thrust in the end-effector task&apos;s null space: the body takes the shape the thrusters hold most easily, which near the straight body means bending for roll authority. 0 (default) = off" causality="parameter" variability="fixed">
      <Real unit="1/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="observer_innovation_threshold[1]" valueReference="365" description="Schedule of the observer&apos;s linear band: where the mean of the one-step prediction error over observer_innovation_time reaches this value (and twice the error&apos;s RMS over 60 times as long) the band&apos;s bandwidth is doubled, up to observer_gain_max times (noise averages out of the mean, a disturbance not yet learnt does not). 0 (default) = fixed bandwidth; channel 1 (x)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="observer_innovation_threshold[2]" valueReference="366" description="Schedule of the observer&apos;s linear band: where the mean of the one-step prediction error over observer_innovation_time reaches this value (and twice the error&apos;s RMS over 60 times as long) the band&apos;s bandwidth is doubled, up to observer_gain_max times (noise averages out of the mean, a disturbance not yet learnt does not). 0 (default) = fixed bandwidth; channel 2 (y)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="observer_innovation_threshold[3]" valueReference="367" description="Schedule of the observer&apos;s linear band: where the mean of the one-step prediction error over observer_innovation_time reaches this value (and twice the error&apos;s RMS over 60 times as long) the band&apos;s bandwidth is doubled, up to observer_gain_max times (noise averages out of the mean, a disturbance not yet learnt does not). 0 (default) = fixed bandwidth; channel 3 (z)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="observer_innovation_threshold[4]" valueReference="368" description="Schedule of the observer&apos;s linear band: where the mean of the one-step prediction error over observer_innovation_time reaches this value (and twice the error&apos;s RMS over 60 times as long) the band&apos;s bandwidth is doubled, up to observer_gain_max times (noise averages out of the mean, a disturbance not yet learnt does not). 0 (default) = fixed bandwidth; channel 4 (phi)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="observer_innovation_threshold[5]" valueReference="369" description="Schedule of the observer&apos;s linear band: where the mean of the one-step prediction error over observer_innovation_time reaches this value (and twice the error&apos;s RMS over 60 times as long) the band&apos;s bandwidth is doubled, up to observer_gain_max times (noise averages out of the mean, a disturbance not yet learnt does not). 0 (default) = fixed bandwidth; channel 5 (theta)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="observer_innovation_threshold[6]" valueReference="370" description="Schedule of the observer&apos;s linear band: where the mean of the one-step prediction error over observer_innovation_time reaches this value (and twice the error&apos;s RMS over 60 times as long) the band&apos;s bandwidth is doubled, up to observer_gain_max times (noise averages out of the mean, a disturbance not yet learnt does not). 0 (default) = fixed bandwidth; channel 6 (psi)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="observer_innovation_threshold[7]" valueReference="371" description="Schedule of the observer&apos;s linear band: where the mean of the one-step prediction error over observer_innovation_time reaches this value (and twice the error&apos;s RMS over 60 times as long) the band&apos;s bandwidth is doubled, up to observer_gain_max times (noise averages out of the mean, a disturbance not yet learnt does not). 0 (default) = fixed bandwidth; channel 7 (q1)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="observer_innovation_threshold[8]" valueReference="372" description="Schedule of the observer&apos;s linear band: where the mean of the one-step prediction error over observer_innovation_time reaches this value (and twice the error&apos;s RMS over 60 times as long) the band&apos;s bandwidth is doubled, up to observer_gain_max times (noise averages out of the mean, a disturbance not yet learnt does not). 0 (default) = fixed bandwidth; channel 8 (q2)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="observer_innovation_threshold[9]" valueReference="373" description="Schedule of the observer&apos;s linear band: where the mean of the one-step prediction error over observer_innovation_time reaches this value (and twice the error&apos;s RMS over 60 times as long) the band&apos;s bandwidth is doubled, up to observer_gain_max times (noise averages out of the mean, a disturbance not yet learnt does not). 0 (default) = fixed bandwidth; channel 9 (q3)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="observer_innovation_threshold[10]" valueReference="374" description="Schedule of the observer&apos;s linear band: where the mean of the one-step prediction error over observer_innovation_time reaches this value (and twice the error&apos;s RMS over 60 times as long) the band&apos;s bandwidth is doubled, up to observer_gain_max times (noise averages out of the mean, a disturbance not yet learnt does not). 0 (default) = fixed bandwidth; channel 10 (q4)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="observer_innovation_threshold[11]" valueReference="375" description="Schedule of the observer&apos;s linear band: where the mean of the one-step prediction error over observer_innovation_time reaches this value (and twice the error&apos;s RMS over 60 times as long) the band&apos;s bandwidth is doubled, up to observer_gain_max times (noise averages out of the mean, a disturbance not yet learnt does not). 0 (default) = fixed bandwidth; channel 11 (q5)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="observer_innovation_threshold[12]" valueReference="376" description="Schedule of the observer&apos;s linear band: where the mean of the one-step prediction error over observer_innovation_time reaches this value (and twice the error&apos;s RMS over 60 times as long) the band&apos;s bandwidth is doubled, up to observer_gain_max times (noise averages out of the mean, a disturbance not yet learnt does not). 0 (default) = fixed bandwidth; channel 12 (q6)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="observer_innovation_threshold[13]" valueReference="377" description="Schedule of the observer&apos;s linear band: where the mean of the one-step prediction error over observer_innovation_time reaches this value (and twice the error&apos;s RMS over 60 times as long) the band&apos;s bandwidth is doubled, up to observer_gain_max times (noise averages out of the mean, a disturbance not yet learnt does not). 0 (default) = fixed bandwidth; channel 13 (q7)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="observer_innovation_threshold[14]" valueReference="378" description="Schedule of the observer&apos;s linear band: where the mean of the one-step prediction error over observer_innovation_time reaches this value (and twice the error&apos;s RMS over 60 times as long) the band&apos;s bandwidth is doubled, up to observer_gain_max times (noise averages out of the mean, a disturbance not yet learnt does not). 0 (default) = fixed bandwidth; channel 14 (q8)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="observer_gain_max" valueReference="379" description="Largest scale of the observer band&apos;s bandwidth under its innovation schedule (&gt;= 1)" causality="parameter" variability="fixed">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="observer_innovation_time" valueReference="380" description="Low-pass time of the innovation&apos;s mean of the observer band&apos;s schedule" causality="parameter" variability="fixed">
      <Real unit="s" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="observer_noise_design[1]" valueReference="381" description="Sensor noise the observer&apos;s linear band is designed for, as the RMS of the change of the one-step prediction error between new samples (estimated over 0.1 s, the median over x y z, the attitude, the joints): where the measured noise is below it the band quickens by (design / noise)^(1/2), up to 1000x, towards the paper&apos;s observer (L raised up to 6), and the STA&apos;s bandwidth with it up to 10 rad/s. 0 (default) = the band as designed whatever the noise; channel 1 (x)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="observer_noise_design[2]" valueReference="382" description="Sensor noise the observer&apos;s linear band is designed for, as the RMS of the change of the one-step prediction error between new samples (estimated over 0.1 s, the median over x y z, the attitude, the joints): where the measured noise is below it the band quickens by (design / noise)^(1/2), up to 1000x, towards the paper&apos;s observer (L raised up to 6), and the STA&apos;s bandwidth with it up to 10 rad/s. 0 (default) = the band as designed whatever the noise; channel 2 (y)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="observer_noise_design[3]" valueReference="383" description="Sensor noise the observer&apos;s linear band is designed for, as the RMS of the change of the one-step prediction error between new samples (estimated over 0.1 s, the median over x y z, the attitude, the joints): where the measured noise is below it the band quickens by (design / noise)^(1/2), up to 1000x, towards the paper&apos;s observer (L raised up to 6), and the STA&apos;s bandwidth with it up to 10 rad/s. 0 (default) = the band as designed whatever the noise; channel 3 (z)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="observer_noise_design[4]" valueReference="384" description="Sensor noise the observer&apos;s linear band is designed for, as the RMS of the change of the one-step prediction error between new samples (estimated over 0.1 s, the median over x y z, the attitude, the joints): where the measured noise is below it the band quickens by (design / noise)^(1/2), up to 1000x, towards the paper&apos;s observer (L raised up to 6), and the STA&apos;s bandwidth with it up to 10 rad/s. 0 (default) = the band as designed whatever the noise; channel 4 (phi)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="observer_noise_design[5]" valueReference="385" description="Sensor noise the observer&apos;s linear band is designed for, as the RMS of the change of the one-step prediction error between new samples (estimated over 0.1 s, the median over x y z, the attitude, the joints): where the measured noise is below it the band quickens by (design / noise)^(1/2), up to 1000x, towards the paper&apos;s observer (L raised up to 6), and the STA&apos;s bandwidth with it up to 10 rad/s. 0 (default) = the band as designed whatever the noise; channel 5 (theta)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="observer_noise_design[6]" valueReference="386" description="Sensor noise the observer&apos;s linear band is designed for, as the RMS of the change of the one-step prediction error between new samples (estimated over 0.1 s, the median over x y z, the attitude, the joints): where the measured noise is below it the band quickens by (design / noise)^(1/2), up to 1000x, towards the paper&apos;s observer (L raised up to 6), and the STA&apos;s bandwidth with it up to 10 rad/s. 0 (default) = the band as designed whatever the noise; channel 6 (psi)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="observer_noise_design[7]" valueReference="387" description="Sensor noise the observer&apos;s linear band is designed for, as the RMS of the change of the one-step prediction error between new samples (estimated over 0.1 s, the median over x y z, the attitude, the joints): where the measured noise is below it the band quickens by (design / noise)^(1/2), up to 1000x, towards the paper&apos;s observer (L raised up to 6), and the STA&apos;s bandwidth with it up to 10 rad/s. 0 (default) = the band as designed whatever the noise; channel 7 (q1)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="observer_noise_design[8]" valueReference="388" description="Sensor noise the observer&apos;s linear band is designed for, as the RMS of the change of the one-step prediction error between new samples (estimated over 0.1 s, the median over x y z, the attitude, the joints): where the measured noise is below it the band quickens by (design / noise)^(1/2), up to 1000x, towards the paper&apos;s observer (L raised up to 6), and the STA&apos;s bandwidth with it up to 10 rad/s. 0 (default) = the band as designed whatever the noise; channel 8 (q2)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="observer_noise_design[9]" valueReference="389" description="Sensor noise the observer&apos;s linear band is designed for, as the RMS of the change of the one-step prediction error between new samples (estimated over 0.1 s, the median over x y z, the attitude, the joints): where the measured noise is below it the band quickens by (design / noise)^(1/2), up to 1000x, towards the paper&apos;s observer (L raised up to 6), and the STA&apos;s bandwidth with it up to 10 rad/s. 0 (default) = the band as designed whatever the noise; channel 9 (q3)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="observer_noise_design[10]" valueReference="390" description="Sensor noise the observer&apos;s linear band is designed for, as the RMS of the change of the one-step prediction error between new samples (estimated over 0.1 s, the median over x y z, the attitude, the joints): where the measured noise is below it the band quickens by (design / noise)^(1/2), up to 1000x, towards the paper&apos;s observer (L raised up to 6), and the STA&apos;s bandwidth with it up to 10 rad/s. 0 (default) = the band as designed whatever the noise; channel 10 (q4)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="observer_noise_design[11]" valueReference="391" description="Sensor noise the observer&apos;s linear band is designed for, as the RMS of the change of the one-step prediction error between new samples (estimated over 0.1 s, the median over x y z, the attitude, the joints): where the measured noise is below it the band quickens by (design / noise)^(1/2), up to 1000x, towards the paper&apos;s observer (L raised up to 6), and the STA&apos;s bandwidth with it up to 10 rad/s. 0 (default) = the band as designed whatever the noise; channel 11 (q5)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="observer_noise_design[12]" valueReference="392" description="Sensor noise the observer&apos;s linear band is designed for, as the RMS of the change of the one-step prediction error between new samples (estimated over 0.1 s, the median over x y z, the attitude, the joints): where the measured noise is below it the band quickens by (design / noise)^(1/2), up to 1000x, towards the paper&apos;s observer (L raised up to 6), and the STA&apos;s bandwidth with it up to 10 rad/s. 0 (default) = the band as designed whatever the noise; channel 12 (q6)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="observer_noise_design[13]" valueReference="393" description="Sensor noise the observer&apos;s linear band is designed for, as the RMS of the change of the one-step prediction error between new samples (estimated over 0.1 s, the median over x y z, the attitude, the joints): where the measured noise is below it the band quickens by (design / noise)^(1/2), up to 1000x, towards the paper&apos;s observer (L raised up to 6), and the STA&apos;s bandwidth with it up to 10 rad/s. 0 (default) = the band as designed whatever the noise; channel 13 (q7)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="observer_noise_design[14]" valueReference="394" description="Sensor noise the observer&apos;s linear band is designed for, as the RMS of the change of the one-step prediction error between new samples (estimated over 0.1 s, the median over x y z, the attitude, the joints): where the measured noise is below it the band quickens by (design / noise)^(1/2), up to 1000x, towards the paper&apos;s observer (L raised up to 6), and the STA&apos;s bandwidth with it up to 10 rad/s. 0 (default) = the band as designed whatever the noise; channel 14 (q8)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="output_delay_steps" valueReference="0" description="Steps between an output and the step over which the plant applies it: 0 = Gauss-Seidel master stepping the controller first, 1 = Jacobi master (the STA then acts on sigma predicted one step ahead by (22), and, with observer_force_source = 0, the observer is fed the output of two steps back), -1 = detect it every step from which output the measured forces echo (default; needs observer_force_source = 1; with the measured-force inputs not connected it falls back to 0)" causality="parameter" variability="fixed">
      <Integer min="-1" max="1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="observer_force_source" valueReference="1" description="Force the observer&apos;s J M^-1 tau of (10) is computed from: 0 = the controller&apos;s own outputs, delayed by output_delay_steps (needs only xi connected); 1 = the inputs thrust_measured and tau_q_measured (default: connect them from the plant&apos;s thrust_applied and tau_q_applied: right in any master ordering, Jacobi or Gauss-Seidel, and with thruster lag; while they stay exactly 0 as the controller commands non-zero forces, i.e. not connected, the controller uses its own outputs and says so once)" causality="parameter" variability="fixed">
      <Integer min="0" max="1" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="measurement_gate_samples" valueReference="2" description="Consecutive samples the measurement gate may replace; the next one restarts the observer and the reference at the measurement, with a warning" causality="parameter" variability="fixed">
      <Integer min="0" max="1000" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="control_law" valueReference="3" description="Law on the observer&apos;s tracking error inside (21): 0 = the paper&apos;s adaptive super-twisting algorithm (default), 1 = the baseline computed-torque PD (gains pd_kp, pd_kd) with the same reference, observer, model terms and allocation" causality="parameter" variability="fixed">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="anti_windup" valueReference="4" description="Super-twisting on a step whose command the allocation clipped: 0 = nothing, 1 = alpha held and v takes the acceleration deficit (default), 2 = alpha held and v bled towards 0 at 15/s (the real-robot settings: with 1 a clipped thruster writes its coupled deficit into every channel&apos;s v, and a 0.5 m/s current loses 4 of 8 directions; left to integrate, v winds up under long saturation)" causality="parameter" variability="fixed">
      <Integer min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="thruster_fault_detection" valueReference="5" description="1 = estimate each thruster&apos;s effectiveness from thrust_measured (a least-squares fit of applied on commanded force over the last 0.2 s) and, once one delivers less than half its command, allocate with its effective force (a dead one is left out) and say so; the real-robot settings. 0 (default) = the allocation counts on every thruster. Needs observer_force_source = 1 with the inputs connected" causality="parameter" variability="fixed">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="observer_start_from_model" valueReference="0" description="Start the observer&apos;s x3_hat at the controller model&apos;s acceleration at rest, -J M^-1 g(xi) (gravity and buoyancy), instead of 0: x3_hat moves at most k3 = 6 L per second, and from 0 it needs ~50 ms to learn the bent shape&apos;s roll acceleration while the thrusters saturate. The paper gives no initial estimate" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="observer_model" valueReference="1" description="Give the observer and the law (21) the controller model&apos;s dynamics: the observer&apos;s known input is J M^-1 (tau - C zeta - D zeta - g) + J_dot zeta at the estimate, so x3_hat estimates only what the model does not know, and M, J and T are evaluated at the estimate x1_hat instead of the raw sample (a filtered configuration for noisy sensors). false = the paper&apos;s observer, all but J M^-1 tau in the unknown F" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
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
      <Unknown index="154"/>
      <Unknown index="358"/>
      <Unknown index="359"/>
      <Unknown index="360"/>
      <Unknown index="361"/>
      <Unknown index="362"/>
      <Unknown index="363"/>
      <Unknown index="364"/>
    </Outputs>
    <InitialUnknowns>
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
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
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
      <Unknown index="154"/>
      <Unknown index="358"/>
      <Unknown index="359"/>
      <Unknown index="360"/>
      <Unknown index="361"/>
      <Unknown index="362"/>
      <Unknown index="363"/>
      <Unknown index="364"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
