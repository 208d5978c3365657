<!--
  prescribed sweep 'harsh: far plants and an imperfect loop' (sweep_harsh.toml), sample 128 of 1080, seed 7
  sampled parameters: mass_scale = 1.8474179833015378, com_shift_1_x = 0.00027393947404758125, com_shift_1_y = -0.01125141377668905, com_shift_1_z = -0.001283045913354316, com_shift_2_x = 0.0011782896651169805, com_shift_2_y = -0.0033527428164755453, com_shift_2_z = 0.022065987499359, com_shift_3_x = -0.006619741230606202, com_shift_3_y = -0.0038846480070569736, com_shift_3_z = 0.0019701365845002186, payload_mass = 3.4738611375520243, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 0.8198915877774793, plant.disturbance_scale = 2.6814160399888833, plant.frequency_scale = 1.7660825850984405, loop.noise_q = 0.0, loop.noise_qd = 0.0001, loop.delay_steps = 0.0, loop.torque_limit = 200.0, pp_itsmc_robust.plant_gain_min = 0.28
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.8198915877774793
       disturbance_scale = 2.6814160399888833
       frequency_scale = 1.7660825850984405
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 0.0, noise_qd = 0.0001, delay_steps = 0, torque_limit = 200.0, control_period = 1, seed = 929497110246157, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 128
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
      <inertial pos="0.00027393947404758125 -0.01125141377668905 0.2237169540866457" mass="36.948359666030754" diaginertia="0.6826209448299182 0.6826209448299182 0.11823475093129843" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.30117828966511695 -0.0033527428164755453 0.022065987499359" mass="27.71126974952307" diaginertia="0.03463908718690383 0.8486576360791439 0.8486576360791439" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.34191098661410874 -0.003269799157317685 0.001658310079084876" mass="21.9480409705674" fullinertia="0.014834818358355418 0.8365310653574698 0.8365638409643429 -0.003482840969562552 0.0017663562823880736 2.2378443033681865e-05" />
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
