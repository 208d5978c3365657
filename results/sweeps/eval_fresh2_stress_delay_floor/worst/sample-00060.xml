<!--
  prescribed sweep 'held-out, a second fresh seed: stress: a delay the design is not told of: the implicit reaching law over 3 periods with the estimate and the floor of both laws, no phi cap' (eval_fresh2_stress_delay_floor.toml), sample 60 of 200, seed 2302
  sampled parameters: mass_scale = 1.7517400427372214, com_shift_1_x = 0.002932506033850905, com_shift_1_y = 0.01820550260898339, com_shift_1_z = -0.0022375580646923437, com_shift_2_x = 0.0005869998583228696, com_shift_2_y = 0.005930428182592225, com_shift_2_z = 0.011255586085122901, com_shift_3_x = -0.011542088230518829, com_shift_3_y = -0.0068628089474398754, com_shift_3_z = 0.0013610888837913122, payload_mass = 4.02000435158849, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 1.390300380147928, plant.disturbance_scale = 2.483184841488125, plant.frequency_scale = 1.1545052890725451, loop.noise_q = 1e-05, loop.noise_qd = 0.0001, loop.torque_limit = 200.0, loop.delay_steps = 2.0, pp_itsmc_robust.ablation = 0.0
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 1.390300380147928
       disturbance_scale = 2.483184841488125
       frequency_scale = 1.1545052890725451
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 1e-05, noise_qd = 0.0001, delay_steps = 2, torque_limit = 200.0, control_period = 1, seed = 2779151122257152, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 60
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
      <inertial pos="0.002932506033850905 0.01820550260898339 0.22276244193530767" mass="35.034800854744425" diaginertia="0.6472679457914033 0.6472679457914033 0.11211136273518217" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.3005869998583229 0.005930428182592225 0.011255586085122901" mass="26.27610064105832" diaginertia="0.0328451258013229 0.8047055821324111 0.8047055821324111" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.3466079332434281 -0.005581850442180264 0.0011070386260237266" mass="21.537404778960703" fullinertia="0.014173972598676907 0.8498833941164046 0.8500313318652089 -0.006990712565979279 0.0013864557845347182 3.054155930384029e-05" />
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
