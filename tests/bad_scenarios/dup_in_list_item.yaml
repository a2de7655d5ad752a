model: ../../models/panda.xml
integrator: Euler
virtual: {}
stiffness: {law: diagonal, k: 10, joints: [joint1, joint2, joint4]}
interactions:
  - push: {site: ee, direction: [1, 0, 0], start: 0.1, start: 0.2}
