<!--
  prescribed sweep "phi cap: delay against estimated q'" (sweep_phi_cap.toml), sample 165 of 720, seed 23
  sampled parameters: mass_scale = 0.546175392448752, com_shift_1_x = 0.005909135166482915, com_shift_1_y = -0.014758832355440898, com_shift_1_z = 0.016224059226487054, com_shift_2_x = -0.004247990349466222, com_shift_2_y = -0.005051027433240156, com_shift_2_z = 0.012491211790038028, com_shift_3_x = -0.008317902489226382, com_shift_3_y = -0.009896703310187202, com_shift_3_z = 0.011151983710444268, payload_mass = 0.3463018529719636, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 1.7009836301697536, plant.disturbance_scale = 2.2304420922846164, plant.frequency_scale = 1.3459694498909767, loop.delay_steps = 2.0, loop.encoder_counts = 131072.0, loop.qd_estimator = 1.0, pp_itsmc_robust.phi_cap = 0.4, pp_itsmc_robust.plant_gain_min = 0.28
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 1.7009836301697536
       disturbance_scale = 2.2304420922846164
       frequency_scale = 1.3459694498909767
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 0.0, noise_qd = 0.0, delay_steps = 2, control_period = 1, seed = 298733896634872, encoder_counts = 131072, qd_estimator = 'difference', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 165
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
      <inertial pos="0.005909135166482915 -0.014758832355440898 0.24122405922648707" mass="10.92350784897504" diaginertia="0.20181180750981387 0.20181180750981387 0.03495522511672013" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.2957520096505338 -0.005051027433240156 0.012491211790038028" mass="8.19263088673128" diaginertia="0.0102407886084141 0.2508993209061455 0.2508993209061455" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.3100653680969165 -0.009306618292764949 0.010487053349715317" mass="5.808055777459484" fullinertia="0.004441799719566087 0.19703444805812542 0.19702584363171352 -0.0009936775088490706 0.0011197138122462382 3.5941718929237005e-05" />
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
