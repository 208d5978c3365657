<!--
  prescribed sweep "sensing: encoder, q' estimator, control period" (sweep_sensing.toml), sample 20 of 360, seed 12
  sampled parameters: mass_scale = 1.67166449520615, com_shift_1_x = 0.002676475499882662, com_shift_1_y = -0.015550939931980009, com_shift_1_z = -0.00011188985697124643, com_shift_2_x = -0.01683126278038542, com_shift_2_y = 0.01362608727343544, com_shift_2_z = -0.02068683762037429, com_shift_3_x = -0.0012682436186081173, com_shift_3_y = 0.003521322111252232, com_shift_3_z = 0.024712290962919825, payload_mass = 3.6490136158230113, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 0.7740426369514427, plant.disturbance_scale = 0.698783058658132, plant.frequency_scale = 1.1617849486751595, loop.control_period = 2.0, loop.encoder_counts = 131072.0, loop.qd_estimator = 2.0, pp_itsmc_robust.plant_gain_min = 0.28
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.7740426369514427
       disturbance_scale = 0.698783058658132
       frequency_scale = 1.1617849486751595
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 0.0, noise_qd = 0.0, delay_steps = 0, control_period = 2, seed = 3245041230806585, encoder_counts = 131072, qd_estimator = 'levant', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 20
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
      <inertial pos="0.002676475499882662 -0.015550939931980009 0.22488811014302876" mass="33.433289904123" diaginertia="0.6176800309786724 0.6176800309786724 0.1069865276931936" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.28316873721961455 0.01362608727343544 -0.02068683762037429" mass="25.074967428092247" diaginertia="0.03134370928511531 0.7679208774853251 0.7679208774853251" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.35271144573516355 0.0028903897853062043 0.020284470183086264" mass="20.365658567884513" fullinertia="0.015239617559477867 0.7818673703945314 0.7800753480701457 0.003177497760840641 0.022299365612990223 -0.00026064230420291834" />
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
