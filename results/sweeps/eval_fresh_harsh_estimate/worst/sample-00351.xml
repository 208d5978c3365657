<!--
  prescribed sweep 'held-out, a fresh seed: the harsh family with torque limits, one frozen design: the implicit reaching law over 3 periods with a low-passed disturbance estimate, no phi cap' (eval_fresh_harsh_estimate.toml), sample 351 of 360, seed 2201
  sampled parameters: mass_scale = 1.8663570159802805, com_shift_1_x = -0.003641157374635485, com_shift_1_y = -0.013383383373796093, com_shift_1_z = 0.009065262134242717, com_shift_2_x = 0.014399876316779928, com_shift_2_y = 9.191550205841935e-05, com_shift_2_z = 0.0031167663203954666, com_shift_3_x = 0.0054495777775789645, com_shift_3_y = 0.02019681786709043, com_shift_3_z = 0.020281135864260648, payload_mass = 1.229683725270783, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 0.5008685246161289, plant.disturbance_scale = 2.924631695494382, plant.frequency_scale = 0.9620287358139608, loop.noise_q = 1e-05, loop.noise_qd = 1e-05, loop.delay_steps = 1.0, loop.torque_limit = 200.0, pp_itsmc_robust.ablation = 0.0
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.5008685246161289
       disturbance_scale = 2.924631695494382
       frequency_scale = 0.9620287358139608
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 1e-05, noise_qd = 1e-05, delay_steps = 1, torque_limit = 200.0, control_period = 1, seed = 2684187914106523, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 351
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
      <inertial pos="-0.003641157374635485 -0.013383383373796093 0.23406526213424272" mass="37.32714031960561" diaginertia="0.6896189174047136 0.6896189174047136 0.11944684902273796" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.3143998763167799 9.191550205841935e-05 0.0031167663203954666" mass="27.995355239704207" diaginertia="0.03499419404963026 0.8573577542159413 0.8573577542159413" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.3236569491091397 0.018948369605338033 0.019027475560804735" mass="19.893253885073587" fullinertia="0.015875985612245035 0.6679395862019641 0.6679356486966284 0.00686317262082783 0.006891825103284713 -0.00047256064117190644" />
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
