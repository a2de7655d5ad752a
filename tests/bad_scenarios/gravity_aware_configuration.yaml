model: ../../models/double_pendulum.xml
stiffness: {law: scaled_inertia, lambda: 50, mode: configuration, gravity_aware: true}
