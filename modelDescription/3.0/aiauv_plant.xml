<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="aiauv_plant" instantiationToken="{9b0b2c0b-ea27-8ed8-b5e0-5eb73ad23ef1}" description="Eelume-class articulated intervention AUV: 9-link floating-base chain (6-DOF base + 8 revolute joints) with added mass, strip-theory drag, gravity and buoyancy, ocean current and 7 thrusters (Borlaug, Pettersen, Gravdahl)" author="AIAUV co-simulation team" version="0.1.0" copyright="AIAUV co-simulation team" license="MIT OR Apache-2.0" generationTool="fmi2-export 0.1.0 (Rust, FMI 3.0 layer)" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="aiauv_plant" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false"/>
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
    <Category name="logStatusWarning" description="Messages of calls that return fmi3Warning (always delivered)"/>
    <Category name="logStatusDiscard" description="Messages of calls that return fmi3Discard (always delivered)"/>
    <Category name="logStatusError" description="Messages of calls that return fmi3Error (always delivered)"/>
    <Category name="logStatusFatal" description="Messages of calls that return fmi3Fatal (always delivered)"/>
    <Category name="logFmiCalls" description="Every FMI function call with its scalar arguments"/>
    <Category name="logAll" description="All messages of every category"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="20.0" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous"/>
    <Float64 name="tau_thr" valueReference="1" description="[1] Commanded force of thruster 1: link 3, +z (down); saturated at thrust_max; [2] Commanded force of thruster 2: link 3, +y (starboard); saturated at thrust_max; [3] Commanded force of thruster 3: link 5, +x (forward), port; saturated at thrust_max; [4] Commanded force of thruster 4: link 5, +x (forward), starboard; saturated at thrust_max; [5] Commanded force of thruster 5: link 5, +z (down); saturated at thrust_max; [6] Commanded force of thruster 6: link 7, +y (starboard); saturated at thrust_max; [7] Commanded force of thruster 7: link 7, +z (down); saturated at thrust_max" causality="input" variability="continuous" unit="N" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="tau_q" valueReference="2" description="[1] Commanded torque of the motor of joint 1; saturated at tau_q_max[1]; [2] Commanded torque of the motor of joint 2; saturated at tau_q_max[2]; [3] Commanded torque of the motor of joint 3; saturated at tau_q_max[3]; [4] Commanded torque of the motor of joint 4; saturated at tau_q_max[4]; [5] Commanded torque of the motor of joint 5; saturated at tau_q_max[5]; [6] Commanded torque of the motor of joint 6; saturated at tau_q_max[6]; [7] Commanded torque of the motor of joint 7; saturated at tau_q_max[7]; [8] Commanded torque of the motor of joint 8; saturated at tau_q_max[8]" causality="input" variability="continuous" unit="N.m" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="current_ned" valueReference="3" description="[1] Ocean current velocity, north component (NED), constant and irrotational; [2] Ocean current velocity, east component (NED), constant and irrotational; [3] Ocean current velocity, down component (NED), constant and irrotational" causality="input" variability="continuous" unit="m/s" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="eta1" valueReference="4" description="base position (NED): [1] x, base position north (NED); [2] y, base position east (NED); [3] z, base position down (NED)" causality="output" variability="continuous" initial="calculated" unit="m">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="eta2" valueReference="5" description="base orientation (Euler angles): [1] phi, base roll (R = Rz(psi) Ry(theta) Rx(phi)); [2] theta, base pitch; [3] psi, base yaw, continuous (no +-pi jumps)" causality="output" variability="continuous" initial="calculated" unit="rad">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="q" valueReference="6" description="joint angles: [1] q1, joint 1 (z axis of link 1); [2] q2, joint 2 (y axis of link 2); [3] q3, joint 3 (z axis of link 3); [4] q4, joint 4 (y axis of link 4); [5] q5, joint 5 (z axis of link 5); [6] q6, joint 6 (y axis of link 6); [7] q7, joint 7 (z axis of link 7); [8] q8, joint 8 (y axis of link 8)" causality="output" variability="continuous" initial="calculated" unit="rad">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="nu1" valueReference="7" description="base linear velocity (body frame): [1] u, base surge velocity (body frame); [2] v, base sway velocity (body frame); [3] w, base heave velocity (body frame)" causality="output" variability="continuous" initial="calculated" unit="m/s">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="nu2" valueReference="8" description="base angular velocity (body frame): [1] p, base roll rate (body frame); [2] q, base pitch rate (body frame); [3] r, base yaw rate (body frame)" causality="output" variability="continuous" initial="calculated" unit="rad/s">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="dq" valueReference="9" description="joint rates: [1] dq1, joint 1 rate; [2] dq2, joint 2 rate; [3] dq3, joint 3 rate; [4] dq4, joint 4 rate; [5] dq5, joint 5 rate; [6] dq6, joint 6 rate; [7] dq7, joint 7 rate; [8] dq8, joint 8 rate" causality="output" variability="continuous" initial="calculated" unit="rad/s">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="ee_position" valueReference="10" description="[1] End-effector (head tip) position, north (NED); [2] End-effector (head tip) position, east (NED); [3] End-effector (head tip) position, down (NED)" causality="output" variability="continuous" initial="calculated" unit="m">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="ee_euler" valueReference="11" description="[1] End-effector orientation, roll phi; [2] End-effector orientation, pitch theta; [3] End-effector orientation, yaw psi (continuous)" causality="output" variability="continuous" initial="calculated" unit="rad">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="thrust_applied" valueReference="12" description="[1] Force thruster 1: link 3, +z (down) applies now (after saturation and lag); [2] Force thruster 2: link 3, +y (starboard) applies now (after saturation and lag); [3] Force thruster 3: link 5, +x (forward), port applies now (after saturation and lag); [4] Force thruster 4: link 5, +x (forward), starboard applies now (after saturation and lag); [5] Force thruster 5: link 5, +z (down) applies now (after saturation and lag); [6] Force thruster 6: link 7, +y (starboard) applies now (after saturation and lag); [7] Force thruster 7: link 7, +z (down) applies now (after saturation and lag)" causality="output" variability="continuous" initial="calculated" unit="N">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="tau_q_applied" valueReference="13" description="[1] Torque joint 1 motor applies now (the input tau_q[1] saturated at tau_q_max[1]; with thrust_applied, what a controller&apos;s observer needs whatever the master&apos;s ordering); [2] Torque joint 2 motor applies now (the input tau_q[2] saturated at tau_q_max[2]; with thrust_applied, what a controller&apos;s observer needs whatever the master&apos;s ordering); [3] Torque joint 3 motor applies now (the input tau_q[3] saturated at tau_q_max[3]; with thrust_applied, what a controller&apos;s observer needs whatever the master&apos;s ordering); [4] Torque joint 4 motor applies now (the input tau_q[4] saturated at tau_q_max[4]; with thrust_applied, what a controller&apos;s observer needs whatever the master&apos;s ordering); [5] Torque joint 5 motor applies now (the input tau_q[5] saturated at tau_q_max[5]; with thrust_applied, what a controller&apos;s observer needs whatever the master&apos;s ordering); [6] Torque joint 6 motor applies now (the input tau_q[6] saturated at tau_q_max[6]; with thrust_applied, what a controller&apos;s observer needs whatever the master&apos;s ordering); [7] Torque joint 7 motor applies now (the input tau_q[7] saturated at tau_q_max[7]; with thrust_applied, what a controller&apos;s observer needs whatever the master&apos;s ordering); [8] Torque joint 8 motor applies now (the input tau_q[8] saturated at tau_q_max[8]; with thrust_applied, what a controller&apos;s observer needs whatever the master&apos;s ordering)" causality="output" variability="continuous" initial="calculated" unit="N.m">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="energy" valueReference="14" description="Kinetic energy (rigid body + added mass) plus potential energy of gravity and buoyancy" causality="output" variability="continuous" initial="calculated" unit="J"/>
    <Float64 name="eta1_0" valueReference="15" description="Initial base position (NED): [1] Initial value of x, base position north (NED); [2] Initial value of y, base position east (NED); [3] Initial value of z, base position down (NED)" causality="parameter" variability="fixed" unit="m" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="eta2_0" valueReference="16" description="Initial base orientation (Euler angles): [1] Initial value of phi, base roll (R = Rz(psi) Ry(theta) Rx(phi)); [2] Initial value of theta, base pitch; [3] Initial value of psi, base yaw, continuous (no +-pi jumps)" causality="parameter" variability="fixed" unit="rad" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="q_0" valueReference="17" description="Initial joint angles: [1] Initial value of q1, joint 1 (z axis of link 1); [2] Initial value of q2, joint 2 (y axis of link 2); [3] Initial value of q3, joint 3 (z axis of link 3); [4] Initial value of q4, joint 4 (y axis of link 4); [5] Initial value of q5, joint 5 (z axis of link 5); [6] Initial value of q6, joint 6 (y axis of link 6); [7] Initial value of q7, joint 7 (z axis of link 7); [8] Initial value of q8, joint 8 (y axis of link 8)" causality="parameter" variability="fixed" unit="rad" start="0.35 -0.25 0.3 0.25 -0.3 -0.2 0.25 0.2">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="nu1_0" valueReference="18" description="Initial base linear velocity (body frame): [1] Initial value of u, base surge velocity (body frame); [2] Initial value of v, base sway velocity (body frame); [3] Initial value of w, base heave velocity (body frame)" causality="parameter" variability="fixed" unit="m/s" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="nu2_0" valueReference="19" description="Initial base angular velocity (body frame): [1] Initial value of p, base roll rate (body frame); [2] Initial value of q, base pitch rate (body frame); [3] Initial value of r, base yaw rate (body frame)" causality="parameter" variability="fixed" unit="rad/s" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="dq_0" valueReference="20" description="Initial joint rates: [1] Initial value of dq1, joint 1 rate; [2] Initial value of dq2, joint 2 rate; [3] Initial value of dq3, joint 3 rate; [4] Initial value of dq4, joint 4 rate; [5] Initial value of dq5, joint 5 rate; [6] Initial value of dq6, joint 6 rate; [7] Initial value of dq7, joint 7 rate; [8] Initial value of dq8, joint 8 rate" causality="parameter" variability="fixed" unit="rad/s" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="link_length" valueReference="21" description="[1] Length of link 1 (paper Table 1); [2] Length of link 2 (paper Table 1); [3] Length of link 3 (paper Table 1); [4] Length of link 4 (paper Table 1); [5] Length of link 5 (paper Table 1); [6] Length of link 6 (paper Table 1); [7] Length of link 7 (paper Table 1); [8] Length of link 8 (paper Table 1); [9] Length of link 9 (paper Table 1)" causality="parameter" variability="fixed" unit="m" start="0.62 0.104 0.584 0.104 0.726 0.104 0.584 0.104 0.37">
      <Dimension start="9"/>
    </Float64>
    <Float64 name="link_volume" valueReference="22" description="[1] Displaced volume of link 1 (paper Table 1 corrected: its volumes are 10x too large); [2] Displaced volume of link 2 (paper Table 1 corrected: its volumes are 10x too large); [3] Displaced volume of link 3 (paper Table 1 corrected: its volumes are 10x too large); [4] Displaced volume of link 4 (paper Table 1 corrected: its volumes are 10x too large); [5] Displaced volume of link 5 (paper Table 1 corrected: its volumes are 10x too large); [6] Displaced volume of link 6 (paper Table 1 corrected: its volumes are 10x too large); [7] Displaced volume of link 7 (paper Table 1 corrected: its volumes are 10x too large); [8] Displaced volume of link 8 (paper Table 1 corrected: its volumes are 10x too large); [9] Displaced volume of link 9 (paper Table 1 corrected: its volumes are 10x too large)" causality="parameter" variability="fixed" unit="m3" start="0.0143 0.006 0.0127 0.006 0.0098 0.006 0.0127 0.006 0.0078">
      <Dimension start="9"/>
    </Float64>
    <Float64 name="rho" valueReference="23" description="Water density" causality="parameter" variability="fixed" unit="kg/m3" start="1025.0"/>
    <Float64 name="gravity" valueReference="24" description="Acceleration of gravity (+z in NED)" causality="parameter" variability="fixed" unit="m/s2" start="9.81"/>
    <Float64 name="radius" valueReference="25" description="Radius of every module (cylinder)" causality="parameter" variability="fixed" unit="m" start="0.085"/>
    <Float64 name="buoyancy_ratio" valueReference="26" description="Buoyancy over weight of every module: 1 = neutrally buoyant, 0 = no buoyancy" causality="parameter" variability="fixed" start="1.0"/>
    <Float64 name="cg_below_cb" valueReference="27" description="Distance of each link&apos;s centre of gravity below its centre of buoyancy (link z axis)" causality="parameter" variability="fixed" unit="m" start="0.015"/>
    <Float64 name="added_mass_axial" valueReference="28" description="Axial added-mass coefficient alpha: A11 = alpha*rho*pi*r^2*L" causality="parameter" variability="fixed" start="0.1"/>
    <Float64 name="added_mass_ca" valueReference="29" description="Transverse added-mass coefficient Ca of the cylinder (sway, heave, pitch, yaw)" causality="parameter" variability="fixed" start="1.0"/>
    <Float64 name="drag_cross_cd" valueReference="30" description="Quadratic cross-flow drag coefficient Cd (force per metre 1/2 rho 2r Cd |v_perp| v_perp)" causality="parameter" variability="fixed" start="1.0"/>
    <Float64 name="drag_cross_linear" valueReference="31" description="Linear cross-flow damping per metre of link" causality="parameter" variability="fixed" unit="N.s/m2" start="1.0"/>
    <Float64 name="skin_friction_cf" valueReference="32" description="Axial skin-friction coefficient on the wetted surface of every link" causality="parameter" variability="fixed" start="0.004"/>
    <Float64 name="axial_form_cd" valueReference="33" description="Axial form-drag coefficient of the two end links" causality="parameter" variability="fixed" start="0.2"/>
    <Float64 name="roll_damping_quadratic" valueReference="34" description="Quadratic roll damping k per metre of link: roll moment -k L |p| p on a link of length L" causality="parameter" variability="fixed" unit="N.s2" start="0.008"/>
    <Float64 name="roll_damping_linear" valueReference="35" description="Linear roll damping d per metre of link: roll moment -d L p on a link of length L" causality="parameter" variability="fixed" unit="N.s" start="0.01"/>
    <Float64 name="thrust_max" valueReference="36" description="Saturation of every thruster force" causality="parameter" variability="fixed" unit="N" start="50.0"/>
    <Float64 name="thruster_time_constant" valueReference="37" description="First-order thruster lag time constant (0 = ideal thrusters)" causality="parameter" variability="fixed" unit="s" start="0.0"/>
    <Float64 name="dt_internal" valueReference="38" description="Largest internal RK4 step; each communication step is split into equal sub-steps no longer than this" causality="parameter" variability="fixed" unit="s" min="1e-7" start="0.001"/>
    <Float64 name="energy_relative" valueReference="39" description="Energy of the motion relative to the water: 1/2 nu_r^T M nu_r (rigid body + added mass, nu_r the velocity relative to the current of the last step, or the initial current_ned) plus the same potential energy as energy; constant without dissipation and inputs in a constant current (energy is not: it uses absolute velocities)" causality="output" variability="continuous" initial="calculated" unit="J"/>
    <Float64 name="tau_q_max" valueReference="40" description="[1] Torque limit of the motor of joint 1: the applied torque saturates at +-tau_q_max; [2] Torque limit of the motor of joint 2: the applied torque saturates at +-tau_q_max; [3] Torque limit of the motor of joint 3: the applied torque saturates at +-tau_q_max; [4] Torque limit of the motor of joint 4: the applied torque saturates at +-tau_q_max; [5] Torque limit of the motor of joint 5: the applied torque saturates at +-tau_q_max; [6] Torque limit of the motor of joint 6: the applied torque saturates at +-tau_q_max; [7] Torque limit of the motor of joint 7: the applied torque saturates at +-tau_q_max; [8] Torque limit of the motor of joint 8: the applied torque saturates at +-tau_q_max" causality="parameter" variability="fixed" unit="N.m" start="20.0 20.0 20.0 20.0 20.0 20.0 20.0 20.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="eta1_measured" valueReference="41" description="Measured base position (NED): [1] Measured x, base position north (NED): xi[1] of xi_latency ago + xi_bias[1] + a Gauss-Markov drift (xi_drift_std[1], xi_drift_time) + white noise of std xi_noise_std[1], rounded to xi_quantum[1], sampled every xi_sample_period[1] (0 = every step) and held (a dropped sample holds the last value); equal to xi[1] with the default (zero) sensor parameters; [2] Measured y, base position east (NED): xi[2] of xi_latency ago + xi_bias[2] + a Gauss-Markov drift (xi_drift_std[2], xi_drift_time) + white noise of std xi_noise_std[2], rounded to xi_quantum[2], sampled every xi_sample_period[2] (0 = every step) and held (a dropped sample holds the last value); equal to xi[2] with the default (zero) sensor parameters; [3] Measured z, base position down (NED): xi[3] of xi_latency ago + xi_bias[3] + a Gauss-Markov drift (xi_drift_std[3], xi_drift_time) + white noise of std xi_noise_std[3], rounded to xi_quantum[3], sampled every xi_sample_period[3] (0 = every step) and held (a dropped sample holds the last value); equal to xi[3] with the default (zero) sensor parameters" causality="output" variability="continuous" initial="calculated" unit="m">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="eta2_measured" valueReference="42" description="Measured base orientation (Euler angles): [1] Measured phi, base roll (R = Rz(psi) Ry(theta) Rx(phi)): xi[4] of xi_latency ago + xi_bias[4] + a Gauss-Markov drift (xi_drift_std[4], xi_drift_time) + white noise of std xi_noise_std[4], rounded to xi_quantum[4], sampled every xi_sample_period[4] (0 = every step) and held (a dropped sample holds the last value); equal to xi[4] with the default (zero) sensor parameters; [2] Measured theta, base pitch: xi[5] of xi_latency ago + xi_bias[5] + a Gauss-Markov drift (xi_drift_std[5], xi_drift_time) + white noise of std xi_noise_std[5], rounded to xi_quantum[5], sampled every xi_sample_period[5] (0 = every step) and held (a dropped sample holds the last value); equal to xi[5] with the default (zero) sensor parameters; [3] Measured psi, base yaw, continuous (no +-pi jumps): xi[6] of xi_latency ago + xi_bias[6] + a Gauss-Markov drift (xi_drift_std[6], xi_drift_time) + white noise of std xi_noise_std[6], rounded to xi_quantum[6], sampled every xi_sample_period[6] (0 = every step) and held (a dropped sample holds the last value); equal to xi[6] with the default (zero) sensor parameters" causality="output" variability="continuous" initial="calculated" unit="rad">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="q_measured" valueReference="43" description="Measured joint angles: [1] Measured q1, joint 1 (z axis of link 1): xi[7] of xi_latency ago + xi_bias[7] + a Gauss-Markov drift (xi_drift_std[7], xi_drift_time) + white noise of std xi_noise_std[7], rounded to xi_quantum[7], sampled every xi_sample_period[7] (0 = every step) and held (a dropped sample holds the last value); equal to xi[7] with the default (zero) sensor parameters; [2] Measured q2, joint 2 (y axis of link 2): xi[8] of xi_latency ago + xi_bias[8] + a Gauss-Markov drift (xi_drift_std[8], xi_drift_time) + white noise of std xi_noise_std[8], rounded to xi_quantum[8], sampled every xi_sample_period[8] (0 = every step) and held (a dropped sample holds the last value); equal to xi[8] with the default (zero) sensor parameters; [3] Measured q3, joint 3 (z axis of link 3): xi[9] of xi_latency ago + xi_bias[9] + a Gauss-Markov drift (xi_drift_std[9], xi_drift_time) + white noise of std xi_noise_std[9], rounded to xi_quantum[9], sampled every xi_sample_period[9] (0 = every step) and held (a dropped sample holds the last value); equal to xi[9] with the default (zero) sensor parameters; [4] Measured q4, joint 4 (y axis of link 4): xi[10] of xi_latency ago + xi_bias[10] + a Gauss-Markov drift (xi_drift_std[10], xi_drift_time) + white noise of std xi_noise_std[10], rounded to xi_quantum[10], sampled every xi_sample_period[10] (0 = every step) and held (a dropped sample holds the last value); equal to xi[10] with the default (zero) sensor parameters; [5] Measured q5, joint 5 (z axis of link 5): xi[11] of xi_latency ago + xi_bias[11] + a Gauss-Markov drift (xi_drift_std[11], xi_drift_time) + white noise of std xi_noise_std[11], rounded to xi_quantum[11], sampled every xi_sample_period[11] (0 = every step) and held (a dropped sample holds the last value); equal to xi[11] with the default (zero) sensor parameters; [6] Measured q6, joint 6 (y axis of link 6): xi[12] of xi_latency ago + xi_bias[12] + a Gauss-Markov drift (xi_drift_std[12], xi_drift_time) + white noise of std xi_noise_std[12], rounded to xi_quantum[12], sampled every xi_sample_period[12] (0 = every step) and held (a dropped sample holds the last value); equal to xi[12] with the default (zero) sensor parameters; [7] Measured q7, joint 7 (z axis of link 7): xi[13] of xi_latency ago + xi_bias[13] + a Gauss-Markov drift (xi_drift_std[13], xi_drift_time) + white noise of std xi_noise_std[13], rounded to xi_quantum[13], sampled every xi_sample_period[13] (0 = every step) and held (a dropped sample holds the last value); equal to xi[13] with the default (zero) sensor parameters; [8] Measured q8, joint 8 (y axis of link 8): xi[14] of xi_latency ago + xi_bias[14] + a Gauss-Markov drift (xi_drift_std[14], xi_drift_time) + white noise of std xi_noise_std[14], rounded to xi_quantum[14], sampled every xi_sample_period[14] (0 = every step) and held (a dropped sample holds the last value); equal to xi[14] with the default (zero) sensor parameters" causality="output" variability="continuous" initial="calculated" unit="rad">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="eta1_noise_std" valueReference="44" description="Noise standard deviation of the measured base position (NED): [1] Standard deviation of the white Gaussian noise on xi_measured[1] (x); [2] Standard deviation of the white Gaussian noise on xi_measured[2] (y); [3] Standard deviation of the white Gaussian noise on xi_measured[3] (z)" causality="parameter" variability="fixed" unit="m" min="0.0" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="eta2_noise_std" valueReference="45" description="Noise standard deviation of the measured base orientation (Euler angles): [1] Standard deviation of the white Gaussian noise on xi_measured[4] (phi); [2] Standard deviation of the white Gaussian noise on xi_measured[5] (theta); [3] Standard deviation of the white Gaussian noise on xi_measured[6] (psi)" causality="parameter" variability="fixed" unit="rad" min="0.0" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="q_noise_std" valueReference="46" description="Noise standard deviation of the measured joint angles: [1] Standard deviation of the white Gaussian noise on xi_measured[7] (q1); [2] Standard deviation of the white Gaussian noise on xi_measured[8] (q2); [3] Standard deviation of the white Gaussian noise on xi_measured[9] (q3); [4] Standard deviation of the white Gaussian noise on xi_measured[10] (q4); [5] Standard deviation of the white Gaussian noise on xi_measured[11] (q5); [6] Standard deviation of the white Gaussian noise on xi_measured[12] (q6); [7] Standard deviation of the white Gaussian noise on xi_measured[13] (q7); [8] Standard deviation of the white Gaussian noise on xi_measured[14] (q8)" causality="parameter" variability="fixed" unit="rad" min="0.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="eta1_bias" valueReference="47" description="Bias of the measured base position (NED): [1] Constant bias of xi_measured[1] (x); [2] Constant bias of xi_measured[2] (y); [3] Constant bias of xi_measured[3] (z)" causality="parameter" variability="fixed" unit="m" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="eta2_bias" valueReference="48" description="Bias of the measured base orientation (Euler angles): [1] Constant bias of xi_measured[4] (phi); [2] Constant bias of xi_measured[5] (theta); [3] Constant bias of xi_measured[6] (psi)" causality="parameter" variability="fixed" unit="rad" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="q_bias" valueReference="49" description="Bias of the measured joint angles: [1] Constant bias of xi_measured[7] (q1); [2] Constant bias of xi_measured[8] (q2); [3] Constant bias of xi_measured[9] (q3); [4] Constant bias of xi_measured[10] (q4); [5] Constant bias of xi_measured[11] (q5); [6] Constant bias of xi_measured[12] (q6); [7] Constant bias of xi_measured[13] (q7); [8] Constant bias of xi_measured[14] (q8)" causality="parameter" variability="fixed" unit="rad" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="eta1_quantum" valueReference="50" description="Quantisation step of the measured base position (NED): [1] Quantisation step of xi_measured[1] (x): the value is rounded to the nearest multiple; 0 = none; [2] Quantisation step of xi_measured[2] (y): the value is rounded to the nearest multiple; 0 = none; [3] Quantisation step of xi_measured[3] (z): the value is rounded to the nearest multiple; 0 = none" causality="parameter" variability="fixed" unit="m" min="0.0" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="eta2_quantum" valueReference="51" description="Quantisation step of the measured base orientation (Euler angles): [1] Quantisation step of xi_measured[4] (phi): the value is rounded to the nearest multiple; 0 = none; [2] Quantisation step of xi_measured[5] (theta): the value is rounded to the nearest multiple; 0 = none; [3] Quantisation step of xi_measured[6] (psi): the value is rounded to the nearest multiple; 0 = none" causality="parameter" variability="fixed" unit="rad" min="0.0" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="q_quantum" valueReference="52" description="Quantisation step of the measured joint angles: [1] Quantisation step of xi_measured[7] (q1): the value is rounded to the nearest multiple; 0 = none; [2] Quantisation step of xi_measured[8] (q2): the value is rounded to the nearest multiple; 0 = none; [3] Quantisation step of xi_measured[9] (q3): the value is rounded to the nearest multiple; 0 = none; [4] Quantisation step of xi_measured[10] (q4): the value is rounded to the nearest multiple; 0 = none; [5] Quantisation step of xi_measured[11] (q5): the value is rounded to the nearest multiple; 0 = none; [6] Quantisation step of xi_measured[12] (q6): the value is rounded to the nearest multiple; 0 = none; [7] Quantisation step of xi_measured[13] (q7): the value is rounded to the nearest multiple; 0 = none; [8] Quantisation step of xi_measured[14] (q8): the value is rounded to the nearest multiple; 0 = none" causality="parameter" variability="fixed" unit="rad" min="0.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="xi_dropout_probability" valueReference="53" description="Probability that a sample of xi_measured is dropped: every element then holds the last measured value (the initial sample is never dropped)" causality="parameter" variability="fixed" min="0.0" max="1.0" start="0.0"/>
    <Float64 name="thruster_failure_time" valueReference="54" description="Time from which thruster thruster_failure_index delivers only thruster_failure_factor x its force (a step that contains it is split there)" causality="parameter" variability="fixed" unit="s" start="0.0"/>
    <Float64 name="thruster_failure_factor" valueReference="55" description="Fraction of its (saturated, lagged) force the failed thruster delivers: 0 = stuck at zero force, 0.5 = half; thrust_applied shows it, the controller is not told" causality="parameter" variability="fixed" min="0.0" max="1.0" start="0.0"/>
    <Float64 name="eta1_sample_period" valueReference="56" description="Sample period of the measured base position (NED): [1] Sample period of xi_measured[1] (x): a sample at the first communication point at or after each start time + j x period, held until the next; 0 = every step; [2] Sample period of xi_measured[2] (y): a sample at the first communication point at or after each start time + j x period, held until the next; 0 = every step; [3] Sample period of xi_measured[3] (z): a sample at the first communication point at or after each start time + j x period, held until the next; 0 = every step" causality="parameter" variability="fixed" unit="s" min="0.0" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="eta2_sample_period" valueReference="57" description="Sample period of the measured base orientation (Euler angles): [1] Sample period of xi_measured[4] (phi): a sample at the first communication point at or after each start time + j x period, held until the next; 0 = every step; [2] Sample period of xi_measured[5] (theta): a sample at the first communication point at or after each start time + j x period, held until the next; 0 = every step; [3] Sample period of xi_measured[6] (psi): a sample at the first communication point at or after each start time + j x period, held until the next; 0 = every step" causality="parameter" variability="fixed" unit="s" min="0.0" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="q_sample_period" valueReference="58" description="Sample period of the measured joint angles: [1] Sample period of xi_measured[7] (q1): a sample at the first communication point at or after each start time + j x period, held until the next; 0 = every step; [2] Sample period of xi_measured[8] (q2): a sample at the first communication point at or after each start time + j x period, held until the next; 0 = every step; [3] Sample period of xi_measured[9] (q3): a sample at the first communication point at or after each start time + j x period, held until the next; 0 = every step; [4] Sample period of xi_measured[10] (q4): a sample at the first communication point at or after each start time + j x period, held until the next; 0 = every step; [5] Sample period of xi_measured[11] (q5): a sample at the first communication point at or after each start time + j x period, held until the next; 0 = every step; [6] Sample period of xi_measured[12] (q6): a sample at the first communication point at or after each start time + j x period, held until the next; 0 = every step; [7] Sample period of xi_measured[13] (q7): a sample at the first communication point at or after each start time + j x period, held until the next; 0 = every step; [8] Sample period of xi_measured[14] (q8): a sample at the first communication point at or after each start time + j x period, held until the next; 0 = every step" causality="parameter" variability="fixed" unit="s" min="0.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="xi_latency" valueReference="59" description="Latency of xi_measured: the reading reported is of xi at the latest communication point at or before xi_latency ago (at most 255 steps)" causality="parameter" variability="fixed" unit="s" min="0.0" start="0.0"/>
    <Float64 name="eta1_drift_std" valueReference="60" description="Drift standard deviation of the measured base position (NED): [1] Stationary standard deviation of the first-order Gauss-Markov drift on xi_measured[1] (x); 0 = none; [2] Stationary standard deviation of the first-order Gauss-Markov drift on xi_measured[2] (y); 0 = none; [3] Stationary standard deviation of the first-order Gauss-Markov drift on xi_measured[3] (z); 0 = none" causality="parameter" variability="fixed" unit="m" min="0.0" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="eta2_drift_std" valueReference="61" description="Drift standard deviation of the measured base orientation (Euler angles): [1] Stationary standard deviation of the first-order Gauss-Markov drift on xi_measured[4] (phi); 0 = none; [2] Stationary standard deviation of the first-order Gauss-Markov drift on xi_measured[5] (theta); 0 = none; [3] Stationary standard deviation of the first-order Gauss-Markov drift on xi_measured[6] (psi); 0 = none" causality="parameter" variability="fixed" unit="rad" min="0.0" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="q_drift_std" valueReference="62" description="Drift standard deviation of the measured joint angles: [1] Stationary standard deviation of the first-order Gauss-Markov drift on xi_measured[7] (q1); 0 = none; [2] Stationary standard deviation of the first-order Gauss-Markov drift on xi_measured[8] (q2); 0 = none; [3] Stationary standard deviation of the first-order Gauss-Markov drift on xi_measured[9] (q3); 0 = none; [4] Stationary standard deviation of the first-order Gauss-Markov drift on xi_measured[10] (q4); 0 = none; [5] Stationary standard deviation of the first-order Gauss-Markov drift on xi_measured[11] (q5); 0 = none; [6] Stationary standard deviation of the first-order Gauss-Markov drift on xi_measured[12] (q6); 0 = none; [7] Stationary standard deviation of the first-order Gauss-Markov drift on xi_measured[13] (q7); 0 = none; [8] Stationary standard deviation of the first-order Gauss-Markov drift on xi_measured[14] (q8); 0 = none" causality="parameter" variability="fixed" unit="rad" min="0.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="xi_drift_time" valueReference="63" description="Correlation time of the Gauss-Markov drift of xi_measured (&gt; 0 when an xi_drift_std is not 0)" causality="parameter" variability="fixed" unit="s" min="0.0" start="0.0"/>
    <Int32 name="quadrature_points" valueReference="64" description="Gauss-Legendre points per link for the cross-flow drag integral" causality="parameter" variability="fixed" min="1" max="8" start="4"/>
    <Int32 name="noise_seed" valueReference="65" description="Seed of the sensor-noise generator (SplitMix64 started at the seed&apos;s 32 bits): the same seed gives the same xi_measured sequence" causality="parameter" variability="fixed" start="0"/>
    <Int32 name="thruster_failure_index" valueReference="66" description="Thruster that fails at thruster_failure_time (1..7, the order of tau_thr); 0 = none" causality="parameter" variability="fixed" min="0" max="7" start="0"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="4"/>
    <Output valueReference="5"/>
    <Output valueReference="6"/>
    <Output valueReference="7"/>
    <Output valueReference="8"/>
    <Output valueReference="9"/>
    <Output valueReference="10"/>
    <Output valueReference="11"/>
    <Output valueReference="12"/>
    <Output valueReference="13"/>
    <Output valueReference="14"/>
    <Output valueReference="39"/>
    <Output valueReference="41"/>
    <Output valueReference="42"/>
    <Output valueReference="43"/>
    <InitialUnknown valueReference="4"/>
    <InitialUnknown valueReference="5"/>
    <InitialUnknown valueReference="6"/>
    <InitialUnknown valueReference="7"/>
    <InitialUnknown valueReference="8"/>
    <InitialUnknown valueReference="9"/>
    <InitialUnknown valueReference="10"/>
    <InitialUnknown valueReference="11"/>
    <InitialUnknown valueReference="12"/>
    <InitialUnknown valueReference="13"/>
    <InitialUnknown valueReference="14"/>
    <InitialUnknown valueReference="39"/>
    <InitialUnknown valueReference="41"/>
    <InitialUnknown valueReference="42"/>
    <InitialUnknown valueReference="43"/>
  </ModelStructure>
</fmiModelDescription>
