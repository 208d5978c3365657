<!--
  prescribed sweep 'held-out, a second fresh seed: stress: an actuator lag the design is not told of: the implicit reaching law over 3 periods with the estimate and the floor of both laws, no phi cap' (eval_fresh2_stress_lag_floor.toml), sample 146 of 160, seed 2305
  sampled parameters: mass_scale = 1.977962425273997, com_shift_1_x = 0.006693180540659473, com_shift_1_y = -0.016208949027489004, com_shift_1_z = 0.01002951953050691, com_shift_2_x = -0.017700440850102632, com_shift_2_y = -0.007062941120007456, com_shift_2_z = 0.007410878532829342, com_shift_3_x = 0.0035989337856537837, com_shift_3_y = -0.02304542591650145, com_shift_3_z = 0.004636047767511932, payload_mass = 1.7809770706527135, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 1.3143108433380382, plant.disturbance_scale = 2.9091921864811527, plant.frequency_scale = 1.2363474464357007, loop.noise_q = 1e-05, loop.noise_qd = 0.0001, loop.delay_steps = 2.0, loop.torque_limit = 200.0, loop.actuator_lag = 0.002, pp_itsmc_robust.ablation = 0.0
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 1.3143108433380382
       disturbance_scale = 2.9091921864811527
       frequency_scale = 1.2363474464357007
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 1e-05, noise_qd = 0.0001, delay_steps = 2, torque_limit = 200.0, control_period = 1, seed = 2371569742357245, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.002, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 146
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
      <inertial pos="0.006693180540659473 -0.016208949027489004 0.2350295195305069" mass="39.559248505479935" diaginertia="0.7308571161387418 0.7308571161387418 0.1265895952175358" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.28229955914989735 -0.007062941120007456 0.007410878532829342" mass="29.669436379109953" diaginertia="0.03708679547388744 0.9086264891102422 0.9086264891102422" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.32808264343395693 -0.021141797417226528 0.004253094868910206" mass="21.56060132339268" fullinertia="0.016726546630906797 0.7448763804034546 0.7457089946198282 -0.011160406072811633 0.0022451386164808068 0.00017456136821373112" />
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
