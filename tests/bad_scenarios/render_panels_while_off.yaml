# Panels named while they are switched off: one of the two keys is a mistake.
model: ../../models/double_pendulum.xml
stiffness: {law: diagonal, k: 50}
render: {phase_panels: false, panels: [joint1]}
