# `joints:` names the joints that take part; a name the model lacks is refused at its entry.
model: ../../models/double_pendulum.xml
stiffness: {law: diagonal, k: 50}
joints: [joint1, elbow]
