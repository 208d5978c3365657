<!--
  prescribed sweep "stress: noise larger than the design's figures: the implicit reaching law over 3 periods, no phi cap" (eval_stress_noise_horizon.toml), sample 268 of 320, seed 1903
  sampled parameters: mass_scale = 1.9327754063519234, com_shift_1_x = 0.0005490578546391632, com_shift_1_y = 0.000672041842585391, com_shift_1_z = -0.014506571351775575, com_shift_2_x = 0.00021156895573629816, com_shift_2_y = 0.003920931745048853, com_shift_2_z = 0.001245787966978569, com_shift_3_x = -0.009746525981629704, com_shift_3_y = 0.01248812574590281, com_shift_3_z = 0.02455211783304838, payload_mass = 3.5360241887307224, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 1.0214267396555614, plant.disturbance_scale = 2.0201376888906633, plant.frequency_scale = 0.9540975510910497, loop.delay_steps = 2.0, loop.torque_limit = 200.0, loop.noise_q = 0.0001, loop.noise_qd = 0.0001, pp_itsmc_robust.ablation = 0.0
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 1.0214267396555614
       disturbance_scale = 2.0201376888906633
       frequency_scale = 0.9540975510910497
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 0.0001, noise_qd = 0.0001, delay_steps = 2, torque_limit = 200.0, control_period = 1, seed = 3123295598514567, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 268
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
      <inertial pos="0.0005490578546391632 0.000672041842585391 0.21049342864822443" mass="38.655508127038466" diaginertia="0.7141605126470356 0.7141605126470356 0.12369762600652309" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.3002115689557363 0.003920931745048853 0.001245787966978569" mass="28.99163109527885" diaginertia="0.03623953886909856 0.8878687022929147 0.8878687022929147" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.338157682857457 0.010556760149970399 0.020754981524936985" mass="22.863778252249954" fullinertia="0.017730254781046166 0.8761539573909387 0.8748182433347365 0.011562515444625018 0.022732333691948436 -0.0009165050059664322" />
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
