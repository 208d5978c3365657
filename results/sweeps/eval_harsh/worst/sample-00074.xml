<!--
  prescribed sweep 'held-out: the harsh family with torque limits, one frozen design' (eval_harsh.toml), sample 74 of 360, seed 1901
  sampled parameters: mass_scale = 1.9731575685588498, com_shift_1_x = -0.007890646309962345, com_shift_1_y = 0.005599601005028575, com_shift_1_z = 0.009746906362566364, com_shift_2_x = -0.005113993764537336, com_shift_2_y = 0.012277028029534573, com_shift_2_z = 0.0014015440789590294, com_shift_3_x = -0.0016805059180407275, com_shift_3_y = -0.003188444315193629, com_shift_3_z = 0.010348624147986398, payload_mass = 2.729878644411876, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 0.5120296022150355, plant.disturbance_scale = 1.7483470460861088, plant.frequency_scale = 1.6354702257084304, loop.noise_q = 0.0, loop.noise_qd = 0.0, loop.delay_steps = 1.0, loop.torque_limit = 300.0
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.5120296022150355
       disturbance_scale = 1.7483470460861088
       frequency_scale = 1.6354702257084304
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 0.0, noise_qd = 0.0, delay_steps = 1, torque_limit = 300.0, control_period = 1, seed = 1967344985769312, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 74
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
      <inertial pos="-0.007890646309962345 0.005599601005028575 0.23474690636256637" mass="39.463151371177" diaginertia="0.729081721582495 0.729081721582495 0.1262820843877664" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.2948860062354626 0.012277028029534573 0.0014015440789590294" mass="29.597363528382747" diaginertia="0.036996704410478434 0.9064192580567216 0.9064192580567216" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.33498458078745647 -0.0028009330740662876 0.009090892228869269" mass="22.461454330000375" fullinertia="0.016066462197307098 0.8183504816881746 0.8181180390522664 -0.0023067117117543767 0.0074868149363476405 7.912772636754207e-05" />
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
