model: ../../models/double_pendulum.xml
stiffness: {law: scaled_inertia, lambda: 50, mode: fixed}
motors: {control: torque, inertia: 0.1, torque_limit: 10}
optimal_control:
  T: 0.5
  vsa: {kind: coupled, min: 25, max: 100, w_max: 50}
