<!--
  prescribed sweep 'held-out: the harsh family with torque limits, one frozen design' (eval_harsh.toml), sample 329 of 360, seed 1901
  sampled parameters: mass_scale = 1.8356336128424835, com_shift_1_x = 0.002994455530031969, com_shift_1_y = -0.007469543733526537, com_shift_1_z = -0.0031650280817597134, com_shift_2_x = 0.007516107072599843, com_shift_2_y = 0.008564763864499659, com_shift_2_z = -0.009461399722421372, com_shift_3_x = 0.014066839021876854, com_shift_3_y = 0.002258583151302183, com_shift_3_z = 0.013368086108691555, payload_mass = 4.420658547248441, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 0.5224171200013715, plant.disturbance_scale = 1.3657632881306538, plant.frequency_scale = 1.724171360155036, loop.noise_q = 1e-06, loop.noise_qd = 0.0, loop.delay_steps = 2.0, loop.torque_limit = 200.0
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.5224171200013715
       disturbance_scale = 1.3657632881306538
       frequency_scale = 1.724171360155036
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 1e-06, noise_qd = 0.0, delay_steps = 2, torque_limit = 200.0, control_period = 1, seed = 3382049310978036, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 329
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
      <inertial pos="0.002994455530031969 -0.007469543733526537 0.22183497191824028" mass="36.71267225684967" diaginertia="0.6782666199452977 0.6782666199452977 0.11748055122191894" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.30751610707259985 0.008564763864499659 -0.009461399722421372" mass="27.534504192637254" diaginertia="0.03441813024079656 0.8432441908995159 0.8432441908995159" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.3695619949903558 0.0018202274746799696 0.010773549605600697" mass="22.776994675673276" fullinertia="0.015339913758006033 0.8499458937695679 0.849327396763391 0.002300790957999402 0.013617905378822091 -0.00010756769707794816" />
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
