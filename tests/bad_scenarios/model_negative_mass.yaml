model: models/negative_mass.xml
stiffness: {law: diagonal, k: 50}
