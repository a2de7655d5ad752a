model: ../../models/double_pendulum.xml
