<!--
  prescribed sweep 'saturation compensator: omega and conditional integration' (sweep_compensator.toml), sample 1115 of 1152, seed 19
  sampled parameters: mass_scale = 1.6258111105182589, com_shift_1_x = -0.006319730558507391, com_shift_1_y = 0.013020782804747017, com_shift_1_z = 0.01148883214540444, com_shift_2_x = 0.003293758216913045, com_shift_2_y = 0.007398030954147497, com_shift_2_z = 0.0007311122884517054, com_shift_3_x = -0.0038808458274145353, com_shift_3_y = 0.005277949612451356, com_shift_3_z = -0.007974287604355156, payload_mass = 4.548646334631192, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 1.0902374280870017, plant.disturbance_scale = 2.8747897003868976, plant.frequency_scale = 1.100265024493108, loop.noise_q = 1e-05, loop.noise_qd = 0.0001, loop.delay_steps = 0.0, loop.torque_limit = 200.0, pp_itsmc_robust.ablation = 0.0, pp_itsmc_robust.widen_recovery = 40.0, pp_itsmc_robust.plant_gain_min = 0.28
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 1.0902374280870017
       disturbance_scale = 2.8747897003868976
       frequency_scale = 1.100265024493108
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 1e-05, noise_qd = 0.0001, delay_steps = 0, torque_limit = 200.0, control_period = 1, seed = 2687461866747746, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 1115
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
      <inertial pos="-0.006319730558507391 0.013020782804747017 0.23648883214540445" mass="32.51622221036518" diaginertia="0.6007372053364967 0.6007372053364967 0.10405191107316857" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.303293758216913 0.007398030954147497 0.0007311122884517054" mass="24.387166657773882" diaginertia="0.030483958322217352 0.7468569788943251 0.7468569788943251" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.36255173020159054 0.004124116477783937 -0.0062309975127699075" mass="20.80675743981378" fullinertia="0.013331510794102264 0.8226846284735768 0.8225576262320673 0.005700545548605286 -0.008612774475729055 0.00014959083578476777" />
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
