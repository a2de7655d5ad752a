# found by review while writing the fuzzer: an alias inside its own anchor is a cycle, and
# merging the variant's copy over the base's recursed until the stack overflowed
model: ../../models/double_pendulum.xml
stiffness: {law: none}
initial: &a {x: *a}
variants:
  v: {initial: *a}
