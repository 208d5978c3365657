<!--
  prescribed sweep 'saturation compensator: omega and conditional integration' (sweep_compensator.toml), sample 569 of 1152, seed 19
  sampled parameters: mass_scale = 1.938703175278786, com_shift_1_x = 5.2483612922521756e-05, com_shift_1_y = -0.01328482517275315, com_shift_1_z = 0.008105220038380599, com_shift_2_x = 0.010562197444549263, com_shift_2_y = 0.0031731223167979694, com_shift_2_z = 0.015549592159444584, com_shift_3_x = 0.012662613630794173, com_shift_3_y = -0.00998617212777032, com_shift_3_z = 0.021913738836390403, payload_mass = 0.48231759912846006, damping = 0.0, armature = 0.0, frictionloss = 0.0, friction_scale = 1.3451928408057992, disturbance_scale = 2.812181997800443, frequency_scale = 1.374160924296923, noise_q = 1e-05, noise_qd = 0.0001, delay_steps = 2.0, torque_limit = 200.0, control_period = 1.0, encoder_bits = 0.0, qd_estimator = 0.0, robust_ablation = 0.0, compensator_omega = 10.0
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 1.3451928408057992
       disturbance_scale = 2.812181997800443
       frequency_scale = 1.374160924296923
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 1e-05, noise_qd = 0.0001, delay_steps = 2, control_period = 1, seed = 4248695563307934, torque_limit = 200.0
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 569
-->
<mujoco model="arm3dof">
  <compiler angle="radian" inertiafromgeom="false" autolimits="false" />
  <option timestep="0.001">
    <flag contact="disable" autoreset="disable" />
  </option>
  <size nuserdata="323" nkey="1" />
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
      <inertial pos="5.2483612922521756e-05 -0.01328482517275315 0.2331052200383806" mass="38.77406350557572" diaginertia="0.7163508232655114 0.7163508232655114 0.1240770032178423" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.31056219744454927 0.0031731223167979694 0.015549592159444584" mass="29.08054762918179" diaginertia="0.03635068453647724 0.8905917711436923 0.8905917711436923" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.3196375716869862 -0.00974376325570098 0.021381794799557784" mass="19.86934935191632" fullinertia="0.01578254865693934 0.628446591744082 0.6282675302887536 -0.0013503674765909504 0.0029632575762317385 0.00010298555502675436" />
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
