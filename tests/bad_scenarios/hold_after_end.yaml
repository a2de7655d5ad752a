model: ../../models/panda.xml
integrator: Euler
virtual: {}
stiffness: {law: diagonal, k: 10, joints: [joint1, joint2, joint4]}
duration: 1
interactions:
  - hold: {joint: joint1, trigger: 3}
