model: ../../models/double_pendulum.xml
stiffness: {k: 50}
