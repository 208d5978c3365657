<!--
  prescribed sweep 'harsh: far plants and an imperfect loop' (sweep_harsh.toml), sample 495 of 1080, seed 7
  sampled parameters: mass_scale = 0.715232858521294, com_shift_1_x = 0.0025935159031892393, com_shift_1_y = -0.0014163220839080312, com_shift_1_z = 0.0071375956261476945, com_shift_2_x = -0.005404195610368277, com_shift_2_y = -0.016615027147428782, com_shift_2_z = 0.011698063790598621, com_shift_3_x = -0.0005071859090046011, com_shift_3_y = -0.015169626694645196, com_shift_3_z = 0.011811445177815117, payload_mass = 0.43961794941895727, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 1.3021545996799366, plant.disturbance_scale = 1.8855921085531548, plant.frequency_scale = 1.6347038732123105, loop.noise_q = 1e-06, loop.noise_qd = 1e-05, loop.delay_steps = 0.0, loop.torque_limit = inf, pp_itsmc_robust.plant_gain_min = 0.28
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 1.3021545996799366
       disturbance_scale = 1.8855921085531548
       frequency_scale = 1.6347038732123105
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 1e-06, noise_qd = 1e-05, delay_steps = 0, control_period = 1, seed = 2167099128096757, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 495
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
      <inertial pos="0.0025935159031892393 -0.0014163220839080312 0.2321375956261477" mass="14.30465717042588" diaginertia="0.26427854122361816 0.26427854122361816 0.04577490294536282" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.29459580438963173 -0.016615027147428782 0.011698063790598621" mass="10.728492877819411" diaginertia="0.013410616097274264 0.3285600943832194 0.3285600943832194" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.31689393147931527 -0.014291216902040625 0.01112749366616274" mass="7.591946534631897" fullinertia="0.005874948479910839 0.254889245156219 0.2549267712275006 -0.0018879891252218083 0.0014700348596409596 7.42074768741838e-05" />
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
