model: ../../models/double_pendulum.xml
stiffness: {law: scaled_inertia, lambda: 50, mode: fixed}
optimal_control:
  N: 50
  scaling: by_hand
