model: ../../models/double_pendulum.xml
stiffness: {law: diagonal, k: 50, joints: [joint1, joint1]}
