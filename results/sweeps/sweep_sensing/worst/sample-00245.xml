<!--
  prescribed sweep "sensing: encoder, q' estimator, control period" (sweep_sensing.toml), sample 245 of 360, seed 12
  sampled parameters: mass_scale = 1.9438147647206945, com_shift_1_x = 0.018168712299642537, com_shift_1_y = -0.00865640364786212, com_shift_1_z = -0.009576120843715587, com_shift_2_x = 0.016056330319446758, com_shift_2_y = 0.006378214366648758, com_shift_2_z = -0.0030542133563270387, com_shift_3_x = -0.0022261793263233416, com_shift_3_y = -0.0023014003153741334, com_shift_3_z = -0.017404383151056996, payload_mass = 0.7618816273105061, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 0.5515773134616443, plant.disturbance_scale = 2.6524636663259993, plant.frequency_scale = 0.6301664189584568, loop.control_period = 4.0, loop.encoder_counts = 16384.0, loop.qd_estimator = 2.0, pp_itsmc_robust.plant_gain_min = 0.28
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.5515773134616443
       disturbance_scale = 2.6524636663259993
       frequency_scale = 0.6301664189584568
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 0.0, noise_qd = 0.0, delay_steps = 0, control_period = 4, seed = 1863468029826867, encoder_counts = 16384, qd_estimator = 'levant', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 245
-->
<mujoco model="arm3dof">
  <compiler angle="radian" inertiafromgeom="false" autolimits="false" />
  <option timestep="0.001">
    <flag contact="disable" autoreset="disable" />
  </option>
  <size nuserdata="371" nkey="1" />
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
      <inertial pos="0.018168712299642537 -0.00865640364786212 0.21542387915628441" mass="38.87629529441389" diaginertia="0.7182395555642966 0.7182395555642966 0.12440414494212444" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.31605633031944674 0.006378214366648758 -0.0030542133563270387" mass="29.157221470810416" diaginertia="0.03644652683851302 0.892939907543569 0.892939907543569" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.3091728424370486 -0.00221459872743871 -0.016747944510436284" mass="20.20002927451745" fullinertia="0.015776480263235824 0.6581077955928281 0.6578895995783345 -0.0005099347726559413 -0.0038563913049209524 -2.936575575661304e-05" />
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
