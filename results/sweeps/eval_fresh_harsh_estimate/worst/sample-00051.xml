<!--
  prescribed sweep 'held-out, a fresh seed: the harsh family with torque limits, one frozen design: the implicit reaching law over 3 periods with a low-passed disturbance estimate, no phi cap' (eval_fresh_harsh_estimate.toml), sample 51 of 360, seed 2201
  sampled parameters: mass_scale = 1.871935400337543, com_shift_1_x = 0.02345103491288818, com_shift_1_y = 0.005887582713730422, com_shift_1_z = -0.00991513997443737, com_shift_2_x = 0.008377356963045656, com_shift_2_y = 0.011362557449055986, com_shift_2_z = -0.0009252133825008931, com_shift_3_x = -0.00483259265726706, com_shift_3_y = -0.01194861156352282, com_shift_3_z = 0.00491418906746832, payload_mass = 2.208501011368087, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 0.7216716526310912, plant.disturbance_scale = 2.2336042459379186, plant.frequency_scale = 1.0323130884132516, loop.noise_q = 1e-06, loop.noise_qd = 0.0001, loop.delay_steps = 1.0, loop.torque_limit = 200.0, pp_itsmc_robust.ablation = 0.0
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.7216716526310912
       disturbance_scale = 2.2336042459379186
       frequency_scale = 1.0323130884132516
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 1e-06, noise_qd = 0.0001, delay_steps = 1, torque_limit = 200.0, control_period = 1, seed = 1600539532136847, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 51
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
      <inertial pos="0.02345103491288818 0.005887582713730422 0.21508486002556262" mass="37.43870800675086" diaginertia="0.6916801304247221 0.6916801304247221 0.11980386562160275" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.30837735696304563 0.011362557449055986 -0.0009252133825008931" mass="28.079031005063147" diaginertia="0.03509878875632893 0.8599203245300587 0.8599203245300587" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.3273361646619733 -0.010687683451019458 0.004395598341476003" mass="20.927855014743514" fullinertia="0.015305220750472739 0.7526796566285134 0.7529139833931862 -0.007195195269089638 0.0029592182942496867 0.00011599333792175832" />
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
