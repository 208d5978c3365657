<!--
  prescribed sweep 'held-out: the harsh family with torque limits, one frozen design' (eval_harsh.toml), sample 196 of 360, seed 1901
  sampled parameters: mass_scale = 0.6036598408172388, com_shift_1_x = 0.021613221919142327, com_shift_1_y = -0.000420039331843775, com_shift_1_z = -0.023882847606810757, com_shift_2_x = 0.013806272573829555, com_shift_2_y = -0.010694788984202086, com_shift_2_z = -0.010929622449741931, com_shift_3_x = 0.009554424668462173, com_shift_3_y = 0.013595536180374599, com_shift_3_z = -0.01426161964386781, payload_mass = 0.28493052044095746, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 0.8432362645353282, plant.disturbance_scale = 0.6839966745019936, plant.frequency_scale = 0.6742471646719798, loop.noise_q = 1e-06, loop.noise_qd = 0.0001, loop.delay_steps = 2.0, loop.torque_limit = 300.0
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.8432362645353282
       disturbance_scale = 0.6839966745019936
       frequency_scale = 0.6742471646719798
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 1e-06, noise_qd = 0.0001, delay_steps = 2, torque_limit = 300.0, control_period = 1, seed = 4426067854347469, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 196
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
      <inertial pos="0.021613221919142327 -0.000420039331843775 0.20111715239318925" mass="12.073196816344776" diaginertia="0.22305231118196972 0.22305231118196972 0.03863422981230328" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.31380627257382954 -0.010694788984202086 -0.010929622449741931" mass="9.054897612258582" diaginertia="0.011318622015323227 0.27730623937541904 0.27730623937541904" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.32264568943581984 0.012982744046811157 -0.013618805104324195" mass="6.321528928613345" fullinertia="0.0049349120398029965 0.2065208902736978 0.20651584163197784 0.0010744104685857397 -0.001127048851995877 5.275629841104962e-05" />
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
