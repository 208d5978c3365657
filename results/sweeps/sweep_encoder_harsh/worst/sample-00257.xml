<!--
  prescribed sweep "17-bit encoder and q' estimated, with sweep_harsh's noise and delay" (sweep_encoder_harsh.toml), sample 257 of 480, seed 21
  sampled parameters: mass_scale = 1.985607681499872, com_shift_1_x = 0.002771456882007204, com_shift_1_y = 0.00804777434851957, com_shift_1_z = 0.018599176000497306, com_shift_2_x = 0.00487200326321191, com_shift_2_y = -0.0043315759889366355, com_shift_2_z = -0.017591977172920336, com_shift_3_x = 0.00809954463803231, com_shift_3_y = -0.012933913898413219, com_shift_3_z = 0.01701710726576815, payload_mass = 3.8658170880749494, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 0.7033711082015401, plant.disturbance_scale = 0.6769707961863027, plant.frequency_scale = 1.5051101802778213, loop.noise_q = 3e-07, loop.delay_steps = 2.0, loop.encoder_counts = 131072.0, loop.qd_estimator = 0.0, pp_itsmc_robust.plant_gain_min = 0.28
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.7033711082015401
       disturbance_scale = 0.6769707961863027
       frequency_scale = 1.5051101802778213
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 3e-07, noise_qd = 0.0, delay_steps = 2, control_period = 1, seed = 3655582208629735, encoder_counts = 131072, qd_estimator = 'difference', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 257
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
      <inertial pos="0.002771456882007204 0.00804777434851957 0.2435991760004973" mass="39.71215362999744" diaginertia="0.7336820383142026 0.7336820383142026 0.1270788916159918" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.3048720032632119 -0.0043315759889366355 -0.017591977172920336" mass="29.78411522249808" diaginertia="0.0372301440281226 0.9121385286890037 0.9121385286890037" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.35566883960941487 -0.010826150261644853 0.0142439296971303" mass="23.721893903073667" fullinertia="0.01736320779661625 0.880273304479897 0.8798775763089131 -0.012216593536527032 0.016073331264318626 0.000712198555413617" />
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
