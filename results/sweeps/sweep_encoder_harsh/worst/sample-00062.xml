<!--
  prescribed sweep "17-bit encoder and q' estimated, with sweep_harsh's noise and delay" (sweep_encoder_harsh.toml), sample 62 of 480, seed 21
  sampled parameters: mass_scale = 1.8493485057744616, com_shift_1_x = 0.006837018942163404, com_shift_1_y = 0.004553359157393023, com_shift_1_z = 0.006695113658810843, com_shift_2_x = 0.007235354909306156, com_shift_2_y = 0.0038172883577865064, com_shift_2_z = -0.00045845741950737275, com_shift_3_x = 0.00314329011340826, com_shift_3_y = 0.0050306097414907795, com_shift_3_z = 0.0024051036744585723, payload_mass = 4.482050172168145, damping = 0.0, armature = 0.0, frictionloss = 0.0, friction_scale = 0.7084830628912737, disturbance_scale = 2.9848668332285087, frequency_scale = 0.7042870694687515, noise_q = 0.0, noise_qd = 0.0, delay_steps = 2.0, torque_limit = inf, control_period = 1.0, encoder_bits = 17.0, qd_estimator = 1.0, robust_ablation = 0.0
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.7084830628912737
       disturbance_scale = 2.9848668332285087
       frequency_scale = 0.7042870694687515
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 0.0, noise_qd = 0.0, delay_steps = 2, control_period = 1, seed = 71295679127908, encoder_counts = 131072, qd_estimator = 'difference'
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 62
-->
<mujoco model="arm3dof">
  <compiler angle="radian" inertiafromgeom="false" autolimits="false" />
  <option timestep="0.001">
    <flag contact="disable" autoreset="disable" />
  </option>
  <size nuserdata="353" nkey="1" />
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
      <inertial pos="0.006837018942163404 0.004553359157393023 0.23169511365881085" mass="36.986970115489235" diaginertia="0.6833342728836636 0.6833342728836636 0.11835830436956554" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.30723535490930615 0.0038172883577865064 -0.00045845741950737275" mass="27.740227586616925" diaginertia="0.03467528448327115 0.8495444698401433 0.8495444698401433" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.3610538743214402 0.004049242168011835 0.0019359178543974737" mass="22.97553522991276" fullinertia="0.01490695691057712 0.8801470069022159 0.8802174381700736 0.005387624688338836 0.0025757903316681293 -4.3650001845933444e-05" />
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
