<!--
  prescribed sweep 'stress: coloured noise the design is not told of' (eval_stress_colour.toml), sample 230 of 270, seed 1981
  sampled parameters: mass_scale = 1.9173516748029658, com_shift_1_x = 0.004600928463346547, com_shift_1_y = 0.008058678978651543, com_shift_1_z = -0.003232080459739679, com_shift_2_x = -0.010562168679005153, com_shift_2_y = 0.004813806145763781, com_shift_2_z = -0.008406440898238417, com_shift_3_x = -0.002594552122367682, com_shift_3_y = 0.005321542728198506, com_shift_3_z = 0.0035831698301177616, payload_mass = 3.3728223541465123, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 0.6003875413635181, plant.disturbance_scale = 0.38285293568779133, plant.frequency_scale = 0.6844029477870547, loop.delay_steps = 2.0, loop.torque_limit = 200.0, loop.noise_q = 2e-05, loop.noise_qd = 0.0002, loop.noise_cutoff_hz = 20.0
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.6003875413635181
       disturbance_scale = 0.38285293568779133
       frequency_scale = 0.6844029477870547
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 2e-05, noise_qd = 0.0002, delay_steps = 2, torque_limit = 200.0, control_period = 1, seed = 3131354211370618, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = 20.0
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 230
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
      <inertial pos="0.004600928463346547 0.008058678978651543 0.22176791954026032" mass="38.34703349605932" diaginertia="0.7084614438396959 0.7084614438396959 0.12271050718738981" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.2894378313209948 0.004813806145763781 -0.008406440898238417" mass="28.760275122044487" diaginertia="0.03595034390255561 0.8807834256126124 0.8807834256126124" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.3426721168927704 0.004525465893246559 0.003047145101359998" mass="22.54633910217617" fullinertia="0.015456865211337186 0.8455399729261538 0.845584372832884 0.0046186799446885024 0.0031099091895068365 -5.4692044244356636e-05" />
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
