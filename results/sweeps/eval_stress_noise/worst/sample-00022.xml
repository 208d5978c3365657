<!--
  prescribed sweep "stress: noise larger than the design's figures" (eval_stress_noise.toml), sample 22 of 320, seed 1903
  sampled parameters: mass_scale = 0.6811313481166953, com_shift_1_x = -0.002291895044941991, com_shift_1_y = -0.005151732251160133, com_shift_1_z = 0.001781135521234268, com_shift_2_x = -0.011643326307760585, com_shift_2_y = -0.004807420087751775, com_shift_2_z = -0.01753526269219981, com_shift_3_x = -0.0021203382639885973, com_shift_3_y = 0.00810851933850426, com_shift_3_z = -0.015314715450032783, payload_mass = 0.7103917724750447, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 0.5698106249962233, plant.disturbance_scale = 1.2734018648552854, plant.frequency_scale = 0.5812466319244435, loop.delay_steps = 2.0, loop.torque_limit = 200.0, loop.noise_q = 2e-05, loop.noise_qd = 0.0005
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.5698106249962233
       disturbance_scale = 1.2734018648552854
       frequency_scale = 0.5812466319244435
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 2e-05, noise_qd = 0.0005, delay_steps = 2, torque_limit = 200.0, control_period = 1, seed = 3114471366131022, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 22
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
      <inertial pos="-0.002291895044941991 -0.005151732251160133 0.22678113552123427" mass="13.622626962333905" diaginertia="0.2516780331291189 0.2516780331291189 0.0435924062794685" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.2883566736922394 -0.004807420087751775 -0.01753526269219981" mass="10.21697022175043" diaginertia="0.012771212777188037 0.3128947130411069 0.3128947130411069" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.3264135905942573 0.007342705572770868 -0.013868308353951489" mass="7.521705253641997" fullinertia="0.0056422259618154 0.2659329648914008 0.2658243809931765 0.0015759193914011383 -0.0029764690745560088 7.98845823825626e-05" />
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
