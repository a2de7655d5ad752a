model:
stiffness: {law: diagonal, k: 50}
duration: 1
