<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from fmu/box/box_variables.cpp by modelDescription/box/write_box_model_description; do not edit. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="Box"
  guid="{aa847ec2-fd60-3624-a547-295fb9258365}"
  description="A rigid box (uniform cuboid, 6 DoF, under gravity) carried in both hands of the virtual human: two grip spring-dampers between the hand frames and the box's handles; it starts at rest in the hands. Connect by name to VirtualHuman's hand outputs and interaction inputs"
  version="0.1.0"
  generationTool="VirtualHuman 0.1.0 (fmu/box/box_variables.cpp)"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="Box"
    needsExecutionTool="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canHandleVariableCommunicationStepSize="true"
    maxOutputDerivativeOrder="0"
    canInterpolateInputs="false"
    canRunAsynchronuously="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="false"/>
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
    <!-- 1 -->
    <ScalarVariable name="box.mass" valueReference="0" description="Mass of the box; 0: no box (every grip wrench exactly 0, the box does not move)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" max="1e+02" start="5"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="box.size.x" valueReference="1" description="Edge of the uniform cuboid along its x axis (its inertia: I_xx = m (b^2 + c^2) / 12 ...)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.01" max="3" start="0.3"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="box.size.y" valueReference="2" description="Edge of the uniform cuboid along its y axis (its inertia: I_xx = m (b^2 + c^2) / 12 ...)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.01" max="3" start="0.4"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="box.size.z" valueReference="3" description="Edge of the uniform cuboid along its z axis (its inertia: I_xx = m (b^2 + c^2) / 12 ...)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.01" max="3" start="0.3"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="grip.stiffness" valueReference="4" description="Stiffness of each grip spring between the hand point and the box's handle (from 100 N/m: the box hangs m g / (2 k) below the hands, under 5 m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1e+02" max="1e+06" start="5e+03"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="grip.damping" valueReference="5" description="Damping of each grip between the hand's and the handle's velocities (tunable: it stores no energy)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0" max="1e+05" start="5e+01"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="grip.stiffness_rot" valueReference="6" description="Rotational stiffness of each grip: moment k_rot log(R_hand R_rest^T R_box^T)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0" max="1e+05" start="5e+01"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="grip.damping_rot" valueReference="7" description="Rotational damping of each grip between the hand's and the box's angular velocities (tunable: it stores no energy)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m.s/rad" min="0" max="1e+04" start="1"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="solver.max_substep" valueReference="8" description="Longest RK4 substep inside a communication step (each step is cut into equal substeps no longer than this, shorter where the box's fastest mode needs it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-06" max="0.00025" start="0.00025"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="lhand.x" valueReference="9" description="Position of the left hand frame's origin (world x), held over the step" causality="input" variability="continuous">
      <Real unit="m" min="-1e+01" max="1e+01" start="0.3"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="lhand.y" valueReference="10" description="Position of the left hand frame's origin (world y), held over the step" causality="input" variability="continuous">
      <Real unit="m" min="-1e+01" max="1e+01" start="0.2"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="lhand.z" valueReference="11" description="Position of the left hand frame's origin (world z), held over the step" causality="input" variability="continuous">
      <Real unit="m" min="-1" max="5" start="0.9"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="lhand.vx" valueReference="12" description="Velocity of the left hand (world x), held over the step: the hand moves on with it" causality="input" variability="continuous">
      <Real unit="m/s" min="-2e+01" max="2e+01" start="0"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="lhand.vy" valueReference="13" description="Velocity of the left hand (world y), held over the step: the hand moves on with it" causality="input" variability="continuous">
      <Real unit="m/s" min="-2e+01" max="2e+01" start="0"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="lhand.vz" valueReference="14" description="Velocity of the left hand (world z), held over the step: the hand moves on with it" causality="input" variability="continuous">
      <Real unit="m/s" min="-2e+01" max="2e+01" start="0"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="lhand.rotation.x" valueReference="15" description="Orientation of the left hand frame, rotation vector (x): R_hand = exp([r]x)" causality="input" variability="continuous">
      <Real unit="rad" min="-3.141592653589793" max="3.141592653589793" start="0"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="lhand.rotation.y" valueReference="16" description="Orientation of the left hand frame, rotation vector (y): R_hand = exp([r]x)" causality="input" variability="continuous">
      <Real unit="rad" min="-3.141592653589793" max="3.141592653589793" start="0"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="lhand.rotation.z" valueReference="17" description="Orientation of the left hand frame, rotation vector (z): R_hand = exp([r]x)" causality="input" variability="continuous">
      <Real unit="rad" min="-3.141592653589793" max="3.141592653589793" start="0"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="lhand.wx" valueReference="18" description="Angular velocity of the left hand (world x), held over the step: the hand turns on with it" causality="input" variability="continuous">
      <Real unit="rad/s" min="-1e+02" max="1e+02" start="0"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="lhand.wy" valueReference="19" description="Angular velocity of the left hand (world y), held over the step: the hand turns on with it" causality="input" variability="continuous">
      <Real unit="rad/s" min="-1e+02" max="1e+02" start="0"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="lhand.wz" valueReference="20" description="Angular velocity of the left hand (world z), held over the step: the hand turns on with it" causality="input" variability="continuous">
      <Real unit="rad/s" min="-1e+02" max="1e+02" start="0"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="rhand.x" valueReference="21" description="Position of the right hand frame's origin (world x), held over the step" causality="input" variability="continuous">
      <Real unit="m" min="-1e+01" max="1e+01" start="0.3"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="rhand.y" valueReference="22" description="Position of the right hand frame's origin (world y), held over the step" causality="input" variability="continuous">
      <Real unit="m" min="-1e+01" max="1e+01" start="-0.2"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="rhand.z" valueReference="23" description="Position of the right hand frame's origin (world z), held over the step" causality="input" variability="continuous">
      <Real unit="m" min="-1" max="5" start="0.9"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="rhand.vx" valueReference="24" description="Velocity of the right hand (world x), held over the step: the hand moves on with it" causality="input" variability="continuous">
      <Real unit="m/s" min="-2e+01" max="2e+01" start="0"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="rhand.vy" valueReference="25" description="Velocity of the right hand (world y), held over the step: the hand moves on with it" causality="input" variability="continuous">
      <Real unit="m/s" min="-2e+01" max="2e+01" start="0"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="rhand.vz" valueReference="26" description="Velocity of the right hand (world z), held over the step: the hand moves on with it" causality="input" variability="continuous">
      <Real unit="m/s" min="-2e+01" max="2e+01" start="0"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="rhand.rotation.x" valueReference="27" description="Orientation of the right hand frame, rotation vector (x): R_hand = exp([r]x)" causality="input" variability="continuous">
      <Real unit="rad" min="-3.141592653589793" max="3.141592653589793" start="0"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="rhand.rotation.y" valueReference="28" description="Orientation of the right hand frame, rotation vector (y): R_hand = exp([r]x)" causality="input" variability="continuous">
      <Real unit="rad" min="-3.141592653589793" max="3.141592653589793" start="0"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="rhand.rotation.z" valueReference="29" description="Orientation of the right hand frame, rotation vector (z): R_hand = exp([r]x)" causality="input" variability="continuous">
      <Real unit="rad" min="-3.141592653589793" max="3.141592653589793" start="0"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="rhand.wx" valueReference="30" description="Angular velocity of the right hand (world x), held over the step: the hand turns on with it" causality="input" variability="continuous">
      <Real unit="rad/s" min="-1e+02" max="1e+02" start="0"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="rhand.wy" valueReference="31" description="Angular velocity of the right hand (world y), held over the step: the hand turns on with it" causality="input" variability="continuous">
      <Real unit="rad/s" min="-1e+02" max="1e+02" start="0"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="rhand.wz" valueReference="32" description="Angular velocity of the right hand (world z), held over the step: the hand turns on with it" causality="input" variability="continuous">
      <Real unit="rad/s" min="-1e+02" max="1e+02" start="0"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="interaction.lhand.force.x" valueReference="33" description="Grip force the box applies ON the left hand at the hand point (world x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="interaction.lhand.force.y" valueReference="34" description="Grip force the box applies ON the left hand at the hand point (world y)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="interaction.lhand.force.z" valueReference="35" description="Grip force the box applies ON the left hand at the hand point (world z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="interaction.lhand.moment.x" valueReference="36" description="Grip moment the box applies ON the left hand (world x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="interaction.lhand.moment.y" valueReference="37" description="Grip moment the box applies ON the left hand (world y)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="interaction.lhand.moment.z" valueReference="38" description="Grip moment the box applies ON the left hand (world z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="interaction.rhand.force.x" valueReference="39" description="Grip force the box applies ON the right hand at the hand point (world x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="interaction.rhand.force.y" valueReference="40" description="Grip force the box applies ON the right hand at the hand point (world y)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="interaction.rhand.force.z" valueReference="41" description="Grip force the box applies ON the right hand at the hand point (world z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="interaction.rhand.moment.x" valueReference="42" description="Grip moment the box applies ON the right hand (world x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="interaction.rhand.moment.y" valueReference="43" description="Grip moment the box applies ON the right hand (world y)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 45 -->
    <ScalarVariable name="interaction.rhand.moment.z" valueReference="44" description="Grip moment the box applies ON the right hand (world z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 46 -->
    <ScalarVariable name="box.x" valueReference="45" description="Position of the box's centre (world x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 47 -->
    <ScalarVariable name="box.y" valueReference="46" description="Position of the box's centre (world y)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 48 -->
    <ScalarVariable name="box.z" valueReference="47" description="Position of the box's centre (world z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 49 -->
    <ScalarVariable name="box.rotation.x" valueReference="48" description="Orientation of the box, rotation vector (x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 50 -->
    <ScalarVariable name="box.rotation.y" valueReference="49" description="Orientation of the box, rotation vector (y)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 51 -->
    <ScalarVariable name="box.rotation.z" valueReference="50" description="Orientation of the box, rotation vector (z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 52 -->
    <ScalarVariable name="box.vx" valueReference="51" description="Velocity of the box's centre (world x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 53 -->
    <ScalarVariable name="box.vy" valueReference="52" description="Velocity of the box's centre (world y)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 54 -->
    <ScalarVariable name="box.vz" valueReference="53" description="Velocity of the box's centre (world z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 55 -->
    <ScalarVariable name="box.wx" valueReference="54" description="Angular velocity of the box (world x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 56 -->
    <ScalarVariable name="box.wy" valueReference="55" description="Angular velocity of the box (world y)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 57 -->
    <ScalarVariable name="box.wz" valueReference="56" description="Angular velocity of the box (world z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 58 -->
    <ScalarVariable name="energy.kinetic" valueReference="57" description="Kinetic energy of the box" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 59 -->
    <ScalarVariable name="energy.potential" valueReference="58" description="Gravity potential of the box, m g z" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 60 -->
    <ScalarVariable name="energy.spring" valueReference="59" description="Energy in the four grip springs (translational and rotational) for the current hand inputs" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 61 -->
    <ScalarVariable name="energy.dissipated" valueReference="60" description="Energy the grip dampers dissipated since the start (&gt;= 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 62 -->
    <ScalarVariable name="energy.port_work" valueReference="61" description="Work the hands did on the box since the start: integral of sum F.v_hand + M.w_hand with F, M the grip wrench on the box (minus the interaction outputs)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 63 -->
    <ScalarVariable name="energy.input_jump_work" valueReference="62" description="Spring energy the hand inputs added at communication points by putting a hand elsewhere than where its held velocity took it (0 when they continue it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 64 -->
    <ScalarVariable name="energy.balance_error" valueReference="63" description="(K + V + S)(t) - (K + V + S)(0) + dissipated - port work - input jump work (about 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 65 -->
    <ScalarVariable name="box.sag" valueReference="64" description="Stretch of each grip spring at rest, m g / (2 k): how far the box hangs below the hands" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="34" dependencies="10 11 12 13 14 15"/>
      <Unknown index="35" dependencies="10 11 12 13 14 15"/>
      <Unknown index="36" dependencies="10 11 12 13 14 15"/>
      <Unknown index="37" dependencies="16 17 18 19 20 21"/>
      <Unknown index="38" dependencies="16 17 18 19 20 21"/>
      <Unknown index="39" dependencies="16 17 18 19 20 21"/>
      <Unknown index="40" dependencies="22 23 24 25 26 27"/>
      <Unknown index="41" dependencies="22 23 24 25 26 27"/>
      <Unknown index="42" dependencies="22 23 24 25 26 27"/>
      <Unknown index="43" dependencies="28 29 30 31 32 33"/>
      <Unknown index="44" dependencies="28 29 30 31 32 33"/>
      <Unknown index="45" dependencies="28 29 30 31 32 33"/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies="10 11 12 16 17 18 22 23 24 28 29 30"/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies="10 11 12 16 17 18 22 23 24 28 29 30"/>
      <Unknown index="64" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
