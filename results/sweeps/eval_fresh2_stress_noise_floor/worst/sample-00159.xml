<!--
  prescribed sweep "held-out, a second fresh seed: stress: noise larger than the design's figures: the implicit reaching law over 3 periods with the estimate and the floor of both laws, no phi cap" (eval_fresh2_stress_noise_floor.toml), sample 159 of 320, seed 2303
  sampled parameters: mass_scale = 1.8334707406789932, com_shift_1_x = -0.014232400319921514, com_shift_1_y = -0.003386660894604733, com_shift_1_z = 0.0005841293362749368, com_shift_2_x = 0.004181801476087168, com_shift_2_y = 0.004991988650840177, com_shift_2_z = -0.015692093092758676, com_shift_3_x = -0.0049423886789873575, com_shift_3_y = -0.0009906683290140975, com_shift_3_z = 0.005726401840412415, payload_mass = 2.9608382963888595, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 0.6311937983352258, plant.disturbance_scale = 2.254079166851259, plant.frequency_scale = 1.328375785421065, loop.delay_steps = 2.0, loop.torque_limit = 200.0, loop.noise_q = 0.0001, loop.noise_qd = 0.001, pp_itsmc_robust.ablation = 0.0
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.6311937983352258
       disturbance_scale = 2.254079166851259
       frequency_scale = 1.328375785421065
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 0.0001, noise_qd = 0.001, delay_steps = 2, torque_limit = 200.0, control_period = 1, seed = 3786690672495189, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 159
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
      <inertial pos="-0.014232400319921514 -0.003386660894604733 0.22558412933627495" mass="36.66941481357986" diaginertia="0.677467438680888 0.677467438680888 0.11734212740345557" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.30418180147608714 0.004991988650840177 -0.015692093092758676" mass="27.502061110184897" diaginertia="0.03437757638773112 0.8422506214994124 0.8422506214994124" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.3374554495909316 -0.0008529301950189372 0.004930228306945561" mass="21.295545703178792" fullinertia="0.014753859521513913 0.7945062602715396 0.7944251703200417 -0.0007700979666343767 0.004451429690723665 1.4461388698818264e-05" />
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
