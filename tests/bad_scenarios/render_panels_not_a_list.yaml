# A list of joint names, even for one joint.
model: ../../models/double_pendulum.xml
stiffness: {law: diagonal, k: 50}
render: {panels: joint2}
