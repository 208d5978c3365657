<!--
  prescribed sweep "17-bit encoder, q' estimated, 1 ms" (sweep_encoder.toml), sample 251 of 400, seed 17
  sampled parameters: mass_scale = 1.6430042891325438, com_shift_1_x = -0.020804254990510907, com_shift_1_y = -0.0013209828989695362, com_shift_1_z = 0.00042785020611301475, com_shift_2_x = 0.0059506340905229865, com_shift_2_y = -0.00039564634730868256, com_shift_2_z = -0.012270099090992559, com_shift_3_x = -0.006557531363445877, com_shift_3_y = -0.006088743094492122, com_shift_3_z = -0.0016727893242593534, payload_mass = 3.301150404787763, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 0.857817274112905, plant.disturbance_scale = 2.811322210750693, plant.frequency_scale = 0.9405711532937059, loop.encoder_counts = 131072.0, loop.qd_estimator = 1.0, pp_itsmc_robust.plant_gain_min = 0.28
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.857817274112905
       disturbance_scale = 2.811322210750693
       frequency_scale = 0.9405711532937059
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 0.0, noise_qd = 0.0, delay_steps = 0, control_period = 1, seed = 2128542457993699, encoder_counts = 131072, qd_estimator = 'levant', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 251
-->
<mujoco model="arm3dof">
  <compiler angle="radian" inertiafromgeom="false" autolimits="false" />
  <option timestep="0.001">
    <flag contact="disable" autoreset="disable" />
  </option>
  <size nuserdata="371" nkey="1" />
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
      <inertial pos="-0.020804254990510907 -0.0013209828989695362 0.22542785020611303" mass="32.86008578265088" diaginertia="0.6070900848344749 0.6070900848344749 0.1051522745044828" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.305950634090523 -0.00039564634730868256 -0.012270099090992559" mass="24.645064336988156" diaginertia="0.030806330421235196 0.7547550953202623 0.7547550953202623" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.3447314354802638 -0.00507005879955945 -0.0013929213470908765" mass="19.7311932961132" fullinertia="0.013253633660130637 0.7578108733541997 0.7579050889181075 -0.005130861574782735 -0.0014096259824647782 -2.7997519514121836e-05" />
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
