<!--
  prescribed sweep 'ablation of pp_itsmc_robust' (sweep_ablation.toml), sample 1758 of 1792, seed 13
  sampled parameters: mass_scale = 1.634813288609275, com_shift_1_x = -0.010902856494925044, com_shift_1_y = -0.004114071127307049, com_shift_1_z = -0.021379749388783186, com_shift_2_x = -0.014570083147711733, com_shift_2_y = -0.002217438580235895, com_shift_2_z = -0.00027798516983990686, com_shift_3_x = 0.00592093459812637, com_shift_3_y = -0.016886224523728427, com_shift_3_z = -0.02214811456111088, payload_mass = 4.37938341753718, damping = 0.0, armature = 0.0, frictionloss = 0.0, friction_scale = 0.6573590823123289, disturbance_scale = 2.8589243471775774, frequency_scale = 1.579595332327459, noise_q = 1e-06, noise_qd = 0.0, delay_steps = 2.0, torque_limit = 200.0, control_period = 1.0, encoder_bits = 0.0, qd_estimator = 0.0, robust_ablation = 1.0
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.6573590823123289
       disturbance_scale = 2.8589243471775774
       frequency_scale = 1.579595332327459
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 1e-06, noise_qd = 0.0, delay_steps = 2, control_period = 1, seed = 1449330175294208, torque_limit = 200.0
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 1758
-->
<mujoco model="arm3dof">
  <compiler angle="radian" inertiafromgeom="false" autolimits="false" />
  <option timestep="0.001">
    <flag contact="disable" autoreset="disable" />
  </option>
  <size nuserdata="287" nkey="1" />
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
      <inertial pos="-0.010902856494925044 -0.004114071127307049 0.20362025061121683" mass="32.6962657721855" diaginertia="0.6040635101411271 0.6040635101411271 0.1046280504709936" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.28542991685228825 -0.002217438580235895 -0.00027798516983990686" mass="24.522199329139124" diaginertia="0.030652749161423905 0.7509923544548857 0.7509923544548857" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.3680550062157786 -0.013318442905287478 -0.017468582087572005" mass="20.72751630362993" fullinertia="0.015757788447505774 0.7973960806056105 0.7966866295131028 -0.017152622607547883 -0.02249752453555501 -0.0012918235101717327" />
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
