<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from fmu/variable_table.cpp by modelDescription/write_model_description; do not edit. -->
<fmiModelDescription
  fmiVersion="3.0"
  modelName="VirtualHuman"
  instantiationToken="{6b52fcbf-2636-62a6-fdca-e5714a403629}"
  description="A 70 kg virtual human (6 root + 39 joint DoF) on flat ground that keeps its balance while it reaches with its hands: energy-based two-level prioritized control (Liu et al., ROBIO 2011), CVODE integration"
  version="0.1.0"
  generationTool="VirtualHuman 0.1.0 (fmu/variable_table.cpp)"
  variableNamingConvention="structured">
  <CoSimulation
    modelIdentifier="VirtualHuman"
    needsExecutionTool="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canGetAndSetFMUState="true"
    canSerializeFMUState="true"
    providesDirectionalDerivatives="false"
    providesAdjointDerivatives="false"
    providesPerElementDependencies="false"
    canHandleVariableCommunicationStepSize="true"
    maxOutputDerivativeOrder="0"
    providesIntermediateUpdate="false"
    mightReturnEarlyFromDoStep="false"
    canReturnEarlyAfterIntermediateUpdate="false"
    hasEventMode="false"
    providesEvaluateDiscreteStates="false"/>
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
    <Unit name="m"><BaseUnit m="1"/><DisplayUnit name="mm" factor="1000"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/><DisplayUnit name="deg" factor="57.295779513082323"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/><DisplayUnit name="deg/s" factor="57.295779513082323"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="s/m"><BaseUnit m="-1" s="1"/></Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="Position" quantity="Length" unit="m"/>
    <Float64Type name="Force" quantity="Force" unit="N"/>
    <Float64Type name="Energy" quantity="Energy" unit="J"/>
    <Float64Type name="Torque" quantity="Torque" unit="N.m"/>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Errors: refused calls and values, failed initialization"/>
    <Category name="logStatusWarning" description="Warnings: a step discarded (integration failed), a QP fallback"/>
    <Category name="logEvents" description="Lifecycle: instantiation, initialization, reset, FMU states"/>
    <Category name="logAll" description="Every call"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="298" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="com.kp" valueReference="0" description="CoM task stiffness (high priority); at most 2e4: sqrt(kp / 70 kg) = 17 rad/s, well inside what a 10 ms control period tracks" causality="parameter" variability="tunable" initial="exact" unit="N/m" min="0" max="2e+04" start="1e+03"/>
    <Float64 name="com.kd" valueReference="1" description="CoM task damping; at most 5e3: damping ratio 2 at the largest com.kp" causality="parameter" variability="tunable" initial="exact" unit="N.s/m" min="0" max="5e+03" start="5e+02"/>
    <Float64 name="hand.kp" valueReference="2" description="Hand task translational stiffness (low priority; ICRA 2011: 400); at most 1e4, 25 times the paper's" causality="parameter" variability="tunable" initial="exact" unit="N/m" min="0" max="1e+04" start="4e+02"/>
    <Float64 name="hand.kd" valueReference="3" description="Hand task translational damping (ICRA 2011: 40); at most 1e3" causality="parameter" variability="tunable" initial="exact" unit="N.s/m" min="0" max="1e+03" start="4e+01"/>
    <Float64 name="hand.kp_rot" valueReference="4" description="Hand task rotational stiffness (ICRA 2011: 2); at most 100, 50 times the paper's" causality="parameter" variability="tunable" initial="exact" unit="N.m/rad" min="0" max="1e+02" start="2"/>
    <Float64 name="hand.kd_rot" valueReference="5" description="Hand task rotational damping (ICRA 2011: 0.1); at most 10" causality="parameter" variability="tunable" initial="exact" unit="N.m.s/rad" min="0" max="1e+01" start="0.1"/>
    <Float64 name="waist.kp" valueReference="6" description="Waist (pelvis orientation) task stiffness; at most 2e3: about 40 rad/s on the trunk, inside what the control period tracks" causality="parameter" variability="tunable" initial="exact" unit="N.m/rad" min="0" max="2e+03" start="1e+02"/>
    <Float64 name="waist.kd" valueReference="7" description="Waist task damping; at most 200" causality="parameter" variability="tunable" initial="exact" unit="N.m.s/rad" min="0" max="2e+02" start="1e+01"/>
    <Float64 name="weight.com" valueReference="8" description="QP weight of the CoM task (ICRA 2011: 1e4); the range spans the paper's value by decades and keeps the QP's conditioning workable" causality="parameter" variability="tunable" initial="exact" unit="1" min="1" max="1e+06" start="1e+04"/>
    <Float64 name="weight.hand" valueReference="9" description="QP weight of each hand task (ICRA 2011: 2000); the range spans the paper's value by decades and keeps the QP's conditioning workable" causality="parameter" variability="tunable" initial="exact" unit="1" min="0.1" max="1e+05" start="2e+03"/>
    <Float64 name="weight.waist" valueReference="10" description="QP weight of the waist task (ICRA 2011: 1000); the range spans the paper's value by decades and keeps the QP's conditioning workable" causality="parameter" variability="tunable" initial="exact" unit="1" min="0.1" max="1e+05" start="1e+03"/>
    <Float64 name="weight.contact" valueReference="11" description="QP weight of the contact forces (ICRA 2011: 1); the range spans the paper's value by decades and keeps the QP's conditioning workable" causality="parameter" variability="tunable" initial="exact" unit="1" min="0.001" max="1e+03" start="1"/>
    <Float64 name="weight.gravity" valueReference="12" description="QP weight of the root's gravity term (ICRA 2011: 1e5); the range spans the paper's value by decades and keeps the QP's conditioning workable" causality="parameter" variability="tunable" initial="exact" unit="1" min="1e+02" max="1e+07" start="1e+05"/>
    <Float64 name="domain.radius" valueReference="13" description="Radius of the CoM's admissible sphere around its target (motion constraint); 5 mm to 0.5 m, beyond which the CoM would leave the feet behind" causality="parameter" variability="tunable" initial="exact" declaredType="Position" min="0.005" max="0.5" start="0.05"/>
    <Float64 name="domain.waist_angle" valueReference="14" description="Admissible angle of the waist (pelvis orientation) from upright, when the waist is on a level above others: U_waist^max = 1/2 waist.kp angle^2 bounds the levels below (docs/energy_bound.md)" causality="parameter" variability="tunable" initial="exact" unit="rad" min="0.001" max="1.5" start="0.05"/>
    <Int32 name="level.com" valueReference="15" description="Priority level of the com task in the energy bound: 1 highest, 0 outside the bound (acts whole, never shrunk); the paper's is 1. Level 1 must hold the CoM or the waist (docs/energy_bound.md)" causality="parameter" variability="fixed" initial="exact" min="0" max="5" start="1"/>
    <Int32 name="level.waist" valueReference="16" description="Priority level of the waist task in the energy bound: 1 highest, 0 outside the bound (acts whole, never shrunk); the paper's is 0. Level 1 must hold the CoM or the waist (docs/energy_bound.md)" causality="parameter" variability="fixed" initial="exact" min="0" max="5" start="0"/>
    <Int32 name="level.posture" valueReference="17" description="Priority level of the posture task in the energy bound: 1 highest, 0 outside the bound (acts whole, never shrunk); the paper's is 2. Level 1 must hold the CoM or the waist (docs/energy_bound.md)" causality="parameter" variability="fixed" initial="exact" min="0" max="5" start="2"/>
    <Int32 name="level.lhand.position" valueReference="18" description="Priority level of the lhand.position task in the energy bound: 1 highest, 0 outside the bound (acts whole, never shrunk); the paper's is 2. Level 1 must hold the CoM or the waist (docs/energy_bound.md)" causality="parameter" variability="fixed" initial="exact" min="0" max="5" start="2"/>
    <Int32 name="level.lhand.orientation" valueReference="19" description="Priority level of the lhand.orientation task in the energy bound: 1 highest, 0 outside the bound (acts whole, never shrunk); the paper's is 0. Level 1 must hold the CoM or the waist (docs/energy_bound.md)" causality="parameter" variability="fixed" initial="exact" min="0" max="5" start="0"/>
    <Int32 name="level.rhand.position" valueReference="20" description="Priority level of the rhand.position task in the energy bound: 1 highest, 0 outside the bound (acts whole, never shrunk); the paper's is 2. Level 1 must hold the CoM or the waist (docs/energy_bound.md)" causality="parameter" variability="fixed" initial="exact" min="0" max="5" start="2"/>
    <Int32 name="level.rhand.orientation" valueReference="21" description="Priority level of the rhand.orientation task in the energy bound: 1 highest, 0 outside the bound (acts whole, never shrunk); the paper's is 0. Level 1 must hold the CoM or the waist (docs/energy_bound.md)" causality="parameter" variability="fixed" initial="exact" min="0" max="5" start="0"/>
    <Float64 name="contact.margin" valueReference="22" description="Least normal component of each friction-cone face in the QP; at most 50 N, below a corner's share of body weight (86 N)" causality="parameter" variability="tunable" initial="exact" declaredType="Force" min="0" max="5e+01" start="5"/>
    <Float64 name="contact.mu" valueReference="23" description="Foot-ground friction coefficient (plant and QP; ICRA 2011: 1.0); 0.05 (ice) to 2 (rubber on rough concrete)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0.05" max="2" start="1"/>
    <Float64 name="contact.stiffness" valueReference="24" description="Hunt-Crossley contact stiffness k in f = k d^1.5 (1 + 1.5 c d'); 1e5 (a soft mat: 9 mm under a corner's share of weight) to 1e8 (0.1 mm)" causality="parameter" variability="fixed" initial="exact" unit="N/m1.5" min="1e+05" max="1e+08" start="4.7e+06"/>
    <Float64 name="contact.damping" valueReference="25" description="Hunt-Crossley contact damping c; at most 10 s/m, beyond the softest materials' Hunt-Crossley damping" causality="parameter" variability="fixed" initial="exact" unit="s/m" min="0" max="1e+01" start="2"/>
    <Float64 name="contact.body.stiffness" valueReference="26" description="Hunt-Crossley stiffness of the body's collision spheres (trunk, limbs, head, hands) against the ground; damping and friction as the soles'; 1e5 to 1e8, as the soles'" causality="parameter" variability="fixed" initial="exact" unit="N/m1.5" min="1e+05" max="1e+08" start="2e+06"/>
    <Float64 name="fall.duration" valueReference="27" description="How long the pelvis must stay below its threshold, or the body other than the soles carry ground load, for a fall (status.fallen)" causality="parameter" variability="fixed" initial="exact" unit="s" min="0" max="1e+01" start="0.2"/>
    <Boolean name="control.relax_when_fallen" valueReference="28" description="Once fallen, stop balancing and reaching: the joints are only damped, and the body comes to rest (qp.status 3)" causality="parameter" variability="tunable" initial="exact" start="true"/>
    <Float64 name="control.period" valueReference="29" description="Control period: torques are held between control instants (ROBIO 2011: 0.01); 1 ms (a 1 kHz servo) to 50 ms (slower than human reflexes), which bounds the controller's work per simulated second" causality="parameter" variability="fixed" initial="exact" unit="s" min="0.001" max="0.05" start="0.01"/>
    <Float64 name="posture.frequency" valueReference="30" description="Natural frequency of the weak joint posture task; at most 20 rad/s: a weak task, inside what the control period tracks" causality="parameter" variability="fixed" initial="exact" unit="rad/s" min="0" max="2e+01" start="4"/>
    <Float64 name="solver.rtol" valueReference="31" description="CVODE relative tolerance (fmi2SetupExperiment's tolerance, if given, replaces it); the default keeps S1's CoM within 3e-5 m of a run at 1e-10; 1e-10 to 1e-2 (a tolerance from fmi2SetupExperiment outside it is clamped to it, with a warning)" causality="parameter" variability="fixed" initial="exact" unit="1" min="1e-10" max="0.01" start="0.0001"/>
    <Float64 name="solver.atol" valueReference="32" description="CVODE absolute tolerance of positions in m and rad (velocities: 100 times it; joint coordinates scaled by sqrt(1 kg m^2 / their inertia)); 1e-12 to 1e-3" causality="parameter" variability="fixed" initial="exact" unit="1" min="1e-12" max="0.001" start="1e-06"/>
    <Int32 name="solver.max_steps" valueReference="33" description="CVODE steps allowed per control period (200 to 20000): a period that needs more is discarded (fmi2Discard) instead of running on, which bounds the work of any fmi2DoStep (standing needs 2-6 steps per period after the first ones, a landing over 400)" causality="parameter" variability="fixed" initial="exact" min="200" max="20000" start="20000"/>
    <Int32 name="qp.solver" valueReference="34" description="QP engine of the controller: 1 = dual active set (DAQP, the default; hot-started from the last period's working set), 2 = SQP (NLopt's SLSQP; about 30 times slower)" causality="parameter" variability="fixed" initial="exact" min="1" max="2" start="1"/>
    <String name="model.urdf" valueReference="35" description="Path of the body's URDF, a readable regular file of at most 16 MiB (no FIFO or device); empty: the URDF in the FMU's resources" causality="parameter" variability="fixed" initial="exact">
      <Start value=""/>
    </String>
    <Boolean name="model.hold_pose" valueReference="36" description="Start with the forearms forward, the hands in front of the pelvis at belly height (the pose that holds a box in both hands: shoulders 0.2 rad, elbows 1.1 rad flexed), in static equilibrium at t = 0; false: arms down, the paper's scenarios' start. The hand targets the master does not set follow the pose" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="model.mass" valueReference="37" description="Total mass of the body" causality="calculatedParameter" variability="fixed" initial="calculated" unit="kg"/>
    <Float64 name="model.shoulder_height" valueReference="38" description="Height of the left shoulder joint in the standing pose (the scenarios' target height)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Position"/>
    <Float64 name="initial.com.x" valueReference="39" description="CoM in the standing pose at t = 0" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Position"/>
    <Float64 name="initial.com.y" valueReference="40" description="CoM in the standing pose at t = 0" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Position"/>
    <Float64 name="initial.com.z" valueReference="41" description="CoM in the standing pose at t = 0" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Position"/>
    <Float64 name="initial.lhand.x" valueReference="42" description="Left hand in the standing pose at t = 0" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Position"/>
    <Float64 name="initial.lhand.y" valueReference="43" description="Left hand in the standing pose at t = 0" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Position"/>
    <Float64 name="initial.lhand.z" valueReference="44" description="Left hand in the standing pose at t = 0" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Position"/>
    <Float64 name="initial.rhand.x" valueReference="45" description="Right hand in the standing pose at t = 0" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Position"/>
    <Float64 name="initial.rhand.y" valueReference="46" description="Right hand in the standing pose at t = 0" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Position"/>
    <Float64 name="initial.rhand.z" valueReference="47" description="Right hand in the standing pose at t = 0" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Position"/>
    <Float64 name="target.com.x" valueReference="48" description="CoM target (high priority task), world frame; within 1 m of the feet horizontally, 0.3 m (a deep squat) to 1.5 m high" causality="input" variability="continuous" declaredType="Position" min="-1" max="1" start="0.001341570300652279"/>
    <Float64 name="target.com.y" valueReference="49" description="CoM target (high priority task), world frame; within 1 m of the feet horizontally, 0.3 m (a deep squat) to 1.5 m high" causality="input" variability="continuous" declaredType="Position" min="-1" max="1" start="-7.33540212698764e-18"/>
    <Float64 name="target.com.z" valueReference="50" description="CoM target (high priority task), world frame; within 1 m of the feet horizontally, 0.3 m (a deep squat) to 1.5 m high" causality="input" variability="continuous" declaredType="Position" min="0.3" max="1.5" start="0.9914529460059096"/>
    <Float64 name="target.lhand.x" valueReference="51" description="Left hand target (low priority task), world frame; within 3 m of the feet horizontally (the paper's out-of-reach targets are 2 m away), -0.5 to 3 m high" causality="input" variability="continuous" declaredType="Position" min="-3" max="3" start="0.04690586656843834"/>
    <Float64 name="target.lhand.y" valueReference="52" description="Left hand target (low priority task), world frame; within 3 m of the feet horizontally (the paper's out-of-reach targets are 2 m away), -0.5 to 3 m high" causality="input" variability="continuous" declaredType="Position" min="-3" max="3" start="0.18"/>
    <Float64 name="target.lhand.z" valueReference="53" description="Left hand target (low priority task), world frame; within 3 m of the feet horizontally (the paper's out-of-reach targets are 2 m away), -0.5 to 3 m high" causality="input" variability="continuous" declaredType="Position" min="-0.5" max="3" start="0.8357590041578018"/>
    <Float64 name="target.rhand.x" valueReference="54" description="Right hand target (low priority task), world frame; within 3 m of the feet horizontally, -0.5 to 3 m high" causality="input" variability="continuous" declaredType="Position" min="-3" max="3" start="0.04690586656843834"/>
    <Float64 name="target.rhand.y" valueReference="55" description="Right hand target (low priority task), world frame; within 3 m of the feet horizontally, -0.5 to 3 m high" causality="input" variability="continuous" declaredType="Position" min="-3" max="3" start="-0.18"/>
    <Float64 name="target.rhand.z" valueReference="56" description="Right hand target (low priority task), world frame; within 3 m of the feet horizontally, -0.5 to 3 m high" causality="input" variability="continuous" declaredType="Position" min="-0.5" max="3" start="0.8357590041578018"/>
    <Float64 name="target.lhand.rotation.x" valueReference="57" description="Left hand orientation target: rotation vector from the standing orientation, world frame (R^d = exp(r) R_0; 0 holds the hand as it stands); each component within +-pi" causality="input" variability="continuous" unit="rad" min="-3.141592653589793" max="3.141592653589793" start="0"/>
    <Float64 name="target.lhand.rotation.y" valueReference="58" description="Left hand orientation target: rotation vector from the standing orientation, world frame (R^d = exp(r) R_0; 0 holds the hand as it stands); each component within +-pi" causality="input" variability="continuous" unit="rad" min="-3.141592653589793" max="3.141592653589793" start="0"/>
    <Float64 name="target.lhand.rotation.z" valueReference="59" description="Left hand orientation target: rotation vector from the standing orientation, world frame (R^d = exp(r) R_0; 0 holds the hand as it stands); each component within +-pi" causality="input" variability="continuous" unit="rad" min="-3.141592653589793" max="3.141592653589793" start="0"/>
    <Float64 name="target.rhand.rotation.x" valueReference="60" description="Right hand orientation target: rotation vector from the standing orientation, world frame (R^d = exp(r) R_0; 0 holds the hand as it stands); each component within +-pi" causality="input" variability="continuous" unit="rad" min="-3.141592653589793" max="3.141592653589793" start="0"/>
    <Float64 name="target.rhand.rotation.y" valueReference="61" description="Right hand orientation target: rotation vector from the standing orientation, world frame (R^d = exp(r) R_0; 0 holds the hand as it stands); each component within +-pi" causality="input" variability="continuous" unit="rad" min="-3.141592653589793" max="3.141592653589793" start="0"/>
    <Float64 name="target.rhand.rotation.z" valueReference="62" description="Right hand orientation target: rotation vector from the standing orientation, world frame (R^d = exp(r) R_0; 0 holds the hand as it stands); each component within +-pi" causality="input" variability="continuous" unit="rad" min="-3.141592653589793" max="3.141592653589793" start="0"/>
    <Boolean name="constraint.enabled" valueReference="63" description="Energy-based motion constraint on the low-priority targets (eq. 13-17)" causality="input" variability="discrete" start="true"/>
    <Float64 name="com.x" valueReference="64" description="Centre of mass (x)" causality="output" variability="continuous" initial="calculated" declaredType="Position"/>
    <Float64 name="com.y" valueReference="65" description="Centre of mass (y)" causality="output" variability="continuous" initial="calculated" declaredType="Position"/>
    <Float64 name="com.z" valueReference="66" description="Centre of mass (z)" causality="output" variability="continuous" initial="calculated" declaredType="Position"/>
    <Float64 name="com.vx" valueReference="67" description="Centre of mass velocity (vx)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="com.vy" valueReference="68" description="Centre of mass velocity (vy)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="com.vz" valueReference="69" description="Centre of mass velocity (vz)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="com.distance" valueReference="70" description="Distance of the CoM from its target" causality="output" variability="continuous" initial="calculated" declaredType="Position"/>
    <Float64 name="lhand.x" valueReference="71" description="Left hand position (x)" causality="output" variability="continuous" initial="calculated" declaredType="Position"/>
    <Float64 name="lhand.y" valueReference="72" description="Left hand position (y)" causality="output" variability="continuous" initial="calculated" declaredType="Position"/>
    <Float64 name="lhand.z" valueReference="73" description="Left hand position (z)" causality="output" variability="continuous" initial="calculated" declaredType="Position"/>
    <Float64 name="rhand.x" valueReference="74" description="Right hand position (x)" causality="output" variability="continuous" initial="calculated" declaredType="Position"/>
    <Float64 name="rhand.y" valueReference="75" description="Right hand position (y)" causality="output" variability="continuous" initial="calculated" declaredType="Position"/>
    <Float64 name="rhand.z" valueReference="76" description="Right hand position (z)" causality="output" variability="continuous" initial="calculated" declaredType="Position"/>
    <Float64 name="energy.kinetic" valueReference="77" description="Kinetic energy E = 1/2 v^T M v" causality="output" variability="continuous" initial="calculated" declaredType="Energy"/>
    <Float64 name="energy.U_com" valueReference="78" description="CoM task potential at the control instant (eq. 13)" causality="output" variability="continuous" initial="calculated" declaredType="Energy"/>
    <Float64 name="energy.U_hands" valueReference="79" description="Low-priority potentials at the original targets, control instant (eq. 13)" causality="output" variability="continuous" initial="calculated" declaredType="Energy"/>
    <Float64 name="energy.U_hands_constrained" valueReference="80" description="Low-priority potentials at the shrunk targets, control instant (eq. 17)" causality="output" variability="continuous" initial="calculated" declaredType="Energy"/>
    <Float64 name="energy.theta1" valueReference="81" description="Theta1 = E + U_com at the control instant (eq. 14)" causality="output" variability="continuous" initial="calculated" declaredType="Energy"/>
    <Float64 name="energy.bound" valueReference="82" description="Bound U_com_max - Theta1 at the control instant (eq. 15)" causality="output" variability="continuous" initial="calculated" declaredType="Energy"/>
    <Float64 name="energy.balance_error" valueReference="83" description="(E + V)(t) - (E + V)(0) - work of actuators, contacts, stops and interaction ports (energy.port_work)" causality="output" variability="continuous" initial="calculated" declaredType="Energy"/>
    <Float64 name="constraint.alpha" valueReference="84" description="Shrink factor of the low-priority targets (eq. 17): the smallest of constraint.alpha[k]" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Boolean name="constraint.active" valueReference="85" description="The motion constraint shrinks the targets (alpha &lt; 1)" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="waist.angle" valueReference="86" description="Angle of the waist (pelvis) from upright at the control instant" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="constraint.alpha_levels" valueReference="87" description="Shrink factor alpha_k of each priority level's targets (EB-8), levels 1-5 (FMI 2.0: constraint.alpha[k])" causality="output" variability="continuous" initial="calculated" unit="1">
      <Dimension start="5"/>
    </Float64>
    <Float64 name="energy.theta_levels" valueReference="92" description="Storage Theta_k = E + potentials of levels 1..k at their shrunk targets (EB-6), levels 1-5 (FMI 2.0: energy.theta[k])" causality="output" variability="continuous" initial="calculated" declaredType="Energy">
      <Dimension start="5"/>
    </Float64>
    <Float64 name="energy.bound_levels" valueReference="97" description="Energy B_k left below level k: U^max_k - Theta_k (EB-7), levels 1-5 (FMI 2.0: energy.bound[k])" causality="output" variability="continuous" initial="calculated" declaredType="Energy">
      <Dimension start="5"/>
    </Float64>
    <Float64 name="target.lhand_constrained.x" valueReference="102" description="Left hand target after the constraint (x)" causality="output" variability="continuous" initial="calculated" declaredType="Position"/>
    <Float64 name="target.lhand_constrained.y" valueReference="103" description="Left hand target after the constraint (y)" causality="output" variability="continuous" initial="calculated" declaredType="Position"/>
    <Float64 name="target.lhand_constrained.z" valueReference="104" description="Left hand target after the constraint (z)" causality="output" variability="continuous" initial="calculated" declaredType="Position"/>
    <Float64 name="target.rhand_constrained.x" valueReference="105" description="Right hand target after the constraint (x)" causality="output" variability="continuous" initial="calculated" declaredType="Position"/>
    <Float64 name="target.rhand_constrained.y" valueReference="106" description="Right hand target after the constraint (y)" causality="output" variability="continuous" initial="calculated" declaredType="Position"/>
    <Float64 name="target.rhand_constrained.z" valueReference="107" description="Right hand target after the constraint (z)" causality="output" variability="continuous" initial="calculated" declaredType="Position"/>
    <Float64 name="force.lhand.norm" valueReference="108" description="Norm of the optimal left hand task force (QP)" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="force.rhand.norm" valueReference="109" description="Norm of the optimal right hand task force (QP)" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="force.com.norm" valueReference="110" description="Norm of the optimal CoM task force (QP)" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="tau" valueReference="111" description="Joint torques (39), held over the control period (eq. 5)" causality="output" variability="continuous" initial="calculated" declaredType="Torque">
      <Dimension start="39"/>
    </Float64>
    <Float64 name="q" valueReference="150" description="Configuration (46): root position in m (1-3), root orientation quaternion x, y, z, w (4-7), joint angles in rad (8-46), depth-first URDF order" causality="output" variability="continuous" initial="calculated">
      <Dimension start="46"/>
    </Float64>
    <Float64 name="v" valueReference="196" description="Velocity (45): root linear velocity in m/s, root frame (1-3), root angular velocity in rad/s, root frame (4-6), joint velocities in rad/s (7-45)" causality="output" variability="continuous" initial="calculated">
      <Dimension start="45"/>
    </Float64>
    <Float64 name="contact.fn" valueReference="241" description="Normal force at the 8 sole corners (1-4 left, 5-8 right)" causality="output" variability="continuous" initial="calculated" declaredType="Force">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="contact.slip_max" valueReference="249" description="Largest tangential travel of a sole corner since its touchdown" causality="output" variability="continuous" initial="calculated" declaredType="Position"/>
    <Float64 name="contact.body.fn_total" valueReference="250" description="Sum of the ground's normal forces on the body other than the soles (trunk, limbs, head, hands)" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Int32 name="contact.body.count" valueReference="251" description="How many of the body's collision spheres touch the ground" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="contact.depth_max" valueReference="252" description="The deepest any contact point (sole corner or sphere) is below the ground now" causality="output" variability="continuous" initial="calculated" declaredType="Position"/>
    <Boolean name="status.fallen" valueReference="253" description="The VH has fallen: the pelvis below 0.45 m, or the body other than the soles carrying more than 20 N, for fall.duration; latched" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="status.fall_time" valueReference="254" description="When the condition that made it a fall began; -1 until status.fallen" causality="output" variability="continuous" initial="calculated" unit="s"/>
    <Boolean name="status.com_in_domain" valueReference="255" description="The CoM is inside its admissible sphere" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="qp.status" valueReference="256" description="QP of the control instant: 0 solved, 1 inaccurate, 2 failed (fallback: gravity compensation), 3 not run (fallen, control.relax_when_fallen)" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="interaction.feedforward" valueReference="257" description="Take the interaction wrenches held over the coming step as known external wrenches: they enter the QP's root equilibrium (eq. 2b) and the torques (eq. 5), so a held load is compensated in the period it arrives, not only through the tasks' errors" causality="parameter" variability="tunable" initial="exact" start="false"/>
    <Float64 name="interaction.lhand.force.x" valueReference="258" description="Force of a partner on the left hand, at its frame's origin (the hand task's point), world axes, held over the communication step" causality="input" variability="continuous" declaredType="Force" min="-5e+02" max="5e+02" start="0"/>
    <Float64 name="interaction.lhand.force.y" valueReference="259" description="Force of a partner on the left hand, at its frame's origin (the hand task's point), world axes, held over the communication step" causality="input" variability="continuous" declaredType="Force" min="-5e+02" max="5e+02" start="0"/>
    <Float64 name="interaction.lhand.force.z" valueReference="260" description="Force of a partner on the left hand, at its frame's origin (the hand task's point), world axes, held over the communication step" causality="input" variability="continuous" declaredType="Force" min="-5e+02" max="5e+02" start="0"/>
    <Float64 name="interaction.lhand.moment.x" valueReference="261" description="Moment of a partner on the left hand, world axes, held over the communication step" causality="input" variability="continuous" declaredType="Torque" min="-1e+02" max="1e+02" start="0"/>
    <Float64 name="interaction.lhand.moment.y" valueReference="262" description="Moment of a partner on the left hand, world axes, held over the communication step" causality="input" variability="continuous" declaredType="Torque" min="-1e+02" max="1e+02" start="0"/>
    <Float64 name="interaction.lhand.moment.z" valueReference="263" description="Moment of a partner on the left hand, world axes, held over the communication step" causality="input" variability="continuous" declaredType="Torque" min="-1e+02" max="1e+02" start="0"/>
    <Float64 name="interaction.rhand.force.x" valueReference="264" description="Force of a partner on the right hand, at its frame's origin (the hand task's point), world axes, held over the communication step" causality="input" variability="continuous" declaredType="Force" min="-5e+02" max="5e+02" start="0"/>
    <Float64 name="interaction.rhand.force.y" valueReference="265" description="Force of a partner on the right hand, at its frame's origin (the hand task's point), world axes, held over the communication step" causality="input" variability="continuous" declaredType="Force" min="-5e+02" max="5e+02" start="0"/>
    <Float64 name="interaction.rhand.force.z" valueReference="266" description="Force of a partner on the right hand, at its frame's origin (the hand task's point), world axes, held over the communication step" causality="input" variability="continuous" declaredType="Force" min="-5e+02" max="5e+02" start="0"/>
    <Float64 name="interaction.rhand.moment.x" valueReference="267" description="Moment of a partner on the right hand, world axes, held over the communication step" causality="input" variability="continuous" declaredType="Torque" min="-1e+02" max="1e+02" start="0"/>
    <Float64 name="interaction.rhand.moment.y" valueReference="268" description="Moment of a partner on the right hand, world axes, held over the communication step" causality="input" variability="continuous" declaredType="Torque" min="-1e+02" max="1e+02" start="0"/>
    <Float64 name="interaction.rhand.moment.z" valueReference="269" description="Moment of a partner on the right hand, world axes, held over the communication step" causality="input" variability="continuous" declaredType="Torque" min="-1e+02" max="1e+02" start="0"/>
    <Float64 name="interaction.pelvis.force.x" valueReference="270" description="Force of a partner on the pelvis, at the root frame's origin, world axes, held over the communication step (a push)" causality="input" variability="continuous" declaredType="Force" min="-1e+03" max="1e+03" start="0"/>
    <Float64 name="interaction.pelvis.force.y" valueReference="271" description="Force of a partner on the pelvis, at the root frame's origin, world axes, held over the communication step (a push)" causality="input" variability="continuous" declaredType="Force" min="-1e+03" max="1e+03" start="0"/>
    <Float64 name="interaction.pelvis.force.z" valueReference="272" description="Force of a partner on the pelvis, at the root frame's origin, world axes, held over the communication step (a push)" causality="input" variability="continuous" declaredType="Force" min="-1e+03" max="1e+03" start="0"/>
    <Float64 name="lhand.vx" valueReference="273" description="Velocity of the left hand frame's origin, world axes (vx)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="lhand.vy" valueReference="274" description="Velocity of the left hand frame's origin, world axes (vy)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="lhand.vz" valueReference="275" description="Velocity of the left hand frame's origin, world axes (vz)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="lhand.rotation.x" valueReference="276" description="Orientation of the left hand frame in world axes as a rotation vector r, R = exp([r]x), |r| &lt;= pi (absolute; the orientation target is relative: R^d = exp(target) R_0, R_0 the standing one) (x)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="lhand.rotation.y" valueReference="277" description="Orientation of the left hand frame in world axes as a rotation vector r, R = exp([r]x), |r| &lt;= pi (absolute; the orientation target is relative: R^d = exp(target) R_0, R_0 the standing one) (y)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="lhand.rotation.z" valueReference="278" description="Orientation of the left hand frame in world axes as a rotation vector r, R = exp([r]x), |r| &lt;= pi (absolute; the orientation target is relative: R^d = exp(target) R_0, R_0 the standing one) (z)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="lhand.wx" valueReference="279" description="Angular velocity of the left hand frame, world axes (wx)" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="lhand.wy" valueReference="280" description="Angular velocity of the left hand frame, world axes (wy)" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="lhand.wz" valueReference="281" description="Angular velocity of the left hand frame, world axes (wz)" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="rhand.vx" valueReference="282" description="Velocity of the right hand frame's origin, world axes (vx)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="rhand.vy" valueReference="283" description="Velocity of the right hand frame's origin, world axes (vy)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="rhand.vz" valueReference="284" description="Velocity of the right hand frame's origin, world axes (vz)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="rhand.rotation.x" valueReference="285" description="Orientation of the right hand frame in world axes as a rotation vector r, R = exp([r]x), |r| &lt;= pi (absolute; the orientation target is relative: R^d = exp(target) R_0, R_0 the standing one) (x)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="rhand.rotation.y" valueReference="286" description="Orientation of the right hand frame in world axes as a rotation vector r, R = exp([r]x), |r| &lt;= pi (absolute; the orientation target is relative: R^d = exp(target) R_0, R_0 the standing one) (y)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="rhand.rotation.z" valueReference="287" description="Orientation of the right hand frame in world axes as a rotation vector r, R = exp([r]x), |r| &lt;= pi (absolute; the orientation target is relative: R^d = exp(target) R_0, R_0 the standing one) (z)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="rhand.wx" valueReference="288" description="Angular velocity of the right hand frame, world axes (wx)" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="rhand.wy" valueReference="289" description="Angular velocity of the right hand frame, world axes (wy)" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="rhand.wz" valueReference="290" description="Angular velocity of the right hand frame, world axes (wz)" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="pelvis.x" valueReference="291" description="Position of the root frame's origin (the pelvis), where interaction.pelvis.force acts (x)" causality="output" variability="continuous" initial="calculated" declaredType="Position"/>
    <Float64 name="pelvis.y" valueReference="292" description="Position of the root frame's origin (the pelvis), where interaction.pelvis.force acts (y)" causality="output" variability="continuous" initial="calculated" declaredType="Position"/>
    <Float64 name="pelvis.z" valueReference="293" description="Position of the root frame's origin (the pelvis), where interaction.pelvis.force acts (z)" causality="output" variability="continuous" initial="calculated" declaredType="Position"/>
    <Float64 name="pelvis.vx" valueReference="294" description="Velocity of the root frame's origin, world axes (vx)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="pelvis.vy" valueReference="295" description="Velocity of the root frame's origin, world axes (vy)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="pelvis.vz" valueReference="296" description="Velocity of the root frame's origin, world axes (vz)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="energy.port_work" valueReference="297" description="Work of every interaction input on the body since the start: the integral of F.v + M.w at the hands and F.v at the pelvis; (E + V)(t) - (E + V)(0) - actuator, contact, stop and port work = energy.balance_error" causality="output" variability="continuous" initial="calculated" declaredType="Energy"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="64" dependencies=""/>
    <Output valueReference="65" dependencies=""/>
    <Output valueReference="66" dependencies=""/>
    <Output valueReference="67" dependencies=""/>
    <Output valueReference="68" dependencies=""/>
    <Output valueReference="69" dependencies=""/>
    <Output valueReference="70" dependencies="48 49 50"/>
    <Output valueReference="71" dependencies=""/>
    <Output valueReference="72" dependencies=""/>
    <Output valueReference="73" dependencies=""/>
    <Output valueReference="74" dependencies=""/>
    <Output valueReference="75" dependencies=""/>
    <Output valueReference="76" dependencies=""/>
    <Output valueReference="77" dependencies=""/>
    <Output valueReference="78" dependencies="48 49 50"/>
    <Output valueReference="79" dependencies="51 52 53 54 55 56 57 58 59 60 61 62"/>
    <Output valueReference="80" dependencies="48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272"/>
    <Output valueReference="81" dependencies="48 49 50"/>
    <Output valueReference="82" dependencies="48 49 50"/>
    <Output valueReference="83" dependencies=""/>
    <Output valueReference="84" dependencies="48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272"/>
    <Output valueReference="85" dependencies="48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272"/>
    <Output valueReference="86" dependencies=""/>
    <Output valueReference="87" dependencies="48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272"/>
    <Output valueReference="92" dependencies="48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272"/>
    <Output valueReference="97" dependencies="48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272"/>
    <Output valueReference="102" dependencies="48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272"/>
    <Output valueReference="103" dependencies="48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272"/>
    <Output valueReference="104" dependencies="48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272"/>
    <Output valueReference="105" dependencies="48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272"/>
    <Output valueReference="106" dependencies="48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272"/>
    <Output valueReference="107" dependencies="48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272"/>
    <Output valueReference="108" dependencies="48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272"/>
    <Output valueReference="109" dependencies="48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272"/>
    <Output valueReference="110" dependencies="48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272"/>
    <Output valueReference="111" dependencies="48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272"/>
    <Output valueReference="150" dependencies=""/>
    <Output valueReference="196" dependencies=""/>
    <Output valueReference="241" dependencies=""/>
    <Output valueReference="249" dependencies=""/>
    <Output valueReference="250" dependencies=""/>
    <Output valueReference="251" dependencies=""/>
    <Output valueReference="252" dependencies=""/>
    <Output valueReference="253" dependencies=""/>
    <Output valueReference="254" dependencies=""/>
    <Output valueReference="255" dependencies="48 49 50"/>
    <Output valueReference="256" dependencies="48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272"/>
    <Output valueReference="273" dependencies=""/>
    <Output valueReference="274" dependencies=""/>
    <Output valueReference="275" dependencies=""/>
    <Output valueReference="276" dependencies=""/>
    <Output valueReference="277" dependencies=""/>
    <Output valueReference="278" dependencies=""/>
    <Output valueReference="279" dependencies=""/>
    <Output valueReference="280" dependencies=""/>
    <Output valueReference="281" dependencies=""/>
    <Output valueReference="282" dependencies=""/>
    <Output valueReference="283" dependencies=""/>
    <Output valueReference="284" dependencies=""/>
    <Output valueReference="285" dependencies=""/>
    <Output valueReference="286" dependencies=""/>
    <Output valueReference="287" dependencies=""/>
    <Output valueReference="288" dependencies=""/>
    <Output valueReference="289" dependencies=""/>
    <Output valueReference="290" dependencies=""/>
    <Output valueReference="291" dependencies=""/>
    <Output valueReference="292" dependencies=""/>
    <Output valueReference="293" dependencies=""/>
    <Output valueReference="294" dependencies=""/>
    <Output valueReference="295" dependencies=""/>
    <Output valueReference="296" dependencies=""/>
    <Output valueReference="297" dependencies=""/>
    <InitialUnknown valueReference="37"/>
    <InitialUnknown valueReference="38"/>
    <InitialUnknown valueReference="39"/>
    <InitialUnknown valueReference="40"/>
    <InitialUnknown valueReference="41"/>
    <InitialUnknown valueReference="42"/>
    <InitialUnknown valueReference="43"/>
    <InitialUnknown valueReference="44"/>
    <InitialUnknown valueReference="45"/>
    <InitialUnknown valueReference="46"/>
    <InitialUnknown valueReference="47"/>
    <InitialUnknown valueReference="64"/>
    <InitialUnknown valueReference="65"/>
    <InitialUnknown valueReference="66"/>
    <InitialUnknown valueReference="67"/>
    <InitialUnknown valueReference="68"/>
    <InitialUnknown valueReference="69"/>
    <InitialUnknown valueReference="70"/>
    <InitialUnknown valueReference="71"/>
    <InitialUnknown valueReference="72"/>
    <InitialUnknown valueReference="73"/>
    <InitialUnknown valueReference="74"/>
    <InitialUnknown valueReference="75"/>
    <InitialUnknown valueReference="76"/>
    <InitialUnknown valueReference="77"/>
    <InitialUnknown valueReference="78"/>
    <InitialUnknown valueReference="79"/>
    <InitialUnknown valueReference="80"/>
    <InitialUnknown valueReference="81"/>
    <InitialUnknown valueReference="82"/>
    <InitialUnknown valueReference="83"/>
    <InitialUnknown valueReference="84"/>
    <InitialUnknown valueReference="85"/>
    <InitialUnknown valueReference="86"/>
    <InitialUnknown valueReference="87"/>
    <InitialUnknown valueReference="92"/>
    <InitialUnknown valueReference="97"/>
    <InitialUnknown valueReference="102"/>
    <InitialUnknown valueReference="103"/>
    <InitialUnknown valueReference="104"/>
    <InitialUnknown valueReference="105"/>
    <InitialUnknown valueReference="106"/>
    <InitialUnknown valueReference="107"/>
    <InitialUnknown valueReference="108"/>
    <InitialUnknown valueReference="109"/>
    <InitialUnknown valueReference="110"/>
    <InitialUnknown valueReference="111"/>
    <InitialUnknown valueReference="150"/>
    <InitialUnknown valueReference="196"/>
    <InitialUnknown valueReference="241"/>
    <InitialUnknown valueReference="249"/>
    <InitialUnknown valueReference="250"/>
    <InitialUnknown valueReference="251"/>
    <InitialUnknown valueReference="252"/>
    <InitialUnknown valueReference="253"/>
    <InitialUnknown valueReference="254"/>
    <InitialUnknown valueReference="255"/>
    <InitialUnknown valueReference="256"/>
    <InitialUnknown valueReference="273"/>
    <InitialUnknown valueReference="274"/>
    <InitialUnknown valueReference="275"/>
    <InitialUnknown valueReference="276"/>
    <InitialUnknown valueReference="277"/>
    <InitialUnknown valueReference="278"/>
    <InitialUnknown valueReference="279"/>
    <InitialUnknown valueReference="280"/>
    <InitialUnknown valueReference="281"/>
    <InitialUnknown valueReference="282"/>
    <InitialUnknown valueReference="283"/>
    <InitialUnknown valueReference="284"/>
    <InitialUnknown valueReference="285"/>
    <InitialUnknown valueReference="286"/>
    <InitialUnknown valueReference="287"/>
    <InitialUnknown valueReference="288"/>
    <InitialUnknown valueReference="289"/>
    <InitialUnknown valueReference="290"/>
    <InitialUnknown valueReference="291"/>
    <InitialUnknown valueReference="292"/>
    <InitialUnknown valueReference="293"/>
    <InitialUnknown valueReference="294"/>
    <InitialUnknown valueReference="295"/>
    <InitialUnknown valueReference="296"/>
    <InitialUnknown valueReference="297"/>
  </ModelStructure>
</fmiModelDescription>
