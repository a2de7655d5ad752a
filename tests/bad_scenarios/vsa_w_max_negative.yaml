model: ../../models/double_pendulum.xml
stiffness: {law: scaled_inertia, lambda: 50, mode: fixed}
optimal_control:
  T: 0.5
  vsa: {kind: coupled, min: 25, max: 100, w_max: -1}
