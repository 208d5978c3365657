<!--
  prescribed sweep "phi cap: delay against estimated q'" (sweep_phi_cap.toml), sample 93 of 720, seed 23
  sampled parameters: mass_scale = 0.5726516004722128, com_shift_1_x = -0.0033403128971792395, com_shift_1_y = -0.004232619725083348, com_shift_1_z = 0.004330256337395318, com_shift_2_x = 0.010356042083076984, com_shift_2_y = -0.012490867908227623, com_shift_2_z = -0.006204399286713513, com_shift_3_x = -0.01916276787618775, com_shift_3_y = 0.017593767471118852, com_shift_3_z = -0.001666313548420031, payload_mass = 0.9818214321043778, damping = 0.0, armature = 0.0, frictionloss = 0.0, friction_scale = 0.6743603330072703, disturbance_scale = 2.637778616433792, frequency_scale = 1.008452623853531, noise_q = 0.0, noise_qd = 0.0, delay_steps = 2.0, torque_limit = inf, control_period = 1.0, encoder_bits = 17.0, qd_estimator = 1.0, robust_ablation = 0.0, phi_cap = 0.4
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.6743603330072703
       disturbance_scale = 2.637778616433792
       frequency_scale = 1.008452623853531
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 0.0, noise_qd = 0.0, delay_steps = 2, control_period = 1, seed = 1499370645895394, encoder_counts = 131072, qd_estimator = 'difference'
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 93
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
      <inertial pos="-0.0033403128971792395 -0.004232619725083348 0.22933025633739532" mass="11.453032009444255" diaginertia="0.2115947663744826 0.2115947663744826 0.036649702430221615" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.310356042083077 -0.012490867908227623 -0.006204399286713513" mass="8.589774007083191" diaginertia="0.010737217508853989 0.2630618289669227 0.2630618289669227" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.3275493793259417 0.01501877208108715 -0.001422434588863901" mass="6.708337436826506" fullinertia="0.004842973275946249 0.2594637706198315 0.25972087682242984 0.004706295122666407 -0.0004457353059050878 2.457104686096826e-05" />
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
