model: ../../models
stiffness: {law: diagonal, k: 50}
