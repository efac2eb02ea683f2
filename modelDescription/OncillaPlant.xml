<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="OncillaPlant" guid="{3b6227e1-b5df-75f3-2ffa-8c8f160da28d}" description="The Oncilla quadruped (5.1 kg, compliant pantograph legs, servos with torque and speed limits) on a flat, slope or height-map terrain in ODE 0.16, with its gyro, trunk camera (optical flow), pose and foot contacts" version="0.1.0" generationTool="cpg-feedback plant-fmu package 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="OncillaPlant" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="false" canSerializeFMUstate="false" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="rad/s"><BaseUnit rad="1" s="-1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="Hz"><BaseUnit s="-1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Errors: misuse of the FMI API and failed computations (always on)"/>
    <Category name="logStatusWarning" description="Warnings: recoverable oddities, e.g. a missing parameter file"/>
    <Category name="logCalls" description="Every FMI function call, by name"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.006"/>
  <ModelVariables>
    <!-- index 1 --><ScalarVariable name="LF.hip" valueReference="0" description="LF hip protraction/retraction target, positive = protraction (held over each step; clamped to the joint's range)" causality="input" variability="continuous">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <!-- index 2 --><ScalarVariable name="LF.knee" valueReference="1" description="LF knee flexion command, 0 = extended, 1 = full flexion (held over each step; clamped to the joint's range)" causality="input" variability="continuous">
      <Real min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 3 --><ScalarVariable name="LF.abduction" valueReference="2" description="LF hip abduction target, positive = outward (held over each step; clamped to the joint's range)" causality="input" variability="continuous">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <!-- index 4 --><ScalarVariable name="RF.hip" valueReference="3" description="RF hip protraction/retraction target, positive = protraction (held over each step; clamped to the joint's range)" causality="input" variability="continuous">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <!-- index 5 --><ScalarVariable name="RF.knee" valueReference="4" description="RF knee flexion command, 0 = extended, 1 = full flexion (held over each step; clamped to the joint's range)" causality="input" variability="continuous">
      <Real min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 6 --><ScalarVariable name="RF.abduction" valueReference="5" description="RF hip abduction target, positive = outward (held over each step; clamped to the joint's range)" causality="input" variability="continuous">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <!-- index 7 --><ScalarVariable name="LH.hip" valueReference="6" description="LH hip protraction/retraction target, positive = protraction (held over each step; clamped to the joint's range)" causality="input" variability="continuous">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <!-- index 8 --><ScalarVariable name="LH.knee" valueReference="7" description="LH knee flexion command, 0 = extended, 1 = full flexion (held over each step; clamped to the joint's range)" causality="input" variability="continuous">
      <Real min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 9 --><ScalarVariable name="LH.abduction" valueReference="8" description="LH hip abduction target, positive = outward (held over each step; clamped to the joint's range)" causality="input" variability="continuous">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <!-- index 10 --><ScalarVariable name="RH.hip" valueReference="9" description="RH hip protraction/retraction target, positive = protraction (held over each step; clamped to the joint's range)" causality="input" variability="continuous">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <!-- index 11 --><ScalarVariable name="RH.knee" valueReference="10" description="RH knee flexion command, 0 = extended, 1 = full flexion (held over each step; clamped to the joint's range)" causality="input" variability="continuous">
      <Real min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 12 --><ScalarVariable name="RH.abduction" valueReference="11" description="RH hip abduction target, positive = outward (held over each step; clamped to the joint's range)" causality="input" variability="continuous">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <!-- index 13 --><ScalarVariable name="gyro_x" valueReference="12" description="gyro: trunk angular rate about its x axis (x forward, y left, z up), with the configured noise" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 14 --><ScalarVariable name="gyro_y" valueReference="13" description="gyro: trunk angular rate about its y axis (x forward, y left, z up), with the configured noise" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 15 --><ScalarVariable name="gyro_z" valueReference="14" description="gyro: trunk angular rate about its z axis (x forward, y left, z up), with the configured noise" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 16 --><ScalarVariable name="flow[1].x" valueReference="15" description="optical flow of image part 1, x (right), pixels per frame, held between camera frames (0 without a camera)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 17 --><ScalarVariable name="flow[1].y" valueReference="16" description="optical flow of image part 1, y (down), pixels per frame, held between camera frames (0 without a camera)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 18 --><ScalarVariable name="flow[2].x" valueReference="17" description="optical flow of image part 2, x (right), pixels per frame, held between camera frames (0 without a camera)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 19 --><ScalarVariable name="flow[2].y" valueReference="18" description="optical flow of image part 2, y (down), pixels per frame, held between camera frames (0 without a camera)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 20 --><ScalarVariable name="flow[3].x" valueReference="19" description="optical flow of image part 3, x (right), pixels per frame, held between camera frames (0 without a camera)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 21 --><ScalarVariable name="flow[3].y" valueReference="20" description="optical flow of image part 3, y (down), pixels per frame, held between camera frames (0 without a camera)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 22 --><ScalarVariable name="flow[4].x" valueReference="21" description="optical flow of image part 4, x (right), pixels per frame, held between camera frames (0 without a camera)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 23 --><ScalarVariable name="flow[4].y" valueReference="22" description="optical flow of image part 4, y (down), pixels per frame, held between camera frames (0 without a camera)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 24 --><ScalarVariable name="trunk.x" valueReference="23" description="trunk centre x (world; the robot starts heading +x, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 25 --><ScalarVariable name="trunk.y" valueReference="24" description="trunk centre y (world; the robot starts heading +x, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 26 --><ScalarVariable name="trunk.z" valueReference="25" description="trunk centre z (world; the robot starts heading +x, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 27 --><ScalarVariable name="trunk.roll" valueReference="26" description="trunk roll (left side up), Z-Y-X Euler angles" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 28 --><ScalarVariable name="trunk.pitch" valueReference="27" description="trunk pitch (nose down), Z-Y-X Euler angles" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 29 --><ScalarVariable name="trunk.yaw" valueReference="28" description="trunk yaw, Z-Y-X Euler angles" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 30 --><ScalarVariable name="trunk.vx" valueReference="29" description="trunk velocity along world x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 31 --><ScalarVariable name="trunk.vy" valueReference="30" description="trunk velocity along world y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 32 --><ScalarVariable name="trunk.vz" valueReference="31" description="trunk velocity along world z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 33 --><ScalarVariable name="measured.LF.hip" valueReference="32" description="LF.hip joint as measured, in its target's convention" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 34 --><ScalarVariable name="measured.LF.knee" valueReference="33" description="LF.knee joint as measured, in its target's convention" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 35 --><ScalarVariable name="measured.LF.abduction" valueReference="34" description="LF.abduction joint as measured, in its target's convention" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 36 --><ScalarVariable name="measured.RF.hip" valueReference="35" description="RF.hip joint as measured, in its target's convention" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 37 --><ScalarVariable name="measured.RF.knee" valueReference="36" description="RF.knee joint as measured, in its target's convention" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 38 --><ScalarVariable name="measured.RF.abduction" valueReference="37" description="RF.abduction joint as measured, in its target's convention" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 39 --><ScalarVariable name="measured.LH.hip" valueReference="38" description="LH.hip joint as measured, in its target's convention" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 40 --><ScalarVariable name="measured.LH.knee" valueReference="39" description="LH.knee joint as measured, in its target's convention" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 41 --><ScalarVariable name="measured.LH.abduction" valueReference="40" description="LH.abduction joint as measured, in its target's convention" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 42 --><ScalarVariable name="measured.RH.hip" valueReference="41" description="RH.hip joint as measured, in its target's convention" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 43 --><ScalarVariable name="measured.RH.knee" valueReference="42" description="RH.knee joint as measured, in its target's convention" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 44 --><ScalarVariable name="measured.RH.abduction" valueReference="43" description="RH.abduction joint as measured, in its target's convention" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 45 --><ScalarVariable name="LF.contact" valueReference="44" description="LF foot touched the ground during the last physics step" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 46 --><ScalarVariable name="LF.force" valueReference="45" description="LF foot vertical ground reaction during the last physics step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 47 --><ScalarVariable name="RF.contact" valueReference="46" description="RF foot touched the ground during the last physics step" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 48 --><ScalarVariable name="RF.force" valueReference="47" description="RF foot vertical ground reaction during the last physics step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 49 --><ScalarVariable name="LH.contact" valueReference="48" description="LH foot touched the ground during the last physics step" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 50 --><ScalarVariable name="LH.force" valueReference="49" description="LH foot vertical ground reaction during the last physics step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 51 --><ScalarVariable name="RH.contact" valueReference="50" description="RH foot touched the ground during the last physics step" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 52 --><ScalarVariable name="RH.force" valueReference="51" description="RH foot vertical ground reaction during the last physics step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 53 --><ScalarVariable name="distance" valueReference="52" description="forward distance travelled in x since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 54 --><ScalarVariable name="physics.time" valueReference="53" description="simulated time of the physics: physics steps x physics.dt (each step rounded to whole physics steps); it stops when the episode ends" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 55 --><ScalarVariable name="status" valueReference="54" description="episode status: 0 running, 1 fallen, 2 finished" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 56 --><ScalarVariable name="fall_reason" valueReference="55" description="why the episode ended early: 0 none, 1 trunk touched the ground, 2 tilted past the fall angle, 3 non-finite joint target, 4 non-finite body state, 5 a body exploded, 6 fell through the ground, 7 camera below the terrain, 8 camera failed, 9 left the terrain's ground, 10 ODE reported a problem (fmi2DoStep failed, naming it)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 57 --><ScalarVariable name="terrain.kind" valueReference="56" description="the world: 0 flat, 1 slope (flat run-up, descending slope, flat run-out, finish line), 2 height map (10 cm grid of random heights)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="0"/>
    </ScalarVariable>
    <!-- index 58 --><ScalarVariable name="terrain.slope.angle" valueReference="57" description="slope angle, &gt; 0 going down in +x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1" max="1" start="0.4"/>
    </ScalarVariable>
    <!-- index 59 --><ScalarVariable name="terrain.slope.run_up" valueReference="58" description="x where the slope starts (the robot starts at x = start.x)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.3" max="50" start="1"/>
    </ScalarVariable>
    <!-- index 60 --><ScalarVariable name="terrain.slope.length" valueReference="59" description="horizontal length of the slope" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.1" max="40" start="1.5"/>
    </ScalarVariable>
    <!-- index 61 --><ScalarVariable name="terrain.slope.finish" valueReference="60" description="x of the finish line (status becomes finished there)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.01" max="95" start="3.9"/>
    </ScalarVariable>
    <!-- index 62 --><ScalarVariable name="terrain.heightmap.h_max" valueReference="61" description="largest height of the random grid (paper: 0.04-0.06)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="0.3" start="0.05"/>
    </ScalarVariable>
    <!-- index 63 --><ScalarVariable name="terrain.heightmap.length" valueReference="62" description="extent of the grid in x, from x_start" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.5" max="100" start="5"/>
    </ScalarVariable>
    <!-- index 64 --><ScalarVariable name="terrain.heightmap.width" valueReference="63" description="extent of the grid in y, centred on y = 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.5" max="20" start="2"/>
    </ScalarVariable>
    <!-- index 65 --><ScalarVariable name="terrain.heightmap.x_start" valueReference="64" description="x where the grid starts (&lt;= 0, behind the robot)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-45" max="0" start="-0.5"/>
    </ScalarVariable>
    <!-- index 66 --><ScalarVariable name="terrain.heightmap.flat_until" valueReference="65" description="grid nodes with x below this stay at 0 (flat start zone)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-100" max="100" start="0.4"/>
    </ScalarVariable>
    <!-- index 67 --><ScalarVariable name="terrain.heightmap.finish" valueReference="66" description="x of a finish line; 0 = none" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 68 --><ScalarVariable name="terrain.heightmap.seed" valueReference="67" description="seed of the random heights, low 32 bits (as a signed Integer)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="-2147483648" max="2147483647" start="0"/>
    </ScalarVariable>
    <!-- index 69 --><ScalarVariable name="terrain.heightmap.seed_high" valueReference="68" description="seed of the random heights, high 32 bits (FMI 2.0 Integers are 32-bit)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="-2147483648" max="2147483647" start="0"/>
    </ScalarVariable>
    <!-- index 70 --><ScalarVariable name="start.x" valueReference="69" description="start position of the trunk centre in x; at least 0.5 m inside the chosen terrain's ground (flat: +-1000 m; slope: from -3 m to 3 m past its end or finish; height map: the grid with its 50 m flat skirt), checked at fmi2ExitInitializationMode" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-999.5" max="999.5" start="0"/>
    </ScalarVariable>
    <!-- index 71 --><ScalarVariable name="start.y" valueReference="70" description="start position in y, inside the terrain's ground like start.x (slopes are 6 m wide)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-999.5" max="999.5" start="0"/>
    </ScalarVariable>
    <!-- index 72 --><ScalarVariable name="start.yaw" valueReference="71" description="start heading about +z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <!-- index 73 --><ScalarVariable name="start.height" valueReference="72" description="extra height above the standing pose at the start" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 74 --><ScalarVariable name="physics.dt" valueReference="73" description="physics step; each communication step is rounded to whole physics steps" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-5" max="0.01" start="0.0015"/>
    </ScalarVariable>
    <!-- index 75 --><ScalarVariable name="physics.iterations" valueReference="74" description="QuickStep (PGS) iterations per physics step" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000" start="20"/>
    </ScalarVariable>
    <!-- index 76 --><ScalarVariable name="physics.seed" valueReference="75" description="seed of the solver's row shuffle, the sensor noise and the camera texture, low 32 bits" causality="parameter" variability="fixed" initial="exact">
      <Integer min="-2147483648" max="2147483647" start="0"/>
    </ScalarVariable>
    <!-- index 77 --><ScalarVariable name="physics.seed_high" valueReference="76" description="that seed's high 32 bits (FMI 2.0 Integers are 32-bit)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="-2147483648" max="2147483647" start="0"/>
    </ScalarVariable>
    <!-- index 78 --><ScalarVariable name="sensors.gyro_noise" valueReference="77" description="gyro noise: standard deviation of white Gaussian noise per axis" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 79 --><ScalarVariable name="camera.on" valueReference="78" description="the trunk camera renders the textured terrain and gives the optical flow outputs" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 80 --><ScalarVariable name="camera.rate_hz" valueReference="79" description="camera frame rate in simulated time" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="1" max="500" start="50"/>
    </ScalarVariable>
    <!-- index 81 --><ScalarVariable name="camera.parts" valueReference="80" description="image parts the flow is averaged over (1 or 4; flow[p] of the others stays 0)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="4" start="4"/>
    </ScalarVariable>
    <!-- index 82 --><ScalarVariable name="camera.flow_noise" valueReference="81" description="standard deviation of the noise on each flow value, pixels per frame" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies=""/>
      <Unknown index="34" dependencies=""/>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies=""/>
      <Unknown index="41" dependencies=""/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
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
    </Outputs>
    <InitialUnknowns>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
