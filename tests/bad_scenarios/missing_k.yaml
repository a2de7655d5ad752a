model: ../../models/double_pendulum.xml
stiffness: {law: diagonal}
