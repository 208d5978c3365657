<!--
  prescribed sweep "17-bit encoder, q' estimated, 1 ms" (sweep_encoder.toml), sample 351 of 400, seed 17
  sampled parameters: mass_scale = 0.8851146387048, com_shift_1_x = -0.006790658035016763, com_shift_1_y = 0.00887948682148161, com_shift_1_z = 0.002100569556265306, com_shift_2_x = -0.019131272756839665, com_shift_2_y = -0.005291937039849285, com_shift_2_z = -0.024953109268505677, com_shift_3_x = -0.003238017561947972, com_shift_3_y = 3.0123469896022344e-05, com_shift_3_z = -0.011366475030930318, payload_mass = 4.095889866619311, damping = 0.0, armature = 0.0, frictionloss = 0.0, friction_scale = 0.9680194232062962, disturbance_scale = 2.7524296699835933, frequency_scale = 1.6109620842985264, noise_q = 0.0, noise_qd = 0.0, delay_steps = 0.0, torque_limit = inf, control_period = 1.0, encoder_bits = 17.0, qd_estimator = 2.0, robust_ablation = 0.0
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.9680194232062962
       disturbance_scale = 2.7524296699835933
       frequency_scale = 1.6109620842985264
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 0.0, noise_qd = 0.0, delay_steps = 0, control_period = 1, seed = 2231046001718099, encoder_counts = 131072, qd_estimator = 'levant'
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 351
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
      <inertial pos="-0.006790658035016763 0.00887948682148161 0.2271005695562653" mass="17.702292774096" diaginertia="0.3270498590014236 0.3270498590014236 0.0566473368771072" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.2808687272431603 -0.005291937039849285 -0.024953109268505677" mass="13.276719580572" diaginertia="0.016595899475715 0.4065995371550175 0.4065995371550175" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.39269355310573284 2.0593689282364056e-05 -0.007770607298252754" mass="12.947036253667312" fullinertia="0.00744268672212201 0.526917344652131 0.5265555801214458 2.557797008248056e-05 -0.009651323678444748 9.587562952096038e-07" />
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
