<!--
  prescribed sweep 'harsh: far plants and an imperfect loop' (sweep_harsh.toml), sample 617 of 1080, seed 7
  sampled parameters: mass_scale = 1.6826914635740475, com_shift_1_x = 0.0007152870624979136, com_shift_1_y = 0.0036628485651046, com_shift_1_z = 0.0085892712612392, com_shift_2_x = 0.007351638446204124, com_shift_2_y = -0.020764943361352543, com_shift_2_z = -0.01400260624959771, com_shift_3_x = 0.007303248897628983, com_shift_3_y = -0.000327240869842078, com_shift_3_z = 0.016536343746771768, payload_mass = 4.001252979077873, damping = 0.0, armature = 0.0, frictionloss = 0.0, friction_scale = 1.7623757005694591, disturbance_scale = 1.8626806434182495, frequency_scale = 1.1280921259418741, noise_q = 1e-06, noise_qd = 0.0001, delay_steps = 1.0, torque_limit = 200.0, control_period = 1.0, encoder_bits = 0.0, qd_estimator = 0.0, robust_ablation = 0.0
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 1.7623757005694591
       disturbance_scale = 1.8626806434182495
       frequency_scale = 1.1280921259418741
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 1e-06, noise_qd = 0.0001, delay_steps = 1, control_period = 1, seed = 185028342709820, torque_limit = 200.0
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 617
-->
<mujoco model="arm3dof">
  <compiler angle="radian" inertiafromgeom="false" autolimits="false" />
  <option timestep="0.001">
    <flag contact="disable" autoreset="disable" />
  </option>
  <size nuserdata="323" nkey="1" />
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
      <inertial pos="0.0007152870624979136 0.0036628485651046 0.2335892712612392" mass="33.65382927148095" diaginertia="0.6217544957906106 0.6217544957906106 0.10769225366873904" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.3073516384462041 -0.020764943361352543 -0.01400260624959771" mass="25.240371953610712" diaginertia="0.03155046494201339 0.7729863910793281 0.7729863910793281" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.3635325710815714 -0.0002643753537992704 0.013359583510179858" mass="20.828167614818348" fullinertia="0.014345829342093703 0.7893618718896364 0.7884782665883024 -0.00030962418629968547 0.01564612629051184 1.7492684690495098e-05" />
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
