<mujoco model="m"><option integrator="Euler"/><worldbody><body><freejoint/><geom type="box" size=".1 .2 .3"/></body></worldbody></mujoco>
