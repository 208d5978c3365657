<!--
  prescribed sweep 'held-out: the harsh family with torque limits, one frozen design' (eval_harsh.toml), sample 353 of 360, seed 1901
  sampled parameters: mass_scale = 1.9852636745335737, com_shift_1_x = 0.001725595373721347, com_shift_1_y = 0.0007154511646098439, com_shift_1_z = -0.00801328569615829, com_shift_2_x = 0.01321885247313101, com_shift_2_y = 0.01557516863156926, com_shift_2_z = -0.0003569803586965477, com_shift_3_x = -0.0013268545788004337, com_shift_3_y = 0.000596368093172075, com_shift_3_z = -0.005793916645505683, payload_mass = 4.257560528738023, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 0.834187777771908, plant.disturbance_scale = 1.5825010121323038, plant.frequency_scale = 0.605495118248879, loop.noise_q = 1e-05, loop.noise_qd = 1e-05, loop.delay_steps = 2.0, loop.torque_limit = 200.0
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.834187777771908
       disturbance_scale = 1.5825010121323038
       frequency_scale = 0.605495118248879
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 1e-05, noise_qd = 1e-05, delay_steps = 2, torque_limit = 200.0, control_period = 1, seed = 235772280590972, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 353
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
      <inertial pos="0.001725595373721347 0.0007154511646098439 0.21698671430384173" mass="39.70527349067147" diaginertia="0.7335549277401554 0.7335549277401554 0.12705687517014871" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.31321885247313097 0.01557516863156926 -0.0003569803586965477" mass="29.778955118003605" diaginertia="0.0372236938975045 0.9119805004888604 0.9119805004888604" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.3518837146969239 0.0004910569161117982 -0.004770783133312102" mass="24.11019727407376" fullinertia="0.01600104166944022 0.9219505228628054 0.9218340842485977 0.000629985423916754 -0.006120520322679381 1.211336785484779e-05" />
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
