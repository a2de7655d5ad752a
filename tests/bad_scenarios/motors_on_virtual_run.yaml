model: ../../models/panda.xml
integrator: Euler
stiffness: {law: scaled_inertia, lambda: 10, mode: fixed}
virtual: {}
motors: {control: free, inertia: 0.1}
