<!--
  prescribed sweep 'held-out: the harsh family with torque limits, kept or back on the true error' (eval_harsh_back.toml), sample 317 of 360, seed 1931
  sampled parameters: mass_scale = 1.9881228895398346, com_shift_1_x = 0.00840810818649043, com_shift_1_y = -0.0024897532381272444, com_shift_1_z = 0.0034424430048232836, com_shift_2_x = 0.008064963657322325, com_shift_2_y = 0.0026891535560579238, com_shift_2_z = -0.01039774916134824, com_shift_3_x = 0.015972932101852, com_shift_3_y = -0.008290302283471886, com_shift_3_z = 0.010372598655781476, payload_mass = 0.17578414690560484, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 0.6046145959351891, plant.disturbance_scale = 2.327699015555894, plant.frequency_scale = 0.8983858675611793, loop.noise_q = 3e-07, loop.noise_qd = 1e-05, loop.delay_steps = 2.0, loop.torque_limit = 200.0
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.6046145959351891
       disturbance_scale = 2.327699015555894
       frequency_scale = 0.8983858675611793
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 3e-07, noise_qd = 1e-05, delay_steps = 2, torque_limit = 200.0, control_period = 1, seed = 1142197835156995, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 317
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
      <inertial pos="0.00840810818649043 -0.0024897532381272444 0.22844244300482328" mass="39.762457790796695" diaginertia="0.7346114076849689 0.7346114076849689 0.12723986493054942" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.30806496365732233 0.0026891535560579238 -0.01039774916134824" mass="29.82184334309752" diaginertia="0.0372773041788719 0.9132939523823614 0.9132939523823614" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.31846220883130666 -0.00821764422060799 0.010281690881924271" mass="20.057013042303954" fullinertia="0.01593570572162834 0.6184645710546222 0.6184577996562066 -0.0004102860688393603 0.0005133386673503491 1.4983546313463052e-05" />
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
