model: ../../models/double_pendulum.xml
stiffness: {law: diagonal, k: 50}
expect: {fit_min: {min: 1, max: 0}}
