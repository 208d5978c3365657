<!--
  prescribed sweep 'held-out: every controller on the harsh family with torque limits, tuned on training plants' (eval_harsh_all.toml), sample 85 of 720, seed 1941
  sampled parameters: mass_scale = 1.8329499853531008, com_shift_1_x = -0.013123116888873725, com_shift_1_y = -0.006665017089084514, com_shift_1_z = 0.0008957123172937862, com_shift_2_x = 0.0037824612363708226, com_shift_2_y = -0.0019130640830999752, com_shift_2_z = 0.0026634493082892236, com_shift_3_x = 0.006263089078317028, com_shift_3_y = 0.012662283673378861, com_shift_3_z = 0.01327926481869685, payload_mass = 3.753093120429296, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 0.5176896180248427, plant.disturbance_scale = 1.2323637914227215, plant.frequency_scale = 0.8862696226658398, loop.noise_q = 0.0, loop.noise_qd = 0.0001, loop.delay_steps = 0.0, loop.torque_limit = 200.0, itsmc.kp = 160.0, itsmc.ki1 = 1.28, itsmc.ki2 = 0.64, itsmc.delta = 1.6, itsmc.gamma = 0.010000000000000002, pp_itsmc.kp = 10.0, pp_itsmc.ki1 = 0.005, pp_itsmc.ki2 = 0.0025, pp_itsmc.alpha20 = 5.0, pp_itsmc.alpha40 = 50.0, pp_itsmc.alpha10 = 17.32050807568877, pp_itsmc.alpha30 = 90.0, ctc.kp = 1200.0, ctc.kd = 60.0, ctc.ki = 8000.0, ctc_aw.kp = 4800.0, ctc_aw.kd = 120.0, ctc_aw.ki = 64000.0, itsmc_sta.kp = 5.0, itsmc_sta.ki1 = 0.00125, itsmc_sta.ki2 = 0.000625, itsmc_sta.alpha20 = 2.5, itsmc_sta.alpha40 = 12.5, itsmc_sta.alpha10 = 10.0, itsmc_sta.alpha30 = 30.0, bl_smc.lambda = 40.0, bl_smc.k = 16.0, ppc.k1 = 0.5, ppc.k2 = 50.0, funnel.k = 25.0, funnel.lambda = 10.0, asta_stp.lambda = 40.0, asta_stp.alpha0 = 17.32050807568877, asta_stp.alpha_m = 1.7320508075688772, asta_stp.eps = 2.598076211353316
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.5176896180248427
       disturbance_scale = 1.2323637914227215
       frequency_scale = 0.8862696226658398
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 0.0, noise_qd = 0.0001, delay_steps = 0, torque_limit = 200.0, control_period = 1, seed = 3581764076747414, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 85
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
      <inertial pos="-0.013123116888873725 -0.006665017089084514 0.2258957123172938" mass="36.658999707062016" diaginertia="0.6772750195879708 0.6772750195879708 0.11730879906259846" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.3037824612363708 -0.0019130640830999752 0.0026634493082892236" mass="27.494249780296514" diaginertia="0.034367812225370636 0.8420113995215807 0.8420113995215807" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.3561857580735882 0.010510238856924517 0.011022359685582317" mass="22.082592973960303" fullinertia="0.01571241098445919 0.8265523106465311 0.8265024500263709 0.011586718326680904 0.012151291584402346 -0.0005238126204733841" />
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
