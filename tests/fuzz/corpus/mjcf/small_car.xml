<mujoco>
<option timestep="0.0005" integrator="RK4"/>
<custom><numeric name="rated_load_mass" data="1000"/></custom>
<default><geom contype="0" conaffinity="0" density="0"/><tendon stiffness="3e5" damping="920"/>
<position kp="6.71e4"/><velocity kv="134"/><motor forcelimited="true" forcerange="-300 300"/></default>
<worldbody>
<body name="car"><joint name="car_x" type="slide" axis="1 0 0"/><joint name="car_tilt" axis="0 1 0"/>
<inertial pos="0 0 0" mass="2000" diaginertia="4048 4048 4048"/>
<site name="car_com"/><site name="car_floor" pos="0 0 -1.2"/>
<site name="mount1" pos="-1.05 0 2"/><site name="mount2" pos="-1.05 0 -1.5"/>
<site name="mount3" pos="1.05 0 2"/><site name="mount4" pos="1.05 0 -1.5"/></body>
<body name="shoe1" pos="-1.15 0 2"><joint name="shoe1_x" type="slide" axis="1 0 0"/><geom size="0.05" mass="13"/><site name="p1"/></body>
<body name="shoe2" pos="-1.15 0 -1.5"><joint name="shoe2_x" type="slide" axis="1 0 0"/><geom size="0.05" mass="13"/><site name="p2"/></body>
<body name="shoe3" pos="1.15 0 2"><joint name="shoe3_x" type="slide" axis="1 0 0"/><geom size="0.05" mass="13"/><site name="p3"/></body>
<body name="shoe4" pos="1.15 0 -1.5"><joint name="shoe4_x" type="slide" axis="1 0 0"/><geom size="0.05" mass="13"/><site name="p4"/></body>
</worldbody>
<tendon><spatial name="spring1"><site site="mount1"/><site site="p1"/></spatial><spatial name="spring2"><site site="mount2"/><site site="p2"/></spatial>
<spatial name="spring3"><site site="mount3"/><site site="p3"/></spatial><spatial name="spring4"><site site="mount4"/><site site="p4"/></spatial></tendon>
<actuator>
<position name="rail_x1" joint="shoe1_x"/><position name="rail_x2" joint="shoe2_x"/><position name="rail_x3" joint="shoe3_x"/><position name="rail_x4" joint="shoe4_x"/>
<velocity name="rail_v1" joint="shoe1_x"/><velocity name="rail_v2" joint="shoe2_x"/><velocity name="rail_v3" joint="shoe3_x"/><velocity name="rail_v4" joint="shoe4_x"/>
<motor name="guide1" tendon="spring1" gear="1"/><motor name="guide2" tendon="spring2" gear="1"/><motor name="guide3" tendon="spring3" gear="-1"/><motor name="guide4" tendon="spring4" gear="-1"/>
</actuator>
<sensor>
<accelerometer name="acc_com" site="car_com"/><accelerometer name="acc_floor" site="car_floor"/>
<framelinacc name="linacc_com" objtype="site" objname="car_com"/><framelinacc name="linacc_floor" objtype="site" objname="car_floor"/>
<jointpos name="car_x" joint="car_x"/><jointvel name="car_v" joint="car_x"/><jointpos name="tilt" joint="car_tilt"/>
<gyro name="tilt_rate" site="car_com"/><frameangacc name="tilt_acc" objtype="site" objname="car_com"/>
<jointpos name="roller_x1" joint="shoe1_x"/><jointpos name="roller_x2" joint="shoe2_x"/><jointpos name="roller_x3" joint="shoe3_x"/><jointpos name="roller_x4" joint="shoe4_x"/>
<tendonpos name="gap1" tendon="spring1"/><tendonpos name="gap2" tendon="spring2"/><tendonpos name="gap3" tendon="spring3"/><tendonpos name="gap4" tendon="spring4"/>
<actuatorfrc name="force1" actuator="guide1"/><actuatorfrc name="force2" actuator="guide2"/><actuatorfrc name="force3" actuator="guide3"/><actuatorfrc name="force4" actuator="guide4"/>
</sensor>
</mujoco>
