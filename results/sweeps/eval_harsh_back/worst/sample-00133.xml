<!--
  prescribed sweep 'held-out: the harsh family with torque limits, kept or back on the true error' (eval_harsh_back.toml), sample 133 of 360, seed 1931
  sampled parameters: mass_scale = 1.9200705198353587, com_shift_1_x = -0.006307134385869034, com_shift_1_y = -0.0028367150322658684, com_shift_1_z = -0.018730527902256572, com_shift_2_x = 0.005696610899184738, com_shift_2_y = -0.012215197502465455, com_shift_2_z = 0.0033036237784287875, com_shift_3_x = -0.01147921699628782, com_shift_3_y = -0.013993165634191949, com_shift_3_z = 0.012899421525344781, payload_mass = 4.0333457318470955, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 0.675903144214573, plant.disturbance_scale = 0.41601270058566797, plant.frequency_scale = 1.738643802210188, loop.noise_q = 1e-05, loop.noise_qd = 1e-05, loop.delay_steps = 0.0, loop.torque_limit = 200.0
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.675903144214573
       disturbance_scale = 0.41601270058566797
       frequency_scale = 1.738643802210188
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 1e-05, noise_qd = 1e-05, delay_steps = 0, torque_limit = 200.0, control_period = 1, seed = 184552281350310, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 133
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
      <inertial pos="-0.006307134385869034 -0.0028367150322658684 0.20626947209774343" mass="38.40141039670718" diaginertia="0.709466057079165 0.709466057079165 0.12288451326946295" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.3056966108991847 -0.012215197502465455 0.0033036237784287875" mass="28.80105779753038" diaginertia="0.03600132224691297 0.8820323950493678 0.8820323950493678" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.34259242871909845 -0.011564003579961657 0.010660129423039979" mass="23.234050930200684" fullinertia="0.016567851502293167 0.9076380607713987 0.9077361013814458 -0.014527896673182588 0.013392356523396362 0.0006016499748240658" />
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
