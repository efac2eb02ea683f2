<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="CpgFeedbackController" guid="{2010cd2f-d4a0-4009-49af-86cc9368d905}" description="CPG with neural-network sensory feedback for the Oncilla quadruped (Learning Robot Gait Stability using Neural Networks as Sensory Feedback Function for Central Pattern Generators)" version="0.1.0" generationTool="cpg-feedback fmu package 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="CpgFeedbackController" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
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
    <!-- index 28 --><ScalarVariable name="LF.contact" valueReference="27" description="LF foot touches the ground" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 29 --><ScalarVariable name="RF.contact" valueReference="28" description="RF foot touches the ground" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 30 --><ScalarVariable name="LH.contact" valueReference="29" description="LH foot touches the ground" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 31 --><ScalarVariable name="RH.contact" valueReference="30" description="RH foot touches the ground" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 32 --><ScalarVariable name="LF.force" valueReference="31" description="LF foot vertical ground reaction (the network sees it divided by nn.body_weight)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 33 --><ScalarVariable name="RF.force" valueReference="32" description="RF foot vertical ground reaction (the network sees it divided by nn.body_weight)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 34 --><ScalarVariable name="LH.force" valueReference="33" description="LH foot vertical ground reaction (the network sees it divided by nn.body_weight)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 35 --><ScalarVariable name="RH.force" valueReference="34" description="RH foot vertical ground reaction (the network sees it divided by nn.body_weight)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 36 --><ScalarVariable name="feedback_on" valueReference="35" description="sensory feedback switch: false runs the open-loop CPG" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 37 --><ScalarVariable name="gait.pattern" valueReference="36" description="inter-limb pattern: 0 trot, 1 pace, 2 bound, 3 walk, 4 pronk" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="4" start="0"/>
    </ScalarVariable>
    <!-- index 38 --><ScalarVariable name="nn.use_gyro" valueReference="37" description="the gyro inputs feed the network" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 39 --><ScalarVariable name="nn.use_flow" valueReference="38" description="the optical flow inputs feed the network" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 40 --><ScalarVariable name="nn.use_contacts" valueReference="39" description="the foot contact and foot force inputs feed the network" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 41 --><ScalarVariable name="nn.use_phase" valueReference="40" description="the CPG's hip phases (sin, cos of each) feed the network" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 42 --><ScalarVariable name="reflex.on" valueReference="41" description="the hand-designed reflexes (reflex.*; gyro and contact inputs) replace the network" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 43 --><ScalarVariable name="gait.frequency_hz" valueReference="42" description="oscillation frequency (Eq. 2: omega = 2 pi f)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="2.5"/>
    </ScalarVariable>
    <!-- index 44 --><ScalarVariable name="gait.duty" valueReference="43" description="virtual duty factor d of the phase filter (Eq. 3), fraction of the cycle in stance" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.6"/>
    </ScalarVariable>
    <!-- index 45 --><ScalarVariable name="gait.hip_amplitude" valueReference="44" description="hip amplitude, mu_h = amplitude^2 (Eq. 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.2617993877991494"/>
    </ScalarVariable>
    <!-- index 46 --><ScalarVariable name="gait.knee_stance_amplitude" valueReference="45" description="knee stance peak amplitude (unitless flexion), mu_k1 = amplitude^2 (Eq. 4)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.05"/>
    </ScalarVariable>
    <!-- index 47 --><ScalarVariable name="gait.knee_swing_amplitude" valueReference="46" description="knee swing peak amplitude (unitless flexion), mu_k2 = amplitude^2 (Eq. 5)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.5"/>
    </ScalarVariable>
    <!-- index 48 --><ScalarVariable name="gait.hip_offset[1]" valueReference="47" description="hip offset o_h of LF (positive = protraction)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 49 --><ScalarVariable name="gait.hip_offset[2]" valueReference="48" description="hip offset o_h of RF (positive = protraction)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 50 --><ScalarVariable name="gait.hip_offset[3]" valueReference="49" description="hip offset o_h of LH (positive = protraction)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 51 --><ScalarVariable name="gait.hip_offset[4]" valueReference="50" description="hip offset o_h of RH (positive = protraction)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 52 --><ScalarVariable name="gait.knee_offset[1]" valueReference="51" description="knee offset o_k of LF (unitless flexion)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 53 --><ScalarVariable name="gait.knee_offset[2]" valueReference="52" description="knee offset o_k of RF (unitless flexion)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 54 --><ScalarVariable name="gait.knee_offset[3]" valueReference="53" description="knee offset o_k of LH (unitless flexion)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 55 --><ScalarVariable name="gait.knee_offset[4]" valueReference="54" description="knee offset o_k of RH (unitless flexion)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 56 --><ScalarVariable name="gait.psi_hk" valueReference="55" description="phase shift between hip and knee: phi_k = phi_L + psi_hk" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="-1"/>
    </ScalarVariable>
    <!-- index 57 --><ScalarVariable name="gains.gamma" valueReference="56" description="convergence gain gamma of the oscillator radii (Eq. 1, 11)" causality="parameter" variability="fixed" initial="exact">
      <Real start="100"/>
    </ScalarVariable>
    <!-- index 58 --><ScalarVariable name="gains.coupling" valueReference="57" description="phase coupling strength w_ij between hips (Eq. 10, 12)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="5"/>
    </ScalarVariable>
    <!-- index 59 --><ScalarVariable name="gains.kappa_r" valueReference="58" description="scale kappa_r of the radius feedback (Eq. 11, 14, 15, 17)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.05"/>
    </ScalarVariable>
    <!-- index 60 --><ScalarVariable name="gains.kappa_phi" valueReference="59" description="scale kappa_phi of the phase feedback (Eq. 12)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="1.5"/>
    </ScalarVariable>
    <!-- index 61 --><ScalarVariable name="gains.kappa_o" valueReference="60" description="scale kappa_o of the offset feedback (Eq. 13, 16, 18)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="0.5"/>
    </ScalarVariable>
    <!-- index 62 --><ScalarVariable name="gains.lambda" valueReference="61" description="slope lambda of the neuron sigmoid 2/(1+exp(-lambda x))-1" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- index 63 --><ScalarVariable name="nn.body_weight" valueReference="62" description="the robot's weight: the foot forces reach the network divided by it" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="50.031"/>
    </ScalarVariable>
    <!-- index 64 --><ScalarVariable name="reflex.pitch_hip" valueReference="63" description="hip offset shift per rad of estimated pitch, all legs (posture reflex)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 65 --><ScalarVariable name="reflex.pitch_knee" valueReference="64" description="knee offset shift per rad of estimated pitch, fore legs +, hind legs - (posture reflex)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 66 --><ScalarVariable name="reflex.roll_knee" valueReference="65" description="knee offset shift per rad of estimated roll, left legs +, right legs - (posture reflex)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 67 --><ScalarVariable name="reflex.roll_abduction" valueReference="66" description="abduction offset per rad of estimated roll, left legs +, right legs - (posture reflex)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 68 --><ScalarVariable name="reflex.extension" valueReference="67" description="knee extension of a stance leg without ground contact (leg-extension reflex)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 69 --><ScalarVariable name="reflex.stumble" valueReference="68" description="swing-radius feedback of a swinging leg that touches the ground (stumbling reflex)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 70 --><ScalarVariable name="nn.W1[1,1]" valueReference="69" description="weight from input gyro_x to hidden neuron 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 71 --><ScalarVariable name="nn.W1[1,2]" valueReference="70" description="weight from input gyro_y to hidden neuron 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 72 --><ScalarVariable name="nn.W1[1,3]" valueReference="71" description="weight from input gyro_z to hidden neuron 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 73 --><ScalarVariable name="nn.W1[1,4]" valueReference="72" description="weight from input flow[1].x to hidden neuron 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 74 --><ScalarVariable name="nn.W1[1,5]" valueReference="73" description="weight from input flow[1].y to hidden neuron 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 75 --><ScalarVariable name="nn.W1[1,6]" valueReference="74" description="weight from input flow[2].x to hidden neuron 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 76 --><ScalarVariable name="nn.W1[1,7]" valueReference="75" description="weight from input flow[2].y to hidden neuron 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 77 --><ScalarVariable name="nn.W1[1,8]" valueReference="76" description="weight from input flow[3].x to hidden neuron 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 78 --><ScalarVariable name="nn.W1[1,9]" valueReference="77" description="weight from input flow[3].y to hidden neuron 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 79 --><ScalarVariable name="nn.W1[1,10]" valueReference="78" description="weight from input flow[4].x to hidden neuron 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 80 --><ScalarVariable name="nn.W1[1,11]" valueReference="79" description="weight from input flow[4].y to hidden neuron 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 81 --><ScalarVariable name="nn.W1[1,12]" valueReference="80" description="weight from input LF.contact to hidden neuron 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 82 --><ScalarVariable name="nn.W1[1,13]" valueReference="81" description="weight from input RF.contact to hidden neuron 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 83 --><ScalarVariable name="nn.W1[1,14]" valueReference="82" description="weight from input LH.contact to hidden neuron 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 84 --><ScalarVariable name="nn.W1[1,15]" valueReference="83" description="weight from input RH.contact to hidden neuron 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 85 --><ScalarVariable name="nn.W1[1,16]" valueReference="84" description="weight from input LF.force to hidden neuron 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 86 --><ScalarVariable name="nn.W1[1,17]" valueReference="85" description="weight from input RF.force to hidden neuron 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 87 --><ScalarVariable name="nn.W1[1,18]" valueReference="86" description="weight from input LH.force to hidden neuron 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 88 --><ScalarVariable name="nn.W1[1,19]" valueReference="87" description="weight from input RH.force to hidden neuron 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 89 --><ScalarVariable name="nn.W1[1,20]" valueReference="88" description="weight from input LF.phase.sin to hidden neuron 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 90 --><ScalarVariable name="nn.W1[1,21]" valueReference="89" description="weight from input LF.phase.cos to hidden neuron 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 91 --><ScalarVariable name="nn.W1[1,22]" valueReference="90" description="weight from input RF.phase.sin to hidden neuron 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 92 --><ScalarVariable name="nn.W1[1,23]" valueReference="91" description="weight from input RF.phase.cos to hidden neuron 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 93 --><ScalarVariable name="nn.W1[1,24]" valueReference="92" description="weight from input LH.phase.sin to hidden neuron 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 94 --><ScalarVariable name="nn.W1[1,25]" valueReference="93" description="weight from input LH.phase.cos to hidden neuron 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 95 --><ScalarVariable name="nn.W1[1,26]" valueReference="94" description="weight from input RH.phase.sin to hidden neuron 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 96 --><ScalarVariable name="nn.W1[1,27]" valueReference="95" description="weight from input RH.phase.cos to hidden neuron 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 97 --><ScalarVariable name="nn.W1[2,1]" valueReference="96" description="weight from input gyro_x to hidden neuron 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 98 --><ScalarVariable name="nn.W1[2,2]" valueReference="97" description="weight from input gyro_y to hidden neuron 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 99 --><ScalarVariable name="nn.W1[2,3]" valueReference="98" description="weight from input gyro_z to hidden neuron 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 100 --><ScalarVariable name="nn.W1[2,4]" valueReference="99" description="weight from input flow[1].x to hidden neuron 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 101 --><ScalarVariable name="nn.W1[2,5]" valueReference="100" description="weight from input flow[1].y to hidden neuron 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 102 --><ScalarVariable name="nn.W1[2,6]" valueReference="101" description="weight from input flow[2].x to hidden neuron 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 103 --><ScalarVariable name="nn.W1[2,7]" valueReference="102" description="weight from input flow[2].y to hidden neuron 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 104 --><ScalarVariable name="nn.W1[2,8]" valueReference="103" description="weight from input flow[3].x to hidden neuron 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 105 --><ScalarVariable name="nn.W1[2,9]" valueReference="104" description="weight from input flow[3].y to hidden neuron 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 106 --><ScalarVariable name="nn.W1[2,10]" valueReference="105" description="weight from input flow[4].x to hidden neuron 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 107 --><ScalarVariable name="nn.W1[2,11]" valueReference="106" description="weight from input flow[4].y to hidden neuron 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 108 --><ScalarVariable name="nn.W1[2,12]" valueReference="107" description="weight from input LF.contact to hidden neuron 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 109 --><ScalarVariable name="nn.W1[2,13]" valueReference="108" description="weight from input RF.contact to hidden neuron 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 110 --><ScalarVariable name="nn.W1[2,14]" valueReference="109" description="weight from input LH.contact to hidden neuron 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 111 --><ScalarVariable name="nn.W1[2,15]" valueReference="110" description="weight from input RH.contact to hidden neuron 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 112 --><ScalarVariable name="nn.W1[2,16]" valueReference="111" description="weight from input LF.force to hidden neuron 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 113 --><ScalarVariable name="nn.W1[2,17]" valueReference="112" description="weight from input RF.force to hidden neuron 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 114 --><ScalarVariable name="nn.W1[2,18]" valueReference="113" description="weight from input LH.force to hidden neuron 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 115 --><ScalarVariable name="nn.W1[2,19]" valueReference="114" description="weight from input RH.force to hidden neuron 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 116 --><ScalarVariable name="nn.W1[2,20]" valueReference="115" description="weight from input LF.phase.sin to hidden neuron 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 117 --><ScalarVariable name="nn.W1[2,21]" valueReference="116" description="weight from input LF.phase.cos to hidden neuron 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 118 --><ScalarVariable name="nn.W1[2,22]" valueReference="117" description="weight from input RF.phase.sin to hidden neuron 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 119 --><ScalarVariable name="nn.W1[2,23]" valueReference="118" description="weight from input RF.phase.cos to hidden neuron 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 120 --><ScalarVariable name="nn.W1[2,24]" valueReference="119" description="weight from input LH.phase.sin to hidden neuron 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 121 --><ScalarVariable name="nn.W1[2,25]" valueReference="120" description="weight from input LH.phase.cos to hidden neuron 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 122 --><ScalarVariable name="nn.W1[2,26]" valueReference="121" description="weight from input RH.phase.sin to hidden neuron 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 123 --><ScalarVariable name="nn.W1[2,27]" valueReference="122" description="weight from input RH.phase.cos to hidden neuron 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 124 --><ScalarVariable name="nn.W1[3,1]" valueReference="123" description="weight from input gyro_x to hidden neuron 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 125 --><ScalarVariable name="nn.W1[3,2]" valueReference="124" description="weight from input gyro_y to hidden neuron 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 126 --><ScalarVariable name="nn.W1[3,3]" valueReference="125" description="weight from input gyro_z to hidden neuron 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 127 --><ScalarVariable name="nn.W1[3,4]" valueReference="126" description="weight from input flow[1].x to hidden neuron 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 128 --><ScalarVariable name="nn.W1[3,5]" valueReference="127" description="weight from input flow[1].y to hidden neuron 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 129 --><ScalarVariable name="nn.W1[3,6]" valueReference="128" description="weight from input flow[2].x to hidden neuron 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 130 --><ScalarVariable name="nn.W1[3,7]" valueReference="129" description="weight from input flow[2].y to hidden neuron 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 131 --><ScalarVariable name="nn.W1[3,8]" valueReference="130" description="weight from input flow[3].x to hidden neuron 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 132 --><ScalarVariable name="nn.W1[3,9]" valueReference="131" description="weight from input flow[3].y to hidden neuron 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 133 --><ScalarVariable name="nn.W1[3,10]" valueReference="132" description="weight from input flow[4].x to hidden neuron 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 134 --><ScalarVariable name="nn.W1[3,11]" valueReference="133" description="weight from input flow[4].y to hidden neuron 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 135 --><ScalarVariable name="nn.W1[3,12]" valueReference="134" description="weight from input LF.contact to hidden neuron 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 136 --><ScalarVariable name="nn.W1[3,13]" valueReference="135" description="weight from input RF.contact to hidden neuron 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 137 --><ScalarVariable name="nn.W1[3,14]" valueReference="136" description="weight from input LH.contact to hidden neuron 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 138 --><ScalarVariable name="nn.W1[3,15]" valueReference="137" description="weight from input RH.contact to hidden neuron 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 139 --><ScalarVariable name="nn.W1[3,16]" valueReference="138" description="weight from input LF.force to hidden neuron 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 140 --><ScalarVariable name="nn.W1[3,17]" valueReference="139" description="weight from input RF.force to hidden neuron 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 141 --><ScalarVariable name="nn.W1[3,18]" valueReference="140" description="weight from input LH.force to hidden neuron 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 142 --><ScalarVariable name="nn.W1[3,19]" valueReference="141" description="weight from input RH.force to hidden neuron 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 143 --><ScalarVariable name="nn.W1[3,20]" valueReference="142" description="weight from input LF.phase.sin to hidden neuron 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 144 --><ScalarVariable name="nn.W1[3,21]" valueReference="143" description="weight from input LF.phase.cos to hidden neuron 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 145 --><ScalarVariable name="nn.W1[3,22]" valueReference="144" description="weight from input RF.phase.sin to hidden neuron 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 146 --><ScalarVariable name="nn.W1[3,23]" valueReference="145" description="weight from input RF.phase.cos to hidden neuron 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 147 --><ScalarVariable name="nn.W1[3,24]" valueReference="146" description="weight from input LH.phase.sin to hidden neuron 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 148 --><ScalarVariable name="nn.W1[3,25]" valueReference="147" description="weight from input LH.phase.cos to hidden neuron 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 149 --><ScalarVariable name="nn.W1[3,26]" valueReference="148" description="weight from input RH.phase.sin to hidden neuron 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 150 --><ScalarVariable name="nn.W1[3,27]" valueReference="149" description="weight from input RH.phase.cos to hidden neuron 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 151 --><ScalarVariable name="nn.W1[4,1]" valueReference="150" description="weight from input gyro_x to hidden neuron 4" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 152 --><ScalarVariable name="nn.W1[4,2]" valueReference="151" description="weight from input gyro_y to hidden neuron 4" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 153 --><ScalarVariable name="nn.W1[4,3]" valueReference="152" description="weight from input gyro_z to hidden neuron 4" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 154 --><ScalarVariable name="nn.W1[4,4]" valueReference="153" description="weight from input flow[1].x to hidden neuron 4" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 155 --><ScalarVariable name="nn.W1[4,5]" valueReference="154" description="weight from input flow[1].y to hidden neuron 4" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 156 --><ScalarVariable name="nn.W1[4,6]" valueReference="155" description="weight from input flow[2].x to hidden neuron 4" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 157 --><ScalarVariable name="nn.W1[4,7]" valueReference="156" description="weight from input flow[2].y to hidden neuron 4" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 158 --><ScalarVariable name="nn.W1[4,8]" valueReference="157" description="weight from input flow[3].x to hidden neuron 4" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 159 --><ScalarVariable name="nn.W1[4,9]" valueReference="158" description="weight from input flow[3].y to hidden neuron 4" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 160 --><ScalarVariable name="nn.W1[4,10]" valueReference="159" description="weight from input flow[4].x to hidden neuron 4" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 161 --><ScalarVariable name="nn.W1[4,11]" valueReference="160" description="weight from input flow[4].y to hidden neuron 4" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 162 --><ScalarVariable name="nn.W1[4,12]" valueReference="161" description="weight from input LF.contact to hidden neuron 4" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 163 --><ScalarVariable name="nn.W1[4,13]" valueReference="162" description="weight from input RF.contact to hidden neuron 4" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 164 --><ScalarVariable name="nn.W1[4,14]" valueReference="163" description="weight from input LH.contact to hidden neuron 4" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 165 --><ScalarVariable name="nn.W1[4,15]" valueReference="164" description="weight from input RH.contact to hidden neuron 4" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 166 --><ScalarVariable name="nn.W1[4,16]" valueReference="165" description="weight from input LF.force to hidden neuron 4" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 167 --><ScalarVariable name="nn.W1[4,17]" valueReference="166" description="weight from input RF.force to hidden neuron 4" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 168 --><ScalarVariable name="nn.W1[4,18]" valueReference="167" description="weight from input LH.force to hidden neuron 4" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 169 --><ScalarVariable name="nn.W1[4,19]" valueReference="168" description="weight from input RH.force to hidden neuron 4" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 170 --><ScalarVariable name="nn.W1[4,20]" valueReference="169" description="weight from input LF.phase.sin to hidden neuron 4" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 171 --><ScalarVariable name="nn.W1[4,21]" valueReference="170" description="weight from input LF.phase.cos to hidden neuron 4" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 172 --><ScalarVariable name="nn.W1[4,22]" valueReference="171" description="weight from input RF.phase.sin to hidden neuron 4" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 173 --><ScalarVariable name="nn.W1[4,23]" valueReference="172" description="weight from input RF.phase.cos to hidden neuron 4" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 174 --><ScalarVariable name="nn.W1[4,24]" valueReference="173" description="weight from input LH.phase.sin to hidden neuron 4" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 175 --><ScalarVariable name="nn.W1[4,25]" valueReference="174" description="weight from input LH.phase.cos to hidden neuron 4" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 176 --><ScalarVariable name="nn.W1[4,26]" valueReference="175" description="weight from input RH.phase.sin to hidden neuron 4" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 177 --><ScalarVariable name="nn.W1[4,27]" valueReference="176" description="weight from input RH.phase.cos to hidden neuron 4" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 178 --><ScalarVariable name="nn.W1[5,1]" valueReference="177" description="weight from input gyro_x to hidden neuron 5" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 179 --><ScalarVariable name="nn.W1[5,2]" valueReference="178" description="weight from input gyro_y to hidden neuron 5" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 180 --><ScalarVariable name="nn.W1[5,3]" valueReference="179" description="weight from input gyro_z to hidden neuron 5" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 181 --><ScalarVariable name="nn.W1[5,4]" valueReference="180" description="weight from input flow[1].x to hidden neuron 5" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 182 --><ScalarVariable name="nn.W1[5,5]" valueReference="181" description="weight from input flow[1].y to hidden neuron 5" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 183 --><ScalarVariable name="nn.W1[5,6]" valueReference="182" description="weight from input flow[2].x to hidden neuron 5" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 184 --><ScalarVariable name="nn.W1[5,7]" valueReference="183" description="weight from input flow[2].y to hidden neuron 5" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 185 --><ScalarVariable name="nn.W1[5,8]" valueReference="184" description="weight from input flow[3].x to hidden neuron 5" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 186 --><ScalarVariable name="nn.W1[5,9]" valueReference="185" description="weight from input flow[3].y to hidden neuron 5" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 187 --><ScalarVariable name="nn.W1[5,10]" valueReference="186" description="weight from input flow[4].x to hidden neuron 5" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 188 --><ScalarVariable name="nn.W1[5,11]" valueReference="187" description="weight from input flow[4].y to hidden neuron 5" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 189 --><ScalarVariable name="nn.W1[5,12]" valueReference="188" description="weight from input LF.contact to hidden neuron 5" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 190 --><ScalarVariable name="nn.W1[5,13]" valueReference="189" description="weight from input RF.contact to hidden neuron 5" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 191 --><ScalarVariable name="nn.W1[5,14]" valueReference="190" description="weight from input LH.contact to hidden neuron 5" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 192 --><ScalarVariable name="nn.W1[5,15]" valueReference="191" description="weight from input RH.contact to hidden neuron 5" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 193 --><ScalarVariable name="nn.W1[5,16]" valueReference="192" description="weight from input LF.force to hidden neuron 5" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 194 --><ScalarVariable name="nn.W1[5,17]" valueReference="193" description="weight from input RF.force to hidden neuron 5" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 195 --><ScalarVariable name="nn.W1[5,18]" valueReference="194" description="weight from input LH.force to hidden neuron 5" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 196 --><ScalarVariable name="nn.W1[5,19]" valueReference="195" description="weight from input RH.force to hidden neuron 5" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 197 --><ScalarVariable name="nn.W1[5,20]" valueReference="196" description="weight from input LF.phase.sin to hidden neuron 5" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 198 --><ScalarVariable name="nn.W1[5,21]" valueReference="197" description="weight from input LF.phase.cos to hidden neuron 5" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 199 --><ScalarVariable name="nn.W1[5,22]" valueReference="198" description="weight from input RF.phase.sin to hidden neuron 5" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 200 --><ScalarVariable name="nn.W1[5,23]" valueReference="199" description="weight from input RF.phase.cos to hidden neuron 5" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 201 --><ScalarVariable name="nn.W1[5,24]" valueReference="200" description="weight from input LH.phase.sin to hidden neuron 5" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 202 --><ScalarVariable name="nn.W1[5,25]" valueReference="201" description="weight from input LH.phase.cos to hidden neuron 5" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 203 --><ScalarVariable name="nn.W1[5,26]" valueReference="202" description="weight from input RH.phase.sin to hidden neuron 5" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 204 --><ScalarVariable name="nn.W1[5,27]" valueReference="203" description="weight from input RH.phase.cos to hidden neuron 5" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 205 --><ScalarVariable name="nn.W1[6,1]" valueReference="204" description="weight from input gyro_x to hidden neuron 6" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 206 --><ScalarVariable name="nn.W1[6,2]" valueReference="205" description="weight from input gyro_y to hidden neuron 6" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 207 --><ScalarVariable name="nn.W1[6,3]" valueReference="206" description="weight from input gyro_z to hidden neuron 6" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 208 --><ScalarVariable name="nn.W1[6,4]" valueReference="207" description="weight from input flow[1].x to hidden neuron 6" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 209 --><ScalarVariable name="nn.W1[6,5]" valueReference="208" description="weight from input flow[1].y to hidden neuron 6" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 210 --><ScalarVariable name="nn.W1[6,6]" valueReference="209" description="weight from input flow[2].x to hidden neuron 6" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 211 --><ScalarVariable name="nn.W1[6,7]" valueReference="210" description="weight from input flow[2].y to hidden neuron 6" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 212 --><ScalarVariable name="nn.W1[6,8]" valueReference="211" description="weight from input flow[3].x to hidden neuron 6" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 213 --><ScalarVariable name="nn.W1[6,9]" valueReference="212" description="weight from input flow[3].y to hidden neuron 6" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 214 --><ScalarVariable name="nn.W1[6,10]" valueReference="213" description="weight from input flow[4].x to hidden neuron 6" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 215 --><ScalarVariable name="nn.W1[6,11]" valueReference="214" description="weight from input flow[4].y to hidden neuron 6" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 216 --><ScalarVariable name="nn.W1[6,12]" valueReference="215" description="weight from input LF.contact to hidden neuron 6" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 217 --><ScalarVariable name="nn.W1[6,13]" valueReference="216" description="weight from input RF.contact to hidden neuron 6" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 218 --><ScalarVariable name="nn.W1[6,14]" valueReference="217" description="weight from input LH.contact to hidden neuron 6" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 219 --><ScalarVariable name="nn.W1[6,15]" valueReference="218" description="weight from input RH.contact to hidden neuron 6" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 220 --><ScalarVariable name="nn.W1[6,16]" valueReference="219" description="weight from input LF.force to hidden neuron 6" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 221 --><ScalarVariable name="nn.W1[6,17]" valueReference="220" description="weight from input RF.force to hidden neuron 6" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 222 --><ScalarVariable name="nn.W1[6,18]" valueReference="221" description="weight from input LH.force to hidden neuron 6" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 223 --><ScalarVariable name="nn.W1[6,19]" valueReference="222" description="weight from input RH.force to hidden neuron 6" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 224 --><ScalarVariable name="nn.W1[6,20]" valueReference="223" description="weight from input LF.phase.sin to hidden neuron 6" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 225 --><ScalarVariable name="nn.W1[6,21]" valueReference="224" description="weight from input LF.phase.cos to hidden neuron 6" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 226 --><ScalarVariable name="nn.W1[6,22]" valueReference="225" description="weight from input RF.phase.sin to hidden neuron 6" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 227 --><ScalarVariable name="nn.W1[6,23]" valueReference="226" description="weight from input RF.phase.cos to hidden neuron 6" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 228 --><ScalarVariable name="nn.W1[6,24]" valueReference="227" description="weight from input LH.phase.sin to hidden neuron 6" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 229 --><ScalarVariable name="nn.W1[6,25]" valueReference="228" description="weight from input LH.phase.cos to hidden neuron 6" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 230 --><ScalarVariable name="nn.W1[6,26]" valueReference="229" description="weight from input RH.phase.sin to hidden neuron 6" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 231 --><ScalarVariable name="nn.W1[6,27]" valueReference="230" description="weight from input RH.phase.cos to hidden neuron 6" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 232 --><ScalarVariable name="nn.W1[7,1]" valueReference="231" description="weight from input gyro_x to hidden neuron 7" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 233 --><ScalarVariable name="nn.W1[7,2]" valueReference="232" description="weight from input gyro_y to hidden neuron 7" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 234 --><ScalarVariable name="nn.W1[7,3]" valueReference="233" description="weight from input gyro_z to hidden neuron 7" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 235 --><ScalarVariable name="nn.W1[7,4]" valueReference="234" description="weight from input flow[1].x to hidden neuron 7" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 236 --><ScalarVariable name="nn.W1[7,5]" valueReference="235" description="weight from input flow[1].y to hidden neuron 7" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 237 --><ScalarVariable name="nn.W1[7,6]" valueReference="236" description="weight from input flow[2].x to hidden neuron 7" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 238 --><ScalarVariable name="nn.W1[7,7]" valueReference="237" description="weight from input flow[2].y to hidden neuron 7" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 239 --><ScalarVariable name="nn.W1[7,8]" valueReference="238" description="weight from input flow[3].x to hidden neuron 7" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 240 --><ScalarVariable name="nn.W1[7,9]" valueReference="239" description="weight from input flow[3].y to hidden neuron 7" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 241 --><ScalarVariable name="nn.W1[7,10]" valueReference="240" description="weight from input flow[4].x to hidden neuron 7" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 242 --><ScalarVariable name="nn.W1[7,11]" valueReference="241" description="weight from input flow[4].y to hidden neuron 7" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 243 --><ScalarVariable name="nn.W1[7,12]" valueReference="242" description="weight from input LF.contact to hidden neuron 7" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 244 --><ScalarVariable name="nn.W1[7,13]" valueReference="243" description="weight from input RF.contact to hidden neuron 7" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 245 --><ScalarVariable name="nn.W1[7,14]" valueReference="244" description="weight from input LH.contact to hidden neuron 7" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 246 --><ScalarVariable name="nn.W1[7,15]" valueReference="245" description="weight from input RH.contact to hidden neuron 7" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 247 --><ScalarVariable name="nn.W1[7,16]" valueReference="246" description="weight from input LF.force to hidden neuron 7" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 248 --><ScalarVariable name="nn.W1[7,17]" valueReference="247" description="weight from input RF.force to hidden neuron 7" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 249 --><ScalarVariable name="nn.W1[7,18]" valueReference="248" description="weight from input LH.force to hidden neuron 7" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 250 --><ScalarVariable name="nn.W1[7,19]" valueReference="249" description="weight from input RH.force to hidden neuron 7" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 251 --><ScalarVariable name="nn.W1[7,20]" valueReference="250" description="weight from input LF.phase.sin to hidden neuron 7" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 252 --><ScalarVariable name="nn.W1[7,21]" valueReference="251" description="weight from input LF.phase.cos to hidden neuron 7" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 253 --><ScalarVariable name="nn.W1[7,22]" valueReference="252" description="weight from input RF.phase.sin to hidden neuron 7" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 254 --><ScalarVariable name="nn.W1[7,23]" valueReference="253" description="weight from input RF.phase.cos to hidden neuron 7" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 255 --><ScalarVariable name="nn.W1[7,24]" valueReference="254" description="weight from input LH.phase.sin to hidden neuron 7" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 256 --><ScalarVariable name="nn.W1[7,25]" valueReference="255" description="weight from input LH.phase.cos to hidden neuron 7" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 257 --><ScalarVariable name="nn.W1[7,26]" valueReference="256" description="weight from input RH.phase.sin to hidden neuron 7" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 258 --><ScalarVariable name="nn.W1[7,27]" valueReference="257" description="weight from input RH.phase.cos to hidden neuron 7" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 259 --><ScalarVariable name="nn.W1[8,1]" valueReference="258" description="weight from input gyro_x to hidden neuron 8" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 260 --><ScalarVariable name="nn.W1[8,2]" valueReference="259" description="weight from input gyro_y to hidden neuron 8" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 261 --><ScalarVariable name="nn.W1[8,3]" valueReference="260" description="weight from input gyro_z to hidden neuron 8" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 262 --><ScalarVariable name="nn.W1[8,4]" valueReference="261" description="weight from input flow[1].x to hidden neuron 8" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 263 --><ScalarVariable name="nn.W1[8,5]" valueReference="262" description="weight from input flow[1].y to hidden neuron 8" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 264 --><ScalarVariable name="nn.W1[8,6]" valueReference="263" description="weight from input flow[2].x to hidden neuron 8" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 265 --><ScalarVariable name="nn.W1[8,7]" valueReference="264" description="weight from input flow[2].y to hidden neuron 8" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 266 --><ScalarVariable name="nn.W1[8,8]" valueReference="265" description="weight from input flow[3].x to hidden neuron 8" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 267 --><ScalarVariable name="nn.W1[8,9]" valueReference="266" description="weight from input flow[3].y to hidden neuron 8" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 268 --><ScalarVariable name="nn.W1[8,10]" valueReference="267" description="weight from input flow[4].x to hidden neuron 8" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 269 --><ScalarVariable name="nn.W1[8,11]" valueReference="268" description="weight from input flow[4].y to hidden neuron 8" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 270 --><ScalarVariable name="nn.W1[8,12]" valueReference="269" description="weight from input LF.contact to hidden neuron 8" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 271 --><ScalarVariable name="nn.W1[8,13]" valueReference="270" description="weight from input RF.contact to hidden neuron 8" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 272 --><ScalarVariable name="nn.W1[8,14]" valueReference="271" description="weight from input LH.contact to hidden neuron 8" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 273 --><ScalarVariable name="nn.W1[8,15]" valueReference="272" description="weight from input RH.contact to hidden neuron 8" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 274 --><ScalarVariable name="nn.W1[8,16]" valueReference="273" description="weight from input LF.force to hidden neuron 8" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 275 --><ScalarVariable name="nn.W1[8,17]" valueReference="274" description="weight from input RF.force to hidden neuron 8" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 276 --><ScalarVariable name="nn.W1[8,18]" valueReference="275" description="weight from input LH.force to hidden neuron 8" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 277 --><ScalarVariable name="nn.W1[8,19]" valueReference="276" description="weight from input RH.force to hidden neuron 8" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 278 --><ScalarVariable name="nn.W1[8,20]" valueReference="277" description="weight from input LF.phase.sin to hidden neuron 8" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 279 --><ScalarVariable name="nn.W1[8,21]" valueReference="278" description="weight from input LF.phase.cos to hidden neuron 8" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 280 --><ScalarVariable name="nn.W1[8,22]" valueReference="279" description="weight from input RF.phase.sin to hidden neuron 8" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 281 --><ScalarVariable name="nn.W1[8,23]" valueReference="280" description="weight from input RF.phase.cos to hidden neuron 8" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 282 --><ScalarVariable name="nn.W1[8,24]" valueReference="281" description="weight from input LH.phase.sin to hidden neuron 8" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 283 --><ScalarVariable name="nn.W1[8,25]" valueReference="282" description="weight from input LH.phase.cos to hidden neuron 8" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 284 --><ScalarVariable name="nn.W1[8,26]" valueReference="283" description="weight from input RH.phase.sin to hidden neuron 8" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 285 --><ScalarVariable name="nn.W1[8,27]" valueReference="284" description="weight from input RH.phase.cos to hidden neuron 8" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 286 --><ScalarVariable name="nn.W1[9,1]" valueReference="285" description="weight from input gyro_x to hidden neuron 9" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 287 --><ScalarVariable name="nn.W1[9,2]" valueReference="286" description="weight from input gyro_y to hidden neuron 9" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 288 --><ScalarVariable name="nn.W1[9,3]" valueReference="287" description="weight from input gyro_z to hidden neuron 9" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 289 --><ScalarVariable name="nn.W1[9,4]" valueReference="288" description="weight from input flow[1].x to hidden neuron 9" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 290 --><ScalarVariable name="nn.W1[9,5]" valueReference="289" description="weight from input flow[1].y to hidden neuron 9" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 291 --><ScalarVariable name="nn.W1[9,6]" valueReference="290" description="weight from input flow[2].x to hidden neuron 9" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 292 --><ScalarVariable name="nn.W1[9,7]" valueReference="291" description="weight from input flow[2].y to hidden neuron 9" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 293 --><ScalarVariable name="nn.W1[9,8]" valueReference="292" description="weight from input flow[3].x to hidden neuron 9" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 294 --><ScalarVariable name="nn.W1[9,9]" valueReference="293" description="weight from input flow[3].y to hidden neuron 9" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 295 --><ScalarVariable name="nn.W1[9,10]" valueReference="294" description="weight from input flow[4].x to hidden neuron 9" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 296 --><ScalarVariable name="nn.W1[9,11]" valueReference="295" description="weight from input flow[4].y to hidden neuron 9" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 297 --><ScalarVariable name="nn.W1[9,12]" valueReference="296" description="weight from input LF.contact to hidden neuron 9" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 298 --><ScalarVariable name="nn.W1[9,13]" valueReference="297" description="weight from input RF.contact to hidden neuron 9" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 299 --><ScalarVariable name="nn.W1[9,14]" valueReference="298" description="weight from input LH.contact to hidden neuron 9" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 300 --><ScalarVariable name="nn.W1[9,15]" valueReference="299" description="weight from input RH.contact to hidden neuron 9" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 301 --><ScalarVariable name="nn.W1[9,16]" valueReference="300" description="weight from input LF.force to hidden neuron 9" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 302 --><ScalarVariable name="nn.W1[9,17]" valueReference="301" description="weight from input RF.force to hidden neuron 9" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 303 --><ScalarVariable name="nn.W1[9,18]" valueReference="302" description="weight from input LH.force to hidden neuron 9" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 304 --><ScalarVariable name="nn.W1[9,19]" valueReference="303" description="weight from input RH.force to hidden neuron 9" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 305 --><ScalarVariable name="nn.W1[9,20]" valueReference="304" description="weight from input LF.phase.sin to hidden neuron 9" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 306 --><ScalarVariable name="nn.W1[9,21]" valueReference="305" description="weight from input LF.phase.cos to hidden neuron 9" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 307 --><ScalarVariable name="nn.W1[9,22]" valueReference="306" description="weight from input RF.phase.sin to hidden neuron 9" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 308 --><ScalarVariable name="nn.W1[9,23]" valueReference="307" description="weight from input RF.phase.cos to hidden neuron 9" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 309 --><ScalarVariable name="nn.W1[9,24]" valueReference="308" description="weight from input LH.phase.sin to hidden neuron 9" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 310 --><ScalarVariable name="nn.W1[9,25]" valueReference="309" description="weight from input LH.phase.cos to hidden neuron 9" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 311 --><ScalarVariable name="nn.W1[9,26]" valueReference="310" description="weight from input RH.phase.sin to hidden neuron 9" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 312 --><ScalarVariable name="nn.W1[9,27]" valueReference="311" description="weight from input RH.phase.cos to hidden neuron 9" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 313 --><ScalarVariable name="nn.W1[10,1]" valueReference="312" description="weight from input gyro_x to hidden neuron 10" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 314 --><ScalarVariable name="nn.W1[10,2]" valueReference="313" description="weight from input gyro_y to hidden neuron 10" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 315 --><ScalarVariable name="nn.W1[10,3]" valueReference="314" description="weight from input gyro_z to hidden neuron 10" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 316 --><ScalarVariable name="nn.W1[10,4]" valueReference="315" description="weight from input flow[1].x to hidden neuron 10" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 317 --><ScalarVariable name="nn.W1[10,5]" valueReference="316" description="weight from input flow[1].y to hidden neuron 10" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 318 --><ScalarVariable name="nn.W1[10,6]" valueReference="317" description="weight from input flow[2].x to hidden neuron 10" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 319 --><ScalarVariable name="nn.W1[10,7]" valueReference="318" description="weight from input flow[2].y to hidden neuron 10" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 320 --><ScalarVariable name="nn.W1[10,8]" valueReference="319" description="weight from input flow[3].x to hidden neuron 10" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 321 --><ScalarVariable name="nn.W1[10,9]" valueReference="320" description="weight from input flow[3].y to hidden neuron 10" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 322 --><ScalarVariable name="nn.W1[10,10]" valueReference="321" description="weight from input flow[4].x to hidden neuron 10" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 323 --><ScalarVariable name="nn.W1[10,11]" valueReference="322" description="weight from input flow[4].y to hidden neuron 10" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 324 --><ScalarVariable name="nn.W1[10,12]" valueReference="323" description="weight from input LF.contact to hidden neuron 10" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 325 --><ScalarVariable name="nn.W1[10,13]" valueReference="324" description="weight from input RF.contact to hidden neuron 10" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 326 --><ScalarVariable name="nn.W1[10,14]" valueReference="325" description="weight from input LH.contact to hidden neuron 10" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 327 --><ScalarVariable name="nn.W1[10,15]" valueReference="326" description="weight from input RH.contact to hidden neuron 10" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 328 --><ScalarVariable name="nn.W1[10,16]" valueReference="327" description="weight from input LF.force to hidden neuron 10" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 329 --><ScalarVariable name="nn.W1[10,17]" valueReference="328" description="weight from input RF.force to hidden neuron 10" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 330 --><ScalarVariable name="nn.W1[10,18]" valueReference="329" description="weight from input LH.force to hidden neuron 10" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 331 --><ScalarVariable name="nn.W1[10,19]" valueReference="330" description="weight from input RH.force to hidden neuron 10" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 332 --><ScalarVariable name="nn.W1[10,20]" valueReference="331" description="weight from input LF.phase.sin to hidden neuron 10" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 333 --><ScalarVariable name="nn.W1[10,21]" valueReference="332" description="weight from input LF.phase.cos to hidden neuron 10" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 334 --><ScalarVariable name="nn.W1[10,22]" valueReference="333" description="weight from input RF.phase.sin to hidden neuron 10" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 335 --><ScalarVariable name="nn.W1[10,23]" valueReference="334" description="weight from input RF.phase.cos to hidden neuron 10" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 336 --><ScalarVariable name="nn.W1[10,24]" valueReference="335" description="weight from input LH.phase.sin to hidden neuron 10" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 337 --><ScalarVariable name="nn.W1[10,25]" valueReference="336" description="weight from input LH.phase.cos to hidden neuron 10" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 338 --><ScalarVariable name="nn.W1[10,26]" valueReference="337" description="weight from input RH.phase.sin to hidden neuron 10" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 339 --><ScalarVariable name="nn.W1[10,27]" valueReference="338" description="weight from input RH.phase.cos to hidden neuron 10" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 340 --><ScalarVariable name="nn.W1[11,1]" valueReference="339" description="weight from input gyro_x to hidden neuron 11" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 341 --><ScalarVariable name="nn.W1[11,2]" valueReference="340" description="weight from input gyro_y to hidden neuron 11" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 342 --><ScalarVariable name="nn.W1[11,3]" valueReference="341" description="weight from input gyro_z to hidden neuron 11" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 343 --><ScalarVariable name="nn.W1[11,4]" valueReference="342" description="weight from input flow[1].x to hidden neuron 11" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 344 --><ScalarVariable name="nn.W1[11,5]" valueReference="343" description="weight from input flow[1].y to hidden neuron 11" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 345 --><ScalarVariable name="nn.W1[11,6]" valueReference="344" description="weight from input flow[2].x to hidden neuron 11" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 346 --><ScalarVariable name="nn.W1[11,7]" valueReference="345" description="weight from input flow[2].y to hidden neuron 11" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 347 --><ScalarVariable name="nn.W1[11,8]" valueReference="346" description="weight from input flow[3].x to hidden neuron 11" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 348 --><ScalarVariable name="nn.W1[11,9]" valueReference="347" description="weight from input flow[3].y to hidden neuron 11" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 349 --><ScalarVariable name="nn.W1[11,10]" valueReference="348" description="weight from input flow[4].x to hidden neuron 11" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 350 --><ScalarVariable name="nn.W1[11,11]" valueReference="349" description="weight from input flow[4].y to hidden neuron 11" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 351 --><ScalarVariable name="nn.W1[11,12]" valueReference="350" description="weight from input LF.contact to hidden neuron 11" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 352 --><ScalarVariable name="nn.W1[11,13]" valueReference="351" description="weight from input RF.contact to hidden neuron 11" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 353 --><ScalarVariable name="nn.W1[11,14]" valueReference="352" description="weight from input LH.contact to hidden neuron 11" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 354 --><ScalarVariable name="nn.W1[11,15]" valueReference="353" description="weight from input RH.contact to hidden neuron 11" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 355 --><ScalarVariable name="nn.W1[11,16]" valueReference="354" description="weight from input LF.force to hidden neuron 11" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 356 --><ScalarVariable name="nn.W1[11,17]" valueReference="355" description="weight from input RF.force to hidden neuron 11" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 357 --><ScalarVariable name="nn.W1[11,18]" valueReference="356" description="weight from input LH.force to hidden neuron 11" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 358 --><ScalarVariable name="nn.W1[11,19]" valueReference="357" description="weight from input RH.force to hidden neuron 11" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 359 --><ScalarVariable name="nn.W1[11,20]" valueReference="358" description="weight from input LF.phase.sin to hidden neuron 11" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 360 --><ScalarVariable name="nn.W1[11,21]" valueReference="359" description="weight from input LF.phase.cos to hidden neuron 11" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 361 --><ScalarVariable name="nn.W1[11,22]" valueReference="360" description="weight from input RF.phase.sin to hidden neuron 11" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 362 --><ScalarVariable name="nn.W1[11,23]" valueReference="361" description="weight from input RF.phase.cos to hidden neuron 11" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 363 --><ScalarVariable name="nn.W1[11,24]" valueReference="362" description="weight from input LH.phase.sin to hidden neuron 11" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 364 --><ScalarVariable name="nn.W1[11,25]" valueReference="363" description="weight from input LH.phase.cos to hidden neuron 11" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 365 --><ScalarVariable name="nn.W1[11,26]" valueReference="364" description="weight from input RH.phase.sin to hidden neuron 11" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 366 --><ScalarVariable name="nn.W1[11,27]" valueReference="365" description="weight from input RH.phase.cos to hidden neuron 11" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 367 --><ScalarVariable name="nn.W1[12,1]" valueReference="366" description="weight from input gyro_x to hidden neuron 12" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 368 --><ScalarVariable name="nn.W1[12,2]" valueReference="367" description="weight from input gyro_y to hidden neuron 12" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 369 --><ScalarVariable name="nn.W1[12,3]" valueReference="368" description="weight from input gyro_z to hidden neuron 12" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 370 --><ScalarVariable name="nn.W1[12,4]" valueReference="369" description="weight from input flow[1].x to hidden neuron 12" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 371 --><ScalarVariable name="nn.W1[12,5]" valueReference="370" description="weight from input flow[1].y to hidden neuron 12" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 372 --><ScalarVariable name="nn.W1[12,6]" valueReference="371" description="weight from input flow[2].x to hidden neuron 12" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 373 --><ScalarVariable name="nn.W1[12,7]" valueReference="372" description="weight from input flow[2].y to hidden neuron 12" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 374 --><ScalarVariable name="nn.W1[12,8]" valueReference="373" description="weight from input flow[3].x to hidden neuron 12" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 375 --><ScalarVariable name="nn.W1[12,9]" valueReference="374" description="weight from input flow[3].y to hidden neuron 12" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 376 --><ScalarVariable name="nn.W1[12,10]" valueReference="375" description="weight from input flow[4].x to hidden neuron 12" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 377 --><ScalarVariable name="nn.W1[12,11]" valueReference="376" description="weight from input flow[4].y to hidden neuron 12" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 378 --><ScalarVariable name="nn.W1[12,12]" valueReference="377" description="weight from input LF.contact to hidden neuron 12" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 379 --><ScalarVariable name="nn.W1[12,13]" valueReference="378" description="weight from input RF.contact to hidden neuron 12" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 380 --><ScalarVariable name="nn.W1[12,14]" valueReference="379" description="weight from input LH.contact to hidden neuron 12" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 381 --><ScalarVariable name="nn.W1[12,15]" valueReference="380" description="weight from input RH.contact to hidden neuron 12" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 382 --><ScalarVariable name="nn.W1[12,16]" valueReference="381" description="weight from input LF.force to hidden neuron 12" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 383 --><ScalarVariable name="nn.W1[12,17]" valueReference="382" description="weight from input RF.force to hidden neuron 12" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 384 --><ScalarVariable name="nn.W1[12,18]" valueReference="383" description="weight from input LH.force to hidden neuron 12" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 385 --><ScalarVariable name="nn.W1[12,19]" valueReference="384" description="weight from input RH.force to hidden neuron 12" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 386 --><ScalarVariable name="nn.W1[12,20]" valueReference="385" description="weight from input LF.phase.sin to hidden neuron 12" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 387 --><ScalarVariable name="nn.W1[12,21]" valueReference="386" description="weight from input LF.phase.cos to hidden neuron 12" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 388 --><ScalarVariable name="nn.W1[12,22]" valueReference="387" description="weight from input RF.phase.sin to hidden neuron 12" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 389 --><ScalarVariable name="nn.W1[12,23]" valueReference="388" description="weight from input RF.phase.cos to hidden neuron 12" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 390 --><ScalarVariable name="nn.W1[12,24]" valueReference="389" description="weight from input LH.phase.sin to hidden neuron 12" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 391 --><ScalarVariable name="nn.W1[12,25]" valueReference="390" description="weight from input LH.phase.cos to hidden neuron 12" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 392 --><ScalarVariable name="nn.W1[12,26]" valueReference="391" description="weight from input RH.phase.sin to hidden neuron 12" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 393 --><ScalarVariable name="nn.W1[12,27]" valueReference="392" description="weight from input RH.phase.cos to hidden neuron 12" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 394 --><ScalarVariable name="nn.W2[1,1]" valueReference="393" description="weight from hidden neuron 1 to feedback LF.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 395 --><ScalarVariable name="nn.W2[1,2]" valueReference="394" description="weight from hidden neuron 2 to feedback LF.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 396 --><ScalarVariable name="nn.W2[1,3]" valueReference="395" description="weight from hidden neuron 3 to feedback LF.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 397 --><ScalarVariable name="nn.W2[1,4]" valueReference="396" description="weight from hidden neuron 4 to feedback LF.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 398 --><ScalarVariable name="nn.W2[1,5]" valueReference="397" description="weight from hidden neuron 5 to feedback LF.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 399 --><ScalarVariable name="nn.W2[1,6]" valueReference="398" description="weight from hidden neuron 6 to feedback LF.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 400 --><ScalarVariable name="nn.W2[1,7]" valueReference="399" description="weight from hidden neuron 7 to feedback LF.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 401 --><ScalarVariable name="nn.W2[1,8]" valueReference="400" description="weight from hidden neuron 8 to feedback LF.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 402 --><ScalarVariable name="nn.W2[1,9]" valueReference="401" description="weight from hidden neuron 9 to feedback LF.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 403 --><ScalarVariable name="nn.W2[1,10]" valueReference="402" description="weight from hidden neuron 10 to feedback LF.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 404 --><ScalarVariable name="nn.W2[1,11]" valueReference="403" description="weight from hidden neuron 11 to feedback LF.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 405 --><ScalarVariable name="nn.W2[1,12]" valueReference="404" description="weight from hidden neuron 12 to feedback LF.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 406 --><ScalarVariable name="nn.W2[2,1]" valueReference="405" description="weight from hidden neuron 1 to feedback LF.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 407 --><ScalarVariable name="nn.W2[2,2]" valueReference="406" description="weight from hidden neuron 2 to feedback LF.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 408 --><ScalarVariable name="nn.W2[2,3]" valueReference="407" description="weight from hidden neuron 3 to feedback LF.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 409 --><ScalarVariable name="nn.W2[2,4]" valueReference="408" description="weight from hidden neuron 4 to feedback LF.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 410 --><ScalarVariable name="nn.W2[2,5]" valueReference="409" description="weight from hidden neuron 5 to feedback LF.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 411 --><ScalarVariable name="nn.W2[2,6]" valueReference="410" description="weight from hidden neuron 6 to feedback LF.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 412 --><ScalarVariable name="nn.W2[2,7]" valueReference="411" description="weight from hidden neuron 7 to feedback LF.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 413 --><ScalarVariable name="nn.W2[2,8]" valueReference="412" description="weight from hidden neuron 8 to feedback LF.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 414 --><ScalarVariable name="nn.W2[2,9]" valueReference="413" description="weight from hidden neuron 9 to feedback LF.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 415 --><ScalarVariable name="nn.W2[2,10]" valueReference="414" description="weight from hidden neuron 10 to feedback LF.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 416 --><ScalarVariable name="nn.W2[2,11]" valueReference="415" description="weight from hidden neuron 11 to feedback LF.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 417 --><ScalarVariable name="nn.W2[2,12]" valueReference="416" description="weight from hidden neuron 12 to feedback LF.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 418 --><ScalarVariable name="nn.W2[3,1]" valueReference="417" description="weight from hidden neuron 1 to feedback LF.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 419 --><ScalarVariable name="nn.W2[3,2]" valueReference="418" description="weight from hidden neuron 2 to feedback LF.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 420 --><ScalarVariable name="nn.W2[3,3]" valueReference="419" description="weight from hidden neuron 3 to feedback LF.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 421 --><ScalarVariable name="nn.W2[3,4]" valueReference="420" description="weight from hidden neuron 4 to feedback LF.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 422 --><ScalarVariable name="nn.W2[3,5]" valueReference="421" description="weight from hidden neuron 5 to feedback LF.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 423 --><ScalarVariable name="nn.W2[3,6]" valueReference="422" description="weight from hidden neuron 6 to feedback LF.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 424 --><ScalarVariable name="nn.W2[3,7]" valueReference="423" description="weight from hidden neuron 7 to feedback LF.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 425 --><ScalarVariable name="nn.W2[3,8]" valueReference="424" description="weight from hidden neuron 8 to feedback LF.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 426 --><ScalarVariable name="nn.W2[3,9]" valueReference="425" description="weight from hidden neuron 9 to feedback LF.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 427 --><ScalarVariable name="nn.W2[3,10]" valueReference="426" description="weight from hidden neuron 10 to feedback LF.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 428 --><ScalarVariable name="nn.W2[3,11]" valueReference="427" description="weight from hidden neuron 11 to feedback LF.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 429 --><ScalarVariable name="nn.W2[3,12]" valueReference="428" description="weight from hidden neuron 12 to feedback LF.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 430 --><ScalarVariable name="nn.W2[4,1]" valueReference="429" description="weight from hidden neuron 1 to feedback LF.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 431 --><ScalarVariable name="nn.W2[4,2]" valueReference="430" description="weight from hidden neuron 2 to feedback LF.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 432 --><ScalarVariable name="nn.W2[4,3]" valueReference="431" description="weight from hidden neuron 3 to feedback LF.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 433 --><ScalarVariable name="nn.W2[4,4]" valueReference="432" description="weight from hidden neuron 4 to feedback LF.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 434 --><ScalarVariable name="nn.W2[4,5]" valueReference="433" description="weight from hidden neuron 5 to feedback LF.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 435 --><ScalarVariable name="nn.W2[4,6]" valueReference="434" description="weight from hidden neuron 6 to feedback LF.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 436 --><ScalarVariable name="nn.W2[4,7]" valueReference="435" description="weight from hidden neuron 7 to feedback LF.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 437 --><ScalarVariable name="nn.W2[4,8]" valueReference="436" description="weight from hidden neuron 8 to feedback LF.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 438 --><ScalarVariable name="nn.W2[4,9]" valueReference="437" description="weight from hidden neuron 9 to feedback LF.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 439 --><ScalarVariable name="nn.W2[4,10]" valueReference="438" description="weight from hidden neuron 10 to feedback LF.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 440 --><ScalarVariable name="nn.W2[4,11]" valueReference="439" description="weight from hidden neuron 11 to feedback LF.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 441 --><ScalarVariable name="nn.W2[4,12]" valueReference="440" description="weight from hidden neuron 12 to feedback LF.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 442 --><ScalarVariable name="nn.W2[5,1]" valueReference="441" description="weight from hidden neuron 1 to feedback LF.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 443 --><ScalarVariable name="nn.W2[5,2]" valueReference="442" description="weight from hidden neuron 2 to feedback LF.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 444 --><ScalarVariable name="nn.W2[5,3]" valueReference="443" description="weight from hidden neuron 3 to feedback LF.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 445 --><ScalarVariable name="nn.W2[5,4]" valueReference="444" description="weight from hidden neuron 4 to feedback LF.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 446 --><ScalarVariable name="nn.W2[5,5]" valueReference="445" description="weight from hidden neuron 5 to feedback LF.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 447 --><ScalarVariable name="nn.W2[5,6]" valueReference="446" description="weight from hidden neuron 6 to feedback LF.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 448 --><ScalarVariable name="nn.W2[5,7]" valueReference="447" description="weight from hidden neuron 7 to feedback LF.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 449 --><ScalarVariable name="nn.W2[5,8]" valueReference="448" description="weight from hidden neuron 8 to feedback LF.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 450 --><ScalarVariable name="nn.W2[5,9]" valueReference="449" description="weight from hidden neuron 9 to feedback LF.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 451 --><ScalarVariable name="nn.W2[5,10]" valueReference="450" description="weight from hidden neuron 10 to feedback LF.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 452 --><ScalarVariable name="nn.W2[5,11]" valueReference="451" description="weight from hidden neuron 11 to feedback LF.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 453 --><ScalarVariable name="nn.W2[5,12]" valueReference="452" description="weight from hidden neuron 12 to feedback LF.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 454 --><ScalarVariable name="nn.W2[6,1]" valueReference="453" description="weight from hidden neuron 1 to feedback LF.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 455 --><ScalarVariable name="nn.W2[6,2]" valueReference="454" description="weight from hidden neuron 2 to feedback LF.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 456 --><ScalarVariable name="nn.W2[6,3]" valueReference="455" description="weight from hidden neuron 3 to feedback LF.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 457 --><ScalarVariable name="nn.W2[6,4]" valueReference="456" description="weight from hidden neuron 4 to feedback LF.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 458 --><ScalarVariable name="nn.W2[6,5]" valueReference="457" description="weight from hidden neuron 5 to feedback LF.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 459 --><ScalarVariable name="nn.W2[6,6]" valueReference="458" description="weight from hidden neuron 6 to feedback LF.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 460 --><ScalarVariable name="nn.W2[6,7]" valueReference="459" description="weight from hidden neuron 7 to feedback LF.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 461 --><ScalarVariable name="nn.W2[6,8]" valueReference="460" description="weight from hidden neuron 8 to feedback LF.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 462 --><ScalarVariable name="nn.W2[6,9]" valueReference="461" description="weight from hidden neuron 9 to feedback LF.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 463 --><ScalarVariable name="nn.W2[6,10]" valueReference="462" description="weight from hidden neuron 10 to feedback LF.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 464 --><ScalarVariable name="nn.W2[6,11]" valueReference="463" description="weight from hidden neuron 11 to feedback LF.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 465 --><ScalarVariable name="nn.W2[6,12]" valueReference="464" description="weight from hidden neuron 12 to feedback LF.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 466 --><ScalarVariable name="nn.W2[7,1]" valueReference="465" description="weight from hidden neuron 1 to feedback LF.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 467 --><ScalarVariable name="nn.W2[7,2]" valueReference="466" description="weight from hidden neuron 2 to feedback LF.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 468 --><ScalarVariable name="nn.W2[7,3]" valueReference="467" description="weight from hidden neuron 3 to feedback LF.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 469 --><ScalarVariable name="nn.W2[7,4]" valueReference="468" description="weight from hidden neuron 4 to feedback LF.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 470 --><ScalarVariable name="nn.W2[7,5]" valueReference="469" description="weight from hidden neuron 5 to feedback LF.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 471 --><ScalarVariable name="nn.W2[7,6]" valueReference="470" description="weight from hidden neuron 6 to feedback LF.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 472 --><ScalarVariable name="nn.W2[7,7]" valueReference="471" description="weight from hidden neuron 7 to feedback LF.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 473 --><ScalarVariable name="nn.W2[7,8]" valueReference="472" description="weight from hidden neuron 8 to feedback LF.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 474 --><ScalarVariable name="nn.W2[7,9]" valueReference="473" description="weight from hidden neuron 9 to feedback LF.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 475 --><ScalarVariable name="nn.W2[7,10]" valueReference="474" description="weight from hidden neuron 10 to feedback LF.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 476 --><ScalarVariable name="nn.W2[7,11]" valueReference="475" description="weight from hidden neuron 11 to feedback LF.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 477 --><ScalarVariable name="nn.W2[7,12]" valueReference="476" description="weight from hidden neuron 12 to feedback LF.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 478 --><ScalarVariable name="nn.W2[8,1]" valueReference="477" description="weight from hidden neuron 1 to feedback RF.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 479 --><ScalarVariable name="nn.W2[8,2]" valueReference="478" description="weight from hidden neuron 2 to feedback RF.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 480 --><ScalarVariable name="nn.W2[8,3]" valueReference="479" description="weight from hidden neuron 3 to feedback RF.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 481 --><ScalarVariable name="nn.W2[8,4]" valueReference="480" description="weight from hidden neuron 4 to feedback RF.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 482 --><ScalarVariable name="nn.W2[8,5]" valueReference="481" description="weight from hidden neuron 5 to feedback RF.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 483 --><ScalarVariable name="nn.W2[8,6]" valueReference="482" description="weight from hidden neuron 6 to feedback RF.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 484 --><ScalarVariable name="nn.W2[8,7]" valueReference="483" description="weight from hidden neuron 7 to feedback RF.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 485 --><ScalarVariable name="nn.W2[8,8]" valueReference="484" description="weight from hidden neuron 8 to feedback RF.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 486 --><ScalarVariable name="nn.W2[8,9]" valueReference="485" description="weight from hidden neuron 9 to feedback RF.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 487 --><ScalarVariable name="nn.W2[8,10]" valueReference="486" description="weight from hidden neuron 10 to feedback RF.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 488 --><ScalarVariable name="nn.W2[8,11]" valueReference="487" description="weight from hidden neuron 11 to feedback RF.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 489 --><ScalarVariable name="nn.W2[8,12]" valueReference="488" description="weight from hidden neuron 12 to feedback RF.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 490 --><ScalarVariable name="nn.W2[9,1]" valueReference="489" description="weight from hidden neuron 1 to feedback RF.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 491 --><ScalarVariable name="nn.W2[9,2]" valueReference="490" description="weight from hidden neuron 2 to feedback RF.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 492 --><ScalarVariable name="nn.W2[9,3]" valueReference="491" description="weight from hidden neuron 3 to feedback RF.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 493 --><ScalarVariable name="nn.W2[9,4]" valueReference="492" description="weight from hidden neuron 4 to feedback RF.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 494 --><ScalarVariable name="nn.W2[9,5]" valueReference="493" description="weight from hidden neuron 5 to feedback RF.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 495 --><ScalarVariable name="nn.W2[9,6]" valueReference="494" description="weight from hidden neuron 6 to feedback RF.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 496 --><ScalarVariable name="nn.W2[9,7]" valueReference="495" description="weight from hidden neuron 7 to feedback RF.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 497 --><ScalarVariable name="nn.W2[9,8]" valueReference="496" description="weight from hidden neuron 8 to feedback RF.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 498 --><ScalarVariable name="nn.W2[9,9]" valueReference="497" description="weight from hidden neuron 9 to feedback RF.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 499 --><ScalarVariable name="nn.W2[9,10]" valueReference="498" description="weight from hidden neuron 10 to feedback RF.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 500 --><ScalarVariable name="nn.W2[9,11]" valueReference="499" description="weight from hidden neuron 11 to feedback RF.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 501 --><ScalarVariable name="nn.W2[9,12]" valueReference="500" description="weight from hidden neuron 12 to feedback RF.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 502 --><ScalarVariable name="nn.W2[10,1]" valueReference="501" description="weight from hidden neuron 1 to feedback RF.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 503 --><ScalarVariable name="nn.W2[10,2]" valueReference="502" description="weight from hidden neuron 2 to feedback RF.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 504 --><ScalarVariable name="nn.W2[10,3]" valueReference="503" description="weight from hidden neuron 3 to feedback RF.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 505 --><ScalarVariable name="nn.W2[10,4]" valueReference="504" description="weight from hidden neuron 4 to feedback RF.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 506 --><ScalarVariable name="nn.W2[10,5]" valueReference="505" description="weight from hidden neuron 5 to feedback RF.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 507 --><ScalarVariable name="nn.W2[10,6]" valueReference="506" description="weight from hidden neuron 6 to feedback RF.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 508 --><ScalarVariable name="nn.W2[10,7]" valueReference="507" description="weight from hidden neuron 7 to feedback RF.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 509 --><ScalarVariable name="nn.W2[10,8]" valueReference="508" description="weight from hidden neuron 8 to feedback RF.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 510 --><ScalarVariable name="nn.W2[10,9]" valueReference="509" description="weight from hidden neuron 9 to feedback RF.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 511 --><ScalarVariable name="nn.W2[10,10]" valueReference="510" description="weight from hidden neuron 10 to feedback RF.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 512 --><ScalarVariable name="nn.W2[10,11]" valueReference="511" description="weight from hidden neuron 11 to feedback RF.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 513 --><ScalarVariable name="nn.W2[10,12]" valueReference="512" description="weight from hidden neuron 12 to feedback RF.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 514 --><ScalarVariable name="nn.W2[11,1]" valueReference="513" description="weight from hidden neuron 1 to feedback RF.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 515 --><ScalarVariable name="nn.W2[11,2]" valueReference="514" description="weight from hidden neuron 2 to feedback RF.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 516 --><ScalarVariable name="nn.W2[11,3]" valueReference="515" description="weight from hidden neuron 3 to feedback RF.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 517 --><ScalarVariable name="nn.W2[11,4]" valueReference="516" description="weight from hidden neuron 4 to feedback RF.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 518 --><ScalarVariable name="nn.W2[11,5]" valueReference="517" description="weight from hidden neuron 5 to feedback RF.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 519 --><ScalarVariable name="nn.W2[11,6]" valueReference="518" description="weight from hidden neuron 6 to feedback RF.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 520 --><ScalarVariable name="nn.W2[11,7]" valueReference="519" description="weight from hidden neuron 7 to feedback RF.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 521 --><ScalarVariable name="nn.W2[11,8]" valueReference="520" description="weight from hidden neuron 8 to feedback RF.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 522 --><ScalarVariable name="nn.W2[11,9]" valueReference="521" description="weight from hidden neuron 9 to feedback RF.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 523 --><ScalarVariable name="nn.W2[11,10]" valueReference="522" description="weight from hidden neuron 10 to feedback RF.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 524 --><ScalarVariable name="nn.W2[11,11]" valueReference="523" description="weight from hidden neuron 11 to feedback RF.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 525 --><ScalarVariable name="nn.W2[11,12]" valueReference="524" description="weight from hidden neuron 12 to feedback RF.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 526 --><ScalarVariable name="nn.W2[12,1]" valueReference="525" description="weight from hidden neuron 1 to feedback RF.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 527 --><ScalarVariable name="nn.W2[12,2]" valueReference="526" description="weight from hidden neuron 2 to feedback RF.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 528 --><ScalarVariable name="nn.W2[12,3]" valueReference="527" description="weight from hidden neuron 3 to feedback RF.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 529 --><ScalarVariable name="nn.W2[12,4]" valueReference="528" description="weight from hidden neuron 4 to feedback RF.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 530 --><ScalarVariable name="nn.W2[12,5]" valueReference="529" description="weight from hidden neuron 5 to feedback RF.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 531 --><ScalarVariable name="nn.W2[12,6]" valueReference="530" description="weight from hidden neuron 6 to feedback RF.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 532 --><ScalarVariable name="nn.W2[12,7]" valueReference="531" description="weight from hidden neuron 7 to feedback RF.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 533 --><ScalarVariable name="nn.W2[12,8]" valueReference="532" description="weight from hidden neuron 8 to feedback RF.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 534 --><ScalarVariable name="nn.W2[12,9]" valueReference="533" description="weight from hidden neuron 9 to feedback RF.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 535 --><ScalarVariable name="nn.W2[12,10]" valueReference="534" description="weight from hidden neuron 10 to feedback RF.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 536 --><ScalarVariable name="nn.W2[12,11]" valueReference="535" description="weight from hidden neuron 11 to feedback RF.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 537 --><ScalarVariable name="nn.W2[12,12]" valueReference="536" description="weight from hidden neuron 12 to feedback RF.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 538 --><ScalarVariable name="nn.W2[13,1]" valueReference="537" description="weight from hidden neuron 1 to feedback RF.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 539 --><ScalarVariable name="nn.W2[13,2]" valueReference="538" description="weight from hidden neuron 2 to feedback RF.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 540 --><ScalarVariable name="nn.W2[13,3]" valueReference="539" description="weight from hidden neuron 3 to feedback RF.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 541 --><ScalarVariable name="nn.W2[13,4]" valueReference="540" description="weight from hidden neuron 4 to feedback RF.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 542 --><ScalarVariable name="nn.W2[13,5]" valueReference="541" description="weight from hidden neuron 5 to feedback RF.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 543 --><ScalarVariable name="nn.W2[13,6]" valueReference="542" description="weight from hidden neuron 6 to feedback RF.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 544 --><ScalarVariable name="nn.W2[13,7]" valueReference="543" description="weight from hidden neuron 7 to feedback RF.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 545 --><ScalarVariable name="nn.W2[13,8]" valueReference="544" description="weight from hidden neuron 8 to feedback RF.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 546 --><ScalarVariable name="nn.W2[13,9]" valueReference="545" description="weight from hidden neuron 9 to feedback RF.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 547 --><ScalarVariable name="nn.W2[13,10]" valueReference="546" description="weight from hidden neuron 10 to feedback RF.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 548 --><ScalarVariable name="nn.W2[13,11]" valueReference="547" description="weight from hidden neuron 11 to feedback RF.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 549 --><ScalarVariable name="nn.W2[13,12]" valueReference="548" description="weight from hidden neuron 12 to feedback RF.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 550 --><ScalarVariable name="nn.W2[14,1]" valueReference="549" description="weight from hidden neuron 1 to feedback RF.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 551 --><ScalarVariable name="nn.W2[14,2]" valueReference="550" description="weight from hidden neuron 2 to feedback RF.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 552 --><ScalarVariable name="nn.W2[14,3]" valueReference="551" description="weight from hidden neuron 3 to feedback RF.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 553 --><ScalarVariable name="nn.W2[14,4]" valueReference="552" description="weight from hidden neuron 4 to feedback RF.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 554 --><ScalarVariable name="nn.W2[14,5]" valueReference="553" description="weight from hidden neuron 5 to feedback RF.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 555 --><ScalarVariable name="nn.W2[14,6]" valueReference="554" description="weight from hidden neuron 6 to feedback RF.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 556 --><ScalarVariable name="nn.W2[14,7]" valueReference="555" description="weight from hidden neuron 7 to feedback RF.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 557 --><ScalarVariable name="nn.W2[14,8]" valueReference="556" description="weight from hidden neuron 8 to feedback RF.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 558 --><ScalarVariable name="nn.W2[14,9]" valueReference="557" description="weight from hidden neuron 9 to feedback RF.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 559 --><ScalarVariable name="nn.W2[14,10]" valueReference="558" description="weight from hidden neuron 10 to feedback RF.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 560 --><ScalarVariable name="nn.W2[14,11]" valueReference="559" description="weight from hidden neuron 11 to feedback RF.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 561 --><ScalarVariable name="nn.W2[14,12]" valueReference="560" description="weight from hidden neuron 12 to feedback RF.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 562 --><ScalarVariable name="nn.W2[15,1]" valueReference="561" description="weight from hidden neuron 1 to feedback LH.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 563 --><ScalarVariable name="nn.W2[15,2]" valueReference="562" description="weight from hidden neuron 2 to feedback LH.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 564 --><ScalarVariable name="nn.W2[15,3]" valueReference="563" description="weight from hidden neuron 3 to feedback LH.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 565 --><ScalarVariable name="nn.W2[15,4]" valueReference="564" description="weight from hidden neuron 4 to feedback LH.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 566 --><ScalarVariable name="nn.W2[15,5]" valueReference="565" description="weight from hidden neuron 5 to feedback LH.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 567 --><ScalarVariable name="nn.W2[15,6]" valueReference="566" description="weight from hidden neuron 6 to feedback LH.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 568 --><ScalarVariable name="nn.W2[15,7]" valueReference="567" description="weight from hidden neuron 7 to feedback LH.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 569 --><ScalarVariable name="nn.W2[15,8]" valueReference="568" description="weight from hidden neuron 8 to feedback LH.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 570 --><ScalarVariable name="nn.W2[15,9]" valueReference="569" description="weight from hidden neuron 9 to feedback LH.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 571 --><ScalarVariable name="nn.W2[15,10]" valueReference="570" description="weight from hidden neuron 10 to feedback LH.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 572 --><ScalarVariable name="nn.W2[15,11]" valueReference="571" description="weight from hidden neuron 11 to feedback LH.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 573 --><ScalarVariable name="nn.W2[15,12]" valueReference="572" description="weight from hidden neuron 12 to feedback LH.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 574 --><ScalarVariable name="nn.W2[16,1]" valueReference="573" description="weight from hidden neuron 1 to feedback LH.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 575 --><ScalarVariable name="nn.W2[16,2]" valueReference="574" description="weight from hidden neuron 2 to feedback LH.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 576 --><ScalarVariable name="nn.W2[16,3]" valueReference="575" description="weight from hidden neuron 3 to feedback LH.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 577 --><ScalarVariable name="nn.W2[16,4]" valueReference="576" description="weight from hidden neuron 4 to feedback LH.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 578 --><ScalarVariable name="nn.W2[16,5]" valueReference="577" description="weight from hidden neuron 5 to feedback LH.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 579 --><ScalarVariable name="nn.W2[16,6]" valueReference="578" description="weight from hidden neuron 6 to feedback LH.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 580 --><ScalarVariable name="nn.W2[16,7]" valueReference="579" description="weight from hidden neuron 7 to feedback LH.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 581 --><ScalarVariable name="nn.W2[16,8]" valueReference="580" description="weight from hidden neuron 8 to feedback LH.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 582 --><ScalarVariable name="nn.W2[16,9]" valueReference="581" description="weight from hidden neuron 9 to feedback LH.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 583 --><ScalarVariable name="nn.W2[16,10]" valueReference="582" description="weight from hidden neuron 10 to feedback LH.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 584 --><ScalarVariable name="nn.W2[16,11]" valueReference="583" description="weight from hidden neuron 11 to feedback LH.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 585 --><ScalarVariable name="nn.W2[16,12]" valueReference="584" description="weight from hidden neuron 12 to feedback LH.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 586 --><ScalarVariable name="nn.W2[17,1]" valueReference="585" description="weight from hidden neuron 1 to feedback LH.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 587 --><ScalarVariable name="nn.W2[17,2]" valueReference="586" description="weight from hidden neuron 2 to feedback LH.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 588 --><ScalarVariable name="nn.W2[17,3]" valueReference="587" description="weight from hidden neuron 3 to feedback LH.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 589 --><ScalarVariable name="nn.W2[17,4]" valueReference="588" description="weight from hidden neuron 4 to feedback LH.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 590 --><ScalarVariable name="nn.W2[17,5]" valueReference="589" description="weight from hidden neuron 5 to feedback LH.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 591 --><ScalarVariable name="nn.W2[17,6]" valueReference="590" description="weight from hidden neuron 6 to feedback LH.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 592 --><ScalarVariable name="nn.W2[17,7]" valueReference="591" description="weight from hidden neuron 7 to feedback LH.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 593 --><ScalarVariable name="nn.W2[17,8]" valueReference="592" description="weight from hidden neuron 8 to feedback LH.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 594 --><ScalarVariable name="nn.W2[17,9]" valueReference="593" description="weight from hidden neuron 9 to feedback LH.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 595 --><ScalarVariable name="nn.W2[17,10]" valueReference="594" description="weight from hidden neuron 10 to feedback LH.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 596 --><ScalarVariable name="nn.W2[17,11]" valueReference="595" description="weight from hidden neuron 11 to feedback LH.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 597 --><ScalarVariable name="nn.W2[17,12]" valueReference="596" description="weight from hidden neuron 12 to feedback LH.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 598 --><ScalarVariable name="nn.W2[18,1]" valueReference="597" description="weight from hidden neuron 1 to feedback LH.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 599 --><ScalarVariable name="nn.W2[18,2]" valueReference="598" description="weight from hidden neuron 2 to feedback LH.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 600 --><ScalarVariable name="nn.W2[18,3]" valueReference="599" description="weight from hidden neuron 3 to feedback LH.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 601 --><ScalarVariable name="nn.W2[18,4]" valueReference="600" description="weight from hidden neuron 4 to feedback LH.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 602 --><ScalarVariable name="nn.W2[18,5]" valueReference="601" description="weight from hidden neuron 5 to feedback LH.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 603 --><ScalarVariable name="nn.W2[18,6]" valueReference="602" description="weight from hidden neuron 6 to feedback LH.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 604 --><ScalarVariable name="nn.W2[18,7]" valueReference="603" description="weight from hidden neuron 7 to feedback LH.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 605 --><ScalarVariable name="nn.W2[18,8]" valueReference="604" description="weight from hidden neuron 8 to feedback LH.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 606 --><ScalarVariable name="nn.W2[18,9]" valueReference="605" description="weight from hidden neuron 9 to feedback LH.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 607 --><ScalarVariable name="nn.W2[18,10]" valueReference="606" description="weight from hidden neuron 10 to feedback LH.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 608 --><ScalarVariable name="nn.W2[18,11]" valueReference="607" description="weight from hidden neuron 11 to feedback LH.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 609 --><ScalarVariable name="nn.W2[18,12]" valueReference="608" description="weight from hidden neuron 12 to feedback LH.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 610 --><ScalarVariable name="nn.W2[19,1]" valueReference="609" description="weight from hidden neuron 1 to feedback LH.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 611 --><ScalarVariable name="nn.W2[19,2]" valueReference="610" description="weight from hidden neuron 2 to feedback LH.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 612 --><ScalarVariable name="nn.W2[19,3]" valueReference="611" description="weight from hidden neuron 3 to feedback LH.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 613 --><ScalarVariable name="nn.W2[19,4]" valueReference="612" description="weight from hidden neuron 4 to feedback LH.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 614 --><ScalarVariable name="nn.W2[19,5]" valueReference="613" description="weight from hidden neuron 5 to feedback LH.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 615 --><ScalarVariable name="nn.W2[19,6]" valueReference="614" description="weight from hidden neuron 6 to feedback LH.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 616 --><ScalarVariable name="nn.W2[19,7]" valueReference="615" description="weight from hidden neuron 7 to feedback LH.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 617 --><ScalarVariable name="nn.W2[19,8]" valueReference="616" description="weight from hidden neuron 8 to feedback LH.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 618 --><ScalarVariable name="nn.W2[19,9]" valueReference="617" description="weight from hidden neuron 9 to feedback LH.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 619 --><ScalarVariable name="nn.W2[19,10]" valueReference="618" description="weight from hidden neuron 10 to feedback LH.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 620 --><ScalarVariable name="nn.W2[19,11]" valueReference="619" description="weight from hidden neuron 11 to feedback LH.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 621 --><ScalarVariable name="nn.W2[19,12]" valueReference="620" description="weight from hidden neuron 12 to feedback LH.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 622 --><ScalarVariable name="nn.W2[20,1]" valueReference="621" description="weight from hidden neuron 1 to feedback LH.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 623 --><ScalarVariable name="nn.W2[20,2]" valueReference="622" description="weight from hidden neuron 2 to feedback LH.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 624 --><ScalarVariable name="nn.W2[20,3]" valueReference="623" description="weight from hidden neuron 3 to feedback LH.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 625 --><ScalarVariable name="nn.W2[20,4]" valueReference="624" description="weight from hidden neuron 4 to feedback LH.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 626 --><ScalarVariable name="nn.W2[20,5]" valueReference="625" description="weight from hidden neuron 5 to feedback LH.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 627 --><ScalarVariable name="nn.W2[20,6]" valueReference="626" description="weight from hidden neuron 6 to feedback LH.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 628 --><ScalarVariable name="nn.W2[20,7]" valueReference="627" description="weight from hidden neuron 7 to feedback LH.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 629 --><ScalarVariable name="nn.W2[20,8]" valueReference="628" description="weight from hidden neuron 8 to feedback LH.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 630 --><ScalarVariable name="nn.W2[20,9]" valueReference="629" description="weight from hidden neuron 9 to feedback LH.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 631 --><ScalarVariable name="nn.W2[20,10]" valueReference="630" description="weight from hidden neuron 10 to feedback LH.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 632 --><ScalarVariable name="nn.W2[20,11]" valueReference="631" description="weight from hidden neuron 11 to feedback LH.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 633 --><ScalarVariable name="nn.W2[20,12]" valueReference="632" description="weight from hidden neuron 12 to feedback LH.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 634 --><ScalarVariable name="nn.W2[21,1]" valueReference="633" description="weight from hidden neuron 1 to feedback LH.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 635 --><ScalarVariable name="nn.W2[21,2]" valueReference="634" description="weight from hidden neuron 2 to feedback LH.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 636 --><ScalarVariable name="nn.W2[21,3]" valueReference="635" description="weight from hidden neuron 3 to feedback LH.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 637 --><ScalarVariable name="nn.W2[21,4]" valueReference="636" description="weight from hidden neuron 4 to feedback LH.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 638 --><ScalarVariable name="nn.W2[21,5]" valueReference="637" description="weight from hidden neuron 5 to feedback LH.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 639 --><ScalarVariable name="nn.W2[21,6]" valueReference="638" description="weight from hidden neuron 6 to feedback LH.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 640 --><ScalarVariable name="nn.W2[21,7]" valueReference="639" description="weight from hidden neuron 7 to feedback LH.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 641 --><ScalarVariable name="nn.W2[21,8]" valueReference="640" description="weight from hidden neuron 8 to feedback LH.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 642 --><ScalarVariable name="nn.W2[21,9]" valueReference="641" description="weight from hidden neuron 9 to feedback LH.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 643 --><ScalarVariable name="nn.W2[21,10]" valueReference="642" description="weight from hidden neuron 10 to feedback LH.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 644 --><ScalarVariable name="nn.W2[21,11]" valueReference="643" description="weight from hidden neuron 11 to feedback LH.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 645 --><ScalarVariable name="nn.W2[21,12]" valueReference="644" description="weight from hidden neuron 12 to feedback LH.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 646 --><ScalarVariable name="nn.W2[22,1]" valueReference="645" description="weight from hidden neuron 1 to feedback RH.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 647 --><ScalarVariable name="nn.W2[22,2]" valueReference="646" description="weight from hidden neuron 2 to feedback RH.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 648 --><ScalarVariable name="nn.W2[22,3]" valueReference="647" description="weight from hidden neuron 3 to feedback RH.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 649 --><ScalarVariable name="nn.W2[22,4]" valueReference="648" description="weight from hidden neuron 4 to feedback RH.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 650 --><ScalarVariable name="nn.W2[22,5]" valueReference="649" description="weight from hidden neuron 5 to feedback RH.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 651 --><ScalarVariable name="nn.W2[22,6]" valueReference="650" description="weight from hidden neuron 6 to feedback RH.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 652 --><ScalarVariable name="nn.W2[22,7]" valueReference="651" description="weight from hidden neuron 7 to feedback RH.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 653 --><ScalarVariable name="nn.W2[22,8]" valueReference="652" description="weight from hidden neuron 8 to feedback RH.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 654 --><ScalarVariable name="nn.W2[22,9]" valueReference="653" description="weight from hidden neuron 9 to feedback RH.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 655 --><ScalarVariable name="nn.W2[22,10]" valueReference="654" description="weight from hidden neuron 10 to feedback RH.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 656 --><ScalarVariable name="nn.W2[22,11]" valueReference="655" description="weight from hidden neuron 11 to feedback RH.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 657 --><ScalarVariable name="nn.W2[22,12]" valueReference="656" description="weight from hidden neuron 12 to feedback RH.hip.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 658 --><ScalarVariable name="nn.W2[23,1]" valueReference="657" description="weight from hidden neuron 1 to feedback RH.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 659 --><ScalarVariable name="nn.W2[23,2]" valueReference="658" description="weight from hidden neuron 2 to feedback RH.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 660 --><ScalarVariable name="nn.W2[23,3]" valueReference="659" description="weight from hidden neuron 3 to feedback RH.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 661 --><ScalarVariable name="nn.W2[23,4]" valueReference="660" description="weight from hidden neuron 4 to feedback RH.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 662 --><ScalarVariable name="nn.W2[23,5]" valueReference="661" description="weight from hidden neuron 5 to feedback RH.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 663 --><ScalarVariable name="nn.W2[23,6]" valueReference="662" description="weight from hidden neuron 6 to feedback RH.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 664 --><ScalarVariable name="nn.W2[23,7]" valueReference="663" description="weight from hidden neuron 7 to feedback RH.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 665 --><ScalarVariable name="nn.W2[23,8]" valueReference="664" description="weight from hidden neuron 8 to feedback RH.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 666 --><ScalarVariable name="nn.W2[23,9]" valueReference="665" description="weight from hidden neuron 9 to feedback RH.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 667 --><ScalarVariable name="nn.W2[23,10]" valueReference="666" description="weight from hidden neuron 10 to feedback RH.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 668 --><ScalarVariable name="nn.W2[23,11]" valueReference="667" description="weight from hidden neuron 11 to feedback RH.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 669 --><ScalarVariable name="nn.W2[23,12]" valueReference="668" description="weight from hidden neuron 12 to feedback RH.hip.Fphi" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 670 --><ScalarVariable name="nn.W2[24,1]" valueReference="669" description="weight from hidden neuron 1 to feedback RH.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 671 --><ScalarVariable name="nn.W2[24,2]" valueReference="670" description="weight from hidden neuron 2 to feedback RH.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 672 --><ScalarVariable name="nn.W2[24,3]" valueReference="671" description="weight from hidden neuron 3 to feedback RH.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 673 --><ScalarVariable name="nn.W2[24,4]" valueReference="672" description="weight from hidden neuron 4 to feedback RH.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 674 --><ScalarVariable name="nn.W2[24,5]" valueReference="673" description="weight from hidden neuron 5 to feedback RH.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 675 --><ScalarVariable name="nn.W2[24,6]" valueReference="674" description="weight from hidden neuron 6 to feedback RH.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 676 --><ScalarVariable name="nn.W2[24,7]" valueReference="675" description="weight from hidden neuron 7 to feedback RH.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 677 --><ScalarVariable name="nn.W2[24,8]" valueReference="676" description="weight from hidden neuron 8 to feedback RH.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 678 --><ScalarVariable name="nn.W2[24,9]" valueReference="677" description="weight from hidden neuron 9 to feedback RH.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 679 --><ScalarVariable name="nn.W2[24,10]" valueReference="678" description="weight from hidden neuron 10 to feedback RH.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 680 --><ScalarVariable name="nn.W2[24,11]" valueReference="679" description="weight from hidden neuron 11 to feedback RH.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 681 --><ScalarVariable name="nn.W2[24,12]" valueReference="680" description="weight from hidden neuron 12 to feedback RH.hip.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 682 --><ScalarVariable name="nn.W2[25,1]" valueReference="681" description="weight from hidden neuron 1 to feedback RH.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 683 --><ScalarVariable name="nn.W2[25,2]" valueReference="682" description="weight from hidden neuron 2 to feedback RH.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 684 --><ScalarVariable name="nn.W2[25,3]" valueReference="683" description="weight from hidden neuron 3 to feedback RH.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 685 --><ScalarVariable name="nn.W2[25,4]" valueReference="684" description="weight from hidden neuron 4 to feedback RH.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 686 --><ScalarVariable name="nn.W2[25,5]" valueReference="685" description="weight from hidden neuron 5 to feedback RH.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 687 --><ScalarVariable name="nn.W2[25,6]" valueReference="686" description="weight from hidden neuron 6 to feedback RH.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 688 --><ScalarVariable name="nn.W2[25,7]" valueReference="687" description="weight from hidden neuron 7 to feedback RH.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 689 --><ScalarVariable name="nn.W2[25,8]" valueReference="688" description="weight from hidden neuron 8 to feedback RH.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 690 --><ScalarVariable name="nn.W2[25,9]" valueReference="689" description="weight from hidden neuron 9 to feedback RH.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 691 --><ScalarVariable name="nn.W2[25,10]" valueReference="690" description="weight from hidden neuron 10 to feedback RH.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 692 --><ScalarVariable name="nn.W2[25,11]" valueReference="691" description="weight from hidden neuron 11 to feedback RH.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 693 --><ScalarVariable name="nn.W2[25,12]" valueReference="692" description="weight from hidden neuron 12 to feedback RH.knee.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 694 --><ScalarVariable name="nn.W2[26,1]" valueReference="693" description="weight from hidden neuron 1 to feedback RH.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 695 --><ScalarVariable name="nn.W2[26,2]" valueReference="694" description="weight from hidden neuron 2 to feedback RH.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 696 --><ScalarVariable name="nn.W2[26,3]" valueReference="695" description="weight from hidden neuron 3 to feedback RH.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 697 --><ScalarVariable name="nn.W2[26,4]" valueReference="696" description="weight from hidden neuron 4 to feedback RH.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 698 --><ScalarVariable name="nn.W2[26,5]" valueReference="697" description="weight from hidden neuron 5 to feedback RH.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 699 --><ScalarVariable name="nn.W2[26,6]" valueReference="698" description="weight from hidden neuron 6 to feedback RH.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 700 --><ScalarVariable name="nn.W2[26,7]" valueReference="699" description="weight from hidden neuron 7 to feedback RH.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 701 --><ScalarVariable name="nn.W2[26,8]" valueReference="700" description="weight from hidden neuron 8 to feedback RH.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 702 --><ScalarVariable name="nn.W2[26,9]" valueReference="701" description="weight from hidden neuron 9 to feedback RH.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 703 --><ScalarVariable name="nn.W2[26,10]" valueReference="702" description="weight from hidden neuron 10 to feedback RH.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 704 --><ScalarVariable name="nn.W2[26,11]" valueReference="703" description="weight from hidden neuron 11 to feedback RH.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 705 --><ScalarVariable name="nn.W2[26,12]" valueReference="704" description="weight from hidden neuron 12 to feedback RH.knee.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 706 --><ScalarVariable name="nn.W2[27,1]" valueReference="705" description="weight from hidden neuron 1 to feedback RH.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 707 --><ScalarVariable name="nn.W2[27,2]" valueReference="706" description="weight from hidden neuron 2 to feedback RH.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 708 --><ScalarVariable name="nn.W2[27,3]" valueReference="707" description="weight from hidden neuron 3 to feedback RH.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 709 --><ScalarVariable name="nn.W2[27,4]" valueReference="708" description="weight from hidden neuron 4 to feedback RH.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 710 --><ScalarVariable name="nn.W2[27,5]" valueReference="709" description="weight from hidden neuron 5 to feedback RH.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 711 --><ScalarVariable name="nn.W2[27,6]" valueReference="710" description="weight from hidden neuron 6 to feedback RH.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 712 --><ScalarVariable name="nn.W2[27,7]" valueReference="711" description="weight from hidden neuron 7 to feedback RH.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 713 --><ScalarVariable name="nn.W2[27,8]" valueReference="712" description="weight from hidden neuron 8 to feedback RH.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 714 --><ScalarVariable name="nn.W2[27,9]" valueReference="713" description="weight from hidden neuron 9 to feedback RH.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 715 --><ScalarVariable name="nn.W2[27,10]" valueReference="714" description="weight from hidden neuron 10 to feedback RH.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 716 --><ScalarVariable name="nn.W2[27,11]" valueReference="715" description="weight from hidden neuron 11 to feedback RH.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 717 --><ScalarVariable name="nn.W2[27,12]" valueReference="716" description="weight from hidden neuron 12 to feedback RH.abd.Fr" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 718 --><ScalarVariable name="nn.W2[28,1]" valueReference="717" description="weight from hidden neuron 1 to feedback RH.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 719 --><ScalarVariable name="nn.W2[28,2]" valueReference="718" description="weight from hidden neuron 2 to feedback RH.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 720 --><ScalarVariable name="nn.W2[28,3]" valueReference="719" description="weight from hidden neuron 3 to feedback RH.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 721 --><ScalarVariable name="nn.W2[28,4]" valueReference="720" description="weight from hidden neuron 4 to feedback RH.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 722 --><ScalarVariable name="nn.W2[28,5]" valueReference="721" description="weight from hidden neuron 5 to feedback RH.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 723 --><ScalarVariable name="nn.W2[28,6]" valueReference="722" description="weight from hidden neuron 6 to feedback RH.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 724 --><ScalarVariable name="nn.W2[28,7]" valueReference="723" description="weight from hidden neuron 7 to feedback RH.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 725 --><ScalarVariable name="nn.W2[28,8]" valueReference="724" description="weight from hidden neuron 8 to feedback RH.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 726 --><ScalarVariable name="nn.W2[28,9]" valueReference="725" description="weight from hidden neuron 9 to feedback RH.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 727 --><ScalarVariable name="nn.W2[28,10]" valueReference="726" description="weight from hidden neuron 10 to feedback RH.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 728 --><ScalarVariable name="nn.W2[28,11]" valueReference="727" description="weight from hidden neuron 11 to feedback RH.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 729 --><ScalarVariable name="nn.W2[28,12]" valueReference="728" description="weight from hidden neuron 12 to feedback RH.abd.Fo" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 730 --><ScalarVariable name="nn.input_offset[1]" valueReference="729" description="subtracted from input gyro_x (in its units) before the network reads it" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 731 --><ScalarVariable name="nn.input_offset[2]" valueReference="730" description="subtracted from input gyro_y (in its units) before the network reads it" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 732 --><ScalarVariable name="nn.input_offset[3]" valueReference="731" description="subtracted from input gyro_z (in its units) before the network reads it" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 733 --><ScalarVariable name="nn.input_offset[4]" valueReference="732" description="subtracted from input flow[1].x (in its units) before the network reads it" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 734 --><ScalarVariable name="nn.input_offset[5]" valueReference="733" description="subtracted from input flow[1].y (in its units) before the network reads it" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 735 --><ScalarVariable name="nn.input_offset[6]" valueReference="734" description="subtracted from input flow[2].x (in its units) before the network reads it" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 736 --><ScalarVariable name="nn.input_offset[7]" valueReference="735" description="subtracted from input flow[2].y (in its units) before the network reads it" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 737 --><ScalarVariable name="nn.input_offset[8]" valueReference="736" description="subtracted from input flow[3].x (in its units) before the network reads it" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 738 --><ScalarVariable name="nn.input_offset[9]" valueReference="737" description="subtracted from input flow[3].y (in its units) before the network reads it" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 739 --><ScalarVariable name="nn.input_offset[10]" valueReference="738" description="subtracted from input flow[4].x (in its units) before the network reads it" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 740 --><ScalarVariable name="nn.input_offset[11]" valueReference="739" description="subtracted from input flow[4].y (in its units) before the network reads it" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 741 --><ScalarVariable name="nn.input_offset[12]" valueReference="740" description="subtracted from input LF.contact (in its units) before the network reads it" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 742 --><ScalarVariable name="nn.input_offset[13]" valueReference="741" description="subtracted from input RF.contact (in its units) before the network reads it" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 743 --><ScalarVariable name="nn.input_offset[14]" valueReference="742" description="subtracted from input LH.contact (in its units) before the network reads it" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 744 --><ScalarVariable name="nn.input_offset[15]" valueReference="743" description="subtracted from input RH.contact (in its units) before the network reads it" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 745 --><ScalarVariable name="nn.input_offset[16]" valueReference="744" description="subtracted from input LF.force (in its units) before the network reads it" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 746 --><ScalarVariable name="nn.input_offset[17]" valueReference="745" description="subtracted from input RF.force (in its units) before the network reads it" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 747 --><ScalarVariable name="nn.input_offset[18]" valueReference="746" description="subtracted from input LH.force (in its units) before the network reads it" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 748 --><ScalarVariable name="nn.input_offset[19]" valueReference="747" description="subtracted from input RH.force (in its units) before the network reads it" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 749 --><ScalarVariable name="nn.input_offset[20]" valueReference="748" description="subtracted from input LF.phase.sin (in its units) before the network reads it" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 750 --><ScalarVariable name="nn.input_offset[21]" valueReference="749" description="subtracted from input LF.phase.cos (in its units) before the network reads it" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 751 --><ScalarVariable name="nn.input_offset[22]" valueReference="750" description="subtracted from input RF.phase.sin (in its units) before the network reads it" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 752 --><ScalarVariable name="nn.input_offset[23]" valueReference="751" description="subtracted from input RF.phase.cos (in its units) before the network reads it" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 753 --><ScalarVariable name="nn.input_offset[24]" valueReference="752" description="subtracted from input LH.phase.sin (in its units) before the network reads it" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 754 --><ScalarVariable name="nn.input_offset[25]" valueReference="753" description="subtracted from input LH.phase.cos (in its units) before the network reads it" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 755 --><ScalarVariable name="nn.input_offset[26]" valueReference="754" description="subtracted from input RH.phase.sin (in its units) before the network reads it" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 756 --><ScalarVariable name="nn.input_offset[27]" valueReference="755" description="subtracted from input RH.phase.cos (in its units) before the network reads it" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 757 --><ScalarVariable name="nn.input_scale[1]" valueReference="756" description="input gyro_x, less its offset, is divided by this before the network reads it (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- index 758 --><ScalarVariable name="nn.input_scale[2]" valueReference="757" description="input gyro_y, less its offset, is divided by this before the network reads it (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- index 759 --><ScalarVariable name="nn.input_scale[3]" valueReference="758" description="input gyro_z, less its offset, is divided by this before the network reads it (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- index 760 --><ScalarVariable name="nn.input_scale[4]" valueReference="759" description="input flow[1].x, less its offset, is divided by this before the network reads it (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- index 761 --><ScalarVariable name="nn.input_scale[5]" valueReference="760" description="input flow[1].y, less its offset, is divided by this before the network reads it (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- index 762 --><ScalarVariable name="nn.input_scale[6]" valueReference="761" description="input flow[2].x, less its offset, is divided by this before the network reads it (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- index 763 --><ScalarVariable name="nn.input_scale[7]" valueReference="762" description="input flow[2].y, less its offset, is divided by this before the network reads it (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- index 764 --><ScalarVariable name="nn.input_scale[8]" valueReference="763" description="input flow[3].x, less its offset, is divided by this before the network reads it (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- index 765 --><ScalarVariable name="nn.input_scale[9]" valueReference="764" description="input flow[3].y, less its offset, is divided by this before the network reads it (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- index 766 --><ScalarVariable name="nn.input_scale[10]" valueReference="765" description="input flow[4].x, less its offset, is divided by this before the network reads it (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- index 767 --><ScalarVariable name="nn.input_scale[11]" valueReference="766" description="input flow[4].y, less its offset, is divided by this before the network reads it (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- index 768 --><ScalarVariable name="nn.input_scale[12]" valueReference="767" description="input LF.contact, less its offset, is divided by this before the network reads it (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- index 769 --><ScalarVariable name="nn.input_scale[13]" valueReference="768" description="input RF.contact, less its offset, is divided by this before the network reads it (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- index 770 --><ScalarVariable name="nn.input_scale[14]" valueReference="769" description="input LH.contact, less its offset, is divided by this before the network reads it (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- index 771 --><ScalarVariable name="nn.input_scale[15]" valueReference="770" description="input RH.contact, less its offset, is divided by this before the network reads it (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- index 772 --><ScalarVariable name="nn.input_scale[16]" valueReference="771" description="input LF.force, less its offset, is divided by this before the network reads it (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- index 773 --><ScalarVariable name="nn.input_scale[17]" valueReference="772" description="input RF.force, less its offset, is divided by this before the network reads it (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- index 774 --><ScalarVariable name="nn.input_scale[18]" valueReference="773" description="input LH.force, less its offset, is divided by this before the network reads it (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- index 775 --><ScalarVariable name="nn.input_scale[19]" valueReference="774" description="input RH.force, less its offset, is divided by this before the network reads it (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- index 776 --><ScalarVariable name="nn.input_scale[20]" valueReference="775" description="input LF.phase.sin, less its offset, is divided by this before the network reads it (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- index 777 --><ScalarVariable name="nn.input_scale[21]" valueReference="776" description="input LF.phase.cos, less its offset, is divided by this before the network reads it (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- index 778 --><ScalarVariable name="nn.input_scale[22]" valueReference="777" description="input RF.phase.sin, less its offset, is divided by this before the network reads it (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- index 779 --><ScalarVariable name="nn.input_scale[23]" valueReference="778" description="input RF.phase.cos, less its offset, is divided by this before the network reads it (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- index 780 --><ScalarVariable name="nn.input_scale[24]" valueReference="779" description="input LH.phase.sin, less its offset, is divided by this before the network reads it (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- index 781 --><ScalarVariable name="nn.input_scale[25]" valueReference="780" description="input LH.phase.cos, less its offset, is divided by this before the network reads it (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- index 782 --><ScalarVariable name="nn.input_scale[26]" valueReference="781" description="input RH.phase.sin, less its offset, is divided by this before the network reads it (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- index 783 --><ScalarVariable name="nn.input_scale[27]" valueReference="782" description="input RH.phase.cos, less its offset, is divided by this before the network reads it (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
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
