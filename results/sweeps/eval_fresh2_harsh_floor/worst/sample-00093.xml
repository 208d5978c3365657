<!--
  prescribed sweep 'held-out, a second fresh seed: held-out: the harsh family with torque limits, one frozen design: the implicit reaching law over 3 periods with the estimate and the floor of both laws, no phi cap' (eval_fresh2_harsh_floor.toml), sample 93 of 360, seed 2301
  sampled parameters: mass_scale = 1.8818980635085798, com_shift_1_x = 0.004429144789210876, com_shift_1_y = 0.0020775304302010425, com_shift_1_z = 0.022753860878283714, com_shift_2_x = 0.010182666301868997, com_shift_2_y = -0.015370504686985339, com_shift_2_z = 0.013006504487962676, com_shift_3_x = 0.0012312352983149203, com_shift_3_y = -0.012180055424317967, com_shift_3_z = 0.004259849256876342, payload_mass = 2.6323797761758048, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 1.1951370941315331, plant.disturbance_scale = 2.058799231571061, plant.frequency_scale = 1.461600316606048, loop.noise_q = 3e-07, loop.noise_qd = 0.0, loop.delay_steps = 1.0, loop.torque_limit = 200.0, pp_itsmc_robust.ablation = 0.0
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 1.1951370941315331
       disturbance_scale = 2.058799231571061
       frequency_scale = 1.461600316606048
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 3e-07, noise_qd = 0.0, delay_steps = 1, torque_limit = 200.0, control_period = 1, seed = 2429586266197734, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 93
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
      <inertial pos="0.004429144789210876 0.0020775304302010425 0.24775386087828372" mass="37.637961270171594" diaginertia="0.6953613344664202 0.6953613344664202 0.12044147606454911" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.31018266630186897 -0.015370504686985339 0.013006504487962676" mass="28.228470952628697" diaginertia="0.03528558869078587 0.8644969229242538 0.8644969229242538" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.3378943111534415 -0.010685393502790474 0.003737106604737977" mass="21.451360411261604" fullinertia="0.015439691472865877 0.7782779266495312 0.778578621217812 -0.008403771923758413 0.002939132896957661 0.00011982109850112664" />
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
