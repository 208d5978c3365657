<!--
  prescribed sweep 'saturation compensator: omega and conditional integration' (sweep_compensator.toml), sample 73 of 1152, seed 19
  sampled parameters: mass_scale = 1.8874906037916894, com_shift_1_x = 0.0010655539508549734, com_shift_1_y = -0.00375070837973225, com_shift_1_z = 0.003656058993706513, com_shift_2_x = 0.015135612852864277, com_shift_2_y = -0.008949551752953665, com_shift_2_z = -0.0050311510957100295, com_shift_3_x = -0.010914396342523827, com_shift_3_y = -0.014746743243073963, com_shift_3_z = -0.0020216784327076955, payload_mass = 2.9548337556915265, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 1.035047086186541, plant.disturbance_scale = 1.4907970440863245, plant.frequency_scale = 1.3776034265345605, loop.noise_q = 0.0, loop.noise_qd = 1e-05, loop.delay_steps = 1.0, loop.torque_limit = 200.0, pp_itsmc_robust.ablation = 0.0, pp_itsmc_robust.widen_recovery = 10.0, pp_itsmc_robust.plant_gain_min = 0.28
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 1.035047086186541
       disturbance_scale = 1.4907970440863245
       frequency_scale = 1.3776034265345605
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 0.0, noise_qd = 1e-05, delay_steps = 1, torque_limit = 200.0, control_period = 1, seed = 3514572671343191, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 73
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
      <inertial pos="0.0010655539508549734 -0.00375070837973225 0.22865605899370653" mass="37.74981207583379" diaginertia="0.6974277781010292 0.6974277781010292 0.12079939864266813" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.3151356128528643 -0.008949551752953665 -0.0050311510957100295" mass="28.31235905687534" diaginertia="0.03539044882109418 0.8670659961168072 0.8670659961168072" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.3311704091626857 -0.012750650979348993 -0.0017480277280910832" mass="21.82973979360842" fullinertia="0.01566596615854189 0.8207814259055694 0.8213265827645261 -0.011714027561360633 -0.001605913691626043 -7.616886564125729e-05" />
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
