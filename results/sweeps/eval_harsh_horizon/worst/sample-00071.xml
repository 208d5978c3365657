<!--
  prescribed sweep 'held-out: the harsh family with torque limits, one frozen design: the implicit reaching law over 3 periods, no phi cap' (eval_harsh_horizon.toml), sample 71 of 360, seed 1901
  sampled parameters: mass_scale = 1.964959707634575, com_shift_1_x = -0.01268454403799374, com_shift_1_y = 0.01459399268457864, com_shift_1_z = -0.006183763246786996, com_shift_2_x = -0.0031083410876549134, com_shift_2_y = 0.01518465389034493, com_shift_2_z = -0.02172536257431977, com_shift_3_x = 0.011816134729054852, com_shift_3_y = -0.009615573237855736, com_shift_3_z = -1.4720128021364776e-05, payload_mass = 2.207472270606734, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 1.0659329600320717, plant.disturbance_scale = 1.2755598327642197, plant.frequency_scale = 1.0387234590434151, loop.noise_q = 1e-05, loop.noise_qd = 0.0001, loop.delay_steps = 2.0, loop.torque_limit = 200.0, pp_itsmc_robust.ablation = 0.0
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 1.0659329600320717
       disturbance_scale = 1.2755598327642197
       frequency_scale = 1.0387234590434151
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 1e-05, noise_qd = 0.0001, delay_steps = 2, torque_limit = 200.0, control_period = 1, seed = 3357263887047990, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 71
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
      <inertial pos="-0.01268454403799374 0.01459399268457864 0.21881623675321302" mass="39.2991941526915" diaginertia="0.7260526119709755 0.7260526119709755 0.1257574212886128" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.2968916589123451 0.01518465389034493 -0.02172536257431977" mass="29.474395614518627" diaginertia="0.03684299451814828 0.9026533656946328 0.9026533656946328" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.34092149562276397 -0.008644440697092018 -1.3233456871123192e-05" mass="21.857069346952482" fullinertia="0.01590316595135198 0.7621625866082787 0.7623460740385309 -0.005499229166383531 -8.418568019356099e-06 -2.8089482827875035e-07" />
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
