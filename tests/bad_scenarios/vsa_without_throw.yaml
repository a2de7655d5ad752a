model: ../../models/double_pendulum.xml
stiffness: {law: scaled_inertia, lambda: 50, mode: fixed}
vsa: {kind: coupled, min: 25, max: 100, w_max: 50}
