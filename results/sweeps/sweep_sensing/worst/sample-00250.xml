<!--
  prescribed sweep "sensing: encoder, q' estimator, control period" (sweep_sensing.toml), sample 250 of 360, seed 12
  sampled parameters: mass_scale = 1.2424283176647253, com_shift_1_x = -0.0014447151396229962, com_shift_1_y = -9.699774551189924e-05, com_shift_1_z = 0.009630261407295072, com_shift_2_x = 0.0011486153402252089, com_shift_2_y = -0.012472403900010767, com_shift_2_z = 0.004907673550107605, com_shift_3_x = 0.00908017177269601, com_shift_3_y = 0.013154709448765933, com_shift_3_z = 0.006701937411743329, payload_mass = 2.0263548917894116, damping = 0.0, armature = 0.0, frictionloss = 0.0, friction_scale = 1.171615505119046, disturbance_scale = 2.610853610804703, frequency_scale = 1.269804794531631, noise_q = 0.0, noise_qd = 0.0, delay_steps = 0.0, torque_limit = inf, control_period = 4.0, encoder_bits = 20.0, qd_estimator = 1.0, robust_ablation = 0.0, plant_gain_min = 0.28
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 1.171615505119046
       disturbance_scale = 2.610853610804703
       frequency_scale = 1.269804794531631
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 0.0, noise_qd = 0.0, delay_steps = 0, control_period = 4, seed = 814821083828225, encoder_counts = 1048576, qd_estimator = 'difference'
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 250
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
      <inertial pos="-0.0014447151396229962 -9.699774551189924e-05 0.23463026140729507" mass="24.848566353294505" diaginertia="0.45907726337711596 0.45907726337711596 0.07951541233054242" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.3011486153402252 -0.012472403900010767 0.004907673550107605" mass="18.63642476497088" diaginertia="0.0232955309562136 0.5707405084272331 0.5707405084272331" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.34987468992857895 0.01131007741830923 0.005762151667028337" mass="14.450638068436664" fullinertia="0.010319162129093347 0.5252270368949534 0.5254502666391362 0.006667367739421866 0.003396827688571553 -0.00015359654776012327" />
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
