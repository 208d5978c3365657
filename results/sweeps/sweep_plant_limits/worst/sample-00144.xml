<!--
  prescribed sweep 'plant limits (ideal loop)' (sweep_plant_limits.toml), sample 144 of 1024, seed 99
  sampled parameters: mass_scale = 0.49326962376971234, com_shift_1_x = -0.009327810169662427, com_shift_1_y = -0.0005448578064314402, com_shift_1_z = 0.012964469304673584, com_shift_2_x = 0.00016342734376018634, com_shift_2_y = 0.008249755477970052, com_shift_2_z = 0.0149875552693712, com_shift_3_x = -0.01031577523368169, com_shift_3_y = 0.0015414374041897345, com_shift_3_z = -0.0003205575641150146, payload_mass = 14.762035417950809, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 1.9789816062470424, plant.disturbance_scale = 7.43861043968742, plant.frequency_scale = 0.7709739287409275
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 1.9789816062470424
       disturbance_scale = 7.43861043968742
       frequency_scale = 0.7709739287409275
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 0.0, noise_qd = 0.0, delay_steps = 0, control_period = 1, seed = 2004181918061072, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 144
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
      <inertial pos="-0.009327810169662427 -0.0005448578064314402 0.23796446930467358" mass="9.865392475394247" diaginertia="0.1822631259829087 0.1822631259829087 0.03156925592126159" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.30016342734376017 0.008249755477970052 0.0149875552693712" mass="7.399044356545685" diaginertia="0.009248805445682106 0.2265957334192116 0.2265957334192116" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.5222790397068301 0.00038606479221116254 -8.028609468370372e-05" mass="19.69473165564793" fullinertia="0.003955321719753562 0.5059857069063821 0.5059941117951925 0.0017685212975447988 -0.0003677819661606608 1.8268902984373733e-06" />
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
