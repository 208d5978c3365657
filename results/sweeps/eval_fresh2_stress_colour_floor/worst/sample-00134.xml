<!--
  prescribed sweep 'held-out, a second fresh seed: stress: coloured noise the design is not told of: the implicit reaching law over 3 periods with the estimate and the floor of both laws, no phi cap' (eval_fresh2_stress_colour_floor.toml), sample 134 of 270, seed 2306
  sampled parameters: mass_scale = 1.9678389387639978, com_shift_1_x = 0.005237812642338477, com_shift_1_y = 0.0229024252397033, com_shift_1_z = 0.010582412185383595, com_shift_2_x = -0.015979047398811876, com_shift_2_y = -0.009123176435691122, com_shift_2_z = 0.024232349822886873, com_shift_3_x = -0.014024120483227643, com_shift_3_y = 0.011453286104529826, com_shift_3_z = 0.009332783416211798, payload_mass = 2.3134020538156936, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 1.779805641866584, plant.disturbance_scale = 2.647193885146228, plant.frequency_scale = 1.8877096338585013, loop.delay_steps = 2.0, loop.torque_limit = 200.0, loop.noise_q = 5e-05, loop.noise_qd = 0.0005, loop.noise_cutoff_hz = 20.0, pp_itsmc_robust.ablation = 0.0
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 1.779805641866584
       disturbance_scale = 2.647193885146228
       frequency_scale = 1.8877096338585013
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 5e-05, noise_qd = 0.0005, delay_steps = 2, torque_limit = 200.0, control_period = 1, seed = 3112331411577571, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = 20.0
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 134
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
      <inertial pos="0.005237812642338477 0.0229024252397033 0.2355824121853836" mass="39.356778775279956" diaginertia="0.7271164878732972 0.7271164878732972 0.12594169208089587" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.2840209526011881 -0.009123176435691122 0.024232349822886873" mass="29.51758408145997" diaginertia="0.03689698010182496 0.9039760124947115 0.9039760124947115" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.31900929779047166 0.01024847040464957 0.008351031639401919" mass="21.99179144145567" fullinertia="0.016194558336025695 0.8025329823799354 0.8026242236372766 0.0074451452680281425 0.006066724226967454 -0.0002212693986112191" />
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
