<!--
  prescribed sweep 'harsh: far plants and an imperfect loop' (sweep_harsh.toml), sample 86 of 1080, seed 7
  sampled parameters: mass_scale = 1.7208842048763753, com_shift_1_x = -0.009661600943451101, com_shift_1_y = 0.0037710420276174956, com_shift_1_z = -0.0007939444005406835, com_shift_2_x = 0.0018667832780737208, com_shift_2_y = 0.0030795526550935538, com_shift_2_z = 0.0032532460763070583, com_shift_3_x = 0.007270900818436303, com_shift_3_y = -0.003491675317673298, com_shift_3_z = 0.002876385029958454, payload_mass = 4.193254107332266, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 1.816969956274138, plant.disturbance_scale = 1.6055371899194668, plant.frequency_scale = 1.306650863895697, loop.noise_q = 1e-05, loop.noise_qd = 0.0, loop.delay_steps = 1.0, loop.torque_limit = 200.0, pp_itsmc_robust.plant_gain_min = 0.28
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 1.816969956274138
       disturbance_scale = 1.6055371899194668
       frequency_scale = 1.306650863895697
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 1e-05, noise_qd = 0.0, delay_steps = 1, torque_limit = 200.0, control_period = 1, seed = 3093857379031923, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 86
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
      <inertial pos="-0.009661600943451101 0.0037710420276174956 0.22420605559945933" mass="34.417684097527506" diaginertia="0.6358667137018207 0.6358667137018207 0.11013658911208803" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.3018667832780737 0.0030795526550935538 0.0032532460763070583" mass="25.813263073145627" diaginertia="0.03226657884143203 0.7905311816150848 0.7905311816150848" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.3646245118164477 -0.002807560931843204 0.0023128227857197353" mass="21.402096156096018" fullinertia="0.013836076403089313 0.8120971631522931 0.8121103740931646 -0.0034462459422473675 0.0028389610533549868 3.386315287940361e-05" />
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
