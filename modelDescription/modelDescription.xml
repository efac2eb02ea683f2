<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="CpgFeedbackController" guid="{6cc5e984-37b1-e44b-7c2b-a98d89f9d740}" description="CPG with neural-network sensory feedback for the Oncilla quadruped (Learning Robot Gait Stability using Neural Networks as Sensory Feedback Function for Central Pattern Generators)" version="0.1.0" generationTool="cpg-feedback fmu package 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="CpgFeedbackController" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="rad/s"><BaseUnit rad="1" s="-1"/></Unit>
    <Unit name="Hz"><BaseUnit s="-1"/></Unit>
    <Unit name="1/s"><BaseUnit s="-1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Errors: misuse of the FMI API and failed computations (always on)"/>
    <Category name="logStatusWarning" description="Warnings: recoverable oddities, e.g. a missing parameter file"/>
    <Category name="logCalls" description="Every FMI function call, by name"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.006"/>
  <ModelVariables>
    <!-- index 1 --><ScalarVariable name="LF.hip" valueReference="0" description="LF hip protraction/retraction target, positive = protraction" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 2 --><ScalarVariable name="LF.knee" valueReference="1" description="LF knee flexion command, 0 = extended, 1 = full flexion" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 3 --><ScalarVariable name="LF.abduction" valueReference="2" description="LF hip abduction target, positive = outward" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 4 --><ScalarVariable name="RF.hip" valueReference="3" description="RF hip protraction/retraction target, positive = protraction" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 5 --><ScalarVariable name="RF.knee" valueReference="4" description="RF knee flexion command, 0 = extended, 1 = full flexion" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 6 --><ScalarVariable name="RF.abduction" valueReference="5" description="RF hip abduction target, positive = outward" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 7 --><ScalarVariable name="LH.hip" valueReference="6" description="LH hip protraction/retraction target, positive = protraction" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 8 --><ScalarVariable name="LH.knee" valueReference="7" description="LH knee flexion command, 0 = extended, 1 = full flexion" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 9 --><ScalarVariable name="LH.abduction" valueReference="8" description="LH hip abduction target, positive = outward" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 10 --><ScalarVariable name="RH.hip" valueReference="9" description="RH hip protraction/retraction target, positive = protraction" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 11 --><ScalarVariable name="RH.knee" valueReference="10" description="RH knee flexion command, 0 = extended, 1 = full flexion" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 12 --><ScalarVariable name="RH.abduction" valueReference="11" description="RH hip abduction target, positive = outward" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 13 --><ScalarVariable name="LF.phase" valueReference="12" description="hip oscillator phase of LF in [0, 2 pi)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 14 --><ScalarVariable name="RF.phase" valueReference="13" description="hip oscillator phase of RF in [0, 2 pi)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 15 --><ScalarVariable name="LH.phase" valueReference="14" description="hip oscillator phase of LH in [0, 2 pi)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 16 --><ScalarVariable name="RH.phase" valueReference="15" description="hip oscillator phase of RH in [0, 2 pi)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 17 --><ScalarVariable name="gyro_x" valueReference="16" description="body-frame angular rate about the trunk's x axis (x forward, y left, z up)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 18 --><ScalarVariable name="gyro_y" valueReference="17" description="body-frame angular rate about the trunk's y axis (x forward, y left, z up)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 19 --><ScalarVariable name="gyro_z" valueReference="18" description="body-frame angular rate about the trunk's z axis (x forward, y left, z up)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 20 --><ScalarVariable name="flow[1].x" valueReference="19" description="mean optical flow of image quadrant 1 (1 top-left, 2 top-right, 3 bottom-left, 4 bottom-right), horizontal (image x, to the right), pixels per frame" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 21 --><ScalarVariable name="flow[1].y" valueReference="20" description="mean optical flow of image quadrant 1 (1 top-left, 2 top-right, 3 bottom-left, 4 bottom-right), vertical (image y, downward), pixels per frame" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 22 --><ScalarVariable name="flow[2].x" valueReference="21" description="mean optical flow of image quadrant 2 (1 top-left, 2 top-right, 3 bottom-left, 4 bottom-right), horizontal (image x, to the right), pixels per frame" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 23 --><ScalarVariable name="flow[2].y" valueReference="22" description="mean optical flow of image quadrant 2 (1 top-left, 2 top-right, 3 bottom-left, 4 bottom-right), vertical (image y, downward), pixels per frame" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 24 --><ScalarVariable name="flow[3].x" valueReference="23" description="mean optical flow of image quadrant 3 (1 top-left, 2 top-right, 3 bottom-left, 4 bottom-right), horizontal (image x, to the right), pixels per frame" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 25 --><ScalarVariable name="flow[3].y" valueReference="24" description="mean optical flow of image quadrant 3 (1 top-left, 2 top-right, 3 bottom-left, 4 bottom-right), vertical (image y, downward), pixels per frame" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 26 --><ScalarVariable name="flow[4].x" valueReference="25" description="mean optical flow of image quadrant 4 (1 top-left, 2 top-right, 3 bottom-left, 4 bottom-right), horizontal (image x, to the right), pixels per frame" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 27 --><ScalarVariable name="flow[4].y" valueReference="26" description="mean optical flow of image quadrant 4 (1 top-left, 2 top-right, 3 bottom-left, 4 bottom-right), vertical (image y, downward), pixels per frame" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 28 --><ScalarVariable name="feedback_on" valueReference="27" description="sensory feedback switch: false runs the open-loop CPG" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 29 --><ScalarVariable name="gait.pattern" valueReference="28" description="inter-limb pattern: 0 trot, 1 pace, 2 bound, 3 walk, 4 pronk" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="4" start="0"/>
    </ScalarVariable>
    <!-- index 30 --><ScalarVariable name="nn.use_gyro" valueReference="29" description="the gyro inputs feed the network" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 31 --><ScalarVariable name="nn.use_flow" valueReference="30" description="the optical flow inputs feed the network" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 32 --><ScalarVariable name="gait.frequency_hz" valueReference="31" description="oscillation frequency (Eq. 2: omega = 2 pi f)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="2.5"/>
    </ScalarVariable>
    <!-- index 33 --><ScalarVariable name="gait.duty" valueReference="32" description="virtual duty factor d of the phase filter (Eq. 3), fraction of the cycle in stance" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.6"/>
    </ScalarVariable>
    <!-- index 34 --><ScalarVariable name="gait.hip_amplitude" valueReference="33" description="hip amplitude, mu_h = amplitude^2 (Eq. 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.2617993877991494"/>
    </ScalarVariable>
    <!-- index 35 --><ScalarVariable name="gait.knee_stance_amplitude" valueReference="34" description="knee stance peak amplitude (unitless flexion), mu_k1 = amplitude^2 (Eq. 4)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.05"/>
    </ScalarVariable>
    <!-- index 36 --><ScalarVariable name="gait.knee_swing_amplitude" valueReference="35" description="knee swing peak amplitude (unitless flexion), mu_k2 = amplitude^2 (Eq. 5)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.5"/>
    </ScalarVariable>
    <!-- index 37 --><ScalarVariable name="gait.hip_offset[1]" valueReference="36" description="hip offset o_h of LF (positive = protraction)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 38 --><ScalarVariable name="gait.hip_offset[2]" valueReference="37" description="hip offset o_h of RF (positive = protraction)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 39 --><ScalarVariable name="gait.hip_offset[3]" valueReference="38" description="hip offset o_h of LH (positive = protraction)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 40 --><ScalarVariable name="gait.hip_offset[4]" valueReference="39" description="hip offset o_h of RH (positive = protraction)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 41 --><ScalarVariable name="gait.knee_offset[1]" valueReference="40" description="knee offset o_k of LF (unitless flexion)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 42 --><ScalarVariable name="gait.knee_offset[2]" valueReference="41" description="knee offset o_k of RF (unitless flexion)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 43 --><ScalarVariable name="gait.knee_offset[3]" valueReference="42" description="knee offset o_k of LH (unitless flexion)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 44 --><ScalarVariable name="gait.knee_offset[4]" valueReference="43" description="knee offset o_k of RH (unitless flexion)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 45 --><ScalarVariable name="gait.psi_hk" valueReference="44" description="phase shift between hip and knee: phi_k = phi_L + psi_hk" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="-1"/>
    </ScalarVariable>
    <!-- index 46 --><ScalarVariable name="gains.gamma" valueReference="45" description="convergence gain gamma of the oscillator radii (Eq. 1, 11)" causality="parameter" variability="fixed" initial="exact">
      <Real start="100"/>
    </ScalarVariable>
    <!-- index 47 --><ScalarVariable name="gains.coupling" valueReference="46" description="phase coupling strength w_ij between hips (Eq. 10, 12)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="5"/>
    </ScalarVariable>
    <!-- index 48 --><ScalarVariable name="gains.kappa_r" valueReference="47" description="scale kappa_r of the radius feedback (Eq. 11, 14, 15, 17)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.05"/>
    </ScalarVariable>
    <!-- index 49 --><ScalarVariable name="gains.kappa_phi" valueReference="48" description="scale kappa_phi of the phase feedback (Eq. 12)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="1.5"/>
    </ScalarVariable>
    <!-- index 50 --><ScalarVariable name="gains.kappa_o" valueReference="49" description="scale kappa_o of the offset feedback (Eq. 13, 16, 18)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="0.5"/>
    </ScalarVariable>
    <!-- index 51 --><ScalarVariable name="gains.lambda" valueReference="50" description="slope lambda of the neuron sigmoid 2/(1+exp(-lambda x))-1" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- index 52 --><ScalarVariable name="nn.W1[1,1]" valueReference="51" description="weight from input gyro_x to hidden neuron 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 53 --><ScalarVariable name="nn.W1[1,2]" valueReference="52" description="weight from input gyro_y to hidden neuron 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 54 --><ScalarVariable name="nn.W1[1,3]" valueReference="53" description="weight from input gyro_z to hidden neuron 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 55 --><ScalarVariable name="nn.W1[1,4]" valueReference="54" description="weight from input flow[1].x to hidden neuron 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 56 --><ScalarVariable name="nn.W1[1,5]" valueReference="55" description="weight from input flow[1].y to hidden neuron 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 57 --><ScalarVariable name="nn.W1[1,6]" valueReference="56" description="weight from input flow[2].x to hidden neuron 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 58 --><ScalarVariable name="nn.W1[1,7]" valueReference="57" description="weight from input flow[2].y to hidden neuron 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 59 --><ScalarVariable name="nn.W1[1,8]" valueReference="58" description="weight from input flow[3].x to hidden neuron 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 60 --><ScalarVariable name="nn.W1[1,9]" valueReference="59" description="weight from input flow[3].y to hidden neuron 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 61 --><ScalarVariable name="nn.W1[1,10]" valueReference="60" description="weight from input flow[4].x to hidden neuron 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 62 --><ScalarVariable name="nn.W1[1,11]" valueReference="61" description="weight from input flow[4].y to hidden neuron 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 63 --><ScalarVariable name="nn.W1[2,1]" valueReference="62" description="weight from input gyro_x to hidden neuron 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 64 --><ScalarVariable name="nn.W1[2,2]" valueReference="63" description="weight from input gyro_y to hidden neuron 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 65 --><ScalarVariable name="nn.W1[2,3]" valueReference="64" description="weight from input gyro_z to hidden neuron 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 66 --><ScalarVariable name="nn.W1[2,4]" valueReference="65" description="weight from input flow[1].x to hidden neuron 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 67 --><ScalarVariable name="nn.W1[2,5]" valueReference="66" description="weight from input flow[1].y to hidden neuron 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 68 --><ScalarVariable name="nn.W1[2,6]" valueReference="67" description="weight from input flow[2].x to hidden neuron 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 69 --><ScalarVariable name="nn.W1[2,7]" valueReference="68" description="weight from input flow[2].y to hidden neuron 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 70 --><ScalarVariable name="nn.W1[2,8]" valueReference="69" description="weight from input flow[3].x to hidden neuron 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 71 --><ScalarVariable name="nn.W1[2,9]" valueReference="70" description="weight from input flow[3].y to hidden neuron 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 72 --><ScalarVariable name="nn.W1[2,10]" valueReference="71" description="weight from input flow[4].x to hidden neuron 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 73 --><ScalarVariable name="nn.W1[2,11]" valueReference="72" description="weight from input flow[4].y to hidden neuron 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 74 --><ScalarVariable name="nn.W1[3,1]" valueReference="73" description="weight from input gyro_x to hidden neuron 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 75 --><ScalarVariable name="nn.W1[3,2]" valueReference="74" description="weight from input gyro_y to hidden neuron 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 76 --><ScalarVariable name="nn.W1[3,3]" valueReference="75" description="weight from input gyro_z to hidden neuron 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 77 --><ScalarVariable name="nn.W1[3,4]" valueReference="76" description="weight from input flow[1].x to hidden neuron 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 78 --><ScalarVariable name="nn.W1[3,5]" valueReference="77" description="weight from input flow[1].y to hidden neuron 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 79 --><ScalarVariable name="nn.W1[3,6]" valueReference="78" description="weight from input flow[2].x to hidden neuron 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 80 --><ScalarVariable name="nn.W1[3,7]" valueReference="79" description="weight from input flow[2].y to hidden neuron 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 81 --><ScalarVariable name="nn.W1[3,8]" valueReference="80" description="weight from input flow[3].x to hidden neuron 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 82 --><ScalarVariable name="nn.W1[3,9]" valueReference="81" description="weight from input flow[3].y to hidden neuron 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 83 --><ScalarVariable name="nn.W1[3,10]" valueReference="82" description="weight from input flow[4].x to hidden neuron 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 84 --><ScalarVariable name="nn.W1[3,11]" valueReference="83" description="weight from input flow[4].y to hidden neuron 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 85 --><ScalarVariable name="nn.W1[4,1]" valueReference="84" description="weight from input gyro_x to hidden neuron 4" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 86 --><ScalarVariable name="nn.W1[4,2]" valueReference="85" description="weight from input gyro_y to hidden neuron 4" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 87 --><ScalarVariable name="nn.W1[4,3]" valueReference="86" description="weight from input gyro_z to hidden neuron 4" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 88 --><ScalarVariable name="nn.W1[4,4]" valueReference="87" description="weight from input flow[1].x to hidden neuron 4" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 89 --><ScalarVariable name="nn.W1[4,5]" valueReference="88" description="weight from input flow[1].y to hidden neuron 4" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 90 --><ScalarVariable name="nn.W1[4,6]" valueReference="89" description="weight from input flow[2].x to hidden neuron 4" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 91 --><ScalarVariable name="nn.W1[4,7]" valueReference="90" description="weight from input flow[2].y to hidden neuron 4" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 92 --><ScalarVariable name="nn.W1[4,8]" valueReference="91" description="weight from input flow[3].x to hidden neuron 4" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 93 --><ScalarVariable name="nn.W1[4,9]" valueReference="92" description="weight from input flow[3].y to hidden neuron 4" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 94 --><ScalarVariable name="nn.W1[4,10]" valueReference="93" description="weight from input flow[4].x to hidden neuron 4" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 95 --><ScalarVariable name="nn.W1[4,11]" valueReference="94" description="weight from input flow[4].y to hidden neuron 4" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 96 --><ScalarVariable name="nn.W1[5,1]" valueReference="95" description="weight from input gyro_x to hidden neuron 5" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 97 --><ScalarVariable name="nn.W1[5,2]" valueReference="96" description="weight from input gyro_y to hidden neuron 5" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 98 --><ScalarVariable name="nn.W1[5,3]" valueReference="97" description="weight from input gyro_z to hidden neuron 5" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 99 --><ScalarVariable name="nn.W1[5,4]" valueReference="98" description="weight from input flow[1].x to hidden neuron 5" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 100 --><ScalarVariable name="nn.W1[5,5]" valueReference="99" description="weight from input flow[1].y to hidden neuron 5" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 101 --><ScalarVariable name="nn.W1[5,6]" valueReference="100" description="weight from input flow[2].x to hidden neuron 5" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 102 --><ScalarVariable name="nn.W1[5,7]" valueReference="101" description="weight from input flow[2].y to hidden neuron 5" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 103 --><ScalarVariable name="nn.W1[5,8]" valueReference="102" description="weight from input flow[3].x to hidden neuron 5" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 104 --><ScalarVariable name="nn.W1[5,9]" valueReference="103" description="weight from input flow[3].y to hidden neuron 5" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 105 --><ScalarVariable name="nn.W1[5,10]" valueReference="104" description="weight from input flow[4].x to hidden neuron 5" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 106 --><ScalarVariable name="nn.W1[5,11]" valueReference="105" description="weight from input flow[4].y to hidden neuron 5" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 107 --><ScalarVariable name="nn.W1[6,1]" valueReference="106" description="weight from input gyro_x to hidden neuron 6" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 108 --><ScalarVariable name="nn.W1[6,2]" valueReference="107" description="weight from input gyro_y to hidden neuron 6" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 109 --><ScalarVariable name="nn.W1[6,3]" valueReference="108" description="weight from input gyro_z to hidden neuron 6" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 110 --><ScalarVariable name="nn.W1[6,4]" valueReference="109" description="weight from input flow[1].x to hidden neuron 6" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 111 --><ScalarVariable name="nn.W1[6,5]" valueReference="110" description="weight from input flow[1].y to hidden neuron 6" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 112 --><ScalarVariable name="nn.W1[6,6]" valueReference="111" description="weight from input flow[2].x to hidden neuron 6" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 113 --><ScalarVariable name="nn.W1[6,7]" valueReference="112" description="weight from input flow[2].y to hidden neuron 6" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 114 --><ScalarVariable name="nn.W1[6,8]" valueReference="113" description="weight from input flow[3].x to hidden neuron 6" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 115 --><ScalarVariable name="nn.W1[6,9]" valueReference="114" description="weight from input flow[3].y to hidden neuron 6" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 116 --><ScalarVariable name="nn.W1[6,10]" valueReference="115" description="weight from input flow[4].x to hidden neuron 6" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 117 --><ScalarVariable name="nn.W1[6,11]" valueReference="116" description="weight from input flow[4].y to hidden neuron 6" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 118 --><ScalarVariable name="nn.W1[7,1]" valueReference="117" description="weight from input gyro_x to hidden neuron 7" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 119 --><ScalarVariable name="nn.W1[7,2]" valueReference="118" description="weight from input gyro_y to hidden neuron 7" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 120 --><ScalarVariable name="nn.W1[7,3]" valueReference="119" description="weight from input gyro_z to hidden neuron 7" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 121 --><ScalarVariable name="nn.W1[7,4]" valueReference="120" description="weight from input flow[1].x to hidden neuron 7" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 122 --><ScalarVariable name="nn.W1[7,5]" valueReference="121" description="weight from input flow[1].y to hidden neuron 7" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 123 --><ScalarVariable name="nn.W1[7,6]" valueReference="122" description="weight from input flow[2].x to hidden neuron 7" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 124 --><ScalarVariable name="nn.W1[7,7]" valueReference="123" description="weight from input flow[2].y to hidden neuron 7" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 125 --><ScalarVariable name="nn.W1[7,8]" valueReference="124" description="weight from input flow[3].x to hidden neuron 7" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 126 --><ScalarVariable name="nn.W1[7,9]" valueReference="125" description="weight from input flow[3].y to hidden neuron 7" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 127 --><ScalarVariable name="nn.W1[7,10]" valueReference="126" description="weight from input flow[4].x to hidden neuron 7" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 128 --><ScalarVariable name="nn.W1[7,11]" valueReference="127" description="weight from input flow[4].y to hidden neuron 7" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 129 --><ScalarVariable name="nn.W1[8,1]" valueReference="128" description="weight from input gyro_x to hidden neuron 8" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 130 --><ScalarVariable name="nn.W1[8,2]" valueReference="129" description="weight from input gyro_y to hidden neuron 8" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 131 --><ScalarVariable name="nn.W1[8,3]" valueReference="130" description="weight from input gyro_z to hidden neuron 8" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 132 --><ScalarVariable name="nn.W1[8,4]" valueReference="131" description="weight from input flow[1].x to hidden neuron 8" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 133 --><ScalarVariable name="nn.W1[8,5]" valueReference="132" description="weight from input flow[1].y to hidden neuron 8" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 134 --><ScalarVariable name="nn.W1[8,6]" valueReference="133" description="weight from input flow[2].x to hidden neuron 8" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 135 --><ScalarVariable name="nn.W1[8,7]" valueReference="134" description="weight from input flow[2].y to hidden neuron 8" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 136 --><ScalarVariable name="nn.W1[8,8]" valueReference="135" description="weight from input flow[3].x to hidden neuron 8" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 137 --><ScalarVariable name="nn.W1[8,9]" valueReference="136" description="weight from input flow[3].y to hidden neuron 8" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 138 --><ScalarVariable name="nn.W1[8,10]" valueReference="137" description="weight from input flow[4].x to hidden neuron 8" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 139 --><ScalarVariable name="nn.W1[8,11]" valueReference="138" description="weight from input flow[4].y to hidden neuron 8" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 140 --><ScalarVariable name="nn.W1[9,1]" valueReference="139" description="weight from input gyro_x to hidden neuron 9" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 141 --><ScalarVariable name="nn.W1[9,2]" valueReference="140" description="weight from input gyro_y to hidden neuron 9" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 142 --><ScalarVariable name="nn.W1[9,3]" valueReference="141" description="weight from input gyro_z to hidden neuron 9" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 143 --><ScalarVariable name="nn.W1[9,4]" valueReference="142" description="weight from input flow[1].x to hidden neuron 9" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 144 --><ScalarVariable name="nn.W1[9,5]" valueReference="143" description="weight from input flow[1].y to hidden neuron 9" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 145 --><ScalarVariable name="nn.W1[9,6]" valueReference="144" description="weight from input flow[2].x to hidden neuron 9" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 146 --><ScalarVariable name="nn.W1[9,7]" valueReference="145" description="weight from input flow[2].y to hidden neuron 9" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 147 --><ScalarVariable name="nn.W1[9,8]" valueReference="146" description="weight from input flow[3].x to hidden neuron 9" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 148 --><ScalarVariable name="nn.W1[9,9]" valueReference="147" description="weight from input flow[3].y to hidden neuron 9" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 149 --><ScalarVariable name="nn.W1[9,10]" valueReference="148" description="weight from input flow[4].x to hidden neuron 9" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 150 --><ScalarVariable name="nn.W1[9,11]" valueReference="149" description="weight from input flow[4].y to hidden neuron 9" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 151 --><ScalarVariable name="nn.W1[10,1]" valueReference="150" description="weight from input gyro_x to hidden neuron 10" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 152 --><ScalarVariable name="nn.W1[10,2]" valueReference="151" description="weight from input gyro_y to hidden neuron 10" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 153 --><ScalarVariable name="nn.W1[10,3]" valueReference="152" description="weight from input gyro_z to hidden neuron 10" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 154 --><ScalarVariable name="nn.W1[10,4]" valueReference="153" description="weight from input flow[1].x to hidden neuron 10" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 155 --><ScalarVariable name="nn.W1[10,5]" valueReference="154" description="weight from input flow[1].y to hidden neuron 10" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 156 --><ScalarVariable name="nn.W1[10,6]" valueReference="155" description="weight from input flow[2].x to hidden neuron 10" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 157 --><ScalarVariable name="nn.W1[10,7]" valueReference="156" description="weight from input flow[2].y to hidden neuron 10" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 158 --><ScalarVariable name="nn.W1[10,8]" valueReference="157" description="weight from input flow[3].x to hidden neuron 10" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 159 --><ScalarVariable name="nn.W1[10,9]" valueReference="158" description="weight from input flow[3].y to hidden neuron 10" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 160 --><ScalarVariable name="nn.W1[10,10]" valueReference="159" description="weight from input flow[4].x to hidden neuron 10" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 161 --><ScalarVariable name="nn.W1[10,11]" valueReference="160" description="weight from input flow[4].y to hidden neuron 10" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 162 --><ScalarVariable name="nn.W1[11,1]" valueReference="161" description="weight from input gyro_x to hidden neuron 11" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 163 --><ScalarVariable name="nn.W1[11,2]" valueReference="162" description="weight from input gyro_y to hidden neuron 11" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 164 --><ScalarVariable name="nn.W1[11,3]" valueReference="163" description="weight from input gyro_z to hidden neuron 11" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 165 --><ScalarVariable name="nn.W1[11,4]" valueReference="164" description="weight from input flow[1].x to hidden neuron 11" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 166 --><ScalarVariable name="nn.W1[11,5]" valueReference="165" description="weight from input flow[1].y to hidden neuron 11" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 167 --><ScalarVariable name="nn.W1[11,6]" valueReference="166" description="weight from input flow[2].x to hidden neuron 11" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 168 --><ScalarVariable name="nn.W1[11,7]" valueReference="167" description="weight from input flow[2].y to hidden neuron 11" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 169 --><ScalarVariable name="nn.W1[11,8]" valueReference="168" description="weight from input flow[3].x to hidden neuron 11" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 170 --><ScalarVariable name="nn.W1[11,9]" valueReference="169" description="weight from input flow[3].y to hidden neuron 11" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 171 --><ScalarVariable name="nn.W1[11,10]" valueReference="170" description="weight from input flow[4].x to hidden neuron 11" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 172 --><ScalarVariable name="nn.W1[11,11]" valueReference="171" description="weight from input flow[4].y to hidden neuron 11" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 173 --><ScalarVariable name="nn.W1[12,1]" valueReference="172" description="weight from input gyro_x to hidden neuron 12" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 174 --><ScalarVariable name="nn.W1[12,2]" valueReference="173" description="weight from input gyro_y to hidden neuron 12" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 175 --><ScalarVariable name="nn.W1[12,3]" valueReference="174" description="weight from input gyro_z to hidden neuron 12" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 176 --><ScalarVariable name="nn.W1[12,4]" valueReference="175" description="weight from input flow[1].x to hidden neuron 12" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 177 --><ScalarVariable name="nn.W1[12,5]" valueReference="176" description="weight from input flow[1].y to hidden neuron 12" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 178 --><ScalarVariable name="nn.W1[12,6]" valueReference="177" description="weight from input flow[2].x to hidden neuron 12" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 179 --><ScalarVariable name="nn.W1[12,7]" valueReference="178" description="weight from input flow[2].y to hidden neuron 12" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 180 --><ScalarVariable name="nn.W1[12,8]" valueReference="179" description="weight from input flow[3].x to hidden neuron 12" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 181 --><ScalarVariable name="nn.W1[12,9]" valueReference="180" description="weight from input flow[3].y to hidden neuron 12" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 182 --><ScalarVariable name="nn.W1[12,10]" valueReference="181" description="weight from input flow[4].x to hidden neuron 12" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 183 --><ScalarVariable name="nn.W1[12,11]" valueReference="182" description="weight from input flow[4].y to hidden neuron 12" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 184 --><ScalarVariable name="nn.W2[1,1]" valueReference="183" description="weight from hidden neuron 1 to feedback LF.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 185 --><ScalarVariable name="nn.W2[1,2]" valueReference="184" description="weight from hidden neuron 2 to feedback LF.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 186 --><ScalarVariable name="nn.W2[1,3]" valueReference="185" description="weight from hidden neuron 3 to feedback LF.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 187 --><ScalarVariable name="nn.W2[1,4]" valueReference="186" description="weight from hidden neuron 4 to feedback LF.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 188 --><ScalarVariable name="nn.W2[1,5]" valueReference="187" description="weight from hidden neuron 5 to feedback LF.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 189 --><ScalarVariable name="nn.W2[1,6]" valueReference="188" description="weight from hidden neuron 6 to feedback LF.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 190 --><ScalarVariable name="nn.W2[1,7]" valueReference="189" description="weight from hidden neuron 7 to feedback LF.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 191 --><ScalarVariable name="nn.W2[1,8]" valueReference="190" description="weight from hidden neuron 8 to feedback LF.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 192 --><ScalarVariable name="nn.W2[1,9]" valueReference="191" description="weight from hidden neuron 9 to feedback LF.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 193 --><ScalarVariable name="nn.W2[1,10]" valueReference="192" description="weight from hidden neuron 10 to feedback LF.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 194 --><ScalarVariable name="nn.W2[1,11]" valueReference="193" description="weight from hidden neuron 11 to feedback LF.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 195 --><ScalarVariable name="nn.W2[1,12]" valueReference="194" description="weight from hidden neuron 12 to feedback LF.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 196 --><ScalarVariable name="nn.W2[2,1]" valueReference="195" description="weight from hidden neuron 1 to feedback LF.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 197 --><ScalarVariable name="nn.W2[2,2]" valueReference="196" description="weight from hidden neuron 2 to feedback LF.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 198 --><ScalarVariable name="nn.W2[2,3]" valueReference="197" description="weight from hidden neuron 3 to feedback LF.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 199 --><ScalarVariable name="nn.W2[2,4]" valueReference="198" description="weight from hidden neuron 4 to feedback LF.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 200 --><ScalarVariable name="nn.W2[2,5]" valueReference="199" description="weight from hidden neuron 5 to feedback LF.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 201 --><ScalarVariable name="nn.W2[2,6]" valueReference="200" description="weight from hidden neuron 6 to feedback LF.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 202 --><ScalarVariable name="nn.W2[2,7]" valueReference="201" description="weight from hidden neuron 7 to feedback LF.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 203 --><ScalarVariable name="nn.W2[2,8]" valueReference="202" description="weight from hidden neuron 8 to feedback LF.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 204 --><ScalarVariable name="nn.W2[2,9]" valueReference="203" description="weight from hidden neuron 9 to feedback LF.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 205 --><ScalarVariable name="nn.W2[2,10]" valueReference="204" description="weight from hidden neuron 10 to feedback LF.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 206 --><ScalarVariable name="nn.W2[2,11]" valueReference="205" description="weight from hidden neuron 11 to feedback LF.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 207 --><ScalarVariable name="nn.W2[2,12]" valueReference="206" description="weight from hidden neuron 12 to feedback LF.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 208 --><ScalarVariable name="nn.W2[3,1]" valueReference="207" description="weight from hidden neuron 1 to feedback LF.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 209 --><ScalarVariable name="nn.W2[3,2]" valueReference="208" description="weight from hidden neuron 2 to feedback LF.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 210 --><ScalarVariable name="nn.W2[3,3]" valueReference="209" description="weight from hidden neuron 3 to feedback LF.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 211 --><ScalarVariable name="nn.W2[3,4]" valueReference="210" description="weight from hidden neuron 4 to feedback LF.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 212 --><ScalarVariable name="nn.W2[3,5]" valueReference="211" description="weight from hidden neuron 5 to feedback LF.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 213 --><ScalarVariable name="nn.W2[3,6]" valueReference="212" description="weight from hidden neuron 6 to feedback LF.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 214 --><ScalarVariable name="nn.W2[3,7]" valueReference="213" description="weight from hidden neuron 7 to feedback LF.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 215 --><ScalarVariable name="nn.W2[3,8]" valueReference="214" description="weight from hidden neuron 8 to feedback LF.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 216 --><ScalarVariable name="nn.W2[3,9]" valueReference="215" description="weight from hidden neuron 9 to feedback LF.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 217 --><ScalarVariable name="nn.W2[3,10]" valueReference="216" description="weight from hidden neuron 10 to feedback LF.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 218 --><ScalarVariable name="nn.W2[3,11]" valueReference="217" description="weight from hidden neuron 11 to feedback LF.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 219 --><ScalarVariable name="nn.W2[3,12]" valueReference="218" description="weight from hidden neuron 12 to feedback LF.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 220 --><ScalarVariable name="nn.W2[4,1]" valueReference="219" description="weight from hidden neuron 1 to feedback LF.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 221 --><ScalarVariable name="nn.W2[4,2]" valueReference="220" description="weight from hidden neuron 2 to feedback LF.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 222 --><ScalarVariable name="nn.W2[4,3]" valueReference="221" description="weight from hidden neuron 3 to feedback LF.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 223 --><ScalarVariable name="nn.W2[4,4]" valueReference="222" description="weight from hidden neuron 4 to feedback LF.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 224 --><ScalarVariable name="nn.W2[4,5]" valueReference="223" description="weight from hidden neuron 5 to feedback LF.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 225 --><ScalarVariable name="nn.W2[4,6]" valueReference="224" description="weight from hidden neuron 6 to feedback LF.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 226 --><ScalarVariable name="nn.W2[4,7]" valueReference="225" description="weight from hidden neuron 7 to feedback LF.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 227 --><ScalarVariable name="nn.W2[4,8]" valueReference="226" description="weight from hidden neuron 8 to feedback LF.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 228 --><ScalarVariable name="nn.W2[4,9]" valueReference="227" description="weight from hidden neuron 9 to feedback LF.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 229 --><ScalarVariable name="nn.W2[4,10]" valueReference="228" description="weight from hidden neuron 10 to feedback LF.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 230 --><ScalarVariable name="nn.W2[4,11]" valueReference="229" description="weight from hidden neuron 11 to feedback LF.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 231 --><ScalarVariable name="nn.W2[4,12]" valueReference="230" description="weight from hidden neuron 12 to feedback LF.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 232 --><ScalarVariable name="nn.W2[5,1]" valueReference="231" description="weight from hidden neuron 1 to feedback LF.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 233 --><ScalarVariable name="nn.W2[5,2]" valueReference="232" description="weight from hidden neuron 2 to feedback LF.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 234 --><ScalarVariable name="nn.W2[5,3]" valueReference="233" description="weight from hidden neuron 3 to feedback LF.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 235 --><ScalarVariable name="nn.W2[5,4]" valueReference="234" description="weight from hidden neuron 4 to feedback LF.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 236 --><ScalarVariable name="nn.W2[5,5]" valueReference="235" description="weight from hidden neuron 5 to feedback LF.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 237 --><ScalarVariable name="nn.W2[5,6]" valueReference="236" description="weight from hidden neuron 6 to feedback LF.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 238 --><ScalarVariable name="nn.W2[5,7]" valueReference="237" description="weight from hidden neuron 7 to feedback LF.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 239 --><ScalarVariable name="nn.W2[5,8]" valueReference="238" description="weight from hidden neuron 8 to feedback LF.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 240 --><ScalarVariable name="nn.W2[5,9]" valueReference="239" description="weight from hidden neuron 9 to feedback LF.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 241 --><ScalarVariable name="nn.W2[5,10]" valueReference="240" description="weight from hidden neuron 10 to feedback LF.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 242 --><ScalarVariable name="nn.W2[5,11]" valueReference="241" description="weight from hidden neuron 11 to feedback LF.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 243 --><ScalarVariable name="nn.W2[5,12]" valueReference="242" description="weight from hidden neuron 12 to feedback LF.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 244 --><ScalarVariable name="nn.W2[6,1]" valueReference="243" description="weight from hidden neuron 1 to feedback LF.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 245 --><ScalarVariable name="nn.W2[6,2]" valueReference="244" description="weight from hidden neuron 2 to feedback LF.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 246 --><ScalarVariable name="nn.W2[6,3]" valueReference="245" description="weight from hidden neuron 3 to feedback LF.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 247 --><ScalarVariable name="nn.W2[6,4]" valueReference="246" description="weight from hidden neuron 4 to feedback LF.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 248 --><ScalarVariable name="nn.W2[6,5]" valueReference="247" description="weight from hidden neuron 5 to feedback LF.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 249 --><ScalarVariable name="nn.W2[6,6]" valueReference="248" description="weight from hidden neuron 6 to feedback LF.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 250 --><ScalarVariable name="nn.W2[6,7]" valueReference="249" description="weight from hidden neuron 7 to feedback LF.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 251 --><ScalarVariable name="nn.W2[6,8]" valueReference="250" description="weight from hidden neuron 8 to feedback LF.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 252 --><ScalarVariable name="nn.W2[6,9]" valueReference="251" description="weight from hidden neuron 9 to feedback LF.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 253 --><ScalarVariable name="nn.W2[6,10]" valueReference="252" description="weight from hidden neuron 10 to feedback LF.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 254 --><ScalarVariable name="nn.W2[6,11]" valueReference="253" description="weight from hidden neuron 11 to feedback LF.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 255 --><ScalarVariable name="nn.W2[6,12]" valueReference="254" description="weight from hidden neuron 12 to feedback LF.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 256 --><ScalarVariable name="nn.W2[7,1]" valueReference="255" description="weight from hidden neuron 1 to feedback LF.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 257 --><ScalarVariable name="nn.W2[7,2]" valueReference="256" description="weight from hidden neuron 2 to feedback LF.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 258 --><ScalarVariable name="nn.W2[7,3]" valueReference="257" description="weight from hidden neuron 3 to feedback LF.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 259 --><ScalarVariable name="nn.W2[7,4]" valueReference="258" description="weight from hidden neuron 4 to feedback LF.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 260 --><ScalarVariable name="nn.W2[7,5]" valueReference="259" description="weight from hidden neuron 5 to feedback LF.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 261 --><ScalarVariable name="nn.W2[7,6]" valueReference="260" description="weight from hidden neuron 6 to feedback LF.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 262 --><ScalarVariable name="nn.W2[7,7]" valueReference="261" description="weight from hidden neuron 7 to feedback LF.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 263 --><ScalarVariable name="nn.W2[7,8]" valueReference="262" description="weight from hidden neuron 8 to feedback LF.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 264 --><ScalarVariable name="nn.W2[7,9]" valueReference="263" description="weight from hidden neuron 9 to feedback LF.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 265 --><ScalarVariable name="nn.W2[7,10]" valueReference="264" description="weight from hidden neuron 10 to feedback LF.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 266 --><ScalarVariable name="nn.W2[7,11]" valueReference="265" description="weight from hidden neuron 11 to feedback LF.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 267 --><ScalarVariable name="nn.W2[7,12]" valueReference="266" description="weight from hidden neuron 12 to feedback LF.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 268 --><ScalarVariable name="nn.W2[8,1]" valueReference="267" description="weight from hidden neuron 1 to feedback RF.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 269 --><ScalarVariable name="nn.W2[8,2]" valueReference="268" description="weight from hidden neuron 2 to feedback RF.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 270 --><ScalarVariable name="nn.W2[8,3]" valueReference="269" description="weight from hidden neuron 3 to feedback RF.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 271 --><ScalarVariable name="nn.W2[8,4]" valueReference="270" description="weight from hidden neuron 4 to feedback RF.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 272 --><ScalarVariable name="nn.W2[8,5]" valueReference="271" description="weight from hidden neuron 5 to feedback RF.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 273 --><ScalarVariable name="nn.W2[8,6]" valueReference="272" description="weight from hidden neuron 6 to feedback RF.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 274 --><ScalarVariable name="nn.W2[8,7]" valueReference="273" description="weight from hidden neuron 7 to feedback RF.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 275 --><ScalarVariable name="nn.W2[8,8]" valueReference="274" description="weight from hidden neuron 8 to feedback RF.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 276 --><ScalarVariable name="nn.W2[8,9]" valueReference="275" description="weight from hidden neuron 9 to feedback RF.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 277 --><ScalarVariable name="nn.W2[8,10]" valueReference="276" description="weight from hidden neuron 10 to feedback RF.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 278 --><ScalarVariable name="nn.W2[8,11]" valueReference="277" description="weight from hidden neuron 11 to feedback RF.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 279 --><ScalarVariable name="nn.W2[8,12]" valueReference="278" description="weight from hidden neuron 12 to feedback RF.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 280 --><ScalarVariable name="nn.W2[9,1]" valueReference="279" description="weight from hidden neuron 1 to feedback RF.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 281 --><ScalarVariable name="nn.W2[9,2]" valueReference="280" description="weight from hidden neuron 2 to feedback RF.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 282 --><ScalarVariable name="nn.W2[9,3]" valueReference="281" description="weight from hidden neuron 3 to feedback RF.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 283 --><ScalarVariable name="nn.W2[9,4]" valueReference="282" description="weight from hidden neuron 4 to feedback RF.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 284 --><ScalarVariable name="nn.W2[9,5]" valueReference="283" description="weight from hidden neuron 5 to feedback RF.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 285 --><ScalarVariable name="nn.W2[9,6]" valueReference="284" description="weight from hidden neuron 6 to feedback RF.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 286 --><ScalarVariable name="nn.W2[9,7]" valueReference="285" description="weight from hidden neuron 7 to feedback RF.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 287 --><ScalarVariable name="nn.W2[9,8]" valueReference="286" description="weight from hidden neuron 8 to feedback RF.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 288 --><ScalarVariable name="nn.W2[9,9]" valueReference="287" description="weight from hidden neuron 9 to feedback RF.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 289 --><ScalarVariable name="nn.W2[9,10]" valueReference="288" description="weight from hidden neuron 10 to feedback RF.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 290 --><ScalarVariable name="nn.W2[9,11]" valueReference="289" description="weight from hidden neuron 11 to feedback RF.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 291 --><ScalarVariable name="nn.W2[9,12]" valueReference="290" description="weight from hidden neuron 12 to feedback RF.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 292 --><ScalarVariable name="nn.W2[10,1]" valueReference="291" description="weight from hidden neuron 1 to feedback RF.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 293 --><ScalarVariable name="nn.W2[10,2]" valueReference="292" description="weight from hidden neuron 2 to feedback RF.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 294 --><ScalarVariable name="nn.W2[10,3]" valueReference="293" description="weight from hidden neuron 3 to feedback RF.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 295 --><ScalarVariable name="nn.W2[10,4]" valueReference="294" description="weight from hidden neuron 4 to feedback RF.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 296 --><ScalarVariable name="nn.W2[10,5]" valueReference="295" description="weight from hidden neuron 5 to feedback RF.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 297 --><ScalarVariable name="nn.W2[10,6]" valueReference="296" description="weight from hidden neuron 6 to feedback RF.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 298 --><ScalarVariable name="nn.W2[10,7]" valueReference="297" description="weight from hidden neuron 7 to feedback RF.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 299 --><ScalarVariable name="nn.W2[10,8]" valueReference="298" description="weight from hidden neuron 8 to feedback RF.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 300 --><ScalarVariable name="nn.W2[10,9]" valueReference="299" description="weight from hidden neuron 9 to feedback RF.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 301 --><ScalarVariable name="nn.W2[10,10]" valueReference="300" description="weight from hidden neuron 10 to feedback RF.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 302 --><ScalarVariable name="nn.W2[10,11]" valueReference="301" description="weight from hidden neuron 11 to feedback RF.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 303 --><ScalarVariable name="nn.W2[10,12]" valueReference="302" description="weight from hidden neuron 12 to feedback RF.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 304 --><ScalarVariable name="nn.W2[11,1]" valueReference="303" description="weight from hidden neuron 1 to feedback RF.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 305 --><ScalarVariable name="nn.W2[11,2]" valueReference="304" description="weight from hidden neuron 2 to feedback RF.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 306 --><ScalarVariable name="nn.W2[11,3]" valueReference="305" description="weight from hidden neuron 3 to feedback RF.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 307 --><ScalarVariable name="nn.W2[11,4]" valueReference="306" description="weight from hidden neuron 4 to feedback RF.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 308 --><ScalarVariable name="nn.W2[11,5]" valueReference="307" description="weight from hidden neuron 5 to feedback RF.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 309 --><ScalarVariable name="nn.W2[11,6]" valueReference="308" description="weight from hidden neuron 6 to feedback RF.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 310 --><ScalarVariable name="nn.W2[11,7]" valueReference="309" description="weight from hidden neuron 7 to feedback RF.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 311 --><ScalarVariable name="nn.W2[11,8]" valueReference="310" description="weight from hidden neuron 8 to feedback RF.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 312 --><ScalarVariable name="nn.W2[11,9]" valueReference="311" description="weight from hidden neuron 9 to feedback RF.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 313 --><ScalarVariable name="nn.W2[11,10]" valueReference="312" description="weight from hidden neuron 10 to feedback RF.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 314 --><ScalarVariable name="nn.W2[11,11]" valueReference="313" description="weight from hidden neuron 11 to feedback RF.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 315 --><ScalarVariable name="nn.W2[11,12]" valueReference="314" description="weight from hidden neuron 12 to feedback RF.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 316 --><ScalarVariable name="nn.W2[12,1]" valueReference="315" description="weight from hidden neuron 1 to feedback RF.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 317 --><ScalarVariable name="nn.W2[12,2]" valueReference="316" description="weight from hidden neuron 2 to feedback RF.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 318 --><ScalarVariable name="nn.W2[12,3]" valueReference="317" description="weight from hidden neuron 3 to feedback RF.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 319 --><ScalarVariable name="nn.W2[12,4]" valueReference="318" description="weight from hidden neuron 4 to feedback RF.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 320 --><ScalarVariable name="nn.W2[12,5]" valueReference="319" description="weight from hidden neuron 5 to feedback RF.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 321 --><ScalarVariable name="nn.W2[12,6]" valueReference="320" description="weight from hidden neuron 6 to feedback RF.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 322 --><ScalarVariable name="nn.W2[12,7]" valueReference="321" description="weight from hidden neuron 7 to feedback RF.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 323 --><ScalarVariable name="nn.W2[12,8]" valueReference="322" description="weight from hidden neuron 8 to feedback RF.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 324 --><ScalarVariable name="nn.W2[12,9]" valueReference="323" description="weight from hidden neuron 9 to feedback RF.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 325 --><ScalarVariable name="nn.W2[12,10]" valueReference="324" description="weight from hidden neuron 10 to feedback RF.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 326 --><ScalarVariable name="nn.W2[12,11]" valueReference="325" description="weight from hidden neuron 11 to feedback RF.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 327 --><ScalarVariable name="nn.W2[12,12]" valueReference="326" description="weight from hidden neuron 12 to feedback RF.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 328 --><ScalarVariable name="nn.W2[13,1]" valueReference="327" description="weight from hidden neuron 1 to feedback RF.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 329 --><ScalarVariable name="nn.W2[13,2]" valueReference="328" description="weight from hidden neuron 2 to feedback RF.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 330 --><ScalarVariable name="nn.W2[13,3]" valueReference="329" description="weight from hidden neuron 3 to feedback RF.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 331 --><ScalarVariable name="nn.W2[13,4]" valueReference="330" description="weight from hidden neuron 4 to feedback RF.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 332 --><ScalarVariable name="nn.W2[13,5]" valueReference="331" description="weight from hidden neuron 5 to feedback RF.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 333 --><ScalarVariable name="nn.W2[13,6]" valueReference="332" description="weight from hidden neuron 6 to feedback RF.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 334 --><ScalarVariable name="nn.W2[13,7]" valueReference="333" description="weight from hidden neuron 7 to feedback RF.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 335 --><ScalarVariable name="nn.W2[13,8]" valueReference="334" description="weight from hidden neuron 8 to feedback RF.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 336 --><ScalarVariable name="nn.W2[13,9]" valueReference="335" description="weight from hidden neuron 9 to feedback RF.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 337 --><ScalarVariable name="nn.W2[13,10]" valueReference="336" description="weight from hidden neuron 10 to feedback RF.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 338 --><ScalarVariable name="nn.W2[13,11]" valueReference="337" description="weight from hidden neuron 11 to feedback RF.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 339 --><ScalarVariable name="nn.W2[13,12]" valueReference="338" description="weight from hidden neuron 12 to feedback RF.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 340 --><ScalarVariable name="nn.W2[14,1]" valueReference="339" description="weight from hidden neuron 1 to feedback RF.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 341 --><ScalarVariable name="nn.W2[14,2]" valueReference="340" description="weight from hidden neuron 2 to feedback RF.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 342 --><ScalarVariable name="nn.W2[14,3]" valueReference="341" description="weight from hidden neuron 3 to feedback RF.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 343 --><ScalarVariable name="nn.W2[14,4]" valueReference="342" description="weight from hidden neuron 4 to feedback RF.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 344 --><ScalarVariable name="nn.W2[14,5]" valueReference="343" description="weight from hidden neuron 5 to feedback RF.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 345 --><ScalarVariable name="nn.W2[14,6]" valueReference="344" description="weight from hidden neuron 6 to feedback RF.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 346 --><ScalarVariable name="nn.W2[14,7]" valueReference="345" description="weight from hidden neuron 7 to feedback RF.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 347 --><ScalarVariable name="nn.W2[14,8]" valueReference="346" description="weight from hidden neuron 8 to feedback RF.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 348 --><ScalarVariable name="nn.W2[14,9]" valueReference="347" description="weight from hidden neuron 9 to feedback RF.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 349 --><ScalarVariable name="nn.W2[14,10]" valueReference="348" description="weight from hidden neuron 10 to feedback RF.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 350 --><ScalarVariable name="nn.W2[14,11]" valueReference="349" description="weight from hidden neuron 11 to feedback RF.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 351 --><ScalarVariable name="nn.W2[14,12]" valueReference="350" description="weight from hidden neuron 12 to feedback RF.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 352 --><ScalarVariable name="nn.W2[15,1]" valueReference="351" description="weight from hidden neuron 1 to feedback LH.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 353 --><ScalarVariable name="nn.W2[15,2]" valueReference="352" description="weight from hidden neuron 2 to feedback LH.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 354 --><ScalarVariable name="nn.W2[15,3]" valueReference="353" description="weight from hidden neuron 3 to feedback LH.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 355 --><ScalarVariable name="nn.W2[15,4]" valueReference="354" description="weight from hidden neuron 4 to feedback LH.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 356 --><ScalarVariable name="nn.W2[15,5]" valueReference="355" description="weight from hidden neuron 5 to feedback LH.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 357 --><ScalarVariable name="nn.W2[15,6]" valueReference="356" description="weight from hidden neuron 6 to feedback LH.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 358 --><ScalarVariable name="nn.W2[15,7]" valueReference="357" description="weight from hidden neuron 7 to feedback LH.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 359 --><ScalarVariable name="nn.W2[15,8]" valueReference="358" description="weight from hidden neuron 8 to feedback LH.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 360 --><ScalarVariable name="nn.W2[15,9]" valueReference="359" description="weight from hidden neuron 9 to feedback LH.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 361 --><ScalarVariable name="nn.W2[15,10]" valueReference="360" description="weight from hidden neuron 10 to feedback LH.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 362 --><ScalarVariable name="nn.W2[15,11]" valueReference="361" description="weight from hidden neuron 11 to feedback LH.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 363 --><ScalarVariable name="nn.W2[15,12]" valueReference="362" description="weight from hidden neuron 12 to feedback LH.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 364 --><ScalarVariable name="nn.W2[16,1]" valueReference="363" description="weight from hidden neuron 1 to feedback LH.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 365 --><ScalarVariable name="nn.W2[16,2]" valueReference="364" description="weight from hidden neuron 2 to feedback LH.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 366 --><ScalarVariable name="nn.W2[16,3]" valueReference="365" description="weight from hidden neuron 3 to feedback LH.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 367 --><ScalarVariable name="nn.W2[16,4]" valueReference="366" description="weight from hidden neuron 4 to feedback LH.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 368 --><ScalarVariable name="nn.W2[16,5]" valueReference="367" description="weight from hidden neuron 5 to feedback LH.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 369 --><ScalarVariable name="nn.W2[16,6]" valueReference="368" description="weight from hidden neuron 6 to feedback LH.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 370 --><ScalarVariable name="nn.W2[16,7]" valueReference="369" description="weight from hidden neuron 7 to feedback LH.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 371 --><ScalarVariable name="nn.W2[16,8]" valueReference="370" description="weight from hidden neuron 8 to feedback LH.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 372 --><ScalarVariable name="nn.W2[16,9]" valueReference="371" description="weight from hidden neuron 9 to feedback LH.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 373 --><ScalarVariable name="nn.W2[16,10]" valueReference="372" description="weight from hidden neuron 10 to feedback LH.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 374 --><ScalarVariable name="nn.W2[16,11]" valueReference="373" description="weight from hidden neuron 11 to feedback LH.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 375 --><ScalarVariable name="nn.W2[16,12]" valueReference="374" description="weight from hidden neuron 12 to feedback LH.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 376 --><ScalarVariable name="nn.W2[17,1]" valueReference="375" description="weight from hidden neuron 1 to feedback LH.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 377 --><ScalarVariable name="nn.W2[17,2]" valueReference="376" description="weight from hidden neuron 2 to feedback LH.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 378 --><ScalarVariable name="nn.W2[17,3]" valueReference="377" description="weight from hidden neuron 3 to feedback LH.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 379 --><ScalarVariable name="nn.W2[17,4]" valueReference="378" description="weight from hidden neuron 4 to feedback LH.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 380 --><ScalarVariable name="nn.W2[17,5]" valueReference="379" description="weight from hidden neuron 5 to feedback LH.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 381 --><ScalarVariable name="nn.W2[17,6]" valueReference="380" description="weight from hidden neuron 6 to feedback LH.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 382 --><ScalarVariable name="nn.W2[17,7]" valueReference="381" description="weight from hidden neuron 7 to feedback LH.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 383 --><ScalarVariable name="nn.W2[17,8]" valueReference="382" description="weight from hidden neuron 8 to feedback LH.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 384 --><ScalarVariable name="nn.W2[17,9]" valueReference="383" description="weight from hidden neuron 9 to feedback LH.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 385 --><ScalarVariable name="nn.W2[17,10]" valueReference="384" description="weight from hidden neuron 10 to feedback LH.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 386 --><ScalarVariable name="nn.W2[17,11]" valueReference="385" description="weight from hidden neuron 11 to feedback LH.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 387 --><ScalarVariable name="nn.W2[17,12]" valueReference="386" description="weight from hidden neuron 12 to feedback LH.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 388 --><ScalarVariable name="nn.W2[18,1]" valueReference="387" description="weight from hidden neuron 1 to feedback LH.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 389 --><ScalarVariable name="nn.W2[18,2]" valueReference="388" description="weight from hidden neuron 2 to feedback LH.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 390 --><ScalarVariable name="nn.W2[18,3]" valueReference="389" description="weight from hidden neuron 3 to feedback LH.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 391 --><ScalarVariable name="nn.W2[18,4]" valueReference="390" description="weight from hidden neuron 4 to feedback LH.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 392 --><ScalarVariable name="nn.W2[18,5]" valueReference="391" description="weight from hidden neuron 5 to feedback LH.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 393 --><ScalarVariable name="nn.W2[18,6]" valueReference="392" description="weight from hidden neuron 6 to feedback LH.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 394 --><ScalarVariable name="nn.W2[18,7]" valueReference="393" description="weight from hidden neuron 7 to feedback LH.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 395 --><ScalarVariable name="nn.W2[18,8]" valueReference="394" description="weight from hidden neuron 8 to feedback LH.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 396 --><ScalarVariable name="nn.W2[18,9]" valueReference="395" description="weight from hidden neuron 9 to feedback LH.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 397 --><ScalarVariable name="nn.W2[18,10]" valueReference="396" description="weight from hidden neuron 10 to feedback LH.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 398 --><ScalarVariable name="nn.W2[18,11]" valueReference="397" description="weight from hidden neuron 11 to feedback LH.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 399 --><ScalarVariable name="nn.W2[18,12]" valueReference="398" description="weight from hidden neuron 12 to feedback LH.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 400 --><ScalarVariable name="nn.W2[19,1]" valueReference="399" description="weight from hidden neuron 1 to feedback LH.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 401 --><ScalarVariable name="nn.W2[19,2]" valueReference="400" description="weight from hidden neuron 2 to feedback LH.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 402 --><ScalarVariable name="nn.W2[19,3]" valueReference="401" description="weight from hidden neuron 3 to feedback LH.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 403 --><ScalarVariable name="nn.W2[19,4]" valueReference="402" description="weight from hidden neuron 4 to feedback LH.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 404 --><ScalarVariable name="nn.W2[19,5]" valueReference="403" description="weight from hidden neuron 5 to feedback LH.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 405 --><ScalarVariable name="nn.W2[19,6]" valueReference="404" description="weight from hidden neuron 6 to feedback LH.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 406 --><ScalarVariable name="nn.W2[19,7]" valueReference="405" description="weight from hidden neuron 7 to feedback LH.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 407 --><ScalarVariable name="nn.W2[19,8]" valueReference="406" description="weight from hidden neuron 8 to feedback LH.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 408 --><ScalarVariable name="nn.W2[19,9]" valueReference="407" description="weight from hidden neuron 9 to feedback LH.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 409 --><ScalarVariable name="nn.W2[19,10]" valueReference="408" description="weight from hidden neuron 10 to feedback LH.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 410 --><ScalarVariable name="nn.W2[19,11]" valueReference="409" description="weight from hidden neuron 11 to feedback LH.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 411 --><ScalarVariable name="nn.W2[19,12]" valueReference="410" description="weight from hidden neuron 12 to feedback LH.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 412 --><ScalarVariable name="nn.W2[20,1]" valueReference="411" description="weight from hidden neuron 1 to feedback LH.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 413 --><ScalarVariable name="nn.W2[20,2]" valueReference="412" description="weight from hidden neuron 2 to feedback LH.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 414 --><ScalarVariable name="nn.W2[20,3]" valueReference="413" description="weight from hidden neuron 3 to feedback LH.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 415 --><ScalarVariable name="nn.W2[20,4]" valueReference="414" description="weight from hidden neuron 4 to feedback LH.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 416 --><ScalarVariable name="nn.W2[20,5]" valueReference="415" description="weight from hidden neuron 5 to feedback LH.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 417 --><ScalarVariable name="nn.W2[20,6]" valueReference="416" description="weight from hidden neuron 6 to feedback LH.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 418 --><ScalarVariable name="nn.W2[20,7]" valueReference="417" description="weight from hidden neuron 7 to feedback LH.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 419 --><ScalarVariable name="nn.W2[20,8]" valueReference="418" description="weight from hidden neuron 8 to feedback LH.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 420 --><ScalarVariable name="nn.W2[20,9]" valueReference="419" description="weight from hidden neuron 9 to feedback LH.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 421 --><ScalarVariable name="nn.W2[20,10]" valueReference="420" description="weight from hidden neuron 10 to feedback LH.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 422 --><ScalarVariable name="nn.W2[20,11]" valueReference="421" description="weight from hidden neuron 11 to feedback LH.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 423 --><ScalarVariable name="nn.W2[20,12]" valueReference="422" description="weight from hidden neuron 12 to feedback LH.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 424 --><ScalarVariable name="nn.W2[21,1]" valueReference="423" description="weight from hidden neuron 1 to feedback LH.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 425 --><ScalarVariable name="nn.W2[21,2]" valueReference="424" description="weight from hidden neuron 2 to feedback LH.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 426 --><ScalarVariable name="nn.W2[21,3]" valueReference="425" description="weight from hidden neuron 3 to feedback LH.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 427 --><ScalarVariable name="nn.W2[21,4]" valueReference="426" description="weight from hidden neuron 4 to feedback LH.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 428 --><ScalarVariable name="nn.W2[21,5]" valueReference="427" description="weight from hidden neuron 5 to feedback LH.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 429 --><ScalarVariable name="nn.W2[21,6]" valueReference="428" description="weight from hidden neuron 6 to feedback LH.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 430 --><ScalarVariable name="nn.W2[21,7]" valueReference="429" description="weight from hidden neuron 7 to feedback LH.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 431 --><ScalarVariable name="nn.W2[21,8]" valueReference="430" description="weight from hidden neuron 8 to feedback LH.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 432 --><ScalarVariable name="nn.W2[21,9]" valueReference="431" description="weight from hidden neuron 9 to feedback LH.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 433 --><ScalarVariable name="nn.W2[21,10]" valueReference="432" description="weight from hidden neuron 10 to feedback LH.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 434 --><ScalarVariable name="nn.W2[21,11]" valueReference="433" description="weight from hidden neuron 11 to feedback LH.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 435 --><ScalarVariable name="nn.W2[21,12]" valueReference="434" description="weight from hidden neuron 12 to feedback LH.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 436 --><ScalarVariable name="nn.W2[22,1]" valueReference="435" description="weight from hidden neuron 1 to feedback RH.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 437 --><ScalarVariable name="nn.W2[22,2]" valueReference="436" description="weight from hidden neuron 2 to feedback RH.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 438 --><ScalarVariable name="nn.W2[22,3]" valueReference="437" description="weight from hidden neuron 3 to feedback RH.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 439 --><ScalarVariable name="nn.W2[22,4]" valueReference="438" description="weight from hidden neuron 4 to feedback RH.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 440 --><ScalarVariable name="nn.W2[22,5]" valueReference="439" description="weight from hidden neuron 5 to feedback RH.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 441 --><ScalarVariable name="nn.W2[22,6]" valueReference="440" description="weight from hidden neuron 6 to feedback RH.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 442 --><ScalarVariable name="nn.W2[22,7]" valueReference="441" description="weight from hidden neuron 7 to feedback RH.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 443 --><ScalarVariable name="nn.W2[22,8]" valueReference="442" description="weight from hidden neuron 8 to feedback RH.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 444 --><ScalarVariable name="nn.W2[22,9]" valueReference="443" description="weight from hidden neuron 9 to feedback RH.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 445 --><ScalarVariable name="nn.W2[22,10]" valueReference="444" description="weight from hidden neuron 10 to feedback RH.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 446 --><ScalarVariable name="nn.W2[22,11]" valueReference="445" description="weight from hidden neuron 11 to feedback RH.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 447 --><ScalarVariable name="nn.W2[22,12]" valueReference="446" description="weight from hidden neuron 12 to feedback RH.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 448 --><ScalarVariable name="nn.W2[23,1]" valueReference="447" description="weight from hidden neuron 1 to feedback RH.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 449 --><ScalarVariable name="nn.W2[23,2]" valueReference="448" description="weight from hidden neuron 2 to feedback RH.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 450 --><ScalarVariable name="nn.W2[23,3]" valueReference="449" description="weight from hidden neuron 3 to feedback RH.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 451 --><ScalarVariable name="nn.W2[23,4]" valueReference="450" description="weight from hidden neuron 4 to feedback RH.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 452 --><ScalarVariable name="nn.W2[23,5]" valueReference="451" description="weight from hidden neuron 5 to feedback RH.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 453 --><ScalarVariable name="nn.W2[23,6]" valueReference="452" description="weight from hidden neuron 6 to feedback RH.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 454 --><ScalarVariable name="nn.W2[23,7]" valueReference="453" description="weight from hidden neuron 7 to feedback RH.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 455 --><ScalarVariable name="nn.W2[23,8]" valueReference="454" description="weight from hidden neuron 8 to feedback RH.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 456 --><ScalarVariable name="nn.W2[23,9]" valueReference="455" description="weight from hidden neuron 9 to feedback RH.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 457 --><ScalarVariable name="nn.W2[23,10]" valueReference="456" description="weight from hidden neuron 10 to feedback RH.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 458 --><ScalarVariable name="nn.W2[23,11]" valueReference="457" description="weight from hidden neuron 11 to feedback RH.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 459 --><ScalarVariable name="nn.W2[23,12]" valueReference="458" description="weight from hidden neuron 12 to feedback RH.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 460 --><ScalarVariable name="nn.W2[24,1]" valueReference="459" description="weight from hidden neuron 1 to feedback RH.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 461 --><ScalarVariable name="nn.W2[24,2]" valueReference="460" description="weight from hidden neuron 2 to feedback RH.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 462 --><ScalarVariable name="nn.W2[24,3]" valueReference="461" description="weight from hidden neuron 3 to feedback RH.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 463 --><ScalarVariable name="nn.W2[24,4]" valueReference="462" description="weight from hidden neuron 4 to feedback RH.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 464 --><ScalarVariable name="nn.W2[24,5]" valueReference="463" description="weight from hidden neuron 5 to feedback RH.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 465 --><ScalarVariable name="nn.W2[24,6]" valueReference="464" description="weight from hidden neuron 6 to feedback RH.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 466 --><ScalarVariable name="nn.W2[24,7]" valueReference="465" description="weight from hidden neuron 7 to feedback RH.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 467 --><ScalarVariable name="nn.W2[24,8]" valueReference="466" description="weight from hidden neuron 8 to feedback RH.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 468 --><ScalarVariable name="nn.W2[24,9]" valueReference="467" description="weight from hidden neuron 9 to feedback RH.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 469 --><ScalarVariable name="nn.W2[24,10]" valueReference="468" description="weight from hidden neuron 10 to feedback RH.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 470 --><ScalarVariable name="nn.W2[24,11]" valueReference="469" description="weight from hidden neuron 11 to feedback RH.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 471 --><ScalarVariable name="nn.W2[24,12]" valueReference="470" description="weight from hidden neuron 12 to feedback RH.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 472 --><ScalarVariable name="nn.W2[25,1]" valueReference="471" description="weight from hidden neuron 1 to feedback RH.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 473 --><ScalarVariable name="nn.W2[25,2]" valueReference="472" description="weight from hidden neuron 2 to feedback RH.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 474 --><ScalarVariable name="nn.W2[25,3]" valueReference="473" description="weight from hidden neuron 3 to feedback RH.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 475 --><ScalarVariable name="nn.W2[25,4]" valueReference="474" description="weight from hidden neuron 4 to feedback RH.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 476 --><ScalarVariable name="nn.W2[25,5]" valueReference="475" description="weight from hidden neuron 5 to feedback RH.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 477 --><ScalarVariable name="nn.W2[25,6]" valueReference="476" description="weight from hidden neuron 6 to feedback RH.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 478 --><ScalarVariable name="nn.W2[25,7]" valueReference="477" description="weight from hidden neuron 7 to feedback RH.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 479 --><ScalarVariable name="nn.W2[25,8]" valueReference="478" description="weight from hidden neuron 8 to feedback RH.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 480 --><ScalarVariable name="nn.W2[25,9]" valueReference="479" description="weight from hidden neuron 9 to feedback RH.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 481 --><ScalarVariable name="nn.W2[25,10]" valueReference="480" description="weight from hidden neuron 10 to feedback RH.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 482 --><ScalarVariable name="nn.W2[25,11]" valueReference="481" description="weight from hidden neuron 11 to feedback RH.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 483 --><ScalarVariable name="nn.W2[25,12]" valueReference="482" description="weight from hidden neuron 12 to feedback RH.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 484 --><ScalarVariable name="nn.W2[26,1]" valueReference="483" description="weight from hidden neuron 1 to feedback RH.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 485 --><ScalarVariable name="nn.W2[26,2]" valueReference="484" description="weight from hidden neuron 2 to feedback RH.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 486 --><ScalarVariable name="nn.W2[26,3]" valueReference="485" description="weight from hidden neuron 3 to feedback RH.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 487 --><ScalarVariable name="nn.W2[26,4]" valueReference="486" description="weight from hidden neuron 4 to feedback RH.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 488 --><ScalarVariable name="nn.W2[26,5]" valueReference="487" description="weight from hidden neuron 5 to feedback RH.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 489 --><ScalarVariable name="nn.W2[26,6]" valueReference="488" description="weight from hidden neuron 6 to feedback RH.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 490 --><ScalarVariable name="nn.W2[26,7]" valueReference="489" description="weight from hidden neuron 7 to feedback RH.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 491 --><ScalarVariable name="nn.W2[26,8]" valueReference="490" description="weight from hidden neuron 8 to feedback RH.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 492 --><ScalarVariable name="nn.W2[26,9]" valueReference="491" description="weight from hidden neuron 9 to feedback RH.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 493 --><ScalarVariable name="nn.W2[26,10]" valueReference="492" description="weight from hidden neuron 10 to feedback RH.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 494 --><ScalarVariable name="nn.W2[26,11]" valueReference="493" description="weight from hidden neuron 11 to feedback RH.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 495 --><ScalarVariable name="nn.W2[26,12]" valueReference="494" description="weight from hidden neuron 12 to feedback RH.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 496 --><ScalarVariable name="nn.W2[27,1]" valueReference="495" description="weight from hidden neuron 1 to feedback RH.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 497 --><ScalarVariable name="nn.W2[27,2]" valueReference="496" description="weight from hidden neuron 2 to feedback RH.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 498 --><ScalarVariable name="nn.W2[27,3]" valueReference="497" description="weight from hidden neuron 3 to feedback RH.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 499 --><ScalarVariable name="nn.W2[27,4]" valueReference="498" description="weight from hidden neuron 4 to feedback RH.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 500 --><ScalarVariable name="nn.W2[27,5]" valueReference="499" description="weight from hidden neuron 5 to feedback RH.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 501 --><ScalarVariable name="nn.W2[27,6]" valueReference="500" description="weight from hidden neuron 6 to feedback RH.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 502 --><ScalarVariable name="nn.W2[27,7]" valueReference="501" description="weight from hidden neuron 7 to feedback RH.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 503 --><ScalarVariable name="nn.W2[27,8]" valueReference="502" description="weight from hidden neuron 8 to feedback RH.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 504 --><ScalarVariable name="nn.W2[27,9]" valueReference="503" description="weight from hidden neuron 9 to feedback RH.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 505 --><ScalarVariable name="nn.W2[27,10]" valueReference="504" description="weight from hidden neuron 10 to feedback RH.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 506 --><ScalarVariable name="nn.W2[27,11]" valueReference="505" description="weight from hidden neuron 11 to feedback RH.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 507 --><ScalarVariable name="nn.W2[27,12]" valueReference="506" description="weight from hidden neuron 12 to feedback RH.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 508 --><ScalarVariable name="nn.W2[28,1]" valueReference="507" description="weight from hidden neuron 1 to feedback RH.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 509 --><ScalarVariable name="nn.W2[28,2]" valueReference="508" description="weight from hidden neuron 2 to feedback RH.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 510 --><ScalarVariable name="nn.W2[28,3]" valueReference="509" description="weight from hidden neuron 3 to feedback RH.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 511 --><ScalarVariable name="nn.W2[28,4]" valueReference="510" description="weight from hidden neuron 4 to feedback RH.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 512 --><ScalarVariable name="nn.W2[28,5]" valueReference="511" description="weight from hidden neuron 5 to feedback RH.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 513 --><ScalarVariable name="nn.W2[28,6]" valueReference="512" description="weight from hidden neuron 6 to feedback RH.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 514 --><ScalarVariable name="nn.W2[28,7]" valueReference="513" description="weight from hidden neuron 7 to feedback RH.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 515 --><ScalarVariable name="nn.W2[28,8]" valueReference="514" description="weight from hidden neuron 8 to feedback RH.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 516 --><ScalarVariable name="nn.W2[28,9]" valueReference="515" description="weight from hidden neuron 9 to feedback RH.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 517 --><ScalarVariable name="nn.W2[28,10]" valueReference="516" description="weight from hidden neuron 10 to feedback RH.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 518 --><ScalarVariable name="nn.W2[28,11]" valueReference="517" description="weight from hidden neuron 11 to feedback RH.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 519 --><ScalarVariable name="nn.W2[28,12]" valueReference="518" description="weight from hidden neuron 12 to feedback RH.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1" dependencies=""/>
      <Unknown index="2" dependencies=""/>
      <Unknown index="3" dependencies=""/>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="1"/>
      <Unknown index="2"/>
      <Unknown index="3"/>
      <Unknown index="4"/>
      <Unknown index="5"/>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
