<!--
  prescribed sweep "the paper's ±30 % neighbourhood on the Panda" (sweep_panda.toml), sample 49 of 128, seed 20261215
  sampled parameters: mass_scale = 1.2670937351968952, inertia_scale_1 = 0.9881095951226702, inertia_scale_2 = 1.2950269761988398, inertia_scale_3 = 1.0854476602708165, inertia_scale_4 = 0.9391900449618986, inertia_scale_5 = 1.2907128897232114, inertia_scale_6 = 1.2859456287799804, inertia_scale_7 = 0.9346071968712699, com_shift_1_x = -0.0010725409749818005, com_shift_1_y = 0.004778446663763646, com_shift_1_z = 0.0036966228581983623, com_shift_2_x = 0.004771441344453225, com_shift_2_y = -0.0016312372786479934, com_shift_2_z = 0.004794761512178738, com_shift_3_x = 0.0004023523888329328, com_shift_3_y = -0.00176290398401732, com_shift_3_z = -0.0022590053365273734, com_shift_4_x = -0.004904961716493152, com_shift_4_y = -0.003504985080710255, com_shift_4_z = 0.003219566680962364, com_shift_5_x = 0.004851650377666344, com_shift_5_y = -0.0007188888372689113, com_shift_5_z = -0.002857203616212395, com_shift_6_x = -0.0047149619908617105, com_shift_6_y = 0.0007805886094981217, com_shift_6_z = -0.002954102953644623, com_shift_7_x = 0.0012231984541547216, com_shift_7_y = 0.001242536518856632, com_shift_7_z = -0.0014944796105379457, payload_mass = 0.22153122782530088, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 0.9756432553090385, plant.disturbance_scale = 0.863407109743059, plant.frequency_scale = 0.8775946174583158
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.9756432553090385
       disturbance_scale = 0.863407109743059
       frequency_scale = 0.8775946174583158
       
       [friction_model]
       coulomb = [0.00505, 0.00512, 0.00353, 0.00311, 0.00116, 0.000736, 0.000457]
       viscous = [1.01, 1.024, 0.706, 0.622, 0.232, 0.1472, 0.0914]
       
       [disturbance_model]
       amplitudes = [[3.03, 1.01, 2.02], [3.072, 1.024, 2.048], [2.118, 0.706, 1.412], [1.866, 0.622, 1.244], [0.696, 0.232, 0.464], [0.4416, 0.1472, 0.2944], [0.2742, 0.0914, 0.1828]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.5]]
       state_gain = [1.515, 1.536, 1.059, 0.933, 0.348, 0.2208, 0.1371]
       state_exponent = 0.8
  loop (not in this file): noise_q = 0.0, noise_qd = 0.0, delay_steps = 0, control_period = 1, seed = 2760803617986007, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 49
  arm: prescribed.robots.mjcf('panda'); asset files are relative to its folder (prescribed.sweep.plants.compile_mjcf(cfg, text) compiles this file from anywhere)
