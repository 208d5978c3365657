<!--
  prescribed sweep "the paper's ±30 % neighbourhood on the Panda" (sweep_panda.toml), sample 58 of 128, seed 20261215
  sampled parameters: mass_scale = 1.2197534449634722, inertia_scale_1 = 0.7354204917980629, inertia_scale_2 = 1.068636573039214, inertia_scale_3 = 1.043784798388515, inertia_scale_4 = 1.2676919531494906, inertia_scale_5 = 0.7219398642386318, inertia_scale_6 = 1.2978724263874382, inertia_scale_7 = 0.9612601415996378, com_shift_1_x = -0.0009239867976191928, com_shift_1_y = -0.000600084025377038, com_shift_1_z = 0.0002927019824850285, com_shift_2_x = 0.003062785451068302, com_shift_2_y = 0.0029962274039140617, com_shift_2_z = 0.002617923436186992, com_shift_3_x = 0.0023975659853590226, com_shift_3_y = 0.0022232870193857586, com_shift_3_z = 0.0017249021127001656, com_shift_4_x = -0.0040092507722968886, com_shift_4_y = -0.0023390924199251308, com_shift_4_z = -0.00437107849865471, com_shift_5_x = 0.004510782354400149, com_shift_5_y = 0.003229451057151442, com_shift_5_z = 0.0011209011089365287, com_shift_6_x = -0.000741784931191045, com_shift_6_y = 0.0037614731453362157, com_shift_6_z = -0.0019545001225515436, com_shift_7_x = 0.00010314183173773788, com_shift_7_y = -0.0012596248508698403, com_shift_7_z = 0.001943027599878214, payload_mass = 0.9298402904148108, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 0.7597908458514049, plant.disturbance_scale = 0.90172694977204, plant.frequency_scale = 1.0115573575017394
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.7597908458514049
       disturbance_scale = 0.90172694977204
       frequency_scale = 1.0115573575017394
       
       [friction_model]
       coulomb = [0.00505, 0.00512, 0.00353, 0.00311, 0.00116, 0.000736, 0.000457]
       viscous = [1.01, 1.024, 0.706, 0.622, 0.232, 0.1472, 0.0914]
       
       [disturbance_model]
       amplitudes = [[3.03, 1.01, 2.02], [3.072, 1.024, 2.048], [2.118, 0.706, 1.412], [1.866, 0.622, 1.244], [0.696, 0.232, 0.464], [0.4416, 0.1472, 0.2944], [0.2742, 0.0914, 0.1828]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.5]]
       state_gain = [1.515, 1.536, 1.059, 0.933, 0.348, 0.2208, 0.1371]
       state_exponent = 0.8
  loop (not in this file): noise_q = 0.0, noise_qd = 0.0, delay_steps = 0, control_period = 1, seed = 158375538492280, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 58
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
          <inertial pos="-0.0009239867976191928 -0.000600084025377038 -0.06970729801751498" mass="3.6592603348904165" diaginertia="0.22062614753941887 0.22062614753941887 0.22062614753941887" />
          <joint name="joint1" range="-2.8973 2.8973" armature="0.1" damping="0.1" limited="true" actuatorfrclimited="false" />
          <geom name="link1_collision" type="mesh" mesh="link1" />
          <body name="link2" quat="0.707107 -0.707107 0 0">
            <inertial pos="0.003062785451068302 -0.09700377259608595 0.002617923436186992" mass="3.6592603348904165" diaginertia="0.32059097191176417 0.32059097191176417 0.32059097191176417" />
            <joint name="joint2" range="-1.7628 1.7628" armature="0.1" damping="0.1" limited="true" actuatorfrclimited="false" />
            <geom name="link2_collision" quat="1 0 0 0" type="mesh" mesh="link2" />
            <body name="link3" pos="0 -0.316 0" quat="0.707107 0.707107 0 0">
              <inertial pos="0.04239756598535902 0.0022232870193857586 -0.048275097887299834" mass="2.4395068899269443" diaginertia="0.208756959677703 0.208756959677703 0.208756959677703" />
              <joint name="joint3" range="-2.8973 2.8973" armature="0.1" damping="0.1" limited="true" actuatorfrclimited="false" />
              <geom name="link3_collision" pos="0.0 0.0 0.0" quat="1 0 0 0" type="mesh" mesh="link3" />
              <body name="link4" pos="0.0825 0 0" quat="0.707107 0.707107 0 0">
                <inertial pos="-0.04400925077229689 0.04766090758007487 -0.00437107849865471" mass="2.4395068899269443" diaginertia="0.25353839062989814 0.25353839062989814 0.25353839062989814" />
                <joint name="joint4" range="-3.0718 -0.0698" armature="0.1" damping="0.1" limited="true" actuatorfrclimited="false" />
                <geom name="link4_collision" quat="1 0 0 0" type="mesh" mesh="link4" />
                <body name="link5" pos="-0.0825 0.384 0" quat="0.707107 -0.707107 0 0">
                  <inertial pos="0.004510782354400149 0.003229451057151442 -0.14887909889106346" mass="2.4395068899269443" diaginertia="0.14438797284772636 0.14438797284772636 0.14438797284772636" />
                  <joint name="joint5" range="-2.8973 2.8973" armature="0.1" damping="0.1" limited="true" actuatorfrclimited="false" />
                  <geom name="link5_collision" type="mesh" mesh="link5" />
                  <body name="link6" quat="0.707107 0.707107 0 0">
                    <inertial pos="0.059258215068808955 0.0037614731453362157 -0.0019545001225515436" mass="1.8296301674452082" diaginertia="0.12978724263874383 0.12978724263874383 0.12978724263874383" />
                    <joint name="joint6" range="-0.0175 3.7525" armature="0.1" damping="0.01" limited="true" actuatorfrclimited="false" />
                    <geom name="link6_collision" pos="0.0 0.0 0.0" quat="1 0 0 0" type="mesh" mesh="link6" />
                    <body name="link7" pos="0.088 0 0" quat="0.707107 0.707107 0 0">
                      <inertial pos="4.085413213213666e-05 -0.0004989331605551727 0.09677306594912116" mass="1.539717012896547" fullinertia="0.04828569687398979 0.04828511641669 0.04806359537354797 4.7850399691940884e-08 9.328658002883443e-07 -1.139267089572004e-05" />
                      <joint name="joint7" range="-2.8973 2.8973" armature="0.1" damping="0.01" limited="true" actuatorfrclimited="false" />
                      <geom name="link7_collision" pos="0.0 0.0 0.0" quat="1 0 0 0" type="mesh" mesh="link7" />
                      <body name="right_hand" pos="0 0 0.1065" quat="0.924 0.0 0.0 -0.383">
                        <inertial pos="0.0 0.0 0.0" mass="0.6098767224817361" diaginertia="0.048063007079981894 0.048063007079981894 0.048063007079981894" />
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
