<!--
  prescribed sweep 'held-out: the harsh family with torque limits, one frozen design: the implicit reaching law over 3 periods, no phi cap' (eval_harsh_horizon.toml), sample 315 of 360, seed 1901
  sampled parameters: mass_scale = 1.885992943175065, com_shift_1_x = 0.0009045491548991612, com_shift_1_y = -0.01318934606317581, com_shift_1_z = 0.012578396938751289, com_shift_2_x = -0.011300885427352986, com_shift_2_y = -0.015235665799704812, com_shift_2_z = -0.004743346402965405, com_shift_3_x = 0.016426178488515467, com_shift_3_y = 0.029803562732552923, com_shift_3_z = -0.007000139292647843, payload_mass = 3.738987497693953, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 0.5749449416229658, plant.disturbance_scale = 1.0212037900210065, plant.frequency_scale = 0.721272053616285, loop.noise_q = 3e-07, loop.noise_qd = 1e-05, loop.delay_steps = 1.0, loop.torque_limit = 200.0, pp_itsmc_robust.ablation = 0.0
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.5749449416229658
       disturbance_scale = 1.0212037900210065
       frequency_scale = 0.721272053616285
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 3e-07, noise_qd = 1e-05, delay_steps = 1, torque_limit = 200.0, control_period = 1, seed = 4246221011755564, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 315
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
      <inertial pos="0.0009045491548991612 -0.01318934606317581 0.2375783969387513" mass="37.7198588635013" diaginertia="0.6968743925031865 0.6968743925031865 0.12070354836320417" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.288699114572647 -0.015235665799704812 -0.004743346402965405" mass="28.289894147625976" diaginertia="0.03536236768453247 0.8663780082710455 0.8663780082710455" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.36334342574487744 0.024872567641431472 -0.005841967271438077" mass="22.598916929444602" fullinertia="0.018012526153404883 0.8244167486429617 0.8270355225695576 0.02637186048230959 -0.006194115060640239 0.0006510004900962475" />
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
