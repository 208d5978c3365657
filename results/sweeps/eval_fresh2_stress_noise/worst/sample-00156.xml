<!--
  prescribed sweep "held-out, a second fresh seed: stress: noise larger than the design's figures" (eval_fresh2_stress_noise.toml), sample 156 of 320, seed 2303
  sampled parameters: mass_scale = 1.9657899994116423, com_shift_1_x = 0.003675813121498466, com_shift_1_y = -0.01162270352284519, com_shift_1_z = 0.001073725884373282, com_shift_2_x = 0.003926055119653246, com_shift_2_y = -0.005327202534206968, com_shift_2_z = -0.004522545575613654, com_shift_3_x = -0.0012074196732673517, com_shift_3_y = -0.005912267356646218, com_shift_3_z = 0.0024322001656966854, payload_mass = 2.40891125827544, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 0.7827794359846311, plant.disturbance_scale = 1.304098591003636, plant.frequency_scale = 1.977700765246268, loop.delay_steps = 2.0, loop.torque_limit = 200.0, loop.noise_q = 0.0001, loop.noise_qd = 0.0001
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.7827794359846311
       disturbance_scale = 1.304098591003636
       frequency_scale = 1.977700765246268
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 0.0001, noise_qd = 0.0001, delay_steps = 2, torque_limit = 200.0, control_period = 1, seed = 1649034049268976, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 156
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
      <inertial pos="0.003675813121498466 -0.01162270352284519 0.2260737258843733" mass="39.31579998823285" diaginertia="0.7263594047826019 0.7263594047826019 0.1258105599623451" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.30392605511965326 -0.005327202534206968 -0.004522545575613654" mass="29.486849991174637" diaginertia="0.036858562488968294 0.9030347809797231 0.9030347809797231" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.3316737218758262 -0.005266857957233527 0.002166690378418694" mass="22.066811252391865" fullinertia="0.01581402579734656 0.7923055569565551 0.7923678736785231 -0.0038215370371037865 0.0015721114175277025 3.0858280400072005e-05" />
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
