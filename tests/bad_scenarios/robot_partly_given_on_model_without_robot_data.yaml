model: ../../models/double_pendulum.xml
integrator: Euler
stiffness: {law: diagonal, k: 50, joints: [joint1, joint2]}
virtual: {}
robot:
  stiffness: 200
  velocity_limit: [2, 2]
