<!--
  prescribed sweep 'harsh: far plants and an imperfect loop' (sweep_harsh.toml), sample 468 of 1080, seed 7
  sampled parameters: mass_scale = 1.3379989875427842, com_shift_1_x = 0.0053495527345092456, com_shift_1_y = -0.006278290969601704, com_shift_1_z = 0.0072772608441485686, com_shift_2_x = -0.011148978705817332, com_shift_2_y = -0.013943153238638593, com_shift_2_z = -0.025091476714788966, com_shift_3_x = -0.008522274271402336, com_shift_3_y = -0.006809914755615233, com_shift_3_z = -0.002810288306579332, payload_mass = 1.6096603403999266, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 1.5035103678899446, plant.disturbance_scale = 2.1920518226549164, plant.frequency_scale = 1.3486895776821923, loop.noise_q = 3e-07, loop.noise_qd = 1e-05, loop.delay_steps = 0.0, loop.torque_limit = inf, pp_itsmc_robust.plant_gain_min = 0.28
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 1.5035103678899446
       disturbance_scale = 2.1920518226549164
       frequency_scale = 1.3486895776821923
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 3e-07, noise_qd = 1e-05, delay_steps = 0, control_period = 1, seed = 1317013698753440, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 468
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
      <inertial pos="0.0053495527345092456 -0.006278290969601704 0.23227726084414857" mass="26.759979750855685" diaginertia="0.4943906258970588 0.4943906258970588 0.0856319352027382" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.28885102129418266 -0.013943153238638593 -0.025091476714788966" mass="20.069984813141765" diaginertia="0.025087481016427205 0.6146432849024664 0.6146432849024664" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.3246083232991988 -0.006078633535187317 -0.0025085061057235785" mass="14.98965021582777" fullinertia="0.010781971254213934 0.543526971640652 0.5435822559897591 -0.003018747091286228 -0.0012457644413488142 -2.7497365210329058e-05" />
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
