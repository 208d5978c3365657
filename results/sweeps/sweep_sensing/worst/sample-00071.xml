<!--
  prescribed sweep "sensing: encoder, q' estimator, control period" (sweep_sensing.toml), sample 71 of 360, seed 12
  sampled parameters: mass_scale = 0.9491205010075211, com_shift_1_x = -0.0016889972635822678, com_shift_1_y = 4.134388173878815e-05, com_shift_1_z = -0.008962696646548151, com_shift_2_x = -0.0020096738572008277, com_shift_2_y = -0.02326877759096196, com_shift_2_z = -0.010534332825380589, com_shift_3_x = -0.005598079716733121, com_shift_3_y = 0.014984872856898052, com_shift_3_z = 0.00964194064201627, payload_mass = 1.8435664051975897, damping = 0.0, armature = 0.0, frictionloss = 0.0, friction_scale = 1.117114655984264, disturbance_scale = 1.187258938072917, frequency_scale = 0.9784293166857115, noise_q = 0.0, noise_qd = 0.0, delay_steps = 0.0, torque_limit = inf, control_period = 4.0, encoder_bits = 20.0, qd_estimator = 2.0, robust_ablation = 0.0
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 1.117114655984264
       disturbance_scale = 1.187258938072917
       frequency_scale = 0.9784293166857115
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 0.0, noise_qd = 0.0, delay_steps = 0, control_period = 4, seed = 23214617804607, encoder_counts = 1048576, qd_estimator = 'levant'
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 71
-->
<mujoco model="arm3dof">
  <compiler angle="radian" inertiafromgeom="false" autolimits="false" />
  <option timestep="0.001">
    <flag contact="disable" autoreset="disable" />
  </option>
  <size nuserdata="329" nkey="1" />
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
      <inertial pos="-0.0016889972635822678 4.134388173878815e-05 0.21603730335345186" mass="18.98241002015042" diaginertia="0.35070002512227905 0.35070002512227905 0.06074371206448135" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.2979903261427992 -0.02326877759096196 -0.010534332825380589" mass="14.236807515112817" diaginertia="0.01779600939389102 0.43600223015032996 0.43600223015032996" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.3441065268093002 0.012547628454429473 0.008073708059524207" mass="11.334771415272801" fullinertia="0.0080831145400591 0.43284406122844543 0.43304718243111595 0.0070692128274994865 0.004548649235762666 -0.00022304109545357814" />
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
