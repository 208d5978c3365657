<!--
  prescribed sweep 'harsh: far plants and an imperfect loop' (sweep_harsh.toml), sample 368 of 1080, seed 7
  sampled parameters: mass_scale = 1.9574438095278555, com_shift_1_x = 0.010403191419987013, com_shift_1_y = 0.008001972198039078, com_shift_1_z = 0.006453977147402598, com_shift_2_x = -0.0020111351567471806, com_shift_2_y = -0.0029927530198341225, com_shift_2_z = 0.00515835997554145, com_shift_3_x = 0.007786406721962611, com_shift_3_y = -0.0002943414541628576, com_shift_3_z = 0.0013563838363392494, payload_mass = 4.791965107582282, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 0.5293825383374396, plant.disturbance_scale = 0.030105527244025154, plant.frequency_scale = 1.7838264828432324, loop.noise_q = 3e-07, loop.noise_qd = 1e-05, loop.delay_steps = 2.0, loop.torque_limit = 200.0, pp_itsmc_robust.plant_gain_min = 0.28
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.5293825383374396
       disturbance_scale = 0.030105527244025154
       frequency_scale = 1.7838264828432324
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 3e-07, noise_qd = 1e-05, delay_steps = 2, torque_limit = 200.0, control_period = 1, seed = 3243300461643723, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 368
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
      <inertial pos="0.010403191419987013 0.008001972198039078 0.2314539771474026" mass="39.14887619055711" diaginertia="0.7232754876205426 0.7232754876205426 0.12527640380978275" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.2979888648432528 -0.0029927530198341225 0.00515835997554145" mass="29.36165714291783" diaginertia="0.03670207142864729 0.8992007500018585 0.8992007500018585" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.36525395050721815 -0.00023645543929555701 0.0010896335916636976" mass="24.366403202860837" fullinertia="0.01566696632988423 0.9237795748875521 0.923772826062379 -0.00033110319426276193 0.001525789230523467 1.536899826665453e-06" />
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
