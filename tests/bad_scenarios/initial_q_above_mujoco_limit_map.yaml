# Once ran: a joint position beyond 1e10 rad makes MuJoCo reset the state (mjWARN_BADQPOS).
model: ../../models/double_pendulum.xml
stiffness: {law: diagonal, k: 50}
initial:
  q: {joint2: -2e10}
