model: ../../models/double_pendulum.xml
integrator: Euler
stiffness: {law: diagonal, k: 50, joints: [joint1, joint2]}
virtual: {}
robot:
  control_rate: 1000
