<!--
  prescribed sweep 'stress: a delay the design is not told of' (eval_stress_delay.toml), sample 112 of 200, seed 1902
  sampled parameters: mass_scale = 0.581405231982325, com_shift_1_x = -0.008196975904714103, com_shift_1_y = 0.010490019098824284, com_shift_1_z = -0.002557048253215641, com_shift_2_x = -0.0013846935713041695, com_shift_2_y = -0.0006998382099674819, com_shift_2_z = 0.003107347023451325, com_shift_3_x = -0.012841747004003364, com_shift_3_y = 0.00022354811446466754, com_shift_3_z = -0.007080418113525562, payload_mass = 0.17312993176584635, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 0.6736137378796534, plant.disturbance_scale = 2.6406044079603666, plant.frequency_scale = 1.8136188800543909, loop.noise_q = 1e-05, loop.noise_qd = 0.0001, loop.torque_limit = 200.0, loop.delay_steps = 4.0
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.6736137378796534
       disturbance_scale = 2.6406044079603666
       frequency_scale = 1.8136188800543909
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 1e-05, noise_qd = 0.0001, delay_steps = 4, torque_limit = 200.0, control_period = 1, seed = 1393595798457525, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 112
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
      <inertial pos="-0.008196975904714103 0.010490019098824284 0.22244295174678436" mass="11.6281046396465" diaginertia="0.21482923321746908 0.21482923321746908 0.0372099348468688" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.2986153064286958 -0.0006998382099674819 0.003107347023451325" mass="8.721078479734874" diaginertia="0.010901348099668593 0.26708302844188053 0.26708302844188053" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.2962046237320696 0.00021708382656139232 -0.006875675339152361" mass="5.987182251589096" fullinertia="0.004659678682574195 0.19320986623662922 0.19320144621344781 1.1757752894649028e-05 -0.0003724021862988626 2.661083674633912e-07" />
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
