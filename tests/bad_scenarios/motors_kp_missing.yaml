model: ../../models/double_pendulum.xml
stiffness: {law: diagonal, k: 50}
motors: {control: velocity_loop, inertia: 0.1}
