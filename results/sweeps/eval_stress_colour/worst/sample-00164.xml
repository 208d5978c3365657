<!--
  prescribed sweep 'stress: coloured noise the design is not told of' (eval_stress_colour.toml), sample 164 of 270, seed 1981
  sampled parameters: mass_scale = 0.6077873929583543, com_shift_1_x = -0.008866456184994561, com_shift_1_y = -0.011419051849861011, com_shift_1_z = 0.0028071107243518006, com_shift_2_x = 0.019536203473303065, com_shift_2_y = 0.0066871511171225, com_shift_2_z = -0.013606703143943301, com_shift_3_x = -0.002058620780236588, com_shift_3_y = 0.0010049553639798344, com_shift_3_z = 0.008641796306909361, payload_mass = 0.0670289849063549, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 1.431954296657614, plant.disturbance_scale = 2.083566284612668, plant.frequency_scale = 1.0750728534339824, loop.delay_steps = 2.0, loop.torque_limit = 200.0, loop.noise_q = 1e-05, loop.noise_qd = 0.0001, loop.noise_cutoff_hz = 20.0
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 1.431954296657614
       disturbance_scale = 2.083566284612668
       frequency_scale = 1.0750728534339824
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 1e-05, noise_qd = 0.0001, delay_steps = 2, torque_limit = 200.0, control_period = 1, seed = 2946503343225163, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = 20.0
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 164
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
      <inertial pos="-0.008866456184994561 -0.011419051849861011 0.2278071107243518" mass="12.155747859167086" diaginertia="0.2245774416981119 0.2245774416981119 0.03889839314933467" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.319536203473303 0.0066871511171225 -0.013606703143943301" mass="9.116810894375314" diaginertia="0.011396013617969143 0.279202333640244 0.279202333640244" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.3012362535269506 0.0009939932480829462 0.008547531052880086" mass="6.144902914489898" fullinertia="0.004867317264676012 0.1908212934108286 0.19081640920285198 2.012506593279175e-05 0.0001730591493790932 -5.757714181607172e-07" />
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