-->
<mujoco model="panda">
  <compiler angle="radian" />
  <option timestep="0.001">
    <flag autoreset="disable" />
  </option>
  <size nuserdata="827" />
  <asset>
    <mesh name="link0" content_type="model/stl" file="meshes/link0.stl" />
    <mesh name="link1" content_type="model/stl" file="meshes/link1.stl" />
    <mesh name="link2" content_type="model/stl" file="meshes/link2.stl" />
    <mesh name="link3" content_type="model/stl" file="meshes/link3.stl" />
    <mesh name="link4" content_type="model/stl" file="meshes/link4.stl" />
    <mesh name="link5" content_type="model/stl" file="meshes/link5.stl" />
    <mesh name="link6" content_type="model/stl" file="meshes/link6.stl" />
    <mesh name="link7" content_type="model/stl" file="meshes/link7.stl" />
  </asset>
  <worldbody>
    <body name="base">
      <inertial pos="0.0 0.0 0.0" mass="0.0" diaginertia="0.0 0.0 0.0" />
      <camera name="robotview" quat="0.653 0.271 0.271 0.653" pos="1 0 0.4" />
      <body name="link0">
        <inertial pos="0.0 0.0 0.05" mass="4.0" diaginertia="0.4 0.4 0.4" />
        <geom name="link0_collision" pos="0.0 0.0 0.0" quat="1 0 0 0" type="mesh" mesh="link0" />
        <site name="right_center" size="0.01" group="2" rgba="1 0.3 0.3 1" />
        <body name="link1" pos="0 0 0.333">
          <inertial pos="-0.0010725409749818005 0.004778446663763646 -0.06630337714180165" mass="3.8012812055906853" diaginertia="0.29643287853680106 0.29643287853680106 0.29643287853680106" />
          <joint name="joint1" range="-2.8973 2.8973" armature="0.1" damping="0.1" limited="true" actuatorfrclimited="false" />
          <geom name="link1_collision" type="mesh" mesh="link1" />
          <body name="link2" quat="0.707107 -0.707107 0 0">
            <inertial pos="0.004771441344453225 -0.10163123727864799 0.004794761512178738" mass="3.8012812055906853" diaginertia="0.38850809285965193 0.38850809285965193 0.38850809285965193" />
            <joint name="joint2" range="-1.7628 1.7628" armature="0.1" damping="0.1" limited="true" actuatorfrclimited="false" />
            <geom name="link2_collision" quat="1 0 0 0" type="mesh" mesh="link2" />
            <body name="link3" pos="0 -0.316 0" quat="0.707107 0.707107 0 0">
              <inertial pos="0.040402352388832934 -0.00176290398401732 -0.05225900533652737" mass="2.5341874703937903" diaginertia="0.21708953205416331 0.21708953205416331 0.21708953205416331" />
              <joint name="joint3" range="-2.8973 2.8973" armature="0.1" damping="0.1" limited="true" actuatorfrclimited="false" />
              <geom name="link3_collision" pos="0.0 0.0 0.0" quat="1 0 0 0" type="mesh" mesh="link3" />
              <body name="link4" pos="0.0825 0 0" quat="0.707107 0.707107 0 0">
                <inertial pos="-0.04490496171649315 0.04649501491928975 0.003219566680962364" mass="2.5341874703937903" diaginertia="0.18783800899237973 0.18783800899237973 0.18783800899237973" />
                <joint name="joint4" range="-3.0718 -0.0698" armature="0.1" damping="0.1" limited="true" actuatorfrclimited="false" />
                <geom name="link4_collision" quat="1 0 0 0" type="mesh" mesh="link4" />
                <body name="link5" pos="-0.0825 0.384 0" quat="0.707107 -0.707107 0 0">
                  <inertial pos="0.004851650377666344 -0.0007188888372689113 -0.15285720361621238" mass="2.5341874703937903" diaginertia="0.2581425779446423 0.2581425779446423 0.2581425779446423" />
                  <joint name="joint5" range="-2.8973 2.8973" armature="0.1" damping="0.1" limited="true" actuatorfrclimited="false" />
                  <geom name="link5_collision" type="mesh" mesh="link5" />
                  <body name="link6" quat="0.707107 0.707107 0 0">
                    <inertial pos="0.05528503800913829 0.0007805886094981217 -0.002954102953644623" mass="1.9006406027953426" diaginertia="0.12859456287799806 0.12859456287799806 0.12859456287799806" />
                    <joint name="joint6" range="-0.0175 3.7525" armature="0.1" damping="0.01" limited="true" actuatorfrclimited="false" />
                    <geom name="link6_collision" pos="0.0 0.0 0.0" quat="1 0 0 0" type="mesh" mesh="link6" />
                    <body name="link7" pos="0.088 0 0" quat="0.707107 0.707107 0 0">
                      <inertial pos="0.000906295639226901 0.0009206236525193477 0.08575825142495823" mass="0.8550780954237485" fullinertia="0.04685924634994779 0.04685923852345255 0.04673085883998102 -2.4946751826291195e-07 5.6205296564875875e-06 5.709387000761515e-06" />
                      <joint name="joint7" range="-2.8973 2.8973" armature="0.1" damping="0.01" limited="true" actuatorfrclimited="false" />
                      <geom name="link7_collision" pos="0.0 0.0 0.0" quat="1 0 0 0" type="mesh" mesh="link7" />
                      <body name="right_hand" pos="0 0 0.1065" quat="0.924 0.0 0.0 -0.383">
                        <inertial pos="0.0 0.0 0.0" mass="0.6335468675984476" diaginertia="0.046730359843563496 0.046730359843563496 0.046730359843563496" />
                        <site name="end_effector" group="5" />
                        <camera name="eye_in_hand" quat="0.0 0.707108 0.707108 0.0" pos="0.05 0 0" fovy="75" />
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <general name="torque_joint1" joint="joint1" ctrllimited="false" forcelimited="false" />
    <general name="torque_joint2" joint="joint2" ctrllimited="false" forcelimited="false" />
    <general name="torque_joint3" joint="joint3" ctrllimited="false" forcelimited="false" />
    <general name="torque_joint4" joint="joint4" ctrllimited="false" forcelimited="false" />
    <general name="torque_joint5" joint="joint5" ctrllimited="false" forcelimited="false" />
    <general name="torque_joint6" joint="joint6" ctrllimited="false" forcelimited="false" />
    <general name="torque_joint7" joint="joint7" ctrllimited="false" forcelimited="false" />
  </actuator>
</mujoco>
