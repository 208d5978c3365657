<!--
  prescribed sweep 'ablation of pp_itsmc_robust' (sweep_ablation.toml), sample 1811 of 2304, seed 13
  sampled parameters: mass_scale = 1.9166287019064694, com_shift_1_x = 0.0006823405064895724, com_shift_1_y = 0.017405652573473037, com_shift_1_z = 0.008073575328474839, com_shift_2_x = -0.022350305002410756, com_shift_2_y = -0.008504988803191298, com_shift_2_z = -0.008550235891257413, com_shift_3_x = 0.014366314105307115, com_shift_3_y = 0.0035624618077592356, com_shift_3_z = -0.025035640852577763, payload_mass = 4.196731137260389, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 1.0859494496268196, plant.disturbance_scale = 1.5127220952934008, plant.frequency_scale = 1.163572779690229, loop.noise_q = 1e-06, loop.noise_qd = 0.0, loop.delay_steps = 0.0, loop.torque_limit = 200.0, pp_itsmc_robust.ablation = 2.0, pp_itsmc_robust.plant_gain_min = 0.28
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 1.0859494496268196
       disturbance_scale = 1.5127220952934008
       frequency_scale = 1.163572779690229
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 1e-06, noise_qd = 0.0, delay_steps = 0, torque_limit = 200.0, control_period = 1, seed = 1696997197870210, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 1811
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
      <inertial pos="0.0006823405064895724 0.017405652573473037 0.23307357532847484" mass="38.33257403812939" diaginertia="0.7081943053544404 0.7081943053544404 0.12266423692201404" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.27764969499758924 -0.008504988803191298 -0.008550235891257413" mass="28.749430528597042" diaginertia="0.0359367881607463 0.8804513099382844 0.8804513099382844" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.365675086603101 0.002922531885439824 -0.02053845419611676" mass="23.363018156325083" fullinertia="0.017534654793071057 0.8657048407184488 0.8635906033027809 0.0035033201690797718 -0.024620015673891764 0.00030706415200975007" />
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
