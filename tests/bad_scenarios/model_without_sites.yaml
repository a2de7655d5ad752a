# no record: the default site "ee" is missing from the model
model: models/no_sites.xml
stiffness: {law: diagonal, k: 50}
