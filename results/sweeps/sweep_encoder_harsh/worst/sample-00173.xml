<!--
  prescribed sweep "17-bit encoder and q' estimated, with sweep_harsh's noise and delay" (sweep_encoder_harsh.toml), sample 173 of 480, seed 21
  sampled parameters: mass_scale = 1.9563742499914412, com_shift_1_x = 0.0019208949562174633, com_shift_1_y = -0.0017930881822101948, com_shift_1_z = 0.0003855664794308269, com_shift_2_x = -0.0016283206083141037, com_shift_2_y = 0.018603374581112418, com_shift_2_z = -0.01650013240767998, com_shift_3_x = 0.014522744029314083, com_shift_3_y = 0.0030932799489330923, com_shift_3_z = -0.018540858737494857, payload_mass = 3.0417576567626927, damping = 0.0, armature = 0.0, frictionloss = 0.0, friction_scale = 1.495183063555783, disturbance_scale = 1.115890892910661, frequency_scale = 0.9291665747643564, noise_q = 3e-07, noise_qd = 0.0, delay_steps = 2.0, torque_limit = inf, control_period = 1.0, encoder_bits = 17.0, qd_estimator = 1.0, robust_ablation = 0.0
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 1.495183063555783
       disturbance_scale = 1.115890892910661
       frequency_scale = 0.9291665747643564
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 3e-07, noise_qd = 0.0, delay_steps = 2, control_period = 1, seed = 100698279684490, encoder_counts = 131072, qd_estimator = 'difference'
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 173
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
      <inertial pos="0.0019208949562174633 -0.0017930881822101948 0.22538556647943084" mass="39.12748499982882" diaginertia="0.7228802853718375 0.7228802853718375 0.12520795199945223" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.2983716793916859 0.018603374581112418 -0.01650013240767998" mass="29.345613749871617" diaginertia="0.03668201718733952 0.8987094210898182 0.8987094210898182" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.3529360780923495 0.002677053459628959 -0.016046032317515283" mass="22.605500156677103" fullinertia="0.016581127277070486 0.8101813230213399 0.8093015665788721 0.0023246264101253913 -0.013933614350828656 0.00015097724594918493" />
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
