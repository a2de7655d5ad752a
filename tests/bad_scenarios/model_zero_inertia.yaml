model: models/zero_inertia.xml
stiffness: {law: diagonal, k: 50}
