source_file: x.yaml
variant: ..
model: ../../models/double_pendulum.xml
stiffness: {law: diagonal, k: 50}
