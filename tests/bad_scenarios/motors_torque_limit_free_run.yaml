model: ../../models/double_pendulum.xml
stiffness: {law: diagonal, k: 50}
duration: 1
motors: {control: torque, inertia: 0.1, torque_limit: 5}
