<!--
  prescribed sweep "17-bit encoder and q' estimated, with sweep_harsh's noise and delay" (sweep_encoder_harsh.toml), sample 213 of 480, seed 21
  sampled parameters: mass_scale = 1.9671639079190126, com_shift_1_x = 0.013494353339738224, com_shift_1_y = 4.507949872368357e-06, com_shift_1_z = -0.0009569859907069753, com_shift_2_x = 0.001910378370754712, com_shift_2_y = -0.011948214568931454, com_shift_2_z = -0.005647089609352772, com_shift_3_x = 0.012476911840836564, com_shift_3_y = 0.003467879451876954, com_shift_3_z = 0.002098728243737504, payload_mass = 2.2812177506260554, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 1.5215875757326673, plant.disturbance_scale = 2.1373176506894422, plant.frequency_scale = 1.7102360189104804, loop.noise_q = 1e-05, loop.delay_steps = 0.0, loop.encoder_counts = 131072.0, loop.qd_estimator = 0.0, pp_itsmc_robust.plant_gain_min = 0.28
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 1.5215875757326673
       disturbance_scale = 2.1373176506894422
       frequency_scale = 1.7102360189104804
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 1e-05, noise_qd = 0.0, delay_steps = 0, control_period = 1, seed = 2473600910765298, encoder_counts = 131072, qd_estimator = 'difference', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 213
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
      <inertial pos="0.013494353339738224 4.507949872368357e-06 0.22404301400929302" mass="39.34327815838025" diaginertia="0.7268670639760751 0.7268670639760751 0.1258984901068168" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.3019103783707547 -0.011948214568931454 -0.005647089609352772" mass="29.50745861878519" diaginertia="0.036884323273481484 0.9036659202002963 0.9036659202002963" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.342354698477365 0.0031075168701874298 0.0018806401761812266" mass="21.95285682981618" fullinertia="0.015770898650982735 0.7670170994364209 0.7670326791071409 0.0020382289305087447 0.0012335171054882932 -1.4877722171979452e-05" />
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
