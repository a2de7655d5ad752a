model: ../../models/double_pendulum.xml
stiffness: {law: diagonal, k: 50}
expect: {wobble: {max: 1}}
