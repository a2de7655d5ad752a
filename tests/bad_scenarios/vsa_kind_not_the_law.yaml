model: ../../models/double_pendulum.xml
stiffness: {law: diagonal, k: [50, 20]}
optimal_control:
  T: 0.5
  vsa: {kind: uncoupled_common, min: 10, max: 100, w_max: 50}
