<!--
  prescribed sweep 'held-out: the harsh family with torque limits, one frozen design: the implicit reaching law over 3 periods with the estimate and the floor of both laws, no phi cap' (eval_harsh_floor.toml), sample 205 of 360, seed 1901
  sampled parameters: mass_scale = 1.9148152251057007, com_shift_1_x = -0.0008702266489511592, com_shift_1_y = 0.0003174309386111302, com_shift_1_z = -0.002086881218991254, com_shift_2_x = -0.028464360526186106, com_shift_2_y = 0.006032592121876147, com_shift_2_z = 0.012595230817445124, com_shift_3_x = -0.02088575842731829, com_shift_3_y = 0.01123284000381207, com_shift_3_z = 0.015032321843764991, payload_mass = 2.91490233063179, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 0.6493265408530419, plant.disturbance_scale = 1.8617681610479981, plant.frequency_scale = 1.8007593093630654, loop.noise_q = 1e-05, loop.noise_qd = 1e-05, loop.delay_steps = 0.0, loop.torque_limit = 200.0, pp_itsmc_robust.ablation = 0.0
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.6493265408530419
       disturbance_scale = 1.8617681610479981
       frequency_scale = 1.8007593093630654
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 1e-05, noise_qd = 1e-05, delay_steps = 0, torque_limit = 200.0, control_period = 1, seed = 4412286836095424, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 205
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
      <inertial pos="-0.0008702266489511592 0.0003174309386111302 0.22291311878100875" mass="38.29630450211401" diaginertia="0.7075242256765564 0.7075242256765564 0.12254817440676484" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.2715356394738139 0.006032592121876147 0.012595230817445124" mass="28.72222837658551" diaginertia="0.035902785470731884 0.8796182440329312 0.8796182440329312" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.3215086725723962 0.009748792027341009 0.013046298112782418" mass="22.063054581688796" fullinertia="0.016209382334666428 0.8431625306268969 0.84291007230305 0.009118538911780954 0.012202863356040657 -0.00042717013163372697" />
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
