<!--
  prescribed sweep 'held-out: the harsh family with torque limits, kept or back on the true error' (eval_harsh_back.toml), sample 167 of 360, seed 1931
  sampled parameters: mass_scale = 0.7271665713107288, com_shift_1_x = -0.00246667733404533, com_shift_1_y = -0.00962873982308085, com_shift_1_z = -0.021302879476852533, com_shift_2_x = -0.008654511599103019, com_shift_2_y = 0.014612736006655002, com_shift_2_z = -0.0016118533019778595, com_shift_3_x = -0.007374404787924085, com_shift_3_y = 0.009014041918816908, com_shift_3_z = 0.0040228897126210915, payload_mass = 0.713999482730508, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 0.6576229029950084, plant.disturbance_scale = 2.0211462532914233, plant.frequency_scale = 1.7106105379712662, loop.noise_q = 3e-07, loop.noise_qd = 0.0, loop.delay_steps = 2.0, loop.torque_limit = 200.0
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.6576229029950084
       disturbance_scale = 2.0211462532914233
       frequency_scale = 1.7106105379712662
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 3e-07, noise_qd = 0.0, delay_steps = 2, torque_limit = 200.0, control_period = 1, seed = 4304368014589438, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 167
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
      <inertial pos="-0.00246667733404533 -0.00962873982308085 0.20369712052314748" mass="14.543331426214577" diaginertia="0.2686880480993143 0.2686880480993143 0.04653866056388665" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.29134548840089697 0.014612736006655002 -0.0016118533019778595" mass="10.907498569660932" diaginertia="0.013634373212076166 0.33404214369586605 0.33404214369586605" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.32010798529995027 0.008208095124215388 0.003663202560273353" mass="7.985665195837797" fullinertia="0.005880682012811865 0.28249570712071126 0.2825380126279529 0.001801390959169948 0.0008039453580669131 -2.357644958451704e-05" />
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
