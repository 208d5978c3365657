<!--
  prescribed sweep 'ablation of pp_itsmc_robust' (sweep_ablation.toml), sample 1194 of 2048, seed 13
  sampled parameters: mass_scale = 1.9459944911660714, com_shift_1_x = -0.01458798009962848, com_shift_1_y = 0.00484557319928704, com_shift_1_z = -0.014903320392297881, com_shift_2_x = -0.012886611985873972, com_shift_2_y = -0.013034690876524835, com_shift_2_z = -0.0032194474734914104, com_shift_3_x = 0.0049688887477048, com_shift_3_y = 0.009593329292879899, com_shift_3_z = -0.0030270253039808813, payload_mass = 3.102273620707858, damping = 0.0, armature = 0.0, frictionloss = 0.0, friction_scale = 1.245340072494858, disturbance_scale = 0.5305935718055894, frequency_scale = 1.9074363815572888, noise_q = 0.0, noise_qd = 0.0001, delay_steps = 0.0, torque_limit = 200.0, control_period = 1.0, encoder_bits = 0.0, qd_estimator = 0.0, robust_ablation = 2.0
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 1.245340072494858
       disturbance_scale = 0.5305935718055894
       frequency_scale = 1.9074363815572888
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 0.0, noise_qd = 0.0001, delay_steps = 0, control_period = 1, seed = 3722829745684491, torque_limit = 200.0
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 1194
-->
<mujoco model="arm3dof">
  <compiler angle="radian" inertiafromgeom="false" autolimits="false" />
  <option timestep="0.001">
    <flag contact="disable" autoreset="disable" />
  </option>
  <size nuserdata="353" nkey="1" />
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
      <inertial pos="-0.01458798009962848 0.00484557319928704 0.21009667960770212" mass="38.91988982332143" diaginertia="0.7190449644858634 0.7190449644858634 0.12454364743462858" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.287113388014126 -0.013034690876524835 -0.0032194474734914104" mass="29.18991736749107" diaginertia="0.03648739670936384 0.893941219379414 0.893941219379414" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.3455352555884942 0.008274259877903313 -0.0026108135411046867" mass="22.562218532368572" fullinertia="0.015838724537312793 0.8245100852770744 0.8247318193565678 0.007573158949579595 -0.002389592087541584 7.770076746869984e-05" />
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
