<!--
  prescribed sweep 'held-out: the harsh family with torque limits, one frozen design: the implicit reaching law over 3 periods with the estimate and the floor of both laws, no phi cap' (eval_harsh_floor.toml), sample 167 of 360, seed 1901
  sampled parameters: mass_scale = 1.9320165900732127, com_shift_1_x = -0.0049884973422069205, com_shift_1_y = -0.007204019353255347, com_shift_1_z = -0.012621797210060888, com_shift_2_x = -0.004133972825482739, com_shift_2_y = -0.009355366524046711, com_shift_2_z = -0.005866482068564286, com_shift_3_x = -0.012189067968576177, com_shift_3_y = 0.006028577801065369, com_shift_3_z = -0.009588892024634834, payload_mass = 3.455924237446348, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 0.6908237139505341, plant.disturbance_scale = 0.1833085094139909, plant.frequency_scale = 0.7292720698555335, loop.noise_q = 3e-07, loop.noise_qd = 0.0, loop.delay_steps = 2.0, loop.torque_limit = 200.0, pp_itsmc_robust.ablation = 0.0
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.6908237139505341
       disturbance_scale = 0.1833085094139909
       frequency_scale = 0.7292720698555335
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 3e-07, noise_qd = 0.0, delay_steps = 2, torque_limit = 200.0, control_period = 1, seed = 2733068371946270, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 167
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
      <inertial pos="-0.0049884973422069205 -0.007204019353255347 0.21237820278993913" mass="38.64033180146426" diaginertia="0.7138801300320521 0.7138801300320521 0.12364906176468561" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.29586602717451727 -0.009355366524046711 -0.005866482068564286" mass="28.98024885109819" diaginertia="0.03622531106387274 0.887520121064882 0.887520121064882" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.3351808607642697 0.005113833083528918 -0.00813392393497826" mass="22.776090138178475" fullinertia="0.015832221805914603 0.8733164264597296 0.8731534237228785 0.005517323548215459 -0.008775704903312987 0.00016946467764892528" />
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
