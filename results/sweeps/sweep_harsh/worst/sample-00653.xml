<!--
  prescribed sweep 'harsh: far plants and an imperfect loop' (sweep_harsh.toml), sample 653 of 1080, seed 7
  sampled parameters: mass_scale = 1.8002426189817007, com_shift_1_x = 0.003860940174566648, com_shift_1_y = -0.0025350200517651983, com_shift_1_z = 0.01866098281316735, com_shift_2_x = 0.0004847081503974995, com_shift_2_y = -0.001586993068641307, com_shift_2_z = -0.012039079439273143, com_shift_3_x = 0.010717275772189791, com_shift_3_y = -0.0019374489569834938, com_shift_3_z = 0.0007847324046077273, payload_mass = 3.4283116623732006, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 0.582177951896037, plant.disturbance_scale = 2.0473022636899856, plant.frequency_scale = 0.5328434030654801, loop.noise_q = 0.0, loop.noise_qd = 0.0, loop.delay_steps = 1.0, loop.torque_limit = 200.0, pp_itsmc_robust.plant_gain_min = 0.28
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.582177951896037
       disturbance_scale = 2.0473022636899856
       frequency_scale = 0.5328434030654801
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 0.0, noise_qd = 0.0, delay_steps = 1, torque_limit = 200.0, control_period = 1, seed = 1848235352625048, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 653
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
      <inertial pos="0.003860940174566648 -0.0025350200517651983 0.24366098281316736" mass="36.004852379634016" diaginertia="0.6651896477137383 0.6651896477137383 0.11521552761482885" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.30048470815039746 -0.001586993068641307 -0.012039079439273143" mass="27.00363928472551" diaginertia="0.03375454910590689 0.8269864530947187 0.8269864530947187" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.35699432624210325 -0.0016275119450014036 0.0006591974242858114" mass="21.43073785219021" fullinertia="0.014414524620892839 0.7882767315090006 0.7882857682908144 -0.0016140871477531979 0.0006537599270098275 4.378507192518439e-06" />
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
