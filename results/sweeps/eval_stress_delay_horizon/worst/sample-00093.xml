<!--
  prescribed sweep 'stress: a delay the design is not told of: the implicit reaching law over 3 periods, no phi cap' (eval_stress_delay_horizon.toml), sample 93 of 200, seed 1902
  sampled parameters: mass_scale = 1.9917898627981887, com_shift_1_x = -0.01249700216920304, com_shift_1_y = 0.002744478124873106, com_shift_1_z = -0.00861021803872343, com_shift_2_x = 0.0014600705300204606, com_shift_2_y = 0.004261750882681139, com_shift_2_z = -0.011041437724134831, com_shift_3_x = 0.0029406027556917254, com_shift_3_y = -0.00623457009587904, com_shift_3_z = -0.007974037730034111, payload_mass = 3.2630802654854287, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 0.6725876185201716, plant.disturbance_scale = 0.36859407343178285, plant.frequency_scale = 0.7561761119877313, loop.noise_q = 1e-05, loop.noise_qd = 0.0001, loop.torque_limit = 200.0, loop.delay_steps = 6.0, pp_itsmc_robust.ablation = 0.0
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.6725876185201716
       disturbance_scale = 0.36859407343178285
       frequency_scale = 0.7561761119877313
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 1e-05, noise_qd = 0.0001, delay_steps = 6, torque_limit = 200.0, control_period = 1, seed = 1924862108692897, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 93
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
      <inertial pos="-0.01249700216920304 0.002744478124873106 0.21638978196127656" mass="39.835797255963776" diaginertia="0.7359663543039308 0.7359663543039308 0.12747455121908408" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.30146007053002044 0.004261750882681139 -0.011041437724134831" mass="29.87684794197283" diaginertia="0.037346059927466035 0.9149784682229178 0.9149784682229178" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.34475629402911195 -0.00535695820825588 -0.006851568947646183" mass="23.180978893467316" fullinertia="0.016221577649839464 0.8530974342736187 0.8530281383986744 -0.005192653104675787 -0.00664142212516506 -0.0001393876516271591" />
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
