model: models/broken.xml
stiffness: {law: diagonal, k: 50}
