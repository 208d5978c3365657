<!--
  prescribed sweep 'harsh: far plants and an imperfect loop' (sweep_harsh.toml), sample 359 of 1080, seed 7
  sampled parameters: mass_scale = 1.9546011461522126, com_shift_1_x = -0.014251921909025847, com_shift_1_y = 0.019970327583534793, com_shift_1_z = -0.002257866930258994, com_shift_2_x = -0.0055890659788928624, com_shift_2_y = 4.898269003877252e-05, com_shift_2_z = 0.0030287630561359313, com_shift_3_x = -0.019507041221441215, com_shift_3_y = 0.005702136473991411, com_shift_3_z = 0.0045438846222484635, payload_mass = 2.5600397187055455, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 0.8800296339557832, plant.disturbance_scale = 2.6064149785433766, plant.frequency_scale = 0.8084864678571897, loop.noise_q = 3e-07, loop.noise_qd = 0.0, loop.delay_steps = 2.0, loop.torque_limit = 200.0, pp_itsmc_robust.plant_gain_min = 0.28
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.8800296339557832
       disturbance_scale = 2.6064149785433766
       frequency_scale = 0.8084864678571897
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 3e-07, noise_qd = 0.0, delay_steps = 2, torque_limit = 200.0, control_period = 1, seed = 823654086691090, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 359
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
      <inertial pos="-0.014251921909025847 0.019970327583534793 0.222742133069741" mass="39.092022923044254" diaginertia="0.7222251235032425 0.7222251235032425 0.1250944733537416" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.29441093402110713 4.898269003877252e-05 0.0030287630561359313" mass="29.319017192283187" diaginertia="0.03664877149035398 0.8978949015136726 0.8978949015136726" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.31749417212346315 0.005041788059166685 0.004017670102281374" mass="22.106051180227674" fullinertia="0.015757143306219443 0.8253213282454742 0.8253481910857776 0.004123934152577737 0.0032862561365435763 -5.864872619841885e-05" />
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
