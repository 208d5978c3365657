<!--
  prescribed sweep 'held-out: the harsh family with torque limits, kept or back on the true error' (eval_harsh_back.toml), sample 185 of 360, seed 1931
  sampled parameters: mass_scale = 1.7575489051380688, com_shift_1_x = -0.0046261928278102365, com_shift_1_y = 0.00038559377600513986, com_shift_1_z = 0.004302741734455904, com_shift_2_x = -0.006090737392794493, com_shift_2_y = -0.009420343633242404, com_shift_2_z = -0.017092469724704802, com_shift_3_x = -0.004435418597864726, com_shift_3_y = 0.00093568981759568, com_shift_3_z = -0.0014125369614403063, payload_mass = 3.93555358205151, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 0.7890878473247085, plant.disturbance_scale = 0.8816749550148444, plant.frequency_scale = 1.6175607499656388, loop.noise_q = 1e-06, loop.noise_qd = 0.0, loop.delay_steps = 2.0, loop.torque_limit = 200.0
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.7890878473247085
       disturbance_scale = 0.8816749550148444
       frequency_scale = 1.6175607499656388
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 1e-06, noise_qd = 0.0, delay_steps = 2, torque_limit = 200.0, control_period = 1, seed = 954577368802348, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 185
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
      <inertial pos="-0.0046261928278102365 0.00038559377600513986 0.22930274173445592" mass="35.15097810276138" diaginertia="0.6494143204485164 0.6494143204485164 0.11248312992883641" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.2939092626072055 -0.009420343633242404 -0.017092469724704802" mass="26.363233577071032" diaginertia="0.03295404197133879 0.8073740282978004 0.8073740282978004" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.35126257440894887 0.0007645006532171681 -0.0011541062106343624" mass="21.5110426334322" fullinertia="0.01406962229123233 0.8323190404600709 0.832315439892139 0.0009159649768398386 -0.0013827599283870412 4.249946971118166e-06" />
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
