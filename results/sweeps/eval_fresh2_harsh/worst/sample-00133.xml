<!--
  prescribed sweep 'held-out, a second fresh seed: held-out: the harsh family with torque limits, one frozen design' (eval_fresh2_harsh.toml), sample 133 of 360, seed 2301
  sampled parameters: mass_scale = 1.8859036581844537, com_shift_1_x = 0.003141013154243394, com_shift_1_y = -0.013017309821980873, com_shift_1_z = -0.00333654282377578, com_shift_2_x = 0.009247865689305627, com_shift_2_y = -0.01821428948657232, com_shift_2_z = 0.001819925413255489, com_shift_3_x = 0.0032409851768879228, com_shift_3_y = 0.005402542469037645, com_shift_3_z = -0.0004323083006682827, payload_mass = 1.2373448913765506, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 1.772915923638909, plant.disturbance_scale = 2.8680883155277677, plant.frequency_scale = 1.8990829441463852, loop.noise_q = 1e-05, loop.noise_qd = 1e-05, loop.delay_steps = 0.0, loop.torque_limit = 200.0
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 1.772915923638909
       disturbance_scale = 2.8680883155277677
       frequency_scale = 1.8990829441463852
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 1e-05, noise_qd = 1e-05, delay_steps = 0, torque_limit = 200.0, control_period = 1, seed = 4110917575387751, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 133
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
      <inertial pos="0.003141013154243394 -0.013017309821980873 0.22166345717622424" mass="37.71807316368908" diaginertia="0.6968414016991556 0.6968414016991556 0.12069783412380504" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.3092478656893056 -0.01821428948657232 0.001819925413255489" mass="28.288554872766806" diaginertia="0.0353606935909585 0.8663369929784834 0.8663369929784834" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.3215125954889537 0.005069905057003232 -0.0004056908487631044" mass="20.09638147322109" fullinertia="0.015121337618909422 0.6755736245121683 0.6756072988457935 0.0018616349199462319 -0.00014896694164257982 2.7119655629885546e-06" />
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
