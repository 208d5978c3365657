<!--
  prescribed sweep 'ablation of pp_itsmc_robust' (sweep_ablation.toml), sample 1066 of 2048, seed 13
  sampled parameters: mass_scale = 1.8650329345897598, com_shift_1_x = 0.010450201174384555, com_shift_1_y = 0.01070093447787472, com_shift_1_z = -0.0123022762369108, com_shift_2_x = -0.011091527342004739, com_shift_2_y = 0.014310281925653631, com_shift_2_z = -0.01049548681755887, com_shift_3_x = 0.01292268536141886, com_shift_3_y = 0.012162183394077531, com_shift_3_z = -0.0004865434657131681, payload_mass = 4.817677393951053, damping = 0.0, armature = 0.0, frictionloss = 0.0, friction_scale = 0.9733402319690848, disturbance_scale = 0.6338622282078538, frequency_scale = 0.7628460655005175, noise_q = 0.0, noise_qd = 0.0001, delay_steps = 0.0, torque_limit = 200.0, control_period = 1.0, encoder_bits = 0.0, qd_estimator = 0.0, robust_ablation = 2.0
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.9733402319690848
       disturbance_scale = 0.6338622282078538
       frequency_scale = 0.7628460655005175
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 0.0, noise_qd = 0.0001, delay_steps = 0, control_period = 1, seed = 2469811889139853, torque_limit = 200.0
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 1066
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
      <inertial pos="0.010450201174384555 0.01070093447787472 0.2126977237630892" mass="37.3006586917952" diaginertia="0.6891296693309162 0.6891296693309162 0.11936210781374464" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.28890847265799524 0.014310281925653631 -0.01049548681755887" mass="27.975494018846398" diaginertia="0.034969367523558 0.8567495043271709 0.8567495043271709" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.3718559345453836 0.009665444891815105 -0.00038666240287195104" mass="23.468006739848654" fullinertia="0.015487501830332338 0.882504630293883 0.8830700559668401 0.013367753823468708 -0.0005347718467424269 2.2655894222290558e-05" />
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
