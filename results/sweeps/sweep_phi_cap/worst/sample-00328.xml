<!--
  prescribed sweep "phi cap: delay against estimated q'" (sweep_phi_cap.toml), sample 328 of 720, seed 23
  sampled parameters: mass_scale = 1.5279368722175055, com_shift_1_x = 0.0007933433072908301, com_shift_1_y = -0.007710985139838061, com_shift_1_z = 0.006348811965946443, com_shift_2_x = 0.0026393209821982096, com_shift_2_y = -0.013931310107241303, com_shift_2_z = -0.016383955640821842, com_shift_3_x = 0.0012710882261739603, com_shift_3_y = -0.015995652967490854, com_shift_3_z = 0.005280662210895533, payload_mass = 4.312500970809507, damping = 0.0, armature = 0.0, frictionloss = 0.0, friction_scale = 0.6837213867259287, disturbance_scale = 1.9109473376195523, frequency_scale = 1.5897112527712145, noise_q = 0.0, noise_qd = 0.0, delay_steps = 2.0, torque_limit = inf, control_period = 1.0, encoder_bits = 0.0, qd_estimator = 1.0, robust_ablation = 0.0, phi_cap = 0.6
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.6837213867259287
       disturbance_scale = 1.9109473376195523
       frequency_scale = 1.5897112527712145
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 0.0, noise_qd = 0.0, delay_steps = 2, control_period = 1, seed = 4316957471614509, qd_estimator = 'difference'
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 328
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
      <inertial pos="0.0007933433072908301 -0.007710985139838061 0.23134881196594645" mass="30.55873744435011" diaginertia="0.5645726742843683 0.5645726742843683 0.09778795982192036" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.3026393209821982 -0.013931310107241303 -0.016383955640821842" mass="22.919053083262583" diaginertia="0.028648816354078226 0.7018960006749165 0.7018960006749165" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.36702636029675095 -0.012474739954490516 0.004118299390610007" mass="19.591869692984563" fullinertia="0.013177803828847246 0.7647192477013298 0.7654859856340125 -0.016070817298871644 0.005305476292892463 0.00028408551788455767" />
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
