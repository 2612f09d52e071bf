<mujoco><worldbody><body name="car"><joint name="car_x" type="slide" axis="1 0 0"/><joint name="car_tilt" axis="0 1 0"/><geom size="0.1"/></body>
<body><joint type="slide"/><joint type="slide"/><joint type="slide"/><joint type="slide"/><geom size="0.1"/></body></worldbody></mujoco>
