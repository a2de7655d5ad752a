model: ../../models/panda.xml
integrator: Euler
virtual: {}
stiffness: {law: diagonal, k: 10, joints: [joint1, joint2, joint4]}
interactions:
  - push: {body: '', direction: [1, 0, 0]}
