<!--
  prescribed sweep 'held-out: every controller on the harsh family with torque limits, tuned on training plants' (eval_harsh_all.toml), sample 219 of 720, seed 1941
  sampled parameters: mass_scale = 1.6066535476216237, com_shift_1_x = -0.00205247159249337, com_shift_1_y = -0.005210499458055695, com_shift_1_z = -0.0012572925445411233, com_shift_2_x = 0.007457325204215896, com_shift_2_y = 0.003040085332241351, com_shift_2_z = 0.009903402992684144, com_shift_3_x = -0.006536455561622942, com_shift_3_y = 0.006581427439179739, com_shift_3_z = -0.010557156046681329, payload_mass = 1.7029399263528648, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 0.5594542783361721, plant.disturbance_scale = 2.5649211810383044, plant.frequency_scale = 1.465864533468878, loop.noise_q = 0.0, loop.noise_qd = 0.0, loop.delay_steps = 1.0, loop.torque_limit = 200.0, itsmc.kp = 160.0, itsmc.ki1 = 1.28, itsmc.ki2 = 0.64, itsmc.delta = 1.6, itsmc.gamma = 0.010000000000000002, pp_itsmc.kp = 10.0, pp_itsmc.ki1 = 0.005, pp_itsmc.ki2 = 0.0025, pp_itsmc.alpha20 = 5.0, pp_itsmc.alpha40 = 50.0, pp_itsmc.alpha10 = 17.32050807568877, pp_itsmc.alpha30 = 90.0, ctc.kp = 1200.0, ctc.kd = 60.0, ctc.ki = 8000.0, ctc_aw.kp = 4800.0, ctc_aw.kd = 120.0, ctc_aw.ki = 64000.0, itsmc_sta.kp = 5.0, itsmc_sta.ki1 = 0.00125, itsmc_sta.ki2 = 0.000625, itsmc_sta.alpha20 = 2.5, itsmc_sta.alpha40 = 12.5, itsmc_sta.alpha10 = 10.0, itsmc_sta.alpha30 = 30.0, bl_smc.lambda = 40.0, bl_smc.k = 16.0, ppc.k1 = 0.5, ppc.k2 = 50.0, funnel.k = 25.0, funnel.lambda = 10.0, asta_stp.lambda = 40.0, asta_stp.alpha0 = 17.32050807568877, asta_stp.alpha_m = 1.7320508075688772, asta_stp.eps = 2.598076211353316
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.5594542783361721
       disturbance_scale = 2.5649211810383044
       frequency_scale = 1.465864533468878
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 0.0, noise_qd = 0.0, delay_steps = 1, torque_limit = 200.0, control_period = 1, seed = 1084967746915450, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 219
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
      <inertial pos="-0.00205247159249337 -0.005210499458055695 0.22374270745545888" mass="32.133070952432476" diaginertia="0.59365848584619 0.59365848584619 0.10282582704778392" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.30745732520421587 0.003040085332241351 0.009903402992684144" mass="24.099803214324357" diaginertia="0.030124754017905445 0.7380564734386833 0.7380564734386833" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.3228405044910697 0.00595069550676979 -0.009545409659501439" mass="17.769475402569103" fullinertia="0.013091531748822082 0.6332751943704589 0.6331702791219244 0.0031063414195915415 -0.004982829546318713 0.00010698280907833134" />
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
