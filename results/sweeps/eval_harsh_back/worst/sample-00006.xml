<!--
  prescribed sweep 'held-out: the harsh family with torque limits, kept or back on the true error' (eval_harsh_back.toml), sample 6 of 360, seed 1931
  sampled parameters: mass_scale = 1.8134164092090497, com_shift_1_x = 0.004486266807607066, com_shift_1_y = -0.015649280329110008, com_shift_1_z = 0.002350870414528405, com_shift_2_x = 0.011851811799282838, com_shift_2_y = 0.009315257598722657, com_shift_2_z = -0.016989009806323552, com_shift_3_x = 0.018649614673108102, com_shift_3_y = 0.012763941285634111, com_shift_3_z = 0.0007731296502141369, payload_mass = 3.5930231016130025, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 0.5613860418984989, plant.disturbance_scale = 2.377440550054241, plant.frequency_scale = 0.542610548077745, loop.noise_q = 0.0, loop.noise_qd = 1e-05, loop.delay_steps = 0.0, loop.torque_limit = 300.0
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.5613860418984989
       disturbance_scale = 2.377440550054241
       frequency_scale = 0.542610548077745
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 0.0, noise_qd = 1e-05, delay_steps = 0, torque_limit = 300.0, control_period = 1, seed = 4323107703519382, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 6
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
      <inertial pos="0.004486266807607066 -0.015649280329110008 0.22735087041452842" mass="36.268328184180994" diaginertia="0.6700573632027439 0.6700573632027439 0.11605865018937918" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.31185181179928284 0.009315257598722657 -0.016989009806323552" mass="27.201246138135744" diaginertia="0.03400155767266968 0.8330381629804071 0.8330381629804071" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.36517650400833684 0.010653169398870701 0.00064527726559592" mass="21.7271871937035" fullinertia="0.0149976902214094 0.7886630852919041 0.7891498592434492 0.010769272263810649 0.0006523097773688244 -2.959314837513719e-05" />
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
