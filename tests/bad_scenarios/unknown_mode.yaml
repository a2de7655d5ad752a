model: ../../models/double_pendulum.xml
stiffness: {law: scaled_inertia, lambda: 5, mode: sometimes}
