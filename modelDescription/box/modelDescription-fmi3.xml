<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from fmu/box/box_variables.cpp by modelDescription/box/write_box_model_description; do not edit. -->
<fmiModelDescription
  fmiVersion="3.0"
  modelName="Box"
  instantiationToken="{aa847ec2-fd60-3624-a547-295fb9258365}"
  description="A rigid box (uniform cuboid, 6 DoF, under gravity) carried in both hands of the virtual human: two grip spring-dampers between the hand frames and the box's handles; it starts at rest in the hands. Connect by name to VirtualHuman's hand outputs and interaction inputs"
  version="0.1.0"
  generationTool="VirtualHuman 0.1.0 (fmu/box/box_variables.cpp)"
  variableNamingConvention="structured">
  <CoSimulation
    modelIdentifier="Box"
    needsExecutionTool="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canHandleVariableCommunicationStepSize="true"
    maxOutputDerivativeOrder="0"
    canGetAndSetFMUState="true"
    canSerializeFMUState="true"
    providesDirectionalDerivatives="false"
    providesAdjointDerivatives="false"
    providesPerElementDependencies="false"
    providesIntermediateUpdate="false"
    mightReturnEarlyFromDoStep="false"
    canReturnEarlyAfterIntermediateUpdate="false"
    hasEventMode="false"
    providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="J"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N.m.s/rad"><BaseUnit kg="1" m="2" s="-1" rad="-1"/></Unit>
    <Unit name="N.m/rad"><BaseUnit kg="1" m="2" s="-2" rad="-1"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Errors: refused calls and values"/>
    <Category name="logStatusWarning" description="Warnings: a step discarded (the box's state is no longer finite)"/>
    <Category name="logEvents" description="Lifecycle: instantiation, initialization, reset, FMU states"/>
    <Category name="logAll" description="Every call"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="5" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="65" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="box.mass" valueReference="0" description="Mass of the box; 0: no box (every grip wrench exactly 0, the box does not move)" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0" max="1e+02" start="5"/>
    <Float64 name="box.size.x" valueReference="1" description="Edge of the uniform cuboid along its x axis (its inertia: I_xx = m (b^2 + c^2) / 12 ...)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.01" max="3" start="0.3"/>
    <Float64 name="box.size.y" valueReference="2" description="Edge of the uniform cuboid along its y axis (its inertia: I_xx = m (b^2 + c^2) / 12 ...)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.01" max="3" start="0.4"/>
    <Float64 name="box.size.z" valueReference="3" description="Edge of the uniform cuboid along its z axis (its inertia: I_xx = m (b^2 + c^2) / 12 ...)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.01" max="3" start="0.3"/>
    <Float64 name="grip.stiffness" valueReference="4" description="Stiffness of each grip spring between the hand point and the box's handle (from 100 N/m: the box hangs m g / (2 k) below the hands, under 5 m)" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="1e+02" max="1e+06" start="5e+03"/>
    <Float64 name="grip.damping" valueReference="5" description="Damping of each grip between the hand's and the handle's velocities (tunable: it stores no energy)" causality="parameter" variability="tunable" initial="exact" unit="N.s/m" min="0" max="1e+05" start="5e+01"/>
    <Float64 name="grip.stiffness_rot" valueReference="6" description="Rotational stiffness of each grip: moment k_rot log(R_hand R_rest^T R_box^T)" causality="parameter" variability="fixed" initial="exact" unit="N.m/rad" min="0" max="1e+05" start="5e+01"/>
    <Float64 name="grip.damping_rot" valueReference="7" description="Rotational damping of each grip between the hand's and the box's angular velocities (tunable: it stores no energy)" causality="parameter" variability="tunable" initial="exact" unit="N.m.s/rad" min="0" max="1e+04" start="1"/>
    <Float64 name="solver.max_substep" valueReference="8" description="Longest RK4 substep inside a communication step (each step is cut into equal substeps no longer than this, shorter where the box's fastest mode needs it)" causality="parameter" variability="fixed" initial="exact" unit="s" min="1e-06" max="0.00025" start="0.00025"/>
    <Float64 name="lhand.x" valueReference="9" description="Position of the left hand frame's origin (world x), held over the step" causality="input" variability="continuous" unit="m" min="-1e+01" max="1e+01" start="0.3"/>
    <Float64 name="lhand.y" valueReference="10" description="Position of the left hand frame's origin (world y), held over the step" causality="input" variability="continuous" unit="m" min="-1e+01" max="1e+01" start="0.2"/>
    <Float64 name="lhand.z" valueReference="11" description="Position of the left hand frame's origin (world z), held over the step" causality="input" variability="continuous" unit="m" min="-1" max="5" start="0.9"/>
    <Float64 name="lhand.vx" valueReference="12" description="Velocity of the left hand (world x), held over the step: the hand moves on with it" causality="input" variability="continuous" unit="m/s" min="-2e+01" max="2e+01" start="0"/>
    <Float64 name="lhand.vy" valueReference="13" description="Velocity of the left hand (world y), held over the step: the hand moves on with it" causality="input" variability="continuous" unit="m/s" min="-2e+01" max="2e+01" start="0"/>
    <Float64 name="lhand.vz" valueReference="14" description="Velocity of the left hand (world z), held over the step: the hand moves on with it" causality="input" variability="continuous" unit="m/s" min="-2e+01" max="2e+01" start="0"/>
    <Float64 name="lhand.rotation.x" valueReference="15" description="Orientation of the left hand frame, rotation vector (x): R_hand = exp([r]x)" causality="input" variability="continuous" unit="rad" min="-3.141592653589793" max="3.141592653589793" start="0"/>
    <Float64 name="lhand.rotation.y" valueReference="16" description="Orientation of the left hand frame, rotation vector (y): R_hand = exp([r]x)" causality="input" variability="continuous" unit="rad" min="-3.141592653589793" max="3.141592653589793" start="0"/>
    <Float64 name="lhand.rotation.z" valueReference="17" description="Orientation of the left hand frame, rotation vector (z): R_hand = exp([r]x)" causality="input" variability="continuous" unit="rad" min="-3.141592653589793" max="3.141592653589793" start="0"/>
    <Float64 name="lhand.wx" valueReference="18" description="Angular velocity of the left hand (world x), held over the step: the hand turns on with it" causality="input" variability="continuous" unit="rad/s" min="-1e+02" max="1e+02" start="0"/>
    <Float64 name="lhand.wy" valueReference="19" description="Angular velocity of the left hand (world y), held over the step: the hand turns on with it" causality="input" variability="continuous" unit="rad/s" min="-1e+02" max="1e+02" start="0"/>
    <Float64 name="lhand.wz" valueReference="20" description="Angular velocity of the left hand (world z), held over the step: the hand turns on with it" causality="input" variability="continuous" unit="rad/s" min="-1e+02" max="1e+02" start="0"/>
    <Float64 name="rhand.x" valueReference="21" description="Position of the right hand frame's origin (world x), held over the step" causality="input" variability="continuous" unit="m" min="-1e+01" max="1e+01" start="0.3"/>
    <Float64 name="rhand.y" valueReference="22" description="Position of the right hand frame's origin (world y), held over the step" causality="input" variability="continuous" unit="m" min="-1e+01" max="1e+01" start="-0.2"/>
    <Float64 name="rhand.z" valueReference="23" description="Position of the right hand frame's origin (world z), held over the step" causality="input" variability="continuous" unit="m" min="-1" max="5" start="0.9"/>
    <Float64 name="rhand.vx" valueReference="24" description="Velocity of the right hand (world x), held over the step: the hand moves on with it" causality="input" variability="continuous" unit="m/s" min="-2e+01" max="2e+01" start="0"/>
    <Float64 name="rhand.vy" valueReference="25" description="Velocity of the right hand (world y), held over the step: the hand moves on with it" causality="input" variability="continuous" unit="m/s" min="-2e+01" max="2e+01" start="0"/>
    <Float64 name="rhand.vz" valueReference="26" description="Velocity of the right hand (world z), held over the step: the hand moves on with it" causality="input" variability="continuous" unit="m/s" min="-2e+01" max="2e+01" start="0"/>
    <Float64 name="rhand.rotation.x" valueReference="27" description="Orientation of the right hand frame, rotation vector (x): R_hand = exp([r]x)" causality="input" variability="continuous" unit="rad" min="-3.141592653589793" max="3.141592653589793" start="0"/>
    <Float64 name="rhand.rotation.y" valueReference="28" description="Orientation of the right hand frame, rotation vector (y): R_hand = exp([r]x)" causality="input" variability="continuous" unit="rad" min="-3.141592653589793" max="3.141592653589793" start="0"/>
    <Float64 name="rhand.rotation.z" valueReference="29" description="Orientation of the right hand frame, rotation vector (z): R_hand = exp([r]x)" causality="input" variability="continuous" unit="rad" min="-3.141592653589793" max="3.141592653589793" start="0"/>
    <Float64 name="rhand.wx" valueReference="30" description="Angular velocity of the right hand (world x), held over the step: the hand turns on with it" causality="input" variability="continuous" unit="rad/s" min="-1e+02" max="1e+02" start="0"/>
    <Float64 name="rhand.wy" valueReference="31" description="Angular velocity of the right hand (world y), held over the step: the hand turns on with it" causality="input" variability="continuous" unit="rad/s" min="-1e+02" max="1e+02" start="0"/>
    <Float64 name="rhand.wz" valueReference="32" description="Angular velocity of the right hand (world z), held over the step: the hand turns on with it" causality="input" variability="continuous" unit="rad/s" min="-1e+02" max="1e+02" start="0"/>
    <Float64 name="interaction.lhand.force.x" valueReference="33" description="Grip force the box applies ON the left hand at the hand point (world x)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="interaction.lhand.force.y" valueReference="34" description="Grip force the box applies ON the left hand at the hand point (world y)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="interaction.lhand.force.z" valueReference="35" description="Grip force the box applies ON the left hand at the hand point (world z)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="interaction.lhand.moment.x" valueReference="36" description="Grip moment the box applies ON the left hand (world x)" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="interaction.lhand.moment.y" valueReference="37" description="Grip moment the box applies ON the left hand (world y)" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="interaction.lhand.moment.z" valueReference="38" description="Grip moment the box applies ON the left hand (world z)" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="interaction.rhand.force.x" valueReference="39" description="Grip force the box applies ON the right hand at the hand point (world x)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="interaction.rhand.force.y" valueReference="40" description="Grip force the box applies ON the right hand at the hand point (world y)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="interaction.rhand.force.z" valueReference="41" description="Grip force the box applies ON the right hand at the hand point (world z)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="interaction.rhand.moment.x" valueReference="42" description="Grip moment the box applies ON the right hand (world x)" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="interaction.rhand.moment.y" valueReference="43" description="Grip moment the box applies ON the right hand (world y)" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="interaction.rhand.moment.z" valueReference="44" description="Grip moment the box applies ON the right hand (world z)" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="box.x" valueReference="45" description="Position of the box's centre (world x)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="box.y" valueReference="46" description="Position of the box's centre (world y)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="box.z" valueReference="47" description="Position of the box's centre (world z)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="box.rotation.x" valueReference="48" description="Orientation of the box, rotation vector (x)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="box.rotation.y" valueReference="49" description="Orientation of the box, rotation vector (y)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="box.rotation.z" valueReference="50" description="Orientation of the box, rotation vector (z)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="box.vx" valueReference="51" description="Velocity of the box's centre (world x)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="box.vy" valueReference="52" description="Velocity of the box's centre (world y)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="box.vz" valueReference="53" description="Velocity of the box's centre (world z)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="box.wx" valueReference="54" description="Angular velocity of the box (world x)" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="box.wy" valueReference="55" description="Angular velocity of the box (world y)" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="box.wz" valueReference="56" description="Angular velocity of the box (world z)" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="energy.kinetic" valueReference="57" description="Kinetic energy of the box" causality="output" variability="continuous" initial="calculated" unit="J"/>
    <Float64 name="energy.potential" valueReference="58" description="Gravity potential of the box, m g z" causality="output" variability="continuous" initial="calculated" unit="J"/>
    <Float64 name="energy.spring" valueReference="59" description="Energy in the four grip springs (translational and rotational) for the current hand inputs" causality="output" variability="continuous" initial="calculated" unit="J"/>
    <Float64 name="energy.dissipated" valueReference="60" description="Energy the grip dampers dissipated since the start (&gt;= 0)" causality="output" variability="continuous" initial="calculated" unit="J"/>
    <Float64 name="energy.port_work" valueReference="61" description="Work the hands did on the box since the start: integral of sum F.v_hand + M.w_hand with F, M the grip wrench on the box (minus the interaction outputs)" causality="output" variability="continuous" initial="calculated" unit="J"/>
    <Float64 name="energy.input_jump_work" valueReference="62" description="Spring energy the hand inputs added at communication points by putting a hand elsewhere than where its held velocity took it (0 when they continue it)" causality="output" variability="continuous" initial="calculated" unit="J"/>
    <Float64 name="energy.balance_error" valueReference="63" description="(K + V + S)(t) - (K + V + S)(0) + dissipated - port work - input jump work (about 0)" causality="output" variability="continuous" initial="calculated" unit="J"/>
    <Float64 name="box.sag" valueReference="64" description="Stretch of each grip spring at rest, m g / (2 k): how far the box hangs below the hands" causality="calculatedParameter" variability="fixed" initial="calculated" unit="m"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="33" dependencies="9 10 11 12 13 14"/>
    <Output valueReference="34" dependencies="9 10 11 12 13 14"/>
    <Output valueReference="35" dependencies="9 10 11 12 13 14"/>
    <Output valueReference="36" dependencies="15 16 17 18 19 20"/>
    <Output valueReference="37" dependencies="15 16 17 18 19 20"/>
    <Output valueReference="38" dependencies="15 16 17 18 19 20"/>
    <Output valueReference="39" dependencies="21 22 23 24 25 26"/>
    <Output valueReference="40" dependencies="21 22 23 24 25 26"/>
    <Output valueReference="41" dependencies="21 22 23 24 25 26"/>
    <Output valueReference="42" dependencies="27 28 29 30 31 32"/>
    <Output valueReference="43" dependencies="27 28 29 30 31 32"/>
    <Output valueReference="44" dependencies="27 28 29 30 31 32"/>
    <Output valueReference="45" dependencies=""/>
    <Output valueReference="46" dependencies=""/>
    <Output valueReference="47" dependencies=""/>
    <Output valueReference="48" dependencies=""/>
    <Output valueReference="49" dependencies=""/>
    <Output valueReference="50" dependencies=""/>
    <Output valueReference="51" dependencies=""/>
    <Output valueReference="52" dependencies=""/>
    <Output valueReference="53" dependencies=""/>
    <Output valueReference="54" dependencies=""/>
    <Output valueReference="55" dependencies=""/>
    <Output valueReference="56" dependencies=""/>
    <Output valueReference="57" dependencies=""/>
    <Output valueReference="58" dependencies=""/>
    <Output valueReference="59" dependencies="9 10 11 15 16 17 21 22 23 27 28 29"/>
    <Output valueReference="60" dependencies=""/>
    <Output valueReference="61" dependencies=""/>
    <Output valueReference="62" dependencies="9 10 11 15 16 17 21 22 23 27 28 29"/>
    <Output valueReference="63" dependencies=""/>
    <InitialUnknown valueReference="33"/>
    <InitialUnknown valueReference="34"/>
    <InitialUnknown valueReference="35"/>
    <InitialUnknown valueReference="36"/>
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
    <InitialUnknown valueReference="48"/>
    <InitialUnknown valueReference="49"/>
    <InitialUnknown valueReference="50"/>
    <InitialUnknown valueReference="51"/>
    <InitialUnknown valueReference="52"/>
    <InitialUnknown valueReference="53"/>
    <InitialUnknown valueReference="54"/>
    <InitialUnknown valueReference="55"/>
    <InitialUnknown valueReference="56"/>
    <InitialUnknown valueReference="57"/>
    <InitialUnknown valueReference="58"/>
    <InitialUnknown valueReference="59"/>
    <InitialUnknown valueReference="60"/>
    <InitialUnknown valueReference="61"/>
    <InitialUnknown valueReference="62"/>
    <InitialUnknown valueReference="63"/>
    <InitialUnknown valueReference="64"/>
  </ModelStructure>
</fmiModelDescription>
