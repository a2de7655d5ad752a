<mujoco><worldbody><body><joint type="hinge"/><geom type="sphere" size="0.1"/></body></worldbody><oops/></mujoco>
