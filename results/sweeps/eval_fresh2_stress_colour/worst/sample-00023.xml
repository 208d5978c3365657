<!--
  prescribed sweep 'held-out, a second fresh seed: stress: coloured noise the design is not told of' (eval_fresh2_stress_colour.toml), sample 23 of 270, seed 2306
  sampled parameters: mass_scale = 1.900287906833393, com_shift_1_x = -0.0022313230902664743, com_shift_1_y = 0.009815410513502319, com_shift_1_z = -0.0013350958400930755, com_shift_2_x = 0.003184801609648545, com_shift_2_y = 0.002416866572072736, com_shift_2_z = -0.002000505250903289, com_shift_3_x = -0.014534059214212471, com_shift_3_y = 0.0021249687262734494, com_shift_3_z = -0.001059506629703394, payload_mass = 3.442218868758583, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 0.6840281424155172, plant.disturbance_scale = 0.8866391299413764, plant.frequency_scale = 1.1897057102869086, loop.delay_steps = 2.0, loop.torque_limit = 200.0, loop.noise_q = 5e-05, loop.noise_qd = 0.0002, loop.noise_cutoff_hz = 20.0
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.6840281424155172
       disturbance_scale = 0.8866391299413764
       frequency_scale = 1.1897057102869086
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 5e-05, noise_qd = 0.0002, delay_steps = 2, torque_limit = 200.0, control_period = 1, seed = 1346879828629717, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = 20.0
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 23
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
      <inertial pos="-0.0022313230902664743 0.009815410513502319 0.22366490415990692" mass="38.005758136667865" diaginertia="0.7021563815749388 0.7021563815749388 0.12161842603733716" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.30318480160964856 0.002416866572072736 -0.002000505250903289" mass="28.504318602500895" diaginertia="0.03563039825312612 0.8729447572015899 0.8729447572015899" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.3337034257158551 0.0017990798633421667 -0.0008970188685645683" mass="22.445097937092516" fullinertia="0.015218734293624499 0.8660087842192231 0.8660186723061912 0.0019478549048635272 -0.0009711979098263713 6.561340894397893e-06" />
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
