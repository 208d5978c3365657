<!--
  prescribed sweep 'saturation compensator: omega and conditional integration' (sweep_compensator.toml), sample 88 of 1152, seed 19
  sampled parameters: mass_scale = 1.7499189100319736, com_shift_1_x = -0.0009286769835842208, com_shift_1_y = 0.0006620984273291829, com_shift_1_z = 0.009802257884211928, com_shift_2_x = -0.003725835185722662, com_shift_2_y = 0.0015736971323264861, com_shift_2_z = -0.009031154502926101, com_shift_3_x = 0.003684135560274066, com_shift_3_y = 0.0033202814170511636, com_shift_3_z = -0.01567013099942364, payload_mass = 4.117866572551941, damping = 0.0, armature = 0.0, frictionloss = 0.0, friction_scale = 0.5553538259013122, disturbance_scale = 1.4509935799366465, frequency_scale = 0.5099970259423889, noise_q = 0.0, noise_qd = 1e-05, delay_steps = 2.0, torque_limit = 200.0, control_period = 1.0, encoder_bits = 0.0, qd_estimator = 0.0, robust_ablation = 0.0, compensator_omega = 5.0
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.5553538259013122
       disturbance_scale = 1.4509935799366465
       frequency_scale = 0.5099970259423889
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 0.0, noise_qd = 1e-05, delay_steps = 2, control_period = 1, seed = 1413401264751159, torque_limit = 200.0
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 88
-->
<mujoco model="arm3dof">
  <compiler angle="radian" inertiafromgeom="false" autolimits="false" />
  <option timestep="0.001">
    <flag contact="disable" autoreset="disable" />
  </option>
  <size nuserdata="287" nkey="1" />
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
      <inertial pos="-0.0009286769835842208 0.0006620984273291829 0.23480225788421194" mass="34.99837820063947" diaginertia="0.6465950372568142 0.6465950372568142 0.11199481024204631" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.2962741648142773 0.0015736971323264861 -0.009031154502926101" mass="26.248783650479606" diaginertia="0.0328109795630995 0.8038689992959378 0.8038689992959378" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.36012980566253766 0.002687795843361373 -0.012685103361685936" mass="21.61705567287168" fullinertia="0.014854638220681449 0.8254809056420964 0.824699116349234 0.0032796194413103165 -0.015478226035199143 0.00017343676947827739" />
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
