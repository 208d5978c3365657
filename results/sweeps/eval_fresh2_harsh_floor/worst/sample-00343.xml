<!--
  prescribed sweep 'held-out, a second fresh seed: held-out: the harsh family with torque limits, one frozen design: the implicit reaching law over 3 periods with the estimate and the floor of both laws, no phi cap' (eval_fresh2_harsh_floor.toml), sample 343 of 360, seed 2301
  sampled parameters: mass_scale = 1.7885046153989335, com_shift_1_x = 0.02081849077349917, com_shift_1_y = -0.008306352060019569, com_shift_1_z = -0.018808435500386418, com_shift_2_x = 0.00821439469331642, com_shift_2_y = -0.004320364018142411, com_shift_2_z = 0.0015620257185460548, com_shift_3_x = 0.000476961016946612, com_shift_3_y = 0.0005523867518090054, com_shift_3_z = 0.013891968049658254, payload_mass = 3.234854757093074, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 0.7560685815980821, plant.disturbance_scale = 2.089425187375291, plant.frequency_scale = 1.2527694033217203, loop.noise_q = 1e-05, loop.noise_qd = 0.0, loop.delay_steps = 0.0, loop.torque_limit = 200.0, pp_itsmc_robust.ablation = 0.0
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.7560685815980821
       disturbance_scale = 2.089425187375291
       frequency_scale = 1.2527694033217203
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 1e-05, noise_qd = 0.0, delay_steps = 0, torque_limit = 200.0, control_period = 1, seed = 195263656157013, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 343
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
      <inertial pos="0.02081849077349917 -0.008306352060019569 0.2061915644996136" mass="35.77009230797867" diaginertia="0.6608524553899059 0.6608524553899059 0.11446429538553174" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.3082143946933164 -0.004320364018142411 0.0015620257185460548" mass="26.827569230984" diaginertia="0.03353446153873 0.821594307698885 0.821594307698885" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.3463537637345615 0.0004677797775922417 0.011764188230992482" mass="21.11990091108241" fullinertia="0.014837537754865238 0.7899953375619353 0.7894675084731282 0.000453238154406288 0.011398481117221427 -2.102132103518911e-05" />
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
