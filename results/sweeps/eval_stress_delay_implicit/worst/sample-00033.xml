<!--
  prescribed sweep 'stress: a delay the design is not told of: the implicit reaching law, no phi cap' (eval_stress_delay_implicit.toml), sample 33 of 200, seed 1902
  sampled parameters: mass_scale = 1.9466991791974229, com_shift_1_x = -0.015434618648973475, com_shift_1_y = -0.012637974367745554, com_shift_1_z = -0.0126034306484469, com_shift_2_x = -0.007358730618031908, com_shift_2_y = 0.00780854491166639, com_shift_2_z = -0.0031830174782585758, com_shift_3_x = -0.013821193764400212, com_shift_3_y = -0.0016340266473286024, com_shift_3_z = 0.005524452258793814, payload_mass = 2.2763608507468964, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 0.9034028077642159, plant.disturbance_scale = 1.814219881314369, plant.frequency_scale = 1.014414424298676, loop.noise_q = 1e-05, loop.noise_qd = 0.0001, loop.torque_limit = 200.0, loop.delay_steps = 6.0, pp_itsmc_robust.ablation = 0.0
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.9034028077642159
       disturbance_scale = 1.814219881314369
       frequency_scale = 1.014414424298676
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 1e-05, noise_qd = 0.0001, delay_steps = 6, torque_limit = 200.0, control_period = 1, seed = 2924166783118249, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 33
-->
<mujoco model="arm3dof">
  <compiler angle="radian" inertiafromgeom="false" autolimits="false" />
  <option timestep="0.001">
    <flag contact="disable" autoreset="disable" />
  </option>
  <size nuserdata="491" nkey="1" />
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
      <inertial pos="-0.015434618648973475 -0.012637974367745554 0.2123965693515531" mass="38.93398358394846" diaginertia="0.7193053467134477 0.7193053467134477 0.12458874746863506" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.2926412693819681 0.00780854491166639 -0.0031830174782585758" mass="29.200487687961342" diaginertia="0.036500609609951676 0.8942649354438161 0.8942649354438161" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.31903345801622485 -0.0014629566955058216 0.004946084835408057" mass="21.743352642721128" fullinertia="0.01564123531361665 0.792572897852962 0.7925161393007006 -0.0010450927836403523 0.0035333360068943824 1.839762675036389e-05" />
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
