stiffness: {law: diagonal, k: 50}
