<!--
  prescribed sweep "stress: noise larger than the design's figures" (eval_stress_noise.toml), sample 237 of 320, seed 1903
  sampled parameters: mass_scale = 1.8932493193956392, com_shift_1_x = 0.000798298185926463, com_shift_1_y = -0.0018243348300032653, com_shift_1_z = -0.006293954828798236, com_shift_2_x = -0.005007160656847642, com_shift_2_y = 0.00900095198033532, com_shift_2_z = -0.013896382594978504, com_shift_3_x = -0.0029792763944022707, com_shift_3_y = -0.0069811185171996, com_shift_3_z = -0.015218036882980741, payload_mass = 3.3808373090505146, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 0.5258140084238538, plant.disturbance_scale = 0.1794367284610967, plant.frequency_scale = 0.7284442846831551, loop.delay_steps = 2.0, loop.torque_limit = 200.0, loop.noise_q = 0.0001, loop.noise_qd = 0.0002
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.5258140084238538
       disturbance_scale = 0.1794367284610967
       frequency_scale = 0.7284442846831551
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 0.0001, noise_qd = 0.0002, delay_steps = 2, torque_limit = 200.0, control_period = 1, seed = 819921984551843, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 237
-->
<mujoco model="arm3dof">
  <compiler angle="radian" inertiafromgeom="false" autolimits="false" />
  <option timestep="0.001">
    <flag contact="disable" autoreset="disable" />
  </option>
  <size nuserdata="395" nkey="1" />
  <default>
    <joint limited="false" />
    <geom contype="0" conaffinity="0" group="1" density="0" />
    <general ctrllimited="false" />
  </default>
  <asset>
    <material name="base_mat" rgba="0.25 0.25 0.28 1" />
    <material name="link1_mat" rgba="0.8 0.45 0.15 1" />
    <material name="link2_mat" rgba="0.2 0.45 0.8 1" />
    <material name="link3_mat" rgba="0.25 0.7 0.35 1" />
    <material name="joint_mat" rgba="0.15 0.15 0.15 1" />
    <material name="ee_mat" rgba="0.9 0.1 0.1 1" />
  </asset>
  <worldbody>
    <geom name="base_plate" size="0.14 0.01" pos="0 0 0.01" type="cylinder" material="base_mat" />
    <body name="link1">
      <inertial pos="0.000798298185926463 -0.0018243348300032653 0.21870604517120176" mass="37.864986387912786" diaginertia="0.6995556235166887 0.6995556235166887 0.12116795644132092" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.29499283934315235 0.00900095198033532 -0.013896382594978504" mass="28.398739790934588" diaginertia="0.03549842473866823 0.8697114060973717 0.8697114060973717" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.3429270772700714 -0.0059233640085810295 -0.01291225349230516" mass="22.31333050300691" fullinertia="0.015950129603297752 0.8395379970960363 0.8390134688298907 -0.006067441791219441 -0.013226326517252024 -0.0003047553418931531" />
          <joint name="joint3" axis="0 -1 0" />
          <geom name="joint3_geom" size="0.06 0.06" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
          <geom name="link3_geom" size="0.04 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link3_mat" />
          <site name="end_effector" size="0.025" pos="0.6 0 0" material="ee_mat" />
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <general name="motor1" joint="joint1" />
    <general name="motor2" joint="joint2" />
    <general name="motor3" joint="joint3" />
  </actuator>
  <keyframe>
    <key name="home" qpos="0.23 0.6 -1.2" />
  </keyframe>
</mujoco>
