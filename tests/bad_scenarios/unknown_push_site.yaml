model: ../../models/panda.xml
integrator: Euler
virtual: {}
interactions:
  - push: {site: hand, direction: [1, 0, 0], peak: 15, start: 0.1, duration: 0.2}
stiffness: {law: diagonal, k: 10, joints: [joint1, joint2, joint4]}
