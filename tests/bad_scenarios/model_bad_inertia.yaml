model: models/bad_inertia.xml
stiffness: {law: diagonal, k: 50}
