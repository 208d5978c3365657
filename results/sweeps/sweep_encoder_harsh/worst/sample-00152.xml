<!--
  prescribed sweep "17-bit encoder and q' estimated, with sweep_harsh's noise and delay" (sweep_encoder_harsh.toml), sample 152 of 480, seed 21
  sampled parameters: mass_scale = 1.8664521888541172, com_shift_1_x = 0.010405778077554155, com_shift_1_y = 0.008275968677099507, com_shift_1_z = 0.0017486531770863128, com_shift_2_x = 0.0020107798770090234, com_shift_2_y = 0.02294435423124519, com_shift_2_z = -0.022930542089505384, com_shift_3_x = -0.006999189233272129, com_shift_3_y = 0.011266434274552041, com_shift_3_z = 0.006543650607288606, payload_mass = 4.655047083410106, damping = 0.0, armature = 0.0, frictionloss = 0.0, friction_scale = 0.5334113871348343, disturbance_scale = 2.092579275995005, frequency_scale = 1.0759759375090159, noise_q = 1e-06, noise_qd = 0.0, delay_steps = 2.0, torque_limit = inf, control_period = 1.0, encoder_bits = 17.0, qd_estimator = 1.0, robust_ablation = 0.0
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.5334113871348343
       disturbance_scale = 2.092579275995005
       frequency_scale = 1.0759759375090159
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 1e-06, noise_qd = 0.0, delay_steps = 2, control_period = 1, seed = 575082970721459, encoder_counts = 131072, qd_estimator = 'difference'
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 152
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
      <inertial pos="0.010405778077554155 0.008275968677099507 0.2267486531770863" mass="37.32904377708235" diaginertia="0.6896540837815963 0.6896540837815963 0.1194529400866635" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.30201077987700903 0.02294435423124519 -0.022930542089505384" mass="27.996782832811757" diaginertia="0.034995978541014695 0.85740147425486 0.85740147425486" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.35428391947978005 0.009017431213077501 0.005237408553202958" mass="23.31956897195128" fullinertia="0.015564080453234005 0.9187127914108147 0.9190261809317994 0.01288677199536055 0.007484757940132192 -0.00027467998727956144" />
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
