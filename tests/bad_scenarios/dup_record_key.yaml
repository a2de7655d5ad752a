model: ../../models/double_pendulum.xml
stiffness: {law: diagonal, k: 50}
record: {rate: 100,
         rate: 200}
