<!--
  prescribed sweep 'stress: an actuator lag the design is not told of' (eval_stress_lag.toml), sample 152 of 160, seed 1971
  sampled parameters: mass_scale = 1.8674458475150508, com_shift_1_x = -0.014053337121525485, com_shift_1_y = 0.011995740369225292, com_shift_1_z = 0.020020126836780974, com_shift_2_x = 0.007491710083489921, com_shift_2_y = -0.003237788802176451, com_shift_2_z = -0.014424896897029376, com_shift_3_x = -0.006832757937578966, com_shift_3_y = 0.005149012179809078, com_shift_3_z = -0.00844987279346158, payload_mass = 2.126129058593494, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 1.9360931848914356, plant.disturbance_scale = 2.733183260359574, plant.frequency_scale = 1.949958470306065, loop.noise_q = 1e-05, loop.noise_qd = 0.0001, loop.delay_steps = 2.0, loop.torque_limit = 200.0, loop.actuator_lag = 0.0
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 1.9360931848914356
       disturbance_scale = 2.733183260359574
       frequency_scale = 1.949958470306065
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 1e-05, noise_qd = 0.0001, delay_steps = 2, torque_limit = 200.0, control_period = 1, seed = 2318340022651364, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 152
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
      <inertial pos="-0.014053337121525485 0.011995740369225292 0.24502012683678098" mass="37.34891695030102" diaginertia="0.6900212406568113 0.6900212406568113 0.11951653424096326" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.3074917100834899 -0.003237788802176451 -0.014424896897029376" mass="28.011687712725763" diaginertia="0.035014609640907204 0.8578579362022264 0.8578579362022264" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.3245301082180602 0.0046227066415263605 -0.007586170263018511" mass="20.800587533744004" fullinertia="0.015126463190844097 0.7475470303454966 0.7474613477677239 0.0030156968386629273 -0.004948959874336679 8.304932902741105e-05" />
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
