<!--
  prescribed sweep "phi cap: delay against estimated q'" (sweep_phi_cap.toml), sample 333 of 720, seed 23
  sampled parameters: mass_scale = 1.658010539191612, com_shift_1_x = 0.0005427516244420285, com_shift_1_y = 0.00026130946943587536, com_shift_1_z = -0.003851690988841228, com_shift_2_x = 0.0018296716902398609, com_shift_2_y = -0.004295175211240737, com_shift_2_z = 8.669662548129829e-05, com_shift_3_x = 0.010190693623393417, com_shift_3_y = -6.385206213969294e-05, com_shift_3_z = -0.013277088461283644, payload_mass = 0.5538186581648302, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 0.6072961112451938, plant.disturbance_scale = 1.8981801099358677, plant.frequency_scale = 0.769881540772735, loop.delay_steps = 2.0, loop.encoder_counts = 131072.0, loop.qd_estimator = 1.0, pp_itsmc_robust.phi_cap = 0.4, pp_itsmc_robust.plant_gain_min = 0.28
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.6072961112451938
       disturbance_scale = 1.8981801099358677
       frequency_scale = 0.769881540772735
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 0.0, noise_qd = 0.0, delay_steps = 2, control_period = 1, seed = 107406153170954, encoder_counts = 131072, qd_estimator = 'difference', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 333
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
      <inertial pos="0.0005427516244420285 0.00026130946943587536 0.22114830901115878" mass="33.16021078383224" diaginertia="0.6126348942313006 0.6126348942313006 0.10611267450826317" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.30182967169023983 -0.004295175211240737 8.669662548129829e-05" mass="24.87015808787418" diaginertia="0.031087697609842722 0.7616485914411467 0.7616485914411467" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.31955818006211234 -6.178817629124977e-05 -0.012847934036735516" mass="17.13392405008095" fullinertia="0.013358558633492083 0.5491410932757841 0.5490466233257892 -9.917113586445403e-06 -0.0020621165543529417 -4.54334596821843e-07" />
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
