<!--
  prescribed sweep "17-bit encoder, q' estimated, 1 ms" (sweep_encoder.toml), sample 102 of 400, seed 17
  sampled parameters: mass_scale = 1.188125486507114, com_shift_1_x = 0.00749558517818569, com_shift_1_y = 0.0060082251513280385, com_shift_1_z = 0.0017097308788732325, com_shift_2_x = -0.007864854299939841, com_shift_2_y = -0.005760716027162941, com_shift_2_z = 0.00033881358213131167, com_shift_3_x = 0.005096403432974901, com_shift_3_y = 0.01540355640899934, com_shift_3_z = 0.012644671092241969, payload_mass = 0.5658800943901793, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 0.7642289804364671, plant.disturbance_scale = 1.1249129115562981, plant.frequency_scale = 0.7750360703579723, loop.encoder_counts = 131072.0, loop.qd_estimator = 0.0, pp_itsmc_robust.plant_gain_min = 0.28
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.7642289804364671
       disturbance_scale = 1.1249129115562981
       frequency_scale = 0.7750360703579723
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 0.0, noise_qd = 0.0, delay_steps = 0, control_period = 1, seed = 428117463338009, encoder_counts = 131072, qd_estimator = 'difference', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 102
-->
<mujoco model="arm3dof">
  <compiler angle="radian" inertiafromgeom="false" autolimits="false" />
  <option timestep="0.001">
    <flag contact="disable" autoreset="disable" />
  </option>
  <size nuserdata="371" nkey="1" />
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
      <inertial pos="0.00749558517818569 0.0060082251513280385 0.22670973087887325" mass="23.76250973014228" diaginertia="0.43901236726437864 0.43901236726437864 0.0760400311364553" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.29213514570006016 -0.005760716027162941 0.00033881358213131167" mass="17.82188229760671" diaginertia="0.022277352872008386 0.5457951453642055 0.5457951453642055" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.3185035108199244 0.014703269476861326 0.012069810476163269" mass="12.44713495946132" fullinertia="0.009719529841880022 0.4082526670737194 0.4082944651601849 0.0024536827139458963 0.0020142108782384128 -0.00010520729907583195" />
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
