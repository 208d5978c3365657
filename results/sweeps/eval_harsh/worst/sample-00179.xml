<!--
  prescribed sweep 'held-out: the harsh family with torque limits, one frozen design' (eval_harsh.toml), sample 179 of 360, seed 1901
  sampled parameters: mass_scale = 0.5772471195426833, com_shift_1_x = -0.007991380806241306, com_shift_1_y = 0.0007055407866480533, com_shift_1_z = 0.001216072134060799, com_shift_2_x = -0.006929296208746445, com_shift_2_y = 0.008107052896690918, com_shift_2_z = 0.015134163562720024, com_shift_3_x = 0.014984484625087578, com_shift_3_y = 0.009615176634365409, com_shift_3_z = 0.01794914825055103, payload_mass = 1.454896970986677, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 0.6140429952148277, plant.disturbance_scale = 0.7122612564572655, plant.frequency_scale = 0.9768323470108075, loop.noise_q = 3e-07, loop.noise_qd = 0.0001, loop.delay_steps = 2.0, loop.torque_limit = 200.0
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.6140429952148277
       disturbance_scale = 0.7122612564572655
       frequency_scale = 0.9768323470108075
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 3e-07, noise_qd = 0.0001, delay_steps = 2, torque_limit = 200.0, control_period = 1, seed = 2940460085535859, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 179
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
      <inertial pos="-0.007991380806241306 0.0007055407866480533 0.2262160721340608" mass="11.544942390853665" diaginertia="0.21329281067102146 0.21329281067102146 0.03694381565073173" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.29307070379125355 0.008107052896690918 0.015134163562720024" mass="8.658706793140249" diaginertia="0.01082338349142531 0.26517289553992013 0.26517289553992013" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.3723592025660086 0.007679604647615215 0.014335915768100047" mass="7.227368166413509" fullinertia="0.005099778065865529 0.2702528967551158 0.269985957027653 0.003184487912758601 0.005944648530314219 -0.0002005464354212598" />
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
