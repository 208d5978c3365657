<!--
  prescribed sweep 'harsh: far plants and an imperfect loop' (sweep_harsh.toml), sample 459 of 1080, seed 7
  sampled parameters: mass_scale = 0.7199038136888609, com_shift_1_x = 0.007067786669137608, com_shift_1_y = -0.002744621890935705, com_shift_1_z = -0.008260358249074519, com_shift_2_x = -0.005942928392669977, com_shift_2_y = 0.0056665803657130085, com_shift_2_z = 0.0007599859525477408, com_shift_3_x = 0.0176409376477954, com_shift_3_y = -0.007393546631429769, com_shift_3_z = 0.006475948449706601, payload_mass = 1.166657997906781, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 0.674433599576934, plant.disturbance_scale = 1.829892819823256, plant.frequency_scale = 1.864242836870757, loop.noise_q = 3e-07, loop.noise_qd = 0.0, loop.delay_steps = 0.0, loop.torque_limit = inf, pp_itsmc_robust.plant_gain_min = 0.28
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.674433599576934
       disturbance_scale = 1.829892819823256
       frequency_scale = 1.864242836870757
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 3e-07, noise_qd = 0.0, delay_steps = 0, control_period = 1, seed = 1000661038375289, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 459
-->
<mujoco model="arm3dof">
  <compiler angle="radian" inertiafromgeom="false" autolimits="false" />
  <option timestep="0.001">
    <flag contact="disable" autoreset="disable" />
  </option>
  <size nuserdata="395" nkey="1" />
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
      <inertial pos="0.007067786669137608 -0.002744621890935705 0.2167396417509255" mass="14.398076273777217" diaginertia="0.2660044591580341 0.2660044591580341 0.0460738440760871" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.29405707160733 0.0056665803657130085 0.0007599859525477408" mass="10.798557205332914" diaginertia="0.013498196506666142 0.3307058144133205 0.3307058144133205" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.357017990443739 -0.00636246204845319 0.005572829697704858" mass="8.365696134795389" fullinertia="0.005856215392840877 0.29893513633615965 0.29894791334355986 -0.002095899714544628 0.0018357818221430555 4.8069781766789525e-05" />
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
