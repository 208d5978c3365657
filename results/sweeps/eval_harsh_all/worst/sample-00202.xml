<!--
  prescribed sweep 'held-out: every controller on the harsh family with torque limits, tuned on training plants' (eval_harsh_all.toml), sample 202 of 720, seed 1941
  sampled parameters: mass_scale = 0.5330161597143436, com_shift_1_x = 0.009781477920718974, com_shift_1_y = -0.0029059762203977823, com_shift_1_z = 0.01104757253369619, com_shift_2_x = 0.019600880435822626, com_shift_2_y = -0.006374604465343962, com_shift_2_z = -0.020342408177914852, com_shift_3_x = -0.02395539967677981, com_shift_3_y = -0.01247159474144636, com_shift_3_z = 0.010323215657948439, payload_mass = 1.661644076172759, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 1.9594146165882411, plant.disturbance_scale = 2.9066008657068454, plant.frequency_scale = 1.164870499612932, loop.noise_q = 1e-05, loop.noise_qd = 0.0, loop.delay_steps = 2.0, loop.torque_limit = 300.0, itsmc.kp = 160.0, itsmc.ki1 = 1.28, itsmc.ki2 = 0.64, itsmc.delta = 1.6, itsmc.gamma = 0.010000000000000002, pp_itsmc.kp = 10.0, pp_itsmc.ki1 = 0.005, pp_itsmc.ki2 = 0.0025, pp_itsmc.alpha20 = 5.0, pp_itsmc.alpha40 = 50.0, pp_itsmc.alpha10 = 17.32050807568877, pp_itsmc.alpha30 = 90.0, ctc.kp = 1200.0, ctc.kd = 60.0, ctc.ki = 8000.0, ctc_aw.kp = 4800.0, ctc_aw.kd = 120.0, ctc_aw.ki = 64000.0, itsmc_sta.kp = 5.0, itsmc_sta.ki1 = 0.00125, itsmc_sta.ki2 = 0.000625, itsmc_sta.alpha20 = 2.5, itsmc_sta.alpha40 = 12.5, itsmc_sta.alpha10 = 10.0, itsmc_sta.alpha30 = 30.0, bl_smc.lambda = 40.0, bl_smc.k = 16.0, ppc.k1 = 0.5, ppc.k2 = 50.0, funnel.k = 25.0, funnel.lambda = 10.0, asta_stp.lambda = 40.0, asta_stp.alpha0 = 17.32050807568877, asta_stp.alpha_m = 1.7320508075688772, asta_stp.eps = 2.598076211353316
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 1.9594146165882411
       disturbance_scale = 2.9066008657068454
       frequency_scale = 1.164870499612932
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 1e-05, noise_qd = 0.0, delay_steps = 2, torque_limit = 300.0, control_period = 1, seed = 1031111948672763, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 202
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
      <inertial pos="0.009781477920718974 -0.0029059762203977823 0.23604757253369618" mass="10.660323194286871" diaginertia="0.19694947101444996 0.19694947101444996 0.03411303422171799" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.31960088043582263 -0.006374604465343962 -0.020342408177914852" mass="7.995242395715153" diaginertia="0.009994052994643942 0.24485429836877656 0.24485429836877656" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.35303452194983004 -0.009507646300825205 0.007869842245333549" mass="6.991805673316195" fullinertia="0.0045961549929543705 0.2951130718475243 0.29517510672517283 -0.005117952415568692 0.0042363248332190845 0.00016308950727707454" />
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
