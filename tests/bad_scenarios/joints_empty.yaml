# An empty selection would measure nothing: refused (leave the key out for every joint).
model: ../../models/double_pendulum.xml
stiffness: {law: diagonal, k: 50}
joints: []
