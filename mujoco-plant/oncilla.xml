<!-- The Oncilla quadruped, generated from physics_ode::RobotSpec by physics_ode::mjcf: do not edit; regenerate. -->
<mujoco model="oncilla">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.0015" gravity="0 0 -9.81" integrator="implicitfast"/>
  <default>
    <joint solreflimit="0.003 1"/>
    <equality solref="0.003 1"/>
  </default>
  <custom>
    <numeric name="oncilla.knee_min" data="0.9599310885968813"/>
    <numeric name="oncilla.knee_max" data="2.181661564992912"/>
    <numeric name="oncilla.knee_speed" data="12"/>
    <numeric name="oncilla.hip_gain" data="100"/>
    <numeric name="oncilla.hip_speed" data="8"/>
    <numeric name="oncilla.abd_gain" data="100"/>
    <numeric name="oncilla.abd_speed" data="6"/>
    <numeric name="oncilla.foot_radius" data="0.012"/>
    <numeric name="oncilla.total_mass" data="5.1"/>
    <numeric name="oncilla.femur_length" data="0.07"/>
    <numeric name="oncilla.tibia_length" data="0.075"/>
    <numeric name="oncilla.distal_length" data="0.06"/>
    <numeric name="oncilla.hip_range" data="0.9"/>
    <numeric name="oncilla.abd_range" data="0.25"/>
  </custom>
  <worldbody>
    <geom name="floor" type="plane" size="0 0 1" contype="0" conaffinity="1" friction="1 0.005 0.0001" solref="0.003 1"/>
    <body name="trunk" pos="0 0 0.21660212555644717">
      <freejoint name="trunk"/>
      <inertial pos="0 0 0" mass="3.9" diaginertia="0.00949 0.03042 0.03757"/>
      <geom name="trunk" type="box" size="0.15 0.08 0.03" contype="1" conaffinity="0" solref="0.003 1"/>
      <site name="imu" pos="0 0 0"/>
      <body name="LF.femur" pos="0.12 0.11 -0.02">
        <joint name="LF.abduction" axis="1 0 0" range="-0.25 0.25"/>
        <joint name="LF.hip" axis="0 -1 0" range="-0.9 0.9"/>
        <inertial pos="-0.01171159707297352 0 -0.032982396729169305" mass="0.14" fullinertia="0.00005465768640382348 0.00006066666666666668 0.000013008980262843213 0 -0.000016922591319692926 0"/>
        <geom type="capsule" fromto="0 0 0 -0.02342319414594704 0 -0.06596479345833861" size="0.01" contype="0" conaffinity="0" mass="0"/>
        <body name="LF.tibia" pos="-0.02342319414594704 0 -0.06596479345833861">
          <joint name="LF.knee" axis="0 -1 0" range="0 1.2217304763960308" stiffness="7" springref="-0.04285714285714286" damping="0.05"/>
          <inertial pos="0.02175010884980796 0 -0.030548040281194885" mass="0.08" fullinertia="0.000027557680468098448 0.0000395 0.000015942319531901553 0 0.000016772994591916724 0"/>
          <geom type="capsule" fromto="0 0 0 0.04350021769961592 0 -0.06109608056238977" size="0.01" contype="0" conaffinity="0" mass="0"/>
          <body name="LF.distal" pos="0.04350021769961592 0 -0.06109608056238977">
            <joint name="LF.ankle" axis="0 1 0"/>
            <inertial pos="-0.010038511776834444 0 -0.0282706257678594" mass="0.08" fullinertia="0.00002353669132082204 0.000026 0.000006463308679177963 0 -0.000006937211348445544 0"/>
            <geom type="capsule" fromto="0 0 0 -0.020077023553668888 0 -0.0565412515357188" size="0.01" contype="0" conaffinity="0" mass="0"/>
            <geom name="LF.foot" type="sphere" size="0.012" pos="-0.020077023553668888 0 -0.0565412515357188" mass="0" contype="1" conaffinity="0" friction="1 0.005 0.0001" solref="0.003 1"/>
          </body>
        </body>
      </body>
      <body name="RF.femur" pos="0.12 -0.11 -0.02">
        <joint name="RF.abduction" axis="-1 0 0" range="-0.25 0.25"/>
        <joint name="RF.hip" axis="0 -1 0" range="-0.9 0.9"/>
        <inertial pos="-0.01171159707297352 0 -0.032982396729169305" mass="0.14" fullinertia="0.00005465768640382348 0.00006066666666666668 0.000013008980262843213 0 -0.000016922591319692926 0"/>
        <geom type="capsule" fromto="0 0 0 -0.02342319414594704 0 -0.06596479345833861" size="0.01" contype="0" conaffinity="0" mass="0"/>
        <body name="RF.tibia" pos="-0.02342319414594704 0 -0.06596479345833861">
          <joint name="RF.knee" axis="0 -1 0" range="0 1.2217304763960308" stiffness="7" springref="-0.04285714285714286" damping="0.05"/>
          <inertial pos="0.02175010884980796 0 -0.030548040281194885" mass="0.08" fullinertia="0.000027557680468098448 0.0000395 0.000015942319531901553 0 0.000016772994591916724 0"/>
          <geom type="capsule" fromto="0 0 0 0.04350021769961592 0 -0.06109608056238977" size="0.01" contype="0" conaffinity="0" mass="0"/>
          <body name="RF.distal" pos="0.04350021769961592 0 -0.06109608056238977">
            <joint name="RF.ankle" axis="0 1 0"/>
            <inertial pos="-0.010038511776834444 0 -0.0282706257678594" mass="0.08" fullinertia="0.00002353669132082204 0.000026 0.000006463308679177963 0 -0.000006937211348445544 0"/>
            <geom type="capsule" fromto="0 0 0 -0.020077023553668888 0 -0.0565412515357188" size="0.01" contype="0" conaffinity="0" mass="0"/>
            <geom name="RF.foot" type="sphere" size="0.012" pos="-0.020077023553668888 0 -0.0565412515357188" mass="0" contype="1" conaffinity="0" friction="1 0.005 0.0001" solref="0.003 1"/>
          </body>
        </body>
      </body>
      <body name="LH.femur" pos="-0.12 0.11 -0.02">
        <joint name="LH.abduction" axis="1 0 0" range="-0.25 0.25"/>
        <joint name="LH.hip" axis="0 -1 0" range="-0.9 0.9"/>
        <inertial pos="-0.01171159707297352 0 -0.032982396729169305" mass="0.14" fullinertia="0.00005465768640382348 0.00006066666666666668 0.000013008980262843213 0 -0.000016922591319692926 0"/>
        <geom type="capsule" fromto="0 0 0 -0.02342319414594704 0 -0.06596479345833861" size="0.01" contype="0" conaffinity="0" mass="0"/>
        <body name="LH.tibia" pos="-0.02342319414594704 0 -0.06596479345833861">
          <joint name="LH.knee" axis="0 -1 0" range="0 1.2217304763960308" stiffness="7" springref="-0.04285714285714286" damping="0.05"/>
          <inertial pos="0.02175010884980796 0 -0.030548040281194885" mass="0.08" fullinertia="0.000027557680468098448 0.0000395 0.000015942319531901553 0 0.000016772994591916724 0"/>
          <geom type="capsule" fromto="0 0 0 0.04350021769961592 0 -0.06109608056238977" size="0.01" contype="0" conaffinity="0" mass="0"/>
          <body name="LH.distal" pos="0.04350021769961592 0 -0.06109608056238977">
            <joint name="LH.ankle" axis="0 1 0"/>
            <inertial pos="-0.010038511776834444 0 -0.0282706257678594" mass="0.08" fullinertia="0.00002353669132082204 0.000026 0.000006463308679177963 0 -0.000006937211348445544 0"/>
            <geom type="capsule" fromto="0 0 0 -0.020077023553668888 0 -0.0565412515357188" size="0.01" contype="0" conaffinity="0" mass="0"/>
            <geom name="LH.foot" type="sphere" size="0.012" pos="-0.020077023553668888 0 -0.0565412515357188" mass="0" contype="1" conaffinity="0" friction="1 0.005 0.0001" solref="0.003 1"/>
          </body>
        </body>
      </body>
      <body name="RH.femur" pos="-0.12 -0.11 -0.02">
        <joint name="RH.abduction" axis="-1 0 0" range="-0.25 0.25"/>
        <joint name="RH.hip" axis="0 -1 0" range="-0.9 0.9"/>
        <inertial pos="-0.01171159707297352 0 -0.032982396729169305" mass="0.14" fullinertia="0.00005465768640382348 0.00006066666666666668 0.000013008980262843213 0 -0.000016922591319692926 0"/>
        <geom type="capsule" fromto="0 0 0 -0.02342319414594704 0 -0.06596479345833861" size="0.01" contype="0" conaffinity="0" mass="0"/>
        <body name="RH.tibia" pos="-0.02342319414594704 0 -0.06596479345833861">
          <joint name="RH.knee" axis="0 -1 0" range="0 1.2217304763960308" stiffness="7" springref="-0.04285714285714286" damping="0.05"/>
          <inertial pos="0.02175010884980796 0 -0.030548040281194885" mass="0.08" fullinertia="0.000027557680468098448 0.0000395 0.000015942319531901553 0 0.000016772994591916724 0"/>
          <geom type="capsule" fromto="0 0 0 0.04350021769961592 0 -0.06109608056238977" size="0.01" contype="0" conaffinity="0" mass="0"/>
          <body name="RH.distal" pos="0.04350021769961592 0 -0.06109608056238977">
            <joint name="RH.ankle" axis="0 1 0"/>
            <inertial pos="-0.010038511776834444 0 -0.0282706257678594" mass="0.08" fullinertia="0.00002353669132082204 0.000026 0.000006463308679177963 0 -0.000006937211348445544 0"/>
            <geom type="capsule" fromto="0 0 0 -0.020077023553668888 0 -0.0565412515357188" size="0.01" contype="0" conaffinity="0" mass="0"/>
            <geom name="RH.foot" type="sphere" size="0.012" pos="-0.020077023553668888 0 -0.0565412515357188" mass="0" contype="1" conaffinity="0" friction="1 0.005 0.0001" solref="0.003 1"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <equality>
    <joint name="LF.pantograph" joint1="LF.ankle" joint2="LF.knee" polycoef="0 1 0 0 0"/>
    <joint name="RF.pantograph" joint1="RF.ankle" joint2="RF.knee" polycoef="0 1 0 0 0"/>
    <joint name="LH.pantograph" joint1="LH.ankle" joint2="LH.knee" polycoef="0 1 0 0 0"/>
    <joint name="RH.pantograph" joint1="RH.ankle" joint2="RH.knee" polycoef="0 1 0 0 0"/>
  </equality>
  <actuator>
    <position name="LF.hip" joint="LF.hip" kp="100" kv="1" forcerange="-3 3" ctrlrange="-0.9 0.9"/>
    <position name="LF.abduction" joint="LF.abduction" kp="100" kv="1" forcerange="-3 3" ctrlrange="-0.25 0.25"/>
    <position name="RF.hip" joint="RF.hip" kp="100" kv="1" forcerange="-3 3" ctrlrange="-0.9 0.9"/>
    <position name="RF.abduction" joint="RF.abduction" kp="100" kv="1" forcerange="-3 3" ctrlrange="-0.25 0.25"/>
    <position name="LH.hip" joint="LH.hip" kp="100" kv="1" forcerange="-3 3" ctrlrange="-0.9 0.9"/>
    <position name="LH.abduction" joint="LH.abduction" kp="100" kv="1" forcerange="-3 3" ctrlrange="-0.25 0.25"/>
    <position name="RH.hip" joint="RH.hip" kp="100" kv="1" forcerange="-3 3" ctrlrange="-0.9 0.9"/>
    <position name="RH.abduction" joint="RH.abduction" kp="100" kv="1" forcerange="-3 3" ctrlrange="-0.25 0.25"/>
  </actuator>
  <sensor>
    <gyro name="gyro" site="imu"/>
  </sensor>
</mujoco>
