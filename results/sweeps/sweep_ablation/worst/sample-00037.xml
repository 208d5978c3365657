<!--
  prescribed sweep 'ablation of pp_itsmc_robust' (sweep_ablation.toml), sample 37 of 1792, seed 13
  sampled parameters: mass_scale = 1.7659689730608712, com_shift_1_x = -0.014600526174514723, com_shift_1_y = -0.020315800895928753, com_shift_1_z = 0.015172993077614256, com_shift_2_x = -0.004322114414683428, com_shift_2_y = -0.009106494689673008, com_shift_2_z = -0.007357690836172555, com_shift_3_x = 0.003482084922609919, com_shift_3_y = 0.00017863250737364954, com_shift_3_z = 0.012593765321283798, payload_mass = 4.288566031993502, damping = 0.0, armature = 0.0, frictionloss = 0.0, friction_scale = 0.9229480711544944, disturbance_scale = 2.0056131169442493, frequency_scale = 0.510279452432027, noise_q = 0.0, noise_qd = 0.0001, delay_steps = 0.0, torque_limit = 200.0, control_period = 1.0, encoder_bits = 0.0, qd_estimator = 0.0, robust_ablation = 2.0
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.9229480711544944
       disturbance_scale = 2.0056131169442493
       frequency_scale = 0.510279452432027
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 0.0, noise_qd = 0.0001, delay_steps = 0, control_period = 1, seed = 150572065556681, torque_limit = 200.0
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 37
-->
<mujoco model="arm3dof">
  <compiler angle="radian" inertiafromgeom="false" autolimits="false" />
  <option timestep="0.001">
    <flag contact="disable" autoreset="disable" />
  </option>
  <size nuserdata="323" nkey="1" />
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
      <inertial pos="-0.014600526174514723 -0.020315800895928753 0.24017299307761425" mass="35.31937946121742" diaginertia="0.6525255355459919 0.6525255355459919 0.11302201427589575" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.29567788558531655 -0.009106494689673008 -0.007357690836172555" mass="26.489534595913067" diaginertia="0.033111918244891334 0.8112419969998377 0.8112419969998377" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.3614200218699813 0.00014372871767762336 0.010133014236736019" mass="21.948255762602216" fullinertia="0.014675137825252446 0.8407888899130753 0.8402417240869268 0.0001827707062749625 0.01288551236431734 -7.762672221108179e-06" />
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
