<!--
  prescribed sweep 'stress: a delay the design is not told of: the implicit reaching law over 3 periods with the estimate and the floor of both laws, no phi cap' (eval_stress_delay_floor.toml), sample 191 of 200, seed 1902
  sampled parameters: mass_scale = 1.7483283180714082, com_shift_1_x = 0.015467944276430204, com_shift_1_y = 0.011532922562212921, com_shift_1_z = -0.015083012106563258, com_shift_2_x = 0.002232165633980493, com_shift_2_y = 0.008491633103197749, com_shift_2_z = -0.0025062176386859212, com_shift_3_x = -0.00250132327870944, com_shift_3_y = 0.015168191089505121, com_shift_3_z = 0.010278068461485396, payload_mass = 3.9689934407502574, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 0.9580144850181739, plant.disturbance_scale = 1.622382322217803, plant.frequency_scale = 1.6970631716839701, loop.noise_q = 1e-05, loop.noise_qd = 0.0001, loop.torque_limit = 200.0, loop.delay_steps = 3.0, pp_itsmc_robust.ablation = 0.0
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.9580144850181739
       disturbance_scale = 1.622382322217803
       frequency_scale = 1.6970631716839701
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 1e-05, noise_qd = 0.0001, delay_steps = 3, torque_limit = 200.0, control_period = 1, seed = 4048876287113082, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 191
-->
<mujoco model="arm3dof">
  <compiler angle="radian" inertiafromgeom="false" autolimits="false" />
  <option timestep="0.001">
    <flag contact="disable" autoreset="disable" />
  </option>
  <size nuserdata="491" nkey="1" />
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
      <inertial pos="0.015467944276430204 0.011532922562212921 0.20991698789343674" mass="34.966566361428164" diaginertia="0.6460073135273853 0.6460073135273853 0.11189301235657012" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.3022321656339805 0.008491633103197749 -0.0025062176386859212" mass="26.224924771071123" diaginertia="0.032781155963838904 0.8031383211140531 0.8031383211140531" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.35346596583922824 0.01236184787453576 0.00837647139432838" mass="21.45227662146434" fullinertia="0.015072546393568545 0.8278286290830719 0.8282311363145202 0.014841953097169281 0.010057007400203979 -0.0005042841081865692" />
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
