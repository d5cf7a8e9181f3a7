<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from fmu/variable_table.cpp by modelDescription/write_model_description; do not edit. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="VirtualHuman"
  guid="{2b92646a-5837-1fa6-488c-1ff9ec34cf11}"
  description="A 70 kg virtual human (6 root + 39 joint DoF) on flat ground that keeps its balance while it reaches with its hands: energy-based two-level prioritized control (Liu et al., ROBIO 2011), CVODE integration"
  version="0.1.0"
  generationTool="VirtualHuman 0.1.0 (fmu/variable_table.cpp)"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="VirtualHuman"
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
    <Unit name="1"/>
    <Unit name="J"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N.m.s/rad"><BaseUnit kg="1" m="2" s="-1" rad="-1"/></Unit>
    <Unit name="N.m/rad"><BaseUnit kg="1" m="2" s="-2" rad="-1"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="N/m1.5"/>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="s/m"><BaseUnit m="-1" s="1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Errors: refused calls and values, failed initialization"/>
    <Category name="logStatusWarning" description="Warnings: a step discarded (integration failed), a QP fallback"/>
    <Category name="logEvents" description="Lifecycle: instantiation, initialization, reset, FMU states"/>
    <Category name="logAll" description="Every call"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.01"/>
  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="com.kp" valueReference="0" description="CoM task stiffness (high priority); at most 2e4: sqrt(kp / 70 kg) = 17 rad/s, well inside what a 10 ms control period tracks" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" min="0" max="2e+04" start="1e+03"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="com.kd" valueReference="1" description="CoM task damping; at most 5e3: damping ratio 2 at the largest com.kp" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0" max="5e+03" start="5e+02"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="hand.kp" valueReference="2" description="Hand task translational stiffness (low priority; ICRA 2011: 400); at most 1e4, 25 times the paper's" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" min="0" max="1e+04" start="4e+02"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="hand.kd" valueReference="3" description="Hand task translational damping (ICRA 2011: 40); at most 1e3" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0" max="1e+03" start="4e+01"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="hand.kp_rot" valueReference="4" description="Hand task rotational stiffness (ICRA 2011: 2); at most 100, 50 times the paper's" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m/rad" min="0" max="1e+02" start="2"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="hand.kd_rot" valueReference="5" description="Hand task rotational damping (ICRA 2011: 0.1); at most 10" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m.s/rad" min="0" max="1e+01" start="0.1"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="waist.kp" valueReference="6" description="Waist (pelvis orientation) task stiffness; at most 2e3: about 40 rad/s on the trunk, inside what the control period tracks" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m/rad" min="0" max="2e+03" start="1e+02"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="waist.kd" valueReference="7" description="Waist task damping; at most 200" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m.s/rad" min="0" max="2e+02" start="1e+01"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="weight.com" valueReference="8" description="QP weight of the CoM task (ICRA 2011: 1e4); the range spans the paper's value by decades and keeps the QP's conditioning workable" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" min="1" max="1e+06" start="1e+04"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="weight.hand" valueReference="9" description="QP weight of each hand task (ICRA 2011: 2000); the range spans the paper's value by decades and keeps the QP's conditioning workable" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" min="0.1" max="1e+05" start="2e+03"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="weight.waist" valueReference="10" description="QP weight of the waist task (ICRA 2011: 1000); the range spans the paper's value by decades and keeps the QP's conditioning workable" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" min="0.1" max="1e+05" start="1e+03"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="weight.contact" valueReference="11" description="QP weight of the contact forces (ICRA 2011: 1); the range spans the paper's value by decades and keeps the QP's conditioning workable" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" min="0.001" max="1e+03" start="1"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="weight.gravity" valueReference="12" description="QP weight of the root's gravity term (ICRA 2011: 1e5); the range spans the paper's value by decades and keeps the QP's conditioning workable" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" min="1e+02" max="1e+07" start="1e+05"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="domain.radius" valueReference="13" description="Radius of the CoM's admissible sphere around its target (motion constraint); 5 mm to 0.5 m, beyond which the CoM would leave the feet behind" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" min="0.005" max="0.5" start="0.05"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="contact.margin" valueReference="14" description="Least normal component of each friction-cone face in the QP; at most 50 N, below a corner's share of body weight (86 N)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" min="0" max="5e+01" start="5"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="contact.mu" valueReference="15" description="Foot-ground friction coefficient (plant and QP; ICRA 2011: 1.0); 0.05 (ice) to 2 (rubber on rough concrete)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.05" max="2" start="1"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="contact.stiffness" valueReference="16" description="Hunt-Crossley contact stiffness k in f = k d^1.5 (1 + 1.5 c d'); 1e5 (a soft mat: 9 mm under a corner's share of weight) to 1e8 (0.1 mm)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m1.5" min="1e+05" max="1e+08" start="4.7e+06"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="contact.damping" valueReference="17" description="Hunt-Crossley contact damping c; at most 10 s/m, beyond the softest materials' Hunt-Crossley damping" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s/m" min="0" max="1e+01" start="2"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="contact.body.stiffness" valueReference="18" description="Hunt-Crossley stiffness of the body's collision spheres (trunk, limbs, head, hands) against the ground; damping and friction as the soles'; 1e5 to 1e8, as the soles'" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m1.5" min="1e+05" max="1e+08" start="2e+06"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="fall.duration" valueReference="19" description="How long the pelvis must stay below its threshold, or the body other than the soles carry ground load, for a fall (status.fallen)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="1e+01" start="0.2"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="control.relax_when_fallen" valueReference="20" description="Once fallen, stop balancing and reaching: the joints are only damped, and the body comes to rest (qp.status 3)" causality="parameter" variability="tunable" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="control.period" valueReference="21" description="Control period: torques are held between control instants (ROBIO 2011: 0.01); 1 ms (a 1 kHz servo) to 50 ms (slower than human reflexes), which bounds the controller's work per simulated second" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.001" max="0.05" start="0.01"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="posture.frequency" valueReference="22" description="Natural frequency of the weak joint posture task; at most 20 rad/s: a weak task, inside what the control period tracks" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0" max="2e+01" start="4"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="solver.rtol" valueReference="23" description="CVODE relative tolerance (fmi2SetupExperiment's tolerance, if given, replaces it); the default keeps S1's CoM within 3e-5 m of a run at 1e-10; 1e-10 to 1e-2 (a tolerance from fmi2SetupExperiment outside it is clamped to it, with a warning)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1e-10" max="0.01" start="0.0001"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="solver.atol" valueReference="24" description="CVODE absolute tolerance of positions in m and rad (velocities: 100 times it; joint coordinates scaled by sqrt(1 kg m^2 / their inertia)); 1e-12 to 1e-3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1e-12" max="0.001" start="1e-06"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="solver.max_steps" valueReference="25" description="CVODE steps allowed per control period (200 to 20000): a period that needs more is discarded (fmi2Discard) instead of running on, which bounds the work of any fmi2DoStep (standing needs 2-6 steps per period after the first ones, a landing over 400)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="200" max="20000" start="20000"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="qp.solver" valueReference="26" description="QP engine of the controller: 1 = dual active set (DAQP, the default; hot-started from the last period's working set), 2 = SQP (NLopt's SLSQP; about 30 times slower)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="model.urdf" valueReference="27" description="Path of the body's URDF, a readable regular file of at most 16 MiB (no FIFO or device); empty: the URDF in the FMU's resources" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="model.mass" valueReference="28" description="Total mass of the body" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="model.shoulder_height" valueReference="29" description="Height of the left shoulder joint in the standing pose (the scenarios' target height)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="initial.com.x" valueReference="30" description="CoM in the standing pose at t = 0" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="initial.com.y" valueReference="31" description="CoM in the standing pose at t = 0" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="initial.com.z" valueReference="32" description="CoM in the standing pose at t = 0" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="initial.lhand.x" valueReference="33" description="Left hand in the standing pose at t = 0" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="initial.lhand.y" valueReference="34" description="Left hand in the standing pose at t = 0" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="initial.lhand.z" valueReference="35" description="Left hand in the standing pose at t = 0" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="initial.rhand.x" valueReference="36" description="Right hand in the standing pose at t = 0" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="initial.rhand.y" valueReference="37" description="Right hand in the standing pose at t = 0" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="initial.rhand.z" valueReference="38" description="Right hand in the standing pose at t = 0" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="target.com.x" valueReference="39" description="CoM target (high priority task), world frame; within 1 m of the feet horizontally, 0.3 m (a deep squat) to 1.5 m high" causality="input" variability="continuous">
      <Real unit="m" min="-1" max="1" start="0.001341570300652279"/>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="target.com.y" valueReference="40" description="CoM target (high priority task), world frame; within 1 m of the feet horizontally, 0.3 m (a deep squat) to 1.5 m high" causality="input" variability="continuous">
      <Real unit="m" min="-1" max="1" start="-7.33540212698764e-18"/>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="target.com.z" valueReference="41" description="CoM target (high priority task), world frame; within 1 m of the feet horizontally, 0.3 m (a deep squat) to 1.5 m high" causality="input" variability="continuous">
      <Real unit="m" min="0.3" max="1.5" start="0.9914529460059096"/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="target.lhand.x" valueReference="42" description="Left hand target (low priority task), world frame; within 3 m of the feet horizontally (the paper's out-of-reach targets are 2 m away), -0.5 to 3 m high" causality="input" variability="continuous">
      <Real unit="m" min="-3" max="3" start="0.04690586656843834"/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="target.lhand.y" valueReference="43" description="Left hand target (low priority task), world frame; within 3 m of the feet horizontally (the paper's out-of-reach targets are 2 m away), -0.5 to 3 m high" causality="input" variability="continuous">
      <Real unit="m" min="-3" max="3" start="0.18"/>
    </ScalarVariable>
    <!-- 45 -->
    <ScalarVariable name="target.lhand.z" valueReference="44" description="Left hand target (low priority task), world frame; within 3 m of the feet horizontally (the paper's out-of-reach targets are 2 m away), -0.5 to 3 m high" causality="input" variability="continuous">
      <Real unit="m" min="-0.5" max="3" start="0.8357590041578018"/>
    </ScalarVariable>
    <!-- 46 -->
    <ScalarVariable name="target.rhand.x" valueReference="45" description="Right hand target (low priority task), world frame; within 3 m of the feet horizontally, -0.5 to 3 m high" causality="input" variability="continuous">
      <Real unit="m" min="-3" max="3" start="0.04690586656843834"/>
    </ScalarVariable>
    <!-- 47 -->
    <ScalarVariable name="target.rhand.y" valueReference="46" description="Right hand target (low priority task), world frame; within 3 m of the feet horizontally, -0.5 to 3 m high" causality="input" variability="continuous">
      <Real unit="m" min="-3" max="3" start="-0.18"/>
    </ScalarVariable>
    <!-- 48 -->
    <ScalarVariable name="target.rhand.z" valueReference="47" description="Right hand target (low priority task), world frame; within 3 m of the feet horizontally, -0.5 to 3 m high" causality="input" variability="continuous">
      <Real unit="m" min="-0.5" max="3" start="0.8357590041578018"/>
    </ScalarVariable>
    <!-- 49 -->
    <ScalarVariable name="constraint.enabled" valueReference="48" description="Energy-based motion constraint on the low-priority targets (eq. 13-17)" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 50 -->
    <ScalarVariable name="com.x" valueReference="49" description="Centre of mass (x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 51 -->
    <ScalarVariable name="com.y" valueReference="50" description="Centre of mass (y)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 52 -->
    <ScalarVariable name="com.z" valueReference="51" description="Centre of mass (z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 53 -->
    <ScalarVariable name="com.vx" valueReference="52" description="Centre of mass velocity (vx)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 54 -->
    <ScalarVariable name="com.vy" valueReference="53" description="Centre of mass velocity (vy)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 55 -->
    <ScalarVariable name="com.vz" valueReference="54" description="Centre of mass velocity (vz)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 56 -->
    <ScalarVariable name="com.distance" valueReference="55" description="Distance of the CoM from its target" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 57 -->
    <ScalarVariable name="lhand.x" valueReference="56" description="Left hand position (x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 58 -->
    <ScalarVariable name="lhand.y" valueReference="57" description="Left hand position (y)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 59 -->
    <ScalarVariable name="lhand.z" valueReference="58" description="Left hand position (z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 60 -->
    <ScalarVariable name="rhand.x" valueReference="59" description="Right hand position (x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 61 -->
    <ScalarVariable name="rhand.y" valueReference="60" description="Right hand position (y)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 62 -->
    <ScalarVariable name="rhand.z" valueReference="61" description="Right hand position (z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 63 -->
    <ScalarVariable name="energy.kinetic" valueReference="62" description="Kinetic energy E = 1/2 v^T M v" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 64 -->
    <ScalarVariable name="energy.U_com" valueReference="63" description="CoM task potential at the control instant (eq. 13)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 65 -->
    <ScalarVariable name="energy.U_hands" valueReference="64" description="Low-priority potentials at the original targets, control instant (eq. 13)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 66 -->
    <ScalarVariable name="energy.U_hands_constrained" valueReference="65" description="Low-priority potentials at the shrunk targets, control instant (eq. 17)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 67 -->
    <ScalarVariable name="energy.theta1" valueReference="66" description="Theta1 = E + U_com at the control instant (eq. 14)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 68 -->
    <ScalarVariable name="energy.bound" valueReference="67" description="Bound U_com_max - Theta1 at the control instant (eq. 15)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 69 -->
    <ScalarVariable name="energy.balance_error" valueReference="68" description="(E + V)(t) - (E + V)(0) - work of actuators, contacts and stops" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 70 -->
    <ScalarVariable name="constraint.alpha" valueReference="69" description="Shrink factor of the low-priority targets (eq. 17)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 71 -->
    <ScalarVariable name="constraint.active" valueReference="70" description="The motion constraint shrinks the targets (alpha &lt; 1)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- 72 -->
    <ScalarVariable name="target.lhand_constrained.x" valueReference="71" description="Left hand target after the constraint (x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 73 -->
    <ScalarVariable name="target.lhand_constrained.y" valueReference="72" description="Left hand target after the constraint (y)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 74 -->
    <ScalarVariable name="target.lhand_constrained.z" valueReference="73" description="Left hand target after the constraint (z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 75 -->
    <ScalarVariable name="target.rhand_constrained.x" valueReference="74" description="Right hand target after the constraint (x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 76 -->
    <ScalarVariable name="target.rhand_constrained.y" valueReference="75" description="Right hand target after the constraint (y)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 77 -->
    <ScalarVariable name="target.rhand_constrained.z" valueReference="76" description="Right hand target after the constraint (z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 78 -->
    <ScalarVariable name="force.lhand.norm" valueReference="77" description="Norm of the optimal left hand task force (QP)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 79 -->
    <ScalarVariable name="force.rhand.norm" valueReference="78" description="Norm of the optimal right hand task force (QP)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 80 -->
    <ScalarVariable name="force.com.norm" valueReference="79" description="Norm of the optimal CoM task force (QP)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 81 -->
    <ScalarVariable name="tau[1]" valueReference="80" description="Joint torque 1 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 82 -->
    <ScalarVariable name="tau[2]" valueReference="81" description="Joint torque 2 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 83 -->
    <ScalarVariable name="tau[3]" valueReference="82" description="Joint torque 3 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 84 -->
    <ScalarVariable name="tau[4]" valueReference="83" description="Joint torque 4 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 85 -->
    <ScalarVariable name="tau[5]" valueReference="84" description="Joint torque 5 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 86 -->
    <ScalarVariable name="tau[6]" valueReference="85" description="Joint torque 6 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 87 -->
    <ScalarVariable name="tau[7]" valueReference="86" description="Joint torque 7 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 88 -->
    <ScalarVariable name="tau[8]" valueReference="87" description="Joint torque 8 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 89 -->
    <ScalarVariable name="tau[9]" valueReference="88" description="Joint torque 9 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 90 -->
    <ScalarVariable name="tau[10]" valueReference="89" description="Joint torque 10 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 91 -->
    <ScalarVariable name="tau[11]" valueReference="90" description="Joint torque 11 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 92 -->
    <ScalarVariable name="tau[12]" valueReference="91" description="Joint torque 12 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 93 -->
    <ScalarVariable name="tau[13]" valueReference="92" description="Joint torque 13 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 94 -->
    <ScalarVariable name="tau[14]" valueReference="93" description="Joint torque 14 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 95 -->
    <ScalarVariable name="tau[15]" valueReference="94" description="Joint torque 15 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 96 -->
    <ScalarVariable name="tau[16]" valueReference="95" description="Joint torque 16 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 97 -->
    <ScalarVariable name="tau[17]" valueReference="96" description="Joint torque 17 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 98 -->
    <ScalarVariable name="tau[18]" valueReference="97" description="Joint torque 18 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 99 -->
    <ScalarVariable name="tau[19]" valueReference="98" description="Joint torque 19 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 100 -->
    <ScalarVariable name="tau[20]" valueReference="99" description="Joint torque 20 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 101 -->
    <ScalarVariable name="tau[21]" valueReference="100" description="Joint torque 21 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 102 -->
    <ScalarVariable name="tau[22]" valueReference="101" description="Joint torque 22 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 103 -->
    <ScalarVariable name="tau[23]" valueReference="102" description="Joint torque 23 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 104 -->
    <ScalarVariable name="tau[24]" valueReference="103" description="Joint torque 24 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 105 -->
    <ScalarVariable name="tau[25]" valueReference="104" description="Joint torque 25 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 106 -->
    <ScalarVariable name="tau[26]" valueReference="105" description="Joint torque 26 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 107 -->
    <ScalarVariable name="tau[27]" valueReference="106" description="Joint torque 27 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 108 -->
    <ScalarVariable name="tau[28]" valueReference="107" description="Joint torque 28 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 109 -->
    <ScalarVariable name="tau[29]" valueReference="108" description="Joint torque 29 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 110 -->
    <ScalarVariable name="tau[30]" valueReference="109" description="Joint torque 30 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 111 -->
    <ScalarVariable name="tau[31]" valueReference="110" description="Joint torque 31 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 112 -->
    <ScalarVariable name="tau[32]" valueReference="111" description="Joint torque 32 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 113 -->
    <ScalarVariable name="tau[33]" valueReference="112" description="Joint torque 33 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 114 -->
    <ScalarVariable name="tau[34]" valueReference="113" description="Joint torque 34 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 115 -->
    <ScalarVariable name="tau[35]" valueReference="114" description="Joint torque 35 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 116 -->
    <ScalarVariable name="tau[36]" valueReference="115" description="Joint torque 36 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 117 -->
    <ScalarVariable name="tau[37]" valueReference="116" description="Joint torque 37 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 118 -->
    <ScalarVariable name="tau[38]" valueReference="117" description="Joint torque 38 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 119 -->
    <ScalarVariable name="tau[39]" valueReference="118" description="Joint torque 39 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 120 -->
    <ScalarVariable name="q[1]" valueReference="119" description="Configuration: root position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 121 -->
    <ScalarVariable name="q[2]" valueReference="120" description="Configuration: root position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 122 -->
    <ScalarVariable name="q[3]" valueReference="121" description="Configuration: root position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 123 -->
    <ScalarVariable name="q[4]" valueReference="122" description="Configuration: root orientation quaternion (x, y, z, w)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 124 -->
    <ScalarVariable name="q[5]" valueReference="123" description="Configuration: root orientation quaternion (x, y, z, w)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 125 -->
    <ScalarVariable name="q[6]" valueReference="124" description="Configuration: root orientation quaternion (x, y, z, w)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 126 -->
    <ScalarVariable name="q[7]" valueReference="125" description="Configuration: root orientation quaternion (x, y, z, w)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 127 -->
    <ScalarVariable name="q[8]" valueReference="126" description="Configuration: joint angle 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 128 -->
    <ScalarVariable name="q[9]" valueReference="127" description="Configuration: joint angle 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 129 -->
    <ScalarVariable name="q[10]" valueReference="128" description="Configuration: joint angle 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 130 -->
    <ScalarVariable name="q[11]" valueReference="129" description="Configuration: joint angle 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 131 -->
    <ScalarVariable name="q[12]" valueReference="130" description="Configuration: joint angle 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 132 -->
    <ScalarVariable name="q[13]" valueReference="131" description="Configuration: joint angle 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 133 -->
    <ScalarVariable name="q[14]" valueReference="132" description="Configuration: joint angle 7" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 134 -->
    <ScalarVariable name="q[15]" valueReference="133" description="Configuration: joint angle 8" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 135 -->
    <ScalarVariable name="q[16]" valueReference="134" description="Configuration: joint angle 9" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 136 -->
    <ScalarVariable name="q[17]" valueReference="135" description="Configuration: joint angle 10" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 137 -->
    <ScalarVariable name="q[18]" valueReference="136" description="Configuration: joint angle 11" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 138 -->
    <ScalarVariable name="q[19]" valueReference="137" description="Configuration: joint angle 12" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 139 -->
    <ScalarVariable name="q[20]" valueReference="138" description="Configuration: joint angle 13" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 140 -->
    <ScalarVariable name="q[21]" valueReference="139" description="Configuration: joint angle 14" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 141 -->
    <ScalarVariable name="q[22]" valueReference="140" description="Configuration: joint angle 15" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 142 -->
    <ScalarVariable name="q[23]" valueReference="141" description="Configuration: joint angle 16" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 143 -->
    <ScalarVariable name="q[24]" valueReference="142" description="Configuration: joint angle 17" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 144 -->
    <ScalarVariable name="q[25]" valueReference="143" description="Configuration: joint angle 18" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 145 -->
    <ScalarVariable name="q[26]" valueReference="144" description="Configuration: joint angle 19" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 146 -->
    <ScalarVariable name="q[27]" valueReference="145" description="Configuration: joint angle 20" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 147 -->
    <ScalarVariable name="q[28]" valueReference="146" description="Configuration: joint angle 21" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 148 -->
    <ScalarVariable name="q[29]" valueReference="147" description="Configuration: joint angle 22" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 149 -->
    <ScalarVariable name="q[30]" valueReference="148" description="Configuration: joint angle 23" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 150 -->
    <ScalarVariable name="q[31]" valueReference="149" description="Configuration: joint angle 24" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 151 -->
    <ScalarVariable name="q[32]" valueReference="150" description="Configuration: joint angle 25" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 152 -->
    <ScalarVariable name="q[33]" valueReference="151" description="Configuration: joint angle 26" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 153 -->
    <ScalarVariable name="q[34]" valueReference="152" description="Configuration: joint angle 27" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 154 -->
    <ScalarVariable name="q[35]" valueReference="153" description="Configuration: joint angle 28" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 155 -->
    <ScalarVariable name="q[36]" valueReference="154" description="Configuration: joint angle 29" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 156 -->
    <ScalarVariable name="q[37]" valueReference="155" description="Configuration: joint angle 30" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 157 -->
    <ScalarVariable name="q[38]" valueReference="156" description="Configuration: joint angle 31" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 158 -->
    <ScalarVariable name="q[39]" valueReference="157" description="Configuration: joint angle 32" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 159 -->
    <ScalarVariable name="q[40]" valueReference="158" description="Configuration: joint angle 33" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 160 -->
    <ScalarVariable name="q[41]" valueReference="159" description="Configuration: joint angle 34" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 161 -->
    <ScalarVariable name="q[42]" valueReference="160" description="Configuration: joint angle 35" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 162 -->
    <ScalarVariable name="q[43]" valueReference="161" description="Configuration: joint angle 36" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 163 -->
    <ScalarVariable name="q[44]" valueReference="162" description="Configuration: joint angle 37" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 164 -->
    <ScalarVariable name="q[45]" valueReference="163" description="Configuration: joint angle 38" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 165 -->
    <ScalarVariable name="q[46]" valueReference="164" description="Configuration: joint angle 39" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 166 -->
    <ScalarVariable name="v[1]" valueReference="165" description="Velocity: root linear velocity, root frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 167 -->
    <ScalarVariable name="v[2]" valueReference="166" description="Velocity: root linear velocity, root frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 168 -->
    <ScalarVariable name="v[3]" valueReference="167" description="Velocity: root linear velocity, root frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 169 -->
    <ScalarVariable name="v[4]" valueReference="168" description="Velocity: root angular velocity, root frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 170 -->
    <ScalarVariable name="v[5]" valueReference="169" description="Velocity: root angular velocity, root frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 171 -->
    <ScalarVariable name="v[6]" valueReference="170" description="Velocity: root angular velocity, root frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 172 -->
    <ScalarVariable name="v[7]" valueReference="171" description="Velocity: joint velocity 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 173 -->
    <ScalarVariable name="v[8]" valueReference="172" description="Velocity: joint velocity 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 174 -->
    <ScalarVariable name="v[9]" valueReference="173" description="Velocity: joint velocity 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 175 -->
    <ScalarVariable name="v[10]" valueReference="174" description="Velocity: joint velocity 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 176 -->
    <ScalarVariable name="v[11]" valueReference="175" description="Velocity: joint velocity 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 177 -->
    <ScalarVariable name="v[12]" valueReference="176" description="Velocity: joint velocity 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 178 -->
    <ScalarVariable name="v[13]" valueReference="177" description="Velocity: joint velocity 7" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 179 -->
    <ScalarVariable name="v[14]" valueReference="178" description="Velocity: joint velocity 8" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 180 -->
    <ScalarVariable name="v[15]" valueReference="179" description="Velocity: joint velocity 9" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 181 -->
    <ScalarVariable name="v[16]" valueReference="180" description="Velocity: joint velocity 10" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 182 -->
    <ScalarVariable name="v[17]" valueReference="181" description="Velocity: joint velocity 11" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 183 -->
    <ScalarVariable name="v[18]" valueReference="182" description="Velocity: joint velocity 12" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 184 -->
    <ScalarVariable name="v[19]" valueReference="183" description="Velocity: joint velocity 13" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 185 -->
    <ScalarVariable name="v[20]" valueReference="184" description="Velocity: joint velocity 14" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 186 -->
    <ScalarVariable name="v[21]" valueReference="185" description="Velocity: joint velocity 15" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 187 -->
    <ScalarVariable name="v[22]" valueReference="186" description="Velocity: joint velocity 16" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 188 -->
    <ScalarVariable name="v[23]" valueReference="187" description="Velocity: joint velocity 17" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 189 -->
    <ScalarVariable name="v[24]" valueReference="188" description="Velocity: joint velocity 18" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 190 -->
    <ScalarVariable name="v[25]" valueReference="189" description="Velocity: joint velocity 19" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 191 -->
    <ScalarVariable name="v[26]" valueReference="190" description="Velocity: joint velocity 20" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 192 -->
    <ScalarVariable name="v[27]" valueReference="191" description="Velocity: joint velocity 21" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 193 -->
    <ScalarVariable name="v[28]" valueReference="192" description="Velocity: joint velocity 22" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 194 -->
    <ScalarVariable name="v[29]" valueReference="193" description="Velocity: joint velocity 23" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 195 -->
    <ScalarVariable name="v[30]" valueReference="194" description="Velocity: joint velocity 24" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 196 -->
    <ScalarVariable name="v[31]" valueReference="195" description="Velocity: joint velocity 25" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 197 -->
    <ScalarVariable name="v[32]" valueReference="196" description="Velocity: joint velocity 26" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 198 -->
    <ScalarVariable name="v[33]" valueReference="197" description="Velocity: joint velocity 27" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 199 -->
    <ScalarVariable name="v[34]" valueReference="198" description="Velocity: joint velocity 28" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 200 -->
    <ScalarVariable name="v[35]" valueReference="199" description="Velocity: joint velocity 29" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 201 -->
    <ScalarVariable name="v[36]" valueReference="200" description="Velocity: joint velocity 30" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 202 -->
    <ScalarVariable name="v[37]" valueReference="201" description="Velocity: joint velocity 31" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 203 -->
    <ScalarVariable name="v[38]" valueReference="202" description="Velocity: joint velocity 32" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 204 -->
    <ScalarVariable name="v[39]" valueReference="203" description="Velocity: joint velocity 33" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 205 -->
    <ScalarVariable name="v[40]" valueReference="204" description="Velocity: joint velocity 34" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 206 -->
    <ScalarVariable name="v[41]" valueReference="205" description="Velocity: joint velocity 35" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 207 -->
    <ScalarVariable name="v[42]" valueReference="206" description="Velocity: joint velocity 36" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 208 -->
    <ScalarVariable name="v[43]" valueReference="207" description="Velocity: joint velocity 37" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 209 -->
    <ScalarVariable name="v[44]" valueReference="208" description="Velocity: joint velocity 38" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 210 -->
    <ScalarVariable name="v[45]" valueReference="209" description="Velocity: joint velocity 39" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 211 -->
    <ScalarVariable name="contact.fn[1]" valueReference="210" description="Normal force at sole corner 1 (1-4 left, 5-8 right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 212 -->
    <ScalarVariable name="contact.fn[2]" valueReference="211" description="Normal force at sole corner 2 (1-4 left, 5-8 right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 213 -->
    <ScalarVariable name="contact.fn[3]" valueReference="212" description="Normal force at sole corner 3 (1-4 left, 5-8 right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 214 -->
    <ScalarVariable name="contact.fn[4]" valueReference="213" description="Normal force at sole corner 4 (1-4 left, 5-8 right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 215 -->
    <ScalarVariable name="contact.fn[5]" valueReference="214" description="Normal force at sole corner 5 (1-4 left, 5-8 right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 216 -->
    <ScalarVariable name="contact.fn[6]" valueReference="215" description="Normal force at sole corner 6 (1-4 left, 5-8 right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 217 -->
    <ScalarVariable name="contact.fn[7]" valueReference="216" description="Normal force at sole corner 7 (1-4 left, 5-8 right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 218 -->
    <ScalarVariable name="contact.fn[8]" valueReference="217" description="Normal force at sole corner 8 (1-4 left, 5-8 right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 219 -->
    <ScalarVariable name="contact.slip_max" valueReference="218" description="Largest tangential travel of a sole corner since its touchdown" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 220 -->
    <ScalarVariable name="contact.body.fn_total" valueReference="219" description="Sum of the ground's normal forces on the body other than the soles (trunk, limbs, head, hands)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 221 -->
    <ScalarVariable name="contact.body.count" valueReference="220" description="How many of the body's collision spheres touch the ground" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- 222 -->
    <ScalarVariable name="contact.depth_max" valueReference="221" description="The deepest any contact point (sole corner or sphere) is below the ground now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 223 -->
    <ScalarVariable name="status.fallen" valueReference="222" description="The VH has fallen: the pelvis below 0.45 m, or the body other than the soles carrying more than 20 N, for fall.duration; latched" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- 224 -->
    <ScalarVariable name="status.fall_time" valueReference="223" description="When the condition that made it a fall began; -1 until status.fallen" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 225 -->
    <ScalarVariable name="status.com_in_domain" valueReference="224" description="The CoM is inside its admissible sphere" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- 226 -->
    <ScalarVariable name="qp.status" valueReference="225" description="QP of the control instant: 0 solved, 1 inaccurate, 2 failed (fallback: gravity compensation), 3 not run (fallen, control.relax_when_fallen)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies="40 41 42"/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="64" dependencies="40 41 42"/>
      <Unknown index="65" dependencies="43 44 45 46 47 48"/>
      <Unknown index="66" dependencies="40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="67" dependencies="40 41 42"/>
      <Unknown index="68" dependencies="40 41 42"/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies="40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="71" dependencies="40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="72" dependencies="40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="73" dependencies="40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="74" dependencies="40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="75" dependencies="40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="76" dependencies="40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="77" dependencies="40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="78" dependencies="40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="79" dependencies="40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="80" dependencies="40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="81" dependencies="40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="82" dependencies="40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="83" dependencies="40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="84" dependencies="40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="85" dependencies="40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="86" dependencies="40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="87" dependencies="40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="88" dependencies="40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="89" dependencies="40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="90" dependencies="40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="91" dependencies="40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="92" dependencies="40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="93" dependencies="40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="94" dependencies="40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="95" dependencies="40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="96" dependencies="40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="97" dependencies="40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="98" dependencies="40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="99" dependencies="40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="100" dependencies="40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="101" dependencies="40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="102" dependencies="40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="103" dependencies="40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="104" dependencies="40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="105" dependencies="40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="106" dependencies="40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="107" dependencies="40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="108" dependencies="40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="109" dependencies="40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="110" dependencies="40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="111" dependencies="40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="112" dependencies="40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="113" dependencies="40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="114" dependencies="40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="115" dependencies="40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="116" dependencies="40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="117" dependencies="40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="118" dependencies="40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="119" dependencies="40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="120" dependencies=""/>
      <Unknown index="121" dependencies=""/>
      <Unknown index="122" dependencies=""/>
      <Unknown index="123" dependencies=""/>
      <Unknown index="124" dependencies=""/>
      <Unknown index="125" dependencies=""/>
      <Unknown index="126" dependencies=""/>
      <Unknown index="127" dependencies=""/>
      <Unknown index="128" dependencies=""/>
      <Unknown index="129" dependencies=""/>
      <Unknown index="130" dependencies=""/>
      <Unknown index="131" dependencies=""/>
      <Unknown index="132" dependencies=""/>
      <Unknown index="133" dependencies=""/>
      <Unknown index="134" dependencies=""/>
      <Unknown index="135" dependencies=""/>
      <Unknown index="136" dependencies=""/>
      <Unknown index="137" dependencies=""/>
      <Unknown index="138" dependencies=""/>
      <Unknown index="139" dependencies=""/>
      <Unknown index="140" dependencies=""/>
      <Unknown index="141" dependencies=""/>
      <Unknown index="142" dependencies=""/>
      <Unknown index="143" dependencies=""/>
      <Unknown index="144" dependencies=""/>
      <Unknown index="145" dependencies=""/>
      <Unknown index="146" dependencies=""/>
      <Unknown index="147" dependencies=""/>
      <Unknown index="148" dependencies=""/>
      <Unknown index="149" dependencies=""/>
      <Unknown index="150" dependencies=""/>
      <Unknown index="151" dependencies=""/>
      <Unknown index="152" dependencies=""/>
      <Unknown index="153" dependencies=""/>
      <Unknown index="154" dependencies=""/>
      <Unknown index="155" dependencies=""/>
      <Unknown index="156" dependencies=""/>
      <Unknown index="157" dependencies=""/>
      <Unknown index="158" dependencies=""/>
      <Unknown index="159" dependencies=""/>
      <Unknown index="160" dependencies=""/>
      <Unknown index="161" dependencies=""/>
      <Unknown index="162" dependencies=""/>
      <Unknown index="163" dependencies=""/>
      <Unknown index="164" dependencies=""/>
      <Unknown index="165" dependencies=""/>
      <Unknown index="166" dependencies=""/>
      <Unknown index="167" dependencies=""/>
      <Unknown index="168" dependencies=""/>
      <Unknown index="169" dependencies=""/>
      <Unknown index="170" dependencies=""/>
      <Unknown index="171" dependencies=""/>
      <Unknown index="172" dependencies=""/>
      <Unknown index="173" dependencies=""/>
      <Unknown index="174" dependencies=""/>
      <Unknown index="175" dependencies=""/>
      <Unknown index="176" dependencies=""/>
      <Unknown index="177" dependencies=""/>
      <Unknown index="178" dependencies=""/>
      <Unknown index="179" dependencies=""/>
      <Unknown index="180" dependencies=""/>
      <Unknown index="181" dependencies=""/>
      <Unknown index="182" dependencies=""/>
      <Unknown index="183" dependencies=""/>
      <Unknown index="184" dependencies=""/>
      <Unknown index="185" dependencies=""/>
      <Unknown index="186" dependencies=""/>
      <Unknown index="187" dependencies=""/>
      <Unknown index="188" dependencies=""/>
      <Unknown index="189" dependencies=""/>
      <Unknown index="190" dependencies=""/>
      <Unknown index="191" dependencies=""/>
      <Unknown index="192" dependencies=""/>
      <Unknown index="193" dependencies=""/>
      <Unknown index="194" dependencies=""/>
      <Unknown index="195" dependencies=""/>
      <Unknown index="196" dependencies=""/>
      <Unknown index="197" dependencies=""/>
      <Unknown index="198" dependencies=""/>
      <Unknown index="199" dependencies=""/>
      <Unknown index="200" dependencies=""/>
      <Unknown index="201" dependencies=""/>
      <Unknown index="202" dependencies=""/>
      <Unknown index="203" dependencies=""/>
      <Unknown index="204" dependencies=""/>
      <Unknown index="205" dependencies=""/>
      <Unknown index="206" dependencies=""/>
      <Unknown index="207" dependencies=""/>
      <Unknown index="208" dependencies=""/>
      <Unknown index="209" dependencies=""/>
      <Unknown index="210" dependencies=""/>
      <Unknown index="211" dependencies=""/>
      <Unknown index="212" dependencies=""/>
      <Unknown index="213" dependencies=""/>
      <Unknown index="214" dependencies=""/>
      <Unknown index="215" dependencies=""/>
      <Unknown index="216" dependencies=""/>
      <Unknown index="217" dependencies=""/>
      <Unknown index="218" dependencies=""/>
      <Unknown index="219" dependencies=""/>
      <Unknown index="220" dependencies=""/>
      <Unknown index="221" dependencies=""/>
      <Unknown index="222" dependencies=""/>
      <Unknown index="223" dependencies=""/>
      <Unknown index="224" dependencies=""/>
      <Unknown index="225" dependencies="40 41 42"/>
      <Unknown index="226" dependencies="40 41 42 43 44 45 46 47 48 49"/>
    </Outputs>
    <InitialUnknowns>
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
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="166"/>
      <Unknown index="167"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="170"/>
      <Unknown index="171"/>
      <Unknown index="172"/>
      <Unknown index="173"/>
      <Unknown index="174"/>
      <Unknown index="175"/>
      <Unknown index="176"/>
      <Unknown index="177"/>
      <Unknown index="178"/>
      <Unknown index="179"/>
      <Unknown index="180"/>
      <Unknown index="181"/>
      <Unknown index="182"/>
      <Unknown index="183"/>
      <Unknown index="184"/>
      <Unknown index="185"/>
      <Unknown index="186"/>
      <Unknown index="187"/>
      <Unknown index="188"/>
      <Unknown index="189"/>
      <Unknown index="190"/>
      <Unknown index="191"/>
      <Unknown index="192"/>
      <Unknown index="193"/>
      <Unknown index="194"/>
      <Unknown index="195"/>
      <Unknown index="196"/>
      <Unknown index="197"/>
      <Unknown index="198"/>
      <Unknown index="199"/>
      <Unknown index="200"/>
      <Unknown index="201"/>
      <Unknown index="202"/>
      <Unknown index="203"/>
      <Unknown index="204"/>
      <Unknown index="205"/>
      <Unknown index="206"/>
      <Unknown index="207"/>
      <Unknown index="208"/>
      <Unknown index="209"/>
      <Unknown index="210"/>
      <Unknown index="211"/>
      <Unknown index="212"/>
      <Unknown index="213"/>
      <Unknown index="214"/>
      <Unknown index="215"/>
      <Unknown index="216"/>
      <Unknown index="217"/>
      <Unknown index="218"/>
      <Unknown index="219"/>
      <Unknown index="220"/>
      <Unknown index="221"/>
      <Unknown index="222"/>
      <Unknown index="223"/>
      <Unknown index="224"/>
      <Unknown index="225"/>
      <Unknown index="226"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
