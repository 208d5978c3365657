<!--
  prescribed sweep "17-bit encoder, q' estimated, 1 ms" (sweep_encoder.toml), sample 21 of 400, seed 17
  sampled parameters: mass_scale = 0.6354554187596141, com_shift_1_x = 0.010298731572037508, com_shift_1_y = -0.013264025730396995, com_shift_1_z = -0.011792394164042683, com_shift_2_x = 0.009053644013875123, com_shift_2_y = -0.0006400153470800433, com_shift_2_z = 0.008513338316139565, com_shift_3_x = -0.006997036773058089, com_shift_3_y = 0.0019395274255859316, com_shift_3_z = 0.012489172072347841, payload_mass = 0.1081172885655074, damping = 0.0, armature = 0.0, frictionloss = 0.0, friction_scale = 1.295454911317449, disturbance_scale = 2.8366355688633567, frequency_scale = 1.177538649421454, noise_q = 0.0, noise_qd = 0.0, delay_steps = 0.0, torque_limit = inf, control_period = 1.0, encoder_bits = 17.0, qd_estimator = 2.0, robust_ablation = 0.0
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 1.295454911317449
       disturbance_scale = 2.8366355688633567
       frequency_scale = 1.177538649421454
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 0.0, noise_qd = 0.0, delay_steps = 0, control_period = 1, seed = 1747802491256684, encoder_counts = 131072, qd_estimator = 'levant'
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 21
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
      <inertial pos="0.010298731572037508 -0.013264025730396995 0.21320760583595733" mass="12.709108375192281" diaginertia="0.23480077723167742 0.23480077723167742 0.0406691468006153" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.30905364401387514 -0.0006400153470800433 0.008513338316139565" mass="9.531831281394211" diaginertia="0.011914789101742764 0.2919123329926977 0.2919123329926977" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.29813887139370854 0.001907080093685141 0.012280234417715228" mass="6.462671476161648" fullinertia="0.005100625202297169 0.20321430940985313 0.20319812737346998 6.329920596078179e-05 0.00040760169970185554 -2.5751215177741044e-06" />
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
