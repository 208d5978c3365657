<!--
  prescribed sweep 'ablation of pp_itsmc_robust' (sweep_ablation.toml), sample 345 of 1792, seed 13
  sampled parameters: mass_scale = 1.9834247176553628, com_shift_1_x = -0.000978263459502995, com_shift_1_y = 0.00549887941611695, com_shift_1_z = -0.00021854183189064024, com_shift_2_x = -0.00956426076644576, com_shift_2_y = -0.02231280244936105, com_shift_2_z = -0.007068491016818107, com_shift_3_x = -0.004602928287423603, com_shift_3_y = 0.009990949002699536, com_shift_3_z = -0.0015370800429194704, payload_mass = 2.991554224347745, damping = 0.0, armature = 0.0, frictionloss = 0.0, friction_scale = 0.7238651015395183, disturbance_scale = 1.9735551333962862, frequency_scale = 1.91653020978726, noise_q = 0.0, noise_qd = 0.0, delay_steps = 0.0, torque_limit = 200.0, control_period = 1.0, encoder_bits = 0.0, qd_estimator = 0.0, robust_ablation = 2.0
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.7238651015395183
       disturbance_scale = 1.9735551333962862
       frequency_scale = 1.91653020978726
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 0.0, noise_qd = 0.0, delay_steps = 0, control_period = 1, seed = 1479044486870040, torque_limit = 200.0
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 345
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
      <inertial pos="-0.000978263459502995 0.00549887941611695 0.22478145816810938" mass="39.668494353107256" diaginertia="0.7328754331736566 0.7328754331736566 0.12693918192994322" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.2904357392335542 -0.02231280244936105 -0.007068491016818107" mass="29.75137076483044" diaginertia="0.03718921345603805 0.9111357296729322 0.9111357296729322" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.33531839411709674 0.0086815331723713 -0.0013356300164868926" mass="22.825801400901373" fullinertia="0.016133017019442072 0.8441547103707712 0.844408046505364 0.0079109270973351 -0.0012170743899322376 3.991993192800401e-05" />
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
