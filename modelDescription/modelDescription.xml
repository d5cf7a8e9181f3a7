<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from fmu/variable_table.cpp by modelDescription/write_model_description; do not edit. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="VirtualHuman"
  guid="{6b52fcbf-2636-62a6-fdca-e5714a403629}"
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
    <ScalarVariable name="domain.waist_angle" valueReference="14" description="Admissible angle of the waist (pelvis orientation) from upright, when the waist is on a level above others: U_waist^max = 1/2 waist.kp angle^2 bounds the levels below (docs/energy_bound.md)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" min="0.001" max="1.5" start="0.05"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="level.com" valueReference="15" description="Priority level of the com task in the energy bound: 1 highest, 0 outside the bound (acts whole, never shrunk); the paper's is 1. Level 1 must hold the CoM or the waist (docs/energy_bound.md)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="5" start="1"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="level.waist" valueReference="16" description="Priority level of the waist task in the energy bound: 1 highest, 0 outside the bound (acts whole, never shrunk); the paper's is 0. Level 1 must hold the CoM or the waist (docs/energy_bound.md)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="5" start="0"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="level.posture" valueReference="17" description="Priority level of the posture task in the energy bound: 1 highest, 0 outside the bound (acts whole, never shrunk); the paper's is 2. Level 1 must hold the CoM or the waist (docs/energy_bound.md)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="5" start="2"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="level.lhand.position" valueReference="18" description="Priority level of the lhand.position task in the energy bound: 1 highest, 0 outside the bound (acts whole, never shrunk); the paper's is 2. Level 1 must hold the CoM or the waist (docs/energy_bound.md)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="5" start="2"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="level.lhand.orientation" valueReference="19" description="Priority level of the lhand.orientation task in the energy bound: 1 highest, 0 outside the bound (acts whole, never shrunk); the paper's is 0. Level 1 must hold the CoM or the waist (docs/energy_bound.md)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="5" start="0"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="level.rhand.position" valueReference="20" description="Priority level of the rhand.position task in the energy bound: 1 highest, 0 outside the bound (acts whole, never shrunk); the paper's is 2. Level 1 must hold the CoM or the waist (docs/energy_bound.md)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="5" start="2"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="level.rhand.orientation" valueReference="21" description="Priority level of the rhand.orientation task in the energy bound: 1 highest, 0 outside the bound (acts whole, never shrunk); the paper's is 0. Level 1 must hold the CoM or the waist (docs/energy_bound.md)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="5" start="0"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="contact.margin" valueReference="22" description="Least normal component of each friction-cone face in the QP; at most 50 N, below a corner's share of body weight (86 N)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" min="0" max="5e+01" start="5"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="contact.mu" valueReference="23" description="Foot-ground friction coefficient (plant and QP; ICRA 2011: 1.0); 0.05 (ice) to 2 (rubber on rough concrete)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.05" max="2" start="1"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="contact.stiffness" valueReference="24" description="Hunt-Crossley contact stiffness k in f = k d^1.5 (1 + 1.5 c d'); 1e5 (a soft mat: 9 mm under a corner's share of weight) to 1e8 (0.1 mm)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m1.5" min="1e+05" max="1e+08" start="4.7e+06"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="contact.damping" valueReference="25" description="Hunt-Crossley contact damping c; at most 10 s/m, beyond the softest materials' Hunt-Crossley damping" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s/m" min="0" max="1e+01" start="2"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="contact.body.stiffness" valueReference="26" description="Hunt-Crossley stiffness of the body's collision spheres (trunk, limbs, head, hands) against the ground; damping and friction as the soles'; 1e5 to 1e8, as the soles'" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m1.5" min="1e+05" max="1e+08" start="2e+06"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="fall.duration" valueReference="27" description="How long the pelvis must stay below its threshold, or the body other than the soles carry ground load, for a fall (status.fallen)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="1e+01" start="0.2"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="control.relax_when_fallen" valueReference="28" description="Once fallen, stop balancing and reaching: the joints are only damped, and the body comes to rest (qp.status 3)" causality="parameter" variability="tunable" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="control.period" valueReference="29" description="Control period: torques are held between control instants (ROBIO 2011: 0.01); 1 ms (a 1 kHz servo) to 50 ms (slower than human reflexes), which bounds the controller's work per simulated second" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.001" max="0.05" start="0.01"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="posture.frequency" valueReference="30" description="Natural frequency of the weak joint posture task; at most 20 rad/s: a weak task, inside what the control period tracks" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0" max="2e+01" start="4"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="solver.rtol" valueReference="31" description="CVODE relative tolerance (fmi2SetupExperiment's tolerance, if given, replaces it); the default keeps S1's CoM within 3e-5 m of a run at 1e-10; 1e-10 to 1e-2 (a tolerance from fmi2SetupExperiment outside it is clamped to it, with a warning)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1e-10" max="0.01" start="0.0001"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="solver.atol" valueReference="32" description="CVODE absolute tolerance of positions in m and rad (velocities: 100 times it; joint coordinates scaled by sqrt(1 kg m^2 / their inertia)); 1e-12 to 1e-3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1e-12" max="0.001" start="1e-06"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="solver.max_steps" valueReference="33" description="CVODE steps allowed per control period (200 to 20000): a period that needs more is discarded (fmi2Discard) instead of running on, which bounds the work of any fmi2DoStep (standing needs 2-6 steps per period after the first ones, a landing over 400)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="200" max="20000" start="20000"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="qp.solver" valueReference="34" description="QP engine of the controller: 1 = dual active set (DAQP, the default; hot-started from the last period's working set), 2 = SQP (NLopt's SLSQP; about 30 times slower)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="model.urdf" valueReference="35" description="Path of the body's URDF, a readable regular file of at most 16 MiB (no FIFO or device); empty: the URDF in the FMU's resources" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="model.hold_pose" valueReference="36" description="Start with the forearms forward, the hands in front of the pelvis at belly height (the pose that holds a box in both hands: shoulders 0.2 rad, elbows 1.1 rad flexed), in static equilibrium at t = 0; false: arms down, the paper's scenarios' start. The hand targets the master does not set follow the pose" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="model.mass" valueReference="37" description="Total mass of the body" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="model.shoulder_height" valueReference="38" description="Height of the left shoulder joint in the standing pose (the scenarios' target height)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="initial.com.x" valueReference="39" description="CoM in the standing pose at t = 0" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="initial.com.y" valueReference="40" description="CoM in the standing pose at t = 0" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="initial.com.z" valueReference="41" description="CoM in the standing pose at t = 0" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="initial.lhand.x" valueReference="42" description="Left hand in the standing pose at t = 0" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="initial.lhand.y" valueReference="43" description="Left hand in the standing pose at t = 0" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 45 -->
    <ScalarVariable name="initial.lhand.z" valueReference="44" description="Left hand in the standing pose at t = 0" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 46 -->
    <ScalarVariable name="initial.rhand.x" valueReference="45" description="Right hand in the standing pose at t = 0" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 47 -->
    <ScalarVariable name="initial.rhand.y" valueReference="46" description="Right hand in the standing pose at t = 0" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 48 -->
    <ScalarVariable name="initial.rhand.z" valueReference="47" description="Right hand in the standing pose at t = 0" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 49 -->
    <ScalarVariable name="target.com.x" valueReference="48" description="CoM target (high priority task), world frame; within 1 m of the feet horizontally, 0.3 m (a deep squat) to 1.5 m high" causality="input" variability="continuous">
      <Real unit="m" min="-1" max="1" start="0.001341570300652279"/>
    </ScalarVariable>
    <!-- 50 -->
    <ScalarVariable name="target.com.y" valueReference="49" description="CoM target (high priority task), world frame; within 1 m of the feet horizontally, 0.3 m (a deep squat) to 1.5 m high" causality="input" variability="continuous">
      <Real unit="m" min="-1" max="1" start="-7.33540212698764e-18"/>
    </ScalarVariable>
    <!-- 51 -->
    <ScalarVariable name="target.com.z" valueReference="50" description="CoM target (high priority task), world frame; within 1 m of the feet horizontally, 0.3 m (a deep squat) to 1.5 m high" causality="input" variability="continuous">
      <Real unit="m" min="0.3" max="1.5" start="0.9914529460059096"/>
    </ScalarVariable>
    <!-- 52 -->
    <ScalarVariable name="target.lhand.x" valueReference="51" description="Left hand target (low priority task), world frame; within 3 m of the feet horizontally (the paper's out-of-reach targets are 2 m away), -0.5 to 3 m high" causality="input" variability="continuous">
      <Real unit="m" min="-3" max="3" start="0.04690586656843834"/>
    </ScalarVariable>
    <!-- 53 -->
    <ScalarVariable name="target.lhand.y" valueReference="52" description="Left hand target (low priority task), world frame; within 3 m of the feet horizontally (the paper's out-of-reach targets are 2 m away), -0.5 to 3 m high" causality="input" variability="continuous">
      <Real unit="m" min="-3" max="3" start="0.18"/>
    </ScalarVariable>
    <!-- 54 -->
    <ScalarVariable name="target.lhand.z" valueReference="53" description="Left hand target (low priority task), world frame; within 3 m of the feet horizontally (the paper's out-of-reach targets are 2 m away), -0.5 to 3 m high" causality="input" variability="continuous">
      <Real unit="m" min="-0.5" max="3" start="0.8357590041578018"/>
    </ScalarVariable>
    <!-- 55 -->
    <ScalarVariable name="target.rhand.x" valueReference="54" description="Right hand target (low priority task), world frame; within 3 m of the feet horizontally, -0.5 to 3 m high" causality="input" variability="continuous">
      <Real unit="m" min="-3" max="3" start="0.04690586656843834"/>
    </ScalarVariable>
    <!-- 56 -->
    <ScalarVariable name="target.rhand.y" valueReference="55" description="Right hand target (low priority task), world frame; within 3 m of the feet horizontally, -0.5 to 3 m high" causality="input" variability="continuous">
      <Real unit="m" min="-3" max="3" start="-0.18"/>
    </ScalarVariable>
    <!-- 57 -->
    <ScalarVariable name="target.rhand.z" valueReference="56" description="Right hand target (low priority task), world frame; within 3 m of the feet horizontally, -0.5 to 3 m high" causality="input" variability="continuous">
      <Real unit="m" min="-0.5" max="3" start="0.8357590041578018"/>
    </ScalarVariable>
    <!-- 58 -->
    <ScalarVariable name="target.lhand.rotation.x" valueReference="57" description="Left hand orientation target: rotation vector from the standing orientation, world frame (R^d = exp(r) R_0; 0 holds the hand as it stands); each component within +-pi" causality="input" variability="continuous">
      <Real unit="rad" min="-3.141592653589793" max="3.141592653589793" start="0"/>
    </ScalarVariable>
    <!-- 59 -->
    <ScalarVariable name="target.lhand.rotation.y" valueReference="58" description="Left hand orientation target: rotation vector from the standing orientation, world frame (R^d = exp(r) R_0; 0 holds the hand as it stands); each component within +-pi" causality="input" variability="continuous">
      <Real unit="rad" min="-3.141592653589793" max="3.141592653589793" start="0"/>
    </ScalarVariable>
    <!-- 60 -->
    <ScalarVariable name="target.lhand.rotation.z" valueReference="59" description="Left hand orientation target: rotation vector from the standing orientation, world frame (R^d = exp(r) R_0; 0 holds the hand as it stands); each component within +-pi" causality="input" variability="continuous">
      <Real unit="rad" min="-3.141592653589793" max="3.141592653589793" start="0"/>
    </ScalarVariable>
    <!-- 61 -->
    <ScalarVariable name="target.rhand.rotation.x" valueReference="60" description="Right hand orientation target: rotation vector from the standing orientation, world frame (R^d = exp(r) R_0; 0 holds the hand as it stands); each component within +-pi" causality="input" variability="continuous">
      <Real unit="rad" min="-3.141592653589793" max="3.141592653589793" start="0"/>
    </ScalarVariable>
    <!-- 62 -->
    <ScalarVariable name="target.rhand.rotation.y" valueReference="61" description="Right hand orientation target: rotation vector from the standing orientation, world frame (R^d = exp(r) R_0; 0 holds the hand as it stands); each component within +-pi" causality="input" variability="continuous">
      <Real unit="rad" min="-3.141592653589793" max="3.141592653589793" start="0"/>
    </ScalarVariable>
    <!-- 63 -->
    <ScalarVariable name="target.rhand.rotation.z" valueReference="62" description="Right hand orientation target: rotation vector from the standing orientation, world frame (R^d = exp(r) R_0; 0 holds the hand as it stands); each component within +-pi" causality="input" variability="continuous">
      <Real unit="rad" min="-3.141592653589793" max="3.141592653589793" start="0"/>
    </ScalarVariable>
    <!-- 64 -->
    <ScalarVariable name="constraint.enabled" valueReference="63" description="Energy-based motion constraint on the low-priority targets (eq. 13-17)" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 65 -->
    <ScalarVariable name="com.x" valueReference="64" description="Centre of mass (x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 66 -->
    <ScalarVariable name="com.y" valueReference="65" description="Centre of mass (y)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 67 -->
    <ScalarVariable name="com.z" valueReference="66" description="Centre of mass (z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 68 -->
    <ScalarVariable name="com.vx" valueReference="67" description="Centre of mass velocity (vx)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 69 -->
    <ScalarVariable name="com.vy" valueReference="68" description="Centre of mass velocity (vy)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 70 -->
    <ScalarVariable name="com.vz" valueReference="69" description="Centre of mass velocity (vz)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 71 -->
    <ScalarVariable name="com.distance" valueReference="70" description="Distance of the CoM from its target" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 72 -->
    <ScalarVariable name="lhand.x" valueReference="71" description="Left hand position (x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 73 -->
    <ScalarVariable name="lhand.y" valueReference="72" description="Left hand position (y)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 74 -->
    <ScalarVariable name="lhand.z" valueReference="73" description="Left hand position (z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 75 -->
    <ScalarVariable name="rhand.x" valueReference="74" description="Right hand position (x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 76 -->
    <ScalarVariable name="rhand.y" valueReference="75" description="Right hand position (y)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 77 -->
    <ScalarVariable name="rhand.z" valueReference="76" description="Right hand position (z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 78 -->
    <ScalarVariable name="energy.kinetic" valueReference="77" description="Kinetic energy E = 1/2 v^T M v" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 79 -->
    <ScalarVariable name="energy.U_com" valueReference="78" description="CoM task potential at the control instant (eq. 13)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 80 -->
    <ScalarVariable name="energy.U_hands" valueReference="79" description="Low-priority potentials at the original targets, control instant (eq. 13)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 81 -->
    <ScalarVariable name="energy.U_hands_constrained" valueReference="80" description="Low-priority potentials at the shrunk targets, control instant (eq. 17)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 82 -->
    <ScalarVariable name="energy.theta1" valueReference="81" description="Theta1 = E + U_com at the control instant (eq. 14)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 83 -->
    <ScalarVariable name="energy.bound" valueReference="82" description="Bound U_com_max - Theta1 at the control instant (eq. 15)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 84 -->
    <ScalarVariable name="energy.balance_error" valueReference="83" description="(E + V)(t) - (E + V)(0) - work of actuators, contacts, stops and interaction ports (energy.port_work)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 85 -->
    <ScalarVariable name="constraint.alpha" valueReference="84" description="Shrink factor of the low-priority targets (eq. 17): the smallest of constraint.alpha[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 86 -->
    <ScalarVariable name="constraint.active" valueReference="85" description="The motion constraint shrinks the targets (alpha &lt; 1)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- 87 -->
    <ScalarVariable name="waist.angle" valueReference="86" description="Angle of the waist (pelvis) from upright at the control instant" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 88 -->
    <ScalarVariable name="constraint.alpha[1]" valueReference="87" description="Shrink factor of priority level 1's targets (EB-8)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 89 -->
    <ScalarVariable name="constraint.alpha[2]" valueReference="88" description="Shrink factor of priority level 2's targets (EB-8)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 90 -->
    <ScalarVariable name="constraint.alpha[3]" valueReference="89" description="Shrink factor of priority level 3's targets (EB-8)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 91 -->
    <ScalarVariable name="constraint.alpha[4]" valueReference="90" description="Shrink factor of priority level 4's targets (EB-8)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 92 -->
    <ScalarVariable name="constraint.alpha[5]" valueReference="91" description="Shrink factor of priority level 5's targets (EB-8)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 93 -->
    <ScalarVariable name="energy.theta[1]" valueReference="92" description="Storage of levels 1..1: E + their potentials at the shrunk targets (EB-6)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 94 -->
    <ScalarVariable name="energy.theta[2]" valueReference="93" description="Storage of levels 1..2: E + their potentials at the shrunk targets (EB-6)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 95 -->
    <ScalarVariable name="energy.theta[3]" valueReference="94" description="Storage of levels 1..3: E + their potentials at the shrunk targets (EB-6)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 96 -->
    <ScalarVariable name="energy.theta[4]" valueReference="95" description="Storage of levels 1..4: E + their potentials at the shrunk targets (EB-6)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 97 -->
    <ScalarVariable name="energy.theta[5]" valueReference="96" description="Storage of levels 1..5: E + their potentials at the shrunk targets (EB-6)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 98 -->
    <ScalarVariable name="energy.bound[1]" valueReference="97" description="Energy left below level 1: U^max_k - Theta_k (EB-7)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 99 -->
    <ScalarVariable name="energy.bound[2]" valueReference="98" description="Energy left below level 2: U^max_k - Theta_k (EB-7)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 100 -->
    <ScalarVariable name="energy.bound[3]" valueReference="99" description="Energy left below level 3: U^max_k - Theta_k (EB-7)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 101 -->
    <ScalarVariable name="energy.bound[4]" valueReference="100" description="Energy left below level 4: U^max_k - Theta_k (EB-7)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 102 -->
    <ScalarVariable name="energy.bound[5]" valueReference="101" description="Energy left below level 5: U^max_k - Theta_k (EB-7)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 103 -->
    <ScalarVariable name="target.lhand_constrained.x" valueReference="102" description="Left hand target after the constraint (x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 104 -->
    <ScalarVariable name="target.lhand_constrained.y" valueReference="103" description="Left hand target after the constraint (y)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 105 -->
    <ScalarVariable name="target.lhand_constrained.z" valueReference="104" description="Left hand target after the constraint (z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 106 -->
    <ScalarVariable name="target.rhand_constrained.x" valueReference="105" description="Right hand target after the constraint (x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 107 -->
    <ScalarVariable name="target.rhand_constrained.y" valueReference="106" description="Right hand target after the constraint (y)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 108 -->
    <ScalarVariable name="target.rhand_constrained.z" valueReference="107" description="Right hand target after the constraint (z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 109 -->
    <ScalarVariable name="force.lhand.norm" valueReference="108" description="Norm of the optimal left hand task force (QP)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 110 -->
    <ScalarVariable name="force.rhand.norm" valueReference="109" description="Norm of the optimal right hand task force (QP)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 111 -->
    <ScalarVariable name="force.com.norm" valueReference="110" description="Norm of the optimal CoM task force (QP)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 112 -->
    <ScalarVariable name="tau[1]" valueReference="111" description="Joint torque 1 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 113 -->
    <ScalarVariable name="tau[2]" valueReference="112" description="Joint torque 2 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 114 -->
    <ScalarVariable name="tau[3]" valueReference="113" description="Joint torque 3 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 115 -->
    <ScalarVariable name="tau[4]" valueReference="114" description="Joint torque 4 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 116 -->
    <ScalarVariable name="tau[5]" valueReference="115" description="Joint torque 5 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 117 -->
    <ScalarVariable name="tau[6]" valueReference="116" description="Joint torque 6 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 118 -->
    <ScalarVariable name="tau[7]" valueReference="117" description="Joint torque 7 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 119 -->
    <ScalarVariable name="tau[8]" valueReference="118" description="Joint torque 8 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 120 -->
    <ScalarVariable name="tau[9]" valueReference="119" description="Joint torque 9 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 121 -->
    <ScalarVariable name="tau[10]" valueReference="120" description="Joint torque 10 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 122 -->
    <ScalarVariable name="tau[11]" valueReference="121" description="Joint torque 11 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 123 -->
    <ScalarVariable name="tau[12]" valueReference="122" description="Joint torque 12 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 124 -->
    <ScalarVariable name="tau[13]" valueReference="123" description="Joint torque 13 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 125 -->
    <ScalarVariable name="tau[14]" valueReference="124" description="Joint torque 14 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 126 -->
    <ScalarVariable name="tau[15]" valueReference="125" description="Joint torque 15 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 127 -->
    <ScalarVariable name="tau[16]" valueReference="126" description="Joint torque 16 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 128 -->
    <ScalarVariable name="tau[17]" valueReference="127" description="Joint torque 17 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 129 -->
    <ScalarVariable name="tau[18]" valueReference="128" description="Joint torque 18 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 130 -->
    <ScalarVariable name="tau[19]" valueReference="129" description="Joint torque 19 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 131 -->
    <ScalarVariable name="tau[20]" valueReference="130" description="Joint torque 20 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 132 -->
    <ScalarVariable name="tau[21]" valueReference="131" description="Joint torque 21 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 133 -->
    <ScalarVariable name="tau[22]" valueReference="132" description="Joint torque 22 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 134 -->
    <ScalarVariable name="tau[23]" valueReference="133" description="Joint torque 23 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 135 -->
    <ScalarVariable name="tau[24]" valueReference="134" description="Joint torque 24 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 136 -->
    <ScalarVariable name="tau[25]" valueReference="135" description="Joint torque 25 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 137 -->
    <ScalarVariable name="tau[26]" valueReference="136" description="Joint torque 26 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 138 -->
    <ScalarVariable name="tau[27]" valueReference="137" description="Joint torque 27 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 139 -->
    <ScalarVariable name="tau[28]" valueReference="138" description="Joint torque 28 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 140 -->
    <ScalarVariable name="tau[29]" valueReference="139" description="Joint torque 29 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 141 -->
    <ScalarVariable name="tau[30]" valueReference="140" description="Joint torque 30 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 142 -->
    <ScalarVariable name="tau[31]" valueReference="141" description="Joint torque 31 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 143 -->
    <ScalarVariable name="tau[32]" valueReference="142" description="Joint torque 32 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 144 -->
    <ScalarVariable name="tau[33]" valueReference="143" description="Joint torque 33 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 145 -->
    <ScalarVariable name="tau[34]" valueReference="144" description="Joint torque 34 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 146 -->
    <ScalarVariable name="tau[35]" valueReference="145" description="Joint torque 35 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 147 -->
    <ScalarVariable name="tau[36]" valueReference="146" description="Joint torque 36 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 148 -->
    <ScalarVariable name="tau[37]" valueReference="147" description="Joint torque 37 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 149 -->
    <ScalarVariable name="tau[38]" valueReference="148" description="Joint torque 38 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 150 -->
    <ScalarVariable name="tau[39]" valueReference="149" description="Joint torque 39 (held over the control period, eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 151 -->
    <ScalarVariable name="q[1]" valueReference="150" description="Configuration: root position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 152 -->
    <ScalarVariable name="q[2]" valueReference="151" description="Configuration: root position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 153 -->
    <ScalarVariable name="q[3]" valueReference="152" description="Configuration: root position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 154 -->
    <ScalarVariable name="q[4]" valueReference="153" description="Configuration: root orientation quaternion (x, y, z, w)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 155 -->
    <ScalarVariable name="q[5]" valueReference="154" description="Configuration: root orientation quaternion (x, y, z, w)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 156 -->
    <ScalarVariable name="q[6]" valueReference="155" description="Configuration: root orientation quaternion (x, y, z, w)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 157 -->
    <ScalarVariable name="q[7]" valueReference="156" description="Configuration: root orientation quaternion (x, y, z, w)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 158 -->
    <ScalarVariable name="q[8]" valueReference="157" description="Configuration: joint angle 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 159 -->
    <ScalarVariable name="q[9]" valueReference="158" description="Configuration: joint angle 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 160 -->
    <ScalarVariable name="q[10]" valueReference="159" description="Configuration: joint angle 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 161 -->
    <ScalarVariable name="q[11]" valueReference="160" description="Configuration: joint angle 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 162 -->
    <ScalarVariable name="q[12]" valueReference="161" description="Configuration: joint angle 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 163 -->
    <ScalarVariable name="q[13]" valueReference="162" description="Configuration: joint angle 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 164 -->
    <ScalarVariable name="q[14]" valueReference="163" description="Configuration: joint angle 7" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 165 -->
    <ScalarVariable name="q[15]" valueReference="164" description="Configuration: joint angle 8" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 166 -->
    <ScalarVariable name="q[16]" valueReference="165" description="Configuration: joint angle 9" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 167 -->
    <ScalarVariable name="q[17]" valueReference="166" description="Configuration: joint angle 10" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 168 -->
    <ScalarVariable name="q[18]" valueReference="167" description="Configuration: joint angle 11" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 169 -->
    <ScalarVariable name="q[19]" valueReference="168" description="Configuration: joint angle 12" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 170 -->
    <ScalarVariable name="q[20]" valueReference="169" description="Configuration: joint angle 13" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 171 -->
    <ScalarVariable name="q[21]" valueReference="170" description="Configuration: joint angle 14" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 172 -->
    <ScalarVariable name="q[22]" valueReference="171" description="Configuration: joint angle 15" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 173 -->
    <ScalarVariable name="q[23]" valueReference="172" description="Configuration: joint angle 16" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 174 -->
    <ScalarVariable name="q[24]" valueReference="173" description="Configuration: joint angle 17" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 175 -->
    <ScalarVariable name="q[25]" valueReference="174" description="Configuration: joint angle 18" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 176 -->
    <ScalarVariable name="q[26]" valueReference="175" description="Configuration: joint angle 19" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 177 -->
    <ScalarVariable name="q[27]" valueReference="176" description="Configuration: joint angle 20" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 178 -->
    <ScalarVariable name="q[28]" valueReference="177" description="Configuration: joint angle 21" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 179 -->
    <ScalarVariable name="q[29]" valueReference="178" description="Configuration: joint angle 22" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 180 -->
    <ScalarVariable name="q[30]" valueReference="179" description="Configuration: joint angle 23" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 181 -->
    <ScalarVariable name="q[31]" valueReference="180" description="Configuration: joint angle 24" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 182 -->
    <ScalarVariable name="q[32]" valueReference="181" description="Configuration: joint angle 25" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 183 -->
    <ScalarVariable name="q[33]" valueReference="182" description="Configuration: joint angle 26" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 184 -->
    <ScalarVariable name="q[34]" valueReference="183" description="Configuration: joint angle 27" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 185 -->
    <ScalarVariable name="q[35]" valueReference="184" description="Configuration: joint angle 28" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 186 -->
    <ScalarVariable name="q[36]" valueReference="185" description="Configuration: joint angle 29" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 187 -->
    <ScalarVariable name="q[37]" valueReference="186" description="Configuration: joint angle 30" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 188 -->
    <ScalarVariable name="q[38]" valueReference="187" description="Configuration: joint angle 31" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 189 -->
    <ScalarVariable name="q[39]" valueReference="188" description="Configuration: joint angle 32" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 190 -->
    <ScalarVariable name="q[40]" valueReference="189" description="Configuration: joint angle 33" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 191 -->
    <ScalarVariable name="q[41]" valueReference="190" description="Configuration: joint angle 34" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 192 -->
    <ScalarVariable name="q[42]" valueReference="191" description="Configuration: joint angle 35" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 193 -->
    <ScalarVariable name="q[43]" valueReference="192" description="Configuration: joint angle 36" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 194 -->
    <ScalarVariable name="q[44]" valueReference="193" description="Configuration: joint angle 37" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 195 -->
    <ScalarVariable name="q[45]" valueReference="194" description="Configuration: joint angle 38" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 196 -->
    <ScalarVariable name="q[46]" valueReference="195" description="Configuration: joint angle 39" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 197 -->
    <ScalarVariable name="v[1]" valueReference="196" description="Velocity: root linear velocity, root frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 198 -->
    <ScalarVariable name="v[2]" valueReference="197" description="Velocity: root linear velocity, root frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 199 -->
    <ScalarVariable name="v[3]" valueReference="198" description="Velocity: root linear velocity, root frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 200 -->
    <ScalarVariable name="v[4]" valueReference="199" description="Velocity: root angular velocity, root frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 201 -->
    <ScalarVariable name="v[5]" valueReference="200" description="Velocity: root angular velocity, root frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 202 -->
    <ScalarVariable name="v[6]" valueReference="201" description="Velocity: root angular velocity, root frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 203 -->
    <ScalarVariable name="v[7]" valueReference="202" description="Velocity: joint velocity 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 204 -->
    <ScalarVariable name="v[8]" valueReference="203" description="Velocity: joint velocity 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 205 -->
    <ScalarVariable name="v[9]" valueReference="204" description="Velocity: joint velocity 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 206 -->
    <ScalarVariable name="v[10]" valueReference="205" description="Velocity: joint velocity 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 207 -->
    <ScalarVariable name="v[11]" valueReference="206" description="Velocity: joint velocity 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 208 -->
    <ScalarVariable name="v[12]" valueReference="207" description="Velocity: joint velocity 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 209 -->
    <ScalarVariable name="v[13]" valueReference="208" description="Velocity: joint velocity 7" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 210 -->
    <ScalarVariable name="v[14]" valueReference="209" description="Velocity: joint velocity 8" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 211 -->
    <ScalarVariable name="v[15]" valueReference="210" description="Velocity: joint velocity 9" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 212 -->
    <ScalarVariable name="v[16]" valueReference="211" description="Velocity: joint velocity 10" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 213 -->
    <ScalarVariable name="v[17]" valueReference="212" description="Velocity: joint velocity 11" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 214 -->
    <ScalarVariable name="v[18]" valueReference="213" description="Velocity: joint velocity 12" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 215 -->
    <ScalarVariable name="v[19]" valueReference="214" description="Velocity: joint velocity 13" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 216 -->
    <ScalarVariable name="v[20]" valueReference="215" description="Velocity: joint velocity 14" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 217 -->
    <ScalarVariable name="v[21]" valueReference="216" description="Velocity: joint velocity 15" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 218 -->
    <ScalarVariable name="v[22]" valueReference="217" description="Velocity: joint velocity 16" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 219 -->
    <ScalarVariable name="v[23]" valueReference="218" description="Velocity: joint velocity 17" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 220 -->
    <ScalarVariable name="v[24]" valueReference="219" description="Velocity: joint velocity 18" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 221 -->
    <ScalarVariable name="v[25]" valueReference="220" description="Velocity: joint velocity 19" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 222 -->
    <ScalarVariable name="v[26]" valueReference="221" description="Velocity: joint velocity 20" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 223 -->
    <ScalarVariable name="v[27]" valueReference="222" description="Velocity: joint velocity 21" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 224 -->
    <ScalarVariable name="v[28]" valueReference="223" description="Velocity: joint velocity 22" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 225 -->
    <ScalarVariable name="v[29]" valueReference="224" description="Velocity: joint velocity 23" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 226 -->
    <ScalarVariable name="v[30]" valueReference="225" description="Velocity: joint velocity 24" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 227 -->
    <ScalarVariable name="v[31]" valueReference="226" description="Velocity: joint velocity 25" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 228 -->
    <ScalarVariable name="v[32]" valueReference="227" description="Velocity: joint velocity 26" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 229 -->
    <ScalarVariable name="v[33]" valueReference="228" description="Velocity: joint velocity 27" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 230 -->
    <ScalarVariable name="v[34]" valueReference="229" description="Velocity: joint velocity 28" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 231 -->
    <ScalarVariable name="v[35]" valueReference="230" description="Velocity: joint velocity 29" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 232 -->
    <ScalarVariable name="v[36]" valueReference="231" description="Velocity: joint velocity 30" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 233 -->
    <ScalarVariable name="v[37]" valueReference="232" description="Velocity: joint velocity 31" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 234 -->
    <ScalarVariable name="v[38]" valueReference="233" description="Velocity: joint velocity 32" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 235 -->
    <ScalarVariable name="v[39]" valueReference="234" description="Velocity: joint velocity 33" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 236 -->
    <ScalarVariable name="v[40]" valueReference="235" description="Velocity: joint velocity 34" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 237 -->
    <ScalarVariable name="v[41]" valueReference="236" description="Velocity: joint velocity 35" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 238 -->
    <ScalarVariable name="v[42]" valueReference="237" description="Velocity: joint velocity 36" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 239 -->
    <ScalarVariable name="v[43]" valueReference="238" description="Velocity: joint velocity 37" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 240 -->
    <ScalarVariable name="v[44]" valueReference="239" description="Velocity: joint velocity 38" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 241 -->
    <ScalarVariable name="v[45]" valueReference="240" description="Velocity: joint velocity 39" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 242 -->
    <ScalarVariable name="contact.fn[1]" valueReference="241" description="Normal force at sole corner 1 (1-4 left, 5-8 right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 243 -->
    <ScalarVariable name="contact.fn[2]" valueReference="242" description="Normal force at sole corner 2 (1-4 left, 5-8 right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 244 -->
    <ScalarVariable name="contact.fn[3]" valueReference="243" description="Normal force at sole corner 3 (1-4 left, 5-8 right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 245 -->
    <ScalarVariable name="contact.fn[4]" valueReference="244" description="Normal force at sole corner 4 (1-4 left, 5-8 right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 246 -->
    <ScalarVariable name="contact.fn[5]" valueReference="245" description="Normal force at sole corner 5 (1-4 left, 5-8 right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 247 -->
    <ScalarVariable name="contact.fn[6]" valueReference="246" description="Normal force at sole corner 6 (1-4 left, 5-8 right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 248 -->
    <ScalarVariable name="contact.fn[7]" valueReference="247" description="Normal force at sole corner 7 (1-4 left, 5-8 right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 249 -->
    <ScalarVariable name="contact.fn[8]" valueReference="248" description="Normal force at sole corner 8 (1-4 left, 5-8 right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 250 -->
    <ScalarVariable name="contact.slip_max" valueReference="249" description="Largest tangential travel of a sole corner since its touchdown" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 251 -->
    <ScalarVariable name="contact.body.fn_total" valueReference="250" description="Sum of the ground's normal forces on the body other than the soles (trunk, limbs, head, hands)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 252 -->
    <ScalarVariable name="contact.body.count" valueReference="251" description="How many of the body's collision spheres touch the ground" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- 253 -->
    <ScalarVariable name="contact.depth_max" valueReference="252" description="The deepest any contact point (sole corner or sphere) is below the ground now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 254 -->
    <ScalarVariable name="status.fallen" valueReference="253" description="The VH has fallen: the pelvis below 0.45 m, or the body other than the soles carrying more than 20 N, for fall.duration; latched" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- 255 -->
    <ScalarVariable name="status.fall_time" valueReference="254" description="When the condition that made it a fall began; -1 until status.fallen" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 256 -->
    <ScalarVariable name="status.com_in_domain" valueReference="255" description="The CoM is inside its admissible sphere" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- 257 -->
    <ScalarVariable name="qp.status" valueReference="256" description="QP of the control instant: 0 solved, 1 inaccurate, 2 failed (fallback: gravity compensation), 3 not run (fallen, control.relax_when_fallen)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- 258 -->
    <ScalarVariable name="interaction.feedforward" valueReference="257" description="Take the interaction wrenches held over the coming step as known external wrenches: they enter the QP's root equilibrium (eq. 2b) and the torques (eq. 5), so a held load is compensated in the period it arrives, not only through the tasks' errors" causality="parameter" variability="tunable" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 259 -->
    <ScalarVariable name="interaction.lhand.force.x" valueReference="258" description="Force of a partner on the left hand, at its frame's origin (the hand task's point), world axes, held over the communication step" causality="input" variability="continuous">
      <Real unit="N" min="-5e+02" max="5e+02" start="0"/>
    </ScalarVariable>
    <!-- 260 -->
    <ScalarVariable name="interaction.lhand.force.y" valueReference="259" description="Force of a partner on the left hand, at its frame's origin (the hand task's point), world axes, held over the communication step" causality="input" variability="continuous">
      <Real unit="N" min="-5e+02" max="5e+02" start="0"/>
    </ScalarVariable>
    <!-- 261 -->
    <ScalarVariable name="interaction.lhand.force.z" valueReference="260" description="Force of a partner on the left hand, at its frame's origin (the hand task's point), world axes, held over the communication step" causality="input" variability="continuous">
      <Real unit="N" min="-5e+02" max="5e+02" start="0"/>
    </ScalarVariable>
    <!-- 262 -->
    <ScalarVariable name="interaction.lhand.moment.x" valueReference="261" description="Moment of a partner on the left hand, world axes, held over the communication step" causality="input" variability="continuous">
      <Real unit="N.m" min="-1e+02" max="1e+02" start="0"/>
    </ScalarVariable>
    <!-- 263 -->
    <ScalarVariable name="interaction.lhand.moment.y" valueReference="262" description="Moment of a partner on the left hand, world axes, held over the communication step" causality="input" variability="continuous">
      <Real unit="N.m" min="-1e+02" max="1e+02" start="0"/>
    </ScalarVariable>
    <!-- 264 -->
    <ScalarVariable name="interaction.lhand.moment.z" valueReference="263" description="Moment of a partner on the left hand, world axes, held over the communication step" causality="input" variability="continuous">
      <Real unit="N.m" min="-1e+02" max="1e+02" start="0"/>
    </ScalarVariable>
    <!-- 265 -->
    <ScalarVariable name="interaction.rhand.force.x" valueReference="264" description="Force of a partner on the right hand, at its frame's origin (the hand task's point), world axes, held over the communication step" causality="input" variability="continuous">
      <Real unit="N" min="-5e+02" max="5e+02" start="0"/>
    </ScalarVariable>
    <!-- 266 -->
    <ScalarVariable name="interaction.rhand.force.y" valueReference="265" description="Force of a partner on the right hand, at its frame's origin (the hand task's point), world axes, held over the communication step" causality="input" variability="continuous">
      <Real unit="N" min="-5e+02" max="5e+02" start="0"/>
    </ScalarVariable>
    <!-- 267 -->
    <ScalarVariable name="interaction.rhand.force.z" valueReference="266" description="Force of a partner on the right hand, at its frame's origin (the hand task's point), world axes, held over the communication step" causality="input" variability="continuous">
      <Real unit="N" min="-5e+02" max="5e+02" start="0"/>
    </ScalarVariable>
    <!-- 268 -->
    <ScalarVariable name="interaction.rhand.moment.x" valueReference="267" description="Moment of a partner on the right hand, world axes, held over the communication step" causality="input" variability="continuous">
      <Real unit="N.m" min="-1e+02" max="1e+02" start="0"/>
    </ScalarVariable>
    <!-- 269 -->
    <ScalarVariable name="interaction.rhand.moment.y" valueReference="268" description="Moment of a partner on the right hand, world axes, held over the communication step" causality="input" variability="continuous">
      <Real unit="N.m" min="-1e+02" max="1e+02" start="0"/>
    </ScalarVariable>
    <!-- 270 -->
    <ScalarVariable name="interaction.rhand.moment.z" valueReference="269" description="Moment of a partner on the right hand, world axes, held over the communication step" causality="input" variability="continuous">
      <Real unit="N.m" min="-1e+02" max="1e+02" start="0"/>
    </ScalarVariable>
    <!-- 271 -->
    <ScalarVariable name="interaction.pelvis.force.x" valueReference="270" description="Force of a partner on the pelvis, at the root frame's origin, world axes, held over the communication step (a push)" causality="input" variability="continuous">
      <Real unit="N" min="-1e+03" max="1e+03" start="0"/>
    </ScalarVariable>
    <!-- 272 -->
    <ScalarVariable name="interaction.pelvis.force.y" valueReference="271" description="Force of a partner on the pelvis, at the root frame's origin, world axes, held over the communication step (a push)" causality="input" variability="continuous">
      <Real unit="N" min="-1e+03" max="1e+03" start="0"/>
    </ScalarVariable>
    <!-- 273 -->
    <ScalarVariable name="interaction.pelvis.force.z" valueReference="272" description="Force of a partner on the pelvis, at the root frame's origin, world axes, held over the communication step (a push)" causality="input" variability="continuous">
      <Real unit="N" min="-1e+03" max="1e+03" start="0"/>
    </ScalarVariable>
    <!-- 274 -->
    <ScalarVariable name="lhand.vx" valueReference="273" description="Velocity of the left hand frame's origin, world axes (vx)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 275 -->
    <ScalarVariable name="lhand.vy" valueReference="274" description="Velocity of the left hand frame's origin, world axes (vy)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 276 -->
    <ScalarVariable name="lhand.vz" valueReference="275" description="Velocity of the left hand frame's origin, world axes (vz)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 277 -->
    <ScalarVariable name="lhand.rotation.x" valueReference="276" description="Orientation of the left hand frame in world axes as a rotation vector r, R = exp([r]x), |r| &lt;= pi (absolute; the orientation target is relative: R^d = exp(target) R_0, R_0 the standing one) (x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 278 -->
    <ScalarVariable name="lhand.rotation.y" valueReference="277" description="Orientation of the left hand frame in world axes as a rotation vector r, R = exp([r]x), |r| &lt;= pi (absolute; the orientation target is relative: R^d = exp(target) R_0, R_0 the standing one) (y)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 279 -->
    <ScalarVariable name="lhand.rotation.z" valueReference="278" description="Orientation of the left hand frame in world axes as a rotation vector r, R = exp([r]x), |r| &lt;= pi (absolute; the orientation target is relative: R^d = exp(target) R_0, R_0 the standing one) (z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 280 -->
    <ScalarVariable name="lhand.wx" valueReference="279" description="Angular velocity of the left hand frame, world axes (wx)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 281 -->
    <ScalarVariable name="lhand.wy" valueReference="280" description="Angular velocity of the left hand frame, world axes (wy)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 282 -->
    <ScalarVariable name="lhand.wz" valueReference="281" description="Angular velocity of the left hand frame, world axes (wz)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 283 -->
    <ScalarVariable name="rhand.vx" valueReference="282" description="Velocity of the right hand frame's origin, world axes (vx)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 284 -->
    <ScalarVariable name="rhand.vy" valueReference="283" description="Velocity of the right hand frame's origin, world axes (vy)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 285 -->
    <ScalarVariable name="rhand.vz" valueReference="284" description="Velocity of the right hand frame's origin, world axes (vz)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 286 -->
    <ScalarVariable name="rhand.rotation.x" valueReference="285" description="Orientation of the right hand frame in world axes as a rotation vector r, R = exp([r]x), |r| &lt;= pi (absolute; the orientation target is relative: R^d = exp(target) R_0, R_0 the standing one) (x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 287 -->
    <ScalarVariable name="rhand.rotation.y" valueReference="286" description="Orientation of the right hand frame in world axes as a rotation vector r, R = exp([r]x), |r| &lt;= pi (absolute; the orientation target is relative: R^d = exp(target) R_0, R_0 the standing one) (y)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 288 -->
    <ScalarVariable name="rhand.rotation.z" valueReference="287" description="Orientation of the right hand frame in world axes as a rotation vector r, R = exp([r]x), |r| &lt;= pi (absolute; the orientation target is relative: R^d = exp(target) R_0, R_0 the standing one) (z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 289 -->
    <ScalarVariable name="rhand.wx" valueReference="288" description="Angular velocity of the right hand frame, world axes (wx)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 290 -->
    <ScalarVariable name="rhand.wy" valueReference="289" description="Angular velocity of the right hand frame, world axes (wy)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 291 -->
    <ScalarVariable name="rhand.wz" valueReference="290" description="Angular velocity of the right hand frame, world axes (wz)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 292 -->
    <ScalarVariable name="pelvis.x" valueReference="291" description="Position of the root frame's origin (the pelvis), where interaction.pelvis.force acts (x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 293 -->
    <ScalarVariable name="pelvis.y" valueReference="292" description="Position of the root frame's origin (the pelvis), where interaction.pelvis.force acts (y)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 294 -->
    <ScalarVariable name="pelvis.z" valueReference="293" description="Position of the root frame's origin (the pelvis), where interaction.pelvis.force acts (z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 295 -->
    <ScalarVariable name="pelvis.vx" valueReference="294" description="Velocity of the root frame's origin, world axes (vx)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 296 -->
    <ScalarVariable name="pelvis.vy" valueReference="295" description="Velocity of the root frame's origin, world axes (vy)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 297 -->
    <ScalarVariable name="pelvis.vz" valueReference="296" description="Velocity of the root frame's origin, world axes (vz)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 298 -->
    <ScalarVariable name="energy.port_work" valueReference="297" description="Work of every interaction input on the body since the start: the integral of F.v + M.w at the hands and F.v at the pelvis; (E + V)(t) - (E + V)(0) - actuator, contact, stop and port work = energy.balance_error" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies=""/>
      <Unknown index="67" dependencies=""/>
      <Unknown index="68" dependencies=""/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies="49 50 51"/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="73" dependencies=""/>
      <Unknown index="74" dependencies=""/>
      <Unknown index="75" dependencies=""/>
      <Unknown index="76" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies=""/>
      <Unknown index="79" dependencies="49 50 51"/>
      <Unknown index="80" dependencies="52 53 54 55 56 57 58 59 60 61 62 63"/>
      <Unknown index="81" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="82" dependencies="49 50 51"/>
      <Unknown index="83" dependencies="49 50 51"/>
      <Unknown index="84" dependencies=""/>
      <Unknown index="85" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="86" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="87" dependencies=""/>
      <Unknown index="88" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="89" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="90" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="91" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="92" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="93" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="94" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="95" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="96" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="97" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="98" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="99" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="100" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="101" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="102" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="103" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="104" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="105" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="106" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="107" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="108" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="109" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="110" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="111" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="112" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="113" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="114" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="115" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="116" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="117" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="118" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="119" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="120" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="121" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="122" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="123" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="124" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="125" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="126" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="127" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="128" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="129" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="130" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="131" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="132" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="133" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="134" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="135" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="136" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="137" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="138" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="139" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="140" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="141" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="142" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="143" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="144" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="145" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="146" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="147" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="148" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="149" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="150" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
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
      <Unknown index="225" dependencies=""/>
      <Unknown index="226" dependencies=""/>
      <Unknown index="227" dependencies=""/>
      <Unknown index="228" dependencies=""/>
      <Unknown index="229" dependencies=""/>
      <Unknown index="230" dependencies=""/>
      <Unknown index="231" dependencies=""/>
      <Unknown index="232" dependencies=""/>
      <Unknown index="233" dependencies=""/>
      <Unknown index="234" dependencies=""/>
      <Unknown index="235" dependencies=""/>
      <Unknown index="236" dependencies=""/>
      <Unknown index="237" dependencies=""/>
      <Unknown index="238" dependencies=""/>
      <Unknown index="239" dependencies=""/>
      <Unknown index="240" dependencies=""/>
      <Unknown index="241" dependencies=""/>
      <Unknown index="242" dependencies=""/>
      <Unknown index="243" dependencies=""/>
      <Unknown index="244" dependencies=""/>
      <Unknown index="245" dependencies=""/>
      <Unknown index="246" dependencies=""/>
      <Unknown index="247" dependencies=""/>
      <Unknown index="248" dependencies=""/>
      <Unknown index="249" dependencies=""/>
      <Unknown index="250" dependencies=""/>
      <Unknown index="251" dependencies=""/>
      <Unknown index="252" dependencies=""/>
      <Unknown index="253" dependencies=""/>
      <Unknown index="254" dependencies=""/>
      <Unknown index="255" dependencies=""/>
      <Unknown index="256" dependencies="49 50 51"/>
      <Unknown index="257" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273"/>
      <Unknown index="274" dependencies=""/>
      <Unknown index="275" dependencies=""/>
      <Unknown index="276" dependencies=""/>
      <Unknown index="277" dependencies=""/>
      <Unknown index="278" dependencies=""/>
      <Unknown index="279" dependencies=""/>
      <Unknown index="280" dependencies=""/>
      <Unknown index="281" dependencies=""/>
      <Unknown index="282" dependencies=""/>
      <Unknown index="283" dependencies=""/>
      <Unknown index="284" dependencies=""/>
      <Unknown index="285" dependencies=""/>
      <Unknown index="286" dependencies=""/>
      <Unknown index="287" dependencies=""/>
      <Unknown index="288" dependencies=""/>
      <Unknown index="289" dependencies=""/>
      <Unknown index="290" dependencies=""/>
      <Unknown index="291" dependencies=""/>
      <Unknown index="292" dependencies=""/>
      <Unknown index="293" dependencies=""/>
      <Unknown index="294" dependencies=""/>
      <Unknown index="295" dependencies=""/>
      <Unknown index="296" dependencies=""/>
      <Unknown index="297" dependencies=""/>
      <Unknown index="298" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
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
      <Unknown index="227"/>
      <Unknown index="228"/>
      <Unknown index="229"/>
      <Unknown index="230"/>
      <Unknown index="231"/>
      <Unknown index="232"/>
      <Unknown index="233"/>
      <Unknown index="234"/>
      <Unknown index="235"/>
      <Unknown index="236"/>
      <Unknown index="237"/>
      <Unknown index="238"/>
      <Unknown index="239"/>
      <Unknown index="240"/>
      <Unknown index="241"/>
      <Unknown index="242"/>
      <Unknown index="243"/>
      <Unknown index="244"/>
      <Unknown index="245"/>
      <Unknown index="246"/>
      <Unknown index="247"/>
      <Unknown index="248"/>
      <Unknown index="249"/>
      <Unknown index="250"/>
      <Unknown index="251"/>
      <Unknown index="252"/>
      <Unknown index="253"/>
      <Unknown index="254"/>
      <Unknown index="255"/>
      <Unknown index="256"/>
      <Unknown index="257"/>
      <Unknown index="274"/>
      <Unknown index="275"/>
      <Unknown index="276"/>
      <Unknown index="277"/>
      <Unknown index="278"/>
      <Unknown index="279"/>
      <Unknown index="280"/>
      <Unknown index="281"/>
      <Unknown index="282"/>
      <Unknown index="283"/>
      <Unknown index="284"/>
      <Unknown index="285"/>
      <Unknown index="286"/>
      <Unknown index="287"/>
      <Unknown index="288"/>
      <Unknown index="289"/>
      <Unknown index="290"/>
      <Unknown index="291"/>
      <Unknown index="292"/>
      <Unknown index="293"/>
      <Unknown index="294"/>
      <Unknown index="295"/>
      <Unknown index="296"/>
      <Unknown index="297"/>
      <Unknown index="298"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
