<!--
  prescribed sweep "sensing: encoder, q' estimator, control period" (sweep_sensing.toml), sample 26 of 360, seed 12
  sampled parameters: mass_scale = 0.7551039368311137, com_shift_1_x = -0.003818585822082393, com_shift_1_y = -0.009984655061349225, com_shift_1_z = 0.005695369683805288, com_shift_2_x = 0.01601888138506316, com_shift_2_y = 0.011646352733844647, com_shift_2_z = 0.013312924287806172, com_shift_3_x = -0.016044834656551182, com_shift_3_y = 0.00026503455196447075, com_shift_3_z = -0.0009698565726797547, payload_mass = 4.677416263309561, damping = 0.0, armature = 0.0, frictionloss = 0.0, friction_scale = 0.5354022042243312, disturbance_scale = 0.05650331214663573, frequency_scale = 1.1979707290453814, noise_q = 0.0, noise_qd = 0.0, delay_steps = 0.0, torque_limit = inf, control_period = 4.0, encoder_bits = 0.0, qd_estimator = 2.0, robust_ablation = 0.0
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.5354022042243312
       disturbance_scale = 0.05650331214663573
       frequency_scale = 1.1979707290453814
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 0.0, noise_qd = 0.0, delay_steps = 0, control_period = 4, seed = 4254982306732760, qd_estimator = 'levant'
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 26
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
      <inertial pos="-0.003818585822082393 -0.009984655061349225 0.2306953696838053" mass="15.102078736622273" diaginertia="0.2790109046590965 0.2790109046590965 0.048326651957191276" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.3160188813850632 0.011646352733844647 0.013312924287806172" mass="11.326559052466704" diaginertia="0.01415819881558338 0.34687587098179284 0.34687587098179284" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.40484314123265036 0.00016365814262525824 -0.0005988838969152419" mass="12.228455631620697" fullinertia="0.006043751168499753 0.5180494773707373 0.518046963463332 0.0002419314543151908 -0.0008853140444005737 7.424225469799048e-07" />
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
