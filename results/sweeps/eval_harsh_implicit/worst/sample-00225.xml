<!--
  prescribed sweep 'held-out: the harsh family with torque limits, one frozen design: the implicit reaching law, no phi cap' (eval_harsh_implicit.toml), sample 225 of 360, seed 1901
  sampled parameters: mass_scale = 1.8124664958836376, com_shift_1_x = -0.006613991222071453, com_shift_1_y = -0.022293577013052093, com_shift_1_z = -0.01239034150901231, com_shift_2_x = 0.002733893402751199, com_shift_2_y = -0.015295435159556748, com_shift_2_z = -0.006174349142298585, com_shift_3_x = 0.015292334219028552, com_shift_3_y = -0.011089123895521363, com_shift_3_z = 0.012092830902174879, payload_mass = 2.256359984275984, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 0.7845037542994328, plant.disturbance_scale = 2.3325583750703096, plant.frequency_scale = 0.8304152015815675, loop.noise_q = 0.0, loop.noise_qd = 1e-05, loop.delay_steps = 1.0, loop.torque_limit = 200.0, pp_itsmc_robust.ablation = 0.0
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.7845037542994328
       disturbance_scale = 2.3325583750703096
       frequency_scale = 0.8304152015815675
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 0.0, noise_qd = 1e-05, delay_steps = 1, torque_limit = 200.0, control_period = 1, seed = 3306116994161070, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 225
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
      <inertial pos="-0.006613991222071453 -0.022293577013052093 0.2126096584909877" mass="36.24932991767275" diaginertia="0.6697063702290041 0.6697063702290041 0.11599785573655282" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.3027338934027512 -0.015295435159556748 -0.006174349142298585" mass="27.186997438254565" diaginertia="0.0339837467978182 0.832601796546546 0.832601796546546" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.34681199459321893 -0.009861459659381525 0.010754047410155038" mass="20.38102494311236" fullinertia="0.015039908664707205 0.7139319775760524 0.7138852891357043 -0.006335031114590907 0.006908432149423873 0.0002690776162230207" />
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
