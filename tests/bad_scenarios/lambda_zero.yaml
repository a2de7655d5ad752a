model: ../../models/double_pendulum.xml
stiffness: {law: scaled_inertia, lambda: 0}
