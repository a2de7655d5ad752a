model: ../../models/double_pendulum.xml
initial:
	q: [0, 0]
stiffness: {law: diagonal, k: 50}
