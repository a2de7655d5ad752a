model: ../../models/double_pendulum.xml
stiffness: [1, 2
