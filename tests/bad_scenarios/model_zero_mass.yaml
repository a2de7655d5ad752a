model: models/zero_mass.xml
stiffness: {law: diagonal, k: 50}
