<!--
  prescribed sweep 'saturation compensator: omega and conditional integration' (sweep_compensator.toml), sample 136 of 1152, seed 19
  sampled parameters: mass_scale = 1.9847309975990408, com_shift_1_x = -0.012866731228166292, com_shift_1_y = 0.010056169697107289, com_shift_1_z = -0.013859110530966943, com_shift_2_x = 0.0034568910612847764, com_shift_2_y = 0.009225069211725188, com_shift_2_z = 0.005611120317451121, com_shift_3_x = 0.00357334819310417, com_shift_3_y = -0.007567939845585387, com_shift_3_z = 0.0018383226328490937, payload_mass = 2.0538702943387, damping = 0.0, armature = 0.0, frictionloss = 0.0, friction_scale = 1.9568746596713533, disturbance_scale = 0.6007870959456294, frequency_scale = 1.5632317743110298, noise_q = 0.0, noise_qd = 0.0001, delay_steps = 2.0, torque_limit = 200.0, control_period = 1.0, encoder_bits = 0.0, qd_estimator = 0.0, robust_ablation = 0.0, compensator_omega = 5.0
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 1.9568746596713533
       disturbance_scale = 0.6007870959456294
       frequency_scale = 1.5632317743110298
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 0.0, noise_qd = 0.0001, delay_steps = 2, control_period = 1, seed = 3826413679590476, torque_limit = 200.0
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 136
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
      <inertial pos="-0.012866731228166292 0.010056169697107289 0.21114088946903306" mass="39.69461995198082" diaginertia="0.7333581036128456 0.7333581036128456 0.1270227838463386" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.30345689106128476 0.009225069211725188 0.005611120317451121" mass="29.770964963985612" diaginertia="0.03721370620498202 0.9117358020220593 0.9117358020220593" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.33137193653773656 -0.006858226184205783 0.0016659266158118565" mass="21.90118027032911" fullinertia="0.01599073927743057 0.7669111598085355 0.7670114711060684 -0.004175438259039246 0.0010142525984972509 2.5894441700391323e-05" />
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
