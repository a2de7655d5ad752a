# Once ran: MuJoCo reset the state to rest at the first step (mjWARN_BADQVEL), the run went on
# from qpos0 and ended as an error in the metrics, or PASSed with no expectation.
model: ../../models/double_pendulum.xml
stiffness: {law: diagonal, k: 50}
initial:
  qd: [1e200, 0]
