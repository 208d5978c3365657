<!--
  prescribed sweep 'stress: plants outside the stated model-error bound: the implicit reaching law over 3 periods with the estimate and the floor of both laws, no phi cap' (eval_stress_mass_floor.toml), sample 47 of 80, seed 1904
  sampled parameters: mass_scale = 4.0, com_shift_1_x = -0.006475436614903391, com_shift_1_y = 0.014831236892979747, com_shift_1_z = -0.014425081249211059, com_shift_2_x = 0.012256281571759295, com_shift_2_y = -0.015494505230669064, com_shift_2_z = 0.010424827377997657, com_shift_3_x = -0.020243989217832613, com_shift_3_y = -0.005502388168602929, com_shift_3_z = -0.026198828744185058, payload_mass = 0.0, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 0.6977553079247041, plant.disturbance_scale = 1.1053245521168114, plant.frequency_scale = 1.867724613856769, loop.noise_q = 1e-05, loop.noise_qd = 0.0001, loop.delay_steps = 2.0, pp_itsmc_robust.ablation = 0.0
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.6977553079247041
       disturbance_scale = 1.1053245521168114
       frequency_scale = 1.867724613856769
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 1e-05, noise_qd = 0.0001, delay_steps = 2, control_period = 1, seed = 127751336638002, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 47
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
      <inertial pos="-0.006475436614903391 0.014831236892979747 0.21057491875078896" mass="80.0" diaginertia="1.478 1.478 0.256" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.3122562815717593 -0.015494505230669064 0.010424827377997657" mass="60.0" diaginertia="0.075 1.8375 1.8375" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.2797560107821674 -0.005502388168602929 -0.026198828744185058" mass="40.0" diaginertia="0.032 1.216 1.216" />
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
