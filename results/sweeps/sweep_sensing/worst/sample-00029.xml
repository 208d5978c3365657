<!--
  prescribed sweep "sensing: encoder, q' estimator, control period" (sweep_sensing.toml), sample 29 of 360, seed 12
  sampled parameters: mass_scale = 0.7938541435135419, com_shift_1_x = 0.0015880837413257821, com_shift_1_y = 0.005644820819198369, com_shift_1_z = -0.009481614083302479, com_shift_2_x = -0.018899460703482574, com_shift_2_y = 0.0030395840572419695, com_shift_2_z = -0.018791826307599197, com_shift_3_x = -0.0005099469064593334, com_shift_3_y = 0.005158669809516132, com_shift_3_z = 0.0008586362552717647, payload_mass = 2.8923616757611175, damping = 0.0, armature = 0.0, frictionloss = 0.0, friction_scale = 0.723371624216254, disturbance_scale = 2.5084957644687753, frequency_scale = 1.1171448568958136, noise_q = 0.0, noise_qd = 0.0, delay_steps = 0.0, torque_limit = inf, control_period = 4.0, encoder_bits = 14.0, qd_estimator = 2.0, robust_ablation = 0.0, plant_gain_min = 0.28
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.723371624216254
       disturbance_scale = 2.5084957644687753
       frequency_scale = 1.1171448568958136
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 0.0, noise_qd = 0.0, delay_steps = 0, control_period = 4, seed = 3626858513340360, encoder_counts = 16384, qd_estimator = 'levant'
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 29
-->
<mujoco model="arm3dof">
  <compiler angle="radian" inertiafromgeom="false" autolimits="false" />
  <option timestep="0.001">
    <flag contact="disable" autoreset="disable" />
  </option>
  <size nuserdata="329" nkey="1" />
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
      <inertial pos="0.0015880837413257821 0.005644820819198369 0.21551838591669753" mass="15.877082870270838" diaginertia="0.29332910602825374 0.29332910602825374 0.050806665184866685" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.2811005392965174 0.0030395840572419695 -0.018791826307599197" mass="11.907812152703128" diaginertia="0.01488476519087891 0.3646767471765333 0.3646767471765333" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.3797403743010862 0.003781061801930947 0.0006293399008737132" mass="10.830903110896536" fullinertia="0.006408812341058875 0.4327792447427512 0.4328340980212827 0.003286436355342607 0.0005470118285405525 -9.390216311937022e-06" />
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
