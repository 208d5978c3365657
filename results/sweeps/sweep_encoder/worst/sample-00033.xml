<!--
  prescribed sweep "17-bit encoder, q' estimated, 1 ms" (sweep_encoder.toml), sample 33 of 400, seed 17
  sampled parameters: mass_scale = 1.9514016950790032, com_shift_1_x = 0.004990418328640239, com_shift_1_y = -0.0016802889078212024, com_shift_1_z = -0.000645792655623609, com_shift_2_x = -0.000671000718664496, com_shift_2_y = -0.008972188159189739, com_shift_2_z = -0.007408589231434577, com_shift_3_x = 0.015059282417097891, com_shift_3_y = 0.004829232956727058, com_shift_3_z = -0.01240482964304923, payload_mass = 4.119745535271413, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 0.8219919836466442, plant.disturbance_scale = 1.1452569773970283, plant.frequency_scale = 0.7518804651423237, loop.encoder_counts = 131072.0, loop.qd_estimator = 1.0, pp_itsmc_robust.plant_gain_min = 0.28
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.8219919836466442
       disturbance_scale = 1.1452569773970283
       frequency_scale = 0.7518804651423237
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 0.0, noise_qd = 0.0, delay_steps = 0, control_period = 1, seed = 1448631927764466, encoder_counts = 131072, qd_estimator = 'levant', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 33
-->
<mujoco model="arm3dof">
  <compiler angle="radian" inertiafromgeom="false" autolimits="false" />
  <option timestep="0.001">
    <flag contact="disable" autoreset="disable" />
  </option>
  <size nuserdata="371" nkey="1" />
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
      <inertial pos="0.004990418328640239 -0.0016802889078212024 0.2243542073443764" mass="39.028033901580066" diaginertia="0.7210429263316916 0.7210429263316916 0.1248897084850562" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.2993289992813355 -0.008972188159189739 -0.007408589231434577" mass="29.271025426185048" diaginertia="0.03658878178273131 0.896425153676917 0.896425153676917" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.3647290398148681 0.003987419854645004 -0.010242467997589912" mass="23.633762486061446" fullinertia="0.016213982799361502 0.8699301931398467 0.869486085019125 0.004680765374413563 -0.012023461611600506 0.0002037760610741437" />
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
