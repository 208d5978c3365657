<!--
  prescribed sweep "the paper's ±30 % neighbourhood on the Panda" (sweep_panda.toml), sample 34 of 128, seed 20261215
  sampled parameters: mass_scale = 1.2987600392826182, inertia_scale_1 = 1.0919326752199068, inertia_scale_2 = 1.1549121272979155, inertia_scale_3 = 0.9530292916602201, inertia_scale_4 = 0.8593314219645625, inertia_scale_5 = 1.295380359035815, inertia_scale_6 = 1.1673011392674806, inertia_scale_7 = 1.2634247601386297, com_shift_1_x = 0.0019672103372677194, com_shift_1_y = -0.0012279257644077892, com_shift_1_z = 0.004915326736424297, com_shift_2_x = -0.0007869250614984044, com_shift_2_y = 0.0014112914475476156, com_shift_2_z = -0.00401221669208339, com_shift_3_x = -0.0045311864267245806, com_shift_3_y = 0.0007913576258550383, com_shift_3_z = 0.0008264928137698864, com_shift_4_x = 0.0033641404205423725, com_shift_4_y = 0.0009653523094540718, com_shift_4_z = 0.004158867373492795, com_shift_5_x = 0.0009093384766540522, com_shift_5_y = -0.004699280090575955, com_shift_5_z = 0.003122713172880389, com_shift_6_x = -0.0006683561618332536, com_shift_6_y = 0.0036255153908649673, com_shift_6_z = 0.000920275950981206, com_shift_7_x = 0.00065960019905452, com_shift_7_y = 0.003516777867797351, com_shift_7_z = -0.004340225582008544, payload_mass = 0.8404684396925014, damping = 0.0, armature = 0.0, frictionloss = 0.0, plant.friction_scale = 0.7372970201101234, plant.disturbance_scale = 0.7216021007740945, plant.frequency_scale = 1.1869230183270902
  friction model: paper
  injected effects (qfrc_applied, not in this file):
         friction = true
       disturbance = true
       friction_scale = 0.7372970201101234
       disturbance_scale = 0.7216021007740945
       frequency_scale = 1.1869230183270902
       
       [friction_model]
       coulomb = [0.00505, 0.00512, 0.00353, 0.00311, 0.00116, 0.000736, 0.000457]
       viscous = [1.01, 1.024, 0.706, 0.622, 0.232, 0.1472, 0.0914]
       
       [disturbance_model]
       amplitudes = [[3.03, 1.01, 2.02], [3.072, 1.024, 2.048], [2.118, 0.706, 1.412], [1.866, 0.622, 1.244], [0.696, 0.232, 0.464], [0.4416, 0.1472, 0.2944], [0.2742, 0.0914, 0.1828]]
       frequencies = [[2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.5], [2.0, 1.0, 0.5]]
       state_gain = [1.515, 1.536, 1.059, 0.933, 0.348, 0.2208, 0.1371]
       state_exponent = 0.8
  loop (not in this file): noise_q = 0.0, noise_qd = 0.0, delay_steps = 0, control_period = 1, seed = 2533201315847032, qd_estimator = 'measured', qd_filter_hz = 50.0, levant_lipschitz = 100.0, levant_lambda0 = 1.1, levant_lambda1 = 1.5, actuator_lag = 0.0, noise_cutoff_hz = inf
  rebuild: python -m prescribed sweep CONFIG - -write-mjcf 34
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
          <inertial pos="0.0019672103372677194 -0.0012279257644077892 -0.06508467326357571" mass="3.8962801178478546" diaginertia="0.327579802565972 0.327579802565972 0.327579802565972" />
          <joint name="joint1" range="-2.8973 2.8973" armature="0.1" damping="0.1" limited="true" actuatorfrclimited="false" />
          <geom name="link1_collision" type="mesh" mesh="link1" />
          <body name="link2" quat="0.707107 -0.707107 0 0">
            <inertial pos="-0.0007869250614984044 -0.09858870855245239 -0.00401221669208339" mass="3.8962801178478546" diaginertia="0.34647363818937466 0.34647363818937466 0.34647363818937466" />
            <joint name="joint2" range="-1.7628 1.7628" armature="0.1" damping="0.1" limited="true" actuatorfrclimited="false" />
            <geom name="link2_collision" quat="1 0 0 0" type="mesh" mesh="link2" />
            <body name="link3" pos="0 -0.316 0" quat="0.707107 0.707107 0 0">
              <inertial pos="0.03546881357327542 0.0007913576258550383 -0.04917350718623012" mass="2.5975200785652364" diaginertia="0.19060585833204402 0.19060585833204402 0.19060585833204402" />
              <joint name="joint3" range="-2.8973 2.8973" armature="0.1" damping="0.1" limited="true" actuatorfrclimited="false" />
              <geom name="link3_collision" pos="0.0 0.0 0.0" quat="1 0 0 0" type="mesh" mesh="link3" />
              <body name="link4" pos="0.0825 0 0" quat="0.707107 0.707107 0 0">
                <inertial pos="-0.03663585957945763 0.05096535230945407 0.004158867373492795" mass="2.5975200785652364" diaginertia="0.17186628439291252 0.17186628439291252 0.17186628439291252" />
                <joint name="joint4" range="-3.0718 -0.0698" armature="0.1" damping="0.1" limited="true" actuatorfrclimited="false" />
                <geom name="link4_collision" quat="1 0 0 0" type="mesh" mesh="link4" />
                <body name="link5" pos="-0.0825 0.384 0" quat="0.707107 -0.707107 0 0">
                  <inertial pos="0.0009093384766540522 -0.004699280090575955 -0.14687728682711962" mass="2.5975200785652364" diaginertia="0.259076071807163 0.259076071807163 0.259076071807163" />
                  <joint name="joint5" range="-2.8973 2.8973" armature="0.1" damping="0.1" limited="true" actuatorfrclimited="false" />
                  <geom name="link5_collision" type="mesh" mesh="link5" />
                  <body name="link6" quat="0.707107 0.707107 0 0">
                    <inertial pos="0.05933164383816675 0.0036255153908649673 0.000920275950981206" mass="1.9481400589239273" diaginertia="0.11673011392674806 0.11673011392674806 0.11673011392674806" />
                    <joint name="joint6" range="-0.0175 3.7525" armature="0.1" damping="0.01" limited="true" actuatorfrclimited="false" />
                    <geom name="link6_collision" pos="0.0 0.0 0.0" quat="1 0 0 0" type="mesh" mesh="link6" />
                    <body name="link7" pos="0.088 0 0" quat="0.707107 0.707107 0 0">
                      <inertial pos="0.00028749983767407125 0.0015328574302688061 0.09305767560202574" mass="1.4898484593338104" fullinertia="0.06352419696066622 0.06351982561359848 0.06317592811838056 -8.497750023032971e-07 7.452063721442733e-06 3.973202676795914e-05" />
                      <joint name="joint7" range="-2.8973 2.8973" armature="0.1" damping="0.01" limited="true" actuatorfrclimited="false" />
                      <geom name="link7_collision" pos="0.0 0.0 0.0" quat="1 0 0 0" type="mesh" mesh="link7" />
                      <body name="right_hand" pos="0 0 0.1065" quat="0.924 0.0 0.0 -0.383">
                        <inertial pos="0.0 0.0 0.0" mass="0.6493800196413091" diaginertia="0.06317123800693149 0.06317123800693149 0.06317123800693149" />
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
