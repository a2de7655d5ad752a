model: ../../models/double_pendulum.xml
stiffness: {law: diagonal, k: 5, joints: [joint1, wrist]}
