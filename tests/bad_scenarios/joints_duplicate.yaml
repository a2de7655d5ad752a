# A joint named twice would be fitted twice.
model: ../../models/double_pendulum.xml
stiffness: {law: diagonal, k: 50}
joints: [joint2, joint2]
