model: ../../models/double_pendulum.xml
stiffness: {law: scaled_inertia, lambda: 50}
optimal_control: {T: 0.5}
virtual: {}
