# Once pointed at no line: the step bound names the key given (duration), not the default timestep.
model: ../../models/double_pendulum.xml
stiffness: {law: diagonal, k: 50}
duration: 1e9
