<!--
  prescribed sweep 'stress: an actuator lag the design is not told of' (eval_stress_lag.toml), sample 66 of 160, seed 1971
  sampled parameters: mass_scale = 0.7122970094351454, com_shift_1_x = -0.008721433723010081, com_shift_1_y = 0.0057170795163340735, com_shift_1_z = -0.001000793945930408, com_shift_2_x = -0.007537382260672293, com_shift_2_y = 0.006205283045779342, com_shift_2_z = 0.006213102392988104, com_shift_3_x = 0.009032985096015984, com_shift_3_y = 0.005507131284417165, com_shift_3_z = 0.012163958182137809, payload_mass = 0.2035258297498388, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 1.1482401834234544, plant.disturbance_scale = 0.6751875305949611, plant.frequency_scale = 0.9200904039036447, loop.noise_q = 1e-05, loop.noise_qd = 0.0001, loop.delay_steps = 2.0, loop.torque_limit = 200.0, loop.actuator_lag = 0.002
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 1.1482401834234544
       disturbance_scale = 0.6751875305949611
       frequency_scale = 0.9200904039036447
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 1e-05, noise_qd = 0.0001, delay_steps = 2, torque_limit = 200.0, control_period = 1, seed = 3515474710486188, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.002, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 66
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
      <inertial pos="-0.008721433723010081 0.0057170795163340735 0.2239992060540696" mass="14.245940188702908" diaginertia="0.2631937449862862 0.2631937449862862 0.04558700860384931" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.2924626177393277 0.006205283045779342 0.006213102392988104" mass="10.684455141527181" diaginertia="0.013355568926908977 0.3272114387092699 0.3272114387092699" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.31711588089663445 0.005354146354675355 0.01182605044183348" mass="7.326495924101293" fullinertia="0.005733654748227072 0.23331976878323765 0.23329649243038775 0.00031706881602363196 0.0007003304660421914 -1.3255151345055767e-05" />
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
