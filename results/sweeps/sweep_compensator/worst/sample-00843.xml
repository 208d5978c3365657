<!--
  prescribed sweep 'saturation compensator: omega and conditional integration' (sweep_compensator.toml), sample 843 of 1152, seed 19
  sampled parameters: mass_scale = 1.8747387992034943, com_shift_1_x = 0.004703818888109825, com_shift_1_y = -0.0011192706376622105, com_shift_1_z = -0.0063561873855070596, com_shift_2_x = -0.0006061506785795688, com_shift_2_y = -0.009739932251384718, com_shift_2_z = -0.0007096951163509901, com_shift_3_x = -0.0021027717147675813, com_shift_3_y = 0.005045219054380208, com_shift_3_z = 0.010485221664339312, payload_mass = 4.06476110471133, damping = 0.0, armature = 0.0, frictionloss = 0.0, friction_scale = 0.7227768559834968, disturbance_scale = 0.06595894257755319, frequency_scale = 0.8351848854813695, noise_q = 3e-07, noise_qd = 0.0001, delay_steps = 1.0, torque_limit = 200.0, control_period = 1.0, encoder_bits = 0.0, qd_estimator = 0.0, robust_ablation = 0.0, compensator_omega = 40.0
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.7227768559834968
       disturbance_scale = 0.06595894257755319
       frequency_scale = 0.8351848854813695
       
       [friction_model]
       coulomb = [0.01, 0.01, 0.01]
       viscous = [2.0, 2.0, 2.0]
       
       [disturbance_model]
       amplitudes = [[6.0, 2.0, 4.0], [5.0, 2.0, 1.0], [7.0, 2.0, 3.0]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.3333333333333333]]
       state_gain = [3.0, 2.0, 3.0]
       state_exponent = 0.8
  loop (not in this file): noise_q = 3e-07, noise_qd = 0.0001, delay_steps = 1, control_period = 1, seed = 2255046933633170, torque_limit = 200.0
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 843
-->
<mujoco model="arm3dof">
  <compiler angle="radian" inertiafromgeom="false" autolimits="false" />
  <option timestep="0.001">
    <flag contact="disable" autoreset="disable" />
  </option>
  <size nuserdata="287" nkey="1" />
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
      <inertial pos="0.004703818888109825 -0.0011192706376622105 0.21864381261449295" mass="37.49477598406989" diaginertia="0.6927159863056911 0.6927159863056911 0.11998328314902364" />
      <joint name="joint1" />
      <geom name="link1_geom" size="0.08 0.225" pos="0 0 0.225" quat="0 1 0 0" type="cylinder" material="link1_mat" />
      <body name="link2" pos="0 0 0.45">
        <inertial pos="0.29939384932142044 -0.009739932251384718 -0.0007096951163509901" mass="28.121081988052413" diaginertia="0.03515135248506552 0.8612081358841052 0.8612081358841052" />
        <joint name="joint2" axis="0 -1 0" />
        <geom name="joint2_geom" size="0.07 0.07" quat="0.707107 0.707107 0 0" type="cylinder" material="joint_mat" />
        <geom name="link2_geom" size="0.05 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" material="link2_mat" />
        <body name="link3" pos="0.6 0 0">
          <inertial pos="0.35172712352587066 0.004146241492467018 0.008616922407889074" mass="22.812149096746275" fullinertia="0.015450192451826956 0.8751608809935474 0.8748786579438028 0.005091483368252216 0.010581370430303284 -0.00017671248566638627" />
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
