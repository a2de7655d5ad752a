model: models/massless_geoms.xml
stiffness: {law: diagonal, k: 50}
