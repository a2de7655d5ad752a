# The law would act on other joints than the ones measured: give the joints once.
model: ../../models/double_pendulum.xml
joints: [joint1]
stiffness: {law: diagonal, k: 50, joints: [joint2]}
