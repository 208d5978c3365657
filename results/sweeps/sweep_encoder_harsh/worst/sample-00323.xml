<!--
  prescribed sweep "17-bit encoder and q' estimated, with sweep_harsh's noise and delay" (sweep_encoder_harsh.toml), sample 323 of 480, seed 21
  sampled parameters: mass_scale = 1.7482478176599154, com_shift_1_x = -0.002341921445337268, com_shift_1_y = -0.009240163976734753, com_shift_1_z = -0.0045606866688078715, com_shift_2_x = 0.0035046594903300004, com_shift_2_y = 0.017067622770337992, com_shift_2_z = -0.005206424757311709, com_shift_3_x = -0.003485828332605919, com_shift_3_y = -0.012981099290384332, com_shift_3_z = -0.0010508866864151172, payload_mass = 4.18202654369089, damping = 0.0, armature = 0.0, frictionloss = 0.0, friction_scale = 1.566918235569207, disturbance_scale = 2.3092413508987044, frequency_scale = 1.2310935673912964, noise_q = 1e-05, noise_qd = 0.0, delay_steps = 2.0, torque_limit = inf, control_period = 1.0, encoder_bits = 17.0, qd_estimator = 1.0, robust_ablation = 0.0
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 1.566918235569207
       disturbance_scale = 2.3092413508987044
       frequency_scale = 1.2310935673912964
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 1e-05, noise_qd = 0.0, delay_steps = 2, control_period = 1, seed = 2819265691307981, encoder_counts = 131072, qd_estimator = 'difference'
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 323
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
      <inertial pos="-0.002341921445337268 -0.009240163976734753 0.22043931333119213" mass="34.96495635319831" diaginertia="0.6459775686253387 0.6459775686253387 0.1118878603302346" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.30350465949033 0.017067622770337992 -0.005206424757311709" mass="26.22371726489873" diaginertia="0.032779646581123416 0.8031013412375236 0.8031013412375236" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.3550978229489445 -0.010475281479196102 -0.0008480278593271677" mass="21.664504720290047" fullinertia="0.014558384251746104 0.8422974264969237 0.8428623743206314 -0.013295078396723007 -0.001076304908345539 -4.6037144332977624e-05" />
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
