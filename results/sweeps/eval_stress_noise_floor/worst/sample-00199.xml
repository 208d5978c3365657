<!--
  prescribed sweep "stress: noise larger than the design's figures: the implicit reaching law over 3 periods with the estimate and the floor of both laws, no phi cap" (eval_stress_noise_floor.toml), sample 199 of 320, seed 1903
  sampled parameters: mass_scale = 1.8495212578641598, com_shift_1_x = -0.006959023242135377, com_shift_1_y = -0.022081727155580055, com_shift_1_z = 0.007260485610858089, com_shift_2_x = -0.011580514696953273, com_shift_2_y = -0.0007046779486654496, com_shift_2_z = 0.0031750977894620946, com_shift_3_x = -0.02053314192132532, com_shift_3_y = -0.0026497774223352543, com_shift_3_z = 0.007777888194003122, payload_mass = 2.9639192024981003, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 0.9119128388396613, plant.disturbance_scale = 2.374334232740127, plant.frequency_scale = 1.9754595263563606, loop.delay_steps = 2.0, loop.torque_limit = 200.0, loop.noise_q = 2e-05, loop.noise_qd = 0.001, pp_itsmc_robust.ablation = 0.0
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.9119128388396613
       disturbance_scale = 2.374334232740127
       frequency_scale = 1.9754595263563606
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 2e-05, noise_qd = 0.001, delay_steps = 2, torque_limit = 200.0, control_period = 1, seed = 802061676622522, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 199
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
      <inertial pos="-0.006959023242135377 -0.022081727155580055 0.2322604856108581" mass="36.9904251572832" diaginertia="0.683398104780807 0.683398104780807 0.11836936050330622" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.28841948530304673 -0.0007046779486654496 0.0031750977894620946" mass="27.742818867962395" diaginertia="0.03467852358495299 0.8496238278313484 0.8496238278313484" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.3237386554685693 -0.0022837921502140415 0.006703612104541279" mass="21.4591317811397" fullinertia="0.014968644926645033 0.8248667635424229 0.8247301612351109 -0.002169680955285533 0.0063686616636639305 5.2648333915532684e-05" />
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
