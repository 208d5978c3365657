<!--
  prescribed sweep 'ablation of pp_itsmc_robust' (sweep_ablation.toml), sample 47 of 2304, seed 13
  sampled parameters: mass_scale = 1.9922402938564199, com_shift_1_x = 0.008784618695282355, com_shift_1_y = -0.007897095371550165, com_shift_1_z = -0.003911762933747123, com_shift_2_x = -0.01194575286182179, com_shift_2_y = -0.010868614343235274, com_shift_2_z = -0.012138305672041345, com_shift_3_x = -0.003728719369714919, com_shift_3_y = 0.009283528699339965, com_shift_3_z = 0.006667561294680721, payload_mass = 2.3951506657639596, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 1.1980271715949429, plant.disturbance_scale = 1.5499556312717764, plant.frequency_scale = 0.6328426639499262, loop.noise_q = 0.0, loop.noise_qd = 0.0001, loop.delay_steps = 0.0, loop.torque_limit = 200.0, pp_itsmc_robust.ablation = 2.0, pp_itsmc_robust.plant_gain_min = 0.28
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 1.1980271715949429
       disturbance_scale = 1.5499556312717764
       frequency_scale = 0.6328426639499262
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 0.0, noise_qd = 0.0001, delay_steps = 0, torque_limit = 200.0, control_period = 1, seed = 212118911691382, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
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
      <inertial pos="0.008784618695282355 -0.007897095371550165 0.22108823706625289" mass="39.844805877128394" diaginertia="0.7361327885799471 0.7361327885799471 0.12750337880681087" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.2880542471381782 -0.010868614343235274 -0.012138305672041345" mass="29.8836044078463" diaginertia="0.03735450550980787 0.9151853849902928 0.9151853849902928" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.32886786613905356 0.008287207581932602 0.00595198941090223" mass="22.317553604328157" fullinertia="0.01621724430329409 0.8029782337490297 0.8030674513753282 0.006028744990908953 0.004329929713013405 -0.00013234516261847082" />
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
