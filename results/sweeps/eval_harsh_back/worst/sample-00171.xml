<!--
  prescribed sweep 'held-out: the harsh family with torque limits, kept or back on the true error' (eval_harsh_back.toml), sample 171 of 360, seed 1931
  sampled parameters: mass_scale = 1.998167962505527, com_shift_1_x = -0.007283301573661539, com_shift_1_y = -0.012500293766139176, com_shift_1_z = 0.007071354517683099, com_shift_2_x = -0.000394458314127358, com_shift_2_y = 0.0008861601494295429, com_shift_2_z = 0.007713187228690494, com_shift_3_x = -0.0034220072612245046, com_shift_3_y = 0.012666924558236337, com_shift_3_z = -0.0023245947268473554, payload_mass = 4.976702441103415, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 0.6900622486068295, plant.disturbance_scale = 2.1831624383087167, plant.frequency_scale = 1.0690226084351615, loop.noise_q = 3e-07, loop.noise_qd = 1e-05, loop.delay_steps = 1.0, loop.torque_limit = 200.0
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.6900622486068295
       disturbance_scale = 2.1831624383087167
       frequency_scale = 1.0690226084351615
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 3e-07, noise_qd = 1e-05, delay_steps = 1, torque_limit = 200.0, control_period = 1, seed = 2190041105206061, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 171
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
      <inertial pos="-0.007283301573661539 -0.012500293766139176 0.2320713545176831" mass="39.96335925011054" diaginertia="0.7383230621457922 0.7383230621457922 0.12788274960035373" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.2996055416858726 0.0008861601494295429 0.007713187228690494" mass="29.972519437582907" diaginertia="0.03746564929697863 0.9179084077759765 0.9179084077759765" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.35708035383809184 0.010141139264816879 -0.001861070439855867" mass="24.958382066158684" fullinertia="0.01664616657640944 0.9742832271358592 0.9749009892483242 0.015313536525039062 -0.002810292750369596 0.00011732097673733689" />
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
