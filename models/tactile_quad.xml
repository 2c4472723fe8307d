<!-- tacsim: X500-class quadrotor with the compliant tactile end-effector.
     Assembled by src/sim/model_builder.cc: every double-brace marker comes from the scenario.
     Body frame B: x left, y back, z up (paper Table I); the end-effector points along -y_B. -->
<mujoco model="tacsim_x500_tactile">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="{{timestep_s}}" integrator="Euler" solver="Newton" cone="pyramidal"
          noslip_iterations="0" gravity="0 0 -9.81"/>
  <size nconmax="100" njmax="600"/>
  <statistic meansize="0.05" extent="3" center="0 1 1"/>
  <visual>
    <global offwidth="1920" offheight="1080"/>
    <quality shadowsize="2048"/>
    <map znear="0.005" zfar="50"/>
    <scale forcewidth="0.02" contactwidth="0.03" contactheight="0.005" framelength="0.1"
           framewidth="0.005"/>
  </visual>

  <asset>
    <texture name="floor_grid" type="2d" builtin="checker" width="512" height="512"
             rgb1="0.25 0.27 0.30" rgb2="0.32 0.34 0.37"/>
    <material name="floor_grid" texture="floor_grid" texrepeat="10 10" reflectance="0.05"/>
    <texture name="wall_grid" type="2d" builtin="checker" width="512" height="512"
             rgb1="0.72 0.62 0.48" rgb2="0.66 0.56 0.42"/>
    <material name="wall_wood" texture="wall_grid" texrepeat="6 4"/>
    <material name="frame" rgba="0.15 0.15 0.17 1"/>
    <material name="rotor" rgba="0.1 0.1 0.1 0.45"/>
    <material name="ee" rgba="0.85 0.45 0.1 1"/>
    <material name="ball" rgba="0.9 0.9 0.95 1"/>
  </asset>

  <default>
    <default class="visual">
      <geom contype="0" conaffinity="0" group="1"/>
    </default>
    <!-- the vehicle collides with the floor only (bit 4); touching the wall is a crash, checked
         from geometry (src/sim/wall_clearance.h): the step costs 1.0x instead of 1.2x the
         `tacsim bench` reference model -->
    <default class="vehicle_collision">
      <geom contype="4" conaffinity="4" group="3" rgba="0.5 0.5 0.5 0.3"/>
    </default>
  </default>

  <worldbody>
    <light name="sun" pos="0 0 6" dir="0 0.3 -1" directional="true" diffuse="0.7 0.7 0.7"/>
    <geom name="floor" type="plane" size="30 30 0.1" material="floor_grid" contype="5"
          conaffinity="5"/>
{{wall}}
    <!-- kinematic driver for mocap-driven contact tests (weld inactive unless asked for) -->
    <body name="driver" mocap="true" pos="{{start_pos}}" quat="{{start_quat}}"/>

    <body name="body" pos="{{start_pos}}" quat="{{start_quat}}">
      <freejoint name="root"/>
      <!-- centre of mass offset balances the end-effector so the vehicle's total CoM is at B -->
      <inertial pos="{{body_com}}" mass="{{body_mass}}" diaginertia="{{body_inertia}}"/>
      <site name="body_imu" pos="0 0 0" size="0.01"/>
      <geom class="visual" type="box" size="0.07 0.07 0.025" material="frame"/>
      <geom class="visual" type="capsule" fromto="0 0 0 {{r0x}} {{r0y}} 0.02" size="0.008" material="frame"/>
      <geom class="visual" type="capsule" fromto="0 0 0 {{r1x}} {{r1y}} 0.02" size="0.008" material="frame"/>
      <geom class="visual" type="capsule" fromto="0 0 0 {{r2x}} {{r2y}} 0.02" size="0.008" material="frame"/>
      <geom class="visual" type="capsule" fromto="0 0 0 {{r3x}} {{r3y}} 0.02" size="0.008" material="frame"/>
      <geom class="visual" type="cylinder" pos="{{r0x}} {{r0y}} 0.035" size="0.127 0.004" material="rotor"/>
      <geom class="visual" type="cylinder" pos="{{r1x}} {{r1y}} 0.035" size="0.127 0.004" material="rotor"/>
      <geom class="visual" type="cylinder" pos="{{r2x}} {{r2y}} 0.035" size="0.127 0.004" material="rotor"/>
      <geom class="visual" type="cylinder" pos="{{r3x}} {{r3y}} 0.035" size="0.127 0.004" material="rotor"/>
      <!-- arm carrying the end-effector -->
      <geom class="visual" type="capsule" fromto="0 -0.06 -0.02 0 -0.06 {{arm_z}}" size="0.008" material="frame"/>
      <geom class="visual" type="capsule" fromto="0 -0.06 {{arm_z}} 0 {{arm_end_y}} {{arm_z}}" size="0.008" material="frame"/>
      <!-- collision: frame, rotor disks and landing gear (feet on the ground at start) -->
      <geom class="vehicle_collision" type="box" size="{{frame_half}}"/>
      <geom class="vehicle_collision" type="cylinder" pos="{{r0x}} {{r0y}} {{rotor_z}}" size="{{rotor_size}}"/>
      <geom class="vehicle_collision" type="cylinder" pos="{{r1x}} {{r1y}} {{rotor_z}}" size="{{rotor_size}}"/>
      <geom class="vehicle_collision" type="cylinder" pos="{{r2x}} {{r2y}} {{rotor_z}}" size="{{rotor_size}}"/>
      <geom class="vehicle_collision" type="cylinder" pos="{{r3x}} {{r3y}} {{rotor_z}}" size="{{rotor_size}}"/>
      <geom class="vehicle_collision" type="capsule" fromto="{{leg0}}" size="{{leg_radius}}"/>
      <geom class="vehicle_collision" type="capsule" fromto="{{leg1}}" size="{{leg_radius}}"/>
      <geom class="vehicle_collision" type="capsule" fromto="{{leg2}}" size="{{leg_radius}}"/>
      <geom class="vehicle_collision" type="capsule" fromto="{{leg3}}" size="{{leg_radius}}"/>
      <site name="rotor0" pos="{{r0x}} {{r0y}} 0.035" size="0.005"/>
      <site name="rotor1" pos="{{r1x}} {{r1y}} 0.035" size="0.005"/>
      <site name="rotor2" pos="{{r2x}} {{r2y}} 0.035" size="0.005"/>
      <site name="rotor3" pos="{{r3x}} {{r3y}} 0.035" size="0.005"/>

      <!-- pivot E at p_BE0; the linear compliance moves it along -y_B: p_BE = p_BE0 - e_y d -->
      <body name="carriage" pos="{{p_BE0}}">
        <joint name="ee_linear" type="slide" axis="0 -1 0" range="{{d_min}} 0"
               stiffness="{{spring_k}}" springref="{{spring_ref}}" damping="{{spring_c}}"
               armature="0.001"/>
        <inertial pos="0 0 0" mass="{{carriage_mass}}" diaginertia="2e-5 2e-5 2e-5"/>
        <geom class="visual" type="cylinder" fromto="0 0.03 0 0 -0.004 0" size="0.012" material="ee"/>
        <!-- passive, unsprung revolute joint about z_E: R_BE = Rz(theta) -->
        <body name="plate" pos="0 0 0">
          <joint name="ee_revolute" type="hinge" axis="0 0 1" range="{{hinge_min}} {{hinge_max}}"
                 damping="{{hinge_c}}" armature="1e-5"/>
          <inertial pos="0 -0.03 -0.017" mass="{{plate_mass}}" diaginertia="2e-5 2e-5 3e-5"/>
          <geom class="visual" type="cylinder" fromto="0 0 0.004 0 0 -0.01" size="0.006" material="ee"/>
          <geom class="visual" type="box" pos="0 -0.028 -0.017" size="0.036 0.004 0.014" material="ee"/>
          <site name="ee_imu" pos="0 -0.024 -0.005" size="0.006"/>
          <site name="tcp" pos="{{p_EO}}" size="0.003" rgba="1 0 0 1"/>
          <body name="ball_x19" pos="{{ball0_center}}">
            <joint name="ball_x19" type="ball" frictionloss="{{ball_friction}}"
                   damping="{{ball_damping}}"/>
            <geom name="ball_x19" type="sphere" size="{{ball0_radius}}" density="{{ball_density}}"
                  material="ball" priority="1" condim="3" contype="2" conaffinity="1"
                  friction="{{mu}} 0.005 0.0001" solref="{{solref_s}} 1" solimp="{{solimp}}"/>
          </body>
          <body name="ball_x13" pos="{{ball1_center}}">
            <joint name="ball_x13" type="ball" frictionloss="{{ball_friction}}"
                   damping="{{ball_damping}}"/>
            <geom name="ball_x13" type="sphere" size="{{ball1_radius}}" density="{{ball_density}}"
                  material="ball" priority="1" condim="3" contype="2" conaffinity="1"
                  friction="{{mu}} 0.005 0.0001" solref="{{solref_s}} 1" solimp="{{solimp}}"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <equality>
    <weld name="driver_weld" body1="driver" body2="body" active="false" solref="0.01 1"/>
  </equality>

  <actuator>
    <general name="rotor0" site="rotor0" gear="0 0 1 0 0 {{r0k}}" ctrlrange="0 {{f_max}}"/>
    <general name="rotor1" site="rotor1" gear="0 0 1 0 0 {{r1k}}" ctrlrange="0 {{f_max}}"/>
    <general name="rotor2" site="rotor2" gear="0 0 1 0 0 {{r2k}}" ctrlrange="0 {{f_max}}"/>
    <general name="rotor3" site="rotor3" gear="0 0 1 0 0 {{r3k}}" ctrlrange="0 {{f_max}}"/>
  </actuator>

  <sensor>
    <gyro name="body_gyro" site="body_imu"/>
    <accelerometer name="body_accel" site="body_imu"/>
    <gyro name="ee_gyro" site="ee_imu"/>
    <accelerometer name="ee_accel" site="ee_imu"/>
  </sensor>
</mujoco>
