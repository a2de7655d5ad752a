# A joint's panel once.
model: ../../models/double_pendulum.xml
stiffness: {law: diagonal, k: 50}
render: {panels: [joint2, joint2]}
