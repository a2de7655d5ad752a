# Only the joints that take part are measured: an expectation on another one could never hold.
model: ../../models/double_pendulum.xml
joints: [joint1]
stiffness: {law: diagonal, k: 50}
expect:
  fit:joint2: {min: 0.9}
