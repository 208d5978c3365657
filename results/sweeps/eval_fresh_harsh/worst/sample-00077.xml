<!--
  prescribed sweep 'held-out, a fresh seed: the harsh family with torque limits, one frozen design' (eval_fresh_harsh.toml), sample 77 of 360, seed 2201
  sampled parameters: mass_scale = 1.8119424314867851, com_shift_1_x = -0.004392579922799514, com_shift_1_y = -0.00022114136345657717, com_shift_1_z = 0.013021784663701484, com_shift_2_x = -0.009768359797367586, com_shift_2_y = -0.0025592745006891514, com_shift_2_z = -0.027542326286008383, com_shift_3_x = 0.002660474965538893, com_shift_3_y = -0.0009003673376685934, com_shift_3_z = 0.014609547111772613, payload_mass = 2.9409190171001005, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 0.5220911844185263, plant.disturbance_scale = 2.0484470057357202, plant.frequency_scale = 1.8025867667010245, loop.noise_q = 0.0, loop.noise_qd = 0.0, loop.delay_steps = 2.0, loop.torque_limit = 200.0
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.5220911844185263
       disturbance_scale = 2.0484470057357202
       frequency_scale = 1.8025867667010245
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 0.0, noise_qd = 0.0, delay_steps = 2, torque_limit = 200.0, control_period = 1, seed = 88239098819307, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 77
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
      <inertial pos="-0.004392579922799514 -0.00022114136345657717 0.2380217846637015" mass="36.2388486297357" diaginertia="0.669512728434367 0.669512728434367 0.11596431561515425" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.2902316402026324 -0.0025592745006891514 -0.027542326286008383" mass="27.179136472301778" diaginertia="0.03397392059037722 0.8323610544642419 0.8323610544642419" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.3441817099200522 -0.0007746377907192787 0.01256943341300809" mass="21.06034333196795" fullinertia="0.015037642548660196 0.7750712293036258 0.7745332285451765 -0.0006773831499390564 0.010991359446002234 3.3282696071464496e-05" />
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
