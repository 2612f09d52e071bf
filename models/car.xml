<!-- elevsim: the 6-DOF car of a high-speed elevator (paper Fig. 1, Table 2).
     Car body (x_c, theta_c) with its car frame welded to it; four guide-shoe
     rollers (x_1..x_4): 1 top-left, 2 bottom-left, 3 top-right, 4 bottom-right.
     x is lateral (between the rails), z is up, tilt is about y.
     Every physical number is written once, here; the analytic model reads it
     back from the compiled model (plugin/car_parameters_from_model.cc). -->
<mujoco model="elevsim_car">
  <compiler angle="radian" inertiafromgeom="auto"/>
  <!-- RK4 sets d->time at each stage, so the rail actuators see the rail
       profile as a continuous input. 1 ms: the car's acceleration RMS is
       within 0.1 % of RK4 at 50 us for every controller (0.005 % for those
       that identify nothing), at half the cost of 0.5 ms (scripts/bench-timestep.sh, README "Timestep and integrator");
       the stiffest mode (the rollers on the rails, about 27 Hz) is far inside
       RK4's limit at 1 ms, 450 Hz. -->
  <option timestep="0.001" integrator="RK4">
    <flag contact="disable"/>
  </option>

  <custom>
    <!-- rated load added by --load heavy (kg); the inertia scales with the mass
         (same radius of gyration), giving Table 2's heavy car 3000 kg, 6072 kg m^2 -->
    <numeric name="rated_load_mass" data="1000"/>
  </custom>

  <visual>
    <global offwidth="1920" offheight="1080"/>
    <quality shadowsize="4096"/>
  </visual>

  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.3 0.35 0.4" rgb2="0.05 0.05 0.08" width="64" height="64"/>
    <material name="wall" rgba="0.55 0.55 0.52 1"/>
    <material name="rail" rgba="0.25 0.27 0.3 1" specular="0.8" shininess="0.6"/>
    <material name="cabin" rgba="0.75 0.62 0.38 1" specular="0.3"/>
    <material name="frame" rgba="0.15 0.35 0.65 1" specular="0.5"/>
    <material name="roller" rgba="0.85 0.15 0.1 1"/>
    <material name="spring" rgba="0.1 0.75 0.2 1"/>
  </asset>

  <default>
    <geom contype="0" conaffinity="0" density="0"/>
    <default class="roller">
      <!-- guide-shoe roller mass m_i (kg) -->
      <geom type="cylinder" size="0.05 0.04" euler="1.5707963 0 0" mass="13" material="roller"/>
    </default>
    <default class="shoe_spring">
      <!-- car-frame-to-shoe spring-damper: k_1 (N/m), c_1 (N s/m) -->
      <tendon stiffness="3e5" damping="920" width="0.012" material="spring"/>
    </default>
    <default class="rail_stiffness">
      <!-- roller-to-rail contact stiffness k_2 (N/m): force k_2 (x_r - x_i), ctrl = x_r (m) -->
      <position kp="6.71e4"/>
    </default>
    <default class="rail_damping">
      <!-- roller-to-rail contact damping c_2 (N s/m): force c_2 (v_r - x_i'), ctrl = v_r (m/s) -->
      <velocity kv="134"/>
    </default>
    <default class="guide_actuator">
      <!-- active guide shoe: equal and opposite force between car frame and shoe,
           limit +-300 N; ctrl = u_i (N), + pushes the car toward +x -->
      <motor ctrllimited="true" ctrlrange="-300 300" forcelimited="true" forcerange="-300 300"/>
    </default>
  </default>

  <worldbody>
    <light name="key" pos="2 -6 6" dir="-0.3 1 -0.8" diffuse="0.8 0.8 0.8" castshadow="true"/>
    <light name="fill" pos="-3 -4 -2" dir="0.4 1 0.3" diffuse="0.35 0.35 0.35" castshadow="false"/>
    <camera name="side" pos="0 -9 0.25" xyaxes="1 0 0 0 0 1" fovy="40"/>

    <!-- shaft: back and side walls, the two guide rails (left rail faces x = -1.2 m) -->
    <geom name="back_wall" type="box" pos="0 1.6 0.25" size="1.8 0.05 6" material="wall"/>
    <geom name="left_wall" type="box" pos="-1.8 0.8 0.25" size="0.05 0.8 6" material="wall"/>
    <geom name="right_wall" type="box" pos="1.8 0.8 0.25" size="0.05 0.8 6" material="wall"/>
    <geom name="left_rail" type="box" pos="-1.26 0 0.25" size="0.06 0.06 6" material="rail"/>
    <geom name="right_rail" type="box" pos="1.26 0 0.25" size="0.06 0.06 6" material="rail"/>

    <!-- car body: origin at its centre of mass -->
    <body name="car" pos="0 0 0">
      <joint name="car_x" type="slide" axis="1 0 0"/>
      <joint name="car_tilt" type="hinge" axis="0 1 0"/>
      <!-- car mass m_c (kg) and tilt inertia I_c (kg m^2, the y entry) -->
      <inertial pos="0 0 0" mass="2000" diaginertia="4048 4048 4048"/>
      <geom name="cabin" type="box" pos="0 0 0.05" size="0.85 0.75 1.25" material="cabin"/>
      <site name="car_com" pos="0 0 0" size="0.03"/>
      <!-- floor centre, where a ride-quality tester stands -->
      <site name="car_floor" pos="0 0 -1.2" size="0.03"/>

      <!-- car frame: welded to the car body (no joint), carries the guide shoes;
           top shoes at l_1 = 2.0 m above the COM, bottom shoes at l_2 = 1.5 m below -->
      <body name="car_frame">
        <!-- its mass is part of m_c above -->
        <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
        <geom name="stile_left" type="box" pos="-0.95 0 0.25" size="0.04 0.06 1.9" material="frame"/>
        <geom name="stile_right" type="box" pos="0.95 0 0.25" size="0.04 0.06 1.9" material="frame"/>
        <geom name="crosshead" type="box" pos="0 0 2.1" size="0.99 0.06 0.05" material="frame"/>
        <geom name="plank" type="box" pos="0 0 -1.6" size="0.99 0.06 0.05" material="frame"/>
        <site name="mount1" pos="-1.05 0 2.0" size="0.02"/>
        <site name="mount2" pos="-1.05 0 -1.5" size="0.02"/>
        <site name="mount3" pos="1.05 0 2.0" size="0.02"/>
        <site name="mount4" pos="1.05 0 -1.5" size="0.02"/>
      </body>
    </body>

    <!-- guide-shoe rollers: horizontal translation only -->
    <body name="shoe1" pos="-1.15 0 2.0">
      <joint name="shoe1_x" type="slide" axis="1 0 0"/>
      <geom name="roller1" class="roller"/>
      <site name="shoe1_pin" size="0.015"/>
    </body>
    <body name="shoe2" pos="-1.15 0 -1.5">
      <joint name="shoe2_x" type="slide" axis="1 0 0"/>
      <geom name="roller2" class="roller"/>
      <site name="shoe2_pin" size="0.015"/>
    </body>
    <body name="shoe3" pos="1.15 0 2.0">
      <joint name="shoe3_x" type="slide" axis="1 0 0"/>
      <geom name="roller3" class="roller"/>
      <site name="shoe3_pin" size="0.015"/>
    </body>
    <body name="shoe4" pos="1.15 0 -1.5">
      <joint name="shoe4_x" type="slide" axis="1 0 0"/>
      <geom name="roller4" class="roller"/>
      <site name="shoe4_pin" size="0.015"/>
    </body>
  </worldbody>

  <tendon>
    <spatial name="spring1" class="shoe_spring"><site site="mount1"/><site site="shoe1_pin"/></spatial>
    <spatial name="spring2" class="shoe_spring"><site site="mount2"/><site site="shoe2_pin"/></spatial>
    <spatial name="spring3" class="shoe_spring"><site site="mount3"/><site site="shoe3_pin"/></spatial>
    <spatial name="spring4" class="shoe_spring"><site site="mount4"/><site site="shoe4_pin"/></spatial>
  </tendon>

  <actuator>
    <!-- rail profile: displacement x_ri and velocity v_ri of the rail at roller i -->
    <position name="rail_x1" class="rail_stiffness" joint="shoe1_x"/>
    <position name="rail_x2" class="rail_stiffness" joint="shoe2_x"/>
    <position name="rail_x3" class="rail_stiffness" joint="shoe3_x"/>
    <position name="rail_x4" class="rail_stiffness" joint="shoe4_x"/>
    <velocity name="rail_v1" class="rail_damping" joint="shoe1_x"/>
    <velocity name="rail_v2" class="rail_damping" joint="shoe2_x"/>
    <velocity name="rail_v3" class="rail_damping" joint="shoe3_x"/>
    <velocity name="rail_v4" class="rail_damping" joint="shoe4_x"/>
    <!-- active guide shoes; the right-hand springs point the other way, hence gear -1 -->
    <motor name="guide1" class="guide_actuator" tendon="spring1" gear="1"/>
    <motor name="guide2" class="guide_actuator" tendon="spring2" gear="1"/>
    <motor name="guide3" class="guide_actuator" tendon="spring3" gear="-1"/>
    <motor name="guide4" class="guide_actuator" tendon="spring4" gear="-1"/>
  </actuator>

  <sensor>
    <!-- body-fixed accelerometers (what a car-mounted sensor reads, tilt picks up g sin theta) -->
    <accelerometer name="acc_com" site="car_com"/>
    <accelerometer name="acc_floor" site="car_floor"/>
    <!-- lateral kinematic acceleration in the shaft frame (the paper's x_c'') -->
    <framelinacc name="linacc_com" objtype="site" objname="car_com"/>
    <framelinacc name="linacc_floor" objtype="site" objname="car_floor"/>
    <jointpos name="car_x" joint="car_x"/>
    <jointvel name="car_v" joint="car_x"/>
    <jointpos name="tilt" joint="car_tilt"/>
    <gyro name="tilt_rate" site="car_com"/>
    <frameangacc name="tilt_acc" objtype="site" objname="car_com"/>
    <jointpos name="roller_x1" joint="shoe1_x"/>
    <jointpos name="roller_x2" joint="shoe2_x"/>
    <jointpos name="roller_x3" joint="shoe3_x"/>
    <jointpos name="roller_x4" joint="shoe4_x"/>
    <tendonpos name="gap1" tendon="spring1"/>
    <tendonpos name="gap2" tendon="spring2"/>
    <tendonpos name="gap3" tendon="spring3"/>
    <tendonpos name="gap4" tendon="spring4"/>
    <actuatorfrc name="force1" actuator="guide1"/>
    <actuatorfrc name="force2" actuator="guide2"/>
    <actuatorfrc name="force3" actuator="guide3"/>
    <actuatorfrc name="force4" actuator="guide4"/>
  </sensor>
</mujoco>
