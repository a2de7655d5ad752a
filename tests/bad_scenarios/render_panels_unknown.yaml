# `render.panels` names the joints that get a phase panel; a name the model lacks is refused.
model: ../../models/double_pendulum.xml
stiffness: {law: diagonal, k: 50}
render: {panels: [joint1, elbow]}
