<!--
  prescribed sweep 'stress: a delay the design is not told of' (eval_stress_delay.toml), sample 63 of 200, seed 1902
  sampled parameters: mass_scale = 0.6255061365106962, com_shift_1_x = -0.013266235598238682, com_shift_1_y = -0.00667837127025414, com_shift_1_z = -0.0049474581876541935, com_shift_2_x = 0.0006966129160920019, com_shift_2_y = 0.00015858193533791116, com_shift_2_z = -0.01873545381839457, com_shift_3_x = -0.006377366027613942, com_shift_3_y = 0.0025633585219392886, com_shift_3_z = 0.0017671336022996671, payload_mass = 4.027737974243053, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 1.473901978939239, plant.disturbance_scale = 0.3426074737052309, plant.frequency_scale = 1.269196340435829, loop.noise_q = 1e-05, loop.noise_qd = 0.0001, loop.torque_limit = 200.0, loop.delay_steps = 6.0
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 1.473901978939239
       disturbance_scale = 0.3426074737052309
       frequency_scale = 1.269196340435829
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 1e-05, noise_qd = 0.0001, delay_steps = 6, torque_limit = 200.0, control_period = 1, seed = 3895093658641407, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 63
-->
<mujoco model="arm3dof">
  <compiler angle="radian" inertiafromgeom="false" autolimits="false" />
  <option timestep="0.001">
    <flag contact="disable" autoreset="disable" />
  </option>
  <size nuserdata="491" nkey="1" />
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
      <inertial pos="-0.013266235598238682 -0.00667837127025414 0.22005254181234582" mass="12.510122730213924" diaginertia="0.23112451744070225 0.23112451744070225 0.04003239273668456" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.300696612916092 0.00015858193533791116 -0.01873545381839457" mass="9.382592047660443" diaginertia="0.011728240059575554 0.28734188145960105 0.28734188145960105" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.4136296195094574 0.0015592995959905266 0.001074953303856423" mass="10.282799339350014" fullinertia="0.005027799172704101 0.42014401072793395 0.4201524587383784 0.0019241877885159146 0.0013265007095646887 -1.1098394578908573e-05" />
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
